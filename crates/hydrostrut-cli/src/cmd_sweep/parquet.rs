//! Results as Parquet (Apache Arrow types: run, design and seed as integers, the texts as
//! strings, every other column as float64), with the sweep's identity, run count and shard in
//! the file's key-value metadata; read back into the same records as the CSV's, so that merge
//! and the Pareto fronts take either.

use super::table::Header;
use crate::output::PathOutput;
use anyhow::{Context, Result};
use arrow_array::{Array, ArrayRef, Float64Array, Int64Array, RecordBatch, StringArray};
use arrow_schema::{DataType, Field, Schema};
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use parquet::arrow::ArrowWriter;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;

const TEXT: [&str; 4] = ["road", "controller", "status", "error"];
const INTEGER: [&str; 3] = ["run", "design", "seed"];

fn kind(name: &str) -> DataType {
    if TEXT.contains(&name) {
        DataType::Utf8
    } else if INTEGER.contains(&name) {
        DataType::Int64
    } else {
        DataType::Float64
    }
}

/// Whether `path` names a Parquet file.
pub fn is_parquet(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("parquet"))
}

/// Writes the records (in the given order) to `out`.
pub fn write<'a>(
    out: &Path,
    header: &Header,
    records: impl Iterator<Item = &'a Vec<String>>,
) -> Result<()> {
    let records: Vec<&Vec<String>> = records.collect();
    let fields: Vec<Field> = header
        .columns
        .iter()
        .map(|c| Field::new(c, kind(c), !INTEGER.contains(&c.as_str())))
        .collect();
    let schema = Arc::new(Schema::new(fields));
    let mut columns: Vec<ArrayRef> = Vec::new();
    for (k, c) in header.columns.iter().enumerate() {
        let cell = |r: &&Vec<String>| r[k].clone();
        columns.push(match kind(c) {
            DataType::Utf8 => Arc::new(StringArray::from(
                records.iter().map(cell).collect::<Vec<_>>(),
            )),
            DataType::Int64 => Arc::new(Int64Array::from(
                records
                    .iter()
                    .map(|r| {
                        r[k].parse::<i64>()
                            .with_context(|| format!("column {c}: `{}`", r[k]))
                    })
                    .collect::<Result<Vec<_>>>()?,
            )),
            _ => Arc::new(Float64Array::from(
                records
                    .iter()
                    .map(|r| r[k].parse::<f64>().unwrap_or(f64::NAN))
                    .collect::<Vec<_>>(),
            )),
        });
    }
    let batch = RecordBatch::try_new(schema.clone(), columns)?;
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
        .build();
    let target = PathOutput::create(out)?;
    {
        let file = std::fs::File::create(target.path())
            .with_context(|| format!("{}: cannot create", out.display()))?;
        let mut w = ArrowWriter::try_new(file, schema, Some(props))?;
        w.write(&batch)?;
        w.close()?;
    }
    target.commit()
}

/// The records of a Parquet results file, by run, as text fields equal to the CSV's.
pub fn read(path: &Path) -> Result<(Header, BTreeMap<usize, Vec<String>>)> {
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
    let get = |k: &str| {
        kv.get(k)
            .with_context(|| format!("{name}: not a hydrostrut sweep file (no {k})"))
    };
    let (k, n) = get("hydrostrut.shard")?.split_once('/').context("shard")?;
    let header = Header {
        id: u64::from_str_radix(get("hydrostrut.sweep")?, 16)?,
        runs: get("hydrostrut.runs")?.parse()?,
        shard: (k.parse()?, n.parse()?),
        columns: builder
            .schema()
            .fields()
            .iter()
            .map(|f| f.name().clone())
            .collect(),
    };
    let mut out = BTreeMap::new();
    for batch in builder.build()? {
        let batch = batch?;
        for row in 0..batch.num_rows() {
            let mut rec = Vec::with_capacity(batch.num_columns());
            for col in batch.columns() {
                let a = col.as_any();
                rec.push(if let Some(s) = a.downcast_ref::<StringArray>() {
                    s.value(row).to_string()
                } else if let Some(i) = a.downcast_ref::<Int64Array>() {
                    i.value(row).to_string()
                } else if let Some(f) = a.downcast_ref::<Float64Array>() {
                    super::table::num(f.value(row))
                } else {
                    anyhow::bail!("{name}: a column of type {:?}", col.data_type())
                });
            }
            out.insert(rec[0].parse::<usize>()?, rec);
        }
    }
    Ok((header, out))
}
