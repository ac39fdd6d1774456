//! `stickslip diagram --png`: the dots of each sweep direction and the
//! band of each value's class are drawn in the palette's colours, and a
//! measure that the section does not have is refused.

use crate::cli_common::run;
use stickslip::analysis::ColumnClass;
use stickslip::figures::palette::column_class;
use stickslip::theme::{line, Rgb};

/// The PNG's pixels as RGB triples, row by row, and its width.
fn pixels(path: &std::path::Path) -> (Vec<Rgb>, usize) {
    let file = std::fs::File::open(path).unwrap();
    let mut reader = png::Decoder::new(std::io::BufReader::new(file))
        .read_info()
        .unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let step = info.color_type.samples();
    let px = buf[..info.buffer_size()]
        .chunks(step)
        .map(|p| [p[0], p[1], p[2]])
        .collect();
    (px, info.width as usize)
}

/// Along mu at v 1.5 m/s, followed both ways, the 9- and 17-impact orbits
/// (period 9 and 17 on the impact section) give bands in the many-impact
/// shade, and both directions' dots are there: blue up, red down.
#[test]
fn diagram_png_draws_dots_by_direction_over_class_bands() {
    let dir = std::env::temp_dir().join(format!("stickslip-diagram-png-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let png = dir.join("d.png");
    let (code, out, err) = run(&[
        "diagram",
        "--v",
        "1.5",
        "--impact-gap",
        "0.03",
        "--restitution",
        "0.5",
        "--param",
        "mu",
        "--range",
        "0.5:0.55:2",
        "--points",
        "40",
        "--follow",
        "--both-ways",
        "--json",
        "--png",
        png.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let summary: serde_json::Value = serde_json::from_str(&out).unwrap();
    let up: Vec<u64> = summary
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["dir"] == "up")
        .map(|c| c["period"].as_u64().unwrap_or(0))
        .collect();
    assert_eq!(up, [9, 17], "{out}");
    let (px, width) = pixels(&png);
    let count = |c: Rgb| px.iter().filter(|&&p| p == c).count();
    // The key (upper right, its markers in the same colours) ends above a
    // third of the height: count the dots below it.
    let below_key = |c: Rgb| {
        px[px.len() / 3 / width * width..]
            .iter()
            .filter(|&&p| p == c)
            .count()
    };
    let band = column_class(ColumnClass::Periodic(9));
    assert_eq!(band, column_class(ColumnClass::Periodic(17)));
    // Two up bands of a column each, about 1/4 of the plot wide and 4 % of
    // it high: thousands of pixels, not a stray one.
    assert!(count(band) > 2000, "{} band pixels", count(band));
    // 9 + 17 distinct points per direction, most of them below the key.
    for (name, c) in [("blue", line::BLUE), ("red", line::RED)] {
        assert!(below_key(c) >= 10, "{} {name} pixels", below_key(c));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The closing velocity exists only where impacts close: `--measure w` on
/// the turning-point section is refused before any work, naming the flag.
#[test]
fn measure_without_its_section_is_refused() {
    let (code, _, err) = run(&[
        "diagram",
        "--param",
        "v",
        "--range",
        "0.5:1:2",
        "--section",
        "poincare",
        "--measure",
        "w",
        "--png",
        "/tmp/never-written.png",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--measure"), "{err}");
    assert!(!std::path::Path::new("/tmp/never-written.png").exists());
}
