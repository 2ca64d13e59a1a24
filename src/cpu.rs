//! What the CPU can do, detected at run time: the SIMD paths are chosen by it, so the library
//! still runs on any x86-64 (and elsewhere on the portable code).

/// The CPU has AVX and FMA (always false off x86-64): the SIMD paths need both, and choosing
/// them together keeps one baseline for every other CPU. That baseline computes the same fused
/// multiply-adds with `f64::mul_add`, a libm call each, so it is several times slower: it is
/// what runs on x86-64 CPUs without FMA (Intel before 2013, AMD before 2012, many later
/// Pentium, Celeron and Atom parts) and in virtual machines whose CPU model hides AVX or FMA.
#[inline]
pub fn has_avx_fma() -> bool {
    #[cfg(test)]
    if BASELINE_ONLY.with(|b| b.get()) {
        return false;
    }
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx") && std::arch::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

#[cfg(test)]
thread_local! {
    static BASELINE_ONLY: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs `f` with the SIMD paths off on this thread (unit tests compare the baseline's bits
/// with theirs).
#[cfg(test)]
pub fn with_baseline<R>(f: impl FnOnce() -> R) -> R {
    BASELINE_ONLY.with(|b| b.set(true));
    let r = f();
    BASELINE_ONLY.with(|b| b.set(false));
    r
}
