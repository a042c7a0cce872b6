//! Brent's root finder and bounded minimiser against SciPy (`scripts/reference/solvers.py`):
//! the same iterates, so the same answer and evaluation counts.

mod harness;
use hydrostrut::solve::{brent, fminbnd, BrentOptions, FminbndOptions};

fn function(k: usize, x: f64) -> f64 {
    match k {
        0 => x * x * x - 2.0 * x - 5.0,
        1 => x.cos() - x,
        2 => x.exp() - 1e3,
        3 => (5.0 * (x - 0.3)).atan().abs(),
        4 => (x - 0.7).powi(2) * (x + 0.1) + (3.0 * x).sin(),
        5 => (1e6 * (x - 0.1234567) + 3e5 * (x - 0.1234567).powi(3)).abs(),
        _ => unreachable!(),
    }
}

const BOUNDS: [(f64, f64); 6] = [
    (2.0, 3.0),
    (0.0, 1.0),
    (0.0, 20.0),
    (0.0, 1.0),
    (-1.0, 2.0),
    (0.0, 1.0),
];

#[test]
fn brent_and_fminbnd_match_scipy() {
    let r = harness::reference(
        "solvers_scipy.csv",
        &["function", "kind", "x", "evaluations"],
    );
    for k in 0..r.len() {
        let f = r.column("function").unwrap()[k] as usize;
        let kind = r.column("kind").unwrap()[k];
        let x_ref = r.column("x").unwrap()[k];
        let n_ref = r.column("evaluations").unwrap()[k] as usize;
        let (a, b) = BOUNDS[f];
        if kind == 0.0 {
            let root = brent(
                |x| function(f, x),
                a,
                b,
                BrentOptions {
                    xtol: 2e-12,
                    ..BrentOptions::default()
                },
            )
            .unwrap();
            assert!(
                (root.x - x_ref).abs() <= 4e-12,
                "root {f}: {} vs {x_ref}",
                root.x
            );
            assert!(
                root.evaluations.abs_diff(n_ref) <= 1,
                "root {f}: {} evaluations vs {n_ref}",
                root.evaluations
            );
        } else {
            let m = fminbnd(
                |x| function(f, x),
                a,
                b,
                FminbndOptions {
                    xatol: 1e-5,
                    max_evaluations: 500,
                    ..FminbndOptions::default()
                },
            );
            assert!(
                (m.x - x_ref).abs() <= 1e-12 * x_ref.abs().max(1.0),
                "min {f}: {} vs {x_ref}",
                m.x
            );
            assert_eq!(m.evaluations, n_ref, "min {f}");
        }
    }
}
