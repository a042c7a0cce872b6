//! Means of a sweep's results by groups: the runs that share the values of the `--by` columns
//! (factors, road, speed, seed, controller) are one group, and each metric is averaged over
//! the group's successful runs that have it (failed runs are counted, not averaged; a metric a
//! run does not have, the lane change's cones on a straight run, is left out of its mean). Groups in ascending
//! order of their values (numbers by value, text by name), printed as a Markdown table with
//! the file's SI units in the column names.

use super::records::open;
use super::table::{kind, num, Kind};
use anyhow::{bail, Result};
use clap::Args;
use std::cmp::Ordering;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// `hydrostrut sweep summary`.
#[derive(Args, Debug)]
pub struct SummaryArgs {
    /// A sweep's results, `.csv` or `.parquet`.
    #[arg(long)]
    results: PathBuf,
    /// The columns whose values make a group, comma-separated (e.g. `controller,road`).
    #[arg(long, value_delimiter = ',', required = true)]
    by: Vec<String>,
    /// The columns to average, comma-separated (default: every value column after `error`).
    #[arg(long, value_delimiter = ',')]
    metrics: Vec<String>,
}

/// The most groups held (each a few words a metric).
pub const MAX_GROUPS: usize = 1_000_000;

/// One column's value in a group's key: ordered as numbers where it is one.
#[derive(Debug, Clone, PartialEq)]
enum Key {
    Number(f64),
    Text(String),
}

impl Eq for Key {}

impl PartialOrd for Key {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Key {
    fn cmp(&self, other: &Self) -> Ordering {
        match (self, other) {
            (Key::Number(a), Key::Number(b)) => a.total_cmp(b),
            (Key::Text(a), Key::Text(b)) => a.cmp(b),
            (Key::Number(_), Key::Text(_)) => Ordering::Less,
            (Key::Text(_), Key::Number(_)) => Ordering::Greater,
        }
    }
}

impl std::fmt::Display for Key {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Key::Number(x) => f.write_str(&num(*x)),
            Key::Text(s) => f.write_str(s),
        }
    }
}

/// The sums of a group.
struct Group {
    sums: Vec<f64>,
    counts: Vec<usize>,
    ok: usize,
    failed: usize,
}

/// `x` to four significant digits, as a table shows it.
fn four(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let e = x.abs().log10().floor() as i32;
    if (-3..6).contains(&e) {
        format!("{:.*}", (3 - e).max(0) as usize, x)
    } else {
        format!("{x:.3e}")
    }
}

pub fn run(a: SummaryArgs) -> Result<()> {
    let source = a.results.display().to_string();
    let records = open(&a.results)?;
    let cols = records.header().columns.clone();
    let col = |name: &str| {
        cols.iter().position(|c| c == name).ok_or_else(|| {
            anyhow::anyhow!("{source}: no column `{name}` (it has {})", cols.join(", "))
        })
    };
    let status = col("status")?;
    let error = col("error")?;
    let by = a.by.iter().map(|b| col(b)).collect::<Result<Vec<_>>>()?;
    if let Some(&b) = by.iter().find(|&&b| b == status || b == error || b == 0) {
        bail!(
            "--by {}: group by factors, road, speed_kmh, seed, manoeuvre, controller or design",
            cols[b]
        );
    }
    let metrics: Vec<usize> = if a.metrics.is_empty() {
        (error + 1..cols.len()).collect()
    } else {
        a.metrics.iter().map(|m| col(m)).collect::<Result<_>>()?
    };
    if let Some(&m) = metrics.iter().find(|&&m| kind(&cols[m]) != Kind::Number) {
        bail!("--metrics {}: not a column of numbers", cols[m]);
    }
    let mut groups: BTreeMap<Vec<Key>, Group> = BTreeMap::new();
    for r in records {
        let (_, rec) = r?;
        let key: Vec<Key> = by
            .iter()
            .map(|&b| match rec[b].parse::<f64>() {
                Ok(x) if kind(&cols[b]) != Kind::Text => Key::Number(x),
                _ => Key::Text(rec[b].clone()),
            })
            .collect();
        if !groups.contains_key(&key) && groups.len() == MAX_GROUPS {
            bail!("{source}: more than {MAX_GROUPS} groups: group by fewer columns");
        }
        let g = groups.entry(key).or_insert_with(|| Group {
            sums: vec![0.0; metrics.len()],
            counts: vec![0; metrics.len()],
            ok: 0,
            failed: 0,
        });
        if rec[status] != "ok" {
            g.failed += 1;
            continue;
        }
        g.ok += 1;
        for (k, &m) in metrics.iter().enumerate() {
            if let Ok(x) = rec[m].parse::<f64>() {
                g.sums[k] += x;
                g.counts[k] += 1;
            }
        }
    }
    let mut head: Vec<&str> = by.iter().map(|&b| cols[b].as_str()).collect();
    head.push("runs");
    head.push("failed");
    head.extend(metrics.iter().map(|&m| cols[m].as_str()));
    say!("| {} |", head.join(" | "));
    say!("|{}", "---|".repeat(head.len()));
    for (key, g) in &groups {
        let mut cells: Vec<String> = key.iter().map(Key::to_string).collect();
        cells.push(g.ok.to_string());
        cells.push(g.failed.to_string());
        for (s, &n) in g.sums.iter().zip(&g.counts) {
            cells.push(if n == 0 {
                String::new()
            } else {
                four(s / n as f64)
            });
        }
        say!("| {} |", cells.join(" | "));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_significant_digits() {
        assert_eq!(four(0.759_04), "0.7590");
        assert_eq!(four(1.5924), "1.592");
        assert_eq!(four(0.017_44), "0.01744");
        assert_eq!(four(5_389_123.0), "5.389e6");
        assert_eq!(four(364.21), "364.2");
        assert_eq!(four(-0.0012345), "-0.001234");
        assert_eq!(four(0.0), "0");
    }

    #[test]
    fn numbers_order_before_text_and_by_value() {
        let mut k = [
            Key::Text("b".into()),
            Key::Number(10.0),
            Key::Number(9.5),
            Key::Text("a".into()),
        ];
        k.sort();
        assert_eq!(k.map(|k| k.to_string()), ["9.5", "10", "a", "b"]);
    }
}
