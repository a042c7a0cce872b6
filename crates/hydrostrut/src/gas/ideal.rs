//! Ideal-gas heat capacity of nitrogen (Jacobsen & Stewart 1973 form, coefficients of
//! Younglove 1982), and its entropy integral.
//!
//! ```text
//! c_p0 / R = N1/T^3 + N2/T^2 + N3/T + N4 + N5 T + N6 T^2 + N7 T^3 + N8 y^2 e^y / (e^y - 1)^2
//! y = N9 / T,    c_v0 = c_p0 - R        (the paper's Eq. 5)
//! ```
//!
//! The internal energy needs `integral c_v0 dT`, the entropy `integral c_v0 / T dT`; both are
//! analytic:
//!
//! ```text
//! integral c_p0 / R dT = -N1/(2T^2) - N2/T + N3 ln T + N4 T + N5 T^2/2 + N6 T^3/3 + N7 T^4/4
//!                        + N8 N9 / (e^y - 1)
//! ```
//!
//!
//! ```text
//! integral c_p0 / (R T) dT = -N1/(3T^3) - N2/(2T^2) - N3/T + N4 ln T + N5 T + N6 T^2/2
//!                           + N7 T^3/3 + N8 (y / (e^y - 1) - ln(1 - e^-y))
//! ```

/// Coefficients `N1..N9` of the ideal-gas heat capacity (dimensionless, `N9` in K).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IdealHeatCapacity {
    /// `N1..N8` (dimensionless, with `T` in K) followed by `N9`, K.
    pub n: [f64; 9],
    /// Specific gas constant `R`, J/(kg K), that scales `c_p0 / R`.
    pub r: f64,
}

impl IdealHeatCapacity {
    /// Nitrogen (Younglove 1982), with the specific gas constant `r` (J/(kg K)) of the
    /// equation of state it is used with.
    ///
    /// ```
    /// use hydrostrut::gas::IdealHeatCapacity;
    /// let cv0 = IdealHeatCapacity::nitrogen(296.80).cv0(300.0);
    /// assert!((cv0 - 742.18).abs() < 0.02);
    /// ```
    pub fn nitrogen(r: f64) -> Self {
        Self {
            n: [
                -735.210401157252,
                34.2239980411978,
                -0.55764828456762,
                3.50404228308756,
                -1.73390185081005e-5,
                1.74650849766463e-8,
                -3.56892033544348e-12,
                1.00538722808834,
                3353.4061,
            ],
            r,
        }
    }

    /// Ideal-gas isobaric heat capacity `c_p0`, J/(kg K), at temperature `t` (K).
    #[inline]
    pub fn cp0(&self, t: f64) -> f64 {
        let n = &self.n;
        let y = n[8] / t;
        let ey = y.exp();
        let em1 = ey - 1.0;
        let inv = 1.0 / t;
        let poly =
            ((n[0] * inv + n[1]) * inv + n[2]) * inv + n[3] + t * (n[4] + t * (n[5] + t * n[6]));
        self.r * (poly + n[7] * y * y * ey / (em1 * em1))
    }

    /// Ideal-gas isochoric heat capacity `c_v0 = c_p0 - R`, J/(kg K), at `t` (K).
    #[inline]
    pub fn cv0(&self, t: f64) -> f64 {
        self.cp0(t) - self.r
    }

    /// `integral c_v0 dT` up to `t` (K), J/kg, with an arbitrary constant: the ideal-gas part of
    /// the specific internal energy.
    #[inline]
    pub fn energy_integral(&self, t: f64) -> f64 {
        let n = &self.n;
        let y = n[8] / t;
        let inv = 1.0 / t;
        let f = -n[0] * inv * inv / 2.0 - n[1] * inv
            + n[2] * t.ln()
            + t * ((n[3] - 1.0) + t * (n[4] / 2.0 + t * (n[5] / 3.0 + t * n[6] / 4.0)))
            + n[7] * n[8] / y.exp_m1();
        self.r * f
    }

    /// `integral c_v0 / T dT` up to `t` (K), J/(kg K), with an arbitrary constant.
    #[inline]
    pub fn entropy_integral(&self, t: f64) -> f64 {
        let n = &self.n;
        let y = n[8] / t;
        let inv = 1.0 / t;
        let inv2 = inv * inv;
        let f = -n[0] * inv2 * inv / 3.0 - n[1] * inv2 / 2.0 - n[2] * inv
            + (n[3] - 1.0) * t.ln()
            + t * (n[4] + t * (n[5] / 2.0 + t * n[6] / 3.0))
            + n[7] * (y / y.exp_m1() - (-(-y).exp()).ln_1p());
        self.r * f
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn energy_integral_derivative_is_cv0() {
        let c = IdealHeatCapacity::nitrogen(296.8);
        for t in [150.0, 293.15, 400.0, 800.0] {
            let h = 1e-5 * t;
            let d = (c.energy_integral(t + h) - c.energy_integral(t - h)) / (2.0 * h);
            assert!(
                (d / c.cv0(t) - 1.0).abs() < 1e-8,
                "{t}: {d} vs {}",
                c.cv0(t)
            );
        }
    }

    #[test]
    fn entropy_integral_derivative_is_cv0_over_t() {
        let c = IdealHeatCapacity::nitrogen(296.80);
        for &t in &[100.0, 200.0, 293.15, 400.0, 600.0] {
            let h = 1e-3;
            let d = (c.entropy_integral(t + h) - c.entropy_integral(t - h)) / (2.0 * h);
            assert!(
                (d * t - c.cv0(t)).abs() < 1e-5,
                "at {t}: {} vs {}",
                d * t,
                c.cv0(t)
            );
        }
    }

    #[test]
    fn cv0_is_near_five_halves_r_at_room_temperature() {
        let c = IdealHeatCapacity::nitrogen(296.80);
        // Diatomic gas with frozen vibration: c_v0 close to 2.5 R.
        assert!((c.cv0(300.0) / (2.5 * 296.80) - 1.0).abs() < 0.002);
        // NOTES.md check value 742.18 J/(kg K) with R = 296.80 (the sum gives 742.168).
        assert!((c.cv0(300.0) - 742.18).abs() < 0.02);
    }
}

/// `c_v0(T)` and `integral c_v0/T dT` tabulated as cubic Hermite interpolants on a 0.5 K grid
/// from 100 K to 1000 K (slopes exact: `d/dT integral = c_v0 / T`; `dc_v0/dT` by central
/// differences), so that the hot loop avoids the exponential and logarithms of the correlation.
/// Deviation from the correlation: below 1e-11 relative (tested).
#[derive(Debug, Clone, PartialEq)]
pub struct IdealTable {
    t0: f64,
    h: f64,
    /// `1 / h`: `h` is a power of two, so multiplying by it is dividing by `h`, bit for bit.
    inv_h: f64,
    /// The last node's index as a float, the end of the table in units of `h`.
    s_end: f64,
    /// The last cell's index.
    last_cell: i32,
    /// `[c_v0, dc_v0/dT, integral c_v0/T, c_v0 / T, integral c_v0]` per node.
    nodes: Vec<[f64; 5]>,
    source: IdealHeatCapacity,
}

impl IdealTable {
    /// Lowest tabulated temperature, K.
    pub const T_MIN: f64 = 100.0;
    /// Highest tabulated temperature, K.
    pub const T_MAX: f64 = 1000.0;

    /// Tabulates `c`.
    pub fn new(c: IdealHeatCapacity) -> Self {
        let h = 0.5;
        let n = ((Self::T_MAX - Self::T_MIN) / h).round() as usize + 1;
        let nodes = (0..n)
            .map(|k| {
                let t = Self::T_MIN + k as f64 * h;
                let d = 1e-3;
                let dcv = (c.cv0(t + d) - c.cv0(t - d)) / (2.0 * d);
                let cv = c.cv0(t);
                [cv, dcv, c.entropy_integral(t), cv / t, c.energy_integral(t)]
            })
            .collect();
        Self {
            t0: Self::T_MIN,
            h,
            inv_h: 1.0 / h,
            s_end: (n - 1) as f64,
            last_cell: n as i32 - 2,
            nodes,
            source: c,
        }
    }

    /// The correlation tabulated.
    pub fn source(&self) -> &IdealHeatCapacity {
        &self.source
    }

    /// `dc_v0/dT`, J/(kg K2), at `t` (K): the derivative of the table's interpolant (central
    /// differences of the correlation outside its range).
    #[inline]
    pub fn dcv0_dt(&self, t: f64) -> f64 {
        let s = (t - self.t0) * self.inv_h;
        if !(s >= 0.0 && s < self.s_end) {
            return (self.source.cv0(t + 1e-3) - self.source.cv0(t - 1e-3)) / 2e-3;
        }
        let (k, x) = crate::interp::hermite::cell(s, self.last_cell);
        let (a, b) = (&self.nodes[k], &self.nodes[k + 1]);
        let x2 = x * x;
        (6.0 * x2 - 6.0 * x) * (a[0] - b[0]) * self.inv_h
            + (3.0 * x2 - 4.0 * x + 1.0) * a[1]
            + (3.0 * x2 - 2.0 * x) * b[1]
    }

    /// `(c_v0, integral c_v0/T dT, dc_v0/dT)` at `t` (K) in one pass.
    #[inline]
    pub fn eval3(&self, t: f64) -> (f64, f64, f64) {
        let s = (t - self.t0) * self.inv_h;
        if !(s >= 0.0 && s < self.s_end) {
            return (
                self.source.cv0(t),
                self.source.entropy_integral(t),
                self.dcv0_dt(t),
            );
        }
        let (k, x) = crate::interp::hermite::cell(s, self.last_cell);
        let (a, b) = (&self.nodes[k], &self.nodes[k + 1]);
        let w = crate::interp::hermite::basis(x);
        let h00 = w.h[0];
        let h10 = w.d[0] * self.h;
        let h01 = w.h[1];
        let h11 = w.d[1] * self.h;
        let d = w.hp[0] * (a[0] - b[0]) * self.inv_h + w.dp[0] * a[1] + w.dp[1] * b[1];
        (
            h00 * a[0] + h10 * a[1] + h01 * b[0] + h11 * b[1],
            h00 * a[2] + h10 * a[3] + h01 * b[2] + h11 * b[3],
            d,
        )
    }

    /// `integral c_v0 dT` at `t` (K), J/kg (the ideal-gas internal energy, arbitrary constant):
    /// Hermite with the exact slope `c_v0` inside the table, the correlation outside.
    #[inline]
    pub fn energy(&self, t: f64) -> f64 {
        self.cv0_and_energy(t).1
    }

    /// `(c_v0, integral c_v0 dT)` at `t` (K) in one look-up (the energy audit of a step).
    #[inline]
    pub fn cv0_and_energy(&self, t: f64) -> (f64, f64) {
        let s = (t - self.t0) * self.inv_h;
        if !(s >= 0.0 && s < self.s_end) {
            return (self.source.cv0(t), self.source.energy_integral(t));
        }
        let (k, x) = crate::interp::hermite::cell(s, self.last_cell);
        let (a, b) = (&self.nodes[k], &self.nodes[k + 1]);
        let w = crate::interp::hermite::basis(x);
        let (h10, h11) = (w.d[0] * self.h, w.d[1] * self.h);
        (
            w.h[0] * a[0] + h10 * a[1] + w.h[1] * b[0] + h11 * b[1],
            w.h[0] * a[4] + h10 * a[0] + w.h[1] * b[4] + h11 * b[0],
        )
    }

    /// `(c_v0, integral c_v0/T dT)` at `t` (K): from the table inside its range, from the
    /// correlation outside.
    #[inline]
    pub fn eval(&self, t: f64) -> (f64, f64) {
        let (cv0, s0, _) = self.eval3(t);
        (cv0, s0)
    }
}

#[cfg(test)]
mod table_tests {
    use super::*;

    #[test]
    fn the_node_spacing_is_a_power_of_two() {
        // the look-ups multiply by 1 / h: the same as dividing by h, bit for bit, only then
        let t = IdealTable::new(IdealHeatCapacity::nitrogen(296.8));
        assert_eq!(t.h.log2().fract(), 0.0, "h = {}", t.h);
        assert_eq!(t.h * t.inv_h, 1.0);
        for x in [0.1, 1.0 / 3.0, 2.7e-300, 6.02e23] {
            assert_eq!(x * t.inv_h, x / t.h);
        }
    }

    #[test]
    fn tabulated_energy_matches_the_correlation() {
        let c = IdealHeatCapacity::nitrogen(296.8);
        let t = IdealTable::new(c);
        for k in 0..1000 {
            let temp = 101.0 + 0.8917 * k as f64;
            let (a, b) = (t.energy(temp), c.energy_integral(temp));
            assert!(
                (a - b).abs() < 1e-9 * b.abs().max(1e3),
                "{temp}: {a} vs {b}"
            );
        }
    }

    #[test]
    fn table_matches_the_correlation() {
        let c = IdealHeatCapacity::nitrogen(296.79);
        let t = IdealTable::new(c);
        let mut worst: f64 = 0.0;
        for k in 0..=9000 {
            let temp = 100.0 + 0.1 * k as f64 + 0.0173;
            let (cv, s) = t.eval(temp);
            worst = worst.max((cv / c.cv0(temp) - 1.0).abs());
            worst =
                worst.max((s - c.entropy_integral(temp)).abs() / c.entropy_integral(temp).abs());
        }
        assert!(worst < 1e-11, "{worst}");
        for &temp in &[150.3, 293.15, 612.7, 50.0] {
            let (a, b, d3) = t.eval3(temp);
            assert_eq!((a, b), t.eval(temp));
            assert!((d3 - t.dcv0_dt(temp)).abs() < 1e-12);
            let fd = (c.cv0(temp + 1e-3) - c.cv0(temp - 1e-3)) / 2e-3;
            assert!(
                (t.dcv0_dt(temp) - fd).abs() < 1e-6 * fd.abs().max(1e-3),
                "{temp}"
            );
        }
        assert_eq!(t.eval(50.0).0, c.cv0(50.0));
    }
}
