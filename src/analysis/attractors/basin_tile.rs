//! The text form of start outcomes, so `basins --tile I/N` files can be
//! merged into exactly the whole run's result: one line per start, every
//! number as Rust's shortest round-trip text (read back bit for bit).
//!
//! `index;t;x0;end;kind;section;period;impacts;points;w` with states as 4
//! numbers separated by spaces, lists of states separated by `|`, and
//! fields that a kind has not left empty.

use crate::model::State;

use super::diagram::SectionKind;
use super::settle::{Settled, StartOutcome};

fn nums(v: &[f64]) -> String {
    v.iter().map(f64::to_string).collect::<Vec<_>>().join(" ")
}

fn states(v: &[State]) -> String {
    v.iter().map(|x| nums(x)).collect::<Vec<_>>().join("|")
}

/// One outcome as a line (without its newline).
pub fn outcome_line(o: &StartOutcome) -> String {
    let (kind, section, period, impacts, points, w) = match &o.settled {
        Settled::Cycle {
            section,
            points,
            period,
            impacts,
            w,
        } => (
            "cycle",
            section.name(),
            period.to_string(),
            impacts.to_string(),
            states(points),
            nums(w),
        ),
        Settled::Rest { x } => (
            "rest",
            "",
            String::new(),
            String::new(),
            nums(x),
            String::new(),
        ),
        Settled::Cloud { section, points } => (
            "cloud",
            section.name(),
            String::new(),
            String::new(),
            states(points),
            String::new(),
        ),
    };
    format!(
        "{};{};{};{};{kind};{section};{period};{impacts};{points};{w}",
        o.index,
        o.t,
        nums(&o.x0),
        nums(&o.end)
    )
}

fn parse_nums(s: &str) -> Option<Vec<f64>> {
    s.split_whitespace().map(|t| t.parse().ok()).collect()
}

fn parse_state(s: &str) -> Option<State> {
    parse_nums(s)?.try_into().ok()
}

fn parse_states(s: &str) -> Option<Vec<State>> {
    if s.is_empty() {
        return Some(vec![]);
    }
    s.split('|').map(parse_state).collect()
}

/// An outcome from its line (None: not such a line).
pub fn parse_outcome(line: &str) -> Option<StartOutcome> {
    let f: Vec<&str> = line.split(';').collect();
    let [index, t, x0, end, kind, section, period, impacts, points, w] = f.as_slice() else {
        return None;
    };
    let section = || SectionKind::parse(section);
    let settled = match *kind {
        "cycle" => Settled::Cycle {
            section: section()?,
            points: parse_states(points)?,
            period: period.parse().ok()?,
            impacts: impacts.parse().ok()?,
            w: parse_nums(w)?,
        },
        "rest" => Settled::Rest {
            x: parse_state(points)?,
        },
        "cloud" => Settled::Cloud {
            section: section()?,
            points: parse_states(points)?,
        },
        _ => return None,
    };
    Some(StartOutcome {
        index: index.parse().ok()?,
        x0: parse_state(x0)?,
        settled,
        t: t.parse().ok()?,
        end: parse_state(end)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every kind reads back bit for bit, awkward numbers included.
    #[test]
    fn outcomes_read_back_exactly() {
        let odd = [0.1 + 0.2, -1e-300, 1.0 / 3.0, 6.341875770641138];
        let cases = [
            Settled::Cycle {
                section: SectionKind::Impact,
                points: vec![odd, [1.0, 2.0, 3.0, 4.0]],
                period: 0.2005893092064639,
                impacts: 2,
                w: vec![0.6449, 1.0 / 7.0],
            },
            Settled::Rest { x: odd },
            Settled::Cloud {
                section: SectionKind::Poincare,
                points: vec![odd; 3],
            },
        ];
        for settled in cases {
            let o = StartOutcome {
                index: 17,
                x0: odd,
                settled,
                t: 123.456789012345,
                end: [f64::MIN_POSITIVE, -0.0, 5e-324, 1e300],
            };
            let back = parse_outcome(&outcome_line(&o)).expect("parses");
            assert_eq!(format!("{back:?}"), format!("{o:?}"));
        }
        assert!(parse_outcome("1;2;3").is_none());
    }
}
