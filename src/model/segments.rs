//! The segment sequence of a cycle as people read it.

use std::fmt;

use super::Mode;

/// The modes of a cycle in order, shown as their names separated by
/// spaces ("slip+ stick"), as the CLI's text and CSV columns have them.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Segments<'a>(pub &'a [Mode]);

impl fmt::Display for Segments<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (k, m) in self.0.iter().enumerate() {
            if k > 0 {
                f.write_str(" ")?;
            }
            f.write_str(m.name())?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_separated_by_spaces() {
        assert_eq!(Segments(&[]).to_string(), "");
        assert_eq!(Segments(&[Mode::SlipPos]).to_string(), "slip+");
        let cycle = [Mode::SlipPos, Mode::Stick, Mode::SlipNeg];
        assert_eq!(Segments(&cycle).to_string(), "slip+ stick slip-");
    }
}
