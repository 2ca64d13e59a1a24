//! CSV rows of numbers as text, for `bearing simulate`'s 51 200 rows per simulated second:
//! the shortest round-trip text of each value, as every CSV of the CLI writes it (ryu's
//! spelling), but formatted by `zmij` (or, for the time column of a decimal sample rate, from
//! the sample's index) and written in chunks of many rows. Formatting was a fifth of a whole
//! `bearing simulate` run (BENCHMARKS.md, issue 29).

use std::io::Write;

/// Rows being built: values and separators appended to one buffer, which goes to the writer
/// in whole chunks of [`CHUNK_BYTES`] ([`CsvRow::end_row`]), so that neither a per-row copy
/// nor a large buffer that the kernel would have to fault in page by page is needed.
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

/// The unit [`CsvRow::end_row`] writes the text in: small enough to stay in the cache, large
/// enough that the write calls cost nothing (a 1 MB buffer had the kernel fault in 256 fresh
/// pages per run). Whole chunks keep every write at a multiple of 64 KiB in the file, where the
/// page cache takes it in large folios: writing 1.65 MB so took 2.5 ms of CPU, in chunks of
/// 64 KiB + 37 bytes 2.9 ms (BENCHMARKS.md, issue 29).
pub const CHUNK_BYTES: usize = 1 << 16;

impl CsvRow {
    /// An empty text.
    pub fn new() -> CsvRow {
        CsvRow {
            text: Vec::with_capacity(CHUNK_BYTES + 4096),
            digits: zmij::Buffer::new(),
        }
    }

    /// Forgets the text not yet written.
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

    /// Appends the time of sample `k`, `t` = k / rate, with the bytes [`CsvRow::push_f64`]
    /// writes for it: from `k` where `clock` can (see [`SampleClock`]), else from `t`.
    #[inline]
    pub fn push_time(&mut self, clock: &mut SampleClock, k: u64, t: f64) {
        match clock.decimal(k, t) {
            Some(bcd) => self.push_fixed(bcd, clock.places),
            None => self.push_f64(t),
        }
    }

    /// Appends the decimal whose 16 digits are the nibbles of `bcd` (units in the lowest)
    /// over 10^places (< 16), in ryu's layout for a value of at least 1e-5 (or 0): the
    /// integer part, a point, the fraction without its trailing zeros (at least one digit).
    /// Each part is stored as 16 fixed bytes and cut to its length (no copy of a run-time
    /// length).
    #[inline]
    fn push_fixed(&mut self, bcd: u64, places: u32) {
        // byte i of `ascii` is the digit of 10^i
        let ascii = spread_nibbles(bcd) | ZEROS;
        let fraction = bcd & ((1 << (4 * places)) - 1);
        let int_len = if bcd >> (4 * places) == 0 {
            1
        } else {
            16 - places - bcd.leading_zeros() / 4
        };
        let frac_len = if fraction == 0 {
            1
        } else {
            places - fraction.trailing_zeros() / 4
        };
        // each part's digits left-aligned: first in big-endian order
        let int_text = (ascii >> (8 * places)) << (8 * (16 - int_len));
        let frac_text = if places == 0 {
            ZEROS
        } else {
            ascii << (8 * (16 - places))
        };
        let start = self.text.len();
        let int_end = start + int_len as usize;
        self.text.extend_from_slice(&int_text.to_be_bytes());
        self.text.truncate(int_end);
        self.text.push(b'.');
        self.text.extend_from_slice(&frac_text.to_be_bytes());
        self.text.truncate(int_end + 1 + frac_len as usize);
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

    /// Ends a row: once the text holds [`CHUNK_BYTES`], writes out its whole chunks and keeps
    /// the rest (part of a row) for the next.
    #[inline]
    pub fn end_row(&mut self, w: &mut impl Write) -> std::io::Result<()> {
        self.text.push(b'\n');
        if self.text.len() >= CHUNK_BYTES {
            let whole = self.text.len() / CHUNK_BYTES * CHUNK_BYTES;
            w.write_all(&self.text[..whole])?;
            self.text.drain(..whole);
        }
        Ok(())
    }

    /// Writes out the text and forgets it.
    pub fn write_to(&mut self, w: &mut impl Write) -> std::io::Result<()> {
        w.write_all(&self.text)?;
        self.text.clear();
        Ok(())
    }
}

/// Sixteen ASCII zeros.
const ZEROS: u128 = 0x3030_3030_3030_3030_3030_3030_3030_3030;

/// The 16 nibbles of `x` as the 16 bytes of the result, in the same order.
#[inline]
fn spread_nibbles(x: u64) -> u128 {
    // byte j of a u64 to byte 2j of a u128
    let spread_bytes = |x: u64| {
        let mut y = u128::from(x);
        y = (y | y << 32) & 0x0000_0000_FFFF_FFFF_0000_0000_FFFF_FFFF;
        y = (y | y << 16) & 0x0000_FFFF_0000_FFFF_0000_FFFF_0000_FFFF;
        (y | y << 8) & 0x00FF_00FF_00FF_00FF_00FF_00FF_00FF_00FF
    };
    const LOW: u64 = 0x0F0F_0F0F_0F0F_0F0F;
    spread_bytes(x & LOW) | spread_bytes((x >> 4) & LOW) << 8
}

/// The sum of two packed decimals (one digit a nibble) whose sum has at most 16 digits: the
/// binary sum with 6 added to every nibble that carried (Jones, "BCD arithmetic, a
/// tutorial").
#[inline]
fn bcd_add(a: u64, b: u64) -> u64 {
    let t1 = a.wrapping_add(0x0666_6666_6666_6666);
    let t2 = t1.wrapping_add(b);
    let carries = !(t2 ^ t1 ^ b) & 0x1111_1111_1111_1110;
    t2 - ((carries >> 2) | (carries >> 3))
}

/// `d` < 10^16 as a packed decimal.
fn to_bcd(mut d: u64) -> u64 {
    let mut bcd = 0;
    let mut shift = 0;
    while d > 0 {
        bcd |= (d % 10) << shift;
        d /= 10;
        shift += 4;
    }
    bcd
}

/// The sample times k / rate of a rate that is a whole number of the form 2^a·5^b Hz (51.2,
/// 100, 25.6 kHz, 1 MHz, ...), as exact decimals: k / rate = k·c / 10^m with m = max(a, b) and
/// c = 10^m / rate. Where d = k·c < 10^15, the double nearest to k / rate is the double
/// nearest to that decimal of at most 15 significant digits, and every other decimal of at
/// most 15 digits rounds to another double (DBL_DIG = 15), so that decimal without its
/// trailing zeros is the shortest text that reads back as the time: what ryu and zmij write
/// (in their fixed layout from 1e-5 up to 1e16). Other rates (48 kHz) have no such decimal.
/// The decimal of the next sample is the last one's plus c, added digit-wise.
#[derive(Clone, Copy, Debug)]
pub struct SampleClock {
    rate_hz: f64,
    /// c = 10^places / rate, or 0 where the rate is not of the form
    step: u64,
    step_bcd: u64,
    places: u32,
    /// The last sample written from its decimal, and that decimal (packed)
    last: Option<(u64, u64)>,
}

/// d below this has at most 15 significant digits.
const DECIMAL_BELOW: u64 = 1_000_000_000_000_000;

impl SampleClock {
    /// The clock of a sample rate (Hz).
    pub fn new(rate_hz: f64) -> SampleClock {
        let mut clock = SampleClock {
            rate_hz,
            step: 0,
            step_bcd: 0,
            places: 0,
            last: None,
        };
        if !((1.0..1e15).contains(&rate_hz) && rate_hz.fract() == 0.0) {
            return clock;
        }
        let mut rest = rate_hz as u64;
        let (mut twos, mut fives) = (0u32, 0u32);
        while rest.is_multiple_of(2) {
            rest /= 2;
            twos += 1;
        }
        while rest.is_multiple_of(5) {
            rest /= 5;
            fives += 1;
        }
        let places = twos.max(fives);
        if rest != 1 || places > 14 {
            return clock;
        }
        clock.step = 2u64.pow(places - twos) * 5u64.pow(places - fives);
        clock.step_bcd = to_bcd(clock.step);
        clock.places = places;
        clock
    }

    /// The packed decimal d with k / rate = d / 10^places, where that decimal is the shortest
    /// text of `t` in the fixed layout: `t` is k / rate (checked), at least 1e-5 or zero, and
    /// d < 10^15.
    #[inline]
    fn decimal(&mut self, k: u64, t: f64) -> Option<u64> {
        if self.step == 0 || !(t == 0.0 || t >= 1e-5) || k as f64 / self.rate_hz != t {
            return None;
        }
        let d = k.checked_mul(self.step).filter(|&d| d < DECIMAL_BELOW)?;
        let bcd = match self.last {
            Some((last, bcd)) if last.wrapping_add(1) == k => bcd_add(bcd, self.step_bcd),
            _ => to_bcd(d),
        };
        self.last = Some((k, bcd));
        Some(bcd)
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
        let mut out = Vec::new();
        row.end_row(&mut out).unwrap();
        assert!(
            out.is_empty(),
            "a short text is held until the chunk is full"
        );
        row.push_f64(1.0);
        row.write_to(&mut out).unwrap();
        assert_eq!(out, b"0.5,-3,2e20\n1.0");
        row.write_to(&mut out).unwrap();
        assert_eq!(out, b"0.5,-3,2e20\n1.0", "what is written is forgotten");
    }

    #[test]
    fn the_text_goes_out_in_whole_chunks_and_all_of_it_at_the_end() {
        let mut row = CsvRow::new();
        let mut out = Vec::new();
        let mut rows = 0;
        let mut sizes = Vec::new();
        while sizes.len() < 3 {
            // 7 bytes a row: the chunks end inside rows
            row.push(b"0.25,1");
            row.end_row(&mut out).unwrap();
            rows += 1;
            if sizes.last() != Some(&out.len()) && !out.is_empty() {
                sizes.push(out.len());
            }
        }
        assert_eq!(sizes, [CHUNK_BYTES, 2 * CHUNK_BYTES, 3 * CHUNK_BYTES]);
        row.write_to(&mut out).unwrap();
        assert_eq!(out, b"0.25,1\n".repeat(rows));
        // a row longer than a chunk leaves less than a chunk behind
        let mut out = Vec::new();
        row.push(&[b'7'; 3 * CHUNK_BYTES + 5]);
        row.end_row(&mut out).unwrap();
        assert_eq!(out.len(), 3 * CHUNK_BYTES);
        assert_eq!(row.text.len(), 6);
    }

    fn time_text(clock: &mut SampleClock, k: u64, t: f64) -> String {
        let mut row = CsvRow::new();
        row.push_time(clock, k, t);
        String::from_utf8(row.text).unwrap()
    }

    /// The sample times of every rate `bearing simulate` is run at in the tests and docs, and
    /// of 2^a·5^b rates up to the largest decimal exponent the clock takes, across the index
    /// range where the decimal has 15 digits or more (where the clock hands over to zmij).
    #[test]
    fn a_sample_time_is_written_with_the_bytes_of_its_value() {
        let mut rates = vec![
            51200.0,
            48000.0,
            44100.0,
            100e3,
            1e6,
            1e3,
            25600.0,
            12800.0,
            20e3,
            1.0,
            2.0,
            5.0,
            10.0,
            3.0,
            0.5,
            12.5,
            1e14,
            2.0f64.powi(40),
            5.0f64.powi(14),
            2.0f64.powi(47),
        ];
        for a in 0..16 {
            for b in 0..16 {
                rates.push(2.0f64.powi(a) * 5.0f64.powi(b));
            }
        }
        for rate in rates {
            let mut clock = SampleClock::new(rate);
            let mut ks: Vec<u64> = (0..3000).collect();
            // where k·c crosses 10^15, and far beyond
            if let Some(edge) = DECIMAL_BELOW.checked_div(clock.step) {
                ks.extend(edge.saturating_sub(1500)..edge + 1500);
            }
            ks.extend((0..2000).map(|i| i * 5_000_003 + 7));
            ks.extend([
                51_200_000,
                512_000_000,
                1 << 33,
                10_000_000_000,
                10_000_000_001,
            ]);
            for k in ks {
                let t = k as f64 / rate;
                assert_eq!(
                    time_text(&mut clock, k, t),
                    row_text(t),
                    "k = {k} at {rate} Hz"
                );
            }
        }
    }

    #[test]
    fn a_time_that_is_not_the_sample_s_is_written_from_its_value() {
        let mut clock = SampleClock::new(51200.0);
        assert_eq!(time_text(&mut clock, 7, 0.1), "0.1");
        assert_eq!(time_text(&mut clock, 7, f64::NAN), "NaN");
    }

    #[test]
    fn only_a_whole_rate_of_twos_and_fives_has_decimal_times() {
        assert_eq!(SampleClock::new(51200.0).step, 1_953_125);
        assert_eq!(SampleClock::new(51200.0).places, 11);
        assert_eq!(SampleClock::new(1e6).step, 1);
        let mut clock = SampleClock::new(51200.0);
        assert_eq!(
            clock.decimal(3, 3.0 / 51200.0),
            Some(to_bcd(3 * 1_953_125)),
            "0.00005859375 from its index"
        );
        for rate in [
            48000.0,
            44100.0,
            0.5,
            12.5,
            3.0,
            f64::NAN,
            f64::INFINITY,
            -51200.0,
        ] {
            assert_eq!(SampleClock::new(rate).step, 0, "{rate}");
        }
    }
}
