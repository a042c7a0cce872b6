//! Results as Parquet (Apache Arrow types: run, design and seed as integers, the texts as
//! strings, every other column as float64, null where a failed run has no value, as SQL and
//! data frames expect), with the sweep's identity, run count and shard in the file's key-value
//! metadata. Written in row groups of [`ROWS`] and read back batch by batch into the same
//! records as the CSV's, so that neither side holds more than a batch.

use super::table::{kind, Header, Kind};
use crate::output::PathOutput;
use anyhow::{Context, Result};
use arrow_array::{
    Array, ArrayRef, Float64Array, Int64Array, LargeStringArray, RecordBatch, StringArray,
};
use arrow_schema::{DataType, Field, Schema, SchemaRef};
use parquet::arrow::arrow_reader::{ParquetRecordBatchReader, ParquetRecordBatchReaderBuilder};
use parquet::arrow::ArrowWriter;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;

/// Rows of a batch and of a row group.
pub const ROWS: usize = 4096;

fn data_type(name: &str) -> DataType {
    match kind(name) {
        Kind::Text => DataType::Utf8,
        Kind::Integer => DataType::Int64,
        Kind::Number => DataType::Float64,
    }
}

/// Whether `path` names a Parquet file.
pub fn is_parquet(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("parquet"))
}

/// A Parquet results file being written.
pub struct Writer {
    target: PathOutput,
    writer: ArrowWriter<std::fs::File>,
    schema: SchemaRef,
    columns: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Writer {
    /// Starts `out` (created now, so that a path that cannot be written is known at once).
    pub fn create(out: &Path, header: &Header) -> Result<Self> {
        let fields: Vec<Field> = header
            .columns
            .iter()
            .map(|c| Field::new(c, data_type(c), kind(c) == Kind::Number))
            .collect();
        let schema = Arc::new(Schema::new(fields));
        let meta = vec![
            KeyValue::new("hydrostrut.sweep".into(), format!("{:016x}", header.id)),
            KeyValue::new("hydrostrut.runs".into(), header.runs.to_string()),
            KeyValue::new(
                "hydrostrut.shard".into(),
                format!("{}/{}", header.shard.0, header.shard.1),
            ),
        ];
        let props = WriterProperties::builder()
            .set_key_value_metadata(Some(meta))
            .set_max_row_group_size(ROWS)
            .build();
        let target = PathOutput::create(out)?;
        let file = std::fs::File::create(target.path())
            .with_context(|| format!("{}: cannot create", out.display()))?;
        let writer = ArrowWriter::try_new(file, schema.clone(), Some(props))?;
        Ok(Self {
            target,
            writer,
            schema,
            columns: header.columns.clone(),
            rows: Vec::with_capacity(ROWS),
        })
    }

    /// Adds one record.
    pub fn push(&mut self, rec: Vec<String>) -> Result<()> {
        self.rows.push(rec);
        if self.rows.len() == ROWS {
            self.flush()?;
        }
        Ok(())
    }

    fn flush(&mut self) -> Result<()> {
        if self.rows.is_empty() {
            return Ok(());
        }
        let rows = &self.rows;
        let mut arrays: Vec<ArrayRef> = Vec::with_capacity(self.columns.len());
        for (k, c) in self.columns.iter().enumerate() {
            arrays.push(match kind(c) {
                Kind::Text => Arc::new(StringArray::from_iter_values(
                    rows.iter().map(|r| r[k].as_str()),
                )),
                Kind::Integer => Arc::new(Int64Array::from(
                    rows.iter()
                        .map(|r| {
                            r[k].parse::<i64>()
                                .with_context(|| format!("column {c}: `{}`", r[k]))
                        })
                        .collect::<Result<Vec<_>>>()?,
                )),
                Kind::Number => Arc::new(Float64Array::from(
                    rows.iter()
                        .map(|r| {
                            if r[k].is_empty() {
                                Ok(None)
                            } else {
                                r[k].parse::<f64>()
                                    .map(Some)
                                    .with_context(|| format!("column {c}: `{}`", r[k]))
                            }
                        })
                        .collect::<Result<Vec<_>>>()?,
                )),
            });
        }
        let batch = RecordBatch::try_new(self.schema.clone(), arrays)?;
        self.writer.write(&batch)?;
        self.rows.clear();
        Ok(())
    }

    /// Completes the file and moves it into place.
    pub fn commit(mut self) -> Result<()> {
        self.flush()?;
        self.writer.close()?;
        self.target.commit()
    }
}

/// A Parquet results file read batch by batch.
pub struct Reader {
    batches: ParquetRecordBatchReader,
    batch: Option<RecordBatch>,
    row: usize,
    name: String,
}

/// `f()`, with a panic of the Parquet reader (it has some on malformed metadata) turned into
/// an error naming the file, and its message kept off standard error.
fn guarded<T>(name: &str, f: impl FnOnce() -> Result<T>) -> Result<T> {
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(f));
    std::panic::set_hook(hook);
    match r {
        Ok(r) => r,
        Err(_) => {
            anyhow::bail!("{name}: not a valid Parquet file (its metadata or data are damaged)")
        }
    }
}

/// The header of the Parquet file at `path` and a reader of its records.
pub fn open(path: &Path) -> Result<(Header, Reader)> {
    guarded(&path.display().to_string(), || open_unguarded(path))
}

fn open_unguarded(path: &Path) -> Result<(Header, Reader)> {
    let name = path.display().to_string();
    let file = std::fs::File::open(path).with_context(|| format!("{name}: cannot open"))?;
    let builder = ParquetRecordBatchReaderBuilder::try_new(file)
        .with_context(|| format!("{name}: not Parquet"))?;
    let kv: BTreeMap<String, String> = builder
        .metadata()
        .file_metadata()
        .key_value_metadata()
        .map(|v| {
            v.iter()
                .map(|k| (k.key.clone(), k.value.clone().unwrap_or_default()))
                .collect()
        })
        .unwrap_or_default();
    let bad = |k: &str| anyhow::anyhow!("{name}: not a hydrostrut sweep file (no valid {k})");
    let get = |k: &str| kv.get(k).ok_or_else(|| bad(k));
    let (k, n) = get("hydrostrut.shard")?
        .split_once('/')
        .ok_or_else(|| bad("hydrostrut.shard"))?;
    let header = Header {
        id: u64::from_str_radix(get("hydrostrut.sweep")?, 16)
            .map_err(|_| bad("hydrostrut.sweep"))?,
        runs: get("hydrostrut.runs")?
            .parse()
            .map_err(|_| bad("hydrostrut.runs"))?,
        shard: (
            k.parse().map_err(|_| bad("hydrostrut.shard"))?,
            n.parse().map_err(|_| bad("hydrostrut.shard"))?,
        ),
        columns: builder
            .schema()
            .fields()
            .iter()
            .map(|f| f.name().clone())
            .collect(),
    };
    header.check(&name)?;
    let batches = builder.with_batch_size(ROWS).build()?;
    Ok((
        header,
        Reader {
            batches,
            batch: None,
            row: 0,
            name,
        },
    ))
}

impl Reader {
    fn cells(&self, batch: &RecordBatch, row: usize) -> Result<Vec<String>> {
        let mut rec = Vec::with_capacity(batch.num_columns());
        for col in batch.columns() {
            let a = col.as_any();
            rec.push(if col.is_null(row) {
                String::new()
            } else if let Some(s) = a.downcast_ref::<StringArray>() {
                s.value(row).to_string()
            } else if let Some(s) = a.downcast_ref::<LargeStringArray>() {
                s.value(row).to_string()
            } else if let Some(i) = a.downcast_ref::<Int64Array>() {
                i.value(row).to_string()
            } else if let Some(f) = a.downcast_ref::<Float64Array>() {
                super::table::num(f.value(row))
            } else {
                anyhow::bail!("{}: a column of type {:?}", self.name, col.data_type())
            });
        }
        Ok(rec)
    }
}

impl Iterator for Reader {
    type Item = Result<Vec<String>>;

    fn next(&mut self) -> Option<Self::Item> {
        loop {
            if let Some(b) = &self.batch {
                if self.row < b.num_rows() {
                    self.row += 1;
                    return Some(self.cells(b, self.row - 1));
                }
            }
            let name = self.name.clone();
            let batches = &mut self.batches;
            let next = guarded(&name, || Ok(batches.next()));
            let next = match next {
                Ok(n) => n?,
                Err(e) => return Some(Err(e)),
            };
            match next {
                Ok(b) => {
                    self.batch = Some(b);
                    self.row = 0;
                }
                Err(e) => return Some(Err(anyhow::anyhow!("{}: {e}", self.name))),
            }
        }
    }
}
