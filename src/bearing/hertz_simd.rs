//! The Hertz sum of the right-hand side in SIMD lanes: SSE2 (every x86-64) two balls at a
//! time, AVX four at a time where the CPU has it (checked at run time, so the library still
//! runs on any x86-64).
//!
//! Both give the same bits: the lower two balls of each quad accumulate in one set of lanes,
//! the upper two in another, and the two sets are added at the end, which is exactly what the
//! AVX register's lower and upper halves do. Square root, products, sums and max are correctly rounded in
//! both instruction sets and no fused multiply-add is used.

use super::contact::{BallQuad, HertzSums};
use std::arch::x86_64::*;

/// Running sums of two lanes (one ball pair's worth).
#[derive(Clone, Copy)]
struct Lanes2 {
    fu: __m128d,
    fv: __m128d,
    max_q: __m128d,
    loaded: __m128d,
}

/// The broadcast displacement (u, v) and clearance g.
#[derive(Clone, Copy)]
struct Load2 {
    u: __m128d,
    v: __m128d,
    g: __m128d,
}

impl Lanes2 {
    #[inline(always)]
    fn zero() -> Lanes2 {
        // SAFETY: SSE2 is part of the x86-64 baseline.
        let z = unsafe { _mm_setzero_pd() };
        Lanes2 {
            fu: z,
            fv: z,
            max_q: z,
            loaded: z,
        }
    }

    /// Adds two balls: q = max(δ, 0)^{3/2} along their directions.
    #[inline(always)]
    fn add<const STATS: bool>(&mut self, b: TwoBalls) {
        // SAFETY: SSE2 is part of the x86-64 baseline.
        unsafe {
            let zero = _mm_setzero_pd();
            let d = _mm_max_pd(b.delta, zero);
            let q = _mm_mul_pd(d, _mm_sqrt_pd(d));
            self.fu = _mm_add_pd(self.fu, _mm_mul_pd(q, b.cos));
            self.fv = _mm_add_pd(self.fv, _mm_mul_pd(q, b.sin));
            if STATS {
                let one = _mm_set1_pd(1.0);
                self.max_q = _mm_max_pd(self.max_q, q);
                let touching = _mm_and_pd(_mm_cmpgt_pd(b.delta, zero), one);
                self.loaded = _mm_add_pd(self.loaded, touching);
            }
        }
    }

    /// Lane-wise sum of the lower-half and the upper-half lanes, then across the two lanes.
    #[inline(always)]
    fn finish(self, upper: Lanes2) -> HertzSums {
        let mut out = [0.0; 8];
        // SAFETY: SSE2 is part of the x86-64 baseline; stores into a local array.
        unsafe {
            let p = out.as_mut_ptr();
            _mm_storeu_pd(p, _mm_add_pd(self.fu, upper.fu));
            _mm_storeu_pd(p.add(2), _mm_add_pd(self.fv, upper.fv));
            _mm_storeu_pd(p.add(4), _mm_max_pd(self.max_q, upper.max_q));
            _mm_storeu_pd(p.add(6), _mm_add_pd(self.loaded, upper.loaded));
        }
        HertzSums {
            fu: out[0] + out[1],
            fv: out[2] + out[3],
            max_q: out[4].max(out[5]),
            loaded: (out[6] + out[7]) as u32,
        }
    }
}

fn broadcast(u: f64, v: f64, g: f64) -> Load2 {
    // SAFETY: SSE2 is part of the x86-64 baseline.
    unsafe {
        Load2 {
            u: _mm_set1_pd(u),
            v: _mm_set1_pd(v),
            g: _mm_set1_pd(g),
        }
    }
}

/// Σ max(δ,0)^{3/2} (cos, sin) over all balls, with `STATS` also the largest max(δ,0)^{3/2}
/// and the count of balls with δ > 0. An unloaded ball adds exactly nothing (0·√0), and four
/// balls outside the load zone are skipped whole: their square roots are the slowest
/// instructions here, and which quads are loaded changes only as balls enter or leave the load
/// zone, so the branch is well predicted. `avx`: the CPU has AVX (as detected at run time).
#[inline(always)]
pub(super) fn hertz_sum_quads<const STATS: bool>(
    avx: bool,
    quads: &[BallQuad],
    u: f64,
    v: f64,
    g: f64,
) -> HertzSums {
    if avx {
        // SAFETY: the caller detected AVX on this CPU.
        unsafe { hertz_sum_avx::<STATS>(quads, u, v, g) }
    } else {
        hertz_sum_sse2::<STATS>(quads, u, v, g)
    }
}

/// Two balls of a quad (`half` 0: its lower two, 1: its upper two): directions and
/// δ = u cos + v sin − g − depth.
#[derive(Clone, Copy)]
struct TwoBalls {
    cos: __m128d,
    sin: __m128d,
    delta: __m128d,
}

#[inline(always)]
fn two_balls(p: &BallQuad, half: usize, l: Load2) -> TwoBalls {
    // SAFETY: SSE2 is part of the x86-64 baseline; unaligned loads of two f64 inside the
    // quad's [f64; 4] fields (half ≤ 1).
    unsafe {
        let cos = _mm_loadu_pd(p.cos.as_ptr().add(2 * half));
        let sin = _mm_loadu_pd(p.sin.as_ptr().add(2 * half));
        let depth = _mm_loadu_pd(p.depth.as_ptr().add(2 * half));
        let delta = _mm_sub_pd(
            _mm_sub_pd(_mm_add_pd(_mm_mul_pd(l.u, cos), _mm_mul_pd(l.v, sin)), l.g),
            depth,
        );
        TwoBalls { cos, sin, delta }
    }
}

#[inline(always)]
fn hertz_sum_sse2<const STATS: bool>(quads: &[BallQuad], u: f64, v: f64, g: f64) -> HertzSums {
    let l = broadcast(u, v, g);
    let (mut lower, mut upper) = (Lanes2::zero(), Lanes2::zero());
    for q in quads {
        let (lo, hi) = (two_balls(q, 0, l), two_balls(q, 1, l));
        // SAFETY: SSE2 is part of the x86-64 baseline.
        let touching = unsafe {
            let zero = _mm_setzero_pd();
            _mm_movemask_pd(_mm_or_pd(
                _mm_cmpgt_pd(lo.delta, zero),
                _mm_cmpgt_pd(hi.delta, zero),
            ))
        };
        if touching != 0 {
            lower.add::<STATS>(lo);
            upper.add::<STATS>(hi);
        }
    }
    lower.finish(upper)
}

/// The same sums with a quad per 256-bit register: its lower half is the SSE2 version's
/// lower lanes, its upper half the upper lanes.
#[target_feature(enable = "avx")]
#[inline]
unsafe fn hertz_sum_avx<const STATS: bool>(
    quads: &[BallQuad],
    u: f64,
    v: f64,
    g: f64,
) -> HertzSums {
    let (uu, vv, gg, zero, one) = (
        _mm256_set1_pd(u),
        _mm256_set1_pd(v),
        _mm256_set1_pd(g),
        _mm256_setzero_pd(),
        _mm256_set1_pd(1.0),
    );
    let (mut fu, mut fv, mut max_q, mut loaded) = (zero, zero, zero, zero);
    for q in quads {
        // SAFETY: loads of the quad's [f64; 4] fields (32-byte aligned by the type).
        let (c, s, depth) = unsafe {
            (
                _mm256_load_pd(q.cos.as_ptr()),
                _mm256_load_pd(q.sin.as_ptr()),
                _mm256_load_pd(q.depth.as_ptr()),
            )
        };
        let delta = _mm256_sub_pd(
            _mm256_sub_pd(
                _mm256_add_pd(_mm256_mul_pd(uu, c), _mm256_mul_pd(vv, s)),
                gg,
            ),
            depth,
        );
        let touching = _mm256_cmp_pd::<_CMP_GT_OQ>(delta, zero);
        if _mm256_movemask_pd(touching) == 0 {
            continue;
        }
        let d = _mm256_max_pd(delta, zero);
        let q = _mm256_mul_pd(d, _mm256_sqrt_pd(d));
        fu = _mm256_add_pd(fu, _mm256_mul_pd(q, c));
        fv = _mm256_add_pd(fv, _mm256_mul_pd(q, s));
        if STATS {
            max_q = _mm256_max_pd(max_q, q);
            loaded = _mm256_add_pd(loaded, _mm256_and_pd(touching, one));
        }
    }
    let half = |x: __m256d| (_mm256_castpd256_pd128(x), _mm256_extractf128_pd::<1>(x));
    let ((fu0, fu1), (fv0, fv1)) = (half(fu), half(fv));
    let ((mq0, mq1), (ld0, ld1)) = (half(max_q), half(loaded));
    let lower = Lanes2 {
        fu: fu0,
        fv: fv0,
        max_q: mq0,
        loaded: ld0,
    };
    let upper = Lanes2 {
        fu: fu1,
        fv: fv1,
        max_q: mq1,
        loaded: ld1,
    };
    lower.finish(upper)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn avx_and_sse2_give_the_same_bits() {
        if !std::arch::is_x86_feature_detected!("avx") {
            return;
        }
        for n_quads in 1..=5 {
            let quads: Vec<BallQuad> = (0..n_quads)
                .map(|k| {
                    let a: [f64; 4] = std::array::from_fn(|b| (4 * k + b) as f64 * 0.35);
                    BallQuad {
                        cos: a.map(f64::cos),
                        sin: a.map(f64::sin),
                        depth: std::array::from_fn(|b| if 4 * k + b == 5 { 3e-6 } else { 0.0 }),
                    }
                })
                .collect();
            for (u, v) in [(1e-5, 2e-6), (-3e-6, 7e-6), (0.0, 0.0)] {
                let a = hertz_sum_sse2::<true>(&quads, u, v, 1e-7);
                // SAFETY: AVX checked above.
                let b = unsafe { hertz_sum_avx::<true>(&quads, u, v, 1e-7) };
                assert_eq!(a, b, "{n_quads} quads, ({u}, {v})");
            }
        }
    }
}
