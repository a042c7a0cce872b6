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
//! account), `STEPS` steps of 1 ms.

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
        _ => return Err(format!("{model}: quarter, full or dlc").into()),
    }
    println!("{model}: {n} steps ({sum:e})");
    Ok(())
}
