//! An X display for the real-window test and the window CPU bench: the
//! `DISPLAY` already set, or a private `Xvfb` started here and stopped when
//! the guard drops. (A folder with `mod.rs`, so cargo does not build it as
//! a target of its own; each user takes part of it.)
#![allow(dead_code)]

use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicU32, Ordering};
use std::time::Duration;

/// The display name and the `Xvfb` this process started, if any.
pub struct Xvfb(Option<Child>, String);

impl Xvfb {
    pub fn name(&self) -> &str {
        &self.1
    }
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        if let Some(c) = self.0.as_mut() {
            let _ = c.kill();
            let _ = c.wait();
        }
    }
}

/// A private 1600x1000 `Xvfb` on a display numbered from this process and
/// a counter (tests of one binary run in parallel, each with its own).
pub fn start_xvfb(base: u32) -> Xvfb {
    static NEXT: AtomicU32 = AtomicU32::new(0);
    let k = NEXT.fetch_add(1, Ordering::Relaxed);
    let d = format!(":{}", base + (std::process::id() % 100) * 3 + k % 3);
    let child = Command::new("Xvfb")
        .args([
            d.as_str(),
            "-screen",
            "0",
            "1600x1000x24",
            "-nolisten",
            "tcp",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("no Xvfb on the PATH (install xvfb)");
    std::thread::sleep(Duration::from_millis(1500));
    Xvfb(Some(child), d)
}

/// `DISPLAY` when set, else [`start_xvfb`].
pub fn display() -> Xvfb {
    match std::env::var("DISPLAY") {
        Ok(d) if !d.is_empty() => Xvfb(None, d),
        _ => start_xvfb(90),
    }
}
