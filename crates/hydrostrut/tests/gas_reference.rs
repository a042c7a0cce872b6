//! Nitrogen properties against the reference equation of state (Span et al. 2000, via CoolProp
//! in `scripts/reference/nitrogen.py`) and the values printed in `NOTES.md`.
//!
//! Limits of the Cooper & Goldfrank BWR constant set, 273-350 K, up to 250 kg/m3: pressure within
//! 0.6 %, c_v within 1.5 % up to 180 kg/m3 and 2.5 % at 250 kg/m3.

mod harness;
use hydrostrut::gas::Nitrogen;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn notes_table_pressure_and_cv() {
    // T (K), rho (kg/m3), P (MPa), c_v (J/(kg K)) from NOTES.md (NIST WebBook values).
    let table = [
        (293.15, 10.0, 0.86841, 745.08),
        (293.15, 50.0, 4.32453, 753.65),
        (293.15, 100.0, 8.68087, 763.31),
        (293.15, 150.0, 13.20808, 772.00),
        (293.15, 200.0, 18.07146, 780.01),
        (293.15, 250.0, 23.47414, 787.68),
        (300.00, 100.0, 8.92492, 762.80),
        (300.00, 200.0, 18.65435, 779.21),
        (350.00, 100.0, 10.69858, 760.97),
        (350.00, 200.0, 22.88156, 775.86),
    ];
    let n = Nitrogen::default();
    for (t, rho, p_mpa, cv) in table {
        let g = n.point(t, 1.0 / rho);
        assert!(
            rel(g.pressure_pa, p_mpa * 1e6) < 0.006,
            "P at {t} K {rho}: {}",
            g.pressure_pa
        );
        let tol = if rho <= 180.0 { 0.015 } else { 0.025 };
        assert!(
            rel(g.cv_j_kg_k, cv) < tol,
            "c_v at {t} K {rho}: {}",
            g.cv_j_kg_k
        );
    }
}

#[test]
fn the_papers_printed_cv_formula_is_wrong_at_high_density() {
    // Eq. (4) as printed has (2/gamma - 1/v^2); the derived (2/gamma + 1/v^2) matches the
    // reference, the printed one does not (this test fails if the derivation is reverted).
    let n = Nitrogen::default();
    let k = n.bwr;
    let (t, rho, cv_ref) = (293.15, 250.0, 787.68);
    let v = 1.0 / rho;
    let e = (-k.gamma / (v * v)).exp();
    let printed = n.ideal.cv0(t)
        + 6.0 / t.powi(3) * (k.c0 / v - k.c / k.gamma)
        + 3.0 * k.c / t.powi(3) * (2.0 / k.gamma - 1.0 / (v * v)) * e;
    let derived = n.point(t, v).cv_j_kg_k;
    assert!(rel(derived, cv_ref) < 0.025);
    assert!(
        rel(printed, cv_ref) > 0.05,
        "printed formula gives {printed}"
    );
}

#[test]
fn dropping_the_alpha_term_loses_pressure_at_high_density() {
    // NOTES.md: without a*alpha/v^6 the pressure is about 2.5 % low at 300 K, 35 MPa.
    let n = Nitrogen::default();
    let v = n.specific_volume(35e6, 300.0).unwrap();
    let term = n.bwr.a * n.bwr.alpha / v.powi(6);
    let share = term / 35e6;
    assert!((0.015..0.035).contains(&share), "alpha term share {share}");
}
