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
    fn a_three_branch_circuit_has_its_third_accumulator_as_outputs_and_parameters() {
        let mut cfg = StrutConfig::full_layout().as_circuit().unwrap();
        cfg.accumulator_3 = Some(cfg.accumulator_1);
        let mut third = cfg.branch.as_ref().unwrap()[0].clone();
        third.name = "third".into();
        cfg.branch.as_mut().unwrap().push(third);
        let text = hydrostrut::io::render_config(&cfg).unwrap();
        let xml = crate::model_description::model_description(&cfg, &text);
        for name in [
            "p_gas_3_pa",
            "q_3_m3_s",
            "oil_received_3_m3",
            "accumulator_3.charge_volume_m3",
            "hydraulics.friction_scale",
        ] {
            assert!(xml.contains(&format!("name=\"{name}\"")), "{name}");
        }
        assert!(!xml.contains("name=\"p_gas_4_pa\""));
        assert!(xml.contains("(circuit layout)"));
        // the two-valve flow split's parameters do not reach a circuit's split
        assert!(
            !xml.contains("name=\"flow_split."),
            "a circuit offers flow_split.*"
        );
        let full = crate::model_description::model_description(
            &StrutConfig::full_layout(),
            &hydrostrut::io::render_config(&StrutConfig::full_layout()).unwrap(),
        );
        assert!(full.contains("name=\"flow_split.tolerance_pa\""));
        let outputs = xml.matches("causality=\"output\"").count();
        assert_eq!(xml.matches("<Unknown ").count(), 2 * outputs);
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

    /// A component on a resources folder holding the default configuration of a layout (its
    /// data embedded).
    fn instantiate(layout: hydrostrut::config::Layout) -> *mut std::ffi::c_void {
        let dir = std::env::temp_dir().join(format!(
            "hydrostrut-fmu-test-{}-{layout:?}",
            std::process::id()
        ));
        std::fs::create_dir_all(&dir).unwrap();
        let cfg = StrutConfig::default_for(layout);
        std::fs::write(
            dir.join("config.toml"),
            hydrostrut::io::render_config(&cfg).unwrap(),
        )
        .unwrap();
        let uri = std::ffi::CString::new(format!("file://{}", dir.display())).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                c"t".as_ptr(),
                1,
                std::ptr::null(),
                uri.as_ptr(),
                std::ptr::null(),
                0,
                0,
            )
        };
        assert!(!c.is_null());
        c
    }

    #[test]
    fn double_frees_stale_pointers_and_foreign_states_are_errors_not_crashes() {
        use crate::ffi::lifecycle::{
            fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2FreeInstance,
        };
        use crate::ffi::values::{fmi2FreeFMUstate, fmi2GetFMUstate, fmi2SetFMUstate};
        use crate::ffi::FMI2_OK;
        use hydrostrut::config::Layout;
        unsafe {
            let single = instantiate(Layout::Single);
            let full = instantiate(Layout::Full);
            for c in [single, full] {
                assert_eq!(fmi2EnterInitializationMode(c), FMI2_OK);
                assert_eq!(fmi2ExitInitializationMode(c), FMI2_OK);
            }
            let mut state = std::ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(single, &mut state), FMI2_OK);
            // getting it again updates the same state
            let first = state;
            assert_eq!(fmi2GetFMUstate(single, &mut state), FMI2_OK);
            assert_eq!(state, first);
            assert_eq!(fmi2SetFMUstate(single, state), FMI2_OK);
            // a state of the single layout does not fit the full one
            assert_eq!(fmi2SetFMUstate(full, state), FMI2_ERROR);
            // a pointer that is no state of this FMU
            let mut bogus = 0u64;
            assert_eq!(
                fmi2SetFMUstate(single, &mut bogus as *mut u64 as *mut std::ffi::c_void),
                FMI2_ERROR
            );
            let mut copy = state;
            assert_eq!(fmi2FreeFMUstate(single, &mut state), FMI2_OK);
            assert!(state.is_null());
            assert_eq!(
                fmi2FreeFMUstate(single, &mut copy),
                FMI2_ERROR,
                "double free"
            );
            assert_eq!(fmi2SetFMUstate(single, copy), FMI2_ERROR, "stale state");
            fmi2FreeInstance(single);
            fmi2FreeInstance(single); // a second free is ignored
            assert_eq!(
                fmi2DoStep(single, 0.0, 1e-3, 1),
                FMI2_ERROR,
                "stale instance"
            );
            assert_eq!(fmi2DoStep(full, 0.0, 1e-3, 1), FMI2_OK);
            fmi2FreeInstance(full);
        }
    }
}
