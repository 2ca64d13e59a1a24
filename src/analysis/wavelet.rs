//! Continuous wavelet transform by the integrate-then-differentiate algorithm shared by
//! PyWavelets' `cwt` and MATLAB's legacy `cwt`, with FFT-based convolution.
//!
//! For each scale s the integrated wavelet Ψ(t) = ∫ψ (sampled on the wavelet's own grid x with step
//! Δ) is resampled at t_k = k/s (indices ⌊k/(sΔ)⌋, k = 0 … ⌈s·(x_last − x_first) + 1⌉ − 1), reversed,
//! convolved with the signal, differentiated (first difference) and scaled by −√s; the central N
//! samples are kept. Wavelets:
//! - `sym12`: ψ from the sym12 filters by the cascade algorithm (PyWavelets' `Wavelet.wavefun`:
//!   one detail up-sampling step with `rec_hi` and level−1 approximation steps with `rec_lo`,
//!   starting from √2^level), on x = 0 … 23.
//! - `morl`: ψ(x) = cos(5x)·exp(−x²/2) on 2^precision points of [−8, 8].
//!
//! Pseudo-frequency of scale s: f = f_c · fs / s with the centre frequency f_c found as PyWavelets'
//! `central_frequency` finds it (the peak of |FFT(ψ)|).

use super::{AnalysisError, AnalysisResult};
use rustfft::num_complex::Complex64;

/// Decomposition low-pass filter of sym12 (Daubechies' least-asymmetric wavelet, 24 taps), as
/// PyWavelets tabulates it.
pub const SYM12_DEC_LO: [f64; 24] = [
    0.00011196719424656033,
    -1.1353928041541452e-05,
    -0.0013497557555715387,
    0.00018021409008538188,
    0.007414965517654251,
    -0.0014089092443297553,
    -0.024220722675013445,
    0.0075537806116804775,
    0.04917931829966084,
    -0.03584883073695439,
    -0.022162306170337816,
    0.39888597239022,
    0.7634790977836572,
    0.46274103121927235,
    -0.07833262231634322,
    -0.17037069723886492,
    0.01530174062247884,
    0.05780417944550566,
    -0.0026043910313322326,
    -0.014589836449234145,
    0.00030764779631059454,
    0.002350297614183465,
    -1.8158078862617515e-05,
    -0.0001790665869750869,
];

/// The four filters of an orthogonal wavelet from its decomposition low-pass.
#[derive(Debug, Clone, PartialEq)]
pub struct FilterBank {
    /// Decomposition low-pass (PyWavelets' `dec_lo`).
    pub dec_lo: Vec<f64>,
    /// Decomposition high-pass.
    pub dec_hi: Vec<f64>,
    /// Reconstruction low-pass: what the cascade algorithm iterates.
    pub rec_lo: Vec<f64>,
    /// Reconstruction high-pass.
    pub rec_hi: Vec<f64>,
}

impl FilterBank {
    /// `rec_lo` = reversed `dec_lo`; `rec_hi[i] = (−1)^i dec_lo[i]`; `dec_hi[i] = (−1)^(i+1) rec_lo[i]`.
    pub fn orthogonal(dec_lo: &[f64]) -> FilterBank {
        let rec_lo: Vec<f64> = dec_lo.iter().rev().copied().collect();
        let sign = |i: usize| if i.is_multiple_of(2) { 1.0 } else { -1.0 };
        let rec_hi = dec_lo
            .iter()
            .enumerate()
            .map(|(i, v)| sign(i) * v)
            .collect();
        let dec_hi = rec_lo
            .iter()
            .enumerate()
            .map(|(i, v)| -sign(i) * v)
            .collect();
        FilterBank {
            dec_lo: dec_lo.to_vec(),
            dec_hi,
            rec_lo,
            rec_hi,
        }
    }

    /// Daubechies' least-asymmetric wavelet with 12 vanishing moments (24 taps), as
    /// PyWavelets has it.
    pub fn sym12() -> FilterBank {
        FilterBank::orthogonal(&SYM12_DEC_LO)
    }
}

/// Mother wavelets for [`cwt`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wavelet {
    /// `sym12`, the chapter's: its ψ from the cascade algorithm.
    Sym12,
    /// `morl`, the real Morlet cos(5x)·exp(−x²/2).
    Morl,
}

impl Wavelet {
    /// The wavelet a `--wavelet` name means (`sym12`, `morl`).
    pub fn parse(s: &str) -> AnalysisResult<Wavelet> {
        match s {
            "sym12" => Ok(Wavelet::Sym12),
            "morl" => Ok(Wavelet::Morl),
            _ => Err(AnalysisError::Unknown {
                what: "wavelet",
                given: s.to_string(),
                known: "sym12, morl",
            }),
        }
    }

    /// Its name, as [`Wavelet::parse`] takes it.
    pub fn name(self) -> &'static str {
        match self {
            Wavelet::Sym12 => "sym12",
            Wavelet::Morl => "morl",
        }
    }
}

/// Full up-sampling convolution: `out[i] = Σ_k c[k]·f[i − 2k]`, length 2·len(c) + len(f) − 2.
fn upsampling_convolution_full(c: &[f64], f: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; 2 * c.len() + f.len() - 2];
    for (k, ck) in c.iter().enumerate() {
        for (j, fj) in f.iter().enumerate() {
            out[2 * k + j] += ck * fj;
        }
    }
    out
}

/// Scaling function φ, wavelet ψ and their grid x of an orthogonal wavelet by the cascade
/// algorithm at `level` (PyWavelets' `Wavelet.wavefun(level)`).
pub fn wavefun(bank: &FilterBank, level: u32) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let f = bank.rec_lo.len();
    let p = 2f64.powi(level as i32);
    let n = 2f64.sqrt().powi(level as i32);
    let cascade = |first: &[f64]| {
        let mut c = vec![n];
        for i in 0..level {
            c = upsampling_convolution_full(&c, if i == 0 { first } else { &bank.rec_lo });
        }
        c
    };
    // keep_length: 1, then 2·k + (F − 2) per level; the output has one leading zero and is
    // padded with zeros to (F − 1)·2^level + 1 points.
    let mut keep = 1usize;
    for _ in 0..level {
        keep = 2 * keep + f - 2;
    }
    let mut out_len = (f - 1) * (1usize << level) + 1;
    if out_len < keep + 2 {
        out_len = keep + 2;
    }
    let right = out_len - keep - 1;
    let frame = |c: Vec<f64>| {
        let start = if keep < c.len() {
            (c.len() - keep) / 2
        } else {
            0
        };
        let kept = &c[start..(start + keep).min(c.len())];
        let mut v = Vec::with_capacity(out_len);
        v.push(0.0);
        v.extend_from_slice(kept);
        v.extend(std::iter::repeat_n(0.0, right));
        v
    };
    let phi = frame(cascade(&bank.rec_lo));
    let psi = frame(cascade(&bank.rec_hi));
    let x = linspace(0.0, (out_len - 1) as f64 / p, out_len);
    (phi, psi, x)
}

/// NumPy's `linspace(start, stop, num)` to the last bit: `x[i] = i·step + start`, `x[last] = stop`.
pub fn linspace(start: f64, stop: f64, num: usize) -> Vec<f64> {
    if num == 1 {
        return vec![start];
    }
    let step = (stop - start) / (num - 1) as f64;
    let mut x: Vec<f64> = (0..num).map(|i| i as f64 * step + start).collect();
    x[num - 1] = stop;
    x
}

/// The wavelet function ψ and its grid at `precision` (2^precision points for morl, the cascade
/// at level `precision` for sym12).
pub fn wavelet_function(wavelet: Wavelet, precision: u32) -> (Vec<f64>, Vec<f64>) {
    match wavelet {
        Wavelet::Sym12 => {
            let (_, psi, x) = wavefun(&FilterBank::sym12(), precision);
            (psi, x)
        }
        Wavelet::Morl => {
            let x = linspace(-8.0, 8.0, 1usize << precision);
            let psi = x
                .iter()
                .map(|&t| (5.0 * t).cos() * (-(t * t) / 2.0).exp())
                .collect();
            (psi, x)
        }
    }
}

/// Ψ = cumsum(ψ)·Δ on the wavelet's grid (PyWavelets' `integrate_wavelet`).
#[derive(Debug, Clone)]
pub struct IntegratedWavelet {
    /// Ψ at each grid point.
    pub int_psi: Vec<f64>,
    /// The grid (the wavelet's support, evenly spaced).
    pub x: Vec<f64>,
}

/// Ψ of `wavelet` at `precision` (see [`wavelet_function`]), as the CWT convolves it.
pub fn integrate_wavelet(wavelet: Wavelet, precision: u32) -> IntegratedWavelet {
    let (psi, x) = wavelet_function(wavelet, precision);
    integrate(&psi, x)
}

fn integrate(psi: &[f64], x: Vec<f64>) -> IntegratedWavelet {
    let step = x[1] - x[0];
    let mut acc = 0.0;
    let int_psi = psi
        .iter()
        .map(|v| {
            acc += v;
            acc * step
        })
        .collect();
    IntegratedWavelet { int_psi, x }
}

/// Centre frequency (cycles per unit of the wavelet's grid), as PyWavelets' `central_frequency`.
pub fn central_frequency(wavelet: Wavelet, precision: u32) -> f64 {
    let (psi, x) = wavelet_function(wavelet, precision);
    central_frequency_of(&psi, &x)
}

/// [`central_frequency`] of a sampled wavelet ψ on grid x.
fn central_frequency_of(psi: &[f64], x: &[f64]) -> f64 {
    let domain = x[x.len() - 1] - x[0];
    let mut buf: Vec<Complex64> = psi.iter().map(|&v| Complex64::new(v, 0.0)).collect();
    super::complex_fft(buf.len(), false).process(&mut buf);
    let mut best = 1;
    for k in 1..buf.len() {
        if buf[k].norm() > buf[best].norm() {
            best = k;
        }
    }
    // numpy: index = argmax(|fft(psi)[1:]|) + 2, folded above half the length.
    let mut index = best + 1;
    if index as f64 > psi.len() as f64 / 2.0 {
        index = psi.len() - index + 2;
    }
    1.0 / (domain / (index - 1) as f64)
}

/// Options of [`cwt`].
#[derive(Debug, Clone, Copy)]
pub struct CwtOptions {
    /// Resolution of the wavelet function (PyWavelets' `precision`; its default, 12).
    pub precision: u32,
}

impl Default for CwtOptions {
    fn default() -> Self {
        CwtOptions { precision: 12 }
    }
}

/// CWT coefficients, one row per scale.
#[derive(Debug, Clone)]
pub struct Cwt {
    /// The mother wavelet.
    pub wavelet: Wavelet,
    /// The scales, in samples, one per row.
    pub scales: Vec<f64>,
    /// Each scale's pseudo-frequency, centre frequency / scale · fs (Hz; PyWavelets'
    /// `scale2frequency`).
    pub frequencies_hz: Vec<f64>,
    /// One row per scale, one coefficient per sample of the signal.
    pub coefficients: Vec<Vec<f64>>,
}

/// Samples of the wavelet stretched to `scale` (saturating for absurd scales).
fn kernel_length(w: &IntegratedWavelet, scale: f64) -> usize {
    let x = &w.x;
    let stop = scale * (x[x.len() - 1] - x[0]) + 1.0;
    stop.ceil().max(0.0) as usize
}

/// The sampled, reversed integrated wavelet at `scale` (PyWavelets' `int_psi[j][::-1]`).
fn scaled_kernel(w: &IntegratedWavelet, scale: f64) -> Vec<f64> {
    let x = &w.x;
    let step = x[1] - x[0];
    let count = kernel_length(w, scale);
    let mut k: Vec<f64> = (0..count)
        .map(|i| (i as f64 / (scale * step)) as usize)
        .filter(|&j| j < w.int_psi.len())
        .map(|j| w.int_psi[j])
        .collect();
    k.reverse();
    k
}

/// Smallest 2^a·3^b·5^c ≥ n.
pub fn next_fast_len(n: usize) -> usize {
    let mut best = usize::MAX;
    let mut p5 = 1usize;
    while p5 < 2 * n.max(1) {
        let mut p35 = p5;
        while p35 < 2 * n.max(1) {
            let mut v = p35;
            while v < n {
                v *= 2;
            }
            best = best.min(v);
            p35 *= 3;
        }
        p5 *= 5;
    }
    best
}

/// Continuous wavelet transform of `x` (rate `fs`) at `scales` (in samples).
pub fn cwt(
    x: &[f64],
    fs: f64,
    wavelet: Wavelet,
    scales: &[f64],
    opts: &CwtOptions,
) -> AnalysisResult<Cwt> {
    let n = x.len();
    if n < 2 {
        return Err(AnalysisError::too_few("a CWT", n, 2));
    }
    if scales.is_empty() {
        return Err(AnalysisError::invalid(
            "scales",
            "(none)",
            "at least one scale",
        ));
    }
    if let Some(s) = scales.iter().find(|s| !(s.is_finite() && **s > 0.0)) {
        return Err(AnalysisError::invalid("scale", s, "a positive number"));
    }
    super::limits::check_cwt_size(scales.len(), n)?;
    let (psi, grid) = wavelet_function(wavelet, opts.precision);
    let cf = central_frequency_of(&psi, &grid);
    let w = integrate(&psi, grid);
    // The longest kernel sets the transform length: refuse a scale too large before building it.
    let largest = scales.iter().copied().fold(0.0, f64::max);
    let kernel_len = kernel_length(&w, largest);
    super::limits::check_fft_len(
        &format!("scale {largest:?} (a wavelet of {kernel_len} samples)"),
        n.saturating_add(kernel_len),
    )?;
    let kernels: Vec<Vec<f64>> = scales.iter().map(|&s| scaled_kernel(&w, s)).collect();
    if let Some((s, _)) = scales.iter().zip(&kernels).find(|(_, k)| k.len() < 2) {
        return Err(AnalysisError::invalid(
            "scale",
            s,
            format!(
                "larger for {}: its wavelet has fewer than 2 samples",
                wavelet.name()
            ),
        ));
    }
    let kmax = kernels.iter().map(Vec::len).max().unwrap_or(0);
    // One transform length for all scales: the signal's FFT is computed once.
    let len = next_fast_len(n + kmax - 1);
    let fwd = super::real_forward(len);
    let inv = super::real_inverse(len);
    let mut scratch_f = fwd.make_scratch_vec();
    let mut scratch_i = inv.make_scratch_vec();
    let mut buf = fwd.make_input_vec();
    buf[..n].copy_from_slice(x);
    let mut data_spec = fwd.make_output_vec();
    fwd.process_with_scratch(&mut buf, &mut data_spec, &mut scratch_f)
        .expect("FFT sizes");
    let mut spec = fwd.make_output_vec();
    let mut coefficients = Vec::with_capacity(scales.len());
    for (&s, k) in scales.iter().zip(&kernels) {
        buf.iter_mut().for_each(|v| *v = 0.0);
        buf[..k.len()].copy_from_slice(k);
        fwd.process_with_scratch(&mut buf, &mut spec, &mut scratch_f)
            .expect("FFT sizes");
        for (a, b) in spec.iter_mut().zip(&data_spec) {
            *a *= b;
        }
        // The imaginary parts of DC and Nyquist are rounding noise of a real product.
        spec[0].im = 0.0;
        if len.is_multiple_of(2) {
            let last = spec.len() - 1;
            spec[last].im = 0.0;
        }
        inv.process_with_scratch(&mut spec, &mut buf, &mut scratch_i)
            .expect("FFT sizes");
        // conv has n + K − 1 samples; its first difference n + K − 2; keep the central n.
        let off = (k.len() - 2) / 2;
        let c = -s.sqrt() / len as f64;
        coefficients.push(
            (0..n)
                .map(|i| c * (buf[off + i + 1] - buf[off + i]))
                .collect(),
        );
    }
    Ok(Cwt {
        wavelet,
        scales: scales.to_vec(),
        frequencies_hz: scales.iter().map(|s| cf / s * fs).collect(),
        coefficients,
    })
}

/// The most scales [`linear_scales`] and [`log_scales`] make.
pub const MAX_SCALES: usize = 100_000;

/// Linear scales A, A+STEP, … up to B inclusive (within rounding).
pub fn linear_scales(a: f64, b: f64, step: f64) -> AnalysisResult<Vec<f64>> {
    if !(a > 0.0 && b >= a && step > 0.0 && a.is_finite() && b.is_finite()) {
        return Err(AnalysisError::invalid(
            "scales",
            format!("{a}:{b}:{step}"),
            "A:B:STEP with 0 < A <= B and STEP > 0",
        ));
    }
    let count = ((b - a) / step + 1e-9).floor() as usize + 1;
    if count > MAX_SCALES {
        return Err(AnalysisError::TooLarge {
            what: format!("scales {a}:{b}:{step}"),
            amount: format!("{count} scales"),
            limit: MAX_SCALES,
            advice: Some("use a larger STEP"),
        });
    }
    Ok((0..count).map(|i| a + i as f64 * step).collect())
}

/// N scales from A to B, geometrically spaced (both ends included).
pub fn log_scales(a: f64, b: f64, count: usize) -> AnalysisResult<Vec<f64>> {
    if !(a > 0.0 && b >= a && count >= 1 && b.is_finite()) || count > MAX_SCALES {
        return Err(AnalysisError::invalid(
            "log scales",
            format!("{a}:{b}:{count}"),
            format!("A:B:N with 0 < A <= B and 1 <= N <= {MAX_SCALES}"),
        ));
    }
    if count == 1 {
        return Ok(vec![a]);
    }
    let r = (b / a).ln() / (count - 1) as f64;
    Ok((0..count)
        .map(|i| {
            if i == count - 1 {
                b
            } else {
                a * (r * i as f64).exp()
            }
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::testdata::*;

    const FS: f64 = 20000.0;

    #[test]
    fn sym12_filters_match_pywavelets() {
        let p = shared_data().join("reference/sym12_filters.json");
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap();
        let bank = FilterBank::sym12();
        for (name, ours) in [
            ("dec_lo", &bank.dec_lo),
            ("dec_hi", &bank.dec_hi),
            ("rec_lo", &bank.rec_lo),
            ("rec_hi", &bank.rec_hi),
        ] {
            let theirs: Vec<f64> = v[name]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            // serde_json's default float parser may be 1 ulp off the text: compare to 1e-15.
            assert_eq!(ours.len(), theirs.len());
            for (a, b) in ours.iter().zip(&theirs) {
                assert!(rel(*a, *b) < 1e-15, "{name}: {a} vs {b}");
            }
        }
    }

    #[test]
    fn sym12_wavefun_has_pywavelets_grid_and_is_a_wavelet() {
        // 23·2^10 + 1 points on [0, 23] (reference int_psi_len); zero mean, unit energy (orthonormal).
        let (phi, psi, x) = wavefun(&FilterBank::sym12(), 10);
        assert_eq!(psi.len(), 23553);
        assert_eq!((x[0], x[x.len() - 1]), (0.0, 23.0));
        let dx = x[1] - x[0];
        let mean: f64 = psi.iter().sum::<f64>() * dx;
        let energy: f64 = psi.iter().map(|v| v * v).sum::<f64>() * dx;
        let phi_area: f64 = phi.iter().sum::<f64>() * dx;
        assert!(mean.abs() < 1e-6, "{mean}");
        assert!((energy - 1.0).abs() < 1e-3, "{energy}");
        assert!((phi_area - 1.0).abs() < 1e-6, "{phi_area}");
    }

    #[test]
    fn central_frequencies_match_pywavelets() {
        let r = reference_json();
        let cf = r["sym12"]["central_frequency_pywt"].as_f64().unwrap();
        assert!(rel(central_frequency(Wavelet::Sym12, 10), cf) < 1e-12);
        // pywt: morl at precision 10 and 12 both 0.8125.
        assert_eq!(central_frequency(Wavelet::Morl, 10), 0.8125);
        assert_eq!(central_frequency(Wavelet::Morl, 12), 0.8125);
    }

    fn floats(v: &serde_json::Value) -> Vec<f64> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    }

    /// Asserts the coefficients at the reference entry's sample points, for every scale, to
    /// `tol` × that scale's peak; returns each scale's JSON label and peak.
    fn check_points(
        c: &Cwt,
        entry: &serde_json::Value,
        key: &str,
        tol: f64,
        ctx: &str,
    ) -> Vec<(String, f64)> {
        let pts: Vec<usize> = floats(&entry["points_sample_index"])
            .iter()
            .map(|v| *v as usize)
            .collect();
        let coef = &entry[key];
        c.scales
            .iter()
            .enumerate()
            .map(|(i, s)| {
                let label = coef
                    .as_object()
                    .unwrap()
                    .keys()
                    .find(|k| k.parse::<f64>().unwrap() == *s)
                    .unwrap()
                    .clone();
                let want = floats(&coef[&label]);
                let row = &c.coefficients[i];
                let peak = row.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                for (j, &p) in pts.iter().enumerate() {
                    assert!(
                        (row[p] - want[j]).abs() < tol * peak,
                        "{ctx} s{s} n{p}: {} vs {}",
                        row[p],
                        want[j]
                    );
                }
                (label, peak)
            })
            .collect()
    }

    #[test]
    fn morlet_cwt_matches_pywavelets_to_1e10() {
        // pywt uses direct convolution, we use FFT convolution: rounding of the sums, ≈1e-15 of
        // the largest coefficient, is all that differs. Tolerance 1e-10 of each scale's peak.
        let r = reference_json();
        for name in ["clean", "noisy"] {
            let x = reference_signal(name);
            let e = &r[name]["cwt_morl"];
            let scales = floats(&e["scales"]);
            for (precision, key) in [(12, "coef_precision12"), (10, "coef_precision10")] {
                let c = cwt(&x, FS, Wavelet::Morl, &scales, &CwtOptions { precision }).unwrap();
                let peaks = check_points(&c, e, key, 1e-10, name);
                if precision == 12 {
                    for (label, peak) in peaks {
                        let mx = e["max_abs_per_scale_p12"][&label].as_f64().unwrap();
                        assert!(rel(peak, mx) < 1e-10, "{name} s{label}");
                    }
                }
                for (a, b) in c.frequencies_hz.iter().zip(&floats(&e["freqs_hz"])) {
                    assert!(rel(*a, *b) < 1e-12);
                }
            }
        }
    }

    #[test]
    fn sym12_cwt_matches_the_pywavelets_style_algorithm_to_1e8() {
        // The reference used pywt's cascade wavefun (level 10) and direct convolution; our
        // wavefun and FFT convolution differ only by rounding. 1e-8 of each scale's peak.
        let r = reference_json();
        for name in ["clean", "noisy"] {
            let x = reference_signal(name);
            let e = &r[name]["cwt_sym12_legacy_style"];
            let scales = floats(&e["scales"]);
            let c = cwt(
                &x,
                FS,
                Wavelet::Sym12,
                &scales,
                &CwtOptions { precision: 10 },
            )
            .unwrap();
            check_points(&c, e, "coef", 1e-8, name);
            for (a, b) in c.frequencies_hz.iter().zip(&floats(&e["pseudo_freq_hz"])) {
                assert!(rel(*a, *b) < 1e-12);
            }
        }
    }

    #[test]
    fn scale_ranges_include_their_ends() {
        assert_eq!(
            linear_scales(1.0, 3.0, 0.5).unwrap(),
            vec![1.0, 1.5, 2.0, 2.5, 3.0]
        );
        let l = log_scales(2.0, 256.0, 8).unwrap();
        assert_eq!(l.len(), 8);
        assert_eq!(l[7], 256.0);
        assert!((l[1] - 4.0).abs() < 1e-12);
    }

    #[test]
    fn scales_out_of_order_are_refused_naming_the_option_and_its_value() {
        let e = linear_scales(3.0, 1.0, 1.0).unwrap_err();
        let AnalysisError::Invalid { name, value, .. } = &e else {
            panic!("{e:?}")
        };
        assert_eq!((name.as_str(), value.as_str()), ("scales", "3:1:1"));
    }

    #[test]
    fn more_scales_than_the_limit_are_refused_with_the_count() {
        assert_eq!(linear_scales(1.0, 1e5, 1.0).unwrap().len(), MAX_SCALES);
        let e = linear_scales(1.0, 1e5 + 1.0, 1.0).unwrap_err();
        let AnalysisError::TooLarge { amount, limit, .. } = &e else {
            panic!("{e:?}")
        };
        assert_eq!((amount.as_str(), *limit), ("100001 scales", MAX_SCALES));
    }

    #[test]
    fn fast_lengths_are_5_smooth() {
        assert_eq!(next_fast_len(1001), 1024);
        assert_eq!(next_fast_len(1025), 1080);
        assert_eq!(next_fast_len(57000), 57600);
    }
}
