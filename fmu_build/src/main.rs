//! Packages the FMUs: builds the bearing-fmu library for every platform (src/platforms.rs) and
//! writes `target/fmu/RollingBearing.fmu` and `target/fmu/BearingElement.fmu`
//! (modelDescription.xml, `binaries/<platform>/<id>.{so,dll,dylib}`, documentation/index.html),
//! reproducibly (fixed order, timestamps and permissions).
//!
//! ```text
//! bash scripts/setup-cross.sh                          # once: targets, zig, mingw-w64, wine, qemu
//! cargo run --release -p fmu_build                     # every platform, stripped, both FMUs
//! cargo run --release -p fmu_build -- --platforms linux64   # only some platforms
//! cargo run -p fmu_build -- --profile dev              # debug libraries (quicker to build)
//! cargo run -p fmu_build -- --write-generated          # refresh modelDescription/*.xml and include/bearing_fmu.h
//! ```

mod platforms;

use bearing_fmu::fmi2::{GENERATED_HEADER, documentation, model_description};
use bearing_fmu::model::ModelKind;
use platforms::Platform;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

const USAGE: &str = "usage: fmu_build [--profile release|dev] [--platforms linux64,win64,aarch64-linux,darwin64] | --write-generated";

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

/// Writes one FMU: the model description, one library per platform (`libraries`: platform and
/// the library's bytes, in the FMU's order) and the documentation page.
fn write_fmu(
    path: &Path,
    kind: ModelKind,
    libraries: &[(Platform, Vec<u8>)],
) -> Result<(), String> {
    let id = kind.identifier();
    let mut entries: Vec<(String, Vec<u8>, u32)> = vec![(
        "modelDescription.xml".to_string(),
        model_description::to_xml(kind)?.into_bytes(),
        0o644,
    )];
    for (platform, library) in libraries {
        entries.push((
            format!("binaries/{}/{id}{}", platform.folder, platform.extension),
            library.clone(),
            0o755,
        ));
    }
    entries.push((
        "documentation/index.html".to_string(),
        documentation::index_html(kind).into_bytes(),
        0o644,
    ));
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

/// The cargo profile of the packaged libraries: `dist` (release code, stripped) or `dev`.
fn cargo_profile(profile: &str) -> Result<&'static str, String> {
    match profile {
        "release" => Ok("dist"),
        "dev" => Ok("dev"),
        other => Err(format!(
            "unknown profile {other:?}: release or dev\n{USAGE}"
        )),
    }
}

fn package(profile: &str, folders: &[String]) -> Result<(), String> {
    let repo = repo_root();
    let cargo_profile = cargo_profile(profile)?;
    let mut libraries = Vec::new();
    for folder in folders {
        let platform = platforms::by_folder(folder).ok_or_else(|| {
            let known: Vec<_> = platforms::ALL.iter().map(|p| p.folder).collect();
            format!("unknown platform {folder:?}: one of {}", known.join(", "))
        })?;
        let so = platforms::build(&repo, &platform, cargo_profile)?;
        let bytes = fs::read(&so).map_err(|e| format!("{}: {e}", so.display()))?;
        println!(
            "built {} ({} bytes) from {}",
            platform.folder,
            bytes.len(),
            so.display()
        );
        libraries.push((platform, bytes));
    }
    let out = platforms::target_dir(&repo).join("fmu");
    fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    for kind in ModelKind::ALL {
        let path = out.join(format!("{}.fmu", kind.identifier()));
        write_fmu(&path, kind, &libraries)?;
        let size = fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
        println!("wrote {} ({size} bytes)", path.display());
    }
    Ok(())
}

fn run() -> Result<(), String> {
    let mut profile = "release".to_string();
    let mut folders: Vec<String> = platforms::ALL
        .iter()
        .map(|p| p.folder.to_string())
        .collect();
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--profile" => profile = args.next().ok_or(USAGE)?,
            "--platforms" => {
                let list = args.next().ok_or(USAGE)?;
                folders = list.split(',').map(str::to_string).collect();
            }
            "--write-generated" => return write_generated(),
            "--help" | "-h" => {
                println!("{USAGE}");
                return Ok(());
            }
            _ => return Err(USAGE.to_string()),
        }
    }
    package(&profile, &folders)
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
        let libraries: Vec<_> = platforms::ALL
            .iter()
            .map(|p| {
                (
                    *p,
                    format!("not really a {} library", p.folder).into_bytes(),
                )
            })
            .collect();
        let (a, b) = (dir.join("a.fmu"), dir.join("b.fmu"));
        write_fmu(&a, ModelKind::BearingElement, &libraries).unwrap();
        std::thread::sleep(std::time::Duration::from_millis(1100));
        write_fmu(&b, ModelKind::BearingElement, &libraries).unwrap();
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
                "binaries/win64/BearingElement.dll",
                "binaries/aarch64-linux/BearingElement.so",
                "binaries/darwin64/BearingElement.dylib",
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
