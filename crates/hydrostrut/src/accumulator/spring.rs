//! An accumulator as a strut's branch holds it: behind the oil it has received, with the oil's
//! compliance lumped with it (the paper's Eqs. 7-8), so that every branch type (the 4S4CVD's
//! valve branches, a circuit's restriction branches) steps its gas through one piece of code.
//!
//! ```text
//! V_gas = V_0 - V_oil,in + kappa (P - p_atm)                          (Eqs. 7-8)
//! ```

use super::{Accumulator, AdvanceError, Finished, GasState, Predictor, Prepared};

/// An accumulator behind its oil: the gas, its charge volume `V_0` and the oil compliance
/// `kappa` lumped with it.
#[derive(Debug, Clone)]
pub(crate) struct GasSpring {
    /// The accumulator.
    pub acc: Accumulator,
    /// Charge volume `V_0`, m3.
    pub v0_m3: f64,
    /// Oil compliance lumped with this accumulator `kappa`, m3/Pa.
    pub kappa_m3_pa: f64,
}

impl GasSpring {
    /// The accumulator `acc` at its own charge volume, with compliance `kappa_m3_pa` (m3/Pa).
    pub fn new(acc: Accumulator, kappa_m3_pa: f64) -> Self {
        Self {
            v0_m3: acc.params().charge_volume_m3,
            acc,
            kappa_m3_pa,
        }
    }

    /// The end state of a step prepared as `prep` having received `received` m3 of oil in
    /// total, `p_atm` (Pa) the oil's filling pressure.
    #[inline]
    pub fn finish(
        &self,
        prep: &Prepared,
        received: f64,
        p_atm: f64,
    ) -> Result<GasState, AdvanceError> {
        self.acc
            .finish(prep, self.v0_m3 - received, self.kappa_m3_pa, p_atm)
    }

    /// As [`GasSpring::finish`], with the sensitivity of the end pressure (for a flow split).
    #[inline]
    pub fn finish_with(
        &self,
        prep: &Prepared,
        received: f64,
        p_atm: f64,
    ) -> Result<Finished, AdvanceError> {
        self.acc
            .finish_with(prep, self.v0_m3 - received, self.kappa_m3_pa, p_atm)
    }

    /// The end state of a step in which no oil passes (`gas` the state at its start, holding
    /// `received` m3): [`Accumulator::hold`].
    #[inline]
    pub fn hold(
        &self,
        gas: &GasState,
        received: f64,
        prep: &Prepared,
        p_atm: f64,
    ) -> Result<GasState, AdvanceError> {
        self.acc
            .hold(gas, prep, self.v0_m3 - received, self.kappa_m3_pa, p_atm)
    }

    /// The end pressure as a polynomial in the volume received ([`Accumulator::predictor`]),
    /// for [`GasSpring::predict`].
    #[inline]
    pub fn predictor(&self, prep: &Prepared, p_atm: f64) -> Predictor {
        self.acc.predictor(prep, self.kappa_m3_pa, p_atm)
    }

    /// The predicted end pressure, Pa, and stiffness `dP/d(received)`, Pa/m3, having received
    /// `received` m3 in total.
    #[inline]
    pub fn predict(&self, predictor: &Predictor, received: f64) -> (f64, f64) {
        let (p, dp_dv) = predictor.at(self.v0_m3 - received);
        (p, -dp_dv)
    }

    /// Equilibrium at the ambient temperature with `received` m3 of oil in the accumulator.
    pub fn equilibrium(&self, received: f64, p_atm: f64) -> Result<GasState, AdvanceError> {
        self.acc
            .equilibrium(self.v0_m3 - received, self.kappa_m3_pa, p_atm)
    }
}
