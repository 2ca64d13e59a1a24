//! One CSV row of numbers as text, for `bearing simulate`'s 51 200 rows per simulated second:
//! the shortest round-trip text of each value, as every CSV of the CLI writes it (ryu's
//! spelling), but formatted by `zmij` and written with one call per row. Formatting was a
//! fifth of a whole `bearing simulate` run (BENCHMARKS.md, issue 29).

use std::io::Write;

/// A row being built: values and separators appended, then written at once.
pub struct CsvRow {
    text: Vec<u8>,
    digits: zmij::Buffer,
}

impl Default for CsvRow {
    fn default() -> CsvRow {
        CsvRow::new()
    }
}

/// The smallest magnitude whose shortest text may carry a positive exponent (zmij and ryu
/// write the digits in place below 1e16; a double just under 1e16 may round up to `1e16`).
const EXPONENT_FROM: f64 = 9e15;

impl CsvRow {
    /// An empty row.
    pub fn new() -> CsvRow {
        CsvRow {
            text: Vec::with_capacity(256),
            digits: zmij::Buffer::new(),
        }
    }

    /// Starts the next row.
    pub fn clear(&mut self) {
        self.text.clear();
    }

    /// Appends `x` at round-trip precision, with ryu's bytes: zmij's text, whose only
    /// difference is the `+` of a positive exponent (`1e+30` for ryu's `1e30`); `NaN`, `inf`
    /// and `-inf` as Rust spells them.
    #[inline]
    pub fn push_f64(&mut self, x: f64) {
        if !x.is_finite() {
            let _ = write!(self.text, "{x}");
            return;
        }
        let s = self.digits.format_finite(x).as_bytes();
        let plus = if x.abs() >= EXPONENT_FROM {
            s.iter().position(|&b| b == b'+')
        } else {
            None
        };
        match plus {
            Some(plus) => {
                self.text.extend_from_slice(&s[..plus]);
                self.text.extend_from_slice(&s[plus + 1..]);
            }
            None => self.text.extend_from_slice(s),
        }
    }

    /// Appends an integer (a count).
    pub fn push_i32(&mut self, x: i32) {
        let _ = write!(self.text, "{x}");
    }

    /// Appends raw bytes: a separator or the row's end.
    #[inline]
    pub fn push(&mut self, bytes: &[u8]) {
        self.text.extend_from_slice(bytes);
    }

    /// Writes the row.
    pub fn write_to(&self, w: &mut impl Write) -> std::io::Result<()> {
        w.write_all(&self.text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The text every earlier CSV held for `x`: ryu's, or Rust's for a non-finite value.
    fn ryu_text(x: f64) -> String {
        let mut buf = Vec::new();
        crate::atomic_file::write_f64(&mut buf, x, &mut ryu::Buffer::new()).unwrap();
        String::from_utf8(buf).unwrap()
    }

    fn row_text(x: f64) -> String {
        let mut row = CsvRow::new();
        row.push_f64(x);
        String::from_utf8(row.text).unwrap()
    }

    #[test]
    fn a_value_is_written_with_the_bytes_ryu_writes() {
        let mut special = vec![
            0.0,
            -0.0,
            1.0,
            0.1,
            1e-5,
            1e-4,
            1e15,
            9e15,
            9_999_999_999_999_998.0,
            1e16,
            1e30,
            -1e30,
            123_456_789_012_345_680.0,
            f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        // the time column's values (k / 51200 s, k / 48000 s) and a signal's
        special.extend((0..20_000).map(|k| k as f64 / 51200.0));
        special.extend((0..20_000).map(|k| k as f64 / 48000.0));
        special.extend((0..2_000).map(|k| (k as f64 * 0.37).sin() * 10f64.powi(k % 40 - 20)));
        // every exponent: random bit patterns (xorshift)
        let mut bits = 0x9E37_79B9_7F4A_7C15_u64;
        special.extend((0..200_000).map(|_| {
            bits ^= bits << 13;
            bits ^= bits >> 7;
            bits ^= bits << 17;
            f64::from_bits(bits)
        }));
        for x in special {
            assert_eq!(row_text(x), ryu_text(x), "{x:e}");
        }
    }

    #[test]
    fn a_row_is_its_values_and_separators_in_order() {
        let mut row = CsvRow::new();
        row.push_f64(0.5);
        row.push(b",");
        row.push_i32(-3);
        row.push(b",");
        row.push_f64(2e20);
        row.push(b"\n");
        let mut out = Vec::new();
        row.write_to(&mut out).unwrap();
        assert_eq!(out, b"0.5,-3,2e20\n");
        row.clear();
        row.push_f64(1.0);
        out.clear();
        row.write_to(&mut out).unwrap();
        assert_eq!(out, b"1.0");
    }
}
