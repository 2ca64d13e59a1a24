//! The C boundary's common parts, for the exports of both standards: the guard that runs every
//! call on a live instance and never lets a panic cross into the host ([`guard`]), and turning
//! what a host passes into Rust values (NULL, misaligned and oversized arrays are refused with a
//! message, never dereferenced).

use super::core::{Fail, Outcome};
use super::registry::Registry;
use std::ffi::{CStr, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// What [`guard`] needs of an instance of one standard: its status type, its functions, its
/// state machine and its logger.
pub trait Guarded {
    /// The standard's status type (`fmi2Status`, `fmi3Status`).
    type Status: Copy;
    /// The standard's enumeration of its exported functions.
    type Function: Copy;
    /// The OK status.
    const OK: Self::Status;
    /// The Error status.
    const ERROR: Self::Status;
    /// The Fatal status.
    const FATAL: Self::Status;

    /// The function's C name, for the log.
    fn name(f: Self::Function) -> &'static str;
    /// Whether `f` may be called in the instance's state (the reason if not).
    fn check_state(&self, f: Self::Function) -> Outcome;
    /// A model failure: the instance enters the Error state.
    fn enter_error(&mut self);
    /// A panic: the instance enters the Fatal state.
    fn enter_fatal(&mut self);
    /// Hands `message` under `status` to the instance's logger (which may filter it).
    fn log(&self, status: Self::Status, message: &str);
}

/// `impl Guarded for Instance` in a standard's `ffi` module, where `Instance` (with its `state`
/// and `logger`), `Function` and `ModelState` are that standard's, as are the status type and
/// its three values.
macro_rules! impl_guarded {
    ($status:ident { $ok:ident, $error:ident, $fatal:ident }) => {
        impl $crate::fmu::ffi::Guarded for Instance {
            type Status = $status;
            type Function = Function;
            const OK: $status = $status::$ok;
            const ERROR: $status = $status::$error;
            const FATAL: $status = $status::$fatal;

            fn name(f: Function) -> &'static str {
                f.name()
            }

            fn check_state(&self, f: Function) -> $crate::fmu::core::Outcome {
                Instance::check_state(self, f)
            }

            fn enter_error(&mut self) {
                self.state = ModelState::Error;
            }

            fn enter_fatal(&mut self) {
                self.state = ModelState::Fatal;
            }

            fn log(&self, status: $status, message: &str) {
                self.logger.log(status, message);
            }
        }
    };
}
pub(crate) use impl_guarded;

/// Runs `body` on the instance behind `c` if `c` is one of `live` and `f` is allowed in its
/// state. A rejected call returns the error status with no effect, a model failure the error
/// status and the Error state, a panic the fatal status and the Fatal state; each is logged with
/// the function's name. A pointer not in `live` is not dereferenced.
pub fn guard<I: Guarded>(
    live: &Registry,
    c: *mut c_void,
    f: I::Function,
    body: impl FnOnce(&mut I) -> Outcome,
) -> I::Status {
    if c.is_null() || !live.contains(c as usize) {
        return I::ERROR;
    }
    let inst = c.cast::<I>();
    let outer = catch_unwind(AssertUnwindSafe(|| {
        let result = catch_unwind(AssertUnwindSafe(|| {
            // SAFETY: `c` is a live instance of `I`, registered in `live` by its standard's
            // instantiate function; the host calls one function of an instance at a time.
            let inst = unsafe { &mut *inst };
            inst.check_state(f)?;
            body(inst)
        }));
        // SAFETY: as above; the body has returned.
        let inst = unsafe { &mut *inst };
        match result {
            Ok(Ok(())) => I::OK,
            Ok(Err(Fail::Reject(msg))) => {
                inst.log(I::ERROR, &format!("{}: {msg}", I::name(f)));
                I::ERROR
            }
            Ok(Err(Fail::Error(msg))) => {
                inst.enter_error();
                inst.log(I::ERROR, &format!("{}: {msg}", I::name(f)));
                I::ERROR
            }
            Err(payload) => {
                inst.enter_fatal();
                let text = panic_text(payload.as_ref());
                inst.log(I::FATAL, &format!("{}: internal error: {text}", I::name(f)));
                I::FATAL
            }
        }
    }));
    outer.unwrap_or(I::FATAL)
}

/// The rejection of a NULL argument: "`what` is NULL".
pub fn null(what: &str) -> Fail {
    Fail::Reject(format!("{what} is NULL"))
}

/// The text of a panic's payload.
pub fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_string())
}

fn check_array<T>(p: *const T, n: usize, what: &str) -> Result<(), Fail> {
    if p.is_null() {
        return Err(Fail::Reject(format!(
            "{what} is NULL but {n} elements were announced"
        )));
    }
    if !p.is_aligned() || n > isize::MAX as usize / size_of::<T>().max(1) {
        return Err(Fail::Reject(format!(
            "{what} is not a valid array of {n} elements"
        )));
    }
    Ok(())
}

/// `n` elements at `p` (any pointer when `n` is 0).
///
/// # Safety
/// A non-NULL `p` must point to `n` readable elements.
pub unsafe fn slice_in<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], Fail> {
    if n == 0 {
        return Ok(&[]);
    }
    check_array(p, n, what)?;
    // SAFETY: non-null, aligned, and the host promises `n` elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// `n` writable elements at `p` (any pointer when `n` is 0).
///
/// # Safety
/// A non-NULL `p` must point to `n` writable elements.
pub unsafe fn slice_out<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], Fail> {
    if n == 0 {
        return Ok(&mut []);
    }
    check_array(p, n, what)?;
    // SAFETY: non-null, aligned, and the host promises `n` writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// The storage `p` points to.
///
/// # Safety
/// A non-NULL, aligned `p` must point to writable storage of a `T`.
pub unsafe fn out_ref<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, Fail> {
    if p.is_null() {
        return Err(null(what));
    }
    if !p.is_aligned() {
        return Err(Fail::Reject(format!(
            "{what} ({p:p}) is misaligned: it must be aligned to {} bytes",
            align_of::<T>()
        )));
    }
    // SAFETY: non-null and aligned; the host passes a pointer to writable storage.
    Ok(unsafe { &mut *p })
}

/// The UTF-8 string at `p`.
///
/// # Safety
/// A non-NULL `p` must point to a NUL-terminated string.
pub unsafe fn c_str<'a>(p: *const c_char, what: &str) -> Result<&'a str, Fail> {
    if p.is_null() {
        return Err(null(what));
    }
    // SAFETY: a NUL-terminated string from the host.
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .map_err(|_| Fail::Reject(format!("{what} is not valid UTF-8")))
}

/// The instance name as text ("" for NULL; invalid UTF-8 replaced).
///
/// # Safety
/// A non-NULL `p` must point to a NUL-terminated string.
pub unsafe fn name_lossy(p: *const c_char) -> String {
    if p.is_null() {
        return String::new();
    }
    // SAFETY: a NUL-terminated string from the host.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}
