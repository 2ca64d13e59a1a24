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

/// Reads a whole file, refusing one larger than [`MAX_INPUT_BYTES`]. The limit is enforced on
/// the bytes actually read, so that a pipe or a device that reports no size (`/dev/zero`) is
/// refused too.
pub fn read_file_bounded(path: &Path) -> AnalysisResult<Vec<u8>> {
    read_at_most(path, MAX_INPUT_BYTES)
}

fn read_at_most(path: &Path, limit: u64) -> AnalysisResult<Vec<u8>> {
    let name = path.display();
    let file = std::fs::File::open(path)
        .map_err(|e| AnalysisError(format!("{name}: cannot read: {e}")))?;
    let too_large = || {
        AnalysisError(format!(
            "{name}: larger than {limit} bytes, the most the analysis reads: analyse a shorter excerpt"
        ))
    };
    if file.metadata().is_ok_and(|m| m.len() > limit) {
        return Err(too_large());
    }
    let mut bytes = Vec::new();
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| AnalysisError(format!("{name}: cannot read: {e}")))?;
    if bytes.len() as u64 > limit {
        return Err(too_large());
    }
    Ok(bytes)
}

/// An FFT length the analysis can afford.
pub fn check_fft_len(what: &str, len: usize) -> AnalysisResult<()> {
    if len > MAX_FFT_LEN {
        return Err(AnalysisError(format!(
            "{what} needs an FFT of {len} points, more than the {MAX_FFT_LEN} the analysis allows"
        )));
    }
    Ok(())
}

/// A CWT of `scales` scales over `samples` samples the analysis can afford.
pub fn check_cwt_size(scales: usize, samples: usize) -> AnalysisResult<()> {
    let coefficients = scales.saturating_mul(samples);
    if coefficients > MAX_CWT_COEFFICIENTS {
        return Err(AnalysisError(format!(
            "a CWT of {scales} scales over {samples} samples has {coefficients} coefficients, \
             more than the {MAX_CWT_COEFFICIENTS} the analysis allows: use fewer scales or a \
             shorter signal"
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_device_without_a_size_is_cut_off_at_the_limit() {
        // /dev/zero reports length 0 and never ends: the bounded read must stop and refuse it
        let e = read_at_most(Path::new("/dev/zero"), 1 << 20).unwrap_err();
        assert!(e.0.contains("larger than 1048576 bytes"), "{e}");
    }

    #[test]
    fn work_limits_name_the_sizes_involved() {
        assert!(check_fft_len("spectrum", MAX_FFT_LEN).is_ok());
        let e = check_fft_len("spectrum", MAX_FFT_LEN + 1).unwrap_err();
        assert!(e.0.contains("134217729"), "{e}");
        assert!(check_cwt_size(64, 51_200).is_ok());
        let e = check_cwt_size(100_000, 51_200).unwrap_err();
        assert!(
            e.0.contains("100000 scales") && e.0.contains("fewer scales"),
            "{e}"
        );
    }
}
