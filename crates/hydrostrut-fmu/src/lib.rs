//! An FMI 2.0 co-simulation FMU of the hydrostrut strut.
//!
//! Inputs: relative displacement, relative velocity and the two valve currents, held over each
//! communication step; outputs: every quantity of the step (force, pressures, temperatures, valve
//! drops, flows, equilibrium error); parameters: the numeric parameters of the configuration,
//! with units. The configuration and any data files travel in the FMU's `resources/`.
//!
//! Semantics (a standard master's call order: inputs at `t_k`, then `fmi2DoStep(t_k, h)`): the
//! inputs set are the values at `t_k`; after `fmi2ExitInitializationMode` the strut starts in
//! equilibrium at the inputs set then (and in initialisation mode the outputs are that
//! equilibrium); `fmi2DoStep(t, h)` advances it to `t + h` along the inputs carried over the step
//! by their derivatives (sent by the master, or extrapolated: see [`instance`]) with the currents
//! held, and the outputs are those at `t + h`.
//!
//! Read in this order:
//! - [`variables`]: the variables, from the library's input, output and parameter tables;
//! - [`model_description`]: `modelDescription.xml` written from them;
//! - [`instance`]: the instance as a safe state machine (unit-tested without the C boundary);
//! - [`ffi`]: the C types and the 34 exported functions, each catching panics and checking its
//!   arguments; [`uri`]: the resource location.
//!
//! Each instance owns its strut and state, so instances in one process are independent.

#![allow(non_camel_case_types, non_snake_case, clippy::missing_safety_doc)]

pub mod ffi;
pub mod instance;
pub mod model_description;
pub mod uri;
pub mod variables;

#[cfg(test)]
mod tests {
    use crate::ffi::lifecycle::{fmi2DoStep, fmi2Instantiate};
    use crate::ffi::values::fmi2GetReal;
    use crate::ffi::FMI2_ERROR;
    use hydrostrut::config::StrutConfig;

    #[test]
    fn model_description_lists_every_output_in_the_structure() {
        let cfg = StrutConfig::full_layout();
        let text = hydrostrut::io::render_config(&cfg).unwrap();
        let xml = crate::model_description::model_description(&cfg, &text);
        let outputs = xml.matches("causality=\"output\"").count();
        assert_eq!(xml.matches("<Unknown ").count(), 2 * outputs);
        assert!(
            xml.contains("name=\"force_n\"")
                && xml.contains("name=\"accumulator_2.charge_volume_m3\"")
        );
        assert_eq!(xml.matches("causality=\"input\"").count(), 4);
    }

    #[test]
    fn null_instances_and_bad_calls_are_errors() {
        unsafe {
            assert_eq!(fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, 1), FMI2_ERROR);
            assert_eq!(
                fmi2GetReal(
                    std::ptr::null_mut(),
                    std::ptr::null(),
                    1,
                    std::ptr::null_mut()
                ),
                FMI2_ERROR
            );
            assert!(fmi2Instantiate(
                std::ptr::null(),
                1,
                std::ptr::null(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0
            )
            .is_null());
        }
    }
}
