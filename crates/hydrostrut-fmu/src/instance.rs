//! The FMU instance as a safe state machine, apart from the C boundary: instantiation from the
//! packaged configuration, parameters, initialisation, steps, saved states. Every method returns
//! a `Result` whose error message the FFI layer logs; nothing here touches a raw pointer.
//!
//! ```text
//! Instantiated --enter_initialization--> Initialization --exit_initialization--> Stepping
//!       ^                                                                  |  do_step
//!       +------------------------------ reset ----------------------------+--> Terminated, Failed
//! ```

use crate::variables::{self, Causality, Variable};
use hydrostrut::config::StrutConfig;
use hydrostrut::input::StrutInput;
use hydrostrut::strut::{StepOutput, Strut, StrutModel, StrutState};
use std::path::{Path, PathBuf};

/// Where an instance is in the FMI state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// After `fmi2Instantiate` (and `fmi2SetupExperiment`).
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    Initialization,
    /// Initialised: `fmi2DoStep` may be called.
    Stepping,
    /// After `fmi2Terminate`.
    Terminated,
    /// After an error: only freeing, resetting and reading are allowed.
    Failed,
}

/// One FMU instance: its configuration, parameters, inputs, strut and state.
pub struct Instance {
    config: StrutConfig,
    base_dir: PathBuf,
    variables: Vec<Variable>,
    /// Parameter values set by the importer, by variable index.
    parameters: Vec<Option<f64>>,
    inputs: [f64; 4],
    strut: Option<Strut>,
    state: Option<StrutState>,
    output: StepOutput,
    phase: Phase,
    start_time: f64,
    time: f64,
}

/// A saved state for `fmi2GetFMUstate` / `fmi2SetFMUstate`.
#[derive(Debug, Clone, Copy)]
pub struct Saved {
    inputs: [f64; 4],
    state: Option<StrutState>,
    output: StepOutput,
    phase: Phase,
    time: f64,
}

impl Instance {
    /// An instance of the FMU whose resources are in `resources` (the packaged `config.toml`
    /// and data files); `guid`, if given, must match the packaged configuration's.
    pub fn from_resources(resources: &Path, guid: Option<&str>) -> Result<Self, String> {
        let path = resources.join("config.toml");
        let text = std::fs::read_to_string(&path)
            .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
        let config = hydrostrut::io::parse_config(&text, &path.display().to_string())
            .map_err(|e| e.to_string())?;
        let expected = crate::model_description::guid(&text);
        if let Some(g) = guid {
            if g != expected {
                return Err(format!(
                    "GUID {g} does not match the FMU's resources ({expected})"
                ));
            }
        }
        Ok(Self::new(config, resources.to_path_buf()))
    }

    /// An instance of `config` whose data files are relative to `base_dir`.
    pub fn new(config: StrutConfig, base_dir: PathBuf) -> Self {
        let variables = variables::variables(&config);
        let n = variables.len();
        Self {
            config,
            base_dir,
            variables,
            parameters: vec![None; n],
            inputs: [0.0; 4],
            strut: None,
            state: None,
            output: StepOutput::default(),
            phase: Phase::Instantiated,
            start_time: 0.0,
            time: 0.0,
        }
    }

    /// The phase.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The FMU's time, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Marks the instance failed (after an error the host must reset or free it).
    pub fn fail(&mut self) {
        self.phase = Phase::Failed;
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(&mut self, start_time: f64) -> Result<(), String> {
        if self.phase != Phase::Instantiated {
            return Err("fmi2SetupExperiment is allowed only after fmi2Instantiate".into());
        }
        if !start_time.is_finite() {
            return Err("startTime is not finite".into());
        }
        self.start_time = start_time;
        self.time = start_time;
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization(&mut self) -> Result<(), String> {
        if self.phase != Phase::Instantiated {
            return Err("fmi2EnterInitializationMode is allowed only after fmi2Instantiate or fmi2SetupExperiment".into());
        }
        self.phase = Phase::Initialization;
        Ok(())
    }

    fn input(&self) -> StrutInput {
        StrutInput::from_values(self.inputs)
    }

    /// The configuration with the parameter values set by the importer.
    fn configured(&self) -> Result<StrutConfig, String> {
        let mut cfg = self.config.clone();
        for (v, value) in self.variables.iter().zip(&self.parameters) {
            if let (Causality::Parameter, Some(x)) = (v.causality, value) {
                let (section, key) = v.name.split_once('.').unwrap_or(("", v.name.as_str()));
                cfg.set_f64(section, key, *x).map_err(|e| e.to_string())?;
            }
        }
        Ok(cfg)
    }

    /// `fmi2ExitInitializationMode`: builds the strut with the parameters set and starts it in
    /// equilibrium at the inputs set.
    pub fn exit_initialization(&mut self) -> Result<(), String> {
        if self.phase != Phase::Initialization {
            return Err("fmi2ExitInitializationMode is allowed only in initialisation mode".into());
        }
        let cfg = self.configured().map_err(|e| format!("parameters: {e}"))?;
        let strut = cfg.build(&self.base_dir).map_err(|e| e.to_string())?;
        match strut.start(self.start_time, &self.input()) {
            Ok((state, out)) => {
                self.state = Some(state);
                self.output = out;
                self.strut = Some(strut);
                self.phase = Phase::Stepping;
                Ok(())
            }
            Err(e) => {
                self.phase = Phase::Failed;
                Err(e.to_string())
            }
        }
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) {
        self.phase = Phase::Terminated;
    }

    /// `fmi2Reset`: back to the state after instantiation.
    pub fn reset(&mut self) {
        let (config, base_dir) = (self.config.clone(), self.base_dir.clone());
        *self = Self::new(config, base_dir);
    }

    fn variable(&self, vr: u32) -> Result<(usize, &Variable), String> {
        self.variables
            .iter()
            .enumerate()
            .find(|(_, v)| v.vr == vr)
            .ok_or_else(|| format!("no variable with value reference {vr}"))
    }

    /// The value of variable `vr`.
    pub fn get_real(&self, vr: u32) -> Result<f64, String> {
        let (k, v) = self.variable(vr)?;
        Ok(match v.causality {
            Causality::Input => self.inputs[v.index],
            Causality::Output => self.output.values()[v.index],
            Causality::Parameter => self.parameters[k].or(v.start).unwrap_or(f64::NAN),
        })
    }

    /// Sets variable `vr` (inputs at any time before termination, parameters before
    /// initialisation ends).
    pub fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        if matches!(self.phase, Phase::Terminated | Phase::Failed) {
            return Err("fmi2SetReal after termination or an error".into());
        }
        let (k, v) = self.variable(vr)?;
        let (causality, index, name) = (v.causality, v.index, v.name.clone());
        match causality {
            Causality::Input => {
                self.inputs[index] = value;
                Ok(())
            }
            Causality::Output => Err(format!("{name} is an output and cannot be set")),
            Causality::Parameter => {
                if matches!(self.phase, Phase::Instantiated | Phase::Initialization) {
                    self.parameters[k] = Some(value);
                    Ok(())
                } else {
                    Err(format!("parameter {name} is fixed after initialisation"))
                }
            }
        }
    }

    /// `fmi2DoStep(t, h)`: advances the strut by `h` to the inputs set before the call (their
    /// displacement and velocity are those at `t + h`, the currents held over the step).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        if self.phase != Phase::Stepping {
            return Err("fmi2DoStep is allowed only after fmi2ExitInitializationMode".into());
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(format!(
                "fmi2DoStep: communication step size {h} must be finite and positive"
            ));
        }
        if !t.is_finite() || (t - self.time).abs() > 1e-9 * h.max(t.abs()).max(1.0) {
            return Err(format!(
                "fmi2DoStep: currentCommunicationPoint {t} differs from the FMU's time {}",
                self.time
            ));
        }
        let input = self.input();
        let (strut, state) = match (&self.strut, &mut self.state) {
            (Some(s), Some(st)) => (s, st),
            _ => return Err("fmi2DoStep: not initialised".into()),
        };
        match strut.step(state, h, &input) {
            Ok(out) => {
                self.output = out;
                self.time = t + h;
                Ok(())
            }
            Err(e) => {
                self.phase = Phase::Failed;
                Err(e.to_string())
            }
        }
    }

    /// `fmi2GetFMUstate`.
    pub fn save(&self) -> Saved {
        Saved {
            inputs: self.inputs,
            state: self.state,
            output: self.output,
            phase: self.phase,
            time: self.time,
        }
    }

    /// `fmi2SetFMUstate`.
    pub fn restore(&mut self, s: &Saved) {
        self.inputs = s.inputs;
        self.state = s.state;
        self.output = s.output;
        self.phase = s.phase;
        self.time = s.time;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vr(i: &Instance, name: &str) -> u32 {
        i.variables.iter().find(|v| v.name == name).unwrap().vr
    }

    #[test]
    fn the_state_machine_runs_and_refuses_calls_out_of_order() {
        let mut i = Instance::new(StrutConfig::full_layout(), PathBuf::from("."));
        assert!(i.do_step(0.0, 1e-3).is_err());
        assert!(i.exit_initialization().is_err());
        i.setup_experiment(0.0).unwrap();
        i.set_real(vr(&i, "accumulator_2.charge_pressure_pa"), 4e6)
            .unwrap();
        i.enter_initialization().unwrap();
        i.exit_initialization().unwrap();
        assert_eq!(i.phase(), Phase::Stepping);
        // the parameter reached the model: accumulator 2 at rest at its charge
        let p2 = i.get_real(vr(&i, "p_gas_2_pa")).unwrap();
        assert!((p2 / 4e6 - 1.0).abs() < 0.02, "{p2}");
        assert!(i
            .set_real(vr(&i, "accumulator_2.charge_pressure_pa"), 5e6)
            .is_err());
        assert!(i.set_real(vr(&i, "force_n"), 1.0).is_err());
        i.set_real(vr(&i, "displacement_m"), -1e-4).unwrap();
        i.set_real(vr(&i, "velocity_m_s"), -0.1).unwrap();
        let saved = i.save();
        i.do_step(0.0, 1e-3).unwrap();
        let f1 = i.get_real(vr(&i, "force_n")).unwrap();
        assert!(i.do_step(0.0, 1e-3).is_err(), "time mismatch is refused");
        i.restore(&saved);
        i.do_step(0.0, 1e-3).unwrap();
        assert_eq!(i.get_real(vr(&i, "force_n")).unwrap(), f1);
        i.reset();
        assert_eq!(i.phase(), Phase::Instantiated);
    }

    #[test]
    fn a_step_error_fails_the_instance() {
        let mut i = Instance::new(StrutConfig::test_layout(), PathBuf::from("."));
        i.enter_initialization().unwrap();
        i.exit_initialization().unwrap();
        i.set_real(vr(&i, "current_1_a"), 9.0).unwrap();
        assert!(i.do_step(0.0, 1e-3).unwrap_err().contains("current"));
        assert_eq!(i.phase(), Phase::Failed);
        assert!(i.set_real(vr(&i, "current_1_a"), 0.0).is_err());
    }

    #[test]
    fn an_invalid_parameter_is_named_at_initialisation() {
        let mut i = Instance::new(StrutConfig::test_layout(), PathBuf::from("."));
        i.set_real(vr(&i, "oil.bulk_modulus_pa"), -1.0).unwrap();
        i.enter_initialization().unwrap();
        let e = i.exit_initialization().unwrap_err();
        assert!(e.contains("oil.bulk_modulus_pa"), "{e}");
    }
}
