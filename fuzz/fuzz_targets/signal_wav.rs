//! The WAV path of the signal reader (`read_signal_bytes`, which reads a RIFF/WAVE buffer as WAV)
//! on arbitrary input with several option sets (channel numbers in and out of range, a given
//! sampling rate): Ok or a clean one-line Err, never a panic and no allocation the file cannot
//! back; an Ok signal has at least two samples, all finite, and a positive finite sampling rate.

#![no_main]

use bearing_fmu::analysis::io::read_signal_bytes;
use bearing_fmu_fuzz::signal::{check_error, check_signal, option_sets};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    for opts in option_sets() {
        match read_signal_bytes("fuzz.wav", data.to_vec(), &opts) {
            Ok(sig) => check_signal(&sig, &opts),
            Err(e) => check_error(&e),
        }
    }
});
