#![cfg(feature = "app")]
//! The map panel as an instrument (egui_kittest, headless drive: each frame
//! that asks for a new map waits for it, so the checks are deterministic):
//! box zoom and its history, hover read-out, export, and the progressive
//! fill after a parameter change (the background analysis on its own).

use crate::app_common;
use std::time::{Duration, Instant};

use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use egui_plot::PlotPoint;
use stickslip::analysis::{map_header, MapExtent};
use stickslip::app::background::Analysis;
use stickslip::app::{App, Drive};
use stickslip::model::Params;

fn harness() -> Harness<'static, App> {
    app_common::harness("default", Drive::Headless)
}

fn screen(h: &Harness<'static, App>, v: f64, mu: f64) -> egui::Pos2 {
    let t = h.state().panels.map.transform.expect("the map was drawn");
    t.position_from_point(&PlotPoint::new(v, mu))
}

fn drag(h: &mut Harness<'static, App>, from: egui::Pos2, to: egui::Pos2) {
    let mid = egui::pos2(0.5 * (from.x + to.x), 0.5 * (from.y + to.y));
    app_common::drag(h, from, &[mid], to);
    h.run_steps(1);
}

/// The extent of the map shown (the newest picture).
fn shown_extent(h: &Harness<'static, App>) -> MapExtent {
    match h.state().session.analysis().map() {
        Some(Ok(m)) => m.extent,
        other => panic!("no map shown: {:?}", other.map(|r| r.is_ok())),
    }
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// Dragging a box from (1.0, 0.25) to (1.6, 0.55) zooms into that box: the
/// zoom history gains it, and the map shown is recomputed over the box at
/// the same pixel resolution as before (not the old cells magnified); back,
/// forward and reset walk the history, and the point (v, mu) is unchanged;
/// loading a scene clears the history.
#[test]
fn drag_a_box_zooms_and_the_history_walks() {
    let mut h = harness();
    let before = shown_extent(&h);
    let frame = h.state().panels.map.transform.unwrap().frame().size();
    assert_eq!(
        (before.v.2, before.mu.2),
        (frame.x.round() as usize, frame.y.round() as usize)
    );
    assert!(before.v.2 >= 100 && before.mu.2 >= 100, "{before:?}");
    let p0 = h.state().session.params();
    let (a, b) = (screen(&h, 1.0, 0.25), screen(&h, 1.6, 0.55));
    let [dv, dmu] = h.state().panels.map.transform.unwrap().dvalue_dpos();
    drag(&mut h, a, b);
    let zoom = h.state().panels.map.zoom.current().expect("zoomed");
    let tol_v = 2.0 * dv.abs();
    let tol_m = 2.0 * dmu.abs();
    assert!(
        close(zoom.v.0, 1.0, tol_v) && close(zoom.v.1, 1.6, tol_v),
        "{zoom:?}"
    );
    assert!(
        close(zoom.mu.0, 0.25, tol_m) && close(zoom.mu.1, 0.55, tol_m),
        "{zoom:?}"
    );
    assert_eq!(h.state().panels.map.zoom.position(), (1, 2));
    let zoomed = shown_extent(&h);
    let (zdv, zdm) = zoomed.steps();
    assert!(close(zoomed.v.0 - 0.5 * zdv, zoom.v.0, 1e-9), "{zoomed:?}");
    assert!(
        close(zoomed.mu.1 + 0.5 * zdm, zoom.mu.1, 1e-9),
        "{zoomed:?}"
    );
    // At the plot's pixel resolution (one cell a pixel), as before the zoom.
    let frame = h.state().panels.map.transform.unwrap().frame().size();
    assert_eq!(
        (zoomed.v.2, zoomed.mu.2),
        (frame.x.round() as usize, frame.y.round() as usize)
    );
    assert_eq!(
        h.state().session.params(),
        p0,
        "a zoom does not move the point"
    );
    // The plot shows the box.
    let t = h.state().panels.map.transform.unwrap();
    let bounds = t.bounds();
    assert!(close(bounds.min()[0], zoom.v.0, 1e-9) && close(bounds.max()[1], zoom.mu.1, 1e-9));

    h.get_by_label("< back").click();
    h.run_steps(3);
    assert_eq!(h.state().panels.map.zoom.current(), None);
    assert_eq!(shown_extent(&h), before);
    h.get_by_label("forward >").click();
    h.run_steps(3);
    assert_eq!(h.state().panels.map.zoom.current(), Some(zoom));
    assert_eq!(shown_extent(&h), zoomed);
    h.get_by_label("reset").click();
    h.run_steps(3);
    assert_eq!(h.state().panels.map.zoom.current(), None);
    assert_eq!(h.state().panels.map.zoom.position(), (2, 3));
    assert_eq!(shown_extent(&h), before);

    // A scene load starts the panel afresh: no zoom, no history, and the
    // map of the new scene's extent.
    h.get_by_label("< back").click();
    h.run_steps(3);
    assert_eq!(h.state().panels.map.zoom.current(), Some(zoom));
    h.state_mut().session.load_scene("default");
    h.run_steps(3);
    assert_eq!(h.state().panels.map.zoom.current(), None);
    assert_eq!(h.state().panels.map.zoom.position(), (0, 1));
    assert_eq!(shown_extent(&h), before);
}

/// Hovering a cell shows its class, period, stick fraction and min y and
/// whether it was computed, as the map holds them; outside, only (v, mu).
#[test]
fn hover_reads_the_cell() {
    let mut h = harness();
    // Point III of the paper: a stick-slip cycle with y >= 0.
    let pos = screen(&h, 0.3, 0.5);
    h.hover_at(pos);
    h.run_steps(2);
    let text = h.state().panels.map.hover.clone().expect("hover text");
    let t = h.state().panels.map.transform.unwrap();
    let q = t.value_from_position(pos);
    let m = match h.state().session.analysis().map() {
        Some(Ok(m)) => m.clone(),
        other => panic!("no map: {:?}", other.map(|r| r.as_ref().err())),
    };
    let k = m.extent.cell_index(q.x, q.y).expect("inside the map");
    let c = &m.cells[k];
    println!("{text}");
    assert!(text.contains(&c.class().label()), "{text}");
    assert!(text.contains("III"), "{text}");
    let period = c.period.expect("a cycle");
    assert!(text.contains(&format!("period {period:.4} s")), "{text}");
    assert!(text.contains(&format!("stick {:.0}%", 100.0 * c.stick_fraction)));
    assert!(text.contains(&format!("min y {:.3}", c.min_y)));
    let how = if m.computed[k] { "computed" } else { "filled" };
    assert!(text.contains(how), "{text}");
    assert!(h.query_by_label_contains(&text[..20]).is_some());
}

/// The export buttons write the map shown: a CSV with `stickslip map
/// --adaptive`'s columns and one parsable row per cell, and a PNG that
/// decodes; a path that cannot be written shows an error, no panic.
#[test]
fn export_writes_csv_and_png() {
    let dir = std::env::temp_dir().join(format!("stickslip-map-export-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut h = harness();
    let base = dir.join("map-here");
    h.state_mut().panels.map.export_path = base.to_string_lossy().into_owned();
    h.run_steps(1);
    shown_extent(&h);
    h.get_by_label("CSV").click();
    h.run_steps(2);
    let status = h.state().panels.map.export_status.clone();
    assert!(matches!(status, Some(Ok(_))), "{status:?}");
    let ext = shown_extent(&h);
    let text = std::fs::read_to_string(base.with_extension("csv")).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some(format!("{},computed", map_header()).as_str())
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), ext.v.2 * ext.mu.2);
    // The header's columns: the cell, the evidence, `computed` last.
    let columns = map_header().split(',').count() + 1;
    for r in &rows {
        assert_eq!(r.len(), columns, "{r:?}");
        let v: f64 = r[0].parse().unwrap();
        let mu: f64 = r[1].parse().unwrap();
        assert!(v >= ext.v.0 - 1e-9 && v <= ext.v.1 + 1e-9 && mu >= ext.mu.0 - 1e-9);
        assert!(matches!(r[columns - 1], "true" | "false"));
        assert!(!r[2].is_empty());
    }
    assert!(rows.iter().any(|r| r[2] == "I") && rows.iter().any(|r| r[2] == "III"));
    h.get_by_label("PNG").click();
    h.run_steps(2);
    let status = h.state().panels.map.export_status.clone();
    assert!(matches!(status, Some(Ok(_))), "{status:?}");
    let file = std::fs::File::open(base.with_extension("png")).unwrap();
    let info = png::Decoder::new(std::io::BufReader::new(file))
        .read_info()
        .unwrap()
        .info()
        .clone();
    assert!(
        info.width >= 900 && info.height >= 700,
        "{}x{}",
        info.width,
        info.height
    );

    let bad = dir.join("no-such-dir").join("map");
    h.state_mut().panels.map.export_path = bad.to_string_lossy().into_owned();
    h.get_by_label("CSV").click();
    h.run_steps(2);
    let status = h.state().panels.map.export_status.clone();
    assert!(
        matches!(&status, Some(Err(e)) if e.contains("cannot write")),
        "{status:?}"
    );
    assert!(h.query_by_label_contains("cannot write").is_some());
    h.get_by_label("PNG").click();
    h.run_steps(2);
    let status = h.state().panels.map.export_status.clone();
    assert!(matches!(status, Some(Err(_))), "{status:?}");
    std::fs::remove_dir_all(&dir).ok();
}

/// After a parameter change (beta 0.4 -> 0.5) the old map stays shown
/// (marked as not current) until the new map's coarse picture arrives;
/// that picture is level 0 of the refinement, and later pictures refine
/// it up to the complete map.
#[test]
fn a_parameter_change_shows_the_coarse_picture_first() {
    let extent = MapExtent {
        v: (0.05, 2.75, 120),
        mu: (0.02, 1.2, 100),
    };
    let mut a = Analysis::new();
    let p = Params::default();
    a.request(&p, &extent, true, false).unwrap();
    assert!(a.wait_map(Duration::from_secs(300)));
    assert!(a.map_is_current());
    let q = p.with_ratios(0.5, p.gamma());
    a.request(&q, &extent, true, false).unwrap();
    a.poll();
    let mut levels = Vec::new();
    let deadline = Instant::now() + Duration::from_secs(300);
    while Instant::now() < deadline {
        a.poll();
        match a.map() {
            Some(Ok(m)) if a.map_is_current() => {
                if levels.last() != Some(&(m.level, m.complete)) {
                    levels.push((m.level, m.complete));
                }
                if m.complete {
                    break;
                }
            }
            Some(Ok(m)) => assert!(m.complete, "the old map is the finished one"),
            other => panic!("the old map is gone while the new one computes: {other:?}"),
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    println!("pictures (level, complete): {levels:?}");
    assert_eq!(levels.first(), Some(&(0, false)), "{levels:?}");
    assert!(levels.last().is_some_and(|l| l.1), "{levels:?}");
    assert!(levels.windows(2).all(|w| w[0].0 < w[1].0 || w[1].1));
}
