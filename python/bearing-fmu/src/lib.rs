//! `bearing_fmu._native`: the Python extension over the `bearing-fmu` crate.
//!
//! Every function here takes the `bearing` CLI's options under the same names (as Python keyword
//! arguments; the package's `bearing_fmu/__init__.py` turns NumPy-friendly arguments into these)
//! and calls the same library code the CLI calls: the run is `cli::simulate::run_spec` and
//! `RunSpec::run`, the analyses are `analysis::*` with the options the CLI builds, the diagnosis's
//! dictionary is `cli::diagnose::to_json`'s text. Nothing is implemented twice, so the package
//! and the CLI cannot drift; an error is a `BearingError` (a `ValueError`) with the CLI's line.
//!
//! Long calls release the GIL (`Python::detach`); the simulation takes the GIL back every
//! `SIGNAL_CHECK_SAMPLES` samples to run Python's signal handlers, so Ctrl-C stops it.

// Each function takes the options of one CLI command, as keyword arguments: as many as it has.
#![allow(clippy::too_many_arguments)]
use bearing_fmu::analysis::envelope::{EnvelopeOptions, envelope_spectrum};
use bearing_fmu::analysis::io::signal_from_samples;
use bearing_fmu::analysis::kurtogram::{KurtogramOptions, kurtogram as fast_kurtogram};
use bearing_fmu::analysis::severity::estimate_severity;
use bearing_fmu::analysis::spectrum::{SpectrumOptions, Window, amplitude_spectrum};
use bearing_fmu::analysis::wavelet::{CwtOptions, Wavelet, cwt as wavelet_transform};
use bearing_fmu::analysis::{Signal, diagnose::diagnose as diagnose_signal};
use bearing_fmu::cli::signal_input::{BearingArgs, parse_pair};
use bearing_fmu::cli::{self, CliError};
use bearing_fmu::model::driver::DriverError;
use bearing_fmu::model::variables::{self, Access, ModelKind};
use bearing_fmu::model::{Inputs, OutputGroups, Simulation};
use numpy::{PyArray1, PyArray2, PyReadonlyArray1};
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::PathBuf;

create_exception!(
    _native,
    BearingError,
    PyValueError,
    "A bad argument, input file or run: the message is the `bearing` CLI's one line."
);

/// Samples simulated between two looks at Python's signal handlers (Ctrl-C): at the CLI's
/// speed a few hundredths of a second, and taking the GIL this seldom costs nothing measurable.
const SIGNAL_CHECK_SAMPLES: u64 = 8192;

fn bearing_error(e: impl std::fmt::Display) -> PyErr {
    BearingError::new_err(e.to_string())
}

/// Why a simulation stopped early: the library's error, or Python's (Ctrl-C's
/// `KeyboardInterrupt`, raised by a signal handler).
enum Stop {
    Cli(CliError),
    Python(PyErr),
}

impl From<DriverError> for Stop {
    fn from(e: DriverError) -> Self {
        Stop::Cli(CliError::Driver(e))
    }
}

impl From<Stop> for PyErr {
    fn from(s: Stop) -> Self {
        match s {
            Stop::Cli(e) => bearing_error(e),
            Stop::Python(e) => e,
        }
    }
}

/// One output column's samples, in the variable's own type.
enum Column {
    Real(Vec<f64>),
    Integer(Vec<i64>),
}

/// `bearing simulate` without the CSV: the outputs as arrays.
#[pyfunction]
#[pyo3(signature = (*, case, preset, bearing, set, duration, sample_rate, input, speed_profile, per_ball, outputs, rig))]
fn simulate<'py>(
    py: Python<'py>,
    case: String,
    preset: String,
    bearing: Option<String>,
    set: Vec<String>,
    duration: f64,
    sample_rate: f64,
    input: Option<PathBuf>,
    speed_profile: String,
    per_ball: bool,
    outputs: Option<Vec<String>>,
    rig: Option<PathBuf>,
) -> PyResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyDict>)> {
    let args = cli::simulate::Args {
        case,
        rig,
        preset,
        bearing,
        set,
        duration,
        sample_rate,
        input,
        speed_profile,
        per_ball,
        outputs,
        out: PathBuf::new(),
        quiet: true,
    };
    let spec = cli::simulate::run_spec(&args).map_err(bearing_error)?;
    // Parameters the model refuses fail in `spec.run`, with the message `bearing simulate`
    // gives when it checks them before creating its file (there is no file here).
    let columns = cli::simulate::output_columns(args.outputs.as_deref()).map_err(bearing_error)?;
    let n_balls = spec.values.params.rolling_elements();
    let rows = spec.samples() as usize + 1;
    let ball_arrays: Vec<_> = if args.per_ball {
        variables::ball_arrays(ModelKind::RollingBearing).collect()
    } else {
        Vec::new()
    };
    let run = py.detach(|| -> Result<_, Stop> {
        let mut time = Vec::with_capacity(rows);
        let mut data: Vec<Column> = columns
            .iter()
            .map(|c| match c.access {
                Access::Real { .. } => Column::Real(Vec::with_capacity(rows)),
                Access::Integer { .. } => Column::Integer(Vec::with_capacity(rows)),
            })
            .collect();
        let mut balls: Vec<Vec<f64>> = vec![Vec::with_capacity(rows); ball_arrays.len() * n_balls];
        let mut values = spec.values.clone();
        let groups = columns
            .iter()
            .fold(OutputGroups::NONE, |g, c| g.union(c.needs));
        spec.run(|k, t, sim: &Simulation, inputs: &Inputs| {
            sim.update_outputs(inputs, groups, &mut values.outputs);
            time.push(t);
            for (c, d) in columns.iter().zip(&mut data) {
                match (c.access, d) {
                    (Access::Real { get, .. }, Column::Real(v)) => v.push(get(&values)),
                    (Access::Integer { get, .. }, Column::Integer(v)) => {
                        v.push(i64::from(get(&values)))
                    }
                    _ => unreachable!("columns are made from their variables' access"),
                }
            }
            let mut slot = balls.iter_mut();
            for a in &ball_arrays {
                for x in (a.values)(sim, inputs) {
                    if let Some(v) = slot.next() {
                        v.push(x);
                    }
                }
            }
            if k % SIGNAL_CHECK_SAMPLES == 0 && k > 0 {
                Python::attach(|py| py.check_signals()).map_err(Stop::Python)?;
            }
            Ok::<(), Stop>(())
        })?;
        Ok((time, data, balls))
    });
    let (time, data, balls) = run?;
    let out = PyDict::new(py);
    for (c, d) in columns.iter().zip(data) {
        match d {
            Column::Real(v) => out.set_item(c.name, PyArray1::from_vec(py, v))?,
            Column::Integer(v) => out.set_item(c.name, PyArray1::from_vec(py, v))?,
        }
    }
    let mut balls = balls.into_iter();
    for a in &ball_arrays {
        for j in 1..=n_balls {
            if let Some(v) = balls.next() {
                out.set_item(format!("ball{j}.{}", a.column), PyArray1::from_vec(py, v))?;
            }
        }
    }
    Ok((PyArray1::from_vec(py, time), out))
}

/// `bearing variables --json [--model MODEL]`: one dict a variable.
#[pyfunction]
#[pyo3(signature = (model=None))]
fn variables_table<'py>(py: Python<'py>, model: Option<&str>) -> PyResult<Bound<'py, PyList>> {
    let rows = cli::variables::rows(model).map_err(bearing_error)?;
    let list = PyList::empty(py);
    for r in rows {
        let d = PyDict::new(py);
        for (h, x) in cli::variables::HEADER.iter().zip(r) {
            d.set_item(h, x)?;
        }
        list.append(d)?;
    }
    Ok(list)
}

/// The array as a checked signal (the checks of a signal read from a file).
fn signal(x: PyReadonlyArray1<'_, f64>, fs: f64, min_samples: usize) -> PyResult<Signal> {
    signal_from_samples("x", x.as_array().to_vec(), fs, min_samples).map_err(bearing_error)
}

/// A band given as (LO, HI) or as the CLI's text `LO:HI`.
#[derive(FromPyObject)]
enum Band {
    Pair((f64, f64)),
    Text(String),
}

fn band(b: Option<Band>) -> PyResult<Option<(f64, f64)>> {
    match b {
        None => Ok(None),
        Some(Band::Pair(p)) => Ok(Some(p)),
        Some(Band::Text(t)) => parse_pair(&t)
            .map(Some)
            .map_err(|e| bearing_error(format!("--band {e}"))),
    }
}

type SpectrumArrays<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

/// `bearing spectrum`: (frequency_hz, amplitude).
#[pyfunction]
#[pyo3(signature = (x, fs, *, window, segment, overlap, nfft, detrend))]
fn spectrum<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    fs: f64,
    window: &str,
    segment: Option<usize>,
    overlap: f64,
    nfft: Option<usize>,
    detrend: bool,
) -> PyResult<SpectrumArrays<'py>> {
    let window = Window::parse(window).map_err(bearing_error)?;
    let sig = signal(x, fs, cli::spectrum::min_samples(segment))?;
    let opts = SpectrumOptions {
        window,
        nfft,
        segment,
        overlap: Some(overlap),
        detrend_mean: detrend,
    };
    let s = py
        .detach(|| amplitude_spectrum(&sig.samples, sig.fs, &opts))
        .map_err(bearing_error)?;
    Ok((
        PyArray1::from_vec(py, s.frequency_hz),
        PyArray1::from_vec(py, s.amplitude),
    ))
}

type EnvelopeArrays<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    (f64, f64),
    Bound<'py, PyArray1<f64>>,
    f64,
);

/// `bearing envelope`: (frequency_hz, amplitude, band_hz, envelope, envelope_fs).
#[pyfunction]
#[pyo3(signature = (x, fs, *, band, squared, prewhiten, filter, max_level, min_bandwidth, nfft))]
fn envelope<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    fs: f64,
    band: Option<Band>,
    squared: bool,
    prewhiten: bool,
    filter: &str,
    max_level: usize,
    min_bandwidth: f64,
    nfft: Option<usize>,
) -> PyResult<EnvelopeArrays<'py>> {
    let filter = cli::envelope::parse_filter(filter).map_err(bearing_error)?;
    let band = self::band(band)?;
    let sig = signal(x, fs, cli::envelope::MIN_SAMPLES)?;
    let opts = EnvelopeOptions {
        band,
        filter,
        squared,
        prewhiten,
        nfft,
        kurtogram: KurtogramOptions {
            max_level,
            min_bandwidth_hz: min_bandwidth,
        },
    };
    let e = py
        .detach(|| envelope_spectrum(&sig.samples, sig.fs, &opts))
        .map_err(bearing_error)?;
    Ok((
        PyArray1::from_vec(py, e.spectrum.frequency_hz),
        PyArray1::from_vec(py, e.spectrum.amplitude),
        e.band_hz,
        PyArray1::from_vec(py, e.envelope),
        e.envelope_fs,
    ))
}

type KurtogramArrays<'py> = ((f64, f64, f64, f64), Bound<'py, PyArray2<f64>>);

/// `bearing kurtogram`: the best band (level, lo_hz, hi_hz, kurtosis) and every band as the rows
/// of `--out`'s CSV (level, lo_hz, hi_hz, kurtosis).
#[pyfunction]
#[pyo3(signature = (x, fs, *, max_level, min_bandwidth))]
fn kurtogram<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    fs: f64,
    max_level: usize,
    min_bandwidth: f64,
) -> PyResult<KurtogramArrays<'py>> {
    let sig = signal(x, fs, cli::kurtogram::MIN_SAMPLES)?;
    let opts = KurtogramOptions {
        max_level,
        min_bandwidth_hz: min_bandwidth,
    };
    let k = py
        .detach(|| fast_kurtogram(&sig.samples, sig.fs, &opts))
        .map_err(bearing_error)?;
    let rows: Vec<Vec<f64>> = k
        .levels
        .iter()
        .flatten()
        .map(|b| vec![b.level, b.lo_hz, b.hi_hz, b.kurtosis])
        .collect();
    let table = PyArray2::from_vec2(py, &rows).map_err(|e| PyValueError::new_err(e.to_string()))?;
    let b = k.best;
    Ok(((b.level, b.lo_hz, b.hi_hz, b.kurtosis), table))
}

type CwtArrays<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
);

/// `bearing cwt`: (coefficients, one row per scale and one column per sample; scales;
/// frequencies_hz).
#[pyfunction]
#[pyo3(signature = (x, fs, *, wavelet, scales, log_scales, frequencies, precision))]
fn cwt<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    fs: f64,
    wavelet: &str,
    scales: Option<String>,
    log_scales: Option<String>,
    frequencies: Option<String>,
    precision: u32,
) -> PyResult<CwtArrays<'py>> {
    let wavelet = Wavelet::parse(wavelet).map_err(bearing_error)?;
    cli::cwt::check_precision(precision).map_err(bearing_error)?;
    let choice = cli::cwt::ScaleChoice::parse(
        scales.as_deref(),
        log_scales.as_deref(),
        frequencies.as_deref(),
    )
    .map_err(bearing_error)?;
    let sig = signal(x, fs, cli::cwt::MIN_SAMPLES)?;
    let scales = choice
        .scales(wavelet, precision, sig.fs)
        .map_err(bearing_error)?;
    let c = py
        .detach(|| {
            wavelet_transform(
                &sig.samples,
                sig.fs,
                wavelet,
                &scales,
                &CwtOptions { precision },
            )
        })
        .map_err(bearing_error)?;
    let coefficients = PyArray2::from_vec2(py, &c.coefficients)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    Ok((
        coefficients,
        PyArray1::from_vec(py, c.scales),
        PyArray1::from_vec(py, c.frequencies_hz),
    ))
}

/// `bearing diagnose --json`: the JSON text, for `json.loads`.
#[pyfunction]
#[pyo3(signature = (x, fs, *, bearing, balls, ball_diameter, pitch_diameter, contact_angle, shaft_hz, band, slip_tolerance, no_prewhiten, no_squared))]
fn diagnose_json(
    py: Python<'_>,
    x: PyReadonlyArray1<'_, f64>,
    fs: f64,
    bearing: Option<String>,
    balls: Option<usize>,
    ball_diameter: Option<f64>,
    pitch_diameter: Option<f64>,
    contact_angle: Option<f64>,
    shaft_hz: Option<f64>,
    band: Option<Band>,
    slip_tolerance: f64,
    no_prewhiten: bool,
    no_squared: bool,
) -> PyResult<String> {
    let bearing_args = BearingArgs {
        bearing,
        balls,
        ball_diameter,
        pitch_diameter,
        contact_angle,
        shaft_hz,
    };
    let (g, shaft) = bearing_args.require().map_err(bearing_error)?;
    let band = self::band(band)?;
    let sig = signal(x, fs, cli::diagnose::MIN_SAMPLES)?;
    let opts = cli::diagnose::options(band, slip_tolerance, !no_prewhiten, !no_squared)
        .map_err(bearing_error)?;
    let (d, severity) = py
        .detach(|| {
            let d = diagnose_signal(&sig.samples, sig.fs, &g, shaft, &opts)?;
            let severity = estimate_severity(&sig.samples, sig.fs, &g, &d)?;
            Ok::<_, bearing_fmu::analysis::AnalysisError>((d, severity))
        })
        .map_err(bearing_error)?;
    cli::diagnose::to_json(&d, &severity).map_err(bearing_error)
}

/// `bearing sweep PLAN --out DIR [--jobs N] [--runs IDS] [--no-table] [--quiet]`.
#[pyfunction]
#[pyo3(signature = (plan, out, *, jobs, runs, no_table, quiet))]
fn sweep(
    py: Python<'_>,
    plan: PathBuf,
    out: PathBuf,
    jobs: Option<usize>,
    runs: Option<String>,
    no_table: bool,
    quiet: bool,
) -> PyResult<()> {
    let args = cli::sweep::Args {
        plan,
        out,
        jobs,
        runs,
        no_table,
        table_only: false,
        dry_run: false,
        json: false,
        quiet,
        geometry: None,
        rig_file: None,
    };
    py.detach(|| cli::sweep::run(args)).map_err(bearing_error)
}

/// The crate's version (the wheel's).
#[pyfunction]
fn version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    // Ctrl-C stays Python's: the library's output files (sweep's signals and table) must not
    // install the CLI's handler, which removes their temporaries and ends the process.
    bearing_fmu::atomic_file::leave_signal_handlers();
    m.add("BearingError", m.py().get_type::<BearingError>())?;
    m.add(
        "FAULT_BAND_REL_TOL",
        bearing_fmu::analysis::FAULT_BAND_REL_TOL,
    )?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(variables_table, m)?)?;
    m.add_function(wrap_pyfunction!(spectrum, m)?)?;
    m.add_function(wrap_pyfunction!(envelope, m)?)?;
    m.add_function(wrap_pyfunction!(kurtogram, m)?)?;
    m.add_function(wrap_pyfunction!(cwt, m)?)?;
    m.add_function(wrap_pyfunction!(diagnose_json, m)?)?;
    m.add_function(wrap_pyfunction!(sweep, m)?)?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    Ok(())
}
