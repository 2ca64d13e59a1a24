//! Signal processing for vibration analysis: plain Rust, no FMI, no knowledge of the model.
//!
//! - [`io`]: read a signal from CSV (with or without header, fmpy's result files as they are) or WAV.
//! - [`spectrum`]: windowed, amplitude-correct spectra (optionally Welch-averaged).
//! - [`envelope`]: analytic signal, band-pass envelope and its spectrum, cepstral pre-whitening.
//! - [`kurtogram`]: the fast kurtogram (Antoni 2007) that picks the demodulation band.
//! - [`wavelet`]: the continuous wavelet transform with `sym12` (cascade algorithm + the
//!   integrate-then-differentiate CWT of PyWavelets / MATLAB's legacy `cwt`) and `morl`.
//! - [`diagnose`]: fault frequencies, line search, verdict with evidence.
//! - [`indicators`]: RMS, peak, crest factor, kurtosis, band energies.
//! - [`limits`]: the input and work sizes the analysis accepts.
//! - [`plot`]: PNG/SVG figures with an embedded font (no system fonts needed).
//!
//! Every FFT goes through `rustfft`/`realfft`, with one planner per thread, so a plan (its
//! twiddle tables) is made once per length and thread. All frequencies are in Hz, times in seconds.

// Every public item is documented; keep it so (issue 15).

pub mod calibration;
pub mod diagnose;
pub mod envelope;
pub mod indicators;
pub mod io;
pub mod kurtogram;
pub mod limits;
pub mod npy;
pub mod plot;
pub mod recordings;
pub mod spectrum;
pub mod wavelet;

/// The relative half-width of a fault-frequency band: a fault line is looked for within
/// ±2 % of its kinematic frequency (times the harmonic number), the slip a rolling bearing shows
/// (measured lines sit 0.1–0.8 % off on the CWRU rig, up to 1.3 % on MFPT's). The one value for
/// every fault band: `diagnose`'s search ([`diagnose::DiagnoseOptions::slip_tolerance`], the CLI's
/// `--slip-tolerance` default), the fault bands drawn on spectrum and envelope plots, and the case
/// study's readings.
pub const FAULT_BAND_REL_TOL: f64 = 0.02;

/// A frequency band as every command prints it: `8533.3–17066.7 Hz` (one decimal, an en dash).
/// Options take a band as `LO:HI` in Hz; the printed form is accepted too, so that a band can
/// be pasted back.
pub fn band_text(lo_hz: f64, hi_hz: f64) -> String {
    format!("{lo_hz:.1}–{hi_hz:.1} Hz")
}

use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use rustfft::{Fft, FftPlanner};
use std::cell::RefCell;
use std::fmt;
use std::sync::Arc;

/// A failure of an analysis step. The variants carry what was wrong as fields (the parameter and
/// its value, the file and line, the sizes); [`Display`](fmt::Display) is the one place that words
/// them, as one line for the user.
#[derive(Debug)]
pub enum AnalysisError {
    /// A parameter or option value the step cannot use: `{name} {value} must be {valid}`.
    Invalid {
        /// The parameter as the user names it (`overlap`, `band`, `--fs`, `scales`).
        name: String,
        /// The value as given, with its unit where it has one.
        value: String,
        /// What a valid value is (`in [0, 1)`, `0 <= LO < HI <= fs/2 = 25600`).
        valid: String,
    },
    /// A name that is none of the known ones: `unknown {what} "{given}" ({known})`.
    Unknown {
        /// What kind of name (`window`, `wavelet`).
        what: &'static str,
        /// The name as given.
        given: String,
        /// The known names, comma-separated.
        known: &'static str,
    },
    /// Too few samples for a step.
    TooFewSamples {
        /// The step (`a kurtogram`, `the band-pass filter`).
        step: String,
        /// The samples given.
        samples: usize,
        /// The fewest the step takes.
        needed: usize,
    },
    /// A signal too short for the diagnosis to resolve the cage frequency's sidebands.
    TooShort {
        /// The signal's duration (s).
        duration_s: f64,
        /// The shortest the diagnosis takes: 8 cage periods (s).
        needed_s: f64,
    },
    /// More work than the analysis allows (see [`limits`]).
    TooLarge {
        /// What asks for it (`the spectrum (--nfft)`, `a CWT of 100 scales over 51200 samples`).
        what: String,
        /// What it needs (`an FFT of 2^28 points`, `5120000 coefficients`).
        amount: String,
        /// The most the analysis allows, in the unit of `amount`.
        limit: usize,
        /// What to do about it, when there is advice.
        advice: Option<&'static str>,
    },
    /// An input file (CSV, WAV, .npy, a recording's sidecar) that cannot be read as a signal.
    Input {
        /// The file as messages name it.
        file: String,
        /// The 1-based line at fault, for a text file where one line is.
        line: Option<usize>,
        /// What is wrong.
        why: String,
    },
    /// A file or folder that cannot be read.
    Read {
        /// Its path.
        path: std::path::PathBuf,
        /// The operating system's error.
        error: std::io::Error,
    },
    /// A plot that cannot be made or written.
    Plot {
        /// The plot file.
        path: std::path::PathBuf,
        /// Why.
        why: String,
    },
    /// An output file that cannot be opened, written or moved into place.
    Output(crate::atomic_file::OutputError),
    /// A bearing geometry the fault frequencies cannot be computed for.
    Geometry(crate::bearing::geometry::GeometryError),
    /// A step that failed for a reason of its own (no kurtogram band that fits, an FFT error),
    /// worded by it.
    Failed(String),
}

impl AnalysisError {
    /// An [`AnalysisError::Invalid`] value.
    pub fn invalid(
        name: impl Into<String>,
        value: impl fmt::Display,
        valid: impl Into<String>,
    ) -> AnalysisError {
        AnalysisError::Invalid {
            name: name.into(),
            value: value.to_string(),
            valid: valid.into(),
        }
    }

    /// An [`AnalysisError::Input`] error of `file` as a whole.
    pub fn input(file: &str, why: impl Into<String>) -> AnalysisError {
        AnalysisError::Input {
            file: file.to_string(),
            line: None,
            why: why.into(),
        }
    }

    /// An [`AnalysisError::Input`] error on line `line` of `file`.
    pub fn input_line(file: &str, line: usize, why: impl Into<String>) -> AnalysisError {
        AnalysisError::Input {
            file: file.to_string(),
            line: Some(line),
            why: why.into(),
        }
    }

    /// An [`AnalysisError::TooFewSamples`] error.
    pub fn too_few(step: impl Into<String>, samples: usize, needed: usize) -> AnalysisError {
        AnalysisError::TooFewSamples {
            step: step.into(),
            samples,
            needed,
        }
    }
}

impl fmt::Display for AnalysisError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AnalysisError::Invalid { name, value, valid } => {
                write!(f, "{name} {value} must be {valid}")
            }
            AnalysisError::Unknown { what, given, known } => {
                write!(f, "unknown {what} {given:?} ({known})")
            }
            AnalysisError::TooFewSamples {
                step,
                samples,
                needed,
            } => write!(
                f,
                "{samples} samples are too few for {step} (needs at least {needed})"
            ),
            AnalysisError::TooShort {
                duration_s,
                needed_s,
            } => write!(
                f,
                "{duration_s:.3} s of signal is too short: the diagnosis needs at least \
                 {needed_s:.3} s (8 cage periods)"
            ),
            AnalysisError::TooLarge {
                what,
                amount,
                limit,
                advice,
            } => {
                write!(
                    f,
                    "{what} needs {amount}, more than the {limit} the analysis allows"
                )?;
                match advice {
                    Some(advice) => write!(f, ": {advice}"),
                    None => Ok(()),
                }
            }
            AnalysisError::Input {
                file,
                line: Some(line),
                why,
            } => write!(f, "{file}:{line}: {why}"),
            AnalysisError::Input {
                file,
                line: None,
                why,
            } => write!(f, "{file}: {why}"),
            AnalysisError::Read { path, error } => {
                write!(f, "{}: cannot read: {error}", path.display())
            }
            AnalysisError::Plot { path, why } => write!(f, "{}: {why}", path.display()),
            AnalysisError::Output(e) => e.fmt(f),
            AnalysisError::Geometry(e) => e.fmt(f),
            AnalysisError::Failed(why) => f.write_str(why),
        }
    }
}

impl std::error::Error for AnalysisError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            AnalysisError::Read { error, .. } => Some(error),
            AnalysisError::Output(e) => Some(e),
            AnalysisError::Geometry(e) => Some(e),
            _ => None,
        }
    }
}

impl From<crate::atomic_file::OutputError> for AnalysisError {
    fn from(e: crate::atomic_file::OutputError) -> Self {
        AnalysisError::Output(e)
    }
}

/// What every analysis step returns.
pub type AnalysisResult<T> = Result<T, AnalysisError>;

thread_local! {
    // Plans (twiddle tables) cost about as much as a transform: keep them per thread.
    static REAL_PLANNER: RefCell<RealFftPlanner<f64>> = RefCell::new(RealFftPlanner::new());
    static COMPLEX_PLANNER: RefCell<FftPlanner<f64>> = RefCell::new(FftPlanner::new());
}

/// A cached real-to-complex FFT plan of length `n`.
pub(crate) fn real_forward(n: usize) -> Arc<dyn RealToComplex<f64>> {
    REAL_PLANNER.with(|p| p.borrow_mut().plan_fft_forward(n))
}

/// A cached complex-to-real (inverse) FFT plan of length `n` (unnormalised).
pub(crate) fn real_inverse(n: usize) -> Arc<dyn ComplexToReal<f64>> {
    REAL_PLANNER.with(|p| p.borrow_mut().plan_fft_inverse(n))
}

/// A cached complex FFT plan of length `n`, forward or inverse (unnormalised).
pub(crate) fn complex_fft(n: usize, inverse: bool) -> Arc<dyn Fft<f64>> {
    COMPLEX_PLANNER.with(|p| {
        let mut p = p.borrow_mut();
        if inverse {
            p.plan_fft_inverse(n)
        } else {
            p.plan_fft_forward(n)
        }
    })
}

/// The one-sided spectrum (n/2 + 1 bins) of a real signal, unscaled (`numpy.fft.rfft`).
pub fn rfft(x: &[f64]) -> Vec<rustfft::num_complex::Complex64> {
    let fwd = real_forward(x.len());
    let mut input = x.to_vec();
    let mut spec = fwd.make_output_vec();
    fwd.process(&mut input, &mut spec)
        .expect("FFT buffer sizes are consistent");
    spec
}

/// A uniformly sampled real signal.
#[derive(Debug, Clone, PartialEq)]
pub struct Signal {
    /// The values, in the signal's own unit (m/s² for `sensor.ay`), oldest first.
    pub samples: Vec<f64>,
    /// Sampling rate in Hz.
    pub fs: f64,
}

impl Signal {
    /// `samples` taken at `fs` Hz.
    pub fn new(samples: Vec<f64>, fs: f64) -> Self {
        Signal { samples, fs }
    }

    /// The number of samples.
    pub fn len(&self) -> usize {
        self.samples.len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.samples.is_empty()
    }

    /// The length in time, samples / fs (s).
    pub fn duration_s(&self) -> f64 {
        self.samples.len() as f64 / self.fs
    }
}

/// A one-sided amplitude spectrum on a uniform frequency grid `frequency_hz[k] = k·df`.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    /// The bin frequencies (Hz), from 0.
    pub frequency_hz: Vec<f64>,
    /// The amplitude at each bin, in the signal's unit (a sinusoid of amplitude A on a bin
    /// shows as A; see [`spectrum`]).
    pub amplitude: Vec<f64>,
}

impl Spectrum {
    /// Bin spacing in Hz.
    pub fn df(&self) -> f64 {
        if self.frequency_hz.len() > 1 {
            self.frequency_hz[1] - self.frequency_hz[0]
        } else {
            0.0
        }
    }

    /// The bin nearest to `f_hz` (clamped to the grid).
    pub fn bin_of(&self, f_hz: f64) -> usize {
        let df = self.df();
        if df <= 0.0 {
            return 0;
        }
        ((f_hz / df).round().max(0.0) as usize).min(self.amplitude.len().saturating_sub(1))
    }

    /// The largest bin in `[lo_hz, hi_hz]`, refined by a parabola through it and its neighbours
    /// (on linear amplitude): `(frequency_hz, amplitude, bin)`.
    pub fn peak_in(&self, lo_hz: f64, hi_hz: f64) -> Option<Peak> {
        let df = self.df();
        if df <= 0.0 || hi_hz < lo_hz {
            return None;
        }
        let n = self.amplitude.len();
        let lo = ((lo_hz / df).ceil().max(0.0) as usize).min(n);
        let hi = ((hi_hz / df).floor().max(0.0) as usize).min(n.saturating_sub(1));
        if lo > hi {
            return None;
        }
        let mut best = lo;
        for k in lo..=hi {
            if self.amplitude[k] > self.amplitude[best] {
                best = k;
            }
        }
        Some(self.refine_peak(best))
    }

    /// Parabolic interpolation of the peak at `bin` (linear amplitude).
    pub fn refine_peak(&self, bin: usize) -> Peak {
        let df = self.df();
        let a = &self.amplitude;
        if bin == 0 || bin + 1 >= a.len() {
            return Peak {
                frequency_hz: bin as f64 * df,
                amplitude: a[bin],
                bin,
            };
        }
        let (y0, y1, y2) = (a[bin - 1], a[bin], a[bin + 1]);
        // Only a local maximum has a vertex between its neighbours.
        if y1 < y0 || y1 < y2 {
            return Peak {
                frequency_hz: bin as f64 * df,
                amplitude: y1,
                bin,
            };
        }
        let denom = y0 - 2.0 * y1 + y2;
        // Only a local maximum is refined: at the edge of a search window the largest bin may
        // sit on a slope, where the parabola's vertex is a minimum or far away.
        let p = if denom < 0.0 && y1 >= y0 && y1 >= y2 {
            0.5 * (y0 - y2) / denom
        } else {
            0.0
        };
        Peak {
            frequency_hz: (bin as f64 + p) * df,
            amplitude: y1 - 0.25 * (y0 - y2) * p,
            bin,
        }
    }
}

/// A spectral peak: interpolated frequency and amplitude, and the bin it was found in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// The vertex of the parabola through the bin and its neighbours (Hz).
    pub frequency_hz: f64,
    /// The amplitude at the vertex, in the spectrum's unit.
    pub amplitude: f64,
    /// The bin the peak was found in.
    pub bin: usize,
}

#[cfg(test)]
pub(crate) mod testdata {
    //! Access to ../shared/data (beside the repository) for the reference tests.
    use std::path::PathBuf;

    pub fn shared_data() -> PathBuf {
        PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data"))
    }

    pub fn reference_json() -> serde_json::Value {
        let p = shared_data().join("reference/reference.json");
        let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        serde_json::from_str(&text).unwrap()
    }

    /// The reference signal `clean` or `noisy` (fs 20 kHz, 10000 samples).
    pub fn reference_signal(name: &str) -> Vec<f64> {
        let p = shared_data().join(format!("reference/signal_{name}.csv"));
        std::fs::read_to_string(&p)
            .unwrap_or_else(|e| panic!("{}: {e}", p.display()))
            .lines()
            .filter(|l| !l.trim().is_empty())
            .map(|l| l.trim().parse::<f64>().unwrap())
            .collect()
    }

    /// Deterministic standard Gaussian noise (xorshift64 + Box–Muller): tests need no RNG state.
    pub fn gaussian_noise(n: usize, seed: u64) -> Vec<f64> {
        let mut s = seed;
        let mut u = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        (0..n)
            .map(|_| (-2.0 * (1.0 - u()).ln()).sqrt() * (2.0 * std::f64::consts::PI * u()).cos())
            .collect()
    }

    /// Relative difference |a − b| / |b| (absolute when b = 0).
    pub fn rel(a: f64, b: f64) -> f64 {
        if b == 0.0 {
            a.abs()
        } else {
            (a - b).abs() / b.abs()
        }
    }
}
