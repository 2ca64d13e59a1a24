//! Size limits of the analysis: a request that would need more memory than a workstation has is
//! refused up front with a message that says what to change, instead of aborting the process on a
//! failed allocation (or swapping for an hour) halfway through.

use super::{AnalysisError, AnalysisResult};
use std::io::Read;
use std::path::Path;

/// Largest input file read (1 GiB: a 16-minute CSV recording at 51.2 kHz, or 4.5 h of 16-bit WAV).
pub const MAX_INPUT_BYTES: u64 = 1 << 30;
/// Longest FFT (2^27 points: 1 GiB of f64 per buffer).
pub const MAX_FFT_LEN: usize = 1 << 27;
/// Most CWT coefficients computed (scales × samples; 0.8 GB of f64).
pub const MAX_CWT_COEFFICIENTS: usize = 100_000_000;

/// Largest sample magnitude analysed. The analysis forms powers of the samples up to the eighth
/// (the kurtosis of a squared envelope) and sums them over up to 2^27 samples: 1e30^8 · 2^27
/// stays finite, 1e77^4 did not (`diagnose` panicked, `spectrum` wrote NaN).
pub const MAX_SAMPLE_MAGNITUDE: f64 = 1e30;
/// Smallest peak magnitude of a signal that is not all zeros: 1e-30^8 is still a normal number,
/// so no power underflows to 0 (a kurtosis of 0/0).
pub const MIN_PEAK_MAGNITUDE: f64 = 1e-30;

/// A signal whose samples the analysis can compute with: every |x| ≤ [`MAX_SAMPLE_MAGNITUDE`]
/// and, unless all are 0, a peak ≥ [`MIN_PEAK_MAGNITUDE`]. `name` is used in messages.
pub fn check_sample_range(name: &str, samples: &[f64]) -> AnalysisResult<()> {
    let Some((i, peak)) = samples
        .iter()
        .map(|v| v.abs())
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(&b.1))
    else {
        return Ok(());
    };
    if peak > MAX_SAMPLE_MAGNITUDE {
        return Err(AnalysisError::input(
            name,
            format!(
                "sample {i} is {:e}: the analysis takes |x| <= {MAX_SAMPLE_MAGNITUDE:e} (powers of the samples up to the 8th must stay finite): give the signal in a smaller unit",
                samples[i]
            ),
        ));
    }
    if peak > 0.0 && peak < MIN_PEAK_MAGNITUDE {
        return Err(AnalysisError::input(
            name,
            format!(
                "the largest sample is {peak:e}: the analysis needs a peak of at least {MIN_PEAK_MAGNITUDE:e} (powers of the samples up to the 8th must not underflow): give the signal in a larger unit"
            ),
        ));
    }
    Ok(())
}

/// Reads a whole file, refusing one larger than [`MAX_INPUT_BYTES`]. The limit is enforced on
/// the bytes actually read, so that a pipe or a device that reports no size (`/dev/zero`) is
/// refused too.
pub fn read_file_bounded(path: &Path) -> AnalysisResult<Vec<u8>> {
    read_at_most(path, MAX_INPUT_BYTES, "analyse a shorter excerpt")
}

/// Reads a whole file of at most `limit` bytes; a larger one is refused with `advice`.
pub fn read_at_most(path: &Path, limit: u64, advice: &str) -> AnalysisResult<Vec<u8>> {
    let read_error = |error| AnalysisError::Read {
        path: path.to_path_buf(),
        error,
    };
    let file = std::fs::File::open(path).map_err(read_error)?;
    let too_large = || {
        AnalysisError::input(
            &path.display().to_string(),
            format!("larger than {limit} bytes, the most read: {advice}"),
        )
    };
    if file.metadata().is_ok_and(|m| m.len() > limit) {
        return Err(too_large());
    }
    let mut bytes = Vec::new();
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(read_error)?;
    if bytes.len() as u64 > limit {
        return Err(too_large());
    }
    Ok(bytes)
}

/// An FFT length the analysis can afford.
pub fn check_fft_len(what: &str, len: usize) -> AnalysisResult<()> {
    if len > MAX_FFT_LEN {
        return Err(AnalysisError::TooLarge {
            what: what.to_string(),
            amount: format!("an FFT of {len} points"),
            limit: MAX_FFT_LEN,
            advice: None,
        });
    }
    Ok(())
}

/// A CWT of `scales` scales over `samples` samples the analysis can afford.
pub fn check_cwt_size(scales: usize, samples: usize) -> AnalysisResult<()> {
    let coefficients = scales.saturating_mul(samples);
    if coefficients > MAX_CWT_COEFFICIENTS {
        return Err(AnalysisError::TooLarge {
            what: format!("a CWT of {scales} scales over {samples} samples"),
            amount: format!("{coefficients} coefficients"),
            limit: MAX_CWT_COEFFICIENTS,
            advice: Some("use fewer scales or a shorter signal"),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_device_without_a_size_is_cut_off_at_the_limit() {
        // /dev/zero reports length 0 and never ends: the bounded read must stop and refuse it
        let e = read_at_most(Path::new("/dev/zero"), 1 << 20, "").unwrap_err();
        let AnalysisError::Input { file, line, why } = e else {
            panic!("{e:?}")
        };
        assert_eq!((file.as_str(), line), ("/dev/zero", None));
        assert!(why.starts_with("larger than 1048576 bytes"), "{why}");
    }

    #[test]
    fn samples_beyond_the_magnitude_limits_are_refused_naming_the_limit() {
        assert!(check_sample_range("s", &[0.0, -1e30, 1e-300]).is_ok());
        assert!(check_sample_range("s", &[0.0; 4]).is_ok());
        let e = check_sample_range("s.csv", &[1.0, -1e77, 2.0]).unwrap_err();
        let AnalysisError::Input { file, why, .. } = e else {
            panic!("{e:?}")
        };
        assert_eq!(file, "s.csv");
        assert!(
            why.starts_with("sample 1 is -1e77: the analysis takes |x| <= 1e30"),
            "{why}"
        );
        let e = check_sample_range("s.csv", &[1e-40, -3e-35]).unwrap_err();
        assert!(
            e.to_string().starts_with(
                "s.csv: the largest sample is 3e-35: the analysis needs a peak of at least 1e-30"
            ),
            "{e}"
        );
    }

    #[test]
    fn work_limits_name_the_sizes_involved() {
        assert!(check_fft_len("spectrum", MAX_FFT_LEN).is_ok());
        let e = check_fft_len("spectrum", MAX_FFT_LEN + 1).unwrap_err();
        let AnalysisError::TooLarge { amount, limit, .. } = &e else {
            panic!("{e:?}")
        };
        assert_eq!(
            (amount.as_str(), *limit),
            ("an FFT of 134217729 points", MAX_FFT_LEN)
        );
        assert!(check_cwt_size(64, 51_200).is_ok());
        let e = check_cwt_size(100_000, 51_200).unwrap_err();
        assert_eq!(
            e.to_string(),
            "a CWT of 100000 scales over 51200 samples needs 5120000000 coefficients, more than \
             the 100000000 the analysis allows: use fewer scales or a shorter signal"
        );
    }
}
