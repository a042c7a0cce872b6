//! First-order response of the valve to its current command.
//!
//! ```text
//! di_eff/dt = (i_cmd - i_eff) / tau,   tau = tau_close if i_cmd > i_eff else tau_open
//! ```
//!
//! The paper (Section 3.3) adds a 40 ms first-order delay to the current before it reaches the
//! damper model; it measured closing (towards more damping, rising current on its valve) to
//! 1.2 A in under 50 ms, to 0.9 A in about 37 ms, and opening from 1.2 A in under 8 ms, from 0.9 A
//! in about 12 ms. With the command held over a step (zero-order hold) the update is exact:
//! `i_eff(t + dt) = i_cmd + (i_eff(t) - i_cmd) exp(-dt / tau)`, so a step reaches 63 % of the
//! change after one time constant, the paper's definition of response time.

/// Time constants of the current response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurrentResponse {
    /// Time constant when the current rises (the valve closes: more damping), s. Paper: 0.04.
    pub closing_time_constant_s: f64,
    /// Time constant when the current falls (the valve opens: less damping), s. Paper: 0.04.
    pub opening_time_constant_s: f64,
}

impl Default for CurrentResponse {
    /// The time constants of the default [`super::ValveParams`].
    fn default() -> Self {
        let p = super::ValveParams::default();
        Self {
            closing_time_constant_s: p.closing_time_constant_s,
            opening_time_constant_s: p.opening_time_constant_s,
        }
    }
}

impl CurrentResponse {
    /// Effective current after `dt` (s) from `i_eff` (A) with the command `i_cmd` (A) held.
    ///
    /// ```
    /// use hydrostrut::valve::CurrentResponse;
    /// let r = CurrentResponse::default();
    /// let i = r.advance(0.0, 1.2, 0.04); // one time constant
    /// assert!((i / 1.2 - (1.0 - (-1.0f64).exp())).abs() < 1e-12); // 63 %
    /// ```
    #[inline]
    pub fn advance(&self, i_eff: f64, i_cmd: f64, dt: f64) -> f64 {
        let tau = if i_cmd > i_eff {
            self.closing_time_constant_s
        } else {
            self.opening_time_constant_s
        };
        if tau <= 0.0 {
            return i_cmd;
        }
        i_cmd + (i_eff - i_cmd) * (-dt / tau).exp()
    }

    /// The decay factors `(exp(-dt / tau_close), exp(-dt / tau_open))` of a step `dt` (s), for
    /// [`CurrentResponse::advance_with`].
    #[inline]
    pub fn factors(&self, dt: f64) -> (f64, f64) {
        let f = |tau: f64| if tau <= 0.0 { 0.0 } else { (-dt / tau).exp() };
        (
            f(self.closing_time_constant_s),
            f(self.opening_time_constant_s),
        )
    }

    /// As [`CurrentResponse::advance`] with precomputed [`CurrentResponse::factors`].
    #[inline]
    pub fn advance_with(&self, i_eff: f64, i_cmd: f64, (close, open): (f64, f64)) -> f64 {
        let f = if i_cmd > i_eff { close } else { open };
        i_cmd + (i_eff - i_cmd) * f
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stepping_in_pieces_equals_one_step() {
        let r = CurrentResponse::default();
        let mut i = 0.2;
        for _ in 0..40 {
            i = r.advance(i, 0.9, 0.001);
        }
        let one = r.advance(0.2, 0.9, 0.04);
        assert!((i - one).abs() < 1e-12);
    }

    #[test]
    fn precomputed_factors_give_the_same_step() {
        let r = CurrentResponse {
            closing_time_constant_s: 0.05,
            opening_time_constant_s: 0.0,
        };
        for (a, b) in [(0.0, 1.2), (1.2, 0.3)] {
            assert_eq!(r.advance(a, b, 1e-3), r.advance_with(a, b, r.factors(1e-3)));
        }
    }

    #[test]
    fn opening_and_closing_use_their_own_time_constants() {
        let r = CurrentResponse {
            closing_time_constant_s: 0.05,
            opening_time_constant_s: 0.008,
        };
        let up = r.advance(0.0, 1.2, 0.05);
        let down = r.advance(1.2, 0.0, 0.008);
        assert!((up / 1.2 - 0.632_120_558_828_557_7).abs() < 1e-12);
        assert!(((1.2 - down) / 1.2 - 0.632_120_558_828_557_7).abs() < 1e-12);
    }
}
