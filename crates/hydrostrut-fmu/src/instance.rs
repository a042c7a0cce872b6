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

use crate::variables::{self, Causality, Variable};
use hydrostrut::config::{StrutConfig, StrutData};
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
    initial: Option<StepOutput>,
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
        let (k, v) = self.variable(vr)?;
        let (causality, index, name) = (v.causality, v.index, v.name.clone());
        Ok(match causality {
            Causality::Input => self.inputs[index],
            Causality::Output => match self.phase {
                Phase::Instantiated => {
                    return Err(format!(
                        "output {name} is defined from initialisation mode on (fmi2EnterInitializationMode)"
                    ))
                }
                Phase::Initialization => {
                    if self.initial.is_none() {
                        self.initial = Some(self.started()?.2);
                    }
                    self.initial.expect("computed").values()[index]
                }
                _ => self.output.values()[index],
            },
            Causality::Parameter => self.parameters[k].or(self.variables[k].start).unwrap_or(f64::NAN),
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
        self.initial = None;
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

    /// `fmi2SetFMUstate`.
    pub fn restore(&mut self, s: &Saved) {
        self.inputs = s.inputs;
        self.history = s.history;
        self.state = s.state;
        self.output = s.output;
        self.phase = s.phase;
        self.time = s.time;
    }
}

/// The first and second time derivatives at `t` of the polynomial through the velocity `v` at
/// `t` and the samples of `history` (newest first): a parabola through three, a line through
/// two, constant for one.
fn velocity_rates(t: f64, v: f64, history: &[Option<(f64, f64, f64)>; 2]) -> (f64, f64) {
    match *history {
        [Some((t1, _, v1)), Some((t2, _, v2))] if t > t1 && t1 > t2 => {
            // Newton's divided differences, differentiated at t
            let d01 = (v - v1) / (t - t1);
            let d12 = (v1 - v2) / (t1 - t2);
            let d012 = (d01 - d12) / (t - t2);
            (d01 + d012 * (t - t1), 2.0 * d012)
        }
        [Some((t1, _, v1)), _] if t > t1 => ((v - v1) / (t - t1), 0.0),
        _ => (0.0, 0.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hydrostrut::strut::StrutModel;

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

    /// Drives an instance in a standard master's order (inputs at t_k, then doStep(t_k, h)) on a
    /// 1 Hz, 40 mm sine at 0.6 A, optionally sending the exact input derivatives, and returns
    /// the largest force deviation from the strut stepped with the exact inputs at t_k + h,
    /// relative to the force range.
    fn standard_order_deviation(config: StrutConfig, with_derivatives: bool) -> f64 {
        let w = std::f64::consts::TAU;
        let a = 0.04;
        let at = |t: f64| (-a * (w * t).sin(), -a * w * (w * t).cos());
        let (i1, i2) = (0.6, 1.5 - 0.6);
        let mut inst = Instance::new(config.clone(), PathBuf::from("."));
        let names = [
            "displacement_m",
            "velocity_m_s",
            "current_1_a",
            "current_2_a",
        ];
        let vrs: Vec<u32> = names.iter().map(|n| vr(&inst, n)).collect();
        let force = vr(&inst, "force_n");
        let set = |inst: &mut Instance, t: f64| {
            let (x, v) = at(t);
            for (r, value) in vrs.iter().zip([x, v, i1, i2]) {
                inst.set_real(*r, value).unwrap();
            }
            if with_derivatives {
                let acc = a * w * w * (w * t).sin();
                let jerk = a * w * w * w * (w * t).cos();
                inst.set_input_derivative(vrs[0], 1, v).unwrap();
                inst.set_input_derivative(vrs[0], 2, acc).unwrap();
                inst.set_input_derivative(vrs[1], 1, acc).unwrap();
                inst.set_input_derivative(vrs[1], 2, jerk).unwrap();
            }
        };
        inst.setup_experiment(0.0).unwrap();
        inst.enter_initialization().unwrap();
        set(&mut inst, 0.0);
        let initial = inst.get_real(force).unwrap();
        inst.exit_initialization().unwrap();
        assert_eq!(
            inst.get_real(force).unwrap(),
            initial,
            "initialisation output"
        );
        let strut = config.build(std::path::Path::new(".")).unwrap();
        let exact = |t: f64| {
            let (x, v) = at(t);
            StrutInput {
                displacement_m: x,
                velocity_m_s: v,
                current_1_a: i1,
                current_2_a: i2,
            }
        };
        let (mut state, _) = strut.start(0.0, &exact(0.0)).unwrap();
        let h = 1e-3;
        let (mut worst, mut lo, mut hi) = (0.0f64, f64::INFINITY, f64::NEG_INFINITY);
        for k in 0..1000 {
            let t = k as f64 * h;
            set(&mut inst, t);
            inst.do_step(t, h).unwrap();
            let want = strut.step(&mut state, h, &exact(t + h)).unwrap().force_n;
            let got = inst.get_real(force).unwrap();
            worst = worst.max((got - want).abs());
            lo = lo.min(want);
            hi = hi.max(want);
        }
        worst / (hi - lo)
    }

    #[test]
    fn a_standard_master_gets_the_force_at_the_end_of_the_step() {
        for config in [StrutConfig::test_layout(), StrutConfig::full_layout()] {
            let extrapolated = standard_order_deviation(config.clone(), false);
            assert!(extrapolated < 1e-4, "extrapolated inputs: {extrapolated:e}");
            let carried = standard_order_deviation(config.clone(), true);
            assert!(carried < 1e-5, "the master's derivatives: {carried:e}");
            eprintln!(
                "{:?}: force deviation / range {extrapolated:.1e} extrapolated, {carried:.1e} with the master's derivatives",
                config.layout
            );
        }
    }

    #[test]
    fn outputs_are_defined_from_initialisation_on() {
        let mut i = Instance::new(StrutConfig::test_layout(), PathBuf::from("."));
        let force = vr(&i, "force_n");
        assert!(
            i.get_real(force).is_err(),
            "no outputs before initialisation"
        );
        i.enter_initialization().unwrap();
        let at_rest = i.get_real(force).unwrap();
        assert!(at_rest < -5000.0, "{at_rest}");
        // the equilibrium follows the inputs set in initialisation mode
        i.set_real(vr(&i, "displacement_m"), -0.02).unwrap();
        assert!(i.get_real(force).unwrap() < at_rest);
        assert!(i.set_input_derivative(force, 1, 0.0).is_err());
        assert!(i
            .set_input_derivative(vr(&i, "velocity_m_s"), 3, 0.0)
            .is_err());
    }
}
