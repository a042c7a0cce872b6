//! What the quarter car needs of the element between body and wheel: the strut through the
//! core's step API (the way any vehicle model uses it), or a linear spring and damper that
//! verifies the vehicle model against analytic responses.
//!
//! The element's force `F(x, v)` follows the strut's sign convention (negative when it resists
//! compression); `x` is its displacement, `v` its velocity. The part of the force that changes
//! steeply with velocity over a step (the strut's friction and valves, a linear damper) is also
//! given alone, as a function of velocity, so that the coupling can treat it implicitly (see
//! [`crate::quarter_car`] and [`hydrostrut::strut::VelocityForce`]).

use hydrostrut::strut::{StepOutput, Strut, StrutInput, StrutModel, StrutState};
use hydrostrut::StepError;

/// What an element reports after a step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ElementOutput {
    /// Force, N (negative when it resists compression).
    pub force_n: f64,
    /// Energy stored in the element, J (arbitrary zero).
    pub stored_j: f64,
    /// Power dissipated inside (valves, friction, a damper), W.
    pub dissipation_w: f64,
    /// Heat flow given off to the surroundings, W.
    pub heat_loss_w: f64,
    /// The strut's outputs (`None` for a linear element).
    pub strut: Option<StepOutput>,
}

/// An element between body and wheel, stepped in time with its state owned by the caller.
pub trait Suspension {
    /// State carried from step to step.
    type State: Copy + std::fmt::Debug;

    /// The velocity-dependent force of one step.
    type VelocityForce<'a>: VelocityDependent
    where
        Self: 'a;

    /// The state at time `time_s`, at rest at displacement `x_m` with the physical currents
    /// `current_a` settled.
    fn start(
        &self,
        time_s: f64,
        x_m: f64,
        current_a: [f64; 2],
    ) -> Result<(Self::State, ElementOutput), StepError>;

    /// Advances by `dt` to displacement `x_m` and velocity `v_m_s`, the currents held.
    fn step(
        &self,
        state: &mut Self::State,
        dt: f64,
        x_m: f64,
        v_m_s: f64,
        current_a: [f64; 2],
    ) -> Result<ElementOutput, StepError>;

    /// The steep velocity-dependent part of the force over the coming step of `dt` (s) under
    /// `current_a` (A), as a function of the velocity alone: what the coupling takes
    /// implicitly. May renew caches in `state` that the step would renew; changes nothing else.
    fn velocity_force<'a>(
        &'a self,
        state: &mut Self::State,
        dt: f64,
        current_a: [f64; 2],
    ) -> Self::VelocityForce<'a>;
}

/// The steep velocity-dependent part of an element's force over one step (friction, the
/// valves' pressure drop, a viscous damper), from [`Suspension::velocity_force`].
pub trait VelocityDependent {
    /// The force at velocity `v_m_s`, N, and its slope `dF/dv`, N s/m.
    fn eval(&self, v_m_s: f64) -> (f64, f64);
}

impl VelocityDependent for hydrostrut::strut::VelocityForce<'_> {
    #[inline]
    fn eval(&self, v_m_s: f64) -> (f64, f64) {
        hydrostrut::strut::VelocityForce::eval(self, v_m_s)
    }
}

/// A viscous damper's force `c v` as a [`VelocityDependent`] part.
#[derive(Debug, Clone, Copy)]
pub struct Viscous(pub f64);

impl VelocityDependent for Viscous {
    #[inline]
    fn eval(&self, v_m_s: f64) -> (f64, f64) {
        (self.0 * v_m_s, self.0)
    }
}

/// The element's dynamic spring rate at displacement `x_m`, N/m (strut coordinate, positive):
/// started at rest with the physical currents `open_a`, held 0.5 s under `current_a`, then
/// moved by `dx = 0.1 mm` in 10 ms and held 10 ms, in steps of 1 ms,
///
/// ```text
/// k = (F_spring(x + dx) - F_spring(x)) / dx
/// ```
///
/// with `F_spring` the strut's spring force (its gas, near adiabatic over the ramp, as in a
/// ride frequency's motion) or a linear element's force at rest.
pub fn dynamic_rate<S: Suspension>(
    element: &S,
    x_m: f64,
    open_a: [f64; 2],
    current_a: [f64; 2],
) -> Result<f64, StepError> {
    let (mut s, mut o) = element.start(0.0, x_m, open_a)?;
    for _ in 0..500 {
        o = element.step(&mut s, 1e-3, x_m, 0.0, current_a)?;
    }
    let (dx, ramp, hold, dt) = (1e-4, 10, 10, 1e-3);
    let v = dx / (ramp as f64 * dt);
    let mut o1 = o;
    for k in 1..=ramp + hold {
        let (x, vk) = if k <= ramp {
            (x_m + dx * k as f64 / ramp as f64, v)
        } else {
            (x_m + dx, 0.0)
        };
        o1 = element.step(&mut s, dt, x, vk, current_a)?;
    }
    let spring = |o: &ElementOutput| o.strut.map_or(o.force_n, |s| s.spring_force_n);
    Ok((spring(&o1) - spring(&o)) / dx)
}

/// The strut's stored energy as the first-law balance counts it (`hydrostrut_lab::energy`):
/// gas internal energy, the atmosphere's share `p_atm V_gas`, the accumulator oil.
fn strut_output(o: StepOutput, p_atm: f64) -> ElementOutput {
    ElementOutput {
        force_n: o.force_n,
        stored_j: o.gas_internal_energy_1_j
            + o.gas_internal_energy_2_j
            + p_atm * (o.v_gas_1_m3 + o.v_gas_2_m3)
            + o.oil_energy_j,
        dissipation_w: o.valve_power_1_w
            + o.valve_power_2_w
            + o.friction_power_w
            + o.release_power_w,
        heat_loss_w: o.heat_loss_1_w + o.heat_loss_2_w,
        strut: Some(o),
    }
}

/// The strut's element output; a circuit's from its own energy account (every branch, the
/// coil).
#[inline]
fn element_output(strut: &Strut, state: &StrutState, o: StepOutput) -> ElementOutput {
    match (strut, state) {
        (Strut::Circuit(c), StrutState::Circuit(s)) => {
            let (valves, heat) = c.losses_w(s);
            ElementOutput {
                force_n: o.force_n,
                stored_j: c.stored_energy_j(s),
                dissipation_w: valves + o.friction_power_w + o.release_power_w,
                heat_loss_w: heat,
                strut: Some(o),
            }
        }
        _ => strut_output(o, strut.atmospheric_pressure_pa()),
    }
}

impl Suspension for Strut {
    type State = StrutState;
    type VelocityForce<'a> = hydrostrut::strut::VelocityForce<'a>;

    fn start(
        &self,
        time_s: f64,
        x_m: f64,
        current_a: [f64; 2],
    ) -> Result<(StrutState, ElementOutput), StepError> {
        let input = StrutInput {
            displacement_m: x_m,
            velocity_m_s: 0.0,
            current_1_a: current_a[0],
            current_2_a: current_a[1],
        };
        let (s, o) = StrutModel::start(self, time_s, &input)?;
        let out = element_output(self, &s, o);
        Ok((s, out))
    }

    #[inline]
    fn step(
        &self,
        state: &mut StrutState,
        dt: f64,
        x_m: f64,
        v_m_s: f64,
        current_a: [f64; 2],
    ) -> Result<ElementOutput, StepError> {
        let input = StrutInput {
            displacement_m: x_m,
            velocity_m_s: v_m_s,
            current_1_a: current_a[0],
            current_2_a: current_a[1],
        };
        let o = StrutModel::step(self, state, dt, &input)?;
        Ok(element_output(self, state, o))
    }

    #[inline]
    fn velocity_force<'a>(
        &'a self,
        state: &mut StrutState,
        dt: f64,
        current_a: [f64; 2],
    ) -> hydrostrut::strut::VelocityForce<'a> {
        Strut::velocity_force(self, state, dt, current_a)
    }
}

/// A linear spring and viscous damper: `F = F_0 + k (x - x_0) + c v`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearSuspension {
    /// Rate `k`, N/m.
    pub stiffness_n_m: f64,
    /// Damping `c`, N s/m.
    pub damping_n_s_m: f64,
    /// Displacement `x_0` where the force is `F_0`, m.
    pub reference_m: f64,
    /// Force `F_0` at `x_0`, N (negative: it carries a load in compression).
    pub reference_force_n: f64,
}

impl LinearSuspension {
    fn output(&self, x: f64, v: f64) -> ElementOutput {
        let d = x - self.reference_m;
        ElementOutput {
            force_n: self.reference_force_n + self.stiffness_n_m * d + self.damping_n_s_m * v,
            stored_j: self.reference_force_n * d + 0.5 * self.stiffness_n_m * d * d,
            dissipation_w: self.damping_n_s_m * v * v,
            heat_loss_w: 0.0,
            strut: None,
        }
    }
}

impl Suspension for LinearSuspension {
    type State = ();
    type VelocityForce<'a> = Viscous;

    fn start(&self, _: f64, x_m: f64, _: [f64; 2]) -> Result<((), ElementOutput), StepError> {
        Ok(((), self.output(x_m, 0.0)))
    }

    fn step(
        &self,
        _: &mut (),
        _: f64,
        x_m: f64,
        v_m_s: f64,
        _: [f64; 2],
    ) -> Result<ElementOutput, StepError> {
        Ok(self.output(x_m, v_m_s))
    }

    fn velocity_force(&self, _: &mut (), _: f64, _: [f64; 2]) -> Viscous {
        Viscous(self.damping_n_s_m)
    }
}
