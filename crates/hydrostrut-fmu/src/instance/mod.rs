//! The FMU instance as a safe state machine, apart from the C boundary: instantiation from the
//! packaged configuration, parameters, initialisation, steps, saved states. Every method returns
//! a `Result` whose error message the FFI layer logs; nothing here touches a raw pointer.
//!
//! ## Inputs over a communication step
//! A standard co-simulation master sets the inputs at `t_k`, then calls `fmi2DoStep(t_k, h)`.
//! The inputs set are the values at `t_k`; the strut steps to `t_k + h` along the inputs' own
//! trajectory, carried over the step as a Taylor polynomial:
//!
//! ```text
//! u(t_k + h) = u_k + h u'_k + h^2/2 u''_k
//! ```
//!
//! with the derivatives the master sends (`fmi2SetRealInputDerivatives`, orders 1 and 2), or
//! else: for the displacement `x' = v` (the velocity input) and `x''` the velocity's rate; for
//! the velocity, the derivatives of the polynomial through its last three samples (two: a line;
//! one: held). The valve currents are held over the step (zero-order hold), as the valves see
//! their commands.
//!
//! ```text
//! Instantiated --enter_initialization--> Initialization --exit_initialization--> Stepping
//!       ^                                                                  |  do_step
//!       +------------------------------ reset ----------------------------+--> Terminated, Failed
//! ```

mod extrapolation;
mod setting;
#[cfg(test)]
mod tests;

use crate::variables::{self, Causality, Variable};
use extrapolation::velocity_rates;
use hydrostrut::config::{StrutConfig, StrutData};
use hydrostrut::input::StrutInput;
use hydrostrut::strut::{StepOutput, Strut, StrutModel, StrutState, OUTPUT_COLUMNS};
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
    /// Derivatives of the inputs set by the master for the next step, by input and order.
    derivatives: [[Option<f64>; 2]; 4],
    /// The last samples `(t, x, v)` before the current one, newest first.
    history: [Option<(f64, f64, f64)>; 2],
    /// The data tables of the configuration, read once.
    data: Option<StrutData>,
    strut: Option<Strut>,
    state: Option<StrutState>,
    output: StepOutput,
    /// In initialisation mode, the equilibrium outputs at the inputs set (renewed when a value
    /// is set).
    initial: Option<[f64; OUTPUT_COLUMNS.len()]>,
    phase: Phase,
    start_time: f64,
    time: f64,
}

/// A saved state for `fmi2GetFMUstate` / `fmi2SetFMUstate`.
#[derive(Debug, Clone, Copy)]
pub struct Saved {
    inputs: [f64; 4],
    history: [Option<(f64, f64, f64)>; 2],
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
            derivatives: [[None; 2]; 4],
            history: [None; 2],
            data: None,
            strut: None,
            state: None,
            output: StepOutput::default(),
            initial: None,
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

    /// The inputs at `t + h`, carried over the step from the inputs at `t` (module docs).
    fn input_after(&self, t: f64, h: f64) -> StrutInput {
        let [x, v, i1, i2] = self.inputs;
        // the velocity's first and second derivatives: the master's, or from the samples
        let (dv, ddv) = match self.derivatives[1] {
            [Some(d1), d2] => (d1, d2.unwrap_or(0.0)),
            _ => velocity_rates(t, v, &self.history),
        };
        let taylor = |u: f64, d1: f64, d2: f64| u + h * (d1 + 0.5 * h * d2);
        let (dx, ddx) = match self.derivatives[0] {
            [Some(d1), d2] => (d1, d2.unwrap_or(dv)),
            _ => (v, dv),
        };
        StrutInput {
            displacement_m: taylor(x, dx, ddx),
            velocity_m_s: taylor(v, dv, ddv),
            current_1_a: i1,
            current_2_a: i2,
        }
    }

    /// `fmi2SetRealInputDerivatives`: derivative of `order` (1 or 2) of input `vr` over the next
    /// step.
    pub fn set_input_derivative(&mut self, vr: u32, order: i32, value: f64) -> Result<(), String> {
        let (_, v) = self.variable(vr)?;
        if v.causality != Causality::Input {
            return Err(format!("{} is not an input", v.name));
        }
        if !(order == 1 || order == 2) {
            return Err(format!(
                "input derivatives of order {order} are not supported (1 and 2 are)"
            ));
        }
        if !value.is_finite() {
            return Err(format!("derivative of {} is {value}", v.name));
        }
        let index = v.index;
        self.derivatives[index][order as usize - 1] = Some(value);
        Ok(())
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

    /// The strut of the configuration with the parameters set, started in equilibrium at the
    /// inputs set.
    fn started(&mut self) -> Result<(Strut, StrutState, StepOutput), String> {
        let cfg = self.configured().map_err(|e| format!("parameters: {e}"))?;
        if self.data.is_none() {
            let data =
                hydrostrut::io::load_data(&cfg, &self.base_dir).map_err(|e| e.to_string())?;
            self.data = Some(data);
        }
        let data = self.data.as_ref().expect("loaded");
        let strut = cfg.build_with(data).map_err(|e| e.to_string())?;
        let (state, out) = strut
            .start(self.start_time, &self.input())
            .map_err(|e| e.to_string())?;
        Ok((strut, state, out))
    }

    /// `fmi2ExitInitializationMode`: builds the strut with the parameters set and starts it in
    /// equilibrium at the inputs set.
    pub fn exit_initialization(&mut self) -> Result<(), String> {
        if self.phase != Phase::Initialization {
            return Err("fmi2ExitInitializationMode is allowed only in initialisation mode".into());
        }
        match self.started() {
            Ok((strut, state, out)) => {
                self.state = Some(state);
                self.output = out;
                self.strut = Some(strut);
                self.initial = None;
                self.phase = Phase::Stepping;
                Ok(())
            }
            Err(e) => {
                self.phase = Phase::Failed;
                Err(e)
            }
        }
    }

    /// What is doubtful but usable about the strut's data once initialised
    /// ([`hydrostrut::strut::Strut::warnings`]).
    pub fn warnings(&self) -> Vec<String> {
        self.strut
            .as_ref()
            .map(|s| s.warnings())
            .unwrap_or_default()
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

    /// The value of variable `vr`. Outputs are those of the last step; in initialisation mode
    /// the equilibrium at the inputs and parameters set; before it, an error.
    pub fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        // called for every variable at every step: nothing is allocated unless it fails
        let (k, v) = self.variable(vr)?;
        if v.integer {
            return Err(format!(
                "{} is an Integer variable (fmi2GetInteger)",
                v.name
            ));
        }
        let (causality, index) = (v.causality, v.index);
        Ok(match causality {
            Causality::Input => self.inputs[index],
            Causality::Output => match self.phase {
                Phase::Instantiated => {
                    return Err(format!(
                        "output {} is defined from initialisation mode on (fmi2EnterInitializationMode)",
                        self.variables[k].name
                    ))
                }
                Phase::Initialization => {
                    let values = match self.initial {
                        Some(v) => v,
                        None => {
                            let (strut, state, out) = self.started()?;
                            let v = strut.values(&state, &out);
                            self.initial = Some(v);
                            v
                        }
                    };
                    values[index]
                }
                _ => match (&self.strut, &self.state) {
                    (Some(strut), Some(state)) => strut.values(state, &self.output)[index],
                    _ => self.output.values_with(&Default::default())[index],
                },
            },
            Causality::Parameter => self.parameters[k].or(self.variables[k].start).unwrap_or(f64::NAN),
        })
    }

    /// `fmi2DoStep(t, h)`: advances the strut from `t` to `t + h` along the inputs set at `t`,
    /// carried over the step (module docs), with the currents held.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        if self.phase == Phase::Failed {
            return Err(format!(
                "the instance has failed (at t = {} s): reset it with fmi2Reset or free it",
                self.time
            ));
        }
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
        // a bad input is named as the importer set it, before the step carries it into others
        for (k, name) in [
            "displacement_m",
            "velocity_m_s",
            "current_1_a",
            "current_2_a",
        ]
        .iter()
        .enumerate()
        {
            if !self.inputs[k].is_finite() {
                return Err(format!(
                    "t = {} s: input `{name}` = {} must be finite",
                    self.time, self.inputs[k]
                ));
            }
        }
        let input = self.input_after(self.time, h);
        let (strut, state) = match (&self.strut, &mut self.state) {
            (Some(s), Some(st)) => (s, st),
            _ => return Err("fmi2DoStep: not initialised".into()),
        };
        match strut.step(state, h, &input) {
            Ok(out) => {
                self.output = out;
                self.history = [
                    Some((self.time, self.inputs[0], self.inputs[1])),
                    self.history[0],
                ];
                self.derivatives = [[None; 2]; 4];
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
            history: self.history,
            state: self.state,
            output: self.output,
            phase: self.phase,
            time: self.time,
        }
    }

    /// `fmi2SetFMUstate`; a state of a strut of the other layout is refused.
    pub fn restore(&mut self, s: &Saved) -> Result<(), String> {
        let mine = self.config.accumulator_2.is_some();
        let theirs = match s.state {
            Some(StrutState::Dual(_)) => Some(true),
            Some(StrutState::Single(_)) => Some(false),
            Some(StrutState::Circuit(_)) | None => None,
        };
        let kinds = (
            s.state.as_ref().map(std::mem::discriminant),
            self.state.as_ref().map(std::mem::discriminant),
        );
        let other_kind = matches!(kinds, (Some(a), Some(b)) if a != b);
        if other_kind || theirs.is_some_and(|t| t != mine) {
            return Err("the saved state belongs to an FMU of the other layout".into());
        }
        self.inputs = s.inputs;
        self.history = s.history;
        self.state = s.state;
        self.output = s.output;
        self.phase = s.phase;
        self.time = s.time;
        Ok(())
    }
}
