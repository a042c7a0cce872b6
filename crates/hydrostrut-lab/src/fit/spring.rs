//! The spring fit: accumulator and oil parameters from a slow spring test, by
//! Levenberg-Marquardt least squares on the force residual ([`hydrostrut::solve`]).

use super::FitError;
use hydrostrut::accumulator::AccumulatorParams;
use hydrostrut::config::{StrutConfig, StrutData, OIL};
use hydrostrut::input::InputSeries;
use hydrostrut::simulate::simulate_collect;
use hydrostrut::solve::{levenberg_marquardt_with, LmOptions};
use hydrostrut::strut::OilParams;
use hydrostrut::table::Table;

/// A parameter of the spring fit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpringParameter {
    /// `accumulator_1.charge_volume_m3`.
    ChargeVolume,
    /// `oil.volume_m3`.
    OilVolume,
    /// `oil.bulk_modulus_pa`.
    BulkModulus,
    /// `accumulator_1.thermal_time_constant_s`.
    ThermalTimeConstant,
}

impl SpringParameter {
    /// Every parameter the spring fit can fit.
    pub const ALL: [SpringParameter; 4] = [
        Self::ChargeVolume,
        Self::OilVolume,
        Self::BulkModulus,
        Self::ThermalTimeConstant,
    ];

    /// What `fit spring` fits unless told otherwise: the charge volume, the oil volume and the
    /// thermal time constant.
    pub const DEFAULT: [SpringParameter; 3] = [
        Self::ChargeVolume,
        Self::OilVolume,
        Self::ThermalTimeConstant,
    ];

    /// The configuration section and field name.
    pub fn qualified(self) -> (&'static str, &'static str) {
        match self {
            Self::ChargeVolume => ("accumulator_1", AccumulatorParams::KEYS.charge_volume_m3),
            Self::OilVolume => (OIL, OilParams::KEYS.volume_m3),
            Self::BulkModulus => (OIL, OilParams::KEYS.bulk_modulus_pa),
            Self::ThermalTimeConstant => (
                "accumulator_1",
                AccumulatorParams::KEYS.thermal_time_constant_s,
            ),
        }
    }

    /// The configuration field name.
    pub fn field(self) -> &'static str {
        self.qualified().1
    }

    /// The parameter named `name`: its field name, or `section.field`.
    pub fn parse(name: &str) -> Result<Self, FitError> {
        Self::ALL
            .into_iter()
            .find(|p| {
                let (section, key) = p.qualified();
                name == key || name == hydrostrut::params::qualified(section, key)
            })
            .ok_or_else(|| {
                let known: Vec<&str> = Self::ALL.iter().map(|p| p.field()).collect();
                FitError::Refused(format!(
                    "unknown spring parameter `{name}` (one of {})",
                    known.join(", ")
                ))
            })
    }

    fn get(self, c: &StrutConfig) -> f64 {
        match self {
            Self::ChargeVolume => c.accumulator_1.charge_volume_m3,
            Self::OilVolume => c.oil.volume_m3,
            Self::BulkModulus => c.oil.bulk_modulus_pa,
            Self::ThermalTimeConstant => c.accumulator_1.thermal_time_constant_s,
        }
    }

    fn set(self, c: &mut StrutConfig, v: f64) {
        match self {
            Self::ChargeVolume => c.accumulator_1.charge_volume_m3 = v,
            Self::OilVolume => c.oil.volume_m3 = v,
            Self::BulkModulus => c.oil.bulk_modulus_pa = v,
            Self::ThermalTimeConstant => c.accumulator_1.thermal_time_constant_s = v,
        }
    }
}

/// A fitted spring parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fitted {
    /// Which.
    pub parameter: SpringParameter,
    /// Value, in the field's unit.
    pub value: f64,
    /// Standard uncertainty (one sigma, from the covariance of the fit), in the field's unit.
    pub sigma: f64,
}

/// Result of [`fit_spring`].
#[derive(Debug, Clone, PartialEq)]
pub struct SpringFit {
    /// Fitted parameters.
    pub parameters: Vec<Fitted>,
    /// RMS of the remaining force error, N.
    pub rms_n: f64,
    /// The fitted configuration.
    pub config: StrutConfig,
    /// Levenberg-Marquardt iterations.
    pub iterations: usize,
}

/// Fits `parameters` of `config` (with its data tables `data`) to a slow spring test
/// (`time_s`, `displacement_m`, `current_1_a` or `current_cmd_1_a`, `force_n`; see
/// [`super::read_recording`]) by Levenberg-Marquardt least squares on the force residual, with
/// parameters scaled by their starting values (`x = x0 exp(u)`, so they stay positive) and the
/// Jacobian by central differences. The uncertainty is `sigma = sqrt(diag((J'J)^-1) s^2)`,
/// `s^2` the residual variance. `V_oil` and `beta` enter the model only as `V_oil / beta`, so
/// fitting both at once is refused: fit one with the other fixed.
pub fn fit_spring(
    config: &StrutConfig,
    data: &StrutData,
    recording: &Table,
    parameters: &[SpringParameter],
) -> Result<SpringFit, FitError> {
    fit_spring_with(config, data, recording, parameters, |_, _| {})
}

/// As [`fit_spring`], telling `progress` each iteration and the RMS force error after it (N).
pub fn fit_spring_with(
    config: &StrutConfig,
    data: &StrutData,
    recording: &Table,
    parameters: &[SpringParameter],
    mut progress: impl FnMut(usize, f64),
) -> Result<SpringFit, FitError> {
    if parameters.contains(&SpringParameter::OilVolume)
        && parameters.contains(&SpringParameter::BulkModulus)
    {
        return Err(FitError::Refused("oil.volume_m3 and oil.bulk_modulus_pa enter the model only as their ratio: fit one of them, not both".into()));
    }
    if parameters.is_empty() {
        return Err(FitError::Refused("no parameter to fit".into()));
    }
    let mut t = recording.clone();
    if t.column("current_1_a").is_none() {
        t.names.push("current_1_a".into());
        t.columns.push(vec![0.0; t.len()]);
    }
    let series = InputSeries::from_table(&t)?;
    let measured = t
        .column("force_n")
        .ok_or_else(|| super::missing(&t, "force_n"))?
        .to_vec();
    let x0: Vec<f64> = parameters.iter().map(|p| p.get(config)).collect();
    for (p, v) in parameters.iter().zip(&x0) {
        if !(v.is_finite() && *v > 0.0) {
            return Err(FitError::Refused(format!(
                "the starting value of {} ({v}) must be finite and positive",
                p.field()
            )));
        }
    }
    let model = |u: &[f64]| -> Result<Vec<f64>, FitError> {
        let mut c = config.clone();
        for ((p, x), ui) in parameters.iter().zip(&x0).zip(u) {
            p.set(&mut c, x * ui.exp());
        }
        let strut = c.build_with(data)?;
        let rows = simulate_collect(&strut, &series)?;
        Ok(rows
            .iter()
            .zip(&measured)
            .map(|(o, m)| o.force_n - m)
            .collect())
    };
    let np = parameters.len();
    let n_samples = measured.len().max(1) as f64;
    let fit = levenberg_marquardt_with(model, vec![0.0; np], &LmOptions::default(), |k, cost| {
        progress(k, (cost / n_samples).sqrt())
    })?;
    let n = fit.residuals.len();
    let dof = (n as f64 - np as f64).max(1.0);
    let s2 = fit.cost / dof;
    let jac = &fit.jacobian;
    let jtj = jac.transpose() * jac;
    let diverged = |why: String| Err(FitError::Refused(format!("fit spring diverged: {why}")));
    // an ill-conditioned J'J: the data do not tell the parameters apart (or one is inert)
    let eig = jtj.clone().symmetric_eigenvalues();
    let (lo, hi) = eig.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), e| {
        (lo.min(*e), hi.max(*e))
    });
    if !(lo > 0.0 && hi / lo < 1e12) {
        return diverged(format!(
            "J'J is singular or ill-conditioned (eigenvalues {lo:.3e} .. {hi:.3e}): the recording does not determine {} separately",
            parameters.iter().map(|p| p.field()).collect::<Vec<_>>().join(", ")
        ));
    }
    if !(fit.cost.is_finite() && fit.cost < fit.initial_cost) && fit.initial_cost > 0.0 {
        return diverged(format!(
            "the force error did not decrease (RMS {:.4e} N from {:.4e} N)",
            (fit.cost / n as f64).sqrt(),
            (fit.initial_cost / n as f64).sqrt()
        ));
    }
    let cov = jtj
        .try_inverse()
        .unwrap_or_else(|| nalgebra::DMatrix::from_element(np, np, f64::INFINITY));
    let mut fitted = config.clone();
    let mut out = Vec::new();
    for (j, p) in parameters.iter().enumerate() {
        let value = x0[j] * fit.u[j].exp();
        p.set(&mut fitted, value);
        // d value / d u = value
        let sigma = value * (cov[(j, j)] * s2).sqrt();
        if !(value.is_finite() && sigma.is_finite() && value > 0.0) {
            return diverged(format!("{} = {value:e} +- {sigma:e}", p.field()));
        }
        // a factor of 1000 from the start: a parameter run away to a physical bound
        if fit.u[j].abs() > 1e3f64.ln() {
            return diverged(format!(
                "{} ran from {:e} to {value:e}, a factor of {:.0}: it is not determined by the recording (or the model does not describe it)",
                p.field(),
                x0[j],
                fit.u[j].abs().exp()
            ));
        }
        if sigma > value {
            return diverged(format!(
                "{} = {value:e} +- {sigma:e}: the uncertainty exceeds the value",
                p.field()
            ));
        }
        out.push(Fitted {
            parameter: *p,
            value,
            sigma,
        });
    }
    // the fitted configuration must be one the model accepts
    if let Err(e) = fitted.build_with(data) {
        return diverged(format!("the fitted configuration is invalid: {e}"));
    }
    Ok(SpringFit {
        parameters: out,
        rms_n: (fit.cost / n as f64).sqrt(),
        config: fitted,
        iterations: fit.iterations,
    })
}
