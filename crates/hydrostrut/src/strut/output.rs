//! Outputs of a strut step, and the one table of output names, units and meanings that the
//! CSV writer, the plots and the bindings read.

macro_rules! outputs {
    ($( $field:ident, $unit:literal, $doc:literal; )*) => {
        /// Every quantity of a step, for CSV rows, plots and bindings. Fields of accumulator 2 and
        /// valve 2 are zero for a single-accumulator strut.
        #[derive(Debug, Clone, Copy, PartialEq, Default)]
        pub struct StepOutput {
            $( #[doc = concat!($doc, ", ", $unit, ".")] pub $field: f64, )*
        }

        /// Name, unit and meaning of each output column, in CSV order: the first
        /// [`SINGLE_COLUMNS`] serve the single-accumulator strut, all of them the full strut.
        pub const OUTPUT_COLUMNS: &[(&str, &str, &str)] = &[ $( (stringify!($field), $unit, $doc), )* ];

        impl StepOutput {
            /// The values in the order of [`OUTPUT_COLUMNS`].
            pub fn values(&self) -> [f64; OUTPUT_COLUMNS.len()] {
                [ $( self.$field, )* ]
            }
        }
    };
}

outputs! {
    time_s, "s", "simulated time";
    displacement_m, "m", "relative displacement, negative in compression";
    velocity_m_s, "m/s", "relative velocity, negative in compression";
    force_n, "N", "strut force, negative when it resists compression";
    p_strut_pa, "Pa", "oil pressure in the strut cylinder, absolute";
    p_gas_1_pa, "Pa", "gas pressure of accumulator 1, absolute";
    t_gas_1_k, "K", "gas temperature of accumulator 1";
    v_gas_1_m3, "m3", "gas volume of accumulator 1";
    dp_valve_1_pa, "Pa", "pressure drop across valve 1, strut minus accumulator";
    current_cmd_1_a, "A", "current command of valve 1";
    current_eff_1_a, "A", "effective current of valve 1 after its response delay";
    friction_n, "N", "friction force";
    spring_force_n, "N", "conservative part of the force: force - friction - damping force (the gas spring, -A (p_gas - p_atm) in the single layout, the flow-weighted gas pressure in the full one)";
    damping_force_n, "N", "the force whose power is the valves' dissipation: F_d v = sum dp_i Q_i (-A dp_valve_1 in the single layout)";
    q_1_m3_s, "m3/s", "flow through valve 1 into accumulator 1";
    valve_power_1_w, "W", "power dissipated in valve 1, dp_valve_1 q_1 (never negative)";
    friction_power_w, "W", "power dissipated by friction, friction v (never negative)";
    heat_loss_1_w, "W", "heat flow from the gas of accumulator 1 to the surroundings, m c_v (T - T_s) / tau";
    gas_internal_energy_1_j, "J", "internal energy of the gas of accumulator 1, m u(T, v) (real gas; arbitrary zero)";
    oil_energy_j, "J", "energy stored in the oil: the accumulator oil's compression sum kappa_i (P_i - p_atm)^2 / 2, the strut-side column's while every valve blocks, the cavity's (p_atm - p_c) V_c";
    cavity_m3, "m3", "volume of the cavity where the oil column has separated at the cavitation pressure (0 while the column is whole)";
    release_power_w, "W", "power throttled away over the step in which a valve opens on a column shut in compressed: its excess energy V_s^2 / (2 kappa_s) + (p_ref - P) V_s over the step (0 otherwise)";
    p_gas_2_pa, "Pa", "gas pressure of accumulator 2, absolute";
    t_gas_2_k, "K", "gas temperature of accumulator 2";
    v_gas_2_m3, "m3", "gas volume of accumulator 2";
    dp_valve_2_pa, "Pa", "pressure drop across valve 2, strut minus accumulator";
    current_cmd_2_a, "A", "current command of valve 2";
    current_eff_2_a, "A", "effective current of valve 2 after its response delay";
    q_2_m3_s, "m3/s", "flow through valve 2 into accumulator 2";
    valve_power_2_w, "W", "power dissipated in valve 2, dp_valve_2 q_2 (never negative)";
    heat_loss_2_w, "W", "heat flow from the gas of accumulator 2 to the surroundings";
    gas_internal_energy_2_j, "J", "internal energy of the gas of accumulator 2, m u(T, v)";
    equilibrium_error_pa, "Pa", "flow-split equilibrium error |(P1 + dp_V1) - (P2 + dp_V2)|";
    oil_displaced_m3, "m3", "oil displaced by the piston since the start";
    oil_received_1_m3, "m3", "oil received by accumulator 1 since the start";
    oil_received_2_m3, "m3", "oil received by accumulator 2 since the start";
    oil_stored_m3, "m3", "oil held compressed in the strut while every valve blocks";
}

/// Number of output columns of a single-accumulator strut.
pub const SINGLE_COLUMNS: usize = 22;

/// Velocity below which the damping force fades to zero, m/s: `F_d = P_v v / (v^2 + v_e^2)`
/// stays finite at rest, where the valves may still pass flow between the accumulators.
pub const DAMPING_FADE_M_S: f64 = 1e-5;

/// The output columns of a strut with `accumulators` accumulators.
pub fn output_columns(
    accumulators: usize,
) -> &'static [(&'static str, &'static str, &'static str)] {
    if accumulators == 1 {
        &OUTPUT_COLUMNS[..SINGLE_COLUMNS]
    } else {
        OUTPUT_COLUMNS
    }
}

impl StepOutput {
    /// Fills the dissipation columns and splits the force without friction into its
    /// dissipative and conservative parts, from the valve drops, flows and friction already set:
    ///
    /// `P_v = sum_i dp_i Q_i`, `F_d = P_v v / (v^2 + v_e^2)` (so that `F_d v = P_v` but at rest),
    /// `F_s = F - F_f - F_d`.
    ///
    /// Over any motion the work of `F_d` is the valves' dissipation (to the fade below
    /// [`DAMPING_FADE_M_S`]); in the single layout `F_d = -A dp_valve_1`, the paper's damping
    /// force.
    #[inline]
    pub(crate) fn split_force(&mut self) {
        self.valve_power_1_w = self.dp_valve_1_pa * self.q_1_m3_s;
        self.valve_power_2_w = self.dp_valve_2_pa * self.q_2_m3_s;
        self.friction_power_w = self.friction_n * self.velocity_m_s;
        let v = self.velocity_m_s;
        let power = self.valve_power_1_w + self.valve_power_2_w;
        self.damping_force_n = power * v / (v * v + DAMPING_FADE_M_S * DAMPING_FADE_M_S);
        self.spring_force_n = self.force_n - self.friction_n - self.damping_force_n;
    }

    /// The first output column whose value is not finite, as a step error at `time_s`.
    pub fn check_finite(&self, time_s: f64) -> Result<(), crate::error::StepError> {
        let values = self.values();
        match values.iter().position(|v| !v.is_finite()) {
            None => Ok(()),
            Some(k) => Err(crate::error::StepError::NonFinite {
                time_s,
                quantity: OUTPUT_COLUMNS[k].0.to_string(),
                value: values[k],
            }),
        }
    }
}
