//! Input series from tables: the columns an input CSV (or a recording) carries.

use crate::error::DataError;
use crate::input::{
    central_velocity, one_sided_velocity, velocity_from_displacement, InputSeries, StrutInput,
};
use crate::table::Table;

impl InputSeries {
    /// Required columns of an input table.
    pub const REQUIRED: [&'static str; 3] = ["time_s", "displacement_m", "current_1_a"];
    /// Optional columns of an input table.
    pub const OPTIONAL: [&'static str; 2] = ["velocity_m_s", "current_2_a"];

    /// Reads a series from a table with at least `time_s, displacement_m, current_1_a` and
    /// optionally `velocity_m_s, current_2_a`. `time_s` must increase strictly.
    pub fn from_table(t: &Table) -> Result<Self, DataError> {
        t.require_rows(2)?;
        t.require_increasing("time_s")?;
        let col = |n: &str| t.column(n).map(|c| c.to_vec());
        let time_s = col("time_s").unwrap_or_default();
        let displacement_m = col("displacement_m").unwrap_or_default();
        let velocity_given = t.column("velocity_m_s").is_some();
        let velocity_m_s = col("velocity_m_s")
            .unwrap_or_else(|| velocity_from_displacement(&time_s, &displacement_m));
        let current_2_given = t.column("current_2_a").is_some();
        let n = time_s.len();
        Ok(Self {
            current_1_a: col("current_1_a").unwrap_or_default(),
            current_2_a: col("current_2_a").unwrap_or_else(|| vec![0.0; n]),
            time_s,
            displacement_m,
            velocity_m_s,
            velocity_given,
            current_2_given,
        })
    }

    /// Reads a series from CSV text.
    pub fn from_csv(text: &str, source: &str) -> Result<Self, DataError> {
        let t = Table::read(text.as_bytes(), source, &Self::REQUIRED, &Self::OPTIONAL)?;
        Self::from_table(&t)
    }
}

/// One sample of an input stream: its time, the step input there, and its line in the file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Sample time, s.
    pub time_s: f64,
    /// The input at that time.
    pub input: StrutInput,
    /// Line of the sample in the file.
    pub line: usize,
}

/// An input CSV read sample by sample in constant memory (the columns of
/// [`InputSeries::from_table`]); the velocity, when not given, by the same differences as
/// [`velocity_from_displacement`], from one sample of look-ahead.
pub struct InputStream<R: std::io::Read> {
    rows: super::table::Rows<R>,
    velocity_given: bool,
    current_2_given: bool,
    /// Positions of `velocity_m_s` and `current_2_a` in a row, if given.
    velocity_at: Option<usize>,
    current_2_at: Option<usize>,
    /// The sample before the one to emit, the one to emit, and the one after it.
    window: [Option<Sample>; 3],
    started: bool,
}

impl<R: std::io::Read> InputStream<R> {
    /// Opens the stream; `source` names it in messages.
    pub fn new(reader: R, source: &str) -> Result<Self, DataError> {
        let rows = super::table::Rows::new(
            reader,
            source,
            &InputSeries::REQUIRED,
            &InputSeries::OPTIONAL,
        )?;
        let at = |n: &str| rows.names().iter().position(|c| c == n);
        let (velocity_at, current_2_at) = (at("velocity_m_s"), at("current_2_a"));
        Ok(Self {
            velocity_given: velocity_at.is_some(),
            current_2_given: current_2_at.is_some(),
            velocity_at,
            current_2_at,
            rows,
            window: [None; 3],
            started: false,
        })
    }

    /// Whether the file gives the velocity (else it is derived from the displacement).
    pub fn velocity_given(&self) -> bool {
        self.velocity_given
    }

    /// Whether the file gives valve 2's current.
    pub fn current_2_given(&self) -> bool {
        self.current_2_given
    }

    /// Bytes of the file read so far (for progress).
    pub fn bytes_read(&self) -> u64 {
        self.rows.bytes_read()
    }

    /// The next raw row as a sample (velocity as given, or 0 until derived).
    fn read(&mut self) -> Result<Option<Sample>, DataError> {
        let mut v = [0.0; 5];
        let Some(line) = self.rows.next_row(&mut v)? else {
            return Ok(None);
        };
        let time_s = v[0];
        if let Some(prev) = self.window[2].or(self.window[1]) {
            if time_s <= prev.time_s {
                return Err(DataError::NotIncreasing {
                    source_name: self.rows.source().to_string(),
                    row: line,
                    column: "time_s".into(),
                    value: time_s,
                    previous: prev.time_s,
                });
            }
        }
        Ok(Some(Sample {
            time_s,
            input: StrutInput {
                displacement_m: v[1],
                velocity_m_s: self.velocity_at.map_or(0.0, |k| v[k]),
                current_1_a: v[2],
                current_2_a: self.current_2_at.map_or(0.0, |k| v[k]),
            },
            line,
        }))
    }
}

impl<R: std::io::Read> Iterator for InputStream<R> {
    type Item = Result<Sample, DataError>;

    fn next(&mut self) -> Option<Self::Item> {
        let step = (|| -> Result<Option<Sample>, DataError> {
            if !self.started {
                self.started = true;
                self.window[1] = self.read()?;
                self.window[2] = self.read()?;
                if self.window[2].is_none() {
                    return Err(DataError::TooFewRows {
                        source_name: self.rows.source().to_string(),
                        rows: usize::from(self.window[1].is_some()),
                        needed: 2,
                    });
                }
            } else {
                self.window = [self.window[1], self.window[2], self.read()?];
            }
            let Some(mut s) = self.window[1] else {
                return Ok(None);
            };
            if !self.velocity_given {
                let point = |s: &Sample| (s.time_s, s.input.displacement_m);
                let here = point(&s);
                s.input.velocity_m_s = match (self.window[0], self.window[2]) {
                    (Some(a), Some(b)) => central_velocity(point(&a), here, point(&b)),
                    (None, Some(b)) => one_sided_velocity(here, point(&b)),
                    (Some(a), None) => one_sided_velocity(point(&a), here),
                    (None, None) => 0.0,
                };
            }
            Ok(Some(s))
        })();
        match step {
            Ok(Some(s)) => Some(Ok(s)),
            Ok(None) => None,
            Err(e) => {
                self.window = [None; 3];
                Some(Err(e))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stream_derives_the_velocity_of_the_whole_series() {
        // a non-uniform grid, no velocity column
        let t: Vec<f64> = (0..50)
            .map(|k| 0.01 * k as f64 + 1e-4 * (k * k) as f64)
            .collect();
        let x: Vec<f64> = t.iter().map(|t| (3.0 * t).sin() * 0.02).collect();
        let mut csv = String::from("time_s,displacement_m,current_1_a\n");
        for (t, x) in t.iter().zip(&x) {
            csv.push_str(&format!("{t},{x},0.3\n"));
        }
        let whole = velocity_from_displacement(&t, &x);
        let streamed: Vec<f64> = InputStream::new(csv.as_bytes(), "s.csv")
            .unwrap()
            .map(|s| s.unwrap().input.velocity_m_s)
            .collect();
        assert_eq!(streamed, whole);
        // time that does not increase is named by its line
        let bad = "time_s,displacement_m,current_1_a\n0,0,0\n0.1,0,0\n0.1,0,0\n";
        let e = InputStream::new(bad.as_bytes(), "b.csv")
            .unwrap()
            .find_map(Result::err)
            .unwrap();
        assert!(e.to_string().contains("b.csv: row 4"), "{e}");
    }
}
