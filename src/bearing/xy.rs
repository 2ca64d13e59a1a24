//! (x, y) pairs for the right-hand sides.

/// An (x, y) pair. The right-hand sides are written on pairs so that both axes go through the
/// same vector instructions (each operation is element-wise, so the bits are those of the
/// scalar formulas).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Xy(pub [f64; 2]);

impl Xy {
    #[inline(always)]
    pub fn at(y: &[f64], i: usize) -> Xy {
        Xy([y[i], y[i + 1]])
    }

    #[inline(always)]
    pub fn put(self, out: &mut [f64], i: usize) {
        out[i..i + 2].copy_from_slice(&self.0);
    }

    /// self · k + add, each component by one fused multiply-add.
    #[inline(always)]
    pub fn mul_add(self, k: f64, add: Xy) -> Xy {
        Xy([
            self.0[0].mul_add(k, add.0[0]),
            self.0[1].mul_add(k, add.0[1]),
        ])
    }
}

impl std::ops::Add for Xy {
    type Output = Xy;
    #[inline(always)]
    fn add(self, o: Xy) -> Xy {
        Xy([self.0[0] + o.0[0], self.0[1] + o.0[1]])
    }
}

impl std::ops::Sub for Xy {
    type Output = Xy;
    #[inline(always)]
    fn sub(self, o: Xy) -> Xy {
        Xy([self.0[0] - o.0[0], self.0[1] - o.0[1]])
    }
}

impl std::ops::Mul<f64> for Xy {
    type Output = Xy;
    #[inline(always)]
    fn mul(self, k: f64) -> Xy {
        Xy([self.0[0] * k, self.0[1] * k])
    }
}

impl std::ops::Neg for Xy {
    type Output = Xy;
    #[inline(always)]
    fn neg(self) -> Xy {
        Xy([-self.0[0], -self.0[1]])
    }
}

/// Writes the pairs `p` to `out[0..2P]`. With `avx` (only true on a CPU with AVX and FMA), two pairs
/// per 256-bit store: the integrator's AVX stage combinations read four components per load,
/// and a load is forwarded from one store but waits for two narrower ones to reach the cache.
#[inline(always)]
pub fn put_pairs<const P: usize>(out: &mut [f64], p: [Xy; P], avx: bool) {
    assert!(out.len() >= 2 * P);
    #[cfg(target_arch = "x86_64")]
    if avx && P.is_multiple_of(2) {
        use std::arch::x86_64::*;
        for q in 0..P / 2 {
            // SAFETY: the caller detected AVX (with FMA); the store writes out[4q..4q + 4], inside `out`
            // (asserted above).
            unsafe {
                let lo = _mm_loadu_pd(p[2 * q].0.as_ptr());
                let hi = _mm_loadu_pd(p[2 * q + 1].0.as_ptr());
                _mm256_storeu_pd(out.as_mut_ptr().add(4 * q), _mm256_set_m128d(hi, lo));
            }
        }
        return;
    }
    let _ = avx;
    for (k, pair) in p.iter().enumerate() {
        pair.put(out, 2 * k);
    }
}
