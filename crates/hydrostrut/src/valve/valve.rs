//! A valve of the strut: its map, its current response, and the convention that relates the
//! commanded current to the damping it gives.
//!
//! ## Convention
//! The paper's valve semantics are inconsistent (it calls V1 normally open and V2 normally
//! closed, yet characterises V2 with 0 A as the lowest damping and 1.5 A as blocking). hydrostrut
//! describes every valve by its **damping current** `i_d`, the current of the characterised
//! valve: `i_d = 0` is the lowest damping, damping rises with `i_d`, and at the blocking current
//! (`max_current_a`, 1.5 A) the valve blocks. The map is always read with `i_d`.
//!
//! - a **normally-open** valve has `i_d = i` (no current: lowest damping);
//! - a **normally-closed** valve has `i_d = max_current_a - i` (no current: blocked).
//!
//! The first-order response acts on `i_d` (closing = `i_d` rising, with the closing time
//! constant). A valve counts as blocked, passing no flow, once its effective `i_d` reaches
//! `blocking_threshold_a` (default 1.35 A, half-way between the highest characterised current,
//! 1.2 A, and the blocking current); below it the map holds its highest characterised curve.
//!
//! Fail-safe (the paper, Section 1): with every current at zero the normally-closed valve blocks
//! and the strut becomes a single-accumulator spring on the accumulator behind the normally-open
//! valve. hydrostrut's full layout puts the smaller accumulator there, so it is the stiffer spring.

use super::{BlowOff, CurrentResponse, MapSlice, ValveMap, ValveParams};
use crate::params::Parameters;

/// A valve at one damping current, from [`Valve::at`].
#[derive(Debug, Clone)]
pub struct ValveSlice<'a> {
    map: MapSlice<'a>,
    inv_area: f64,
    blow_off: Option<BlowOff>,
}

impl ValveSlice<'_> {
    /// Pressure drop, Pa, and its derivative with respect to the flow, Pa s/m3 (with the
    /// blow-off valve, when there is one).
    #[inline]
    pub fn pressure_drop_with_slope(&self, q_m3_s: f64) -> (f64, f64) {
        let valve = |q: f64| {
            let (p, s) = self.map.pressure_drop_with_slope(-q * self.inv_area);
            (p, -s * self.inv_area)
        };
        match &self.blow_off {
            None => valve(q_m3_s),
            Some(b) => b.drop_with_slope(q_m3_s, valve),
        }
    }

    /// Pressure drop, Pa, for a flow `q` (m3/s, positive into the accumulator).
    #[inline]
    pub fn pressure_drop(&self, q_m3_s: f64) -> f64 {
        match &self.blow_off {
            None => self.map.pressure_drop(-q_m3_s * self.inv_area),
            Some(_) => self.pressure_drop_with_slope(q_m3_s).0,
        }
    }
}
use crate::error::ConfigError;

/// Whether a valve passes flow with no current.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Normally {
    /// No current: lowest damping; `max_current_a`: blocked.
    Open,
    /// No current: blocked; `max_current_a`: lowest damping.
    Closed,
}

crate::choice_parameter!(Normally, ["open", "closed"]);

/// A valve: map, response and convention, for a strut of piston area `A`.
#[derive(Debug, Clone)]
pub struct Valve {
    map: ValveMap,
    params: ValveParams,
    response: CurrentResponse,
    area_m2: f64,
    blow_off: Option<BlowOff>,
}

impl Valve {
    /// Builds the valve; `section` names its configuration section in messages.
    pub fn new(
        map: ValveMap,
        params: ValveParams,
        area_m2: f64,
        section: &str,
    ) -> Result<Self, ConfigError> {
        params.validate(section)?;
        let keys = ValveParams::KEYS;
        let name = |key: &str| crate::params::qualified(section, key);
        let (lo, hi) = map.current_range();
        if lo < 0.0 || hi > params.max_current_a {
            return Err(ConfigError::Other(format!(
                "{}: valve map currents {lo}..{hi} A exceed {} = {} A",
                map.source(),
                name(keys.max_current_a),
                params.max_current_a
            )));
        }
        let t = params.blocking_threshold_a;
        if !(t > hi && t <= params.max_current_a) {
            return Err(ConfigError::Invalid {
                name: name(keys.blocking_threshold_a),
                value: t,
                unit: "A",
                reason: format!(
                    "must lie above the highest characterised current {hi} A and at most {} = {} A",
                    name(keys.max_current_a),
                    params.max_current_a
                ),
            });
        }
        let blow_off = (params.blow_off_pressure_pa > 0.0).then_some(BlowOff {
            cracking_pa: params.blow_off_pressure_pa,
            gain_m3_s_pa: params.blow_off_gain_m3_s_pa,
        });
        Ok(Self {
            map,
            response: CurrentResponse {
                closing_time_constant_s: params.closing_time_constant_s,
                opening_time_constant_s: params.opening_time_constant_s,
            },
            params,
            area_m2,
            blow_off,
        })
    }

    /// What is doubtful but usable about the map, one message each, for a valve in section
    /// `section` of a strut that uses the drop at the piston velocity directly (no flow split):
    /// a drop that rises with velocity somewhere (negative damping there), or one that falls
    /// as the current rises (the worst place of a dense grid).
    pub fn warnings(&self, section: &str) -> Vec<String> {
        let mut out: Vec<String> = self.map.data_findings().to_vec();
        let keys = ValveParams::KEYS;
        let name = |key: &str| crate::params::qualified(section, key);
        if let Some((v, i, rise)) = self.map.monotonicity_violation() {
            out.push(format!(
                "{}: the valve map rises with velocity near v = {v:.4} m/s, i = {i:.3} A (by {rise:.3e} Pa): negative damping there; {} = \"pchip\" or {} = \"asinh\" keeps it falling",
                self.map.source(),
                name(keys.map_method),
                name(keys.map_transform)
            ));
        }
        if let Some((v, ia, ib, fall)) = self.map.current_monotonicity_violation() {
            out.push(format!(
                "{}: the interpolated valve map has less damping at more current: at v = {v:.4} m/s the drop falls by {fall:.4e} Pa from {ia:.4} A to {ib:.4} A (the worst place); {} = \"pchip\" keeps it rising with current between the data",
                self.map.source(),
                name(keys.map_method)
            ));
        }
        out
    }

    /// For a strut that splits the flow between valves: an error if the map rises with velocity
    /// anywhere (the flow split needs a drop that falls as the flow into the accumulator rises).
    pub fn require_monotonic_in_velocity(&self, section: &str) -> Result<(), ConfigError> {
        let keys = ValveParams::KEYS;
        let name = |key: &str| crate::params::qualified(section, key);
        match self.map.monotonicity_violation() {
            Some((v, i, rise)) => Err(ConfigError::Other(format!(
                "{}: the valve map rises with velocity near v = {v:.4} m/s, i = {i:.3} A (by {rise:.3e} Pa): the full layout's flow split solves for the flow through each valve and needs a pressure drop that falls as the velocity rises; use {} = \"pchip\" (the default) or {} = \"asinh\", or add data there",
                self.map.source(),
                name(keys.map_method),
                name(keys.map_transform)
            ))),
            None => Ok(()),
        }
    }

    /// The parameters.
    pub fn params(&self) -> &ValveParams {
        &self.params
    }

    /// The response of its damping current to the command.
    pub fn response(&self) -> &CurrentResponse {
        &self.response
    }

    /// The map.
    pub fn map(&self) -> &ValveMap {
        &self.map
    }

    /// Damping current `i_d` of a commanded current `i`, A.
    #[inline]
    pub fn damping_current(&self, i: f64) -> f64 {
        match self.params.normally {
            Normally::Open => i,
            Normally::Closed => self.params.max_current_a - i,
        }
    }

    /// Physical current of a damping current (the inverse of [`Valve::damping_current`]), A.
    #[inline]
    pub fn physical_current(&self, i_d: f64) -> f64 {
        self.damping_current(i_d)
    }

    /// Whether the valve passes no flow at effective damping current `i_d`.
    #[inline]
    pub fn is_blocked(&self, i_d: f64) -> bool {
        i_d >= self.params.blocking_threshold_a
    }

    /// The valve at one effective damping current `i_d`, for many evaluations (a flow split).
    #[inline]
    pub fn at(&self, i_d: f64) -> ValveSlice<'_> {
        ValveSlice {
            map: self.map.at_current(i_d),
            inv_area: 1.0 / self.area_m2,
            blow_off: self.blow_off,
        }
    }

    /// The valve at damping current `i_d`, reusing `cache` when it was made for the same
    /// current (and renewing it otherwise).
    #[inline]
    pub fn at_cached(&self, i_d: f64, cache: &mut Option<super::SliceKey>) -> ValveSlice<'_> {
        let key = match cache {
            Some(k) if k.current_a == i_d => *k,
            _ => {
                let k = self.map.slice_key(i_d);
                *cache = Some(k);
                k
            }
        };
        ValveSlice {
            map: self.map.slice_from(key),
            inv_area: 1.0 / self.area_m2,
            blow_off: self.blow_off,
        }
    }

    /// Pressure drop `p_strut - p_accumulator`, Pa, for a flow `q` (m3/s, positive into the
    /// accumulator) at damping current `i_d`: the map at the equivalent velocity `-q / A`.
    #[inline]
    pub fn pressure_drop(&self, q_m3_s: f64, i_d: f64) -> f64 {
        match &self.blow_off {
            None => self.map.pressure_drop(-q_m3_s / self.area_m2, i_d),
            Some(_) => self.at(i_d).pressure_drop(q_m3_s),
        }
    }

    /// The blow-off valve in parallel, if any.
    pub fn blow_off(&self) -> Option<&BlowOff> {
        self.blow_off.as_ref()
    }
}
