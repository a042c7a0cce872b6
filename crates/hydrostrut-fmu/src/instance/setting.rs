//! Setting variables: the checks of type, causality and phase for `fmi2SetReal` and
//! `fmi2SetInteger` (also without setting, so that a call with many values applies all or
//! none), and Integer access to whole-number parameters.

use super::{Causality, Instance, Phase};

impl Instance {
    /// Sets variable `vr` (inputs at any time before termination, parameters before
    /// initialisation ends).
    pub fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        self.check_set(vr, false)?;
        self.set_value(vr, value)
    }

    /// Whether variable `vr` may be set now as a Real (`integer` false) or an Integer: the
    /// checks of [`Instance::set_real`] and [`Instance::set_integer`] without setting anything,
    /// so that a call with many values applies all of them or none.
    pub fn check_set(&self, vr: u32, integer: bool) -> Result<(), String> {
        if matches!(self.phase, Phase::Terminated | Phase::Failed) {
            return Err("setting a variable after termination or an error".into());
        }
        let (_, v) = self.variable(vr)?;
        if v.integer && !integer {
            return Err(format!(
                "{} is an Integer variable (fmi2SetInteger)",
                v.name
            ));
        }
        if !v.integer && integer {
            return Err(format!("{} is a Real variable (fmi2SetReal)", v.name));
        }
        match v.causality {
            Causality::Input => Ok(()),
            Causality::Output => Err(format!("{} is an output and cannot be set", v.name)),
            Causality::Parameter
                if !matches!(self.phase, Phase::Instantiated | Phase::Initialization) =>
            {
                Err(format!(
                    "parameter {} is fixed after initialisation",
                    v.name
                ))
            }
            Causality::Parameter => Ok(()),
        }
    }

    /// The value of Integer variable `vr` (a whole-number parameter).
    pub fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        let (k, v) = self.variable(vr)?;
        if !v.integer {
            return Err(format!("{} is a Real variable (fmi2GetReal)", v.name));
        }
        let x = self.parameters[k].or(v.start).unwrap_or(0.0);
        Ok(x as i32)
    }

    /// Sets Integer variable `vr` (a whole-number parameter, before initialisation ends).
    pub fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        self.check_set(vr, true)?;
        self.set_value(vr, f64::from(value))
    }

    /// Sets variable `vr` whatever its type, after [`Instance::check_set`] has passed for it
    /// (both callers check first: the checks of type, causality and phase live in one place).
    fn set_value(&mut self, vr: u32, value: f64) -> Result<(), String> {
        let (k, v) = self.variable(vr)?;
        let (causality, index) = (v.causality, v.index);
        self.initial = None;
        match causality {
            Causality::Input => self.inputs[index] = value,
            Causality::Parameter => self.parameters[k] = Some(value),
            Causality::Output => unreachable!("check_set refuses outputs"),
        }
        Ok(())
    }
}
