//! The sweep specification (TOML): the base configurations, the factors by their names in the
//! one parameter table, the design over them (a full grid, or a Latin hypercube of N points
//! with a seed), the roads, speeds, seeds and controllers every design is run on, and the
//! metrics to keep.
//!
//! ```toml
//! model = "quarter"              # or "full": the whole vehicle, ride and handling in one study
//! vehicle = "defender.toml"      # optional, relative to the spec (default: the Defender corner,
//!                                # or the whole Defender 110 with `model = "full"`)
//! strut = "4s4cvd.toml"          # optional (default: the full layout)
//! metrics = ["weighted_rms_m_s2", "dynamic_tyre_load_ratio", "travel_m.rms"]   # default: all
//!
//! [run]
//! duration_s = 60.0
//! roads = ["iso:B", "iso:C", "iso:D"]
//! speeds_kmh = [20.0, 40.0, 60.0]
//! seeds = [1, 2, 3]
//! controllers = ["passive", "skyhook"]    # default: the vehicle's
//! manoeuvres = ["none"]          # the full vehicle: also "dlc", "step-steer", "circle", "circle-radius"
//!
//! [design]
//! kind = "grid"                  # or "lhs" with points = N and seed = S
//!
//! [[factor]]
//! name = "accumulators.total_volume_m3"
//! range = [0.15e-3, 0.5e-3]
//! steps = 4
//!
//! [[factor]]
//! name = "controller.low_current_a"
//! values = [0.0, 0.6]
//! ```
//!
//! Factor names are `section.key` of the vehicle's or the strut's parameter table, or the two
//! derived ones `accumulators.total_volume_m3` (both charge volumes scaled to this total, their
//! ratio kept) and `accumulators.split_1` (the share of the total in accumulator 1).
//!
//! With `model = "full"` the vehicle file is a full-vehicle configuration (`hydrostrut vehicle
//! config --model full`), every factor is one of its sections' or the strut's (the strut at
//! every corner), each run also drives one of `run.manoeuvres` (with their default options:
//! the ISO 3888-1 lane change, a 60 deg ISO 7401 step steer, the ISO 4138 ramp at 5 deg/s), and
//! the metrics are the full summary's (`corners.0.weighted_rms_m_s2`, `driver_seat.vector_sum_m_s2`,
//! `roll_rad.max`, `manoeuvre.lane_change.cones_hit`, ...), so that one study sweeps ride and
//! handling together.

use serde::Deserialize;

/// How the design points are chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum DesignKind {
    /// Every combination of the factors' levels.
    #[default]
    Grid,
    /// A Latin hypercube of `points` points.
    Lhs,
}

/// The design section.
#[derive(Debug, Clone, PartialEq, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct DesignSection {
    /// Grid or Latin hypercube.
    #[serde(default)]
    pub kind: DesignKind,
    /// Points of a Latin hypercube.
    #[serde(default)]
    pub points: usize,
    /// Seed of a Latin hypercube.
    #[serde(default)]
    pub seed: u64,
}

/// One factor: its levels as a list, or a range (with `steps` levels on a grid; sampled
/// uniformly, or log-uniformly with `log = true`, in a hypercube).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Factor {
    /// `section.key` in the parameter table, or a derived name.
    pub name: String,
    /// The levels.
    #[serde(default)]
    pub values: Option<Vec<f64>>,
    /// The range `[low, high]` (exactly two values).
    #[serde(default, deserialize_with = "pair")]
    pub range: Option<[f64; 2]>,
    /// Levels of a range on a grid.
    #[serde(default)]
    pub steps: Option<usize>,
    /// Logarithmic spacing of a range.
    #[serde(default)]
    pub log: bool,
}

/// Which vehicle a sweep runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ModelKind {
    /// The quarter car (one corner).
    #[default]
    Quarter,
    /// The full vehicle (a strut at each corner, two tracks, steered).
    Full,
}

/// What every design point is run on.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunSection {
    /// Simulated time of each run, s.
    pub duration_s: f64,
    /// Roads (`iso:C`, `flat`): the seed comes from `seeds`.
    pub roads: Vec<String>,
    /// Speeds, km/h.
    pub speeds_kmh: Vec<f64>,
    /// Road seeds.
    #[serde(default = "one_seed")]
    pub seeds: Vec<u64>,
    /// Controllers (empty: the vehicle's).
    #[serde(default)]
    pub controllers: Vec<String>,
    /// Events on every road (`bump:START,HEIGHT,LENGTH`; the full vehicle: `left:` or
    /// `right:` before it puts it under one side's wheels only).
    #[serde(default)]
    pub events: Vec<String>,
    /// Manoeuvres of the full vehicle (`none`, `dlc`, `step-steer`, `circle`).
    #[serde(default = "no_manoeuvre")]
    pub manoeuvres: Vec<String>,
}

fn no_manoeuvre() -> Vec<String> {
    vec!["none".into()]
}

fn one_seed() -> Vec<u64> {
    vec![1]
}

/// A sweep specification.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSpec {
    /// The vehicle model.
    #[serde(default)]
    pub model: ModelKind,
    /// Vehicle TOML, relative to the spec (read by the front end).
    #[serde(default)]
    pub vehicle: Option<String>,
    /// Strut TOML, relative to the spec (read by the front end).
    #[serde(default)]
    pub strut: Option<String>,
    /// Metrics to keep (names as in `metrics.json`, nested ones with a dot); empty: all.
    #[serde(default)]
    pub metrics: Vec<String>,
    /// The runs.
    pub run: RunSection,
    /// The design.
    #[serde(default)]
    pub design: DesignSection,
    /// The factors.
    #[serde(default, rename = "factor")]
    pub factors: Vec<Factor>,
}

/// A range of exactly two values (serde's fixed-size arrays ignore the elements past the
/// second, so `[0, 0.3, 0.6]` would lose its last value silently).
fn pair<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<[f64; 2]>, D::Error> {
    let v: Option<Vec<f64>> = Option::deserialize(d)?;
    match v {
        None => Ok(None),
        Some(v) if v.len() == 2 => Ok(Some([v[0], v[1]])),
        Some(v) => Err(serde::de::Error::custom(format!(
            "a range is [low, high], two values, not {} ({v:?}): list levels as `values`",
            v.len()
        ))),
    }
}

/// Parses a specification; `source` names it in messages. A factor named twice is refused
/// (its columns would repeat).
pub fn parse(text: &str, source: &str) -> Result<SweepSpec, String> {
    let spec: SweepSpec =
        toml::from_str(text).map_err(|e| format!("{source}: {}", e.to_string().trim_end()))?;
    for (k, f) in spec.factors.iter().enumerate() {
        if spec.factors[..k].iter().any(|g| g.name == f.name) {
            return Err(format!(
                "{source}: factor `{}` is named twice: each factor once",
                f.name
            ));
        }
    }
    Ok(spec)
}
