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
    spring_force_n, "N", "gas-spring part of the force, -A (p_gas - p_atm), of the first open path";
    damping_force_n, "N", "rest of the force without friction, -A (p_strut - p_gas)";
    q_1_m3_s, "m3/s", "flow through valve 1 into accumulator 1";
    p_gas_2_pa, "Pa", "gas pressure of accumulator 2, absolute";
    t_gas_2_k, "K", "gas temperature of accumulator 2";
    v_gas_2_m3, "m3", "gas volume of accumulator 2";
    dp_valve_2_pa, "Pa", "pressure drop across valve 2, strut minus accumulator";
    current_cmd_2_a, "A", "current command of valve 2";
    current_eff_2_a, "A", "effective current of valve 2 after its response delay";
    q_2_m3_s, "m3/s", "flow through valve 2 into accumulator 2";
    equilibrium_error_pa, "Pa", "flow-split equilibrium error |(P1 + dp_V1) - (P2 + dp_V2)|";
    oil_displaced_m3, "m3", "oil displaced by the piston since the start";
    oil_received_1_m3, "m3", "oil received by accumulator 1 since the start";
    oil_received_2_m3, "m3", "oil received by accumulator 2 since the start";
    oil_stored_m3, "m3", "oil held compressed in the strut while every valve blocks";
}

/// Number of output columns of a single-accumulator strut.
pub const SINGLE_COLUMNS: usize = 15;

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
