//! What the CPU can do, detected at run time: the SIMD paths are chosen by it, so the library
//! still runs on any x86-64 (and elsewhere on the portable code).

/// The CPU has AVX and FMA (always false off x86-64): the SIMD paths need both, and choosing
/// them together keeps one baseline for every other CPU. (Every x86-64 CPU with AVX2 has both;
/// those with AVX alone, from 2011–2012, take the baseline.)
#[inline]
pub fn has_avx_fma() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx") && std::arch::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}
