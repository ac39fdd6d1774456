//! The evidence behind a name, as fields (issue 24): `classify --json`
//! carries the class, impacts per period, multipliers and residual as
//! numbers; the map CSV has them as columns; `basins` at a belt at rest
//! finds one set of rests, not one attractor per start.

use crate::cli_common::run;

fn json(args: &[&str]) -> serde_json::Value {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "{err}");
    serde_json::from_str(&out).unwrap()
}

/// The period-1 impacting orbit at v 1.5, mu 0.4 (gap 30 mm): periodic,
/// one impact per period as a number, |rho| < 1 and a shooting residual
/// far below the Newton tolerance, consistent. The period the evidence
/// rests on is the classification's, and one impact per period over it is
/// the impact rate: T x (1/T) = 1.
#[test]
fn classify_json_carries_the_evidence_as_numbers() {
    let v = json(&[
        "classify",
        "--v",
        "1.5",
        "--mu",
        "0.4",
        "--impact-gap",
        "0.03",
        "--json",
    ]);
    let e = &v["evidence"];
    assert_eq!(e["class"], "periodic", "{v}");
    assert_eq!(e["impacts_per_period"].as_u64(), Some(1), "{v}");
    let rho = e["max_multiplier"].as_f64().unwrap();
    assert!(rho > 0.0 && rho < 1.0, "{rho}");
    let residual = e["residual"].as_f64().unwrap();
    assert!(residual < 1e-8, "{residual}");
    assert_eq!(e["consistent"], true);
    // The largest multiplier in the list is the one the evidence names.
    let m = v["multipliers"][0].as_array().unwrap();
    let norm = m[0].as_f64().unwrap().hypot(m[1].as_f64().unwrap());
    assert!((norm - rho).abs() < 1e-12, "{norm} vs {rho}");
}

/// The map's CSV has the evidence columns, filled where a class rests on
/// numbers: an impacting orbit's impacts per period match the `detail`
/// column's text, and its |rho| lies inside the unit circle.
#[test]
fn the_map_csv_has_the_evidence_columns() {
    let dir = std::env::temp_dir().join(format!("stickslip-evidence-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("map.csv");
    let (code, _, err) = run(&[
        "map",
        "--v",
        "1.2:1.5:2",
        "--mu",
        "0.35:0.4:2",
        "--impact-gap",
        "0.03",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (k, rho, ok, detail) = (
        col("impacts_per_period"),
        col("max_multiplier"),
        col("consistent"),
        col("detail"),
    );
    let mut periodic = 0;
    for line in lines {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), header.len(), "{line}");
        if let Ok(n) = f[k].parse::<usize>() {
            periodic += 1;
            assert!(f[detail].starts_with(&format!("{n} impact")), "{line}");
            let r: f64 = f[rho].parse().unwrap();
            assert!(r < 1.0, "{line}");
            assert_eq!(f[ok], "true", "{line}");
        }
    }
    assert!(periodic > 0, "{text}");
}

/// A belt at rest (v = 0, impacts off) holds every start where it stops:
/// one attractor, the set of rests, named as such, not one per start and
/// not "the striker resting on the body".
#[test]
fn basins_at_a_belt_at_rest_find_one_set_of_rests() {
    let (code, out, err) = run(&["basins", "--v", "0", "--mu", "0.3", "--starts", "4"]);
    assert_eq!(code, 0, "{err}");
    let out = format!("{out}{err}");
    let attractors: Vec<&str> = out
        .lines()
        .filter(|l| l.starts_with("attractor "))
        .collect();
    assert_eq!(attractors.len(), 1, "{out}");
    assert!(attractors[0].contains("4 of 4 starts"), "{out}");
    assert!(attractors[0].contains("v = 0"), "{out}");
    assert!(!out.contains("striker resting"), "{out}");
}
