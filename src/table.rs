//! CSV tables: rows are structs deriving `Serialize` (the header is their
//! field names, an empty field is a `None`), written by [`CsvWriter`].
//!
//! Numbers go through [`Shown`], so a file holds Rust's `{}` text of each
//! f64 (shortest round-trip digits, no exponent: `0.00001`) as it always
//! has, not the csv crate's own (`1e-5`): readers and `map merge`, which
//! joins tiles line by line, see the same bytes.

use std::fmt::Display;
use std::io::Write;
use std::marker::PhantomData;

use serde::{Serialize, Serializer};

/// A field written as its `Display` text.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Shown<T>(pub T);

impl<T: Display> Serialize for Shown<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(&self.0)
    }
}

/// A number as a CSV field.
pub fn num(x: f64) -> Shown<f64> {
    Shown(x)
}

/// An optional number as a CSV field (empty when missing).
pub fn opt(x: Option<f64>) -> Option<Shown<f64>> {
    x.map(Shown)
}

/// A free-text note as a CSV field: empty when there is nothing to say.
pub fn note(s: &str) -> Option<&str> {
    Some(s).filter(|s| !s.is_empty())
}

/// Writes rows of type `R` as CSV, one line each, after a header line of
/// R's field names (when asked for one).
pub struct CsvWriter<R, W: Write> {
    inner: csv::Writer<W>,
    header: bool,
    rows: usize,
    row_type: PhantomData<fn(&R)>,
}

impl<R: Serialize + Default, W: Write> CsvWriter<R, W> {
    pub fn new(out: W, header: bool) -> Self {
        Self {
            inner: csv::WriterBuilder::new()
                .has_headers(header)
                .from_writer(out),
            header,
            rows: 0,
            row_type: PhantomData,
        }
    }

    pub fn write(&mut self, row: &R) -> csv::Result<()> {
        self.rows += 1;
        self.inner.serialize(row)
    }

    /// Flushes and hands back the output. The csv crate writes the header
    /// with the first row; a table without rows still gets it here, from
    /// `R::default()`.
    pub fn finish(mut self) -> csv::Result<W> {
        if self.header && self.rows == 0 {
            let header = header_line::<R>();
            self.inner.write_record(header.trim_end().split(','))?;
        }
        self.inner.into_inner().map_err(|e| e.into_error().into())
    }
}

/// The header line (with its newline) of a table of `R`.
pub fn header_line<R: Serialize + Default>() -> String {
    csv_text([R::default()], true)
        .split_inclusive('\n')
        .next()
        .unwrap_or_default()
        .to_string()
}

/// All of `rows` as CSV into `out`.
pub fn write_csv<R: Serialize + Default, W: Write>(
    out: W,
    rows: impl IntoIterator<Item = R>,
    header: bool,
) -> csv::Result<W> {
    let mut w = CsvWriter::new(out, header);
    for r in rows {
        w.write(&r)?;
    }
    w.finish()
}

/// All of `rows` as CSV text. In memory only a row type that is not a
/// flat struct can fail, a bug the first test of that table shows.
pub fn csv_text<R: Serialize + Default>(rows: impl IntoIterator<Item = R>, header: bool) -> String {
    let bytes = write_csv(Vec::new(), rows, header).expect("a flat row serialises into memory");
    String::from_utf8_lossy(&bytes).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Serialize, Default)]
    struct Row<'a> {
        x: Shown<f64>,
        y: Option<Shown<f64>>,
        note: Option<&'a str>,
    }

    /// Display digits (no exponent), empty Nones, notes quoted where a
    /// reader needs it, and the header of an empty table.
    #[test]
    fn rows_as_the_files_always_had_them() {
        let rows = [
            Row {
                x: num(1e-5),
                y: opt(None),
                note: note(""),
            },
            Row {
                x: num(-2.5e20),
                y: opt(Some(0.1 + 0.2)),
                note: note("a, \"b\""),
            },
        ];
        let text = csv_text(rows, true);
        assert_eq!(
            text,
            "x,y,note\n0.00001,,\n-250000000000000000000,0.30000000000000004,\"a, \"\"b\"\"\"\n"
        );
        assert_eq!(csv_text(Vec::<Row>::new(), true), "x,y,note\n");
        assert_eq!(csv_text(Vec::<Row>::new(), false), "");
    }
}
