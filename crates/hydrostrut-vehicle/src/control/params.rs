//! The controller's parameters: which law, its gains, its sample rate and delay, the spring
//! state and the damping currents it may use.
//!
//! Currents here are damping currents `i_d` (the valve map's current axis: 0 the softest,
//! rising with damping), the same for a normally-open and a normally-closed valve; the quarter
//! car turns them into each valve's physical command.

use hydrostrut::params::Bound;

/// The controller's section in a vehicle configuration (`[controller]`) and its keys' prefix in
/// messages (`controller.delay_s`).
pub const SECTION: &str = "controller";
use serde::{Deserialize, Serialize};

/// Which control law commands the valves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ControllerKind {
    /// Fixed damping currents.
    Passive,
    /// Every physical current zero (power lost): the paper's fail-safe.
    FailSafe,
    /// Continuous skyhook: demanded force `-c_sky z_s'` on the body, tracked through the map.
    Skyhook,
    /// On-off skyhook: high current when `z_s' (z_s' - z_u') > 0`, low otherwise.
    SkyhookOnOff,
    /// Groundhook: demanded force `-c_gnd z_u'` on the wheel, tracked through the map.
    Groundhook,
    /// Hybrid: `alpha` skyhook plus `1 - alpha` groundhook, tracked through the map.
    Hybrid,
    /// Acceleration-driven damper (Savaresi et al. 2005): high when `z_s'' (z_s' - z_u') > 0`.
    Add,
    /// The 4S4 ride/handling switch on the handling signal, with hysteresis.
    Switch,
    /// Skyhook on the body's heave, roll and pitch (Karnopp's skyhook per body mode): the
    /// full vehicle's corner forces split from the demanded modal force and moments; on a
    /// quarter car, whose body has heave alone, the corner's skyhook.
    ModalSkyhook,
}

hydrostrut::choice_parameter!(
    ControllerKind,
    [
        "passive",
        "fail_safe",
        "skyhook",
        "skyhook_on_off",
        "groundhook",
        "hybrid",
        "add",
        "switch",
        "modal_skyhook"
    ]
);

impl ControllerKind {
    /// Every law, in the order of the parameter table's list of names.
    pub const ALL: [ControllerKind; 9] = [
        ControllerKind::Passive,
        ControllerKind::FailSafe,
        ControllerKind::Skyhook,
        ControllerKind::SkyhookOnOff,
        ControllerKind::Groundhook,
        ControllerKind::Hybrid,
        ControllerKind::Add,
        ControllerKind::Switch,
        ControllerKind::ModalSkyhook,
    ];

    /// Every law's name, as in configuration files: the parameter table's list.
    pub fn names() -> &'static [&'static str] {
        match <Self as hydrostrut::params::ParamField>::KIND {
            hydrostrut::params::Kind::Choice(names) => names,
            _ => &[],
        }
    }

    /// The law's name, as in configuration files.
    pub fn name(self) -> &'static str {
        let k = Self::ALL.iter().position(|&c| c == self).unwrap_or(0);
        Self::names()[k]
    }

    /// The law named `name`; the error names it and every law.
    pub fn from_name(name: &str) -> Result<Self, String> {
        Self::names()
            .iter()
            .position(|&n| n == name)
            .map(|k| Self::ALL[k])
            .ok_or_else(|| {
                format!(
                    "controller `{name}`: expected one of {}",
                    Self::names().join(", ")
                )
            })
    }
}

/// Which accumulators the strut uses: its four spring characteristics.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SpringState {
    /// Both accumulators (the softest spring).
    Both,
    /// Accumulator 1 alone: valve 2 blocked.
    Accumulator1,
    /// Accumulator 2 alone: valve 1 blocked.
    Accumulator2,
    /// Every valve blocked: only the oil's compliance (the stiffest).
    Locked,
}

hydrostrut::choice_parameter!(
    SpringState,
    ["both", "accumulator1", "accumulator2", "locked"]
);

impl SpringState {
    /// Every state, softest first for the default full layout.
    pub const ALL: [SpringState; 4] = [
        SpringState::Both,
        SpringState::Accumulator2,
        SpringState::Accumulator1,
        SpringState::Locked,
    ];

    /// Whether valve `k` (0-based) is blocked in this state.
    pub fn blocks(&self, k: usize) -> bool {
        match self {
            SpringState::Both => false,
            SpringState::Accumulator1 => k == 1,
            SpringState::Accumulator2 => k == 0,
            SpringState::Locked => true,
        }
    }

    /// The state's name, as in configuration files.
    pub fn name(&self) -> &'static str {
        match self {
            SpringState::Both => "both",
            SpringState::Accumulator1 => "accumulator1",
            SpringState::Accumulator2 => "accumulator2",
            SpringState::Locked => "locked",
        }
    }
}

hydrostrut::parameters! {
    /// The controller.
    #[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct ControlParams, keys ControlKeys {
        /// The law.
        kind: ControllerKind = ControllerKind::Passive, "-", Bound::Any,
            "control law: passive, fail_safe, skyhook, skyhook_on_off, groundhook, hybrid, add (acceleration-driven damper), switch (4S4 ride/handling), modal_skyhook (the body's heave, roll and pitch)",
            "passive: fixed currents";
        /// Sample rate of the controller.
        rate_hz: f64 = 500.0, "Hz", Bound::Within(0.01, 1e6),
            "sample rate of the controller (rounded to a whole number of time steps)",
            "assumption: 500 Hz, a typical semi-active ECU";
        /// Delay from a sample to its command reaching the valves.
        delay_s: f64 = 0.002, "s", Bound::Within(0.0, 1.0),
            "delay from a sample to its command reaching the valve drivers (rounded to time steps)",
            "assumption: one sample of computation and communication";
        /// Spring state (every law but `switch` and `fail_safe`).
        spring_state: SpringState = SpringState::Both, "-", Bound::Any,
            "spring state: both, accumulator1, accumulator2, locked",
            "both accumulators: the 4S4's soft ride spring";
        /// Damping current of the passive law, and the low current of the others.
        low_current_a: f64 = 0.0, "A", Bound::Within(0.0, 100.0),
            "damping current of the passive law, the low state of the on-off laws and the ride mode of the switch; the least the tracking laws command",
            "0 A: the lowest damping";
        /// High damping current of the on-off laws, the switch's handling mode, and the most the
        /// tracking laws command.
        high_current_a: f64 = 1.2, "A", Bound::Within(0.0, 100.0),
            "high damping current of the on-off laws and the switch's handling mode; the most the tracking laws command (at most the map's highest current)",
            "1.2 A: the highest characterised current of the default map";
        /// Skyhook damping as a ratio `zeta_sky` of the body mode's critical damping.
        sky_zeta: f64 = 0.1, "-", Bound::Within(0.0, 100.0),
            "skyhook damping as a ratio of the body mode's critical damping: c_sky = 2 sky_zeta sqrt(k_s M), k_s the suspension's rate at the wheel at ride height (used when sky_n_s_m is 0)",
            "tuned on the default corner and a 400 kg / 50 kg / 200 kN/m car (class C, 50 km/h): 0.1 beats passive 0 A on W_k on both; the 0 A floor already damps the body mode by about 0.2";
        /// Skyhook reference damping `c_sky` at the wheel, overriding `sky_zeta` when above 0.
        sky_n_s_m: f64 = 0.0, "N s/m", Bound::Within(0.0, 1e7),
            "skyhook damping on the body's absolute velocity (at the wheel); 0: from sky_zeta",
            "0: scaled with the corner by sky_zeta";
        /// Groundhook damping as a ratio `zeta_gnd` of the wheel mode's critical damping.
        ground_zeta: f64 = 0.2, "-", Bound::Within(0.0, 100.0),
            "groundhook damping as a ratio of the wheel mode's critical damping: c_gnd = 2 ground_zeta sqrt((k_s + k_t) m), k_t the tyre's rate, m the unsprung mass (used when ground_n_s_m is 0)",
            "assumption: 0.2, about the 2 kN s/m of the earlier absolute default on the default corner";
        /// Groundhook reference damping `c_gnd` at the wheel, overriding `ground_zeta` when
        /// above 0.
        ground_n_s_m: f64 = 0.0, "N s/m", Bound::Within(0.0, 1e7),
            "groundhook damping on the wheel's absolute velocity (at the wheel); 0: from ground_zeta",
            "0: scaled with the corner by ground_zeta";
        /// Hybrid weight `alpha` of skyhook against groundhook.
        hybrid_alpha: f64 = 0.5, "-", Bound::Within(0.0, 1.0),
            "weight of skyhook in the hybrid law (1: skyhook, 0: groundhook)",
            "Ahmadian's hybrid control, an even mix";
        /// Roll skyhook damping as a ratio of the body's roll mode's critical damping
        /// (`modal_skyhook` on the full vehicle).
        roll_sky_zeta: f64 = 0.5, "-", Bound::Within(0.0, 100.0),
            "modal_skyhook: roll skyhook as a ratio of the body roll mode's critical damping, c_phi = 2 roll_sky_zeta sqrt(K_phi I_phi), K_phi = sum k_s y^2 the struts' roll stiffness at ride height and I_phi the body's roll inertia about its roll axis (used when roll_sky_n_m_s_rad is 0)",
            "assumption: 0.5, a well damped roll mode (the README handling section shows it in the lane change)";
        /// Roll skyhook damping `c_phi`, overriding `roll_sky_zeta` when above 0.
        roll_sky_n_m_s_rad: f64 = 0.0, "N m s/rad", Bound::Within(0.0, 1e8),
            "modal_skyhook: roll skyhook damping on the body's absolute roll rate; 0: from roll_sky_zeta",
            "0: scaled with the vehicle by roll_sky_zeta";
        /// Pitch skyhook damping as a ratio of the body's pitch mode's critical damping
        /// (`modal_skyhook` on the full vehicle).
        pitch_sky_zeta: f64 = 0.2, "-", Bound::Within(0.0, 100.0),
            "modal_skyhook: pitch skyhook as a ratio of the body pitch mode's critical damping, c_theta = 2 pitch_sky_zeta sqrt(K_theta I_y), K_theta = sum k_s x^2 (used when pitch_sky_n_m_s_rad is 0)",
            "assumption: 0.2, twice the heave's sky_zeta: pitch is felt more at the seats";
        /// Pitch skyhook damping `c_theta`, overriding `pitch_sky_zeta` when above 0.
        pitch_sky_n_m_s_rad: f64 = 0.0, "N m s/rad", Bound::Within(0.0, 1e8),
            "modal_skyhook: pitch skyhook damping on the body's absolute pitch rate; 0: from pitch_sky_zeta",
            "0: scaled with the vehicle by pitch_sky_zeta";
        /// Handling indicator above which the switch goes to handling mode.
        handling_on: f64 = 3.0, "-", Bound::Within(-1e9, 1e9),
            "switch: handling mode when |signal| rises above this (lateral acceleration in m/s2, for example)",
            "assumption: 0.3 g lateral acceleration";
        /// Handling indicator below which the switch returns to ride mode.
        handling_off: f64 = 2.0, "-", Bound::Within(-1e9, 1e9),
            "switch: ride mode again when |signal| falls below this (hysteresis; at most handling_on)",
            "assumption: 0.2 g";
        /// Spring state of the switch's handling mode.
        handling_spring_state: SpringState = SpringState::Accumulator1, "-", Bound::Any,
            "switch: spring state in handling mode (ride mode uses spring_state)",
            "the 4S4: the small accumulator alone is the stiff handling spring";
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_list_of_names_for_every_law() {
        assert_eq!(ControllerKind::names().len(), ControllerKind::ALL.len());
        for k in ControllerKind::ALL {
            // the name is what serde reads and writes
            let serde = serde_json::to_value(k).unwrap();
            assert_eq!(serde.as_str(), Some(k.name()));
            assert_eq!(ControllerKind::from_name(k.name()), Ok(k));
        }
        let e = ControllerKind::from_name("magic").unwrap_err();
        assert!(
            e.contains("`magic`") && e.contains("skyhook_on_off, groundhook"),
            "{e}"
        );
    }
}
