//! Runs RollingBearing the way an FMI host does: inputs held over each communication step,
//! one `do_step` per output sample. The CLI's `simulate` and the case study use it.

use super::params::Inputs;
use super::simulation::Simulation;
use super::variables::{self, Access, ModelKind, Values};
use std::f64::consts::TAU;

/// Shaft-speed shorthand of `--speed-profile`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpeedProfile {
    /// No profile: `shaft.speed` is whatever the parameters and the input table say.
    Constant,
    /// Linear from f0 to f1 (Hz) over `duration_s`, then held at f1.
    Ramp {
        /// The shaft frequency at t = 0 (Hz).
        f0_hz: f64,
        /// The shaft frequency from `duration_s` on (Hz).
        f1_hz: f64,
        /// The ramp's length (s), > 0.
        duration_s: f64,
    },
}

impl SpeedProfile {
    /// Parses `constant` or `ramp:F0_HZ:F1_HZ:T_S`; the error is the CLI's one-line message.
    pub fn parse(text: &str) -> Result<SpeedProfile, String> {
        if text == "constant" {
            return Ok(SpeedProfile::Constant);
        }
        let bad = || {
            format!(
                "--speed-profile '{text}' is invalid: use constant or ramp:F0_HZ:F1_HZ:T_S (T_S > 0)"
            )
        };
        let rest = text.strip_prefix("ramp:").ok_or_else(bad)?;
        let v: Vec<f64> = rest
            .split(':')
            .map(|x| x.parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|_| bad())?;
        match v[..] {
            [f0, f1, t] if f0.is_finite() && f1.is_finite() && t.is_finite() && t > 0.0 => {
                Ok(SpeedProfile::Ramp {
                    f0_hz: f0,
                    f1_hz: f1,
                    duration_s: t,
                })
            }
            _ => Err(bad()),
        }
    }

    /// Shaft speed (rad/s) at time t, or None to keep the configured value.
    fn at(&self, t: f64) -> Option<f64> {
        match *self {
            SpeedProfile::Constant => None,
            SpeedProfile::Ramp {
                f0_hz,
                f1_hz,
                duration_s,
            } => Some(TAU * (f0_hz + (f1_hz - f0_hz) * (t / duration_s).min(1.0))),
        }
    }
}

/// A table of input values, each row held until the next (as an FMI host holds inputs).
#[derive(Clone, Default)]
pub struct InputTable {
    /// Value-setters of the table's columns, in column order.
    pub columns: Vec<&'static variables::Variable>,
    /// (time, values) rows sorted by time.
    pub rows: Vec<(f64, Vec<f64>)>,
}

impl InputTable {
    /// Parses CSV text with a header `time,NAME,...` of RollingBearing inputs.
    pub fn parse_csv(text: &str, source: &str) -> Result<InputTable, String> {
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty());
        let (_, header) = lines
            .next()
            .ok_or_else(|| format!("{source}: empty input table"))?;
        let names: Vec<&str> = header.split(',').map(str::trim).collect();
        if names.first() != Some(&"time") {
            return Err(format!("{source}:1: the first column must be 'time'"));
        }
        let mut columns = Vec::new();
        for name in &names[1..] {
            let v = variables::by_name(ModelKind::RollingBearing, name)
                .filter(|v| v.causality == variables::Causality::Input)
                .ok_or_else(|| format!("{source}:1: '{name}' is not an input of RollingBearing (inputs: shaft.speed, load.x, load.y)"))?;
            columns.push(v);
        }
        let mut rows: Vec<(f64, Vec<f64>)> = Vec::new();
        for (i, line) in lines {
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            if cells.len() != names.len() {
                return Err(format!(
                    "{source}:{}: {} cells, the header has {}",
                    i + 1,
                    cells.len(),
                    names.len()
                ));
            }
            let nums: Vec<f64> = cells
                .iter()
                .map(|c| {
                    c.parse::<f64>()
                        .ok()
                        .filter(|x| x.is_finite())
                        .ok_or_else(|| format!("{source}:{}: '{c}' is not a finite number", i + 1))
                })
                .collect::<Result<_, _>>()?;
            if let Some((t_prev, _)) = rows.last()
                && nums[0] < *t_prev
            {
                return Err(format!(
                    "{source}:{}: time {} goes backwards",
                    i + 1,
                    nums[0]
                ));
            }
            rows.push((nums[0], nums[1..].to_vec()));
        }
        if rows.is_empty() {
            return Err(format!(
                "{source}: the input table has a header but no rows"
            ));
        }
        Ok(InputTable { columns, rows })
    }

    /// Applies the last row whose time is ≤ t (within a relative 1e-9 of a step, so that a row
    /// written at a communication time is taken at that step).
    fn apply(&self, t: f64, tol: f64, inputs: &mut Values) {
        let idx = self.rows.partition_point(|(tr, _)| *tr <= t + tol);
        if idx == 0 {
            return;
        }
        for (var, &x) in self.columns.iter().zip(&self.rows[idx - 1].1) {
            if let Access::Real { set: Some(set), .. } = var.access {
                set(inputs, x);
            }
        }
    }
}

/// What to run: parameters and starting inputs, how long, how finely, and the input schedule.
#[derive(Clone)]
pub struct RunSpec {
    /// Parameters and the inputs at t = 0 (before the table and the profile).
    pub values: Values,
    /// How long to simulate (s, `--duration`).
    pub duration_s: f64,
    /// Communication steps per second, one output sample each (Hz, `--sample-rate`).
    pub sample_rate_hz: f64,
    /// `--input`: inputs held from each row's time.
    pub input_table: Option<InputTable>,
    /// `--speed-profile`: overrides `shaft.speed` when it is a ramp.
    pub speed_profile: SpeedProfile,
}

impl RunSpec {
    /// The number of steps (and samples after t = 0): duration × rate, rounded.
    pub fn samples(&self) -> u64 {
        (self.duration_s * self.sample_rate_hz).round() as u64
    }

    /// The inputs held over the step that starts at sample k.
    pub fn inputs_at(&self, k: u64, base: &Values) -> Inputs {
        let t = k as f64 / self.sample_rate_hz;
        let mut v = base.clone();
        if let Some(table) = &self.input_table {
            table.apply(t, 1e-9 / self.sample_rate_hz, &mut v);
        }
        if let Some(w) = self.speed_profile.at(t) {
            v.inputs.shaft_speed_rad_s = w;
        }
        v.inputs
    }

    /// Runs RollingBearing; `sample(k, time, sim, inputs)` is called at t = 0 and after every step.
    pub fn run<E: From<String>>(
        &self,
        mut sample: impl FnMut(u64, f64, &Simulation, &Inputs) -> Result<(), E>,
    ) -> Result<Simulation, E> {
        if !(self.duration_s.is_finite() && self.duration_s > 0.0) {
            return Err(E::from(format!(
                "--duration {} is invalid: must be > 0",
                self.duration_s
            )));
        }
        if !(self.sample_rate_hz.is_finite() && self.sample_rate_hz > 0.0) {
            return Err(E::from(format!(
                "--sample-rate {} is invalid: must be > 0",
                self.sample_rate_hz
            )));
        }
        let h = 1.0 / self.sample_rate_hz;
        let mut inputs = self.inputs_at(0, &self.values);
        let mut sim = Simulation::new(
            ModelKind::RollingBearing,
            &self.values.params,
            &inputs,
            0.0,
            None,
        )
        .map_err(|e| E::from(e.to_string()))?;
        sample(0, 0.0, &sim, &inputs)?;
        for k in 0..self.samples() {
            inputs = self.inputs_at(k, &self.values);
            // Step onto the grid t_k = k·h that FMI hosts use (fmpy: start + k·h), not onto a
            // running sum of h: the FMU driven by such a host then gives the same bits.
            let t_next = (k + 1) as f64 * h;
            sim.do_step(&inputs, t_next - sim.time())
                .map_err(|e| E::from(format!("at t = {}: {e}", sim.time())))?;
            sample(k + 1, (k + 1) as f64 / self.sample_rate_hz, &sim, &inputs)?;
        }
        Ok(sim)
    }
}
