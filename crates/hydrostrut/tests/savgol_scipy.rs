//! The Savitzky-Golay velocity filter against SciPy's `savgol_filter(deriv=1, mode="interp")`
//! on a noisy displacement (reference from `scripts/reference/savgol.py`).

use hydrostrut::input::VelocityFilter;
use hydrostrut::table::Table;

#[test]
fn the_velocity_filter_is_scipys_savgol_filter() {
    let text = include_str!("data/savgol_scipy.csv");
    let cols = ["time_s", "displacement_m", "v_w21_p3_m_s", "v_w51_p2_m_s"];
    let t = Table::read(text.as_bytes(), "savgol_scipy.csv", &cols, &[]).unwrap();
    let col = |n: &str| t.column(n).unwrap();
    for (window, order, name) in [(21, 3, "v_w21_p3_m_s"), (51, 2, "v_w51_p2_m_s")] {
        let v = VelocityFilter::new(window, order)
            .unwrap()
            .velocity(col("time_s"), col("displacement_m"))
            .unwrap();
        let worst = v
            .iter()
            .zip(col(name))
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        // velocities of about 0.4 m/s: agreement to rounding
        assert!(
            worst < 1e-10,
            "window {window}, order {order}: {worst:e} m/s"
        );
    }
}
