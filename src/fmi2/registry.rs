//! The live instances: the addresses fmi2Instantiate handed out and fmi2FreeInstance has not
//! taken back. Every export looks its `fmi2Component` up here before it dereferences it, so a
//! freed or foreign pointer is rejected without undefined behaviour.
//!
//! - O(1): a hash set of addresses (a linear scan cost 38 µs per call with 1e5 live instances,
//!   and freeing them all was quadratic).
//! - The lock is held for the set operation only, never during a model call: instances run in
//!   parallel, each on the host's one thread at a time (FMI 2.0 §2.1.5).
//! - fork(): a child inherits the lock in whatever state another thread left it; if that thread
//!   was inside the set operation, the child would wait forever for a thread it does not have.
//!   On Linux, `pthread_atfork` handlers take the lock before the fork and release it on both
//!   sides, so the child's copy is always unlocked and consistent (glibc unregisters the
//!   handlers when the library is unloaded).

use std::cell::UnsafeCell;
use std::collections::HashSet;
use std::hash::{BuildHasherDefault, Hasher};
use std::sync::atomic::{AtomicBool, Ordering};

/// Addresses are unique and come from the allocator, not from an adversary: a multiplicative
/// hash spreads them (the low bits of aligned addresses are zero) at a fraction of SipHash's cost.
#[derive(Default)]
struct AddressHasher(u64);

impl Hasher for AddressHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0.rotate_left(8) ^ u64::from(b)).wrapping_mul(0x9e37_79b9_7f4a_7c15);
        }
    }
    fn write_usize(&mut self, n: usize) {
        self.0 = (n as u64)
            .wrapping_mul(0x9e37_79b9_7f4a_7c15)
            .rotate_left(29);
    }
}

type Addresses = HashSet<usize, BuildHasherDefault<AddressHasher>>;

/// A spin lock around the set: the critical sections are a hash-set operation (tens of
/// nanoseconds), and unlike `std::sync::Mutex` it can be released by the fork handlers, which
/// hold no guard.
struct Registry {
    locked: AtomicBool,
    /// `None` until the first instance, and again after the last (see [`remove`]).
    set: UnsafeCell<Option<Addresses>>,
}

// SAFETY: `set` is only accessed while `locked` is held (in `with_set`).
unsafe impl Sync for Registry {}

static REGISTRY: Registry = Registry {
    locked: AtomicBool::new(false),
    set: UnsafeCell::new(None),
};

fn lock() {
    let mut spins = 0u32;
    while REGISTRY
        .locked
        .compare_exchange_weak(false, true, Ordering::Acquire, Ordering::Relaxed)
        .is_err()
    {
        spins += 1;
        if spins < 64 {
            std::hint::spin_loop();
        } else {
            std::thread::yield_now();
        }
    }
}

fn unlock() {
    REGISTRY.locked.store(false, Ordering::Release);
}

/// Runs `f` on the set with the lock held. `f` must not panic while the set is borrowed
/// (the set operations do not, except on allocation failure, which aborts).
fn with_set<R>(f: impl FnOnce(&mut Option<Addresses>) -> R) -> R {
    lock();
    // SAFETY: the lock is held: no other reference to the set exists.
    let r = f(unsafe { &mut *REGISTRY.set.get() });
    unlock();
    r
}

#[cfg(target_os = "linux")]
fn install_fork_handlers() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    extern "C" fn prepare() {
        lock();
    }
    extern "C" fn release() {
        unlock();
    }
    ONCE.call_once(|| {
        // SAFETY: plain functions of this library that take and release the registry lock;
        // glibc runs them around every fork() and unregisters them when the library is unloaded.
        // A failure (ENOMEM) leaves fork as it was before: nothing worse than without handlers.
        unsafe {
            libc::pthread_atfork(Some(prepare), Some(release), Some(release));
        }
    });
}

#[cfg(not(target_os = "linux"))]
fn install_fork_handlers() {}

/// Records a new instance's address.
pub fn insert(address: usize) {
    install_fork_handlers();
    with_set(|set| {
        set.get_or_insert_with(Addresses::default).insert(address);
    });
}

/// Whether `address` is a live instance.
pub fn contains(address: usize) -> bool {
    with_set(|set| set.as_ref().is_some_and(|s| s.contains(&address)))
}

/// Forgets `address`; false if it was not live (already freed, or never an instance).
pub fn remove(address: usize) -> bool {
    // The set's allocation is dropped outside the lock.
    let (removed, emptied) = with_set(|set| {
        let removed = set.as_mut().is_some_and(|s| s.remove(&address));
        // Give the allocation back after the last instance: a host may dlclose the library
        // then, and nothing would ever free what only this static pointed to.
        let emptied = if set.as_ref().is_some_and(HashSet::is_empty) {
            set.take()
        } else {
            None
        };
        (removed, emptied)
    });
    drop(emptied);
    removed
}

/// The number of live instances (for tests and diagnostics).
pub fn len() -> usize {
    with_set(|set| set.as_ref().map_or(0, HashSet::len))
}
