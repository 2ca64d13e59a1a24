//! The live instances: the addresses fmi2Instantiate / fmi3InstantiateCoSimulation handed out
//! and the matching FreeInstance has not taken back, one registry per standard ([`FMI2`],
//! [`FMI3`]): an FMI 2 instance passed to an fmi3 function is not one of its instances. Every
//! export looks its instance pointer up here before it dereferences it, so a freed or foreign
//! pointer is rejected without undefined behaviour.
//!
//! - O(1): a hash set of addresses (a linear scan cost 38 µs per call with 1e5 live instances,
//!   and freeing them all was quadratic).
//! - The lock is held for the set operation only, never during a model call: instances run in
//!   parallel, each on the host's one thread at a time (FMI 2.0 §2.1.5).
//! - fork(): a child inherits the lock in whatever state another thread left it; if that thread
//!   was inside the set operation, the child would wait forever for a thread it does not have.
//!   On Linux, `pthread_atfork` handlers take the locks (FMI 2's, then FMI 3's) before the
//!   fork and release them on both sides, so the child's copy is always unlocked and consistent.
//!   The library is linked with `-z nodelete` (build.rs): glibc does not always unregister the
//!   handlers when a host unloads it, and they must not point into unmapped memory.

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
pub struct Registry {
    locked: AtomicBool,
    /// `None` until the first instance, and again after the last (see [`Registry::remove`]).
    set: UnsafeCell<Option<Addresses>>,
}

// SAFETY: `set` is only accessed while `locked` is held (in `with_set`).
unsafe impl Sync for Registry {}

/// The live FMI 2.0 instances.
pub static FMI2: Registry = Registry::new();
/// The live FMI 3.0 instances.
pub static FMI3: Registry = Registry::new();

impl Registry {
    const fn new() -> Self {
        Self {
            locked: AtomicBool::new(false),
            set: UnsafeCell::new(None),
        }
    }

    fn lock(&self) {
        let mut spins = 0u32;
        while self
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

    fn unlock(&self) {
        self.locked.store(false, Ordering::Release);
    }

    /// Runs `f` on the set with the lock held. `f` must not panic while the set is borrowed
    /// (the set operations do not, except on allocation failure, which aborts).
    fn with_set<R>(&self, f: impl FnOnce(&mut Option<Addresses>) -> R) -> R {
        self.lock();
        // SAFETY: the lock is held: no other reference to the set exists.
        let r = f(unsafe { &mut *self.set.get() });
        self.unlock();
        r
    }

    /// Moves a new instance to the heap and records it: the pointer handed to the host.
    pub fn adopt<T>(&self, instance: T) -> *mut T {
        let p = Box::into_raw(Box::new(instance));
        self.insert(p as usize);
        p
    }

    /// Frees an instance [`Registry::adopt`] handed out, once: it is taken out of the registry
    /// first, so a second free of the same pointer (or one from another thread at the same
    /// time) finds it gone and does nothing, as does a NULL or foreign pointer. A panic in the
    /// instance's destructor is caught: it must not cross into the host.
    ///
    /// # Safety
    /// Every address in this registry must have come from `adopt::<T>` with this same `T`.
    pub unsafe fn release<T>(&self, p: *mut T) {
        if p.is_null() || !self.remove(p as usize) {
            return;
        }
        // SAFETY: created by Box::into_raw in `adopt` (the caller's contract), and removed from
        // the registry just now, so no other call can free it again.
        let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            drop(unsafe { Box::from_raw(p) })
        }));
    }

    /// Records a new instance's address.
    fn insert(&self, address: usize) {
        install_fork_handlers();
        self.with_set(|set| {
            set.get_or_insert_with(Addresses::default).insert(address);
        });
    }

    /// Whether `address` is a live instance.
    pub fn contains(&self, address: usize) -> bool {
        self.with_set(|set| set.as_ref().is_some_and(|s| s.contains(&address)))
    }

    /// Forgets `address`; false if it was not live (already freed, or never an instance).
    fn remove(&self, address: usize) -> bool {
        // The set's allocation is dropped outside the lock.
        let (removed, emptied) = self.with_set(|set| {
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
}

#[cfg(target_os = "linux")]
fn install_fork_handlers() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    // Always in the same order, so two forking threads cannot each hold one lock.
    extern "C" fn prepare() {
        FMI2.lock();
        FMI3.lock();
    }
    extern "C" fn release() {
        FMI3.unlock();
        FMI2.unlock();
    }
    ONCE.call_once(|| {
        // SAFETY: plain functions of this library that take and release the registry locks;
        // glibc runs them around every fork(); the library stays mapped after dlclose (build.rs:
        // -z nodelete), so they stay valid after a host unloads it.
        // A failure (ENOMEM) leaves fork as it was before: nothing worse than without handlers.
        unsafe {
            libc::pthread_atfork(Some(prepare), Some(release), Some(release));
        }
    });
}

#[cfg(not(target_os = "linux"))]
fn install_fork_handlers() {}
