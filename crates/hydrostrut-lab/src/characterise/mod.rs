//! The strut's characteristics as the paper draws them: quasi-static spring characteristics
//! (Figure 21) and damping characteristics extracted from the valve pressure drop of a sine
//! (Figure 22).
//!
//! - [`spring`](mod@spring): quasi-static spring characteristics and their rates;
//! - [`damping`](mod@damping): damping characteristics at each current;
//! - [`response`](mod@response): valve response times, simulated and from recordings;
//! - [`systems`](mod@systems): any strut's states (the 4S4, the baseline) about a loaded
//!   static position, as the seed compares them.

pub mod damping;
pub mod response;
pub mod spring;
pub mod systems;

pub use damping::{damping, DampingCurve};
pub use response::{response, response_time, ResponseTest, ResponseTime, RESPONSE_FRACTION};
pub use spring::{spring, spring_rate, SpringCurve};

use hydrostrut::error::{ConfigError, StepError};
use hydrostrut::input::signal;
use hydrostrut::strut::Strut;

/// Which flow paths are open.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Paths {
    /// Both accumulators (the soft spring of the full layout, or the one of the test layout).
    Both,
    /// Accumulator 1 alone (valve 2 blocked).
    OnlyFirst,
    /// Accumulator 2 alone (valve 1 blocked).
    OnlySecond,
    /// No accumulator: every valve blocked, only the oil's compressibility.
    None,
}

impl Paths {
    /// A short label.
    pub fn label(self, accumulators: usize) -> &'static str {
        match (self, accumulators) {
            (Paths::Both, 1) | (Paths::OnlyFirst, 1) => "accumulator 1",
            (Paths::Both, _) => "both accumulators",
            (Paths::OnlyFirst, _) => "accumulator 1 alone",
            (Paths::OnlySecond, _) => "accumulator 2 alone",
            (Paths::None, _) => "all valves blocked",
        }
    }

    /// The spring characteristics a strut with `accumulators` accumulators has.
    pub fn all(accumulators: usize) -> &'static [Paths] {
        if accumulators == 1 {
            &[Paths::OnlyFirst, Paths::None]
        } else {
            &[
                Paths::Both,
                Paths::OnlySecond,
                Paths::OnlyFirst,
                Paths::None,
            ]
        }
    }

    /// Physical currents `(valve 1, valve 2)` that open the paths with damping current `i_d`
    /// on the open valves and block the others.
    pub fn currents(self, strut: &Strut, i_d: f64) -> (f64, f64) {
        let block = |k: usize| {
            strut
                .valve(k)
                .physical_current(strut.valve(k).params().max_current_a)
        };
        let open = |k: usize| strut.valve(k).physical_current(i_d);
        let two = strut.accumulators() == 2;
        let second = |o: bool| {
            if two {
                if o {
                    open(1)
                } else {
                    block(1)
                }
            } else {
                0.0
            }
        };
        match self {
            Paths::Both => (open(0), second(true)),
            Paths::OnlyFirst => (open(0), second(false)),
            Paths::OnlySecond => (block(0), second(true)),
            Paths::None => (block(0), second(false)),
        }
    }
}

/// Why a characterisation failed.
#[derive(Debug, thiserror::Error)]
pub enum CharacteriseError {
    /// The configuration cannot make a strut.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A run met a state the model does not cover.
    #[error("{what}: {error}")]
    Step {
        /// Which run.
        what: String,
        /// The error.
        error: StepError,
    },
    /// A signal parameter is invalid.
    #[error(transparent)]
    Signal(#[from] signal::SignalError),
}
