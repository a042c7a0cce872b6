//! Steps a model a given number of times after its setup, for counting instructions per step
//! by the difference of two run lengths (`scripts/instructions.sh` runs it under callgrind):
//!
//! ```text
//! cargo run --release -p hydrostrut-vehicle --example step_count -- quarter 2000
//! cargo run --release -p hydrostrut-vehicle --example step_count -- full 2000
//! ```
//!
//! `quarter`: the quarter car of `hydrostrut bench` (a Defender corner on the full strut, class
//! C at 72 km/h, passive 0.6 A). `full`: the full vehicle on four full struts, the bare step
//! through the ISO 3888-1 lane change's steering at 60 km/h (the criterion bench's
//! `full_vehicle/step`). `dlc`: the whole run of that lane change (driver, controllers, every
//! account), `STEPS` steps of 1 ms. `single` and `strut`: the strut alone (the test layout, the
//! full layout with its Brent split) on a 1.5 Hz sine with a ripple, 1 ms steps.

use hydrostrut::config::StrutConfig;
use hydrostrut_vehicle::full::config::FullConfig;
use hydrostrut_vehicle::full::scenario::FullScenario;
use hydrostrut_vehicle::road::spec::Base;
use hydrostrut_vehicle::scenario::Course;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let (model, n) = match args.as_slice() {
        [_, m, n] => (m.as_str(), n.parse::<usize>()?),
        _ => return Err("usage: step_count quarter|full|dlc STEPS".into()),
    };
    if n > 100_000 {
        return Err("at most 100000 steps".into());
    }
    let params = StrutConfig::full_layout().strut_params_from(std::path::Path::new("."))?;
    let mut sum = 0.0;
    match model {
        "quarter" => {
            let s = hydrostrut_vehicle::bench::scenario(&params, n.max(1))?;
            let mut sim = hydrostrut_vehicle::bench::start(&s)?;
            let road = |t: f64| s.road.at(t);
            for _ in 0..n {
                sum += sim.step(&road)?.body[0];
            }
        }
        "full" | "dlc" => {
            let v = FullConfig::default();
            let u = 60.0 / 3.6;
            let course = Course {
                base: Base::Flat,
                events: Vec::new(),
                speed_m_s: u,
                duration_s: if model == "dlc" {
                    n as f64 * 1e-3
                } else {
                    10.0
                },
            };
            let scenario = FullScenario::driving(
                v,
                StrutConfig::full_layout(),
                course,
                Default::default(),
                "dlc",
            )?;
            let built = scenario.build(&params)?;
            if model == "dlc" {
                let s = built.run(|_| true)?;
                println!("dlc: {} steps ({:e})", s.steps, s.roll_rad.max);
                return Ok(());
            }
            let car = &built.car;
            let open = [[0.0; 2]; 4];
            let (mut s, _) = car.start(open, open, 0.0)?;
            // a steer like the lane change's first swing, without running the driver
            for k in 0..n {
                let t = k as f64 * car.dt_s;
                let steer = 0.05 * (std::f64::consts::PI * t).sin();
                sum += car.step(&mut s, [(0.0, 0.0); 4], open, steer, None)?.q[0][2];
            }
        }
        "single" | "strut" => sum = strut_alone(model == "strut", n)?,
        _ => return Err(format!("{model}: quarter, full, dlc, single or strut").into()),
    }
    println!("{model}: {n} steps ({sum:e})");
    Ok(())
}

/// `n` steps of the strut alone (the test layout, or the full one with `full`); the sum of its
/// forces. Apart from `main`, so that the other models' loops compile as they did.
#[inline(never)]
fn strut_alone(full: bool, n: usize) -> Result<f64, Box<dyn std::error::Error>> {
    use hydrostrut::strut::StrutModel;
    // the test layout or the full 4S4CVD (Brent split) on a 1.5 Hz, 30 mm sine with a 9 Hz
    // ripple at 0.6 A (1.2 A on valve 2), 1 ms steps
    let cfg = if full {
        StrutConfig::full_layout()
    } else {
        StrutConfig::test_layout()
    };
    let strut = cfg.build(std::path::Path::new("."))?;
    let input = |t: f64| {
        let w = std::f64::consts::TAU;
        hydrostrut::strut::StrutInput {
            displacement_m: -0.03 * (w * 1.5 * t).sin() - 0.002 * (w * 9.0 * t).sin(),
            velocity_m_s: -0.03 * w * 1.5 * (w * 1.5 * t).cos()
                - 0.002 * w * 9.0 * (w * 9.0 * t).cos(),
            current_1_a: 0.6,
            current_2_a: if full { 1.2 } else { 0.0 },
        }
    };
    let (mut s, _) = strut.start(0.0, &input(0.0))?;
    let mut sum = 0.0;
    for k in 1..=n {
        sum += strut.step(&mut s, 1e-3, &input(k as f64 * 1e-3))?.force_n;
    }
    Ok(sum)
}
