//! The successor study's characteristics: each system's strut levelled for the Defender's
//! front corner (charge pressures, a coil's preload), in each state its spring (the seed's
//! Figure 21) and its steady damping force against velocity (Figure 22), and the ratios the
//! seed states, as a table and two plots.
//!
//! Every state starts from the levelled strut at rest with every valve open (the oil shared
//! between the accumulators at one pressure, as on the vehicle) and is then switched: a stiff
//! state shuts an accumulator in with the oil it holds. Spring rate: the vehicle's dynamic rate
//! at ride height ([`dynamic_rate`], 0.1 mm in 10 ms); spring curve: the spring force
//! (`spring_force_n`) on a 2 mm/s ramp from 60 mm below to 60 mm above ride height (slow beside
//! the gas's 3 s thermal time constant: near isothermal).

use crate::plot::{line_plot, Series};
use anyhow::{Context, Result};
use hydrostrut::config::{Layout, StrutConfig};
use hydrostrut::strut::Strut;
use hydrostrut::strut::{StrutInput, StrutModel};
use hydrostrut_lab::characterise::systems::damping_steady;
use hydrostrut_vehicle::full::config::FullConfig;
use hydrostrut_vehicle::level::level;
use hydrostrut_vehicle::params::Leveling;
use hydrostrut_vehicle::suspension::dynamic_rate;
use hydrostrut_vehicle::valves::Valves;
use std::fmt::Write as _;
use std::path::Path;

/// A strut state of the characteristics: system, state, layout, commands (A).
pub const STATES: &[(&str, &str, Layout, [f64; 2])] = &[
    ("4S4CVD", "soft, 0 A", Layout::Full, [0.0, 1.5]),
    ("4S4CVD", "soft, 1.2 A", Layout::Full, [1.2, 0.3]),
    ("4S4CVD", "stiff, 0 A", Layout::Full, [0.0, 0.0]),
    ("4S4CVD", "stiff, 1.2 A", Layout::Full, [1.2, 0.0]),
    ("4S4CVD test unit", "0 A", Layout::Single, [0.0, 0.0]),
    ("4S4", "soft, low damping", Layout::FourSFour, [0.0, 0.0]),
    ("4S4", "soft, high damping", Layout::FourSFour, [1.2, 0.0]),
    ("4S4", "stiff, low damping", Layout::FourSFour, [0.0, 1.5]),
    ("4S4", "stiff, high damping", Layout::FourSFour, [1.2, 1.5]),
    (
        "passive baseline",
        "coil and stock damper",
        Layout::Passive,
        [0.0, 0.0],
    ),
];

/// The velocities of the damping table, m/s (compression negative).
pub const VELOCITIES: [f64; 10] = [-0.5, -0.3, -0.2, -0.1, -0.05, 0.05, 0.1, 0.2, 0.3, 0.5];

/// One state's characteristics.
pub struct Characteristic {
    /// System.
    pub system: &'static str,
    /// State.
    pub state: &'static str,
    /// Spring rate at ride height, N/m.
    pub rate_n_m: f64,
    /// Spring force against displacement from ride height, `(dx, F)`.
    pub spring: Vec<(f64, f64)>,
    /// Damping force at [`VELOCITIES`], N.
    pub damping_n: Vec<f64>,
    /// Damping force on a fine velocity grid, `(v, F)`.
    pub curve: Vec<(f64, f64)>,
}

/// The strut of `layout` (its default configuration), levelled for the full vehicle's front
/// corner by `charge_pressure`, and its ride height (strut displacement), m.
pub fn levelled(layout: Layout, dir: &Path) -> Result<(Strut, f64)> {
    let params = StrutConfig::default_for(layout).strut_params_from(dir)?;
    let corner = FullConfig::default().data().corner_data(0);
    let l = level(&params, corner, Leveling::ChargePressure)?;
    Ok((l.strut, l.data.stroke.ride_height_m))
}

/// Every state's characteristics.
pub fn characteristics() -> Result<Vec<Characteristic>> {
    let mut built: Vec<(Layout, Strut, f64)> = Vec::new();
    let mut out = Vec::new();
    let fine: Vec<f64> = (-50..=50).map(|k| k as f64 * 0.01).collect();
    for &(system, state, layout, c) in STATES {
        if !built.iter().any(|(l, _, _)| *l == layout) {
            let (s, x) =
                levelled(layout, Path::new(".")).with_context(|| format!("{system}: levelling"))?;
            built.push((layout, s, x));
        }
        let (_, strut, x0) = built.iter().find(|(l, _, _)| *l == layout).unwrap();
        let damping = |v: f64| damping_steady(strut, c, *x0, v);
        out.push(Characteristic {
            system,
            state,
            rate_n_m: dynamic_rate(strut, *x0, strut.open_at(0.0), c)?,
            spring: ramp(strut, c, *x0)?,
            damping_n: VELOCITIES
                .iter()
                .map(|&v| damping(v))
                .collect::<Result<_, _>>()?,
            curve: fine
                .iter()
                .map(|&v| damping(v).map(|f| (v, f)))
                .collect::<Result<_, _>>()?,
        });
    }
    Ok(out)
}

/// The spring force against displacement from `x0` in state `c`: from rest with every valve
/// open, switched and held 1 s, down to 60 mm below at 2 mm/s, then up to 60 mm above, the
/// upward pass kept every 5 mm.
fn ramp(strut: &Strut, c: [f64; 2], x0: f64) -> Result<Vec<(f64, f64)>> {
    let open = strut.open_at(0.0);
    let at = |x: f64, v: f64, i: [f64; 2]| StrutInput {
        displacement_m: x,
        velocity_m_s: v,
        current_1_a: i[0],
        current_2_a: i[1],
    };
    let (dt, speed, reach) = (5e-3, 2e-3, 0.06);
    let (mut s, _) = strut.start(0.0, &at(x0, 0.0, open))?;
    for _ in 0..200 {
        strut.step(&mut s, dt, &at(x0, 0.0, c))?;
    }
    let n = (reach / (speed * dt)).round() as usize;
    let mut x = x0;
    for _ in 0..n {
        x -= speed * dt;
        strut.step(&mut s, dt, &at(x, -speed, c))?;
    }
    let mut out = Vec::new();
    for k in 1..=2 * n {
        x += speed * dt;
        let o = strut.step(&mut s, dt, &at(x, speed, c))?;
        if k % (n / 12).max(1) == 0 {
            out.push((x - x0, o.spring_force_n));
        }
    }
    Ok(out)
}

/// The ratios the seed states, from the characteristics: `(statement, value)`.
pub fn ratios(c: &[Characteristic]) -> Vec<(String, f64)> {
    let find = |system: &str, state: &str| {
        c.iter()
            .find(|x| x.system == system && x.state == state)
            .expect("a state of the table")
    };
    // mean magnitude over the compression and rebound points from 0.1 to 0.5 m/s
    let mean = |x: &Characteristic| {
        let picked: Vec<f64> = VELOCITIES
            .iter()
            .zip(&x.damping_n)
            .filter(|(v, _)| v.abs() >= 0.1)
            .map(|(_, f)| f.abs())
            .collect();
        picked.iter().sum::<f64>() / picked.len() as f64
    };
    let cvd_soft = find("4S4CVD", "soft, 0 A");
    let s4_soft = find("4S4", "soft, low damping");
    let s4_stiff = find("4S4", "stiff, low damping");
    let test = find("4S4CVD test unit", "0 A");
    let passive = find("passive baseline", "coil and stock damper");
    vec![
        (
            "soft 4S4 damping / soft 4S4CVD damping at 0 A (seed: \"around four times\")".into(),
            mean(s4_soft) / mean(cvd_soft),
        ),
        (
            "4S4CVD lower limit (test unit, 0 A) / 4S4's (stiff, low), 1 - ratio (seed: \"up to 50 %\" lower)".into(),
            1.0 - mean(test) / mean(s4_stiff),
        ),
        (
            "4S4 ride damping (soft, low) / baseline damper (seed, after Els 2006: 50 % less)".into(),
            mean(s4_soft) / mean(passive),
        ),
        (
            "4S4 soft spring rate / 4S4CVD soft spring rate (seed, Figure 21: similar)".into(),
            s4_soft.rate_n_m / cvd_soft.rate_n_m,
        ),
        (
            "4S4CVD stiff spring rate (0.11 l alone) / 4S4 stiff (seed: the 0.11 l is stiffer than the 4S4's hard spring)".into(),
            find("4S4CVD", "stiff, 0 A").rate_n_m / s4_stiff.rate_n_m,
        ),
    ]
}

/// Writes `characteristics.csv`, `characteristics.md`, `spring.png` and `damping.png` into
/// `dir`.
pub fn write(dir: &Path, c: &[Characteristic]) -> Result<String> {
    let mut csv = String::from("system,state,spring_rate_n_m");
    for v in VELOCITIES {
        write!(csv, ",damping_force_n_at_{v}_m_s")?;
    }
    csv.push('\n');
    let mut md = String::from("| system | state | spring rate at ride height, kN/m |");
    for v in VELOCITIES {
        write!(md, " F_d at {v} m/s, N |")?;
    }
    md.push_str("\n|---|---|---|");
    md.push_str(&"---|".repeat(VELOCITIES.len()));
    md.push('\n');
    for x in c {
        write!(csv, "{},{},{:.6e}", x.system, x.state, x.rate_n_m)?;
        write!(
            md,
            "| {} | {} | {:.1} |",
            x.system,
            x.state,
            x.rate_n_m / 1e3
        )?;
        for f in &x.damping_n {
            write!(csv, ",{f:.6e}")?;
            write!(md, " {f:.0} |")?;
        }
        csv.push('\n');
        md.push('\n');
    }
    md.push_str("\n| the seed's statement | here |\n|---|---|\n");
    for (what, v) in ratios(c) {
        writeln!(md, "| {what} | {v:.2} |")?;
    }
    std::fs::write(dir.join("characteristics.csv"), csv)?;
    std::fs::write(dir.join("characteristics.md"), &md)?;
    let labels: Vec<String> = c
        .iter()
        .map(|x| format!("{}, {}", x.system, x.state))
        .collect();
    let spring: Vec<Series> = c
        .iter()
        .zip(&labels)
        .filter(|(x, _)| {
            x.state.contains("0 A") || x.state.contains("low") || x.system == "passive baseline"
        })
        .map(|(x, l)| Series {
            label: l,
            points: x.spring.iter().map(|&(d, f)| (d * 1e3, f)).collect(),
            wide: false,
        })
        .collect();
    line_plot(
        &dir.join("spring.png"),
        "spring characteristics at rest about ride height (Figure 21)",
        "displacement from ride height, mm (compression negative)",
        "strut force, N",
        &spring,
    )?;
    let damping: Vec<Series> = c
        .iter()
        .zip(&labels)
        .map(|(x, l)| Series {
            label: l,
            // within +-0.3 m/s and +-6 kN: the 4S4CVD's lock-up beyond leaves the plot
            points: x
                .curve
                .iter()
                .filter(|(v, _)| v.abs() <= 0.3 + 1e-9)
                .map(|&(v, f)| (v, if f.abs() <= 6e3 { f } else { f64::NAN }))
                .collect(),
            wide: false,
        })
        .collect();
    line_plot(
        &dir.join("damping.png"),
        "steady damping characteristics at ride height (Figure 22; beyond 6 kN: lock-up)",
        "strut velocity, m/s",
        "damping force, N",
        &damping,
    )?;
    Ok(md)
}
