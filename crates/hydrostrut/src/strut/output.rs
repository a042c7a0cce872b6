//! Outputs of a strut step, and the one table of output names, units, branches and meanings
//! that the CSV writer, the plots, the FMU and the bindings read. Each column belongs to the
//! strut as a whole (branch 0) or to one branch (`_1`: valve 1 and accumulator 1; `_2`: the
//! second); a strut with `n` branches has the columns of branches `0..=n`, in table order
//! ([`output_columns`], [`output_indices`]), chosen by the table's branch and never by position.

macro_rules! outputs {
    ($( $field:ident, $unit:literal, $branch:literal, $doc:literal; )*) => {
        /// Every quantity of a step, for CSV rows, plots and bindings. Fields of accumulator 2 and
        /// valve 2 are zero for a single-accumulator strut.
        #[derive(Debug, Clone, Copy, PartialEq, Default)]
        pub struct StepOutput {
            $( #[doc = concat!($doc, ", ", $unit, ".")] pub $field: f64, )*
        }

        /// Name, unit and meaning of each output column, in CSV order (all of them: the full
        /// strut's); [`OUTPUT_BRANCH`] says which branch each belongs to.
        pub const OUTPUT_COLUMNS: &[(&str, &str, &str)] = &[ $( (stringify!($field), $unit, $doc), )* ];

        /// The branch each column of [`OUTPUT_COLUMNS`] belongs to: 0 the strut as a whole,
        /// `i` valve `i` and accumulator `i`.
        pub const OUTPUT_BRANCH: [usize; OUTPUT_COLUMNS.len()] = [ $( $branch, )* ];

        impl StepOutput {
            /// The values in the order of [`OUTPUT_COLUMNS`].
            pub fn values(&self) -> [f64; OUTPUT_COLUMNS.len()] {
                [ $( self.$field, )* ]
            }
        }
    };
}

outputs! {
    time_s, "s", 0, "simulated time";
    displacement_m, "m", 0, "relative displacement, negative in compression";
    velocity_m_s, "m/s", 0, "relative velocity, negative in compression";
    force_n, "N", 0, "strut force, negative when it resists compression";
    p_strut_pa, "Pa", 0, "oil pressure in the strut cylinder, absolute";
    p_gas_1_pa, "Pa", 1, "gas pressure of accumulator 1, absolute";
    t_gas_1_k, "K", 1, "gas temperature of accumulator 1";
    v_gas_1_m3, "m3", 1, "gas volume of accumulator 1";
    dp_valve_1_pa, "Pa", 1, "pressure drop across valve 1, strut minus accumulator";
    current_cmd_1_a, "A", 1, "current command of valve 1";
    current_eff_1_a, "A", 1, "effective current of valve 1 after its response delay";
    friction_n, "N", 0, "friction force";
    spring_force_n, "N", 0, "conservative part of the force: force - friction - damping force (the gas spring, -A (p_gas - p_atm) in the single layout, the flow-weighted gas pressure in the full one)";
    damping_force_n, "N", 0, "the force whose power is the valves' dissipation: F_d v = sum dp_i Q_i (-A dp_valve_1 in the single layout)";
    q_1_m3_s, "m3/s", 1, "flow through valve 1 into accumulator 1";
    valve_power_1_w, "W", 1, "power dissipated in valve 1, dp_valve_1 q_1 (never negative)";
    friction_power_w, "W", 0, "power dissipated by friction, friction v (never negative)";
    heat_loss_1_w, "W", 1, "heat flow from the gas of accumulator 1 to the surroundings, m c_v (T - T_s) / tau";
    gas_internal_energy_1_j, "J", 1, "internal energy of the gas of accumulator 1, m u(T, v) (real gas; arbitrary zero)";
    oil_energy_j, "J", 0, "energy stored in the oil: the accumulator oil's compression sum kappa_i (P_i - p_atm)^2 / 2, the strut-side column's while every valve blocks, the cavity's (p_atm - p_c) V_c";
    cavity_m3, "m3", 0, "volume of the cavity where the oil column has separated at the cavitation pressure (0 while the column is whole)";
    release_power_w, "W", 0, "power throttled away over the step in which a valve opens on a column shut in compressed: its excess energy V_s^2 / (2 kappa_s) + (p_ref - P) V_s over the step (0 otherwise)";
    p_gas_2_pa, "Pa", 2, "gas pressure of accumulator 2, absolute";
    t_gas_2_k, "K", 2, "gas temperature of accumulator 2";
    v_gas_2_m3, "m3", 2, "gas volume of accumulator 2";
    dp_valve_2_pa, "Pa", 2, "pressure drop across valve 2, strut minus accumulator";
    current_cmd_2_a, "A", 2, "current command of valve 2";
    current_eff_2_a, "A", 2, "effective current of valve 2 after its response delay";
    q_2_m3_s, "m3/s", 2, "flow through valve 2 into accumulator 2";
    valve_power_2_w, "W", 2, "power dissipated in valve 2, dp_valve_2 q_2 (never negative)";
    heat_loss_2_w, "W", 2, "heat flow from the gas of accumulator 2 to the surroundings";
    gas_internal_energy_2_j, "J", 2, "internal energy of the gas of accumulator 2, m u(T, v)";
    equilibrium_error_pa, "Pa", 2, "flow-split equilibrium error |(P1 + dp_V1) - (P2 + dp_V2)|";
    oil_displaced_m3, "m3", 0, "oil displaced by the piston since the start";
    oil_received_1_m3, "m3", 1, "oil received by accumulator 1 since the start";
    oil_received_2_m3, "m3", 2, "oil received by accumulator 2 since the start";
    oil_stored_m3, "m3", 0, "oil held compressed in the strut while every valve blocks";
}

/// Number of the columns of branches `0..=branches`.
const fn count_columns(branches: usize) -> usize {
    let (mut n, mut i) = (0, 0);
    while i < OUTPUT_BRANCH.len() {
        if OUTPUT_BRANCH[i] <= branches {
            n += 1;
        }
        i += 1;
    }
    n
}

/// Number of output columns of a single-accumulator strut (the strut's and branch 1's).
pub const SINGLE_COLUMNS: usize = count_columns(1);

/// Indices into [`OUTPUT_COLUMNS`] of the single-accumulator strut's columns.
const SINGLE_INDEX: [usize; SINGLE_COLUMNS] = {
    let mut out = [0; SINGLE_COLUMNS];
    let (mut n, mut i) = (0, 0);
    while i < OUTPUT_BRANCH.len() {
        if OUTPUT_BRANCH[i] <= 1 {
            out[n] = i;
            n += 1;
        }
        i += 1;
    }
    out
};

/// The single-accumulator strut's columns.
const SINGLE_TABLE: [(&str, &str, &str); SINGLE_COLUMNS] = {
    let mut out = [("", "", ""); SINGLE_COLUMNS];
    let mut n = 0;
    while n < SINGLE_COLUMNS {
        out[n] = OUTPUT_COLUMNS[SINGLE_INDEX[n]];
        n += 1;
    }
    out
};

/// Indices of every column.
const ALL_INDEX: [usize; OUTPUT_COLUMNS.len()] = {
    let mut out = [0; OUTPUT_COLUMNS.len()];
    let mut i = 0;
    while i < out.len() {
        out[i] = i;
        i += 1;
    }
    out
};

/// Velocity below which the damping force fades to zero, m/s: `F_d = P_v v / (v^2 + v_e^2)`
/// stays finite at rest, where the valves may still pass flow between the accumulators.
pub const DAMPING_FADE_M_S: f64 = 1e-5;

/// The output columns of a strut with `accumulators` accumulators (its branches'), in table
/// order.
///
/// ```
/// use hydrostrut::strut::output_columns;
/// let single: Vec<&str> = output_columns(1).iter().map(|c| c.0).collect();
/// assert!(single.contains(&"oil_received_1_m3") && !single.contains(&"p_gas_2_pa"));
/// assert_eq!(output_columns(2).len(), hydrostrut::strut::OUTPUT_COLUMNS.len());
/// ```
pub fn output_columns(
    accumulators: usize,
) -> &'static [(&'static str, &'static str, &'static str)] {
    if accumulators == 1 {
        &SINGLE_TABLE
    } else {
        OUTPUT_COLUMNS
    }
}

/// Where each of [`output_columns`]`(accumulators)` sits in [`OUTPUT_COLUMNS`] and in
/// [`StepOutput::values`].
pub fn output_indices(accumulators: usize) -> &'static [usize] {
    if accumulators == 1 {
        &SINGLE_INDEX
    } else {
        &ALL_INDEX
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
