//! The records of a results file (CSV, or Parquet by its extension) one at a time, each
//! checked against the file's header as it is read ([`Header::check_record`]): nothing is
//! sized by what a header claims, and a row that is not of this sweep's shard is an error
//! naming the file and the row.

use super::parquet;
use super::table::{kind, num, Header, Kind};
use anyhow::{Context, Result};
use std::fs::File;
use std::io::{BufRead, BufReader};
use std::path::Path;

enum Inner {
    Csv(csv::StringRecordsIntoIter<BufReader<File>>),
    Parquet(parquet::Reader),
}

/// The checked records of one results file, in run order.
pub struct Records {
    inner: Inner,
    header: Header,
    source: String,
    row: usize,
    last: Option<usize>,
    first_row: usize,
}

/// The longest header line read (a file whose first lines are longer is not a results file).
const MAX_HEADER: u64 = 1 << 20;

/// Header line `line` (1 or 2) of `source`: a line that ends without its newline is the end of
/// a file cut short (a header read short would take the file for a smaller sweep's).
fn header_line(r: &mut BufReader<File>, source: &str, line: usize) -> Result<String> {
    let mut buf = Vec::new();
    std::io::Read::take(&mut *r, MAX_HEADER).read_until(b'\n', &mut buf)?;
    if buf.last() != Some(&b'\n') {
        anyhow::bail!(if buf.len() as u64 >= MAX_HEADER {
            format!("{source}: header line {line} is longer than {MAX_HEADER} bytes: not a hydrostrut sweep file")
        } else {
            format!("{source}: header line {line} ends without its newline after {} bytes: the file was cut short (or is not a hydrostrut sweep file)", buf.len())
        });
    }
    buf.pop();
    if buf.last() == Some(&b'\r') {
        buf.pop();
    }
    String::from_utf8(buf)
        .with_context(|| format!("{source}: not a hydrostrut sweep file (not text)"))
}

/// Opens the results file at `path`.
pub fn open(path: &Path) -> Result<Records> {
    let source = path.display().to_string();
    if parquet::is_parquet(path) {
        let (header, reader) = parquet::open(path)?;
        return Ok(Records {
            inner: Inner::Parquet(reader),
            header,
            source,
            row: 0,
            last: None,
            first_row: 1,
        });
    }
    let file = File::open(path).with_context(|| format!("{source}: cannot read"))?;
    let mut r = BufReader::new(file);
    let first = header_line(&mut r, &source, 1)?;
    let second = header_line(&mut r, &source, 2)?;
    let header = Header::parse(&first, &second, &source)?;
    let reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(r);
    Ok(Records {
        inner: Inner::Csv(reader.into_records()),
        header,
        source,
        row: 0,
        last: None,
        first_row: 3,
    })
}

impl Records {
    /// The file's header.
    pub fn header(&self) -> &Header {
        &self.header
    }
}

impl Iterator for Records {
    type Item = Result<(usize, Vec<String>)>;

    fn next(&mut self) -> Option<Self::Item> {
        let rec = match &mut self.inner {
            Inner::Csv(it) => it
                .next()?
                .map(|r| r.iter().map(String::from).collect())
                .map_err(|e| {
                    anyhow::anyhow!("{}, row {}: {e}", self.source, self.row + self.first_row)
                }),
            Inner::Parquet(it) => it.next()?,
        };
        let row = self.row + self.first_row;
        self.row += 1;
        Some(rec.and_then(|mut rec: Vec<String>| {
            let run = self
                .header
                .check_record(&rec, self.last, &self.source, row)?;
            self.last = Some(run);
            // every number in the one form the command line writes (a table written
            // elsewhere, by Python, may spell 0.00005 as 5e-05)
            for (c, x) in self.header.columns.iter().zip(rec.iter_mut()) {
                if kind(c) == Kind::Number && !x.is_empty() {
                    if let Ok(v) = x.parse::<f64>() {
                        *x = num(v);
                    }
                }
            }
            Ok((run, rec))
        }))
    }
}
