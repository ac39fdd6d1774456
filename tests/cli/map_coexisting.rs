//! `map --starts K`: a cell where K seeded starts reach two attractors is
//! `coexisting`, both attractors in the CSV's detail and the PNG key.

use crate::cli_common::run;

/// On the impacting line v = 1.5 (gap 30 mm, r 0.5) the cell mu = 0.55
/// holds the one-impact orbit (0.2006 s) and the 17-impact orbit (6.3419 s),
/// as `basins` finds there: the map names it coexisting with both.
#[test]
fn the_two_orbit_cell_is_coexisting() {
    let dir = std::env::temp_dir().join(format!("stickslip-coexist-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (csv, png) = (dir.join("m.csv"), dir.join("m.png"));
    let (code, _, err) = run(&[
        "map",
        "--v",
        "1.5:1.5:1",
        "--mu",
        "0.55:0.55:1",
        "--impact-gap",
        "0.03",
        "--restitution",
        "0.5",
        "--starts",
        "8",
        "--out",
        csv.to_str().unwrap(),
        "--png",
        png.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let row = text.lines().nth(1).unwrap();
    let f: Vec<&str> = row.split(',').collect();
    assert_eq!(f[2], "other", "{row}");
    let detail = f[6];
    assert!(detail.starts_with("coexisting: "), "{row}");
    assert!(
        detail.contains("periodic 0.2006 s 1 impact ")
            && detail.contains("periodic 6.3419 s 17 impacts"),
        "{row}"
    );
    assert!(std::fs::metadata(&png).unwrap().len() > 1000);
    let (code, _, err) = run(&[
        "map",
        "--v",
        "1.5:1.5:1",
        "--mu",
        "0.55:0.55:1",
        "--starts",
        "0",
        "--out",
        "/tmp/x.csv",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("--starts"), "{err}");
}
