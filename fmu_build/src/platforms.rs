//! The platforms an FMU carries a binary for, and how each binary is built.
//!
//! Every library is the FMU build of `bearing-fmu` (`--no-default-features`: the physics and the
//! FMI layer, without the CLI's dependencies), in the `dist` profile (release code, stripped).
//! Linux binaries are linked by zig through cargo-zigbuild against glibc 2.17 symbol versions, so
//! they load on every glibc from RHEL 7 on; Windows is linked by Debian's mingw-w64; macOS by zig
//! with its own libSystem stubs (no Apple SDK). `scripts/setup-cross.sh` installs all of it.

use std::fs;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::SystemTime;

/// Which program drives the build of one platform's library.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Linker {
    /// `cargo zigbuild`: zig links, with the glibc version in the target triple.
    Zig,
    /// Plain `cargo build` with a GNU cross linker.
    Gcc(&'static str),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Platform {
    /// The folder under `binaries/` in the FMI 2 FMUs (FMI 2.0 names where FMI 2 has one).
    pub folder: &'static str,
    /// The folders under `binaries/` in the FMI 3 FMUs: FMI 3.0 platform tuples
    /// (`<arch>-<os>`), one per architecture the library runs on.
    pub fmi3_folders: &'static [&'static str],
    /// What `cargo --target` is given (cargo-zigbuild reads a glibc version off the end).
    pub cargo_target: &'static str,
    pub linker: Linker,
    /// The library's file name in cargo's output directory.
    pub artifact: &'static str,
    /// The file extension inside the FMU (`binaries/<folder>/<modelIdentifier><extension>`).
    pub extension: &'static str,
    /// Built here but never run here (no emulator): the README says so.
    pub run_here: bool,
    /// Environment the build needs (the oldest OS release the library supports).
    pub env: &'static [(&'static str, &'static str)],
}

impl Platform {
    /// cargo's output directory for this target: the triple without the glibc suffix.
    pub fn target_dir_name(&self) -> &'static str {
        match self.cargo_target.rsplit_once(".2.") {
            Some((triple, _)) => triple,
            None => self.cargo_target,
        }
    }
}

/// Every platform, in the order the FMU lists them.
///
/// FMI 2.0 names no folder for 64-bit ARM Linux. `aarch64-linux` is the FMI 3.0 platform tuple,
/// which fmpy (for FMI 3) and the Reference FMUs' fmusim look for; an FMI 2 importer on ARM
/// that only knows `linux64` finds the x86-64 library there and fails to load it, rather than
/// loading the wrong code (docs/fmu-usage.md has the workaround).
pub const ALL: [Platform; 4] = [
    Platform {
        folder: "linux64",
        fmi3_folders: &["x86_64-linux"],
        cargo_target: "x86_64-unknown-linux-gnu.2.17",
        linker: Linker::Zig,
        artifact: "libbearing_fmu.so",
        extension: ".so",
        run_here: true,
        env: &[],
    },
    Platform {
        folder: "win64",
        fmi3_folders: &["x86_64-windows"],
        cargo_target: "x86_64-pc-windows-gnu",
        linker: Linker::Gcc("x86_64-w64-mingw32-gcc"),
        artifact: "bearing_fmu.dll",
        extension: ".dll",
        run_here: true,
        env: &[],
    },
    Platform {
        folder: "aarch64-linux",
        fmi3_folders: &["aarch64-linux"],
        cargo_target: "aarch64-unknown-linux-gnu.2.17",
        linker: Linker::Zig,
        artifact: "libbearing_fmu.so",
        extension: ".so",
        run_here: true,
        env: &[],
    },
    // One universal (x86_64 + arm64) dylib: FMI 2.0 has a single darwin64 folder for both;
    // FMI 3.0 has one folder per architecture, and the same universal library goes into each
    // (a loader picks its slice), so macOS is built once for both standards.
    Platform {
        folder: "darwin64",
        fmi3_folders: &["x86_64-darwin", "aarch64-darwin"],
        cargo_target: UNIVERSAL_MACOS,
        linker: Linker::Zig,
        artifact: "libbearing_fmu.dylib",
        extension: ".dylib",
        run_here: false,
        // zig stamps macOS 13.0 as the minimum and ignores deployment-target settings
        // (ziglang/zig#14651), so none is passed
        env: &[],
    },
];

pub fn by_folder(folder: &str) -> Option<Platform> {
    ALL.into_iter().find(|p| p.folder == folder)
}

/// cargo's target directory: $CARGO_TARGET_DIR, else the repository's `target/`.
pub fn target_dir(repo: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .map(|t| if t.is_absolute() { t } else { repo.join(t) })
        .unwrap_or_else(|| repo.join("target"))
}

/// The cargo-zigbuild executable: the one `scripts/setup-cross.sh` installs, else PATH's.
fn cargo_zigbuild(repo: &Path) -> Result<PathBuf, String> {
    let local = repo.join("target/tools/bin/cargo-zigbuild");
    if local.exists() {
        return Ok(local);
    }
    let on_path = std::env::var_os("PATH")
        .into_iter()
        .flat_map(|p| std::env::split_paths(&p).collect::<Vec<_>>())
        .map(|d| d.join("cargo-zigbuild"))
        .find(|p| p.exists());
    on_path.ok_or_else(|| {
        "cargo-zigbuild not found (target/tools/bin or PATH): run scripts/setup-cross.sh"
            .to_string()
    })
}

/// PATH with the repository's venv first, so that cargo-zigbuild finds zig through the
/// venv's `python3 -m ziglang` (PyPI's ziglang) when no `zig` is installed.
fn path_with_venv(repo: &Path) -> std::ffi::OsString {
    let mut dirs = vec![repo.join("venv/bin")];
    if let Some(p) = std::env::var_os("PATH") {
        dirs.extend(std::env::split_paths(&p));
    }
    std::env::join_paths(dirs).unwrap_or_default()
}

/// Builds the library for `platform` in cargo profile `profile` and returns its path (from
/// cargo's JSON messages, so a stale file is never picked up).
pub fn build(repo: &Path, platform: &Platform, profile: &str) -> Result<PathBuf, String> {
    let mut cmd = match platform.linker {
        Linker::Zig => {
            let mut c = Command::new(cargo_zigbuild(repo)?);
            c.arg("zigbuild");
            c
        }
        Linker::Gcc(linker) => {
            let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
            let mut c = Command::new(cargo);
            c.arg("build");
            let var = format!(
                "CARGO_TARGET_{}_LINKER",
                platform
                    .target_dir_name()
                    .to_uppercase()
                    .replace(['-', '.'], "_")
            );
            c.env(var, linker);
            c
        }
    };
    cmd.current_dir(repo)
        .env("PATH", path_with_venv(repo))
        .envs(platform.env.iter().copied())
        .args(["--lib", "-p", "bearing-fmu", "--no-default-features"])
        .args(["--profile", profile, "--target", platform.cargo_target])
        .arg("--message-format=json-render-diagnostics")
        .stdout(Stdio::piped());
    let started = SystemTime::now();
    let mut child = cmd
        .spawn()
        .map_err(|e| format!("cannot run {:?}: {e}", cmd.get_program()))?;
    let stdout = child.stdout.take().ok_or("no cargo output")?;
    let mut found = None;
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
                .find(|f| f.ends_with(platform.extension))
                .map(PathBuf::from);
        }
    }
    let status = child.wait().map_err(|e| e.to_string())?;
    if !status.success() {
        return Err(format!(
            "the {} build ({}) failed ({status}); scripts/setup-cross.sh installs its tools",
            platform.folder, platform.cargo_target
        ));
    }
    if platform.cargo_target == UNIVERSAL_MACOS {
        return universal_library(repo, platform, profile, started);
    }
    found.ok_or_else(|| {
        format!(
            "cargo reported no {} library for {}",
            platform.extension, platform.folder
        )
    })
}

const UNIVERSAL_MACOS: &str = "universal2-apple-darwin";

/// cargo-zigbuild builds both macOS architectures and joins them into one universal library
/// after cargo has finished, without reporting it: it is taken from its directory, and only if
/// this build wrote it.
fn universal_library(
    repo: &Path,
    platform: &Platform,
    profile: &str,
    started: SystemTime,
) -> Result<PathBuf, String> {
    let path = target_dir(repo)
        .join(platform.target_dir_name())
        .join(profile)
        .join(platform.artifact);
    let written = fs::metadata(&path)
        .and_then(|m| m.modified())
        .map_err(|e| format!("{}: {e}", path.display()))?;
    if written < started {
        return Err(format!(
            "{} was not rewritten by this build: it would be stale",
            path.display()
        ));
    }
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn glibc_suffix_is_not_part_of_the_output_directory() {
        assert_eq!(ALL[0].target_dir_name(), "x86_64-unknown-linux-gnu");
        assert_eq!(ALL[1].target_dir_name(), "x86_64-pc-windows-gnu");
        assert_eq!(ALL[2].target_dir_name(), "aarch64-unknown-linux-gnu");
    }

    #[test]
    fn every_folder_is_unique_and_found_by_name() {
        for p in ALL {
            assert_eq!(by_folder(p.folder), Some(p));
        }
        let mut folders: Vec<_> = ALL.iter().map(|p| p.folder).collect();
        folders.dedup();
        assert_eq!(folders.len(), ALL.len());
    }
}
