//! The kernels in plain Rust, for any CPU: the operations of `avx.rs` one lane at a time, in
//! its order, so the bits are the same.

use super::{BallQuad, HertzSums};

/// The Hertz sum one ball at a time, with the AVX sum's operations in its order: lane b of
/// every quad accumulates apart, lanes 0 + 2 and 1 + 3 are added, then the two. δ = u cos +
/// v sin − g − depth takes two fused multiply-adds, and so does each force component's sum.
#[inline(always)]
pub(super) fn hertz_sum<const STATS: bool>(
    quads: &[BallQuad],
    u: f64,
    v: f64,
    g: f64,
) -> HertzSums {
    let (mut fu, mut fv, mut max_q) = ([0.0; 4], [0.0; 4], [0.0f64; 4]);
    let mut loaded = 0;
    for p in quads {
        for b in 0..4 {
            let delta = u.mul_add(p.cos[b], v.mul_add(p.sin[b], (0.0 - g) - p.depth[b]));
            let d = if delta > 0.0 { delta } else { 0.0 };
            let q = d * d.sqrt();
            fu[b] = q.mul_add(p.cos[b], fu[b]);
            fv[b] = q.mul_add(p.sin[b], fv[b]);
            if STATS {
                max_q[b] = max_q[b].max(q);
                loaded += u32::from(delta > 0.0);
            }
        }
    }
    HertzSums {
        fu: (fu[0] + fu[2]) + (fu[1] + fu[3]),
        fv: (fv[0] + fv[2]) + (fv[1] + fv[3]),
        max_q: max_q[0].max(max_q[2]).max(max_q[1].max(max_q[3])),
        loaded,
    }
}

/// The stage combination (see `Isa::combination`) of the components `from..N`: all of them
/// here, the tail past the last group of four in the AVX kernel.
// An index loop over several arrays reads like the formula.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
pub(super) fn combination<const N: usize, const M: usize>(
    from: usize,
    y: Option<&[f64; N]>,
    h: f64,
    a: [f64; M],
    k: [&[f64; N]; M],
    out: &mut [f64; N],
) {
    // With a state the newest term goes last; without one all M go into the sum.
    let summed = if y.is_some() { M - 1 } else { M };
    let h_newest = h * a[M - 1];
    for i in from..N {
        let mut s = a[0] * k[0][i];
        for m in 1..summed {
            s = a[m].mul_add(k[m][i], s);
        }
        out[i] = match y {
            Some(y) => h_newest.mul_add(k[M - 1][i], h.mul_add(s, y[i])),
            None => h * s,
        };
    }
}

/// The pairs one at a time.
#[inline(always)]
pub(super) fn put_pairs<const P: usize>(out: &mut [f64], p: [[f64; 2]; P]) {
    // one check for all the stores
    assert!(out.len() >= 2 * P);
    for (k, pair) in p.iter().enumerate() {
        out[2 * k..2 * k + 2].copy_from_slice(pair);
    }
}
