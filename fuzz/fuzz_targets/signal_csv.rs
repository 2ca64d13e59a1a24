//! The CSV reader (`read_csv_text`, and `read_signal_bytes` on the raw bytes, which adds the
//! UTF-8 check and the minimum length) on arbitrary input with several option sets: Ok or a clean
//! one-line Err, never a panic; an Ok signal has samples, all finite, and a positive finite
//! sampling rate.

#![no_main]

use bearing_fmu::analysis::io::{ReadOptions, read_csv_text, read_signal_bytes};
use bearing_fmu_fuzz::signal::{check_error, check_signal, option_sets};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    for opts in option_sets() {
        match read_csv_text("fuzz.csv", &text, &opts) {
            Ok(sig) => check_signal(
                &sig,
                &ReadOptions {
                    min_samples: 1,
                    ..opts.clone()
                },
            ),
            Err(e) => check_error(&e),
        }
        match read_signal_bytes("fuzz.csv", data.to_vec(), &opts) {
            Ok(sig) => check_signal(&sig, &opts),
            Err(e) => check_error(&e),
        }
    }
});
