//! The path-following driver: pure pursuit on a previewed point (Coulter 1992, *Implementation
//! of the Pure Pursuit Path Tracking Algorithm*, CMU-RI-TR-92-01). The driver looks a preview
//! distance `d = max(d_min, T_p u)` ahead along the course, finds the path's point there in
//! the vehicle's axes `(x_l, y_l)`, and steers the road wheels to the arc through it:
//!
//! ```text
//! kappa = 2 y_l / (x_l^2 + y_l^2),   delta = atan(L kappa)
//! ```
//!
//! The driver steers from the pose the vehicle will reach after a prediction time `T_d` (its
//! speed, lateral velocity and yaw rate held), which takes out most of the lag of the vehicle's
//! yaw response; it does not compensate understeer: at high lateral acceleration it runs wide
//! and lags, which the path deviation measures.

use hydrostrut::params::Bound;
use serde::{Deserialize, Serialize};

hydrostrut::parameters! {
    /// The preview driver.
    #[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct DriverParams, keys DriverKeys {
        /// Preview time `T_p`.
        preview_time_s: f64 = 0.45, "s", Bound::Within(0.01, 10.0),
            "how far ahead the driver looks, in time at the speed",
            "assumption: tuned with prediction_s on the default vehicle's ISO 3888-1 lane change at 60 km/h (no cone hit; 0.3 s and 0.6 s with 0.3 s of prediction hit 2 and none but drive 0.65 m off the path)";
        /// Prediction time `T_d`: the driver steers from where the vehicle will be.
        prediction_s: f64 = 0.3, "s", Bound::Within(0.0, 5.0),
            "the driver steers from the pose the vehicle will reach after this time at its present speed, lateral velocity and yaw rate (0: from the present pose)",
            "assumption: about the vehicle's yaw response time (0.32 s to 90 % in a step steer); without it the lane change at 60 km/h hits 5 cones";
        /// Least preview distance `d_min`.
        preview_min_m: f64 = 4.0, "m", Bound::Within(0.1, 100.0),
            "the least distance the driver looks ahead",
            "assumption: about a vehicle length";
    }
}

/// The road wheels' angle, rad, that puts the vehicle at `(x, y)` with heading `psi` on the
/// arc through the path's point `(x_t, y_t)`, at wheelbase `l`.
pub fn pursue(x: f64, y: f64, psi: f64, target: (f64, f64), l: f64) -> f64 {
    let (dx, dy) = (target.0 - x, target.1 - y);
    let (s, c) = psi.sin_cos();
    let (xl, yl) = (dx * c + dy * s, -dx * s + dy * c);
    let d2 = xl * xl + yl * yl;
    if d2 <= 0.0 {
        return 0.0;
    }
    (l * 2.0 * yl / d2).atan()
}

impl DriverParams {
    /// The pose `(X, Y, psi)` the vehicle of lateral state `lat` reaches after the prediction
    /// time at speed `u_m_s`, its lateral velocity and yaw rate held.
    pub fn predicted_pose(
        &self,
        lat: &crate::full::lateral::Lateral,
        u_m_s: f64,
    ) -> (f64, f64, f64) {
        let [x, y] = lat.position_m;
        let (u, tp) = (u_m_s, self.prediction_s);
        let psi = lat.heading_rad;
        let (s, c) = psi.sin_cos();
        (
            x + tp * (u * c - lat.v_m_s * s),
            y + tp * (u * s + lat.v_m_s * c),
            psi + tp * lat.r_rad_s,
        )
    }

    /// The preview distance at speed `u_m_s`, m.
    pub fn preview_m(&self, u_m_s: f64) -> f64 {
        (self.preview_time_s * u_m_s.abs()).max(self.preview_min_m)
    }
}
