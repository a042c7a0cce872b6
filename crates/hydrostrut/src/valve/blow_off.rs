//! A blow-off (pressure-relief) valve in parallel with the proportional valve: closed below its
//! cracking pressure `p_c`, above it passing a flow proportional to the excess,
//!
//! ```text
//! Q_b = g (|dp| - p_c)+ sign(dp),     Q = Q_v(dp) + Q_b(dp)
//! ```
//!
//! with `Q_v` the proportional valve's flow at the drop (its map, inverted). For a total flow
//! `Q` the drop is therefore the map's drop while that stays below `p_c`, and otherwise the
//! `dp = p_c + Q_b / g` at which the map passes the rest, `Q - Q_b` (one monotone scalar
//! equation in `Q_b` on `[0, |Q|]`, safeguarded Newton). The drop never exceeds `p_c + |Q| / g`:
//! the cap on the lock-up shocks of a hard valve at high velocity that the paper warns of
//! (later Pretoria work fits such valves). The slope is that of two conductances in parallel,
//! `d dp / dQ = 1 / (1 / dp_v' + g)`. It acts on an open proportional valve; a blocked one
//! passes nothing in this model (the strut-side oil's compliance then carries the load).

/// The blow-off valve's parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BlowOff {
    /// Cracking pressure `p_c`, Pa (positive).
    pub cracking_pa: f64,
    /// Flow gain `g` above cracking, m3/(s Pa) (positive).
    pub gain_m3_s_pa: f64,
}

impl BlowOff {
    /// The drop (Pa) and its slope (Pa s/m3) for the total flow `q` (m3/s), the proportional
    /// valve's being `valve(q) = (dp, d dp / dq)`.
    #[inline]
    pub fn drop_with_slope(&self, q: f64, valve: impl Fn(f64) -> (f64, f64)) -> (f64, f64) {
        let (d0, s0) = valve(q);
        if d0.is_nan() || d0.abs() <= self.cracking_pa {
            return (d0, s0);
        }
        let (pc, g) = (self.cracking_pa, self.gain_m3_s_pa);
        let sg = if d0 >= 0.0 { 1.0 } else { -1.0 };
        // f(b) = |dp_v(q - sg b)| - p_c - b / g falls from f(0) > 0; at b = |q| the valve
        // passes nothing (its drop 0 at no flow), so f(|q|) < 0
        let f = |b: f64| {
            let (d, s) = valve(q - sg * b);
            (d.abs() - pc - b / g, -s.abs() - 1.0 / g, s)
        };
        let (mut lo, mut hi) = (0.0, q.abs());
        let mut b = (g * (d0.abs() - pc)).min(0.5 * hi);
        let mut slope_v = s0;
        for _ in 0..60 {
            let (fb, dfb, s) = f(b);
            slope_v = s;
            if fb > 0.0 {
                lo = b;
            } else {
                hi = b;
            }
            let newton = b - fb / dfb;
            let next = if newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
            if (next - b).abs() <= 1e-13 * q.abs() || fb == 0.0 {
                b = next;
                break;
            }
            b = next;
        }
        let dp = sg * (pc + b / g);
        let slope = if slope_v.abs() > 0.0 {
            1.0 / (1.0 / slope_v + g)
        } else {
            0.0
        };
        (dp, slope)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_drop_is_capped_and_the_flows_add_up() {
        // a quadratic valve dp = k q |q|, k = 1e13 Pa s2/m6 (1 MPa at 3.2e-4 m3/s)
        let k = 1e13;
        let valve = |q: f64| (k * q * q.abs(), 2.0 * k * q.abs());
        let b = BlowOff {
            cracking_pa: 2e6,
            gain_m3_s_pa: 1e-10,
        };
        // below cracking: the valve alone
        assert_eq!(b.drop_with_slope(3e-4, valve), valve(3e-4));
        for q in [5e-4, 1e-3, -2e-3, 5e-3] {
            let (dp, s) = b.drop_with_slope(q, valve);
            let qb = b.gain_m3_s_pa * (dp.abs() - b.cracking_pa) * dp.signum();
            let qv = dp.signum() * (dp.abs() / k).sqrt();
            assert!(((qv + qb) / q - 1.0).abs() < 1e-10, "q {q}: {qv} + {qb}");
            assert!(dp.abs() <= b.cracking_pa + q.abs() / b.gain_m3_s_pa);
            assert!(dp.abs() < valve(q).0.abs());
            // the slope by finite differences
            let e = 1e-9 * q.abs();
            let fd =
                (b.drop_with_slope(q + e, valve).0 - b.drop_with_slope(q - e, valve).0) / (2.0 * e);
            assert!((fd / s - 1.0).abs() < 1e-5, "q {q}: {fd} vs {s}");
        }
    }
}
