//! Tests of valve/map.rs.

use hydrostrut::io::data::VALVE_MAP_CSV;
use hydrostrut::io::valve_map_from_table;
use hydrostrut::table::Table;
use hydrostrut::valve::{MapMethod, MapOptions, MapTransform};

fn options(method: MapMethod, transform: MapTransform) -> MapOptions {
    MapOptions {
        method,
        transform,
        max_current_a: 1.5,
    }
}

fn default_table() -> Table {
    Table::read(
        VALVE_MAP_CSV.as_bytes(),
        "m",
        &hydrostrut::io::data::VALVE_MAP_COLUMNS,
        &[],
    )
    .unwrap()
}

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
fn the_default_data_and_map_have_more_damping_at_more_current_everywhere() {
    // the data: at every measured velocity the drop's magnitude rises strictly with current
    let t = default_table();
    let (v, i, dp) = (
        t.column("velocity_m_s").unwrap(),
        t.column("current_a").unwrap(),
        t.column("pressure_drop_pa").unwrap(),
    );
    for a in 0..t.len() {
        for b in 0..t.len() {
            if v[a] == v[b] && v[a] != 0.0 && i[b] > i[a] {
                assert!(
                    dp[b].abs() > dp[a].abs(),
                    "v {} : {} A {} vs {} A {}",
                    v[a],
                    i[a],
                    dp[a],
                    i[b],
                    dp[b]
                );
            }
        }
    }
    // the default map (tensor PCHIP) keeps it between the lines on a dense grid, and falls
    // with velocity
    let m = hydrostrut::io::embedded_valve_map();
    assert_eq!(m.method(), MapMethod::Pchip);
    assert_eq!(m.current_monotonicity_violation(), None);
    assert_eq!(m.monotonicity_violation(), None);
    for k in 1..120 {
        let v = -0.6 + 0.01 * k as f64;
        let mut last = 0.0;
        for c in 0..=120 {
            let p = m.pressure_drop(v, 0.01 * c as f64).abs();
            assert!(
                p >= last * (1.0 - 1e-7),
                "v {v}, {} A: {p} < {last}",
                0.01 * c as f64
            );
            last = p;
        }
    }
    // the paper's spline does not: less damping at 0.45 A than at 0.3 A at -0.1 m/s, found as
    // the worst place of the grid
    let tps = valve_map_from_table(
        &t,
        options(MapMethod::ThinPlate, MapTransform::Asinh { scale_pa: 1e5 }),
    )
    .unwrap();
    let (_, _, _, fall) = tps
        .current_monotonicity_violation()
        .expect("the spline dips");
    assert!(fall > 1e4, "{fall}");
}

#[test]
fn map_is_exact_at_the_data_points() {
    let t = default_table();
    for o in [
        options(MapMethod::ThinPlate, MapTransform::None),
        options(MapMethod::ThinPlate, MapTransform::Asinh { scale_pa: 1e5 }),
        options(MapMethod::Pchip, MapTransform::None),
        options(MapMethod::Pchip, MapTransform::Asinh { scale_pa: 1e5 }),
    ] {
        let tr = o;
        let m = valve_map_from_table(&t, o).unwrap();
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
    // Documents why the spline is not the default: of the raw drop it is not monotonic in
    // velocity on these data; PCHIP of the raw drop is
    let t = default_table();
    let m = valve_map_from_table(&t, options(MapMethod::ThinPlate, MapTransform::None)).unwrap();
    assert!(m.monotonicity_violation().is_some());
    let m = valve_map_from_table(&t, options(MapMethod::Pchip, MapTransform::None)).unwrap();
    assert_eq!(m.monotonicity_violation(), None);
    assert_eq!(m.current_monotonicity_violation(), None);
}

#[test]
fn a_map_needs_two_currents() {
    for method in [MapMethod::Pchip, MapMethod::ThinPlate] {
        let e = hydrostrut::io::valve_map_from_csv(
            "velocity_m_s,current_a,pressure_drop_pa\n-0.1,0.6,100\n0,0.6,0\n0.1,0.6,-100\n",
            "one.csv",
            options(method, MapTransform::None),
        )
        .unwrap_err();
        assert!(
            e.to_string().contains("one.csv") && e.to_string().contains("two currents"),
            "{e}"
        );
    }
}

#[test]
fn rejects_bad_maps() {
    let e = hydrostrut::io::valve_map_from_csv(
        "velocity_m_s,current_a,pressure_drop_pa\n-0.1,0,100\n0.1,0,100\n0,0.5,0\n",
        "m.csv",
        options(MapMethod::ThinPlate, MapTransform::None),
    )
    .unwrap_err();
    assert!(e.to_string().contains("m.csv: row 3"), "{e}");
    let e = hydrostrut::io::valve_map_from_csv(
        "velocity_m_s,current_a,pressure_drop_pa\n-0.1,0,100\n0.1,2.0,-100\n0,0.5,0\n",
        "m.csv",
        options(MapMethod::ThinPlate, MapTransform::None),
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("row 3") && e.to_string().contains("current_a"),
        "{e}"
    );
    let e = hydrostrut::io::valve_map_from_csv(
        "velocity_m_s,current_a,pressure_drop_pa\n-0.1,0,100\n-0.1,0,100\n0,0.5,0\n0.1,1,-5\n",
        "m.csv",
        options(MapMethod::ThinPlate, MapTransform::None),
    )
    .unwrap_err();
    assert!(e.to_string().contains("rows 2 and 3"), "{e}");
}

#[test]
fn swapped_current_labels_are_reported_in_the_datas_own_terms() {
    // the 0.3 A and 0.6 A labels swapped: the data fall by megapascals from "0.3" to "0.6" A;
    // before, the warning described only the corrected interpolant's residual (a 39.5 Pa fall)
    // and the points the map then departs from went unsaid
    let text: String = VALVE_MAP_CSV
        .lines()
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            if f.len() == 3 && (f[1] == "0.3" || f[1] == "0.6") {
                let swapped = if f[1] == "0.3" { "0.6" } else { "0.3" };
                format!("{},{},{}\n", f[0], swapped, f[2])
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    let t = Table::read(
        text.as_bytes(),
        "swapped.csv",
        &hydrostrut::io::data::VALVE_MAP_COLUMNS,
        &[],
    )
    .unwrap();
    let m = valve_map_from_table(
        &t,
        options(MapMethod::Pchip, MapTransform::Asinh { scale_pa: 1e5 }),
    )
    .unwrap();
    let f = m.data_findings();
    println!("{f:#?}");
    let inversion = f
        .iter()
        .find(|s| s.contains("the data have less damping at more current"))
        .expect("the data's own inversion is reported");
    assert!(
        inversion.contains("swapped.csv") && inversion.contains("row "),
        "{inversion}"
    );
    assert!(
        f.iter()
            .any(|s| s.contains("departs from the data point of row")),
        "the points the corrected map does not reproduce are named: {f:?}"
    );
    // the default data say nothing of the kind
    let clean = valve_map_from_table(
        &default_table(),
        options(MapMethod::Pchip, MapTransform::Asinh { scale_pa: 1e5 }),
    )
    .unwrap();
    assert!(
        clean.data_findings().is_empty(),
        "{:?}",
        clean.data_findings()
    );
}
