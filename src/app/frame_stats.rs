//! Frame statistics of the real window: counts, timings and a checksum of
//! what was drawn, reported on exit (so CI can tell a blank window).

use std::time::Duration;

/// Counts and timings of the frames the window presented.
#[derive(Debug, Clone, Default)]
pub struct FrameStats {
    pub frames: u64,
    pub skipped: u64,
    pub surface_reconfigures: u64,
    pub cpu_time: Duration,
    /// Distinct colours in the last read-back frame (0: never read back).
    pub distinct_colours: usize,
}

impl FrameStats {
    /// One line, `key=value` pairs, for logs and tests.
    pub fn summary(&self) -> String {
        let mean_ms = if self.frames > 0 {
            self.cpu_time.as_secs_f64() * 1e3 / self.frames as f64
        } else {
            0.0
        };
        format!(
            "frames={} skipped={} reconfigures={} mean_cpu_ms={:.2} distinct_colours={}",
            self.frames, self.skipped, self.surface_reconfigures, mean_ms, self.distinct_colours
        )
    }
}

/// Distinct RGB colours in an RGBA pixel buffer (a blank frame has one).
pub fn distinct_colours(rgba: &[u8]) -> usize {
    let mut seen = std::collections::HashSet::new();
    for px in rgba.chunks_exact(4).step_by(7) {
        seen.insert([px[0], px[1], px[2]]);
        if seen.len() > 4096 {
            break;
        }
    }
    seen.len()
}
