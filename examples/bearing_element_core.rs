//! Drives the BearingElement physics core directly (no FMI) with a prescribed journal motion and
//! writes its outputs as CSV, on the communication grid t_k = k·h that FMI hosts use. The fmpy
//! test compares the BearingElement FMU against it.
//!
//! ```text
//! cargo run --release --example bearing_element_core -- MOTION.csv OUT.csv [NAME=VALUE ...]
//! ```
//! MOTION.csv: a header `time,` + BearingElement input names, one row per communication point
//! (row k is held over [t_k, t_k+1]); `time` must be k·h for a constant h. NAME=VALUE sets
//! parameters. OUT.csv: `time,` + every BearingElement output, one row per communication point.

use bearing_fmu::model::variables::{self, Access, Causality};
use bearing_fmu::model::{ModelKind, Simulation, Values};
use std::fmt::Write as _;

const KIND: ModelKind = ModelKind::BearingElement;

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [motion, out, sets @ ..] = args.as_slice() else {
        return Err("usage: bearing_element_core MOTION.csv OUT.csv [NAME=VALUE ...]".into());
    };
    let mut values = Values::default();
    for item in sets {
        let (name, value) = item
            .split_once('=')
            .ok_or_else(|| format!("'{item}' is not NAME=VALUE"))?;
        variables::assign(KIND, &mut values, name, value)?;
    }
    let text = std::fs::read_to_string(motion).map_err(|e| format!("{motion}: {e}"))?;
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header: Vec<&str> = lines
        .next()
        .ok_or("empty motion table")?
        .split(',')
        .collect();
    if header.first() != Some(&"time") {
        return Err("the first column must be time".into());
    }
    let columns = header[1..]
        .iter()
        .map(|n| {
            variables::by_name(KIND, n)
                .filter(|v| v.causality == Causality::Input)
                .ok_or(format!("{n} is not an input"))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|c| c.trim().parse::<f64>().map_err(|e| format!("'{c}': {e}")))
                .collect::<Result<Vec<_>, _>>()
        })
        .collect::<Result<Vec<_>, _>>()?;
    if rows.len() < 2 {
        return Err("the motion table needs two rows or more".into());
    }
    let h = rows[1][0] - rows[0][0];
    let apply = |values: &mut Values, row: &[f64]| {
        for (var, &x) in columns.iter().zip(&row[1..]) {
            if let Access::Real { set: Some(set), .. } = var.access {
                set(values, x);
            }
        }
    };
    let outputs: Vec<_> = variables::model_variables(KIND)
        .filter(|v| v.causality == Causality::Output)
        .collect();
    let mut csv = String::from("time");
    for v in &outputs {
        write!(csv, ",{}", v.name).unwrap();
    }
    csv.push('\n');
    let mut record = |t: f64, sim: &Simulation, values: &mut Values| {
        values.outputs = sim.outputs(&values.inputs);
        write!(csv, "{t:?}").unwrap();
        for v in &outputs {
            match v.access {
                Access::Real { get, .. } => write!(csv, ",{:?}", get(values)).unwrap(),
                Access::Integer { get, .. } => write!(csv, ",{}", get(values)).unwrap(),
            }
        }
        csv.push('\n');
    };
    apply(&mut values, &rows[0]);
    let mut sim = Simulation::new(KIND, &values.params, &values.inputs, 0.0, None)
        .map_err(|e| e.to_string())?;
    record(0.0, &sim, &mut values);
    for (k, row) in rows.iter().enumerate() {
        apply(&mut values, row);
        let t_next = (k + 1) as f64 * h;
        sim.do_step(&values.inputs, t_next - sim.time())
            .map_err(|e| format!("step {k}: {e}"))?;
        record(t_next, &sim, &mut values);
    }
    std::fs::write(out, csv).map_err(|e| format!("{out}: {e}"))
}

fn main() {
    if let Err(e) = run() {
        eprintln!("bearing_element_core: {e}");
        std::process::exit(2);
    }
}
