//! The inputs of one strut step, and the one table of their names, units and meanings that
//! the CSV reader, the FMU's inputs and the bindings read.

macro_rules! inputs {
    ($( $field:ident, $unit:literal, $doc:literal; )*) => {
        /// Inputs of one step: the kinematics at the end of the step and the current commands
        /// held over it. Displacement and velocity are relative (rod against body), negative in
        /// compression.
        #[derive(Debug, Clone, Copy, PartialEq, Default)]
        pub struct StrutInput {
            $( #[doc = concat!($doc, ", ", $unit, ".")] pub $field: f64, )*
        }

        /// Name, unit and meaning of each input, in the order of [`StrutInput::values`].
        pub const INPUT_COLUMNS: &[(&str, &str, &str)] = &[ $( (stringify!($field), $unit, $doc), )* ];

        impl StrutInput {
            /// The values in the order of [`INPUT_COLUMNS`].
            pub fn values(&self) -> [f64; INPUT_COLUMNS.len()] {
                [ $( self.$field, )* ]
            }

            /// The input from values in the order of [`INPUT_COLUMNS`].
            pub fn from_values(v: [f64; INPUT_COLUMNS.len()]) -> Self {
                let [$( $field, )*] = v;
                Self { $( $field, )* }
            }
        }
    };
}

inputs! {
    displacement_m, "m", "relative displacement, negative in compression";
    velocity_m_s, "m/s", "relative velocity, negative in compression";
    current_1_a, "A", "current command of valve 1";
    current_2_a, "A", "current command of valve 2 (unused by a single-accumulator strut)";
}
