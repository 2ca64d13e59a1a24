//! The dataset folder a sweep writes, and how a run becomes complete in it.
//!
//! ```text
//! DIR/plan.toml                the plan, byte for byte (a DIR holding another plan is refused)
//! DIR/signals/run-000123.npy   run 123's signals: a (samples, channels) array, C order
//! DIR/runs/run-000123.json     run 123's row: written after its signal is in place
//! DIR/runs.csv                 the run table, one row per run, by run id
//! DIR/dataset.json             channels, dtype, sample rate, counts (for loaders)
//! DIR/README.md                the dataset card
//! ```
//! Every file is written to a hidden temporary and renamed into place ([`Output`]), so a
//! reader never sees half a file; a run is complete exactly when its row exists, and the row is
//! renamed only after the signal is synced and renamed. The three table files are written once
//! every run is complete, from the rows alone, so they depend only on the plan.

use super::error::SweepError;
use super::plan::{CASE, Plan, Run};
use crate::atomic_file::{Output, commit_all};
use crate::model::variables::{self, Access, FAULT_LOCATION, ModelKind};
use std::collections::BTreeMap;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The version every row and the card name (the bits of a run are promised for it).
pub const TOOL_VERSION: &str = concat!("bearing-fmu ", env!("CARGO_PKG_VERSION"));

/// The table columns before the varied parameters (values in the variable table's units).
const LEADING: [&str; 14] = [
    "run_id",
    "point",
    "draw",
    "repeat",
    "label",
    "fault.width",
    "fault.depth",
    "shaft.speed",
    "shaft_speed_hz",
    "load.x",
    "load.y",
    "sensor.noise_rms",
    "slip.seed",
    "sensor.noise_seed",
];
/// The table columns after them.
const TRAILING: [&str; 5] = ["status", "signal", "samples", "sample_rate", "tool_version"];

/// A row: column name → cell text.
pub type Row = BTreeMap<String, String>;

/// A dataset folder, opened for one plan.
pub struct Dataset {
    /// The folder.
    pub dir: PathBuf,
}

fn io(path: &Path, e: std::io::Error) -> SweepError {
    SweepError::Dataset(format!("{}: {e}", path.display()))
}

/// The file name of run `id` (six digits and more as needed, so names sort by id up to 10^6).
pub fn run_name(id: u64) -> String {
    format!("run-{id:06}")
}

/// A number at round-trip precision, as the CLI's CSV files write it.
fn cell(x: f64) -> String {
    let mut buf = ryu::Buffer::new();
    if x.is_finite() {
        buf.format_finite(x).to_string()
    } else {
        x.to_string()
    }
}

/// The fault's label: the FaultLocation item name, with `none` called `healthy`.
pub fn label(fault_location: i32) -> &'static str {
    match FAULT_LOCATION
        .items
        .iter()
        .find(|(v, _, _)| *v == fault_location)
    {
        Some((0, _, _)) | None => "healthy",
        Some((_, name, _)) => name,
    }
}

impl Dataset {
    /// Opens (creating) DIR for `plan`: writes `plan.toml`, or checks that the one there is
    /// this plan byte for byte.
    pub fn open(dir: &Path, plan: &Plan) -> Result<Dataset, SweepError> {
        for d in [dir.to_path_buf(), dir.join("signals"), dir.join("runs")] {
            fs::create_dir_all(&d).map_err(|e| io(&d, e))?;
        }
        let plan_path = dir.join("plan.toml");
        match fs::read(&plan_path) {
            Ok(bytes) if bytes == plan.text.as_bytes() => {}
            Ok(_) => {
                return Err(SweepError::Dataset(format!(
                    "{}: the folder holds another plan (its plan.toml differs from this one); give a new --out, or delete the folder to start over",
                    dir.display()
                )));
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                let mut out =
                    Output::create(&plan_path).map_err(|e| SweepError::Dataset(e.to_string()))?;
                out.writer()
                    .write_all(plan.text.as_bytes())
                    .map_err(|e| io(&plan_path, e))?;
                out.commit()
                    .map_err(|e| SweepError::Dataset(e.to_string()))?;
            }
            Err(e) => return Err(io(&plan_path, e)),
        }
        Ok(Dataset {
            dir: dir.to_path_buf(),
        })
    }

    /// `signals/run-NNNNNN.npy` of run `id`.
    pub fn signal_path(&self, id: u64) -> PathBuf {
        self.dir
            .join("signals")
            .join(format!("{}.npy", run_name(id)))
    }

    /// `runs/run-NNNNNN.json` of run `id`.
    pub fn row_path(&self, id: u64) -> PathBuf {
        self.dir.join("runs").join(format!("{}.json", run_name(id)))
    }

    /// A run is complete when its row is in place (the row is written after the signal).
    pub fn is_complete(&self, id: u64) -> bool {
        self.row_path(id).is_file()
    }

    /// Moves the signal into place and makes it durable before the row can name it: the
    /// signal is synced by commit, and the folder's entry is synced here, so that after a
    /// power cut a row never outlives its signal.
    pub fn commit_signal(&self, out: Output) -> Result<(), SweepError> {
        out.commit()
            .map_err(|e| SweepError::Dataset(e.to_string()))?;
        let dir = self.dir.join("signals");
        fs::File::open(&dir)
            .and_then(|d| d.sync_all())
            .map_err(|e| io(&dir, e))
    }

    /// Writes run `id`'s row, marking it complete.
    pub fn write_row(&self, id: u64, row: &Row) -> Result<(), SweepError> {
        let path = self.row_path(id);
        let mut out = Output::create(&path).map_err(|e| SweepError::Dataset(e.to_string()))?;
        let text = serde_json::to_string_pretty(row).expect("a map of strings serializes");
        out.writer()
            .write_all(text.as_bytes())
            .and_then(|_| out.writer().write_all(b"\n"))
            .map_err(|e| io(&path, e))?;
        out.commit().map_err(|e| SweepError::Dataset(e.to_string()))
    }

    fn read_row(&self, id: u64) -> Result<Row, SweepError> {
        let path = self.row_path(id);
        let text = fs::read_to_string(&path).map_err(|e| io(&path, e))?;
        serde_json::from_str(&text)
            .map_err(|e| SweepError::Dataset(format!("{}: not a run row: {e}", path.display())))
    }

    /// Writes runs.csv, dataset.json and README.md from the rows, when every run is complete;
    /// a file whose bytes would not change is left alone. Removes temporaries left by killed
    /// processes (hidden `.run-*` files), which no reader ever takes for data.
    pub fn write_table(&self, plan: &Plan) -> Result<(), SweepError> {
        let total = plan.run_count();
        let missing: Vec<u64> = (0..total).filter(|&id| !self.is_complete(id)).collect();
        if !missing.is_empty() {
            return Err(SweepError::Dataset(format!(
                "{}: {} of {total} runs are not complete ({}); run the same sweep again to finish them",
                self.dir.display(),
                missing.len(),
                ids_text(&missing)
            )));
        }
        let columns = columns(plan);
        let mut csv = csv::WriterBuilder::new()
            .terminator(csv::Terminator::Any(b'\n'))
            .from_writer(Vec::new());
        csv.write_record(&columns)
            .map_err(|e| SweepError::Dataset(format!("runs.csv: {e}")))?;
        let mut counts: BTreeMap<String, (u64, u64)> = BTreeMap::new();
        let mut cases: BTreeMap<String, u64> = BTreeMap::new();
        let mut ranges: BTreeMap<String, (f64, f64)> = BTreeMap::new();
        for id in 0..total {
            let row = self.read_row(id)?;
            let get = |c: &str| row.get(c).map(String::as_str).unwrap_or("");
            let ok = get("status") == "ok";
            let entry = counts.entry(get("label").to_string()).or_default();
            entry.0 += u64::from(ok);
            entry.1 += u64::from(!ok);
            if !get(CASE).is_empty() {
                *cases.entry(get(CASE).to_string()).or_default() += 1;
            }
            for v in &plan.vary {
                if let Ok(x) = get(&v.name).parse::<f64>() {
                    let r = ranges.entry(v.name.clone()).or_insert((x, x));
                    r.0 = r.0.min(x);
                    r.1 = r.1.max(x);
                }
            }
            csv.write_record(columns.iter().map(|c| get(c)))
                .map_err(|e| SweepError::Dataset(format!("runs.csv: {e}")))?;
        }
        let table = csv
            .into_inner()
            .map_err(|e| SweepError::Dataset(format!("runs.csv: {e}")))?;
        let card = super::card::dataset_card(plan, &counts, &cases, &ranges);
        let meta = super::card::dataset_json(plan, &counts);
        let mut outputs = Vec::new();
        for (name, bytes) in [
            ("runs.csv", table),
            ("dataset.json", meta.into_bytes()),
            ("README.md", card.into_bytes()),
        ] {
            let path = self.dir.join(name);
            if fs::read(&path).is_ok_and(|old| old == bytes) {
                continue;
            }
            let mut out = Output::create(&path).map_err(|e| SweepError::Dataset(e.to_string()))?;
            out.writer().write_all(&bytes).map_err(|e| io(&path, e))?;
            outputs.push(out);
        }
        commit_all(outputs).map_err(|e| SweepError::Dataset(e.to_string()))?;
        self.remove_stale_temporaries();
        Ok(())
    }

    fn remove_stale_temporaries(&self) {
        for sub in ["signals", "runs"] {
            let Ok(entries) = fs::read_dir(self.dir.join(sub)) else {
                continue;
            };
            for e in entries.flatten() {
                let name = e.file_name();
                let name = name.to_string_lossy();
                if name.starts_with(".run-") && name.contains(".partial-") {
                    let _ = fs::remove_file(e.path());
                }
            }
        }
    }
}

/// Bytes free for an unprivileged user on the file system of `dir`, where the platform says.
#[cfg(unix)]
pub fn free_bytes(dir: &Path) -> Option<u64> {
    use std::os::unix::ffi::OsStrExt;
    let c = std::ffi::CString::new(dir.as_os_str().as_bytes()).ok()?;
    // SAFETY: statvfs fills the zeroed struct we own from a NUL-terminated path.
    let mut st: libc::statvfs = unsafe { std::mem::zeroed() };
    // SAFETY: as above; `c` lives for the call.
    if unsafe { libc::statvfs(c.as_ptr(), &mut st) } != 0 {
        return None;
    }
    Some((st.f_bavail as u64).saturating_mul(st.f_frsize as u64))
}

/// Bytes free on the file system of `dir`: not known off Unix (the space check is skipped).
#[cfg(not(unix))]
pub fn free_bytes(_: &Path) -> Option<u64> {
    None
}

/// Bytes a run's files take: the signal's data and header, and its row (about 1 KB).
pub fn bytes_per_run(plan: &Plan) -> u64 {
    plan.samples() * plan.outputs.len() as u64 * plan.dtype.bytes() + 128 + 1024
}

/// The table's columns for this plan: the leading ones, `case` when the plan names cases, the
/// other varied parameters in plan order, the trailing ones.
pub fn columns(plan: &Plan) -> Vec<String> {
    let mut cols: Vec<String> = LEADING.iter().map(|s| s.to_string()).collect();
    if plan.case.is_some() || plan.vary.iter().any(|v| v.name == CASE) {
        cols.push(CASE.to_string());
    }
    for v in &plan.vary {
        if !cols.contains(&v.name) {
            cols.push(v.name.clone());
        }
    }
    cols.extend(TRAILING.iter().map(|s| s.to_string()));
    cols
}

/// A variable's value in the run, in its table unit, as a cell (integers as integers).
fn value_of(run: &Run, name: &str) -> Option<String> {
    let var = variables::by_name(ModelKind::RollingBearing, name)?;
    Some(match var.access {
        Access::Real { get, .. } => cell(get(&run.spec.values)),
        Access::Integer { get, .. } => get(&run.spec.values).to_string(),
    })
}

/// The shaft speed in Hz for the table's convenience column, to 12 significant digits: a
/// speed given as 30Hz is stored as 188.49555921538757 rad/s, which divides back to
/// 29.999999999999996 Hz; `shaft.speed` keeps the exact value.
fn hz_cell(rad_per_s: f64) -> String {
    let hz = rad_per_s / std::f64::consts::TAU;
    let rounded: f64 = format!("{hz:.11e}")
        .parse()
        .expect("a formatted float parses");
    cell(rounded)
}

/// Run `run`'s row; `failure` is the simulation's error when it did not finish.
pub fn row(plan: &Plan, run: &Run, failure: Option<&str>) -> Row {
    let mut row = Row::new();
    let p = &run.spec.values.params;
    let i = run.index;
    let mut put = |k: &str, v: String| {
        row.insert(k.to_string(), v);
    };
    put("run_id", i.run_id.to_string());
    put("point", i.point.to_string());
    put("draw", i.draw.to_string());
    put("repeat", i.repeat.to_string());
    put("label", label(p.fault_location).to_string());
    let faulty = p.fault_location != 0;
    for name in ["fault.width", "fault.depth"] {
        let v = value_of(run, name).filter(|_| faulty);
        put(name, v.unwrap_or_default());
    }
    let speed = run.spec.values.inputs.shaft_speed_rad_s;
    put("shaft_speed_hz", hz_cell(speed));
    for name in [
        "shaft.speed",
        "load.x",
        "load.y",
        "sensor.noise_rms",
        "slip.seed",
        "sensor.noise_seed",
    ] {
        put(name, value_of(run, name).unwrap_or_default());
    }
    if let Some(c) = &run.case {
        put(CASE, c.clone());
    }
    for v in &plan.vary {
        if v.name != CASE {
            put(&v.name, value_of(run, &v.name).unwrap_or_default());
        }
    }
    match failure {
        None => {
            put("status", "ok".into());
            put("signal", format!("signals/{}.npy", run_name(i.run_id)));
        }
        Some(e) => {
            // one line, so that the table stays one row per run even for a naive reader
            put(
                "status",
                format!("failed: {}", e.replace(['\n', '\r'], " ")),
            );
            put("signal", String::new());
        }
    }
    put("samples", plan.samples().to_string());
    put("sample_rate", cell(plan.sample_rate_hz));
    put("tool_version", TOOL_VERSION.into());
    row
}

/// Run ids as ranges: `0..3, 7, 9..12` (half-open, as `--runs` takes them), the first 20.
pub fn ids_text(ids: &[u64]) -> String {
    let mut parts = Vec::new();
    let mut k = 0;
    while k < ids.len() && parts.len() < 20 {
        let start = ids[k];
        let mut end = start + 1;
        while k + 1 < ids.len() && ids[k + 1] == end {
            k += 1;
            end += 1;
        }
        parts.push(if end == start + 1 {
            start.to_string()
        } else {
            format!("{start}..{end}")
        });
        k += 1;
    }
    if k < ids.len() {
        parts.push("...".into());
    }
    parts.join(",")
}
