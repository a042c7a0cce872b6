//! Numbers as the CSV files and messages write them: the shortest decimal that reads back to
//! the same `f64` (zmij, the Schubfach/Ryu family), an exponent for small and large magnitudes
//! (`3.6739403974420595e-17`, not 33 digits), no `.0` on integers and no negative zero.
//!
//! [`Row`] builds one CSV row of numbers in a fixed buffer, the hot path of a long run's
//! output (no allocation, no call into `memcpy` per number).

/// The longest number text: sign, 17 digits, point, `e-308`.
const MAX_NUMBER: usize = 24;

/// Room a number needs in a buffer: its text and the 32-byte chunk moves of [`copy_short`].
const ROOM: usize = 32;

/// Writes the bytes of `v` (see the module doc) at the start of `buf` (at least [`ROOM`]
/// bytes long); returns their length.
#[inline]
fn format(v: f64, buf: &mut [u8]) -> usize {
    if v == 0.0 {
        buf[0] = b'0';
        return 1;
    }
    if !v.is_finite() {
        let s: &[u8] = if v.is_nan() {
            b"NaN"
        } else if v > 0.0 {
            b"inf"
        } else {
            b"-inf"
        };
        buf[..s.len()].copy_from_slice(s);
        return s.len();
    }
    let mut z = zmij::Buffer::new();
    let s = z.format_finite(v).as_bytes();
    let mut n = s.len();
    copy_short(&mut buf[..], s);
    if n > 2 && buf[n - 2] == b'.' && buf[n - 1] == b'0' {
        n -= 2;
    } else if v.abs() >= 1e15 {
        // `1.5e+21` -> `1.5e21` (large magnitudes are the only ones with a `+`)
        if let Some(p) = buf[..n].iter().position(|&b| b == b'+') {
            buf.copy_within(p + 1..n, p);
            n -= 1;
        }
    }
    n
}

/// Copies `s` (at most 32 bytes) to the start of `dst` (at least 32 bytes long) with fixed-size
/// moves: two overlapping chunks instead of a call into `memcpy` for a few bytes.
#[inline(always)]
fn copy_short(dst: &mut [u8], s: &[u8]) {
    let n = s.len();
    debug_assert!(n <= 32 && dst.len() >= n);
    if n >= 16 {
        dst[..16].copy_from_slice(&s[..16]);
        dst[n - 16..n].copy_from_slice(&s[n - 16..]);
    } else if n >= 8 {
        dst[..8].copy_from_slice(&s[..8]);
        dst[n - 8..n].copy_from_slice(&s[n - 8..]);
    } else if n >= 4 {
        dst[..4].copy_from_slice(&s[..4]);
        dst[n - 4..n].copy_from_slice(&s[n - 4..]);
    } else if n > 0 {
        // 1 to 3 bytes: first, middle (when 3) and last
        dst[0] = s[0];
        dst[n / 2] = s[n / 2];
        dst[n - 1] = s[n - 1];
    }
}

/// One CSV row of numbers, built in place: [`Row::push`] each value, then write
/// [`Row::line`] (ends in a newline) and [`Row::clear`].
pub struct Row {
    buf: Vec<u8>,
    len: usize,
}

impl Row {
    /// A row for up to `columns` numbers.
    pub fn new(columns: usize) -> Self {
        Self {
            // a number and a separator each, and room for the last one's chunk moves
            buf: vec![0; columns * (MAX_NUMBER + 1) + ROOM + 1],
            len: 0,
        }
    }

    /// Empties the row.
    #[inline]
    pub fn clear(&mut self) {
        self.len = 0;
    }

    /// Appends `v` (after a comma unless it is the first value).
    #[inline]
    pub fn push(&mut self, v: f64) {
        if self.buf.len() < self.len + ROOM + 2 {
            self.buf.resize(2 * self.buf.len() + ROOM + 2, 0);
        }
        if self.len > 0 {
            self.buf[self.len] = b',';
            self.len += 1;
        }
        self.len += format(v, &mut self.buf[self.len..]);
    }

    /// The row with its newline.
    #[inline]
    pub fn line(&mut self) -> &[u8] {
        self.buf[self.len] = b'\n';
        &self.buf[..=self.len]
    }
}

#[cfg(test)]
mod tests {
    use super::Row;

    /// One number as a row writes it.
    fn num(v: f64) -> String {
        let mut r = Row::new(1);
        r.push(v);
        std::str::from_utf8(r.line())
            .unwrap()
            .trim_end()
            .to_string()
    }

    #[test]
    fn numbers_are_short_exact_and_signless_at_zero() {
        assert_eq!(num(0.4), "0.4");
        assert_eq!(num(-0.0), "0");
        assert_eq!(num(5.0), "5");
        assert_eq!(num(-120.0), "-120");
        assert_eq!(num(3.6739403974420595e-17), "3.6739403974420595e-17");
        assert_eq!(num(1.5e21), "1.5e21");
        assert_eq!(num(-1e16), "-1e16");
        assert_eq!(num(f64::NAN), "NaN");
        assert_eq!(num(f64::NEG_INFINITY), "-inf");
        for v in [
            0.1 + 0.2,
            -1.234e-300,
            6.02e23,
            101325.0,
            1.0 / 3.0,
            f64::MIN_POSITIVE,
            5e-324,
            -f64::MAX,
        ] {
            assert_eq!(num(v).parse::<f64>().unwrap(), v, "{v}");
        }
    }

    #[test]
    fn a_row_is_its_numbers_joined_by_commas() {
        let values = [
            0.0,
            -0.001,
            1.0 / 3.0,
            123456.0,
            -2.5e-310,
            7.0,
            1e300,
            -0.0,
        ];
        let mut r = Row::new(2); // grows beyond the columns it was made for
        for _ in 0..2 {
            r.clear();
            for v in values {
                r.push(v);
            }
            let text = std::str::from_utf8(r.line()).unwrap().to_string();
            assert_eq!(
                text,
                "0,-0.001,0.3333333333333333,123456,-2.5e-310,7,1e300,0\n"
            );
        }
        // every length of number text, each read back exactly
        let mut x = 1.0f64;
        for k in 0..400 {
            x = x * 1.7 + (k as f64).sin() * 1e-3;
            for v in [x, -x, 1.0 / x, -1.0 / x] {
                r.clear();
                r.push(v);
                let s = std::str::from_utf8(r.line())
                    .unwrap()
                    .trim_end()
                    .to_string();
                assert_eq!(s.parse::<f64>().unwrap(), v, "{s}");
            }
        }
    }
}
