//! What the signal-reader targets check.

use bearing_fmu::analysis::io::ReadOptions;
use bearing_fmu::analysis::{AnalysisError, Signal};

/// The option sets every input is read with: defaults, a given sampling rate, a column by name,
/// WAV channel numbers in and out of range, and a minimum length.
pub fn option_sets() -> Vec<ReadOptions> {
    let column = |c: &str| Some(c.to_string());
    vec![
        ReadOptions::default(),
        ReadOptions {
            fs: Some(51200.0),
            ..ReadOptions::default()
        },
        ReadOptions {
            column: column("sensor.ay"),
            ..ReadOptions::default()
        },
        ReadOptions {
            column: column("2"),
            min_samples: 8,
            ..ReadOptions::default()
        },
        ReadOptions {
            column: column("0"),
            fs: Some(1e-300),
            ..ReadOptions::default()
        },
    ]
}

/// An accepted signal: at least `max(min_samples, 1)` samples (`read_signal_bytes` asks for at
/// least two), all finite, and a positive finite sampling rate.
pub fn check_signal(sig: &Signal, opts: &ReadOptions) {
    assert!(
        sig.samples.len() >= opts.min_samples.max(1),
        "{} samples, at least {} expected",
        sig.samples.len(),
        opts.min_samples.max(1)
    );
    assert!(
        sig.samples.iter().all(|v| v.is_finite()),
        "non-finite sample accepted"
    );
    assert!(
        sig.fs.is_finite() && sig.fs > 0.0,
        "sampling rate {} accepted",
        sig.fs
    );
    if let Some(fs) = opts.fs {
        assert_eq!(sig.fs, fs, "the given sampling rate is used");
    }
}

/// A rejection: one line of text.
pub fn check_error(e: &AnalysisError) {
    let text = e.to_string();
    assert!(!text.is_empty(), "empty error message");
    assert!(!text.contains('\n'), "multi-line error message: {text:?}");
}
