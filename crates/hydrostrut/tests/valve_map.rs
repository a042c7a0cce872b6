//! Tests of valve/map.rs.

use hydrostrut::io::data::VALVE_MAP_CSV;
use hydrostrut::io::valve_map_from_table;
use hydrostrut::table::Table;
use hydrostrut::valve::MapTransform;

fn area() -> f64 {
    std::f64::consts::PI * 0.016f64.powi(2)
}

#[test]
fn default_map_has_the_papers_shape() {
    let m = hydrostrut::io::embedded_valve_map();
    let a = area();
    // 0 A: the lowest damping, a few hundred newtons at 0.5 m/s
    let f0 = a * m.pressure_drop(-0.5, 0.0);
    assert!((150.0..600.0).contains(&f0), "{f0}");
    // 0.9 A: roughly 2-3 kN at 0.4 m/s
    let f9 = a * m.pressure_drop(-0.4, 0.9);
    assert!((2000.0..3000.0).contains(&f9), "{f9}");
    // 1.2 A: almost none below 0.15 m/s, lock-up above 0.2 m/s
    let f12_slow = a * m.pressure_drop(-0.1, 1.2);
    let f12_fast = a * m.pressure_drop(-0.25, 1.2);
    assert!(f12_slow < 200.0, "{f12_slow}");
    assert!(f12_fast > 10_000.0, "{f12_fast}");
    // damping rises with current at 0.4 m/s in both directions
    let mut last = 0.0;
    for k in 0..=12 {
        let p = m.pressure_drop(-0.4, 0.1 * k as f64);
        assert!(p > last);
        last = p;
    }
}

#[test]
fn default_map_is_monotonic_in_velocity_and_passes_zero() {
    let m = hydrostrut::io::embedded_valve_map();
    assert_eq!(m.monotonicity_violation(), None);
    for k in 0..=12 {
        let p0 = m.pressure_drop(0.0, 0.1 * k as f64);
        assert!(p0.abs() < 1e-6, "{p0}");
    }
}

#[test]
fn map_is_exact_at_the_data_points() {
    let t = Table::read(
        VALVE_MAP_CSV.as_bytes(),
        "m",
        &hydrostrut::io::data::VALVE_MAP_COLUMNS,
        &[],
    )
    .unwrap();
    for tr in [MapTransform::None, MapTransform::Asinh { scale_pa: 1e5 }] {
        let m = valve_map_from_table(&t, tr, 1.5).unwrap();
        let (v, i, dp) = (
            t.column("velocity_m_s").unwrap(),
            t.column("current_a").unwrap(),
            t.column("pressure_drop_pa").unwrap(),
        );
        for k in 0..t.len() {
            let got = m.pressure_drop_spline(v[k], i[k]);
            assert!(
                (got - dp[k]).abs() <= 1e-7 * dp[k].abs().max(1e3),
                "{tr:?} row {k}: {got} vs {}",
                dp[k]
            );
        }
    }
}

#[test]
fn table_is_within_a_tenth_of_a_percent_of_the_spline() {
    let m = hydrostrut::io::embedded_valve_map();
    assert!(m.table_deviation() <= 1e-3, "{}", m.table_deviation());
    // independent check at random points inside the measured range
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..5000 {
        let i = 1.2 * rnd();
        let (lo, hi) = m.velocity_range(i);
        let v = lo + (hi - lo) * rnd();
        let (a, b) = (m.pressure_drop(v, i), m.pressure_drop_spline(v, i));
        assert!(
            (a - b).abs() <= 1e-3 * b.abs().max(1e3),
            "v {v} i {i}: {a} vs {b}"
        );
    }
}

#[test]
fn the_papers_direct_spline_undulates_on_lock_up_data() {
    // Documents why `asinh` is the default: the raw spline is not monotonic on these data.
    let t = Table::read(
        VALVE_MAP_CSV.as_bytes(),
        "m",
        &hydrostrut::io::data::VALVE_MAP_COLUMNS,
        &[],
    )
    .unwrap();
    let m = valve_map_from_table(&t, MapTransform::None, 1.5).unwrap();
    assert!(m.monotonicity_violation().is_some());
}

#[test]
fn rejects_bad_maps() {
    let e = hydrostrut::io::valve_map_from_csv(
        "velocity_m_s,current_a,pressure_drop_pa\n-0.1,0,100\n0.1,0,100\n0,0.5,0\n",
        "m.csv",
        MapTransform::None,
        1.5,
    )
    .unwrap_err();
    assert!(e.to_string().contains("m.csv: row 3"), "{e}");
    let e = hydrostrut::io::valve_map_from_csv(
        "velocity_m_s,current_a,pressure_drop_pa\n-0.1,0,100\n0.1,2.0,-100\n0,0.5,0\n",
        "m.csv",
        MapTransform::None,
        1.5,
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("row 3") && e.to_string().contains("current_a"),
        "{e}"
    );
    let e = hydrostrut::io::valve_map_from_csv(
        "velocity_m_s,current_a,pressure_drop_pa\n-0.1,0,100\n-0.1,0,100\n0,0.5,0\n0.1,1,-5\n",
        "m.csv",
        MapTransform::None,
        1.5,
    )
    .unwrap_err();
    assert!(e.to_string().contains("rows 2 and 3"), "{e}");
}
