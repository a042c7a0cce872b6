//! Inputs and outputs of a strut step, and the one table of output names, units and meanings
//! that the CSV writer, the plots and later bindings read.

/// Inputs of one step: the kinematics at the end of the step and the current commands held
/// over it. Displacement and velocity are relative (rod against body), negative in compression.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StrutInput {
    /// Relative displacement `x`, m (negative: compressed).
    pub displacement_m: f64,
    /// Relative velocity `dx/dt`, m/s (negative: compressing).
    pub velocity_m_s: f64,
    /// Current command of valve 1, A.
    pub current_1_a: f64,
    /// Current command of valve 2, A (unused by the single-accumulator strut).
    pub current_2_a: f64,
}

/// Every quantity of a step, for CSV rows, plots and bindings.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepOutput {
    /// Simulated time, s.
    pub time_s: f64,
    /// Relative displacement, m.
    pub displacement_m: f64,
    /// Relative velocity, m/s.
    pub velocity_m_s: f64,
    /// Strut force, N: negative resists compression.
    pub force_n: f64,
    /// Oil pressure in the strut cylinder, Pa absolute.
    pub p_strut_pa: f64,
    /// Gas pressure of accumulator 1, Pa absolute.
    pub p_gas_1_pa: f64,
    /// Gas temperature of accumulator 1, K.
    pub t_gas_1_k: f64,
    /// Gas volume of accumulator 1, m3.
    pub v_gas_1_m3: f64,
    /// Pressure drop across valve 1 (strut minus accumulator), Pa.
    pub dp_valve_1_pa: f64,
    /// Current command of valve 1, A.
    pub current_cmd_1_a: f64,
    /// Effective current of valve 1 after its response delay, A.
    pub current_eff_1_a: f64,
    /// Friction force, N.
    pub friction_n: f64,
    /// Gas-spring part of the force, `-A (P_gas - p_atm)`, N.
    pub spring_force_n: f64,
    /// Damping part of the force, `-A dp_valve`, N.
    pub damping_force_n: f64,
}

/// Name, unit and meaning of each output column, in CSV order.
pub const OUTPUT_COLUMNS: [(&str, &str, &str); 14] = [
    ("time_s", "s", "simulated time"),
    (
        "displacement_m",
        "m",
        "relative displacement, negative in compression",
    ),
    (
        "velocity_m_s",
        "m/s",
        "relative velocity, negative in compression",
    ),
    (
        "force_n",
        "N",
        "strut force, negative when it resists compression",
    ),
    (
        "p_strut_pa",
        "Pa",
        "oil pressure in the strut cylinder, absolute",
    ),
    (
        "p_gas_1_pa",
        "Pa",
        "gas pressure of accumulator 1, absolute",
    ),
    ("t_gas_1_k", "K", "gas temperature of accumulator 1"),
    ("v_gas_1_m3", "m3", "gas volume of accumulator 1"),
    (
        "dp_valve_1_pa",
        "Pa",
        "pressure drop across valve 1, strut minus accumulator",
    ),
    ("current_cmd_1_a", "A", "current command of valve 1"),
    (
        "current_eff_1_a",
        "A",
        "effective current of valve 1 after its response delay",
    ),
    ("friction_n", "N", "friction force"),
    (
        "spring_force_n",
        "N",
        "gas-spring part of the force, -A (p_gas - p_atm)",
    ),
    (
        "damping_force_n",
        "N",
        "damping part of the force, -A dp_valve",
    ),
];

impl StepOutput {
    /// The values in the order of [`OUTPUT_COLUMNS`].
    pub fn values(&self) -> [f64; 14] {
        [
            self.time_s,
            self.displacement_m,
            self.velocity_m_s,
            self.force_n,
            self.p_strut_pa,
            self.p_gas_1_pa,
            self.t_gas_1_k,
            self.v_gas_1_m3,
            self.dp_valve_1_pa,
            self.current_cmd_1_a,
            self.current_eff_1_a,
            self.friction_n,
            self.spring_force_n,
            self.damping_force_n,
        ]
    }
}
