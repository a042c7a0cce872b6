//! Criterion benchmarks of the strut step: the scenario of `hydrostrut bench` (1 kHz, 50 mm,
//! 1.5 Hz sine, 0.6 A) for the single and the full strut with both flow-split methods, and the
//! constitutive laws on their own.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use hydrostrut::config::Layout;
use hydrostrut::gas::Nitrogen;
use hydrostrut::strut::{SplitMethod, StrutModel};
use hydrostrut_lab::bench::{inputs, strut, DT_S};

fn steps(c: &mut Criterion) {
    for (name, layout, method) in [
        ("step/single", Layout::Single, SplitMethod::Brent),
        ("step/full_brent", Layout::Full, SplitMethod::Brent),
        ("step/full_paper", Layout::Full, SplitMethod::Paper),
    ] {
        let s = strut(layout, method);
        let inp = inputs(&s, 4000);
        let (start, _) = s.start(0.0, &inp[0]).unwrap();
        c.bench_function(name, |b| {
            let mut state = start;
            let mut k = 0;
            b.iter(|| {
                k += 1;
                if k == inp.len() {
                    k = 1;
                    state = start;
                }
                black_box(s.step(&mut state, DT_S, &inp[k]).unwrap())
            })
        });
    }
}

fn laws(c: &mut Criterion) {
    let n = Nitrogen::default();
    c.bench_function("gas/point", |b| {
        b.iter(|| black_box(n.point(black_box(320.0), black_box(0.01))))
    });
    let m = hydrostrut::io::embedded_valve_map();
    c.bench_function("valve/pressure_drop", |b| {
        b.iter(|| black_box(m.pressure_drop(black_box(-0.31), black_box(0.6))))
    });
    let f = hydrostrut::io::embedded_friction();
    c.bench_function("friction/force", |b| {
        b.iter(|| black_box(f.force(black_box(-0.31))))
    });
    let acc = hydrostrut::accumulator::Accumulator::new(
        hydrostrut::accumulator::AccumulatorParams::test_unit(),
    )
    .unwrap();
    let s0 = acc.equilibrium(0.16e-3, 1.27e-13, 101325.0).unwrap();
    let s1 = acc
        .advance(&s0, 1e-3, 0.1598e-3, 1.27e-13, 101325.0)
        .unwrap();
    c.bench_function("accumulator/advance", |b| {
        b.iter(|| {
            black_box(
                acc.advance(
                    black_box(&s1),
                    1e-3,
                    black_box(0.1596e-3),
                    1.27e-13,
                    101325.0,
                )
                .unwrap(),
            )
        })
    });
    let fresh = s1.uncached();
    c.bench_function("accumulator/advance_fresh", |b| {
        b.iter(|| {
            black_box(
                acc.advance(
                    black_box(&fresh),
                    1e-3,
                    black_box(0.1596e-3),
                    1.27e-13,
                    101325.0,
                )
                .unwrap(),
            )
        })
    });
}

criterion_group!(benches, steps, laws);
criterion_main!(benches);
