//! The static equilibrium at the start of a run: the strut at rest, every valve open and the
//! gas at ambient temperature, carries the corner's sprung weight through the motion ratio,
//!
//! ```text
//! F(x_static) = -M g / r
//! ```
//!
//! as a hydropneumatic strut is specified: by default the charge pressures (their ratio kept)
//! are solved so that `x_static` is the configured ride height; by oil volume, the charge is
//! kept and oil added (or taken) so that the gas carries the load at ride height, which shifts
//! the strut's displacement against the vehicle's by `dx = -dV_oil / A`; or the configuration is
//! kept and the corner settles where it may. Each root by Brent's method on the monotone
//! static force.

use crate::error::VehicleError;
use crate::params::Leveling;
use crate::quarter_car::CornerData;
use hydrostrut::solve::{brent, BrentOptions};
use hydrostrut::strut::{StepOutput, Strut, StrutInput, StrutModel, StrutParams};
use serde::Serialize;

/// Where and how the corner rests.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LevelReport {
    /// How it was levelled.
    pub leveling: String,
    /// The load the strut carries, `M g / r`, N.
    pub load_n: f64,
    /// The strut's static force, N (negative).
    pub static_force_n: f64,
    /// Charge pressure of each accumulator, Pa (absolute).
    pub charge_pressure_pa: Vec<f64>,
    /// Static gas pressure of each accumulator, Pa.
    pub gas_pressure_pa: Vec<f64>,
    /// Static gas volume of each accumulator, m3.
    pub gas_volume_m3: Vec<f64>,
    /// The strut's own displacement at rest, m.
    pub strut_displacement_m: f64,
    /// The vehicle's ride height (strut displacement at rest in vehicle terms), m.
    pub ride_height_m: f64,
    /// Oil added to the configured fill, m3 (levelling by oil volume).
    pub oil_added_m3: f64,
}

/// A levelled corner: the strut as built for it, the corner's data (ride height and stops
/// where it rests), the displacement offset of the oil levelling, and the report.
#[derive(Debug, Clone)]
pub struct Leveled {
    /// The strut.
    pub strut: Strut,
    /// The corner, its ride height where it rests.
    pub data: CornerData,
    /// Element displacement minus vehicle displacement, m.
    pub offset_m: f64,
    /// What the levelling found.
    pub report: LevelReport,
}

/// The strut's outputs at rest at `x_m` with every valve open.
pub fn at_rest(strut: &Strut, x_m: f64) -> Result<StepOutput, hydrostrut::StepError> {
    let c = crate::valves::Valves::open_at(strut, 0.0);
    let input = StrutInput {
        displacement_m: x_m,
        velocity_m_s: 0.0,
        current_1_a: c[0],
        current_2_a: c[1],
    };
    Ok(StrutModel::start(strut, 0.0, &input)?.1)
}

/// The strut with every charge pressure times `scale` (their ratio kept); a circuit with a
/// coil spring (the passive baseline) has its coil's preload scaled instead, its damper's gas
/// charge kept.
fn with_charge(p: &StrutParams, scale: f64) -> StrutParams {
    let mut q = p.clone();
    match &mut q.circuit {
        Some(c) => match &mut c.coil {
            Some(coil) => coil.preload_n *= scale,
            None => {
                for b in &mut c.branches {
                    b.accumulator.charge_pressure_pa *= scale;
                }
            }
        },
        None => {
            for b in &mut q.branches {
                b.accumulator.charge_pressure_pa *= scale;
            }
        }
    }
    q
}

/// The charge pressures `with_charge` scales (a coil's preload: none).
fn pressures(params: &StrutParams) -> Vec<f64> {
    match &params.circuit {
        Some(c) if c.coil.is_some() => Vec::new(),
        Some(c) => c
            .branches
            .iter()
            .map(|b| b.accumulator.charge_pressure_pa)
            .collect(),
        None => params
            .branches
            .iter()
            .map(|b| b.accumulator.charge_pressure_pa)
            .collect(),
    }
}

fn root(f: impl FnMut(f64) -> f64, a: f64, b: f64) -> Option<f64> {
    let opt = BrentOptions {
        xtol: 1e-12,
        max_iter: 200,
        ..BrentOptions::default()
    };
    brent(f, a, b, opt).ok().map(|r| r.x)
}

/// The factor on every charge pressure that puts the static position at `x_m`.
fn charge_scale(p: &StrutParams, x_m: f64, load_n: f64) -> Result<f64, VehicleError> {
    let p_atm = p.cylinder.atmospheric_pressure_pa;
    // the charges stay above the atmosphere (a coil's preload above zero)
    let lowest = pressures(p).into_iter().fold(f64::INFINITY, f64::min);
    let residual = |s: f64| -> f64 {
        Strut::new(with_charge(p, s))
            .ok()
            .and_then(|strut| at_rest(&strut, x_m).ok())
            .map_or(f64::NAN, |o| o.force_n + load_n)
    };
    let lo = if lowest.is_finite() {
        1.000_001 * p_atm / lowest
    } else {
        1e-9
    };
    let f_lo = residual(lo);
    if f_lo.is_nan() {
        return Err(VehicleError::Level(format!(
            "the strut cannot rest at displacement {x_m} m (the gas volume runs out before it): raise the ride height"
        )));
    }
    if f_lo < 0.0 {
        return Err(VehicleError::Level(format!(
            "at {x_m} m the strut carries more than the load of {load_n:.1} N even charged to the atmosphere's pressure: raise the ride height"
        )));
    }
    let mut hi = 1.0_f64.max(2.0 * lo);
    let mut k = 0;
    while residual(hi) >= 0.0 {
        hi *= 2.0;
        k += 1;
        if k > 40 {
            return Err(VehicleError::Level(format!(
                "no charge pressure carries {load_n:.1} N at {x_m} m"
            )));
        }
    }
    root(residual, lo, hi)
        .ok_or_else(|| VehicleError::Level(format!("no charge pressure found for {x_m} m")))
}

/// The displacement in `[lo, hi]` where `strut` carries `load_n` at rest.
fn settle(strut: &Strut, lo: f64, hi: f64, load_n: f64) -> Option<f64> {
    let f = |x: f64| at_rest(strut, x).map_or(f64::NAN, |o| o.force_n + load_n);
    let (a, b) = (f(lo), f(hi));
    (a <= 0.0 && b >= 0.0).then(|| root(f, lo, hi)).flatten()
}

/// Levels the corner `data` on a strut built from `params`, as `mode` says.
pub fn level(
    params: &StrutParams,
    data: CornerData,
    mode: Leveling,
) -> Result<Leveled, VehicleError> {
    let c = &data.corner;
    let load = c.sprung_mass_kg * c.gravity_m_s2 / c.motion_ratio;
    let ride = data.stroke.ride_height_m;
    let mut data = data;
    let needed =
        |params: &StrutParams| -> String {
            match charge_scale(params, ride, load) {
                Ok(s) => format!(
                "; it would need charge pressure(s) {:?} Pa to rest at the ride height {ride} m",
                pressures(&with_charge(params, s)).iter().map(|p| p.round()).collect::<Vec<_>>()
            ),
                Err(e) => format!("; {e}"),
            }
        };
    let (strut, x_strut, offset, name) = match mode {
        Leveling::ChargePressure => {
            let s = charge_scale(params, ride, load)?;
            (
                Strut::new(with_charge(params, s))?,
                ride,
                0.0,
                "charge_pressure",
            )
        }
        Leveling::Keep => {
            let strut = Strut::new(params.clone())?;
            let (lo, hi) = (
                ride - data.stroke.bump_travel_m,
                ride + data.stroke.rebound_travel_m,
            );
            let x = settle(&strut, lo, hi, load).ok_or_else(|| {
                VehicleError::Level(format!(
                    "the strut does not carry the load of {load:.1} N between its stops ({lo} to {hi} m){}",
                    needed(params)
                ))
            })?;
            // the stops stay where they are; the corner rests at x
            data.stroke.bump_travel_m -= ride - x;
            data.stroke.rebound_travel_m += ride - x;
            data.stroke.ride_height_m = x;
            (strut, x, 0.0, "keep")
        }
        Leveling::OilVolume => {
            let strut = Strut::new(params.clone())?;
            let volume: f64 = params
                .branches
                .iter()
                .map(|b| b.accumulator.charge_volume_m3)
                .sum();
            let lo = -0.999 * volume / strut.area_m2();
            let x = settle(&strut, lo, 10.0, load).ok_or_else(|| {
                VehicleError::Level(format!(
                    "no oil volume lets the strut carry {load:.1} N{}",
                    needed(params)
                ))
            })?;
            (strut, x, x - ride, "oil_volume")
        }
    };
    let rest =
        at_rest(&strut, x_strut).map_err(|error| VehicleError::Step { time_s: 0.0, error })?;
    let n = strut.accumulators();
    let report = LevelReport {
        leveling: name.into(),
        load_n: load,
        static_force_n: rest.force_n,
        charge_pressure_pa: (0..n)
            .map(|k| strut.accumulator(k).params().charge_pressure_pa)
            .collect(),
        // (the step's columns hold two accumulators)
        gas_pressure_pa: [rest.p_gas_1_pa, rest.p_gas_2_pa][..n.min(2)].to_vec(),
        gas_volume_m3: [rest.v_gas_1_m3, rest.v_gas_2_m3][..n.min(2)].to_vec(),
        strut_displacement_m: x_strut,
        ride_height_m: data.stroke.ride_height_m,
        // (+ 0.0: no levelling by oil reads 0, not -0)
        oil_added_m3: -strut.area_m2() * offset + 0.0,
    };
    Ok(Leveled {
        strut,
        data,
        offset_m: offset,
        report,
    })
}

impl Leveled {
    /// The quarter car on the levelled strut at step `dt_s`, and the report.
    pub fn into_car(self, dt_s: f64) -> (crate::quarter_car::QuarterCar<Strut>, LevelReport) {
        (
            crate::quarter_car::QuarterCar {
                element: self.strut,
                data: self.data,
                offset_m: self.offset_m,
                dt_s,
            },
            self.report,
        )
    }
}
