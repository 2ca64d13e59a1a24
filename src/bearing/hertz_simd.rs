//! The Hertz sum of the right-hand side in SIMD lanes: SSE2 (every x86-64) two balls at a
//! time, AVX four at a time where the CPU has it (checked at run time, so the library still
//! runs on any x86-64).
//!
//! Both give the same bits: even ball pairs accumulate in one set of lanes, odd pairs in
//! another, and the two sets are added at the end, which is exactly what the AVX register's
//! lower and upper halves do. Square root, products, sums and max are correctly rounded in
//! both instruction sets and no fused multiply-add is used.

use super::contact::{BallPair, HertzSums};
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

    /// Adds one pair of balls: δ = u cos + v sin − g − depth, q = max(δ, 0)^{3/2}.
    #[inline(always)]
    fn add<const STATS: bool>(&mut self, p: &BallPair, l: Load2) {
        // SAFETY: SSE2 is part of the x86-64 baseline; unaligned loads of [f64; 2] fields.
        unsafe {
            let c = _mm_loadu_pd(p.cos.as_ptr());
            let s = _mm_loadu_pd(p.sin.as_ptr());
            let depth = _mm_loadu_pd(p.depth.as_ptr());
            let zero = _mm_setzero_pd();
            let delta = _mm_sub_pd(
                _mm_sub_pd(_mm_add_pd(_mm_mul_pd(l.u, c), _mm_mul_pd(l.v, s)), l.g),
                depth,
            );
            let d = _mm_max_pd(delta, zero);
            let q = _mm_mul_pd(d, _mm_sqrt_pd(d));
            self.fu = _mm_add_pd(self.fu, _mm_mul_pd(q, c));
            self.fv = _mm_add_pd(self.fv, _mm_mul_pd(q, s));
            if STATS {
                let one = _mm_set1_pd(1.0);
                self.max_q = _mm_max_pd(self.max_q, q);
                let touching = _mm_and_pd(_mm_cmpgt_pd(delta, zero), one);
                self.loaded = _mm_add_pd(self.loaded, touching);
            }
        }
    }

    /// Lane-wise sum of the even-pair and the odd-pair lanes, then across the two lanes.
    #[inline(always)]
    fn finish(self, odd: Lanes2) -> HertzSums {
        let mut out = [0.0; 8];
        // SAFETY: SSE2 is part of the x86-64 baseline; stores into a local array.
        unsafe {
            let p = out.as_mut_ptr();
            _mm_storeu_pd(p, _mm_add_pd(self.fu, odd.fu));
            _mm_storeu_pd(p.add(2), _mm_add_pd(self.fv, odd.fv));
            _mm_storeu_pd(p.add(4), _mm_max_pd(self.max_q, odd.max_q));
            _mm_storeu_pd(p.add(6), _mm_add_pd(self.loaded, odd.loaded));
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

/// Σ max(δ,0)^{3/2} (cos, sin) over all balls, branch-free (an unloaded ball adds 0·√0), with
/// `STATS` also the largest max(δ,0)^{3/2} and the count of balls with δ > 0.
#[inline(always)]
pub(super) fn hertz_sum_pairs<const STATS: bool>(
    pairs: &[BallPair],
    u: f64,
    v: f64,
    g: f64,
) -> HertzSums {
    if std::arch::is_x86_feature_detected!("avx") {
        // SAFETY: the CPU has AVX (checked just above).
        unsafe { hertz_sum_avx::<STATS>(pairs, u, v, g) }
    } else {
        hertz_sum_sse2::<STATS>(pairs, u, v, g)
    }
}

#[inline(always)]
fn hertz_sum_sse2<const STATS: bool>(pairs: &[BallPair], u: f64, v: f64, g: f64) -> HertzSums {
    let l = broadcast(u, v, g);
    let (mut even, mut odd) = (Lanes2::zero(), Lanes2::zero());
    let mut quads = pairs.chunks_exact(2);
    for q in &mut quads {
        even.add::<STATS>(&q[0], l);
        odd.add::<STATS>(&q[1], l);
    }
    if let [p] = quads.remainder() {
        even.add::<STATS>(p, l);
    }
    even.finish(odd)
}

/// The same sums with two ball pairs per 256-bit register: the lower half takes the even
/// pairs, the upper half the odd ones.
#[target_feature(enable = "avx")]
#[inline]
unsafe fn hertz_sum_avx<const STATS: bool>(
    pairs: &[BallPair],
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
    let mut quads = pairs.chunks_exact(2);
    for q in &mut quads {
        // SAFETY: unaligned loads of the [f64; 2] fields of two pairs (hi, lo).
        let (c, s, depth) = unsafe {
            (
                _mm256_loadu2_m128d(q[1].cos.as_ptr(), q[0].cos.as_ptr()),
                _mm256_loadu2_m128d(q[1].sin.as_ptr(), q[0].sin.as_ptr()),
                _mm256_loadu2_m128d(q[1].depth.as_ptr(), q[0].depth.as_ptr()),
            )
        };
        let delta = _mm256_sub_pd(
            _mm256_sub_pd(
                _mm256_add_pd(_mm256_mul_pd(uu, c), _mm256_mul_pd(vv, s)),
                gg,
            ),
            depth,
        );
        // Four balls outside the load zone add exactly nothing (0·√0): skip their square
        // roots, the slowest instruction here. Which quads are loaded changes only as balls
        // enter or leave the load zone, so the branch is well predicted.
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
    let mut even = Lanes2 {
        fu: fu0,
        fv: fv0,
        max_q: mq0,
        loaded: ld0,
    };
    let odd = Lanes2 {
        fu: fu1,
        fv: fv1,
        max_q: mq1,
        loaded: ld1,
    };
    if let [p] = quads.remainder() {
        even.add::<STATS>(p, broadcast(u, v, g));
    }
    even.finish(odd)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn avx_and_sse2_give_the_same_bits() {
        if !std::arch::is_x86_feature_detected!("avx") {
            return;
        }
        for n_pairs in 1..=9 {
            let pairs: Vec<BallPair> = (0..n_pairs)
                .map(|k| {
                    let a = [k as f64 * 0.7, k as f64 * 0.7 + 0.35];
                    BallPair {
                        cos: [a[0].cos(), a[1].cos()],
                        sin: [a[0].sin(), a[1].sin()],
                        depth: [0.0, if k == 2 { 3e-6 } else { 0.0 }],
                    }
                })
                .collect();
            for (u, v) in [(1e-5, 2e-6), (-3e-6, 7e-6), (0.0, 0.0)] {
                let a = hertz_sum_sse2::<true>(&pairs, u, v, 1e-7);
                // SAFETY: AVX checked above.
                let b = unsafe { hertz_sum_avx::<true>(&pairs, u, v, 1e-7) };
                assert_eq!(a, b, "{n_pairs} pairs, ({u}, {v})");
            }
        }
    }
}
