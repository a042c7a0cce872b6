//! The design points of a sweep: the full grid of the factors' levels (mixed-radix order, the
//! first factor slowest), or a Latin hypercube: each factor's range cut into `N` equal strata,
//! one point in each, the strata paired at random (McKay, Beckman & Conover 1979), from a seed
//! (the core's SplitMix64, the same points on every platform).

use super::spec::{DesignKind, DesignSection, Factor};
use hydrostrut::input::road::SplitMix64;

/// The most design points (of a grid or a hypercube).
pub const MAX_POINTS: usize = 1_000_000;

/// The most factors of a sweep.
pub const MAX_FACTORS: usize = 64;

/// The levels of a factor on a grid (at most [`MAX_POINTS`], counted before allocating).
pub fn levels(f: &Factor) -> Result<Vec<f64>, String> {
    if let Some(n) = f.steps.filter(|&n| n > MAX_POINTS) {
        return Err(format!(
            "factor {}: steps = {n}, at most {MAX_POINTS}",
            f.name
        ));
    }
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

/// The points of a design: a grid's levels (its points made from the index, the first factor
/// slowest), or a hypercube's table.
#[derive(Debug, Clone, PartialEq)]
pub enum Design {
    /// Every combination of each factor's levels.
    Grid(Vec<Vec<f64>>),
    /// Rows of `factors` values, one per point.
    Table {
        /// Points.
        points: usize,
        /// Values per point.
        factors: usize,
        /// The points, row after row.
        values: Vec<f64>,
    },
}

impl Design {
    /// Number of points.
    pub fn len(&self) -> usize {
        match self {
            // checked when the grid was made
            Design::Grid(levels) => levels.iter().map(Vec::len).product(),
            Design::Table { points, .. } => *points,
        }
    }

    /// Whether there are no points.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The factors' values at point `i` (`i < len()`).
    pub fn point(&self, mut i: usize) -> Vec<f64> {
        match self {
            Design::Grid(levels) => {
                let mut row = vec![0.0; levels.len()];
                for (k, l) in levels.iter().enumerate().rev() {
                    row[k] = l[i % l.len()];
                    i /= l.len();
                }
                row
            }
            Design::Table {
                factors, values, ..
            } => values[i * factors..(i + 1) * factors].to_vec(),
        }
    }
}

/// The design of `factors` (at most [`MAX_FACTORS`], [`MAX_POINTS`] points).
pub fn design(section: &DesignSection, factors: &[Factor]) -> Result<Design, String> {
    if factors.len() > MAX_FACTORS {
        return Err(format!("{} factors: at most {MAX_FACTORS}", factors.len()));
    }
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
            let total = levels.iter().try_fold(1usize, |t, l| {
                t.checked_mul(l.len()).filter(|&t| t <= MAX_POINTS)
            });
            if total.is_none() {
                let points: f64 = levels.iter().map(|l| l.len() as f64).product();
                return Err(format!(
                    "the grid has {points:e} points, at most {MAX_POINTS}: fewer levels, or a Latin hypercube"
                ));
            }
            Ok(Design::Grid(levels))
        }
        DesignKind::Lhs => {
            let n = section.points;
            if n == 0 || n > MAX_POINTS {
                return Err(format!(
                    "design.points = {n}: a Latin hypercube needs 1 to {MAX_POINTS} points"
                ));
            }
            let mut rng = SplitMix64::new(section.seed);
            let width = factors.len();
            let mut values = vec![0.0; n * width];
            for (k, f) in factors.iter().enumerate() {
                // a random permutation of the strata (Fisher-Yates), a uniform point in each
                let mut strata: Vec<usize> = (0..n).collect();
                for j in (1..n).rev() {
                    let r = (rng.next_f64() * (j + 1) as f64) as usize;
                    strata.swap(j, r.min(j));
                }
                for (p, &s) in strata.iter().enumerate() {
                    let u = (s as f64 + rng.next_f64()) / n as f64;
                    values[p * width + k] = match (&f.values, f.range) {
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
            Ok(Design::Table {
                points: n,
                factors: width,
                values,
            })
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
        assert_eq!(g.point(0), vec![0.0, 10.0]);
        assert_eq!(g.point(1), vec![0.0, 20.0]);
        assert_eq!(g.point(5), vec![1.0, 20.0]);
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
            let mut strata: Vec<usize> = (0..h.len())
                .map(|p| ((h.point(p)[k] - lo) / (hi - lo) * 50.0) as usize)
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

    #[test]
    fn sizes_are_checked_before_anything_is_allocated() {
        let two = |k: usize| Factor {
            name: format!("f{k}"),
            values: Some(vec![0.0, 1.0]),
            range: None,
            steps: None,
            log: false,
        };
        // 2^64 points overflowed to a sweep of none; 2^40 are refused by their count
        let e = design(
            &DesignSection::default(),
            &(0..64).map(two).collect::<Vec<_>>(),
        )
        .unwrap_err();
        assert!(e.contains("at most 1000000"), "{e}");
        let e = design(
            &DesignSection::default(),
            &(0..65).map(two).collect::<Vec<_>>(),
        )
        .unwrap_err();
        assert!(e.contains("at most 64"), "{e}");
        let e = design(
            &DesignSection::default(),
            &[factor("a", [0.0, 1.0], Some(usize::MAX))],
        )
        .unwrap_err();
        assert!(e.contains("steps = 18446744073709551615"), "{e}");
        let empty = design(&DesignSection::default(), &[]).unwrap();
        assert_eq!((empty.len(), empty.point(0)), (1, vec![]));
    }
}
