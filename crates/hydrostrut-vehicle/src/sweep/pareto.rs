//! The non-dominated designs of two objectives, both minimised: a point is on the front when
//! no other is at least as good in both and better in one. Sorted by the first objective, a
//! point is on the front when its second beats every earlier one's (Kung et al. 1975), with
//! ties in the first resolved by the second; points with a NaN are never on it.

/// Whether each point `(a, b)` is non-dominated.
pub fn front(points: &[(f64, f64)]) -> Vec<bool> {
    let mut order: Vec<usize> = (0..points.len())
        .filter(|&k| !points[k].0.is_nan() && !points[k].1.is_nan())
        .collect();
    order.sort_by(|&i, &j| {
        points[i]
            .0
            .total_cmp(&points[j].0)
            .then(points[i].1.total_cmp(&points[j].1))
    });
    let mut on = vec![false; points.len()];
    let mut best = f64::INFINITY;
    // the last point and whether it was on the front: an equal point shares its verdict
    let mut last: Option<((f64, f64), bool)> = None;
    for k in order {
        let p = points[k];
        let verdict = match last {
            Some((q, was)) if q == p => was,
            _ => p.1 < best,
        };
        on[k] = verdict;
        if verdict {
            best = best.min(p.1);
        }
        last = Some((p, verdict));
    }
    on
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_front_equals_the_brute_force_definition() {
        let mut rng = hydrostrut::input::road::SplitMix64::new(9);
        let pts: Vec<(f64, f64)> = (0..400)
            .map(|_| {
                (
                    (rng.next_f64() * 20.0).round(),
                    (rng.next_f64() * 20.0).round(),
                )
            })
            .chain([(f64::NAN, 0.0)])
            .collect();
        let f = front(&pts);
        for (k, p) in pts.iter().enumerate() {
            let dominated = p.0.is_nan()
                || pts
                    .iter()
                    .any(|q| q.0 <= p.0 && q.1 <= p.1 && (q.0 < p.0 || q.1 < p.1));
            assert_eq!(f[k], !dominated, "{p:?}");
        }
        assert!(f.iter().filter(|x| **x).count() >= 2);
    }
}
