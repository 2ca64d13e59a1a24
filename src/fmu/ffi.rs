//! Turning what a host passes into Rust values, for the exports of both standards: NULL,
//! misaligned and oversized arrays are refused with a message, never dereferenced.

use super::core::Fail;
use std::ffi::{CStr, c_char};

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
