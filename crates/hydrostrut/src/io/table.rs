//! Reading [`Table`]s from CSV: the one reader behind every data file (valve maps, friction
//! tables, input signals, measurements).
//!
//! Lines starting with `#` are comments (provenance headers). Extra columns are ignored.

use crate::error::DataError;
use crate::table::Table;
use std::io::Read;

/// A cell's text for messages: at most 40 characters, the rest marked as cut.
fn shortened(text: &str) -> String {
    const MAX: usize = 40;
    if text.chars().count() <= MAX {
        text.to_string()
    } else {
        let head: String = text.chars().take(MAX).collect();
        format!("{head}... ({} characters)", text.chars().count())
    }
}

/// A CSV table read row by row in constant memory: the chosen columns of each row as numbers.
pub struct Rows<R: Read> {
    rdr: csv::Reader<R>,
    record: csv::ByteRecord,
    source: String,
    names: Vec<String>,
    index: Vec<usize>,
    header: Vec<String>,
}

impl<R: Read> Rows<R> {
    /// Opens a table on `reader`: the `required` columns (an error if one is missing) and those
    /// of `optional` that are present, in that order (see [`Rows::names`]).
    pub fn new(
        reader: R,
        source: &str,
        required: &[&str],
        optional: &[&str],
    ) -> Result<Self, DataError> {
        // cells are trimmed here, not by the csv reader (whose trimming allocates every record)
        let mut rdr = csv::ReaderBuilder::new()
            .comment(Some(b'#'))
            .flexible(false)
            .from_reader(reader);
        let header_record = rdr.headers().map_err(|e| malformed(source, e))?;
        let header: Vec<String> = header_record.iter().map(|s| s.trim().to_string()).collect();
        // the reader stands on the line after the header (comment lines counted)
        let header_line = (rdr.position().line() as usize).saturating_sub(1).max(1);
        // a column named twice is ambiguous: which one holds the data?
        for (k, h) in header.iter().enumerate() {
            if let Some(j) = header[..k].iter().position(|g| g == h) {
                return Err(DataError::Malformed {
                    source_name: source.to_string(),
                    row: header_line,
                    message: format!(
                        "column `{h}` appears twice in the header (columns {} and {})",
                        j + 1,
                        k + 1
                    ),
                });
            }
        }
        let mut names = Vec::new();
        let mut index = Vec::new();
        for &name in required {
            match header.iter().position(|h| h == name) {
                Some(i) => {
                    names.push(name.to_string());
                    index.push(i);
                }
                None => {
                    return Err(DataError::MissingColumn {
                        source_name: source.to_string(),
                        column: name.to_string(),
                        present: header.join(", "),
                    })
                }
            }
        }
        for &name in optional {
            if let Some(i) = header.iter().position(|h| h == name) {
                names.push(name.to_string());
                index.push(i);
            }
        }
        Ok(Self {
            rdr,
            record: csv::ByteRecord::new(),
            source: source.to_string(),
            names,
            index,
            header,
        })
    }

    /// Every column of the file's header.
    pub fn file_columns(&self) -> &[String] {
        &self.header
    }

    /// The names of the columns read, in the order of each row's values.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Where the data comes from.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// Bytes read so far (for progress).
    pub fn bytes_read(&self) -> u64 {
        self.rdr.position().byte()
    }

    /// Reads the next row into `values` (one per name); returns its line in the file, or
    /// `None` at the end. Every cell must be a finite number.
    pub fn next_row(&mut self, values: &mut [f64]) -> Result<Option<usize>, DataError> {
        // bytes, not a string record: only the chosen cells are checked as text
        match self.rdr.read_byte_record(&mut self.record) {
            Ok(false) => return Ok(None),
            Ok(true) => {}
            Err(e) => return Err(malformed(&self.source, e)),
        }
        let line = self
            .record
            .position()
            .map(|p| p.line() as usize)
            .unwrap_or(0);
        for (c, &i) in self.index.iter().enumerate() {
            let bytes = self.record.get(i).unwrap_or(b"");
            let bad = |problem| DataError::BadValue {
                source_name: self.source.clone(),
                row: line,
                column: self.names[c].clone(),
                text: shortened(String::from_utf8_lossy(bytes).trim()),
                problem,
            };
            let v: f64 = std::str::from_utf8(bytes)
                .map_err(|_| bad("not UTF-8 text"))?
                .trim()
                .parse()
                .map_err(|_| bad("not a number"))?;
            if !v.is_finite() {
                return Err(bad("not a finite number"));
            }
            values[c] = v;
        }
        Ok(Some(line))
    }
}

fn malformed(source: &str, e: csv::Error) -> DataError {
    let row = e.position().map(|p| p.line() as usize).unwrap_or(0);
    match e.kind() {
        csv::ErrorKind::Io(io) => DataError::Io {
            source_name: source.to_string(),
            message: io.to_string(),
        },
        _ => DataError::Malformed {
            source_name: source.to_string(),
            row,
            message: e.to_string(),
        },
    }
}

impl Table {
    /// Reads the `required` columns (an error if one is missing) and those of `optional` that
    /// are present. Every cell must be a finite number.
    ///
    /// ```
    /// use hydrostrut::table::Table;
    /// let csv = "# a comment\ntime_s,force_n,note\n0,1.5,x\n0.001,2.5,y\n";
    /// let t = Table::read(csv.as_bytes(), "example.csv", &["time_s", "force_n"], &["p_pa"]).unwrap();
    /// assert_eq!(t.column("force_n").unwrap(), &[1.5, 2.5]);
    /// assert!(t.column("p_pa").is_none());
    /// let err = Table::read(csv.as_bytes(), "example.csv", &["velocity_m_s"], &[]).unwrap_err();
    /// assert!(err.to_string().contains("missing column `velocity_m_s`"));
    /// ```
    pub fn read<R: Read>(
        reader: R,
        source: &str,
        required: &[&str],
        optional: &[&str],
    ) -> Result<Self, DataError> {
        let mut rows = Rows::new(reader, source, required, optional)?;
        let mut columns = vec![Vec::new(); rows.names().len()];
        let mut lines = Vec::new();
        let mut values = vec![0.0; columns.len()];
        while let Some(line) = rows.next_row(&mut values)? {
            for (c, v) in columns.iter_mut().zip(&values) {
                c.push(*v);
            }
            lines.push(line);
        }
        Ok(Self {
            source: source.to_string(),
            names: rows.names().to_vec(),
            columns,
            lines,
            file_columns: rows.file_columns().to_vec(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_name_file_row_and_column() {
        let csv = "time_s,displacement_m\n0,0\n0.001,abc\n";
        let e =
            Table::read(csv.as_bytes(), "in.csv", &["time_s", "displacement_m"], &[]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "in.csv: row 3, column `displacement_m`: not a number (`abc`)"
        );
        let csv = "time_s\n0\nNaN\n";
        let e = Table::read(csv.as_bytes(), "in.csv", &["time_s"], &[]).unwrap_err();
        assert!(e.to_string().contains("row 3") && e.to_string().contains("not a finite number"));
        let csv = "time_s\n0\n0.002\n0.001\n";
        let t = Table::read(csv.as_bytes(), "in.csv", &["time_s"], &[]).unwrap();
        let e = t.require_increasing("time_s").unwrap_err();
        assert!(e.to_string().contains("row 4"), "{e}");
        let bytes = b"time_s,note\n0,\xff\n1\xff,x\n";
        let e = Table::read(&bytes[..], "in.csv", &["time_s"], &[]).unwrap_err();
        assert!(
            e.to_string().contains("row 3") && e.to_string().contains("not UTF-8"),
            "{e}"
        );
        let e = Table::read("# c\nt,x,t\n0,1,2\n".as_bytes(), "dup.csv", &["t"], &[]).unwrap_err();
        assert!(
            e.to_string().contains("dup.csv: row 2") && e.to_string().contains("`t` appears twice"),
            "{e}"
        );
        let csv = "a,b\n1,2\n3\n";
        let e = Table::read(csv.as_bytes(), "in.csv", &["a"], &[]).unwrap_err();
        assert!(matches!(e, DataError::Malformed { .. }), "{e}");
    }
}
