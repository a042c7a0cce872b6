//! The design points of a sweep: the full grid of the factors' levels (mixed-radix order, the
//! first factor slowest), or a Latin hypercube: each factor's range cut into `N` equal strata,
//! one point in each, the strata paired at random (McKay, Beckman & Conover 1979), from a seed
//! (the core's SplitMix64, the same points on every platform).

use super::spec::{DesignKind, DesignSection, Factor};
use hydrostrut::input::road::SplitMix64;

/// The levels of a factor on a grid.
pub fn levels(f: &Factor) -> Result<Vec<f64>, String> {
    match (&f.values, f.range, f.steps) {
        (Some(v), None, None) if !v.is_empty() => Ok(v.clone()),
        (None, Some([lo, hi]), Some(n)) if n >= 1 => Ok((0..n)
            .map(|k| {
                let u = if n == 1 {
                    0.0
                } else {
                    k as f64 / (n - 1) as f64
                };
                along(f, lo, hi, u)
            })
            .collect()),
        _ => Err(format!(
            "factor {}: give `values = [...]`, or `range = [low, high]` with `steps = N` on a grid",
            f.name
        )),
    }
}

fn along(f: &Factor, lo: f64, hi: f64, u: f64) -> f64 {
    if f.log {
        (lo.ln() + u * (hi.ln() - lo.ln())).exp()
    } else {
        // weighted ends: the levels of a grid land on round numbers where they can
        (1.0 - u) * lo + u * hi
    }
}

/// The design: one row of factor values per point.
pub fn design(section: &DesignSection, factors: &[Factor]) -> Result<Vec<Vec<f64>>, String> {
    for f in factors {
        if let Some([lo, hi]) = f.range {
            if !(lo.is_finite() && hi.is_finite() && lo <= hi) || (f.log && lo <= 0.0) {
                return Err(format!(
                    "factor {}: range [{lo}, {hi}] must be finite, low <= high (positive when log)",
                    f.name
                ));
            }
        }
        if let Some(v) = &f.values {
            if let Some(x) = v.iter().find(|x| !x.is_finite()) {
                return Err(format!("factor {}: value {x} is not finite", f.name));
            }
        }
    }
    match section.kind {
        DesignKind::Grid => {
            let levels: Vec<Vec<f64>> = factors.iter().map(levels).collect::<Result<_, _>>()?;
            let total: usize = levels.iter().map(Vec::len).product();
            if total > 10_000_000 {
                return Err(format!("the grid has {total} points, at most 1e7"));
            }
            Ok((0..total)
                .map(|mut i| {
                    let mut row = vec![0.0; levels.len()];
                    for (k, l) in levels.iter().enumerate().rev() {
                        row[k] = l[i % l.len()];
                        i /= l.len();
                    }
                    row
                })
                .collect())
        }
        DesignKind::Lhs => {
            let n = section.points;
            if n == 0 || n > 10_000_000 {
                return Err(format!(
                    "design.points = {n}: a Latin hypercube needs 1 to 1e7 points"
                ));
            }
            let mut rng = SplitMix64::new(section.seed);
            let mut rows = vec![vec![0.0; factors.len()]; n];
            for (k, f) in factors.iter().enumerate() {
                // a random permutation of the strata (Fisher-Yates), a uniform point in each
                let mut strata: Vec<usize> = (0..n).collect();
                for j in (1..n).rev() {
                    let r = (rng.next_f64() * (j + 1) as f64) as usize;
                    strata.swap(j, r.min(j));
                }
                for (row, &s) in rows.iter_mut().zip(&strata) {
                    let u = (s as f64 + rng.next_f64()) / n as f64;
                    row[k] = match (&f.values, f.range) {
                        (Some(v), None) if !v.is_empty() => {
                            v[((u * v.len() as f64) as usize).min(v.len() - 1)]
                        }
                        (None, Some([lo, hi])) => along(f, lo, hi, u),
                        _ => {
                            return Err(format!(
                                "factor {}: give `values = [...]` or `range = [low, high]`",
                                f.name
                            ))
                        }
                    };
                }
            }
            Ok(rows)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn factor(name: &str, range: [f64; 2], steps: Option<usize>) -> Factor {
        Factor {
            name: name.into(),
            values: None,
            range: Some(range),
            steps,
            log: false,
        }
    }

    #[test]
    fn a_grid_has_every_combination_and_a_hypercube_one_point_per_stratum() {
        let f = [
            factor("a", [0.0, 1.0], Some(3)),
            Factor {
                name: "b".into(),
                values: Some(vec![10.0, 20.0]),
                range: None,
                steps: None,
                log: false,
            },
        ];
        let g = design(&DesignSection::default(), &f).unwrap();
        assert_eq!(g.len(), 6);
        assert_eq!(g[0], vec![0.0, 10.0]);
        assert_eq!(g[1], vec![0.0, 20.0]);
        assert_eq!(g[5], vec![1.0, 20.0]);
        let s = DesignSection {
            kind: DesignKind::Lhs,
            points: 50,
            seed: 3,
        };
        let f = [
            factor("a", [0.0, 5.0], None),
            factor("b", [-1.0, 1.0], None),
        ];
        let h = design(&s, &f).unwrap();
        assert_eq!(h, design(&s, &f).unwrap(), "the same seed, the same points");
        for (k, (lo, hi)) in [(0.0, 5.0), (-1.0, 1.0)].into_iter().enumerate() {
            let mut strata: Vec<usize> = h
                .iter()
                .map(|r| ((r[k] - lo) / (hi - lo) * 50.0) as usize)
                .collect();
            strata.sort();
            assert_eq!(
                strata,
                (0..50).collect::<Vec<_>>(),
                "factor {k}: one point in each stratum"
            );
        }
        assert!(design(&s, &[factor("a", [1.0, 0.0], None)])
            .unwrap_err()
            .contains("low <= high"));
    }
}
