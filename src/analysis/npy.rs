//! Signals in NumPy `.npy` files: a 1-D array (one signal) or a 2-D (samples, channels) array,
//! as `bearing sweep` writes them. A `.npy` holds no sampling rate: it is `--fs`, or, for a
//! file in a sweep dataset's `signals/` folder, the dataset's `dataset.json` (which also names
//! the channels, so `--column sensor.ay` works there).

use super::{AnalysisError, AnalysisResult, Signal};
use std::path::Path;

/// NumPy's magic string at the start of every `.npy` file.
pub const MAGIC: &[u8] = b"\x93NUMPY";

/// The sampling rate and channel names a sweep dataset states for its signals.
pub struct DatasetInfo {
    /// `sample_rate_hz` of dataset.json (Hz).
    pub sample_rate_hz: f64,
    /// The channel names, in column order (`sensor.ay`, …).
    pub channels: Vec<String>,
    /// The dataset.json they come from (for messages).
    pub path: std::path::PathBuf,
}

/// `signals/run-NNNNNN.npy` → the dataset's `dataset.json`, when it is one.
pub fn dataset_info(signal: &Path) -> Option<DatasetInfo> {
    let json = signal.parent()?.parent()?.join("dataset.json");
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).ok()?).ok()?;
    let sample_rate_hz = v.get("sample_rate_hz")?.as_f64()?;
    let channels = v
        .get("channels")?
        .as_array()?
        .iter()
        .filter_map(|c| c.get("name")?.as_str().map(String::from))
        .collect();
    Some(DatasetInfo {
        sample_rate_hz,
        channels,
        path: json,
    })
}

/// Reads one channel of a `.npy` signal: `column` is a 1-based channel number, or a channel
/// name that `info` lists.
pub fn read_npy(
    name: &str,
    bytes: &[u8],
    column: Option<&str>,
    fs: Option<f64>,
    info: Option<&DatasetInfo>,
) -> AnalysisResult<Signal> {
    let bad =
        |e: std::io::Error| AnalysisError::input(name, format!("not a readable .npy file: {e}"));
    let npy = npyz::NpyFile::new(bytes).map_err(bad)?;
    let shape = npy.shape().to_vec();
    if npy.order() != npyz::Order::C {
        return Err(AnalysisError::input(
            name,
            "a Fortran-order array; save it with numpy.ascontiguousarray",
        ));
    }
    let (rows, channels) = match shape[..] {
        [n] => (n as usize, 1),
        [n, c] if c >= 1 => (n as usize, c as usize),
        _ => {
            return Err(AnalysisError::input(
                name,
                format!(
                    "an array of shape {shape:?}; a signal is (samples,) or (samples, channels)"
                ),
            ));
        }
    };
    let channel = match column {
        None => 0,
        Some(c) => match c.parse::<usize>() {
            Ok(k) if (1..=channels).contains(&k) => k - 1,
            _ => match info.and_then(|i| i.channels.iter().position(|n| n == c)) {
                Some(k) if k < channels => k,
                _ => {
                    let names = info
                        .map(|i| format!(" or a name: {}", i.channels.join(", ")))
                        .unwrap_or_default();
                    return Err(AnalysisError::input(
                        name,
                        format!(
                            "--column {c:?}: this .npy takes a channel number 1..{channels}{names}"
                        ),
                    ));
                }
            },
        },
    };
    let fs = match (fs, info) {
        (Some(fs), _) => fs,
        (None, Some(i)) => dataset_rate(i)?,
        (None, None) => {
            return Err(AnalysisError::input(
                name,
                "a .npy file holds no sampling rate: give --fs HZ",
            ));
        }
    };
    // the dtype first: an int16 or bool array is named as such, not as too short for float64
    let dtype = npy.dtype().descr();
    let item = match dtype.as_str() {
        "'<f8'" => 8,
        "'<f4'" => 4,
        other => {
            return Err(AnalysisError::input(
                name,
                format!("dtype {other} is not supported (float32 or float64, little-endian)"),
            ));
        }
    };
    // the header's shape is only a claim: a short file claiming gigabytes must not allocate them
    if (rows as u128) * (channels as u128) * item > bytes.len() as u128 {
        return Err(AnalysisError::input(
            name,
            format!("the header's shape {shape:?} needs more data than the file holds"),
        ));
    }
    let values: Vec<f64> = if item == 8 {
        npy.into_vec::<f64>().map_err(bad)?
    } else {
        npy.into_vec::<f32>()
            .map_err(bad)?
            .into_iter()
            .map(f64::from)
            .collect()
    };
    if values.len() != rows * channels {
        return Err(AnalysisError::input(
            name,
            format!("{} values for a shape of {shape:?}", values.len()),
        ));
    }
    let mut samples = Vec::with_capacity(rows);
    for (k, row) in values.chunks_exact(channels).enumerate() {
        let v = row[channel];
        if !v.is_finite() {
            return Err(AnalysisError::input(name, format!("sample {k} is {v}")));
        }
        samples.push(v);
    }
    Ok(Signal::new(samples, fs))
}

/// The dataset's sampling rate, checked as `--fs` is: a folder handed over may carry any
/// dataset.json, and a rate of -20000 or 0 would give negative or zero frequencies.
fn dataset_rate(info: &DatasetInfo) -> AnalysisResult<f64> {
    let fs = info.sample_rate_hz;
    if fs.is_finite() && fs > 0.0 {
        return Ok(fs);
    }
    Err(AnalysisError::input(
        &info.path.display().to_string(),
        format!(
            "sample_rate_hz = {fs} is not a positive number (the sampling rate in Hz); fix it or give --fs HZ"
        ),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use npyz::WriterBuilder;

    fn npy_f32(shape: &[u64], data: &[f32], order: npyz::Order) -> Vec<u8> {
        let mut bytes = Vec::new();
        let mut w = npyz::WriteOptions::new()
            .default_dtype()
            .shape(shape)
            .order(order)
            .writer(&mut bytes)
            .begin_nd()
            .unwrap();
        w.extend(data.iter().copied()).unwrap();
        w.finish().unwrap();
        bytes
    }

    #[test]
    fn a_channel_of_a_two_d_array_is_read_by_number_or_dataset_name() {
        let bytes = npy_f32(&[3, 2], &[1.0, 10.0, 2.0, 20.0, 3.0, 30.0], npyz::Order::C);
        let s = read_npy("x.npy", &bytes, Some("2"), Some(100.0), None).unwrap();
        assert_eq!(s.samples, [10.0, 20.0, 30.0]);
        let info = DatasetInfo {
            sample_rate_hz: 51200.0,
            channels: vec!["sensor.ay".into(), "outer.x".into()],
            path: "dataset.json".into(),
        };
        let s = read_npy("x.npy", &bytes, Some("outer.x"), None, Some(&info)).unwrap();
        assert_eq!((s.samples[0], s.fs), (10.0, 51200.0));
    }

    #[test]
    fn a_npy_without_fs_or_dataset_asks_for_fs() {
        let bytes = npy_f32(&[3], &[1.0, 2.0, 3.0], npyz::Order::C);
        let e = read_npy("x.npy", &bytes, None, None, None).unwrap_err();
        assert_eq!(
            e.to_string(),
            "x.npy: a .npy file holds no sampling rate: give --fs HZ"
        );
    }

    #[test]
    fn a_fortran_order_array_is_refused_not_misread() {
        let bytes = npy_f32(&[2, 2], &[1.0, 2.0, 3.0, 4.0], npyz::Order::Fortran);
        let e = read_npy("x.npy", &bytes, None, Some(1.0), None).unwrap_err();
        let AnalysisError::Input { file, why, .. } = e else {
            panic!("{e:?}")
        };
        assert_eq!(file, "x.npy");
        assert!(why.starts_with("a Fortran-order array"), "{why}");
    }

    /// A 1-D .npy of `n` elements of the NumPy type `descr` (`<i2`, `|b1`, `<f2`), zeros.
    fn npy_of(descr: &str, item: usize, n: usize) -> Vec<u8> {
        let dict = format!("{{'descr': '{descr}', 'fortran_order': False, 'shape': ({n},), }}");
        let mut header = dict.into_bytes();
        while (10 + header.len() + 1) % 64 != 0 {
            header.push(b' ');
        }
        header.push(b'\n');
        let mut bytes = b"\x93NUMPY\x01\x00".to_vec();
        bytes.extend_from_slice(&(header.len() as u16).to_le_bytes());
        bytes.extend(header);
        bytes.resize(bytes.len() + n * item, 0);
        bytes
    }

    #[test]
    fn an_unsupported_dtype_is_named_before_the_size_is_checked() {
        for (descr, item) in [("<i2", 2), ("|b1", 1), ("<f2", 2)] {
            let e = read_npy("x.npy", &npy_of(descr, item, 100), None, Some(1.0), None)
                .unwrap_err()
                .to_string();
            assert_eq!(
                e,
                format!(
                    "x.npy: dtype '{descr}' is not supported (float32 or float64, little-endian)"
                )
            );
        }
    }

    #[test]
    fn a_dataset_rate_that_is_not_positive_is_refused_like_a_bad_fs() {
        let bytes = npy_f32(&[4], &[1.0, 2.0, 3.0, 4.0], npyz::Order::C);
        for rate in [-20000.0, 0.0] {
            let info = DatasetInfo {
                sample_rate_hz: rate,
                channels: vec!["sensor.ay".into()],
                path: "d/dataset.json".into(),
            };
            let e = read_npy("x.npy", &bytes, None, None, Some(&info))
                .unwrap_err()
                .to_string();
            assert!(
                e.starts_with(&format!("d/dataset.json: sample_rate_hz = {rate} is not")),
                "{e}"
            );
        }
    }

    #[test]
    fn a_header_claiming_more_data_than_the_file_holds_is_an_error_not_an_allocation() {
        let mut bytes = npy_f32(&[4], &[1.0, 2.0, 3.0, 4.0], npyz::Order::C);
        // claim 10^12 samples in the header's padding, keeping its length
        let at = bytes.windows(2).position(|w| w == b"(4").unwrap();
        let claim = b"(1000000000000";
        bytes.splice(at..at + 2, claim.iter().copied());
        // the header ends in spaces and a newline: drop as many spaces as were added
        let end = bytes.iter().rposition(|&b| b == b'\n').unwrap();
        bytes.drain(end - (claim.len() - 2)..end);
        let e = read_npy("x.npy", &bytes, None, Some(1.0), None).unwrap_err();
        assert_eq!(
            e.to_string(),
            "x.npy: the header's shape [1000000000000] needs more data than the file holds"
        );
    }
}
