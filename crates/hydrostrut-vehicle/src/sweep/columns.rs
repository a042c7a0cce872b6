//! A sweep's columns: the metrics of a run by name (a summary's JSON walked, nested names
//! joined with a dot, array elements by index: `corners.0.weighted_rms_m_s2`), the names every
//! run of a model can give, and a row as typed cells in the one column order the command line,
//! the journal and Python share.

use super::spec::ModelKind;
use super::SweepRow;

/// The columns holding text.
pub const TEXT_COLUMNS: [&str; 5] = ["road", "manoeuvre", "controller", "status", "error"];
/// The columns holding whole numbers.
pub const INTEGER_COLUMNS: [&str; 3] = ["run", "design", "seed"];

/// Every scalar of a serialised summary by its name, in its JSON order; a flag counts as 1 or
/// 0, a value a run does not have (null) as NaN; text is not a measure and is left out.
pub fn values(v: &serde_json::Value) -> Vec<(String, f64)> {
    fn walk(prefix: &str, v: &serde_json::Value, out: &mut Vec<(String, f64)>) {
        let name = |k: &str| {
            if prefix.is_empty() {
                k.to_string()
            } else {
                format!("{prefix}.{k}")
            }
        };
        match v {
            serde_json::Value::Object(map) => {
                for (k, x) in map {
                    walk(&name(k), x, out);
                }
            }
            serde_json::Value::Array(items) => {
                for (k, x) in items.iter().enumerate() {
                    walk(&name(&k.to_string()), x, out);
                }
            }
            serde_json::Value::Bool(b) => out.push((prefix.to_string(), f64::from(u8::from(*b)))),
            // a name, not a measure
            serde_json::Value::String(_) => {}
            other => out.push((prefix.to_string(), other.as_f64().unwrap_or(f64::NAN))),
        }
    }
    let mut out = Vec::new();
    walk("", v, &mut out);
    out
}

/// Every scalar metric of a quarter-car run by its name (nested with a dot), in `metrics.json`
/// order.
pub fn metric_values(m: &crate::metrics::Metrics) -> Vec<(String, f64)> {
    values(&serde_json::to_value(m).unwrap_or_default())
}

/// Every metric name a run of `model` gives, with the parts of the manoeuvres `manoeuvres`.
pub fn metric_names(model: ModelKind, manoeuvres: &[&str]) -> Vec<String> {
    let v = match model {
        ModelKind::Quarter => {
            serde_json::to_value(crate::metrics::MetricsAccount::new(1e-3, 1.0, 0.0).metrics())
        }
        ModelKind::Full => {
            serde_json::to_value(crate::full::run::FullSummary::template(manoeuvres))
        }
    };
    values(&v.unwrap_or_default())
        .into_iter()
        .map(|(k, _)| k)
        .collect()
}

/// One cell of a row.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell<'a> {
    /// A whole number.
    Integer(u64),
    /// A number (NaN where a failed run has none).
    Number(f64),
    /// Text.
    Text(&'a str),
}

impl SweepRow {
    /// The row's cells in the order of [`super::Sweep::columns`]: run, design, the factors,
    /// road, speed_kmh, seed, the manoeuvre (full vehicle), controller, status, error, the
    /// levelled charge pressures, the metrics.
    pub fn cells(&self) -> Vec<Cell<'_>> {
        let mut c = vec![
            Cell::Integer(self.run as u64),
            Cell::Integer(self.design as u64),
        ];
        c.extend(self.factors.iter().map(|&x| Cell::Number(x)));
        c.push(Cell::Text(&self.road));
        c.push(Cell::Number(self.speed_kmh));
        c.push(Cell::Integer(self.seed));
        if let Some(m) = &self.manoeuvre {
            c.push(Cell::Text(m));
        }
        c.push(Cell::Text(&self.controller));
        c.push(Cell::Text(if self.error.is_some() {
            "failed"
        } else {
            "ok"
        }));
        c.push(Cell::Text(self.error.as_deref().unwrap_or_default()));
        c.extend(self.charge_pressure_pa.iter().map(|&x| Cell::Number(x)));
        c.extend(self.metrics.iter().map(|&x| Cell::Number(x)));
        c
    }
}
