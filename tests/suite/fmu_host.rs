//! Shared helpers of the FMU host tests: the freshly built cdylib, the venv's Python, the
//! official FMI 2 headers (vendored in include/), and a libloading host with a capturing logger.

#![allow(dead_code, non_snake_case)]

use bearing_fmu::fmi2::types::*;
use bearing_fmu::model::ModelKind;
use libloading::Library;
use std::ffi::{CStr, CString, c_char, c_void};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;

pub fn repo_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The cdylib that this very `cargo test` built (next to the test executable, in deps/).
pub fn cdylib_path() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable");
    let p = exe.parent().expect("deps dir").join("libbearing_fmu.so");
    assert!(
        p.exists(),
        "{} not found: cargo test builds the cdylib next to the tests",
        p.display()
    );
    p
}

/// The Python of the test venv: $BEARING_PYTHON (scripts/test.sh), else ./venv/bin/python.
pub fn python() -> PathBuf {
    match std::env::var_os("BEARING_PYTHON") {
        Some(p) => PathBuf::from(p),
        None => repo_root().join("venv/bin/python"),
    }
}

/// The directory with the official fmi2Functions.h, fmi2FunctionTypes.h, fmi2TypesPlatform.h
/// (vendored in include/, beside the generated bearing_fmu.h; include/README.md).
pub fn fmi2_headers() -> PathBuf {
    let dir = repo_root().join("include");
    assert!(
        dir.join("fmi2Functions.h").exists(),
        "no fmi2Functions.h in {}",
        dir.display()
    );
    dir
}

/// Compiles a C host from tests/c_host/ with gcc -std=c99 -Wall -Wextra -Werror -pedantic
/// against include/bearing_fmu.h, the official FMI 2 headers and a `vrs.h` of value-reference
/// macros generated from the variable table; returns the executable (in `dir`).
pub fn build_c_host(source_name: &str, dir: &Path) -> PathBuf {
    std::fs::write(
        dir.join("vrs.h"),
        bearing_fmu::fmi2::documentation::c_value_references(),
    )
    .unwrap();
    let exe = dir.join(source_name.trim_end_matches(".c"));
    let out = Command::new("gcc")
        .args([
            "-std=c99",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic",
            "-O1",
            "-g",
        ])
        .arg("-I")
        .arg(dir)
        .arg("-I")
        .arg(repo_root().join("include"))
        .arg("-I")
        .arg(fmi2_headers())
        .arg(repo_root().join("tests/c_host").join(source_name))
        .arg("-o")
        .arg(&exe)
        .args(["-ldl", "-lm", "-lpthread"])
        .output()
        .expect("run gcc");
    assert!(
        out.status.success(),
        "gcc {source_name} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    exe
}

/// Every message the FMU logged: (instance name, status, category, message).
pub type Log = Mutex<Vec<(String, fmi2Status, String, String)>>;

/// The logger handed to the FMU. The FMI type is variadic; the FMU calls it with exactly the five
/// fixed arguments (no format arguments), which on the C ABI of every supported platform reaches
/// a non-variadic function of these five parameters.
unsafe extern "C" fn capture(
    env: *mut c_void,
    name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let log = unsafe { &*(env as *const Log) };
    log.lock()
        .unwrap()
        .push((text(name), status, text(category), text(message)));
}

macro_rules! api {
    ($($name:ident : $ty:ty;)*) => {
        /// Every fmi2 function of the library, resolved by name.
        pub struct Api { _lib: Library, $(pub $name: $ty,)* }
        impl Api {
            pub fn load(path: &Path) -> Api {
                unsafe {
                    let lib = Library::new(path).expect("dlopen the cdylib");
                    $(let $name: $ty = *lib.get::<$ty>(concat!(stringify!($name), "\0").as_bytes())
                        .unwrap_or_else(|e| panic!("symbol {}: {e}", stringify!($name)));)*
                    Api { _lib: lib, $($name,)* }
                }
            }
        }
    };
}

type C = fmi2Component;
type Vr = *const fmi2ValueReference;
api! {
    fmi2GetTypesPlatform: unsafe extern "C" fn() -> *const c_char;
    fmi2GetVersion: unsafe extern "C" fn() -> *const c_char;
    fmi2SetDebugLogging: unsafe extern "C" fn(C, fmi2Boolean, usize, *const fmi2String) -> fmi2Status;
    fmi2Instantiate: unsafe extern "C" fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> C;
    fmi2FreeInstance: unsafe extern "C" fn(C);
    fmi2SetupExperiment: unsafe extern "C" fn(C, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> fmi2Status;
    fmi2EnterInitializationMode: unsafe extern "C" fn(C) -> fmi2Status;
    fmi2ExitInitializationMode: unsafe extern "C" fn(C) -> fmi2Status;
    fmi2Terminate: unsafe extern "C" fn(C) -> fmi2Status;
    fmi2Reset: unsafe extern "C" fn(C) -> fmi2Status;
    fmi2GetReal: unsafe extern "C" fn(C, Vr, usize, *mut fmi2Real) -> fmi2Status;
    fmi2GetInteger: unsafe extern "C" fn(C, Vr, usize, *mut fmi2Integer) -> fmi2Status;
    fmi2GetBoolean: unsafe extern "C" fn(C, Vr, usize, *mut fmi2Boolean) -> fmi2Status;
    fmi2GetString: unsafe extern "C" fn(C, Vr, usize, *mut fmi2String) -> fmi2Status;
    fmi2SetReal: unsafe extern "C" fn(C, Vr, usize, *const fmi2Real) -> fmi2Status;
    fmi2SetInteger: unsafe extern "C" fn(C, Vr, usize, *const fmi2Integer) -> fmi2Status;
    fmi2SetBoolean: unsafe extern "C" fn(C, Vr, usize, *const fmi2Boolean) -> fmi2Status;
    fmi2SetString: unsafe extern "C" fn(C, Vr, usize, *const fmi2String) -> fmi2Status;
    fmi2GetFMUstate: unsafe extern "C" fn(C, *mut fmi2FMUstate) -> fmi2Status;
    fmi2SetFMUstate: unsafe extern "C" fn(C, fmi2FMUstate) -> fmi2Status;
    fmi2FreeFMUstate: unsafe extern "C" fn(C, *mut fmi2FMUstate) -> fmi2Status;
    fmi2SerializedFMUstateSize: unsafe extern "C" fn(C, fmi2FMUstate, *mut usize) -> fmi2Status;
    fmi2SerializeFMUstate: unsafe extern "C" fn(C, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status;
    fmi2DeSerializeFMUstate: unsafe extern "C" fn(C, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status;
    fmi2GetDirectionalDerivative: unsafe extern "C" fn(C, Vr, usize, Vr, usize, *const fmi2Real, *mut fmi2Real) -> fmi2Status;
    fmi2SetRealInputDerivatives: unsafe extern "C" fn(C, Vr, usize, *const fmi2Integer, *const fmi2Real) -> fmi2Status;
    fmi2GetRealOutputDerivatives: unsafe extern "C" fn(C, Vr, usize, *const fmi2Integer, *mut fmi2Real) -> fmi2Status;
    fmi2DoStep: unsafe extern "C" fn(C, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;
    fmi2CancelStep: unsafe extern "C" fn(C) -> fmi2Status;
    fmi2GetStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Status) -> fmi2Status;
    fmi2GetRealStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Real) -> fmi2Status;
    fmi2GetIntegerStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Integer) -> fmi2Status;
    fmi2GetBooleanStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status;
    fmi2GetStringStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2String) -> fmi2Status;
}

/// One instance with its own log; freed on drop unless already freed.
pub struct Host<'a> {
    pub api: &'a Api,
    pub c: fmi2Component,
    pub kind: ModelKind,
    pub log: Box<Log>,
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl<'a> Host<'a> {
    pub fn new(api: &'a Api, kind: ModelKind, name: &str) -> Host<'a> {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let callbacks = Box::new(fmi2CallbackFunctions {
            // SAFETY: see `capture`.
            logger: Some(unsafe {
                std::mem::transmute::<*const (), fmi2CallbackLogger>(capture as *const ())
            }),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: (&*log as *const Log) as *mut c_void,
        });
        let name = CString::new(name).unwrap();
        let guid = CString::new(kind.guid()).unwrap();
        let c = unsafe {
            (api.fmi2Instantiate)(
                name.as_ptr(),
                fmi2Type::fmi2CoSimulation,
                guid.as_ptr(),
                c"file:///nowhere".as_ptr(),
                &*callbacks,
                fmi2False,
                fmi2False,
            )
        };
        assert!(
            !c.is_null(),
            "instantiate {kind:?}: {:?}",
            log.lock().unwrap()
        );
        Host {
            api,
            c,
            kind,
            log,
            _callbacks: callbacks,
        }
    }

    /// The callback table this instance was created with (logs into `self.log`).
    pub fn callbacks(&self) -> *const fmi2CallbackFunctions {
        &*self._callbacks
    }

    pub fn vr(&self, name: &str) -> fmi2ValueReference {
        bearing_fmu::model::variables::by_name(self.kind, name)
            .unwrap_or_else(|| panic!("{name}"))
            .value_reference
    }

    pub fn messages(&self) -> Vec<String> {
        self.log
            .lock()
            .unwrap()
            .iter()
            .map(|m| m.3.clone())
            .collect()
    }

    pub fn clear_log(&self) {
        self.log.lock().unwrap().clear();
    }

    pub fn last_message(&self) -> String {
        self.messages().last().cloned().unwrap_or_default()
    }

    pub fn get_real(&self, names: &[&str]) -> Vec<f64> {
        self.get(names, self.api.fmi2GetReal)
    }

    pub fn get_integer(&self, names: &[&str]) -> Vec<i32> {
        self.get(names, self.api.fmi2GetInteger)
    }

    /// Reads `names` through an fmi2Get* function, asserting fmi2OK.
    fn get<T: Default + Clone>(
        &self,
        names: &[&str],
        getter: unsafe extern "C" fn(C, Vr, usize, *mut T) -> fmi2Status,
    ) -> Vec<T> {
        let vrs: Vec<_> = names.iter().map(|n| self.vr(n)).collect();
        let mut out = vec![T::default(); vrs.len()];
        let st = unsafe { getter(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        assert_eq!(
            st,
            fmi2Status::fmi2OK,
            "get {names:?}: {}",
            self.last_message()
        );
        out
    }

    pub fn set_real(&self, names: &[&str], values: &[f64]) -> fmi2Status {
        let vrs: Vec<_> = names.iter().map(|n| self.vr(n)).collect();
        unsafe { (self.api.fmi2SetReal)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn set_integer(&self, names: &[&str], values: &[i32]) -> fmi2Status {
        let vrs: Vec<_> = names.iter().map(|n| self.vr(n)).collect();
        unsafe { (self.api.fmi2SetInteger)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn setup(&self, stop: Option<f64>) -> fmi2Status {
        unsafe {
            (self.api.fmi2SetupExperiment)(
                self.c,
                fmi2False,
                0.0,
                0.0,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn initialize(&self) {
        self.initialize_at(0.0, None);
    }

    /// fmi2SetupExperiment from `start` (with the host's `tolerance`, if any), then through
    /// initialization mode.
    pub fn initialize_at(&self, start: f64, tolerance: Option<f64>) {
        let status = unsafe {
            (self.api.fmi2SetupExperiment)(
                self.c,
                tolerance.is_some() as i32,
                tolerance.unwrap_or(0.0),
                start,
                fmi2False,
                0.0,
            )
        };
        assert_eq!(status, fmi2Status::fmi2OK);
        assert_eq!(
            unsafe { (self.api.fmi2EnterInitializationMode)(self.c) },
            fmi2Status::fmi2OK
        );
        assert_eq!(
            unsafe { (self.api.fmi2ExitInitializationMode)(self.c) },
            fmi2Status::fmi2OK,
            "{:?}",
            self.messages()
        );
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { (self.api.fmi2DoStep)(self.c, t, h, fmi2True) }
    }

    /// The serialized bytes of the current FMU state (leaves no state allocated).
    pub fn serialized_state(&self) -> Vec<u8> {
        unsafe {
            let mut s: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(
                (self.api.fmi2GetFMUstate)(self.c, &mut s),
                fmi2Status::fmi2OK,
                "{}",
                self.last_message()
            );
            let mut n = 0usize;
            assert_eq!(
                (self.api.fmi2SerializedFMUstateSize)(self.c, s, &mut n),
                fmi2Status::fmi2OK
            );
            let mut buf = vec![0u8; n];
            assert_eq!(
                (self.api.fmi2SerializeFMUstate)(self.c, s, buf.as_mut_ptr().cast(), n),
                fmi2Status::fmi2OK
            );
            assert_eq!(
                (self.api.fmi2FreeFMUstate)(self.c, &mut s),
                fmi2Status::fmi2OK
            );
            assert!(s.is_null());
            buf
        }
    }

    /// The state-machine state, read side-effect free through a serialized FMU state.
    pub fn machine_state(&self) -> bearing_fmu::fmi2::machine::ModelState {
        bearing_fmu::fmi2::state::deserialize(self.kind, &self.serialized_state())
            .expect("own state decodes")
            .machine
    }

    pub fn free(&mut self) {
        if !self.c.is_null() {
            unsafe { (self.api.fmi2FreeInstance)(self.c) };
            self.c = std::ptr::null_mut();
        }
    }
}

impl Drop for Host<'_> {
    fn drop(&mut self) {
        self.free();
    }
}
