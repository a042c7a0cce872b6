//! The inputs of one strut step.

/// Inputs of one step: the kinematics at the end of the step and the current commands held
/// over it. Displacement and velocity are relative (rod against body), negative in compression.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StrutInput {
    /// Relative displacement `x`, m (negative: compressed).
    pub displacement_m: f64,
    /// Relative velocity `dx/dt`, m/s (negative: compressing).
    pub velocity_m_s: f64,
    /// Current command of valve 1, A.
    pub current_1_a: f64,
    /// Current command of valve 2, A (unused by a single-accumulator strut).
    pub current_2_a: f64,
}
