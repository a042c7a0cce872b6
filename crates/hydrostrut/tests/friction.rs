//! Tests of friction.rs.

#[test]
fn friction_opposes_motion_and_is_bounded() {
    let f = hydrostrut::io::embedded_friction();
    for i in -1000..=1000 {
        let v = i as f64 * 1e-3;
        let ff = f.force(v);
        assert!(ff * v >= 0.0, "friction {ff} at {v}");
        assert!(ff.abs() < 250.0);
    }
    // constant beyond the table
    assert_eq!(f.force(5.0), f.force(1.0));
}

#[test]
fn rejects_friction_that_drives_the_motion() {
    let csv = "velocity_m_s,friction_n\n-0.1,-100\n0,0\n0.1,-5\n";
    let e = hydrostrut::io::friction_from_csv(csv, "f.csv").unwrap_err();
    assert!(e.to_string().contains("f.csv: row 4"), "{e}");
}
