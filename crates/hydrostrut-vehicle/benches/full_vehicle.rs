//! Criterion benchmarks of the full vehicle on four 4S4CVD struts: one coupled step through
//! the default lane change's steering (the model alone, the driver's steer replayed), and the
//! whole ISO 3888-1 lane change at 60 km/h (10 s at 1 kHz: build, level, drive, measure).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use hydrostrut::config::StrutConfig;
use hydrostrut_vehicle::full::config::FullConfig;
use hydrostrut_vehicle::full::scenario::FullScenario;
use hydrostrut_vehicle::road::spec::Base;
use hydrostrut_vehicle::scenario::Course;

fn full_vehicle(c: &mut Criterion) {
    let strut = StrutConfig::full_layout();
    let params = strut.strut_params_from(std::path::Path::new(".")).unwrap();
    let v = FullConfig::default();
    let u = 60.0 / 3.6;
    let course = Course {
        base: Base::Flat,
        events: Vec::new(),
        speed_m_s: u,
        duration_s: 10.0,
    };
    let scenario = FullScenario::driving(v, strut, course, Default::default(), "dlc").unwrap();
    let built = scenario.build(&params).unwrap();
    // the lane change's steer and currents, replayed into the bare step
    let mut steer = Vec::new();
    built
        .run(|o| {
            steer.push(o.lateral.steer_rad);
            true
        })
        .unwrap();
    let car = &built.car;
    let open = [[0.0; 2]; 4];
    let (s0, _) = car.start(open, open, 0.0).unwrap();
    let steps = steer.len() - 1;
    c.bench_function("full_vehicle/step", |b| {
        let (mut s, mut n) = (s0, 0);
        b.iter(|| {
            if n == steps {
                (s, n) = (s0, 0);
            }
            n += 1;
            black_box(
                car.step(&mut s, [(0.0, 0.0); 4], open, steer[n], None)
                    .unwrap(),
            )
        })
    });
    let mut group = c.benchmark_group("full_vehicle");
    group.sample_size(10);
    group.bench_function("lane_change_10s", |b| {
        b.iter(|| black_box(scenario.build(&params).unwrap().run(|_| true).unwrap()))
    });
    group.finish();
}

criterion_group!(benches, full_vehicle);
criterion_main!(benches);
