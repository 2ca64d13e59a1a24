//! Packages the FMUs: builds the bearing-fmu cdylib and writes `target/fmu/RollingBearing.fmu` and
//! `target/fmu/BearingElement.fmu` (modelDescription.xml, binaries/linux64/<id>.so,
//! documentation/index.html), reproducibly (fixed order, timestamps and permissions).
//!
//! ```text
//! cargo run --release -p fmu_build                      # release cdylib, both FMUs
//! cargo run -p fmu_build -- --profile dev               # debug cdylib (quicker to build)
//! cargo run -p fmu_build -- --write-generated           # refresh modelDescription/*.xml and include/bearing_fmu.h
//! ```

use bearing_fmu::fmi2::{GENERATED_HEADER, documentation, model_description};
use bearing_fmu::model::ModelKind;
use std::fs;
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

const USAGE: &str = "usage: fmu_build [--profile release|dev] | --write-generated";

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu_build lives in the workspace")
        .to_path_buf()
}

/// The generated files that are checked in: (path relative to the repository, content).
fn generated_files() -> Result<Vec<(String, String)>, String> {
    let mut files = vec![(
        "include/bearing_fmu.h".to_string(),
        GENERATED_HEADER.to_string(),
    )];
    for kind in ModelKind::ALL {
        files.push((
            model_description::checked_in_path(kind),
            model_description::to_xml(kind)?,
        ));
    }
    Ok(files)
}

fn write_generated() -> Result<(), String> {
    let root = repo_root();
    for (rel, content) in generated_files()? {
        let path = root.join(&rel);
        if let Some(dir) = path.parent() {
            fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        let old = fs::read_to_string(&path).ok();
        if old.as_deref() != Some(content.as_str()) {
            fs::write(&path, &content).map_err(|e| format!("{}: {e}", path.display()))?;
            println!("wrote {rel}");
        } else {
            println!("unchanged {rel}");
        }
    }
    Ok(())
}

/// Builds the cdylib with cargo and returns its path (from cargo's JSON messages).
fn build_cdylib(profile: &str) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let mut cmd = Command::new(cargo);
    // The whole workspace, as scripts/test.sh builds it: selecting only the library would give
    // it another fingerprint and rebuild it on every alternation.
    cmd.current_dir(repo_root()).args([
        "build",
        "--workspace",
        "--message-format=json-render-diagnostics",
    ]);
    match profile {
        "release" => {
            cmd.arg("--release");
        }
        "dev" => {}
        other => {
            return Err(format!(
                "unknown profile {other:?}: release or dev\n{USAGE}"
            ));
        }
    }
    let mut child = cmd
        .stdout(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    let mut found = None;
    let stdout = child.stdout.take().ok_or("no cargo output")?;
    for line in BufReader::new(stdout).lines() {
        let line = line.map_err(|e| e.to_string())?;
        let Ok(msg) = serde_json::from_str::<serde_json::Value>(&line) else {
            continue;
        };
        if msg["reason"] == "compiler-artifact"
            && msg["target"]["name"] == "bearing_fmu"
            && let Some(files) = msg["filenames"].as_array()
        {
            found = files
                .iter()
                .filter_map(|f| f.as_str())
                .find(|f| f.ends_with(".so"))
                .map(PathBuf::from);
        }
    }
    let status = child.wait().map_err(|e| e.to_string())?;
    if !status.success() {
        return Err(format!("cargo build of the cdylib failed ({status})"));
    }
    found.ok_or_else(|| "cargo built no bearing_fmu .so".to_string())
}

fn write_fmu(path: &Path, kind: ModelKind, library: &[u8]) -> Result<(), String> {
    let id = kind.identifier();
    let entries: [(String, Vec<u8>, u32); 3] = [
        (
            "modelDescription.xml".to_string(),
            model_description::to_xml(kind)?.into_bytes(),
            0o644,
        ),
        (format!("binaries/linux64/{id}.so"), library.to_vec(), 0o755),
        (
            "documentation/index.html".to_string(),
            documentation::index_html(kind).into_bytes(),
            0o644,
        ),
    ];
    let tmp = path.with_extension("fmu.tmp");
    let file = fs::File::create(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    let mut zip = ZipWriter::new(file);
    for (name, data, mode) in entries {
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(DateTime::default())
            .unix_permissions(mode);
        zip.start_file(name.as_str(), options)
            .map_err(|e| format!("{name}: {e}"))?;
        zip.write_all(&data).map_err(|e| format!("{name}: {e}"))?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", tmp.display()))?;
    fs::rename(&tmp, path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(())
}

fn package(profile: &str) -> Result<(), String> {
    let so = build_cdylib(profile)?;
    let library = fs::read(&so).map_err(|e| format!("{}: {e}", so.display()))?;
    // <target>/<profile>/libbearing_fmu.so → <target>/fmu
    let target = so
        .parent()
        .and_then(Path::parent)
        .ok_or("unexpected cdylib location")?;
    let out = target.join("fmu");
    fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    for kind in ModelKind::ALL {
        let path = out.join(format!("{}.fmu", kind.identifier()));
        write_fmu(&path, kind, &library)?;
        println!("wrote {} (from {})", path.display(), so.display());
    }
    Ok(())
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .as_slice()
    {
        [] => package("release"),
        ["--profile", p] => package(p),
        ["--write-generated"] => write_generated(),
        ["--help" | "-h"] => {
            println!("{USAGE}");
            Ok(())
        }
        _ => Err(USAGE.to_string()),
    }
}

fn main() {
    if let Err(e) = run() {
        eprintln!("fmu_build: {e}");
        std::process::exit(2);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn packaging_is_reproducible_and_complete() {
        let dir = std::env::temp_dir().join(format!("fmu_build_test_{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let library = b"not really a shared object".to_vec();
        let (a, b) = (dir.join("a.fmu"), dir.join("b.fmu"));
        write_fmu(&a, ModelKind::BearingElement, &library).unwrap();
        std::thread::sleep(std::time::Duration::from_millis(1100));
        write_fmu(&b, ModelKind::BearingElement, &library).unwrap();
        let (bytes_a, bytes_b) = (fs::read(&a).unwrap(), fs::read(&b).unwrap());
        assert_eq!(bytes_a, bytes_b, "two builds differ");
        let mut zip = zip::ZipArchive::new(fs::File::open(&a).unwrap()).unwrap();
        let names: Vec<String> = (0..zip.len())
            .map(|i| zip.by_index(i).unwrap().name().unwrap().to_string())
            .collect();
        assert_eq!(
            names,
            [
                "modelDescription.xml",
                "binaries/linux64/BearingElement.so",
                "documentation/index.html"
            ]
        );
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn generated_files_cover_the_header_and_both_model_descriptions() {
        let files = generated_files().unwrap();
        let paths: Vec<&str> = files.iter().map(|(p, _)| p.as_str()).collect();
        assert_eq!(
            paths,
            [
                "include/bearing_fmu.h",
                "modelDescription/RollingBearing.xml",
                "modelDescription/BearingElement.xml"
            ]
        );
    }
}
