//! The vehicle's parameter table: every quantity of a quarter car (name, unit, default, bound,
//! meaning and source) declared once with the core's [`hydrostrut::parameters!`], read by the
//! TOML printer (`hydrostrut vehicle config`), validation messages and the Python stubs.
//!
//! Defaults: a Land Rover Defender 110 corner (`../shared/paper/VEHICLE.md`). Where no public
//! source gives a value the source says "assumption" and names what it was taken from.

use hydrostrut::params::Bound;
use serde::{Deserialize, Serialize};

hydrostrut::parameters! {
    /// The corner: its masses, gravity and how the strut is installed.
    #[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct CornerParams, keys CornerKeys {
        /// Sprung mass `M` carried by the corner.
        sprung_mass_kg: f64 = 570.0, "kg", Bound::Within(1.0, 1e5),
            "sprung mass carried by this corner",
            "assumption: the 5.6 kN static strut force of the paper's 7 MPa bench charge, chosen 'for the static and dynamic weight of a Land Rover Defender' (Section 2), at a motion ratio of 1 (VEHICLE.md); a quarter of the 3050 kg GVW less the unsprung mass is 670 kg";
        /// Unsprung mass `m`: half an axle, wheel, tyre and the strut's moving parts.
        unsprung_mass_kg: f64 = 95.0, "kg", Bound::Within(0.1, 1e4),
            "unsprung mass of the corner (half a beam axle with wheel and tyre, the strut's rod)",
            "assumption: half of the about 207 kg front beam axle with wheels of Project Chrono's Jeep Cherokee (VEHICLE.md) is 104 kg; 85 kg plus the more than 10 kg the 4S4CVD strut adds (paper, Section 5.3)";
        /// Motion ratio `r`: strut travel per wheel travel.
        motion_ratio: f64 = 1.0, "-", Bound::Within(0.05, 20.0),
            "strut travel per wheel travel; the strut's force reaches the wheel times r",
            "assumption: 1, a strut standing on a beam axle in place of the coil-damper";
        /// Gravitational acceleration `g`.
        gravity_m_s2: f64 = 9.80665, "m/s2", Bound::Within(0.0, 100.0),
            "gravitational acceleration",
            "standard gravity";
    }
}

hydrostrut::parameters! {
    /// The tyre: a vertical spring and damper that can leave the ground.
    #[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct TyreParams, keys TyreKeys {
        /// Vertical stiffness `k_t`.
        stiffness_n_m: f64 = 280e3, "N/m", Bound::Within(1e3, 1e9),
            "vertical tyre stiffness",
            "assumption: 235/85R16 light-truck tyre at about 2.4 bar (the group's Michelin LTX A/T2 was measured but its value is not public; VEHICLE.md); tyres of this size lie at 250-350 kN/m";
        /// Vertical damping `c_t`.
        damping_n_s_m: f64 = 200.0, "N s/m", Bound::Within(0.0, 1e6),
            "vertical tyre damping",
            "assumption: a few hundred N s/m, typical of radial tyres";
        /// Contact length over which the road is averaged; 0 for a point contact.
        contact_length_m: f64 = 0.2, "m", Bound::ZeroOr(1e-3, 2.0),
            "length over which the tyre envelops the road (moving average, 'flat plank'); 0: point contact",
            "assumption: about 0.2 m, the contact patch of a 235/85R16 at 6.5 kN (a point contact cannot follow a pothole's edge at speed)";
    }
}

hydrostrut::parameters! {
    /// Ride height, stroke and the end stops.
    #[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct StrokeParams, keys StrokeKeys {
        /// Strut displacement at ride height (negative: compressed from the charge state).
        ride_height_m: f64 = -0.08, "m", Bound::Within(-2.0, 2.0),
            "strut displacement at rest under the corner's load, from the charge state (x = 0: the gas at V_0 and P_0)",
            "assumption: 80 mm of compression from full extension, where the charge state is taken";
        /// Compression from ride height to bump-stop contact.
        bump_travel_m: f64 = 0.09, "m", Bound::Within(1e-3, 2.0),
            "strut compression from ride height to bump-stop contact",
            "assumption: 90 mm bump and 70 mm rebound, about the 160 mm of wheel travel of the Defender's coil-sprung axles";
        /// Extension from ride height to rebound-stop contact.
        rebound_travel_m: f64 = 0.07, "m", Bound::Within(1e-3, 2.0),
            "strut extension from ride height to rebound-stop contact",
            "assumption (see bump_travel_m)";
        /// Linear rate `k_1` of a stop: `F = k_1 d + k_3 d^3 (+ c d')`.
        stop_linear_n_m: f64 = 1e5, "N/m", Bound::Within(0.0, 1e10),
            "linear rate of each end stop, F = k1 d + k3 d^3 over its deflection d",
            "assumption: the shape of Project Chrono's UAZ-452 bump-stop table, 200 N at 2 mm and 12.5 kN at 50 mm (VEHICLE.md)";
        /// Cubic rate `k_3` of a stop.
        stop_cubic_n_m3: f64 = 6e7, "N/m3", Bound::Within(0.0, 1e14),
            "cubic (progressive) rate of each end stop",
            "assumption (see stop_linear_n_m)";
        /// Damping of a stop while in contact (it never pulls).
        stop_damping_n_s_m: f64 = 500.0, "N s/m", Bound::Within(0.0, 1e7),
            "damping of an end stop while in contact; the stop pushes, never pulls",
            "assumption: elastomer hysteresis";
    }
}

/// How the static equilibrium is reached at the start of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Leveling {
    /// Solve the charge pressures (their ratio kept) so that the strut rests at ride height.
    ChargePressure,
    /// Keep the charge, add or take oil so that the strut rests at ride height.
    OilVolume,
    /// Keep the configuration and report where the corner settles.
    Keep,
}

hydrostrut::choice_parameter!(Leveling, ["charge_pressure", "oil_volume", "keep"]);

hydrostrut::parameters! {
    /// How the run starts and is stepped.
    #[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct RunParams, keys RunKeys {
        /// How the corner reaches its static equilibrium.
        leveling: Leveling = Leveling::ChargePressure, "-", Bound::Any,
            "static equilibrium: \"charge_pressure\" (solve the charge for ride height), \"oil_volume\" (level by oil), \"keep\" (report where it settles)",
            "how a hydropneumatic strut is specified: by its charge for the static load";
        /// Fixed time step of the coupled model.
        dt_s: f64 = 1e-3, "s", Bound::Within(1e-6, 0.01),
            "fixed time step of the quarter car and the strut",
            "1 kHz: the strut's own rate; stable with the strut locked (8 N/um)";
        /// Time at rest with the first command before the run starts (valves settle).
        settle_s: f64 = 0.5, "s", Bound::Within(0.0, 60.0),
            "time at rest before t = 0 in which the valves reach the first command (levelled with every valve open)",
            "ten valve time constants of the paper's 40 ms";
        /// Metrics ignore the samples before this time.
        metrics_from_s: f64 = 0.0, "s", Bound::Within(0.0, 1e6),
            "metrics are taken from this time on",
            "the run starts at rest in equilibrium: nothing to discard";
    }
}
