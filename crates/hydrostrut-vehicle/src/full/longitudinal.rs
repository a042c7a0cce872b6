//! The full vehicle driven, not held: its forward speed `u` follows from the tyres'
//! longitudinal forces, which a speed-holding driver asks of the driven and braked wheels.
//!
//! ```text
//! vehicle:   m (u' - v r) = F_X = sum_j (F_x,j cos delta_j - F_y,j sin delta_j),   m = m_s + m_f + m_r
//! pitch:     Q_theta = -a_x (m_s h + sum_i m_a,i R_i),   a_x = F_X / m
//! driver:    a_d = u_t'(t) + (u_t(t) - u) / tau_u   (within -a_brake .. a_drive, never reversing)
//!            sum_j F_x,j = m (a_d - v r) + sum_j F_y,j sin delta_j
//! wheels:    F_x,j = s_i F / 2, s_f the drive's (F > 0) or the brakes' (F < 0) front share
//! tyre:      F_x,j, F_y,j at the slip kappa_j that delivers the wheel's share (combined slip,
//!            at most the peak: [`crate::magic_formula::slip`])
//! ```
//!
//! The radius arms lock each axle's pitch to the body's, so the axles hand the moment of their
//! tyres' longitudinal forces to the body as a couple: the whole longitudinal load transfer,
//! `m a_x h_G / L` with `h_G` the vehicle's centre of gravity, passes through the struts (no
//! anti-dive or anti-squat geometry: the conservative case for pitch). The pitch moment is
//! the d'Alembert moment of the masses' longitudinal acceleration about the ground; it takes
//! the tyres' forces of the step, whose loads are the step before's (as the side forces).
//! Rolling resistance and aerodynamic drag are left out (the driver's loop would take them).
//! The longitudinal motion's own kinetic energy is outside the first-law account, which
//! counts the pitch moment's work on the body as the tyres' work ([`FullData::side_work_j`]).

use super::kinematics::FullData;
pub use super::params::DriveParams;
use super::FullOutput;
use crate::error::VehicleError;

/// A target speed against time: `(t_s, speed_m_s)` rising in time, linear between the
/// samples, held before the first and after the last.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedPlan {
    series: Vec<(f64, f64)>,
}

/// Highest target speed, m/s (1000 km/h, the road's bound).
pub const SPEED_MAX_M_S: f64 = 1000.0 / 3.6;

impl SpeedPlan {
    /// A plan from `series`, every row checked (`source` names it in messages): at least one
    /// row, finite times rising, speeds within 0..=1000 km/h.
    pub fn new(series: Vec<(f64, f64)>, source: &str) -> Result<Self, VehicleError> {
        crate::full::manoeuvre::series::check_series(
            &series,
            source,
            1,
            &format!("a speed within 0-{SPEED_MAX_M_S:.1} m/s"),
            |u| (0.0..=SPEED_MAX_M_S).contains(&u),
        )?;
        Ok(Self { series })
    }

    /// A constant target.
    pub fn constant(speed_m_s: f64) -> Result<Self, VehicleError> {
        Self::new(vec![(0.0, speed_m_s)], "the held speed")
    }

    /// The target `u_t` (m/s) and its rate `u_t'` (m/s2) at `t_s`.
    pub fn target(&self, t_s: f64) -> (f64, f64) {
        let s = &self.series;
        if t_s <= s[0].0 {
            return (s[0].1, 0.0);
        }
        let i = s.partition_point(|p| p.0 <= t_s);
        if i >= s.len() {
            return (s[s.len() - 1].1, 0.0);
        }
        let (a, b) = (s[i - 1], s[i]);
        let slope = (b.1 - a.1) / (b.0 - a.0);
        (a.1 + slope * (t_s - a.0), slope)
    }

    /// The distance the target covers from 0 to `duration_s`, m (midpoint sums on 4096 steps:
    /// exact for the piecewise-linear target but at its corners).
    pub fn distance_m(&self, duration_s: f64) -> f64 {
        const N: usize = 4096;
        let h = duration_s.max(0.0) / N as f64;
        (0..N)
            .map(|i| self.target((i as f64 + 0.5) * h).0 * h)
            .sum()
    }

    /// The highest target speed, m/s.
    pub fn max_m_s(&self) -> f64 {
        self.series.iter().map(|p| p.1).fold(0.0, f64::max)
    }

    /// The driver's demand over the step from the output `o` to `o.time_s + dt_s`: the sum
    /// of the wheels' longitudinal forces, N (positive: driving), for the vehicle `data`.
    pub fn demand_n(&self, data: &FullData, o: &FullOutput, dt_s: f64) -> f64 {
        let p = &data.drive;
        let lat = &o.lateral;
        let u = lat.u_m_s;
        let (ut, rate) = self.target(o.time_s + dt_s);
        let mut a =
            (rate + (ut - u) / p.speed_time_constant_s).clamp(-p.max_brake_m_s2, p.max_drive_m_s2);
        // brakes stop the vehicle, they do not reverse it
        a = a.max(-u.max(0.0) / dt_s);
        let (s, _) = lat.steer_rad.sin_cos();
        let side = s * (o.corners[0].side_force_n + o.corners[1].side_force_n);
        data.total_mass_kg() * (a - lat.v_m_s * lat.r_rad_s) + side
    }
}

impl FullData {
    /// Mass of the whole vehicle `m = m_s + m_f + m_r`, kg.
    pub fn total_mass_kg(&self) -> f64 {
        self.body.sprung_mass_kg + self.axles[0].mass_kg + self.axles[1].mass_kg
    }

    /// `m_s h + sum_i m_a,i R_i`, kg m: the masses' moment about the ground (the vehicle's
    /// mass times its centre of gravity's height `h_G`).
    pub fn mass_moment_kg_m(&self) -> f64 {
        let b = &self.body;
        b.sprung_mass_kg * b.cg_height_m
            + self
                .axles
                .iter()
                .map(|a| a.mass_kg * a.wheel_centre_height_m)
                .sum::<f64>()
    }

    /// Each wheel's share of the total demand `total_n`, N (front left, front right, rear
    /// left, rear right): the drive's or the brakes' front share, halved per side.
    pub fn wheel_demands_n(&self, total_n: f64) -> [f64; 4] {
        let share = if total_n >= 0.0 {
            self.drive.front_drive_share
        } else {
            self.drive.front_brake_share
        };
        let (f, r) = (0.5 * share * total_n, 0.5 * (1.0 - share) * total_n);
        [f, f, r, r]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_plan_interpolates_and_refuses_bad_rows() {
        let p = SpeedPlan::new(vec![(0.0, 10.0), (2.0, 20.0), (4.0, 20.0)], "s.csv").unwrap();
        assert_eq!(p.target(-1.0), (10.0, 0.0));
        assert_eq!(p.target(1.0), (15.0, 5.0));
        assert_eq!(p.target(3.0), (20.0, 0.0));
        assert_eq!(p.target(9.0), (20.0, 0.0));
        assert_eq!(p.max_m_s(), 20.0);
        for (rows, needle) in [
            (vec![], "0 rows"),
            (vec![(0.0, 1.0), (0.0, 2.0)], "row 2"),
            (vec![(0.0, -1.0)], "row 1"),
            (vec![(0.0, f64::NAN)], "row 1"),
            (vec![(0.0, 1.0), (1.0, 1e4)], "row 2"),
        ] {
            let e = SpeedPlan::new(rows, "s.csv").unwrap_err().to_string();
            assert!(e.contains("s.csv") && e.contains(needle), "{e}");
        }
    }

    #[test]
    fn the_shares_split_the_demand_whole() {
        let d = crate::full::config::FullConfig::default().data();
        for total in [-8000.0, 3000.0] {
            let w = d.wheel_demands_n(total);
            assert!((w.iter().sum::<f64>() - total).abs() < 1e-9);
            assert_eq!(w[0], w[1]);
        }
        assert_eq!(d.wheel_demands_n(-1000.0)[0], -300.0);
    }
}
