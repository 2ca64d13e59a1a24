//! What the CPU can do, detected at run time: the SIMD paths are chosen by it, so the library
//! still runs on any x86-64 (and elsewhere on the portable code).

/// The CPU has AVX (always false off x86-64).
#[inline]
pub fn has_avx() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}
