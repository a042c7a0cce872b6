//! Criterion benchmarks of the quarter car on the full strut (the scenario of `hydrostrut
//! bench`: a Defender corner, class C road at 72 km/h, 1 kHz, passive 0.6 A) against the
//! strut's own step on the inputs the quarter car gave it.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use hydrostrut::config::StrutConfig;
use hydrostrut_vehicle::bench::{drive, scenario, start, StrutStep};
use hydrostrut_vehicle::suspension::Suspension;

fn quarter_car(c: &mut Criterion) {
    let params = StrutConfig::full_layout()
        .strut_params_from(std::path::Path::new("."))
        .unwrap();
    let steps = 4000;
    let s = scenario(&params, steps).unwrap();
    let mut inputs: Vec<StrutStep> = Vec::new();
    drive(&s, steps, Some(&mut inputs)).unwrap();
    let sim0 = start(&s).unwrap();
    let road = |t: f64| s.road.at(t);
    c.bench_function("quarter_car/step_full", |b| {
        let (mut sim, mut n) = (sim0.clone(), 0);
        b.iter(|| {
            if n == steps {
                (sim, n) = (sim0.clone(), 0);
            }
            n += 1;
            black_box(sim.step(&road).unwrap())
        })
    });
    let state0 = *sim0.state();
    c.bench_function("quarter_car/strut_alone_full", |b| {
        let (mut e, mut n) = (state0.element, 0);
        b.iter(|| {
            if n == steps {
                (e, n) = (state0.element, 0);
            }
            let i = &inputs[n];
            n += 1;
            black_box(
                Suspension::step(
                    &s.car.element,
                    &mut e,
                    s.car.dt_s,
                    i.x_m,
                    i.v_m_s,
                    i.current_a,
                )
                .unwrap(),
            )
        })
    });
}

criterion_group!(benches, quarter_car);
criterion_main!(benches);
