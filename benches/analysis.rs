//! Speed of the analysis: CWT of 1 s at 51.2 kHz over 64 scales and the envelope spectrum of 10 s
//! at 51.2 kHz, against PyWavelets / NumPy / SciPy timed in the same run (benches/analysis_python.py
//! through $BEARING_PYTHON or ./venv/bin/python). Wall-clock medians.
//!
//! Run: `cargo bench --bench analysis` (add `-- --quick` for fewer repetitions).

use bearing_fmu::analysis::diagnose::{DiagnoseOptions, diagnose};
use bearing_fmu::analysis::envelope::{EnvelopeOptions, envelope_spectrum};
use bearing_fmu::analysis::wavelet::{CwtOptions, Wavelet, cwt, log_scales};
use bearing_fmu::bearing::geometry::BearingGeometry;
use std::process::Command;
use std::time::Instant;

fn noise(n: usize) -> Vec<f64> {
    let mut s = 0x9E3779B97F4A7C15u64;
    (0..n)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect()
}

fn median_time(reps: usize, mut f: impl FnMut()) -> f64 {
    f(); // warm-up: plans, page faults
    let mut t: Vec<f64> = (0..reps)
        .map(|_| {
            let t0 = Instant::now();
            f();
            t0.elapsed().as_secs_f64()
        })
        .collect();
    t.sort_by(|a, b| a.partial_cmp(b).unwrap());
    t[t.len() / 2]
}

/// CPU time of this process (all threads), seconds.
fn cpu_seconds() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes one timespec through a valid pointer.
    unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

fn median_cpu_time(reps: usize, mut f: impl FnMut()) -> f64 {
    f();
    let mut t: Vec<f64> = (0..reps)
        .map(|_| {
            let t0 = cpu_seconds();
            f();
            cpu_seconds() - t0
        })
        .collect();
    t.sort_by(|a, b| a.partial_cmp(b).unwrap());
    t[t.len() / 2]
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let reps = if quick { 3 } else { 11 };
    let fs = 51200.0;
    let x1 = noise(51200);
    let x10 = noise(512000);
    let scales = log_scales(2.0, 256.0, 64).unwrap();

    let morl = median_time(reps, || {
        std::hint::black_box(cwt(&x1, fs, Wavelet::Morl, &scales, &CwtOptions::default()).unwrap());
    });
    let sym12 = median_time(reps, || {
        std::hint::black_box(
            cwt(&x1, fs, Wavelet::Sym12, &scales, &CwtOptions::default()).unwrap(),
        );
    });
    let band_opts = EnvelopeOptions {
        band: Some((2000.0, 8000.0)),
        ..Default::default()
    };
    let env = median_time(reps, || {
        std::hint::black_box(envelope_spectrum(&x10, fs, &band_opts).unwrap());
    });
    // A new thread has no cached FFT plans: the cost of a first call, as in a one-shot CLI run.
    let env_cold = {
        let (x, o) = (x10.clone(), band_opts.clone());
        std::thread::spawn(move || {
            let t0 = Instant::now();
            std::hint::black_box(envelope_spectrum(&x, fs, &o).unwrap());
            t0.elapsed().as_secs_f64()
        })
        .join()
        .unwrap()
    };
    let env_k = median_time(reps, || {
        std::hint::black_box(envelope_spectrum(&x10, fs, &EnvelopeOptions::default()).unwrap());
    });

    // `diagnose` on 10 s at 51.2 kHz: noise with impacts at BPFO ringing 6 kHz (so that a
    // family is found and every step runs), CPU time of the process (one thread).
    let g = BearingGeometry::CHAPTER_1204;
    let bpfo = g.defect_frequencies(25.0).bpfo;
    let mut xd = x10.clone();
    let period = fs / bpfo;
    let mut t0 = 0.0;
    while (t0 as usize) < xd.len() {
        for i in 0..200usize {
            let j = t0 as usize + i;
            if j >= xd.len() {
                break;
            }
            let t = i as f64 / fs;
            xd[j] += 2.0 * (-1500.0 * t).exp() * (2.0 * std::f64::consts::PI * 6000.0 * t).sin();
        }
        t0 += period;
    }
    let diag_cpu = median_cpu_time(reps, || {
        std::hint::black_box(diagnose(&xd, fs, &g, 25.0, &DiagnoseOptions::default()).unwrap());
    });

    let python = std::env::var("BEARING_PYTHON")
        .unwrap_or_else(|_| concat!(env!("CARGO_MANIFEST_DIR"), "/venv/bin/python").to_string());
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/benches/analysis_python.py");
    let py = Command::new(&python)
        .arg(script)
        .arg(if quick { "3" } else { "7" })
        .output();
    let py: Option<serde_json::Value> = match py {
        Ok(o) if o.status.success() => serde_json::from_slice(&o.stdout).ok(),
        Ok(o) => {
            eprintln!(
                "python benchmark failed: {}",
                String::from_utf8_lossy(&o.stderr)
            );
            None
        }
        Err(e) => {
            eprintln!("python benchmark not run ({python}: {e})");
            None
        }
    };
    let get = |k: &str| py.as_ref().and_then(|v| v[k].as_f64());
    let ratio = |py_s: Option<f64>, ours: f64| {
        py_s.map_or("n/a".to_string(), |p| format!("{:.1}x", p / ours))
    };
    let ms = |s: f64| format!("{:.1} ms", s * 1e3);
    let pyms = |s: Option<f64>| s.map_or("n/a".to_string(), ms);

    println!("| task | bearing (Rust) | Python | Python / Rust |");
    println!("|---|---|---|---|");
    println!(
        "| CWT morl, 51200 samples, 64 scales 2..256 | {} | {} (pywt.cwt method='fft') | {} |",
        ms(morl),
        pyms(get("cwt_morl_pywt_fft_s")),
        ratio(get("cwt_morl_pywt_fft_s"), morl)
    );
    println!(
        "| CWT sym12, same grid | {} | {} (pywt's fft code path, NumPy) | {} |",
        ms(sym12),
        pyms(get("cwt_sym12_numpy_fft_s")),
        ratio(get("cwt_sym12_numpy_fft_s"), sym12)
    );
    println!(
        "| envelope spectrum, 512000 samples, band 2-8 kHz | {} | {} (NumPy, same algorithm) | {} |",
        ms(env),
        pyms(get("envelope_fft_band_numpy_s")),
        ratio(get("envelope_fft_band_numpy_s"), env)
    );
    println!(
        "| envelope spectrum, same, first call (FFT plans not cached yet) | {} | | |",
        ms(env_cold)
    );
    println!(
        "| envelope spectrum, 512000 samples, kurtogram band | {} | {} (scipy.signal.hilbert, no band) | {} |",
        ms(env_k),
        pyms(get("envelope_scipy_hilbert_s")),
        ratio(get("envelope_scipy_hilbert_s"), env_k)
    );
    println!(
        "| diagnose, 512000 samples (10 s at 51.2 kHz), default options | {} CPU | | |",
        ms(diag_cpu)
    );
    if let Some(v) = &py {
        println!(
            "\nPython: numpy {}, scipy {}, pywt {}",
            v["numpy"], v["scipy"], v["pywt"]
        );
    }
}
