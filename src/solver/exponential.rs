//! An exponential Runge–Kutta integrator for ẏ = A y + g(t, y) with a constant linear part A:
//! Cox & Matthews' ETDRK4 (J. Comput. Phys. 176, 2002, eqs. 26–29), with an embedded
//! third-order solution from one more (first-same-as-last) stage, step-size control, dense
//! output by variation of constants, and exact stops at caller-given breakpoints.
//!
//! A is split into its connected blocks and each block diagonalised once (complex eigenpairs,
//! nalgebra), so that e^{hA} and the φ-functions are scalars per mode and cheap for any h: the
//! linear motion is integrated exactly whatever the step, and only g — the Hertz forces in the
//! bearing — is approximated (by the quadratic through its values at the stages, integrated
//! against e^{(h−s)A}). A block that is not diagonalisable (a repeated eigenvalue) is left to g.
//! One mode of each conjugate pair is kept (see `Modal`), and the step sizes are rounded down
//! to a geometric ladder so that their coefficients repeat and are cached (see `on_ladder`).
//!
//! In modal coordinates z = V⁻¹ y and n = V⁻¹ g, with E = e^{hλ}, E½ = e^{hλ/2}, φ_k = φ_k(hλ):
//!
//! ```text
//! a  = E½ u + (h/2) φ₁(hλ/2) n(u)
//! b  = E½ u + (h/2) φ₁(hλ/2) n(a)
//! c  = E½ a + (h/2) φ₁(hλ/2) (2 n(b) − n(u))
//! u⁺ = E u + h [(φ₁ − 3φ₂ + 4φ₃) n(u) + 2 (φ₂ − 2φ₃)(n(a) + n(b)) + (4φ₃ − φ₂) n(c)]
//! ```
//!
//! The weights are those of the quadratic through n(u), ½(n(a) + n(b)), n(c) at 0, ½, 1;
//! putting n(u⁺) in the place of n(c) gives a third-order solution (with A = 0 it is Kutta's
//! Simpson rule with the stages of RK4, which meets the four conditions of order three), so the
//! error estimate is h (4φ₃ − φ₂)(n(c) − n(u⁺)), O(h⁴), and n(u⁺) is the next step's n(u).
//!
//! The integrator is a plain value: cloning it is a snapshot, and its serialized form holds A,
//! from which the decomposition is rebuilt (deterministically) when it is read back.

// Index loops over modes and components read like the formulas they implement.
#![allow(clippy::needless_range_loop)]

use super::dopri5::{StepFailure, check_restored_step, step_towards, work_limit};
use super::{STAGES, SolverStats, System, array_serde};
use crate::simd::{ForIsa, Isa};
use nalgebra::{Complex, DMatrix, DVector};
use serde::{Deserialize, Serialize};

type C = Complex<f64>;

/// Right-hand-side evaluations per step (the fifth stage is the next step's first).
pub const EXP_STAGES: usize = 4;

const SAFETY: f64 = 0.9;
const MAX_SHRINK: f64 = 0.2;
/// Growth per accepted step (not after a rejection). Not tuned: with it about one step in
/// ten is rejected in the fault cases without the step-size ladder, one in fourteen with it
/// (docs/model.md §7; 1.15–2 change the evaluations by under 1 %).
const MAX_GROW: f64 = 1.5;

/// The step of the first attempt, and the scale of a step for the underflow and work limits,
/// is at most this (s): the error control, not a cap, sets the step.
const FIRST_STEP: f64 = 1e-6;

/// The constant linear part of a system ẏ = A y + g(t, y), and the linear functionals of the
/// state the error control watches besides the components.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearPart<const N: usize> {
    /// A.
    pub matrix: [[f64; N]; N],
    /// Quantities w·y under error control like the components, each with its absolute
    /// tolerance: a quantity far smaller than the components it is made of (a resonator's
    /// motion relative to the housing it sits on) is invisible in their norm.
    pub watched: Vec<Watched<N>>,
}

/// A linear functional of the state under error control (see [`LinearPart::watched`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Watched<const N: usize> {
    /// w.
    pub weights: [f64; N],
    /// Its absolute tolerance.
    pub abs_tol: f64,
    /// Its relative tolerance.
    pub rel_tol: f64,
}

impl<const N: usize> LinearPart<N> {
    /// A with nothing watched but the components.
    pub fn plain(matrix: [[f64; N]; N]) -> Self {
        LinearPart {
            matrix,
            watched: vec![],
        }
    }
}

/// The modal decomposition of the linear part, by connected blocks of A, kept to one mode of
/// each conjugate pair. A real y has conjugate coordinates on conjugate modes, so a pair's
/// share of y is twice the real part of one of them: every per-mode operation (the stages'
/// combinations, the coefficients, the transforms) is done once per pair, half the complex
/// arithmetic of the full set. The modal arrays hold the kept modes in their first `kept`
/// entries and zeros after them.
#[derive(Debug, Clone, PartialEq)]
struct Modal {
    /// How many modes are kept: one of each conjugate pair and every real mode.
    kept: usize,
    /// The kept modes' distinct eigenvalues (the axes' blocks are alike: their coefficients
    /// are computed once for both).
    distinct: Vec<C>,
    /// Per kept mode: its eigenvalue's index into `distinct`.
    eigenvalue_of: Vec<usize>,
    /// Per kept mode: its eigenvalue (0 for a block left to g: its modes are those of A = 0).
    eigenvalues: Vec<C>,
    /// V⁻¹'s rows of the kept modes, its non-zero entries as (mode, component, entry):
    /// z_r = Σ entry · x_component.
    rows: Vec<(usize, usize, C)>,
    /// V's columns of the kept modes, doubled for a pair (its partner adds the conjugate):
    /// their real and imaginary parts, N entries a mode, dense (y = Σ_r Re(column_r z_r) as
    /// whole-length loops the compiler vectorises).
    columns_re: Vec<f64>,
    columns_im: Vec<f64>,
    /// Per mode of the full set, in the saved layout (the blocks in order, each block's modes
    /// in the decomposition's order): its kept mode, and whether it is that mode's conjugate.
    full: Vec<(usize, bool)>,
}

impl Modal {
    /// Splits `a` into connected blocks and diagonalises each; a block whose eigenvectors are
    /// not independent to 1e-8 is dropped from the linear part (its terms stay in g).
    fn new<const N: usize>(a: &[[f64; N]; N]) -> Modal {
        // connected components of the graph i ~ j where A_ij or A_ji ≠ 0 (union-find)
        let mut parent: Vec<usize> = (0..N).collect();
        fn root(p: &mut [usize], mut i: usize) -> usize {
            while p[i] != i {
                p[i] = p[p[i]];
                i = p[i];
            }
            i
        }
        for i in 0..N {
            for j in 0..N {
                if a[i][j] != 0.0 {
                    let (ri, rj) = (root(&mut parent, i), root(&mut parent, j));
                    if ri != rj {
                        parent[ri.max(rj)] = ri.min(rj);
                    }
                }
            }
        }
        let mut groups: Vec<Vec<usize>> = vec![];
        let mut group_of = vec![usize::MAX; N];
        for i in 0..N {
            let r = root(&mut parent, i);
            if group_of[r] == usize::MAX {
                group_of[r] = groups.len();
                groups.push(vec![]);
            }
            groups[group_of[r]].push(i);
        }
        let mut modal = Modal {
            kept: 0,
            distinct: vec![],
            eigenvalue_of: vec![],
            eigenvalues: vec![],
            rows: vec![],
            columns_re: vec![],
            columns_im: vec![],
            full: vec![],
        };
        for comps in groups {
            let b = comps.len();
            let sub = DMatrix::from_fn(b, b, |i, j| a[comps[i]][comps[j]]);
            let (lambda, v, vinv) = match diagonalise(&sub) {
                Some(d) => d,
                // left to g: the block's modes are those of A = 0
                None => {
                    let id = DMatrix::<C>::identity(b, b);
                    (vec![C::new(0.0, 0.0); b], id.clone(), id)
                }
            };
            // a mode whose eigenvalue and vector are an earlier unpaired mode's conjugates
            // is that mode's partner (`diagonalise` gives conjugate eigenvalues conjugate
            // vectors)
            let mut partner_of: Vec<Option<usize>> = vec![None; b];
            let mut paired = vec![false; b];
            for j in 0..b {
                let conjugate = |k: usize| {
                    lambda[j].im != 0.0
                        && lambda[k] == lambda[j].conj()
                        && (0..b).all(|i| v[(i, k)].conj() == v[(i, j)])
                };
                if let Some(k) =
                    (0..j).find(|&k| partner_of[k].is_none() && !paired[k] && conjugate(k))
                {
                    partner_of[j] = Some(k);
                    paired[k] = true;
                }
            }
            let mut kept_of = vec![usize::MAX; b];
            for j in 0..b {
                if let Some(k) = partner_of[j] {
                    modal.full.push((kept_of[k], true));
                    continue;
                }
                let r = modal.kept;
                modal.kept += 1;
                kept_of[j] = r;
                modal.full.push((r, false));
                let l = lambda[j];
                let d = match modal.distinct.iter().position(|&d| d == l) {
                    Some(d) => d,
                    None => {
                        modal.distinct.push(l);
                        modal.distinct.len() - 1
                    }
                };
                modal.eigenvalue_of.push(d);
                modal.eigenvalues.push(l);
                let share = if paired[j] { 2.0 } else { 1.0 };
                let (mut re, mut im) = ([0.0; N], [0.0; N]);
                for (i, &ci) in comps.iter().enumerate() {
                    if vinv[(j, i)] != C::new(0.0, 0.0) {
                        modal.rows.push((r, ci, vinv[(j, i)]));
                    }
                    (re[ci], im[ci]) = (v[(i, j)].re * share, v[(i, j)].im * share);
                }
                modal.columns_re.extend(re);
                modal.columns_im.extend(im);
            }
        }
        modal
    }

    /// z = V⁻¹ x (the kept modes).
    #[inline(always)]
    fn to_modal<const N: usize>(&self, x: &[f64; N]) -> [C; N] {
        let mut z = [C::new(0.0, 0.0); N];
        for &(r, i, w) in &self.rows {
            z[r] += w * x[i];
        }
        z
    }

    /// y = Re(V z) over the full set of modes, from the kept ones.
    #[inline(always)]
    fn to_physical<const N: usize>(&self, z: &[C; N]) -> [f64; N] {
        let mut y = [0.0; N];
        let columns = self
            .columns_re
            .chunks_exact(N)
            .zip(self.columns_im.chunks_exact(N));
        for ((re, im), z) in columns.zip(z) {
            for ((y, re), im) in y.iter_mut().zip(re).zip(im) {
                *y += re * z.re - im * z.im;
            }
        }
        y
    }

    /// The coordinates of the full set of modes (the saved layout) from the kept ones.
    fn expand<const N: usize>(&self, z: &[C; N]) -> [C; N] {
        let mut full = [C::new(0.0, 0.0); N];
        for (m, &(r, conjugate)) in self.full.iter().enumerate() {
            full[m] = if conjugate { z[r].conj() } else { z[r] };
        }
        full
    }

    /// The kept modes' coordinates from the full set's (the inverse of [`Modal::expand`]).
    fn compress<const N: usize>(&self, full: &[C; N]) -> [C; N] {
        let mut z = [C::new(0.0, 0.0); N];
        for (m, &(r, conjugate)) in self.full.iter().enumerate() {
            if !conjugate {
                z[r] = full[m];
            }
        }
        z
    }
}

/// D = diag(2^k) with D⁻¹ A D balanced (Parlett & Reinsch: each index's off-diagonal row and
/// column norms within a factor of two), by powers of two so that the scaling is exact. A
/// mechanical block mixes entries of 1 (ẋ = v) with k/m ≈ 1e10: unbalanced, the eigenvectors'
/// rounding (≈ ε times the largest entry) is a 1e-6 error in the unit entries, which showed as a
/// constant offset of the healthy sensor signal.
fn balancing(a: &DMatrix<f64>) -> Vec<f64> {
    let b = a.nrows();
    let mut d = vec![1.0; b];
    for _ in 0..64 {
        let mut changed = false;
        for i in 0..b {
            let (mut c, mut r) = (0.0, 0.0);
            for j in 0..b {
                if j != i {
                    c += (a[(j, i)] * d[i] / d[j]).abs();
                    r += (a[(i, j)] * d[j] / d[i]).abs();
                }
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let mut f = 1.0;
            while c * f * f < 0.5 * r {
                f *= 2.0;
            }
            while c * f * f > 2.0 * r {
                f *= 0.5;
            }
            if f != 1.0 {
                d[i] *= f;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    d
}

/// The eigenvalues, V and V⁻¹ of a real square block, or None when its eigenvectors are not
/// independent (the reconstruction V Λ V⁻¹ of the balanced block misses it by more than 1e-8
/// of its size). Eigenvectors by inverse iteration, eigenvalues refined by the two-sided
/// Rayleigh quotient; conjugate eigenvalues get conjugate vectors.
fn diagonalise(a: &DMatrix<f64>) -> Option<(Vec<C>, DMatrix<C>, DMatrix<C>)> {
    let b = a.nrows();
    if !a.iter().all(|x| x.is_finite()) {
        return None;
    }
    let d = balancing(a);
    let ab = DMatrix::from_fn(b, b, |i, j| a[(i, j)] * d[j] / d[i]);
    let norm = ab.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if norm == 0.0 {
        let id = DMatrix::<C>::identity(b, b);
        return Some((vec![C::new(0.0, 0.0); b], id.clone(), id));
    }
    let ac = ab.map(|x| C::new(x, 0.0));
    let mut lambda: Vec<C> = ab.clone().complex_eigenvalues().iter().copied().collect();
    let mut v = DMatrix::<C>::zeros(b, b);
    for j in 0..b {
        let l = lambda[j];
        if let Some(k) = (0..j).find(|&k| lambda[k] == l.conj() && l.im != 0.0) {
            let col = v.column(k).map(|x| x.conj());
            v.set_column(j, &col);
            continue;
        }
        // inverse iteration, shifted a little off the eigenvalue along itself (so that
        // conjugate eigenvalues would have conjugate shifts)
        let off = if l.norm() > 0.0 {
            l / l.norm()
        } else {
            C::new(1.0, 0.0)
        };
        let shift = l + off * (1e-10 * norm);
        let m = &ac - DMatrix::<C>::identity(b, b) * shift;
        let lu = m.lu();
        let mut x = DVector::<C>::from_fn(b, |i, _| C::new(1.0 + 0.1 * i as f64, 0.0));
        for _ in 0..3 {
            x = lu.solve(&x)?;
            let n = x.norm();
            if !(n.is_finite() && n > 0.0) {
                return None;
            }
            x /= C::new(n, 0.0);
        }
        // a fixed phase (the largest component real positive)
        let k = (0..b)
            .max_by(|&p, &q| x[p].norm().total_cmp(&x[q].norm()))
            .unwrap_or(0);
        let phase = x[k] / C::new(x[k].norm(), 0.0);
        x /= phase;
        v.set_column(j, &x);
    }
    let vinv = v.clone().try_inverse()?;
    // λ_j = (V⁻¹ A V)_jj: accurate to rounding of the balanced entries
    let av = &ac * &v;
    for j in 0..b {
        let q = (vinv.row(j) * av.column(j))[(0, 0)];
        if lambda[j].im == 0.0 {
            lambda[j] = C::new(q.re, 0.0);
        } else {
            lambda[j] = q;
        }
    }
    for j in 0..b {
        if let Some(k) = (0..j).find(|&k| v.column(k).map(|x| x.conj()) == v.column(j)) {
            lambda[j] = lambda[k].conj();
        }
    }
    let lam = DMatrix::<C>::from_diagonal(&DVector::from_vec(lambda.clone()));
    let back = &v * lam * &vinv;
    let miss = (back - &ac).iter().fold(0.0f64, |m, x| m.max(x.norm()));
    if miss > 1e-8 * norm {
        return None;
    }
    // undo the balancing: A = D A_b D⁻¹, so V = D V_b and V⁻¹ = V_b⁻¹ D⁻¹
    let v = DMatrix::from_fn(b, b, |i, j| v[(i, j)] * d[i]);
    let vinv = DMatrix::from_fn(b, b, |i, j| vinv[(i, j)] / d[j]);
    Some((lambda, v, vinv))
}

/// 1/(m + 3)! for m < 24: the coefficients of φ₃'s series.
const PHI3_SERIES: [f64; 24] = {
    let mut c = [0.0; 24];
    let mut f = 6.0; // 3!
    let mut m = 0;
    while m < 24 {
        c[m] = 1.0 / f;
        f *= (m + 4) as f64;
        m += 1;
    }
    c
};

/// The series' tiers: (|z|² below, terms of φ₃'s series). The first term left out,
/// |z|^M / (M + 3)!, is below 1e-18 (≈ 1e-17 of φ₃) at each tier's edge: a short series where
/// |z| is small (the dense output's θh|λ| and the housing's h|λ| mostly are).
const PHI3_TIERS: [(f64, usize); 4] = [(0.01, 10), (0.09, 12), (0.5625, 16), (2.25, 20)];
/// ...and the tier [`phis_lanes`] adds: the series to |z| < 2.5, where a lane's recurrences
/// would need a complex exponential of their own.
const LANES_TIER: (f64, usize) = (6.25, 24);

/// Arguments [`phis_lanes`] takes at once.
const LANES: usize = 4;

/// e^z and φ₁(z), φ₂(z), φ₃(z) (φ_k(z) = Σ_m z^m / (m + k)!): by the series where |z| < 1.5
/// (the recurrences φ_{k+1} = (φ_k − 1/k!)/z would cancel), by the recurrences elsewhere.
#[inline(always)]
fn phis(z: C) -> [C; 4] {
    let r2 = z.norm_sqr();
    if r2 == 0.0 {
        // a quadrature's mode, or a block left to g
        [
            C::new(1.0, 0.0),
            C::new(1.0, 0.0),
            C::new(0.5, 0.0),
            C::new(PHI3_SERIES[0], 0.0),
        ]
    } else if r2 < PHI3_TIERS[3].0 {
        let terms = PHI3_TIERS
            .iter()
            .find(|&&(below, _)| r2 < below)
            .map_or(PHI3_SERIES.len(), |&(_, terms)| terms);
        // φ₃ by its series (Horner), then upwards
        let mut p3 = C::new(PHI3_SERIES[terms - 1], 0.0);
        for m in (0..terms - 1).rev() {
            p3 = p3 * z + PHI3_SERIES[m];
        }
        let p2 = p3 * z + 0.5;
        let p1 = p2 * z + 1.0;
        let e = p1 * z + 1.0;
        [e, p1, p2, p3]
    } else {
        let e = z.exp();
        let p1 = (e - 1.0) / z;
        let p2 = (p1 - 1.0) / z;
        let p3 = (p2 - 0.5) / z;
        [e, p1, p2, p3]
    }
}

/// [`phis`] of up to [`LANES`] arguments at once, for the dense output: φ₃'s series of all of
/// them in one Horner loop over the lanes (which the compiler vectorises), to the tier of the
/// largest; an argument past [`LANES_TIER`] by [`phis`].
#[inline(always)]
fn phis_lanes(z: &[C]) -> [[C; 4]; LANES] {
    debug_assert!(z.len() <= LANES);
    let (mut re, mut im) = ([0.0; LANES], [0.0; LANES]);
    let mut r2_max = 0.0f64;
    for (l, z) in z.iter().enumerate() {
        (re[l], im[l]) = (z.re, z.im);
        r2_max = r2_max.max(z.norm_sqr());
    }
    let terms = PHI3_TIERS
        .iter()
        .find(|&&(below, _)| r2_max < below)
        .map_or(LANES_TIER.1, |&(_, terms)| terms);
    let (mut pr, mut pi) = ([PHI3_SERIES[terms - 1]; LANES], [0.0; LANES]);
    for m in (0..terms - 1).rev() {
        let c = PHI3_SERIES[m];
        for l in 0..LANES {
            let r = pr[l] * re[l] - pi[l] * im[l] + c;
            pi[l] = pr[l] * im[l] + pi[l] * re[l];
            pr[l] = r;
        }
    }
    let mut out = [[C::new(0.0, 0.0); 4]; LANES];
    for (l, &z) in z.iter().enumerate() {
        out[l] = if z.norm_sqr() < LANES_TIER.0 {
            let p3 = C::new(pr[l], pi[l]);
            let p2 = p3 * z + 0.5;
            let p1 = p2 * z + 1.0;
            [p1 * z + 1.0, p1, p2, p3]
        } else {
            phis(z)
        };
    }
    out
}

/// A step's coefficients per eigenvalue λ: E½ = e^{hλ/2}, P½ = (h/2) φ₁(hλ/2), E = e^{hλ},
/// W₀ = h (φ₁ − 3φ₂ + 4φ₃), W½ = h (φ₂ − 2φ₃), W₁ = h (4φ₃ − φ₂) (all at hλ).
#[inline(always)]
fn step_coefficients(lambda: C, h: f64) -> [C; 6] {
    let [e_half, p1_half, ..] = phis(lambda * (0.5 * h));
    let [e, p1, p2, p3] = phis(lambda * h);
    [
        e_half,
        p1_half * (0.5 * h),
        e,
        (p1 - p2 * 3.0 + p3 * 4.0) * h,
        (p2 - p3 * 2.0) * h,
        (p3 * 4.0 - p2) * h,
    ]
}

/// The exponential integrator of an `N`-state system whose last `Q` components are
/// quadratures (outside the error control, as in [`super::Dopri5`]), with a constant linear
/// part given at the start.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(try_from = "Saved<N, Q>", into = "Saved<N, Q>")]
pub struct Etdrk4<const N: usize, const Q: usize = 0> {
    saved: Saved<N, Q>,
    modal: Modal,
    coefficients: CoefficientCache,
}

/// Leading mantissa bits a tried step size keeps ([`on_ladder`]): 3, rungs 2^e (1 + k/8).
const LADDER_SHIFT: u32 = f64::MANTISSA_DIGITS - 1 - 3;
/// Slots of the [`CoefficientCache`]: 8 rungs an octave, four octaves.
const CACHE_SLOTS: usize = 32;

/// The step size the error control asks for, rounded down to a geometric ladder of 8 rungs an
/// octave (at most 12.5 % smaller; ≈ 4 % on average), so that step sizes repeat and their
/// coefficients come from the [`CoefficientCache`]. Exact (a bit mask): the same on every
/// machine.
#[inline(always)]
fn on_ladder(h: f64) -> f64 {
    if h.is_finite() && h > 0.0 {
        f64::from_bits(h.to_bits() & !((1u64 << LADDER_SHIFT) - 1))
    } else {
        h
    }
}

/// The step coefficients ([`step_coefficients`]) of recent step sizes per distinct eigenvalue,
/// direct-mapped by the step size's exponent and leading mantissa bits. They are a function of
/// h alone, so a hit gives the bits a computation would: the cache is not part of the state.
#[derive(Debug, Clone)]
struct CoefficientCache {
    /// The step size each slot holds (NaN: none).
    keys: [f64; CACHE_SLOTS],
    /// The coefficients, slot · (distinct eigenvalues) + eigenvalue.
    table: Vec<[C; 6]>,
}

impl CoefficientCache {
    fn new(distinct: usize) -> Self {
        CoefficientCache {
            keys: [f64::NAN; CACHE_SLOTS],
            table: vec![[C::new(0.0, 0.0); 6]; CACHE_SLOTS * distinct],
        }
    }

    /// The coefficients of a step of size h, per eigenvalue of `distinct`.
    #[inline(always)]
    fn get(&mut self, h: f64, distinct: &[C]) -> &[[C; 6]] {
        let slot = (h.to_bits() >> LADDER_SHIFT) as usize % CACHE_SLOTS;
        let rows = slot * distinct.len()..(slot + 1) * distinct.len();
        if self.keys[slot] != h {
            for (c, &l) in self.table[rows.clone()].iter_mut().zip(distinct) {
                *c = step_coefficients(l, h);
            }
            self.keys[slot] = h;
        }
        &self.table[rows]
    }
}

/// What a snapshot holds: everything but the decomposition, which is rebuilt from `linear`.
/// The modal arrays are saved over the full set of modes (a pair's partner as the conjugate):
/// [`Etdrk4`] keeps the kept modes' in their first entries and converts.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Saved<const N: usize, const Q: usize> {
    t: f64,
    #[serde(with = "array_serde")]
    y: [f64; N],
    /// Modal coordinates of y (the integrator's own state; y is their physical image).
    #[serde(with = "complex_serde")]
    z: [C; N],
    /// n(t, y) = V⁻¹ g(t, y): the first stage of the next step. Valid when `derivative_valid`.
    #[serde(with = "complex_serde")]
    n_start: [C; N],
    derivative_valid: bool,
    /// Proposed size of the next step (0: not chosen yet).
    h: f64,
    rel_tol: f64,
    #[serde(with = "array_serde")]
    abs_tol: [f64; N],
    max_step: f64,
    /// A, row-major.
    linear: Vec<f64>,
    /// The watched functionals: (weights, absolute tolerance, relative tolerance).
    watched: Vec<(Vec<f64>, f64, f64)>,
    /// The last accepted step [t_prev, t_prev + h_prev]: its start in modal coordinates and
    /// the quadratic forcing p₀ + p₁ σ + p₂ σ² (σ = s / h_prev) of its dense output.
    t_prev: f64,
    h_prev: f64,
    #[serde(with = "complex_serde")]
    z_prev: [C; N],
    #[serde(with = "complex_serde")]
    p0: [C; N],
    #[serde(with = "complex_serde")]
    p1: [C; N],
    #[serde(with = "complex_serde")]
    p2: [C; N],
    stats: SolverStats,
}

impl<const N: usize, const Q: usize> TryFrom<Saved<N, Q>> for Etdrk4<N, Q> {
    type Error = String;
    fn try_from(saved: Saved<N, Q>) -> Result<Self, String> {
        let a = linear_from_slice::<N>(&saved.linear)?;
        let modal = Modal::new(&a);
        let mut saved = saved;
        for z in saved.modal_arrays() {
            *z = modal.compress(z);
        }
        Ok(Etdrk4 {
            coefficients: CoefficientCache::new(modal.distinct.len()),
            modal,
            saved,
        })
    }
}

impl<const N: usize, const Q: usize> From<Etdrk4<N, Q>> for Saved<N, Q> {
    fn from(e: Etdrk4<N, Q>) -> Self {
        let mut saved = e.saved;
        for z in saved.modal_arrays() {
            *z = e.modal.expand(z);
        }
        saved
    }
}

impl<const N: usize, const Q: usize> Saved<N, Q> {
    /// The arrays in modal coordinates.
    fn modal_arrays(&mut self) -> [&mut [C; N]; 6] {
        [
            &mut self.z,
            &mut self.n_start,
            &mut self.z_prev,
            &mut self.p0,
            &mut self.p1,
            &mut self.p2,
        ]
    }
}

fn linear_from_slice<const N: usize>(v: &[f64]) -> Result<[[f64; N]; N], String> {
    if v.len() != N * N {
        return Err(format!(
            "the linear part has {} entries, not {}",
            v.len(),
            N * N
        ));
    }
    let mut a = [[0.0; N]; N];
    for (i, row) in a.iter_mut().enumerate() {
        row.copy_from_slice(&v[i * N..(i + 1) * N]);
    }
    Ok(a)
}

mod complex_serde {
    use super::C;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer, const N: usize>(a: &[C; N], s: S) -> Result<S::Ok, S::Error> {
        a.iter()
            .flat_map(|c| [c.re, c.im])
            .collect::<Vec<f64>>()
            .serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>, const N: usize>(
        d: D,
    ) -> Result<[C; N], D::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        if v.len() != 2 * N {
            return Err(serde::de::Error::invalid_length(
                v.len(),
                &"twice the state's length",
            ));
        }
        let mut out = [C::new(0.0, 0.0); N];
        for (i, c) in out.iter_mut().enumerate() {
            *c = C::new(v[2 * i], v[2 * i + 1]);
        }
        Ok(out)
    }
}

/// One `advance`: the stepping loop as a body for [`Isa::run`] to compile per instruction set.
struct Stepping<'a, S, const N: usize, const Q: usize> {
    solver: &'a mut Etdrk4<N, Q>,
    sys: &'a S,
    t_target: f64,
    t_stop: f64,
}

impl<S: System<N>, const N: usize, const Q: usize> ForIsa for Stepping<'_, S, N, Q> {
    type Output = Result<(), StepFailure>;

    #[inline(always)]
    fn run(self, isa: Isa) -> Self::Output {
        self.solver
            .advance_steps(isa, self.sys, self.t_target, self.t_stop)
    }
}

/// A tried step: the stages and the candidate.
struct Trial<const N: usize> {
    z_new: [C; N],
    y_new: [f64; N],
    n_new: [C; N],
    p: [[C; N]; 3],
}

impl<const N: usize, const Q: usize> Etdrk4<N, Q> {
    const CONTROLLED: usize = {
        assert!(
            Q < N,
            "a system needs at least one component that is not a quadrature"
        );
        N - Q
    };

    /// Starts at `y0` at `t0` for ẏ = `linear` y + g(t, y), with the tolerances as
    /// [`super::Dopri5::new`]'s and no step longer than `max_step` (s). The quadratures'
    /// columns of `linear` must be zero (no derivative depends on a quadrature).
    pub fn new(
        t0: f64,
        y0: [f64; N],
        rel_tol: f64,
        abs_tol: [f64; N],
        max_step: f64,
        linear: &LinearPart<N>,
    ) -> Self {
        let _ = Self::CONTROLLED;
        let modal = Modal::new(&linear.matrix);
        let z = modal.to_modal(&y0);
        let zero = [C::new(0.0, 0.0); N];
        Etdrk4 {
            saved: Saved {
                t: t0,
                y: y0,
                z,
                n_start: zero,
                derivative_valid: false,
                h: 0.0,
                rel_tol,
                abs_tol,
                max_step,
                linear: linear.matrix.iter().flatten().copied().collect(),
                watched: linear
                    .watched
                    .iter()
                    .map(|w| (w.weights.to_vec(), w.abs_tol, w.rel_tol))
                    .collect(),
                t_prev: t0,
                h_prev: 0.0,
                z_prev: z,
                p0: zero,
                p1: zero,
                p2: zero,
                stats: SolverStats::default(),
            },
            coefficients: CoefficientCache::new(modal.distinct.len()),
            modal,
        }
    }

    /// Where the integrator stands (s): the end of the last accepted step.
    pub fn time(&self) -> f64 {
        self.saved.t
    }

    /// Where the last accepted step began (its dense output covers [this, time()]).
    pub fn last_step_start(&self) -> f64 {
        self.saved.t_prev
    }

    /// y at [`Etdrk4::time`].
    pub fn state(&self) -> &[f64; N] {
        &self.saved.y
    }

    /// The counts since the start.
    pub fn stats(&self) -> SolverStats {
        self.saved.stats
    }

    /// The linear part (row-major), as given at the start.
    pub fn linear(&self) -> &[f64] {
        &self.saved.linear
    }

    /// As [`super::Dopri5::check_restored`], with the linear part too.
    pub fn check_restored(
        &self,
        rel_tol: f64,
        abs_tol: &[f64; N],
        max_step: f64,
        linear: &LinearPart<N>,
        usable: bool,
    ) -> Result<(), String> {
        let s = &self.saved;
        let same_linear = s.linear.iter().eq(linear.matrix.iter().flatten())
            && s.watched.len() == linear.watched.len()
            && s.watched
                .iter()
                .zip(&linear.watched)
                .all(|((w, a, r), l)| w[..] == l.weights[..] && *a == l.abs_tol && *r == l.rel_tol);
        if s.rel_tol != rel_tol || s.abs_tol != *abs_tol || s.max_step != max_step || !same_linear {
            return Err(
                "the integrator's tolerances, step cap or linear part differ from the parameters"
                    .into(),
            );
        }
        if !usable {
            return Ok(());
        }
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        let cfinite = |v: &[C]| v.iter().all(|x| x.re.is_finite() && x.im.is_finite());
        check_restored_step(s.t_prev, s.t, s.h)?;
        check_restored_step(s.t_prev, s.t_prev + s.h_prev, s.h_prev)?;
        let all_c = [&s.z, &s.n_start, &s.z_prev, &s.p0, &s.p1, &s.p2];
        if !(finite(&s.y) && all_c.iter().all(|v| cfinite(&v[..]))) {
            return Err("the integrator's state is not finite".into());
        }
        Ok(())
    }

    /// The right-hand side changed at the current time: n must be evaluated afresh.
    pub fn invalidate_derivative(&mut self) {
        self.saved.derivative_valid = false;
    }

    /// Moves the integrator back to `t` inside the last accepted step (see
    /// [`super::Dopri5::rewind_to`]).
    pub fn rewind_to(&mut self, t: f64) {
        if t != self.saved.t {
            let z = self.modal_at(t);
            let s = &mut self.saved;
            s.z = z;
            s.y = self.modal.to_physical(&z);
            s.t = t;
            s.t_prev = t;
            s.h_prev = 0.0;
            s.z_prev = z;
            s.derivative_valid = false;
        }
    }

    /// The modal coordinates at `t` in the last step, by variation of constants with the
    /// step's quadratic forcing: z(θ) = e^{θhλ} z₀ + θh [φ₁ p₀ + θ φ₂ p₁ + 2θ² φ₃ p₂] (φ_k at
    /// θhλ), the step's own solution at θ = 1.
    #[inline(always)]
    fn modal_at(&self, t: f64) -> [C; N] {
        let s = &self.saved;
        if t == s.t {
            return s.z;
        }
        let h = s.h_prev;
        let theta = if h > 0.0 { (t - s.t_prev) / h } else { 0.0 };
        let th = theta * h;
        let mut table = [[C::new(0.0, 0.0); 4]; N];
        let mut args = [C::new(0.0, 0.0); N];
        for (a, &l) in args.iter_mut().zip(&self.modal.distinct) {
            *a = l * th;
        }
        let d = self.modal.distinct.len();
        for (t, a) in table[..d].chunks_mut(LANES).zip(args[..d].chunks(LANES)) {
            t.copy_from_slice(&phis_lanes(a)[..a.len()]);
        }
        let mut z = [C::new(0.0, 0.0); N];
        let (w1, w2) = (th, th * theta);
        let w3 = 2.0 * w2 * theta;
        for (m, &d) in self.modal.eigenvalue_of.iter().enumerate() {
            let [e, p1, p2, p3] = table[d];
            z[m] =
                e * s.z_prev[m] + p1 * (s.p0[m] * w1) + p2 * (s.p1[m] * w2) + p3 * (s.p2[m] * w3);
        }
        z
    }

    /// The solution at `t` in [t_prev, t] by the dense output of the last step.
    #[inline(always)]
    pub fn interpolate(&self, t: f64) -> [f64; N] {
        if t == self.saved.t {
            return self.saved.y;
        }
        self.modal.to_physical(&self.modal_at(t))
    }

    /// The quadratures (the last `Q` components) at `t` in [t_prev, t], by the dense output.
    pub fn quadratures_at(&self, t: f64) -> [f64; Q] {
        let y = self.interpolate(t);
        let mut q = [0.0; Q];
        q.copy_from_slice(&y[Self::CONTROLLED..]);
        q
    }

    /// Subtracts `offset` from the quadratures everywhere (see
    /// [`super::Dopri5::shift_quadratures`]). A quadrature's column of A is zero, so its unit
    /// vector e_k is an eigenvector of eigenvalue 0: subtracting V⁻¹e_k·offset moves only
    /// modes that e^{θhλ} = 1 leaves alone, in the state and in the last step's dense output.
    pub fn shift_quadratures(&mut self, offset: &[f64; Q]) {
        let s = &mut self.saved;
        for (i, o) in offset.iter().enumerate() {
            let k = Self::CONTROLLED + i;
            s.y[k] -= o;
            let m = self.modal.to_modal(&unit::<N>(k));
            // the quadrature's mode: the one its unit vector maps onto
            for j in 0..N {
                if m[j].norm() != 0.0 {
                    s.z[j] -= m[j] * *o;
                    s.z_prev[j] -= m[j] * *o;
                }
            }
        }
    }

    /// Takes accepted steps until the time reaches at least `t_target`, never stepping past
    /// `t_stop` (≥ t_target), as [`super::Dopri5::advance`].
    pub fn advance<S: System<N>>(
        &mut self,
        isa: Isa,
        sys: &S,
        t_target: f64,
        t_stop: f64,
    ) -> Result<(), StepFailure> {
        isa.run(Stepping {
            solver: self,
            sys,
            t_target,
            t_stop,
        })
    }

    /// g(t, y) = f(t, y) − A y in modal coordinates, where y is the image of z: V⁻¹ f − Λ z
    /// (V⁻¹ A y = Λ V⁻¹ y, a product per mode instead of A's entries and their transform).
    #[inline(always)]
    fn forcing<S: System<N>>(
        &self,
        isa: Isa,
        sys: &S,
        stage: Option<usize>,
        t: f64,
        y: &[f64; N],
        z: &[C; N],
    ) -> [C; N] {
        let mut f = [0.0; N];
        match stage {
            Some(k) => sys.rhs_stage(isa, k, t, y, &mut f),
            None => sys.rhs(isa, t, y, &mut f),
        }
        let mut n = self.modal.to_modal(&f);
        for (n, (&l, z)) in n.iter_mut().zip(self.modal.eigenvalues.iter().zip(z)) {
            *n -= l * z;
        }
        n
    }

    #[inline(always)]
    fn advance_steps<S: System<N>>(
        &mut self,
        isa: Isa,
        sys: &S,
        t_target: f64,
        t_stop: f64,
    ) -> Result<(), StepFailure> {
        debug_assert!(t_stop >= t_target);
        if !self.saved.derivative_valid {
            let (t, y, z) = (self.saved.t, self.saved.y, self.saved.z);
            self.saved.n_start = self.forcing(isa, sys, None, t, &y, &z);
            self.saved.stats.rhs_evaluations += 1;
            self.saved.derivative_valid = true;
        }
        let scale_step = self.saved.max_step.min(1e-3);
        if self.saved.h <= 0.0 {
            self.saved.h = FIRST_STEP.min(self.saved.max_step);
        }
        let mut rejections_in_a_row = 0u32;
        let (mut steps, mut limit) = (0u64, 100_000u64);
        let span = t_target - self.saved.t;
        while self.saved.t < t_target {
            steps += 1;
            if steps > limit {
                limit = work_limit(span, scale_step);
                if steps > limit {
                    return Err(StepFailure::TooMuchWork {
                        t: self.saved.t,
                        steps,
                    });
                }
            }
            let t = self.saved.t;
            let remaining = t_stop - t;
            let proposed = on_ladder(self.saved.h);
            let (h, clipped) = step_towards(t, remaining, proposed, self.saved.max_step);
            let scale = t.abs().max(scale_step);
            if h.is_nan() || (!clipped && h <= f64::EPSILON * 8.0 * scale) {
                return Err(StepFailure::StepSizeUnderflow { t, h });
            }
            let (trial, err_sq) = self.try_step(isa, sys, h);
            let err = err_sq.sqrt();
            if !err.is_finite() {
                if !trial.y_new.iter().all(|v| v.is_finite()) && h < 1e-3 * scale_step {
                    return Err(StepFailure::NonFinite { t });
                }
                self.saved.h = h * MAX_SHRINK;
                self.saved.stats.rejected_steps += 1;
                rejections_in_a_row += 1;
            } else if err <= 1.0 {
                let exact_stop = clipped && h == remaining;
                self.accept(trial, h, if exact_stop { t_stop } else { t + h });
                let grow = if rejections_in_a_row > 0 {
                    1.0
                } else {
                    MAX_GROW
                };
                let factor = (SAFETY * err.max(1e-10).powf(-0.25)).clamp(MAX_SHRINK, grow);
                let h_new = h * factor;
                self.saved.h = if clipped {
                    h_new.max(self.saved.h)
                } else {
                    h_new
                };
                rejections_in_a_row = 0;
            } else {
                self.saved.h = h * (SAFETY * err.powf(-0.25)).max(MAX_SHRINK);
                self.saved.stats.rejected_steps += 1;
                rejections_in_a_row += 1;
            }
            if rejections_in_a_row > 60 {
                return Err(StepFailure::TooManyRejections { t: self.saved.t });
            }
        }
        Ok(())
    }

    #[inline(always)]
    fn accept(&mut self, trial: Trial<N>, h: f64, t_new: f64) {
        let s = &mut self.saved;
        s.t_prev = s.t;
        s.h_prev = h;
        s.z_prev = s.z;
        [s.p0, s.p1, s.p2] = trial.p;
        s.t = t_new;
        s.z = trial.z_new;
        s.y = trial.y_new;
        s.n_start = trial.n_new;
        s.stats.accepted_steps += 1;
    }

    /// Tries a step of size h: the candidate and the mean square of its scaled error.
    #[inline(always)]
    fn try_step<S: System<N>>(&mut self, isa: Isa, sys: &S, h: f64) -> (Trial<N>, f64) {
        let (t, u, nu) = (self.saved.t, self.saved.z, self.saved.n_start);
        let kept = self.modal.kept;
        let zero = C::new(0.0, 0.0);
        // the kept modes' coefficients, in the order of the modes
        let mut coef = [[zero; 6]; N];
        {
            let table = self.coefficients.get(h, &self.modal.distinct);
            for (c, &d) in coef.iter_mut().zip(&self.modal.eigenvalue_of) {
                *c = table[d];
            }
        }
        let mut times = [t + h; STAGES];
        times[0] = t + 0.5 * h;
        times[1] = t + 0.5 * h;
        sys.begin_step(&times);
        let mut a = [zero; N];
        for m in 0..kept {
            a[m] = coef[m][0] * u[m] + coef[m][1] * nu[m];
        }
        let na = self.forcing(isa, sys, Some(0), times[0], &self.modal.to_physical(&a), &a);
        let mut b = [zero; N];
        for m in 0..kept {
            b[m] = coef[m][0] * u[m] + coef[m][1] * na[m];
        }
        let nb = self.forcing(isa, sys, Some(1), times[1], &self.modal.to_physical(&b), &b);
        let mut c = [zero; N];
        for m in 0..kept {
            c[m] = coef[m][0] * a[m] + coef[m][1] * (nb[m] * 2.0 - nu[m]);
        }
        let nc = self.forcing(isa, sys, Some(2), times[2], &self.modal.to_physical(&c), &c);
        let mut z_new = [zero; N];
        for m in 0..kept {
            let [_, _, e, w0, w_half, w1] = coef[m];
            z_new[m] = e * u[m] + w0 * nu[m] + w_half * (na[m] + nb[m]) * 2.0 + w1 * nc[m];
        }
        let y_new = self.modal.to_physical(&z_new);
        let n_new = self.forcing(isa, sys, Some(3), times[3], &y_new, &z_new);
        self.saved.stats.rhs_evaluations += EXP_STAGES as u64;
        let mut err = [zero; N];
        let mut p = [[zero; N]; 3];
        for m in 0..kept {
            err[m] = coef[m][5] * (nc[m] - n_new[m]);
            let mid = (na[m] + nb[m]) * 0.5;
            p[0][m] = nu[m];
            p[1][m] = mid * 4.0 - nu[m] * 3.0 - nc[m];
            p[2][m] = (nu[m] + nc[m]) * 2.0 - mid * 4.0;
        }
        let err = self.modal.to_physical(&err);
        let s = &self.saved;
        let mut sum = 0.0;
        for i in 0..Self::CONTROLLED {
            let scale = s.abs_tol[i] + s.rel_tol * s.y[i].abs().max(y_new[i].abs());
            sum += (err[i] / scale).powi(2);
        }
        let dot = |w: &[f64], v: &[f64; N]| w.iter().zip(v).map(|(a, b)| a * b).sum::<f64>();
        for (w, atol, rtol) in &s.watched {
            let scale = atol + rtol * dot(w, &s.y).abs().max(dot(w, &y_new).abs());
            sum += (dot(w, &err) / scale).powi(2);
        }
        let trial = Trial {
            z_new,
            y_new,
            n_new,
            p,
        };
        (trial, sum / (Self::CONTROLLED + s.watched.len()) as f64)
    }
}

fn unit<const N: usize>(k: usize) -> [f64; N] {
    let mut e = [0.0; N];
    e[k] = 1.0;
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A damped oscillator ẍ = −ω² x − 2ζω ẋ + F(t), written as y' = A y + g.
    struct Damped {
        w: f64,
        zeta: f64,
        force: fn(f64) -> f64,
    }

    impl Damped {
        fn linear(&self) -> [[f64; 2]; 2] {
            [[0.0, 1.0], [-self.w * self.w, -2.0 * self.zeta * self.w]]
        }
    }

    impl System<2> for Damped {
        fn rhs(&self, _isa: Isa, t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
            dy[0] = y[1];
            dy[1] = -self.w * self.w * y[0] - 2.0 * self.zeta * self.w * y[1] + (self.force)(t);
        }
    }

    fn free_ringing(w: f64, zeta: f64, t: f64) -> f64 {
        // x(0) = 1, ẋ(0) = 0
        let wd = w * (1.0 - zeta * zeta).sqrt();
        (-zeta * w * t).exp() * ((wd * t).cos() + zeta * w / wd * (wd * t).sin())
    }

    #[test]
    fn a_free_linear_ringing_is_exact_at_steps_far_past_any_explicit_limit() {
        // 15 kHz at 5 % damping, stepped 64 times past h|λ| = 2.4 of Dormand–Prince's edge:
        // with g = 0 every step is e^{hA} exactly, whatever h.
        let sys = Damped {
            w: 2.0 * std::f64::consts::PI * 15e3,
            zeta: 0.05,
            force: |_| 0.0,
        };
        let h = 64.0 * 2.4 / sys.w;
        let mut s = Etdrk4::<2>::new(
            0.0,
            [1.0, 0.0],
            1e-6,
            [1e-9; 2],
            h,
            &LinearPart::plain(sys.linear()),
        );
        s.saved.h = h; // no growth from a small first step
        let t_end = 50.0 * h;
        s.advance(Isa::detect(), &sys, t_end, t_end).unwrap();
        assert!(s.stats().accepted_steps <= 60, "{:?}", s.stats());
        let exact = free_ringing(sys.w, sys.zeta, t_end);
        assert!(
            (s.state()[0] - exact).abs() < 1e-10,
            "{} vs {exact}",
            s.state()[0]
        );
        // and inside the last step, by the dense output
        let tm = 0.5 * (s.last_step_start() + s.time());
        let exact = free_ringing(sys.w, sys.zeta, tm);
        assert!((s.interpolate(tm)[0] - exact).abs() < 1e-10);
    }

    #[test]
    fn a_forced_oscillator_converges_at_fourth_order() {
        // x'' + ω² x = cos(t) with x(0) = 1, ẋ(0) = 0 (ω = 3): x = A cos 3t + cos t / 8,
        // A = 7/8. Fixed steps (the cap, tolerances loose): the error falls 16x per halving.
        let sys = Damped {
            w: 3.0,
            zeta: 0.0,
            force: f64::cos,
        };
        let exact = |t: f64| 0.875 * (3.0 * t).cos() + t.cos() / 8.0;
        let mut errs = vec![];
        for h in [0.2, 0.1, 0.05] {
            let mut s = Etdrk4::<2>::new(
                0.0,
                [1.0, 0.0],
                1.0,
                [1.0; 2],
                h,
                &LinearPart::plain(sys.linear()),
            );
            s.saved.h = h;
            s.advance(Isa::detect(), &sys, 4.0, 4.0).unwrap();
            errs.push((s.state()[0] - exact(4.0)).abs());
        }
        for k in 0..2 {
            let ratio = errs[k] / errs[k + 1];
            assert!(ratio > 12.0 && ratio < 22.0, "{errs:?}");
        }
    }

    #[test]
    fn the_error_control_follows_the_tolerance_on_a_nonlinear_forcing() {
        // ẍ + x = −x − x³/2 with only ẍ = −x in A: g's Jacobian −1 − 1.5 x² never vanishes (the
        // estimate h W₁ (n(c) − n(u⁺)) measures g's response to stage c's error, blind where
        // g' = 0). Against a run at 1e-12: the global error over 10 s (≈ 5 periods) stays
        // within 100× the tolerance, and shrinks with it.
        struct Hardening;
        impl System<2> for Hardening {
            fn rhs(&self, _isa: Isa, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
                dy[0] = y[1];
                dy[1] = -2.0 * y[0] - 0.5 * y[0] * y[0] * y[0];
            }
        }
        let a = [[0.0, 1.0], [-1.0, 0.0]];
        let run = |rtol: f64| {
            let mut s =
                Etdrk4::<2>::new(0.0, [1.0, 0.0], rtol, [rtol; 2], 1.0, &LinearPart::plain(a));
            s.advance(Isa::detect(), &Hardening, 10.0, 10.0).unwrap();
            s.state()[0]
        };
        let reference = run(1e-12);
        let mut last = f64::INFINITY;
        for rtol in [1e-5, 1e-7, 1e-9] {
            let x = run(rtol);
            let err = (x - reference).abs();
            assert!(
                err < 100.0 * rtol && err < last,
                "rtol {rtol:e}: error {err:e}"
            );
            last = err;
        }
    }

    #[test]
    fn phi_functions_are_continuous_across_the_series_threshold() {
        for r in [1.4999, 1.5, 1.5001] {
            for k in 0..8 {
                let z = C::from_polar(r, k as f64 * 0.7);
                let [e, p1, p2, p3] = phis(z);
                let ex = z.exp();
                assert!((e - ex).norm() < 1e-14 * ex.norm().max(1.0));
                assert!((p1 * z + 1.0 - ex).norm() < 1e-14);
                assert!((p2 * z + 1.0 - p1).norm() < 1e-14);
                assert!((p3 * z + 0.5 - p2).norm() < 1e-14);
            }
        }
    }

    #[test]
    fn each_tier_of_the_phi_series_leaves_out_less_than_1e_18() {
        // The first term a tier leaves out, |z|^M / (M + 3)!, at the tier's edge, computed
        // here directly; the later ones are smaller still (|z| < 1.5 < M + 4).
        let mut f = 6.0; // 3!
        let mut factorial = vec![];
        for m in 0..=PHI3_SERIES.len() {
            factorial.push(f);
            f *= (m + 4) as f64;
        }
        for &(below, terms) in PHI3_TIERS.iter().chain([&LANES_TIER]) {
            let first_left_out = below.sqrt().powi(terms as i32) / factorial[terms];
            assert!(first_left_out < 1e-18, "|z|² < {below}: {first_left_out:e}");
        }
    }

    #[test]
    fn each_tier_of_the_phi_series_agrees_with_the_long_series_to_rounding() {
        // At each tier's edge, in every direction, against 40 terms summed directly: a few
        // units in the last place of φ₃ (≈ 0.17–0.26 here).
        for &(below, _) in &PHI3_TIERS {
            for k in 0..16 {
                let z = C::from_polar(0.9999 * below.sqrt(), k as f64 * 0.39);
                let (mut long, mut term, mut f) = (C::new(0.0, 0.0), C::new(1.0, 0.0), 6.0);
                for m in 0..40 {
                    long += term / f;
                    term *= z;
                    f *= (m + 4) as f64;
                }
                let p3 = phis(z)[3];
                assert!(
                    (p3 - long).norm() < 2e-15 * long.norm(),
                    "|z|² {below}: {p3} vs {long}"
                );
            }
        }
        assert_eq!(phis(C::new(0.0, 0.0))[3], C::new(1.0 / 6.0, 0.0));
    }

    #[test]
    fn the_dense_outputs_lanes_agree_with_one_argument_at_a_time() {
        // Four arguments of a step's sizes (a quadrature's 0, the shaft's, the housing's and
        // the resonator's θhλ), and one past the lanes' series: the same functions to rounding.
        for scale in [0.01, 0.3, 0.9, 1.2] {
            let z = [
                C::new(0.0, 0.0),
                C::new(-0.004, 0.16) * scale,
                C::new(-0.02, 0.4) * scale,
                C::new(-0.11, 2.2) * scale,
            ];
            let lanes = phis_lanes(&z);
            for l in 0..4 {
                for k in 0..4 {
                    let (a, b) = (lanes[l][k], phis(z[l])[k]);
                    assert!(
                        (a - b).norm() < 4e-16 * b.norm().max(1.0),
                        "{z:?}[{l}] φ{k}: {a} vs {b}"
                    );
                }
            }
        }
        let far = [C::new(-0.3, 3.0)];
        assert_eq!(phis_lanes(&far)[0], phis(far[0]));
    }

    #[test]
    fn the_step_size_ladder_rounds_down_by_at_most_an_eighth() {
        for h in [1e-6, 2.1e-5, 2.34567e-5, 0.2, 1.0, 1.99999] {
            let r = on_ladder(h);
            assert!(r <= h && r * 1.125 > h, "{h}: {r}");
            assert_eq!(on_ladder(r), r, "a rung is its own rung");
        }
        // powers of two and the rungs between them are kept as they are
        for r in [0.5, 0.5625, 0.9375, 1.0, 1.125] {
            assert_eq!(on_ladder(r), r);
        }
    }

    #[test]
    fn the_kept_modes_reconstruct_a_state_and_its_derivative() {
        // The rig's housing and resonator per axis with a shaft block (underdamped pairs) and
        // a quadrature (a real mode, λ = 0): one mode of each pair kept, the state back from
        // its modal coordinates, and A x from Λ z (the eigen-decomposition's content).
        let (ko, kr, mo, mr, co, cr) = (2e8, 1e7, 5.0, 0.1, 2e3, 60.0);
        let mut a = [[0.0; 7]; 7];
        a[0][3] = 1.0;
        a[1][4] = 1.0;
        a[2][5] = 1.0;
        a[3][0] = -5e7;
        a[3][3] = -300.0;
        a[4][1] = -(ko + kr) / mo;
        a[4][2] = kr / mo;
        a[4][4] = -(co + cr) / mo;
        a[4][5] = cr / mo;
        a[5][1] = kr / mr;
        a[5][2] = -kr / mr;
        a[5][4] = cr / mr;
        a[5][5] = -cr / mr;
        let modal = Modal::new(&a);
        assert_eq!(
            modal.kept, 4,
            "three pairs and the quadrature: {:?}",
            modal.distinct
        );
        let x = [1e-6, -2e-6, 3e-7, 4e-3, -5e-3, 6e-2, 7.0];
        let back = modal.to_physical(&modal.to_modal(&x));
        for i in 0..7 {
            assert!((back[i] - x[i]).abs() < 1e-10 * x[i].abs(), "{i}: {back:?}");
        }
        let mut lz = modal.to_modal(&x);
        for (z, &d) in lz.iter_mut().zip(&modal.eigenvalue_of) {
            *z *= modal.distinct[d];
        }
        let ax = modal.to_physical(&lz);
        for i in 0..7 {
            let exact: f64 = (0..7).map(|j| a[i][j] * x[j]).sum();
            let size: f64 = (0..7).map(|j| (a[i][j] * x[j]).abs()).sum();
            assert!(
                (ax[i] - exact).abs() <= 1e-9 * size,
                "{i}: {} vs {exact}",
                ax[i]
            );
        }
        // the saved layout holds every mode, and gives the kept ones back
        let z = modal.to_modal(&x);
        assert_eq!(modal.compress(&modal.expand(&z)), z);
    }

    #[test]
    fn a_quadrature_integrates_to_the_exact_integral() {
        // ∫ x dt of the free undamped oscillator: sin(ωt)/ω, with the quadrature's row zero.
        struct WithIntegral(f64);
        impl System<3> for WithIntegral {
            fn rhs(&self, _isa: Isa, _t: f64, y: &[f64; 3], dy: &mut [f64; 3]) {
                dy[0] = y[1];
                dy[1] = -self.0 * self.0 * y[0];
                dy[2] = y[0];
            }
        }
        let w = 3.0;
        // ∫ x dt is linear in the state: its row of A holds the 1, the block is exact
        let a = [[0.0, 1.0, 0.0], [-w * w, 0.0, 0.0], [1.0, 0.0, 0.0]];
        let mut s = Etdrk4::<3, 1>::new(
            0.0,
            [1.0, 0.0, 0.0],
            1e-9,
            [1e-12; 3],
            0.5,
            &LinearPart::plain(a),
        );
        s.advance(Isa::detect(), &WithIntegral(w), 2.0, 2.0)
            .unwrap();
        assert!((s.state()[2] - (w * 2.0).sin() / w).abs() < 1e-9);
        let before = s.quadratures_at(s.time())[0];
        s.shift_quadratures(&[before]);
        assert!(s.state()[2].abs() < 1e-16);
    }

    #[test]
    fn a_restored_copy_repeats_the_run_bit_for_bit() {
        let sys = Damped {
            w: 7.0,
            zeta: 0.1,
            force: f64::sin,
        };
        let mut a = Etdrk4::<2>::new(
            0.0,
            [1.0, 0.0],
            1e-6,
            [1e-9; 2],
            1.0,
            &LinearPart::plain(sys.linear()),
        );
        a.advance(Isa::detect(), &sys, 0.3, f64::INFINITY).unwrap();
        let bytes = postcard::to_allocvec(&a).unwrap();
        let mut b: Etdrk4<2> = postcard::from_bytes(&bytes).unwrap();
        a.advance(Isa::detect(), &sys, 1.0, 1.0).unwrap();
        b.advance(Isa::detect(), &sys, 1.0, 1.0).unwrap();
        assert_eq!(a.state(), b.state());
        assert_eq!(a.stats(), b.stats());
    }
}
