//! The Hertz sum of the right-hand side with AVX and FMA, four balls per instruction, where
//! the CPU has both (checked at run time, so the library still runs on any x86-64: elsewhere
//! the portable sum in `contact` runs the same operations one ball at a time, with the same
//! bits: square root, products, sums, fused multiply-adds and max are correctly rounded in
//! both).

use super::contact::{BallQuad, HertzSums};
use std::arch::x86_64::*;

/// Σ max(δ,0)^{3/2} (cos, sin) over all balls, with `STATS` also the largest max(δ,0)^{3/2}
/// and the count of balls with δ > 0. An unloaded ball adds exactly nothing (0·√0), and four
/// balls outside the load zone are skipped whole: their square roots are the slowest
/// instructions here, and which quads are loaded changes only as balls enter or leave the load
/// zone, so the branch is well predicted.
///
/// The sum is on the critical path of every stage of a step (the next stage's state waits for
/// this force), so δ takes two fused multiply-adds after (u, v) are known, not two products,
/// a sum and two differences.
///
/// # Safety
/// The CPU must have AVX and FMA.
#[target_feature(enable = "avx,fma")]
#[inline]
pub(super) unsafe fn hertz_sum_avx<const STATS: bool>(
    quads: &[BallQuad],
    u: f64,
    v: f64,
    g: f64,
) -> HertzSums {
    let (uu, vv, neg_g, zero, one) = (
        _mm256_set1_pd(u),
        _mm256_set1_pd(v),
        _mm256_set1_pd(0.0 - g),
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
        let offset = _mm256_sub_pd(neg_g, depth);
        let delta = _mm256_fmadd_pd(uu, c, _mm256_fmadd_pd(vv, s, offset));
        let touching = _mm256_cmp_pd::<_CMP_GT_OQ>(delta, zero);
        if _mm256_movemask_pd(touching) == 0 {
            continue;
        }
        let d = _mm256_max_pd(delta, zero);
        let q = _mm256_mul_pd(d, _mm256_sqrt_pd(d));
        fu = _mm256_fmadd_pd(q, c, fu);
        fv = _mm256_fmadd_pd(q, s, fv);
        if STATS {
            max_q = _mm256_max_pd(max_q, q);
            loaded = _mm256_add_pd(loaded, _mm256_and_pd(touching, one));
        }
    }
    // lanes 0 + 2 and 1 + 3, then the two: in registers, not through memory
    let low = |x: __m256d| _mm256_castpd256_pd128(x);
    let high = |x: __m256d| _mm256_extractf128_pd::<1>(x);
    let sum = |x: __m256d| {
        let s = _mm_add_pd(low(x), high(x));
        _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)))
    };
    let (max_q, loaded) = if STATS {
        let m = _mm_max_pd(low(max_q), high(max_q));
        let m = _mm_cvtsd_f64(_mm_max_sd(m, _mm_unpackhi_pd(m, m)));
        (m, sum(loaded) as u32)
    } else {
        (0.0, 0)
    };
    HertzSums {
        fu: sum(fu),
        fv: sum(fv),
        max_q,
        loaded,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bearing::contact::hertz_sum_portable;

    fn bits(h: HertzSums) -> (u64, u64, u64, u32) {
        (h.fu.to_bits(), h.fv.to_bits(), h.max_q.to_bits(), h.loaded)
    }

    #[test]
    fn avx_and_portable_give_the_same_bits() {
        if !crate::cpu::has_avx_fma() {
            return;
        }
        // Quads of balls around the bearing, one ball over a spall, and a padding quad (what
        // BallSet appends) or a quad wholly out of the load zone between loaded ones.
        let quad = |k: usize| {
            let a: [f64; 4] = std::array::from_fn(|b| (4 * k + b) as f64 * 0.35);
            BallQuad {
                cos: a.map(f64::cos),
                sin: a.map(f64::sin),
                depth: std::array::from_fn(|b| if 4 * k + b == 5 { 3e-6 } else { 0.0 }),
            }
        };
        let far = BallQuad {
            cos: [0.0; 4],
            sin: [0.0; 4],
            depth: [1.0; 4],
        };
        let mut sets: Vec<Vec<BallQuad>> = (1..=5).map(|n| (0..n).map(quad).collect()).collect();
        sets.push(vec![quad(0), far, quad(2)]);
        sets.push(vec![quad(0), quad(1), far]);
        let loads = [
            (1e-5, 2e-6),
            (-3e-6, 7e-6),
            (0.0, 0.0),
            (f64::NAN, 1e-6),
            (f64::INFINITY, 0.0),
        ];
        for quads in &sets {
            for (u, v) in loads {
                for g in [1e-7, 0.0] {
                    let case = format!("{} quads, ({u}, {v}), g {g}", quads.len());
                    // SAFETY: AVX and FMA checked above.
                    let (with, without) = unsafe {
                        (
                            hertz_sum_avx::<true>(quads, u, v, g),
                            hertz_sum_avx::<false>(quads, u, v, g),
                        )
                    };
                    let portable = hertz_sum_portable::<true>(quads, u, v, g);
                    assert_eq!(bits(with), bits(portable), "{case}");
                    let portable = hertz_sum_portable::<false>(quads, u, v, g);
                    assert_eq!(
                        (without.fu.to_bits(), without.fv.to_bits()),
                        (portable.fu.to_bits(), portable.fv.to_bits()),
                        "{case}, no statistics"
                    );
                }
            }
        }
    }
}
