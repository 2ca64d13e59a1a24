//! The instruction sets the hot loops run on, and the proof that the CPU has them.
//!
//! Every kernel exists twice with the same bits: in `portable.rs` (plain Rust, any CPU) and in
//! `avx.rs` (AVX and FMA, x86-64). The AVX code may run only on a CPU that has both, so it is
//! reachable only through an [`AvxFma`] token, which [`AvxFma::detect`] alone can make, after
//! asking the CPU. A simulation picks its [`Isa`] once ([`Isa::detect`]) and passes it down:
//! no flag or type parameter lets safe code choose AVX on a CPU without it.
//!
//! The bits agree because both files do the same IEEE operations in the same order: square
//! root, products, sums, fused multiply-adds (`f64::mul_add` is the correctly rounded fused
//! operation everywhere) and max are correctly rounded in both. The portable build pays for it
//! on a CPU without FMA, where each `mul_add` is a libm call.

#![deny(
    missing_docs,
    unsafe_op_in_unsafe_fn,
    clippy::undocumented_unsafe_blocks
)]

#[cfg(target_arch = "x86_64")]
mod avx;
mod portable;

use serde::{Deserialize, Serialize};

/// Proof that the CPU has AVX and FMA: a zero-sized token that only [`AvxFma::detect`] makes
/// (its field is private), so holding one means the AVX kernels are safe to run. Off x86-64
/// there is no such CPU, and the token's field is of an empty type: no value can exist.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AvxFma {
    _proof: Proof,
}

#[cfg(target_arch = "x86_64")]
type Proof = ();

/// Off x86-64 no CPU has AVX: the token cannot be made.
#[cfg(not(target_arch = "x86_64"))]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Proof {}

impl AvxFma {
    /// The token, if this CPU has AVX and FMA (never off x86-64). Both, because the kernels
    /// need both, and choosing them together keeps one baseline for every other CPU: x86-64
    /// CPUs without FMA (Intel before 2013, AMD before 2012, many later Pentium, Celeron and
    /// Atom parts) and virtual machines whose CPU model hides AVX or FMA.
    pub fn detect() -> Option<AvxFma> {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx") && std::arch::is_x86_feature_detected!("fma")
        {
            return Some(AvxFma { _proof: () });
        }
        None
    }

    /// No token exists off x86-64, so code holding one is unreachable there.
    #[cfg(not(target_arch = "x86_64"))]
    fn absent(self) -> ! {
        match self._proof {}
    }
}

/// The instruction set a simulation computes with, chosen once ([`Isa::detect`]) and passed
/// down to every kernel. Both give the same bits.
///
/// Deliberately not serializable: a token read from bytes would prove nothing, so a saved
/// simulation (an FMU state) leaves it out and a restored one detects afresh.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Isa {
    /// Plain Rust: any CPU.
    Portable,
    /// AVX and FMA, four `f64` per instruction; the token proves the CPU has them.
    Avx(AvxFma),
}

/// A body of code compiled once per instruction set: [`Isa::run`] calls [`ForIsa::run`] from a
/// function compiled for AVX and FMA when the instruction set is [`Isa::Avx`], so that all it
/// inlines (a whole stepping loop with its right-hand side) uses them, `f64::mul_add`
/// included. Implementations must be `#[inline(always)]`: out of line, the body would be
/// compiled for the baseline alone (the same bits, several times slower).
pub trait ForIsa {
    /// What the body returns.
    type Output;
    /// The body, with the instruction set it is compiled for.
    fn run(self, isa: Isa) -> Self::Output;
}

impl Isa {
    /// AVX and FMA where the CPU has both, the portable code elsewhere.
    pub fn detect() -> Isa {
        AvxFma::detect().map_or(Isa::Portable, Isa::Avx)
    }

    /// Runs `body` compiled for this instruction set.
    #[inline(always)]
    pub fn run<B: ForIsa>(self, body: B) -> B::Output {
        match self {
            Isa::Portable => body.run(Isa::Portable),
            #[cfg(target_arch = "x86_64")]
            Isa::Avx(avx) => avx.run(body),
            #[cfg(not(target_arch = "x86_64"))]
            Isa::Avx(avx) => avx.absent(),
        }
    }

    /// The Hertz sum over the quads (see [`HertzSums`]): four balls per instruction with AVX.
    #[inline(always)]
    pub(crate) fn hertz_sum<const STATS: bool>(
        self,
        quads: &[BallQuad],
        u: f64,
        v: f64,
        g: f64,
    ) -> HertzSums {
        match self {
            Isa::Portable => portable::hertz_sum::<STATS>(quads, u, v, g),
            #[cfg(target_arch = "x86_64")]
            Isa::Avx(avx) => avx.hertz_sum::<STATS>(quads, u, v, g),
            #[cfg(not(target_arch = "x86_64"))]
            Isa::Avx(avx) => avx.absent(),
        }
    }

    /// `y + h Σ_m a_m k_m` (or `h Σ_m a_m k_m` without `y`) into `out`, by fused multiply-adds:
    /// a Runge–Kutta stage's state, the error estimate, a dense-output coefficient. A stage's
    /// state is on the critical path of the step (each stage's right-hand side waits for it),
    /// and only its newest term arrives late: so `y + h Σ_{m<M-1} a_m k_m` is formed first,
    /// from the stages known for a while, and `(h a_{M-1}) k_{M-1}` is fused onto it last.
    /// Four components per instruction with AVX. (Left to itself, the compiler narrows these
    /// loops to the two lanes of the right-hand side's (x, y) pairs, and it never fuses a
    /// multiply and an add by itself.)
    #[inline(always)]
    pub(crate) fn combination<const N: usize, const M: usize>(
        self,
        y: Option<&[f64; N]>,
        h: f64,
        a: [f64; M],
        k: [&[f64; N]; M],
        out: &mut [f64; N],
    ) {
        match self {
            Isa::Portable => portable::combination(0, y, h, a, k, out),
            #[cfg(target_arch = "x86_64")]
            Isa::Avx(avx) => avx.combination(y, h, a, k, out),
            #[cfg(not(target_arch = "x86_64"))]
            Isa::Avx(avx) => avx.absent(),
        }
    }

    /// Writes the (x, y) pairs `p` to `out[0..2P]`. With AVX two pairs per 256-bit store: the
    /// AVX stage combinations read four components per load, and a load is forwarded from one
    /// store but waits for two narrower ones to reach the cache.
    #[inline(always)]
    pub(crate) fn put_pairs<const P: usize>(self, out: &mut [f64], p: [[f64; 2]; P]) {
        match self {
            Isa::Portable => portable::put_pairs(out, p),
            #[cfg(target_arch = "x86_64")]
            Isa::Avx(avx) => avx.put_pairs(out, p),
            #[cfg(not(target_arch = "x86_64"))]
            Isa::Avx(avx) => avx.absent(),
        }
    }
}

/// Four balls side by side, field by field, so that the Hertz sum loads each field of four
/// balls with one instruction (32-byte aligned for AVX's aligned loads). A ball count that is
/// not a multiple of four is padded with balls that can never touch (zero direction, huge
/// depth).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[repr(C, align(32))]
pub(crate) struct BallQuad {
    pub(crate) cos: [f64; 4],
    pub(crate) sin: [f64; 4],
    pub(crate) depth: [f64; 4],
}

/// Σ max(δ,0)^{3/2} (cos, sin) over all balls in the cage frame, with δ = u cos + v sin − g −
/// depth, and with `STATS` also the largest max(δ,0)^{3/2} and the number of balls with δ > 0
/// (what the outputs report).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct HertzSums {
    pub(crate) fu: f64,
    pub(crate) fv: f64,
    pub(crate) max_q: f64,
    pub(crate) loaded: u32,
}

/// The AVX instruction set for a test that compares the AVX path with the portable one. Such a test must not
/// pass without comparing anything: on an x86-64 CPU without AVX and FMA it fails (leave the
/// comparisons out knowingly with `cargo test -- --skip avx_path`); off x86-64 the tests are
/// marked ignored where they are declared.
#[cfg(test)]
pub(crate) fn avx_to_compare() -> Isa {
    AvxFma::detect().map(Isa::Avx).expect(
        "this CPU lacks AVX or FMA, so the AVX path cannot be compared with the portable one \
         (run `cargo test -- --skip avx_path` to leave the comparisons out)",
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bits(h: HertzSums) -> (u64, u64, u64, u32) {
        (h.fu.to_bits(), h.fv.to_bits(), h.max_q.to_bits(), h.loaded)
    }

    #[test]
    fn a_token_exists_only_where_the_cpu_has_avx_and_fma() {
        #[cfg(target_arch = "x86_64")]
        let has = std::arch::is_x86_feature_detected!("avx")
            && std::arch::is_x86_feature_detected!("fma");
        #[cfg(not(target_arch = "x86_64"))]
        let has = false;
        assert_eq!(AvxFma::detect().is_some(), has);
        assert_eq!(Isa::detect() != Isa::Portable, has);
        assert_eq!(std::mem::size_of::<AvxFma>(), 0);
    }

    #[test]
    #[cfg_attr(not(target_arch = "x86_64"), ignore = "AVX exists only on x86-64")]
    fn the_avx_path_of_the_hertz_sum_gives_the_portable_bits() {
        let avx = avx_to_compare();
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
                    let with = avx.hertz_sum::<true>(quads, u, v, g);
                    let portable = Isa::Portable.hertz_sum::<true>(quads, u, v, g);
                    assert_eq!(bits(with), bits(portable), "{case}");
                    let without = avx.hertz_sum::<false>(quads, u, v, g);
                    let portable = Isa::Portable.hertz_sum::<false>(quads, u, v, g);
                    assert_eq!(
                        (without.fu.to_bits(), without.fv.to_bits()),
                        (portable.fu.to_bits(), portable.fv.to_bits()),
                        "{case}, no statistics"
                    );
                }
            }
        }
    }

    #[test]
    #[cfg_attr(not(target_arch = "x86_64"), ignore = "AVX exists only on x86-64")]
    fn the_avx_path_of_the_stage_combination_gives_the_portable_bits() {
        // Both state sizes of the models (8, 12) and one with a tail past the last four (7),
        // with and without a state, over values whose products round.
        fn compare<const N: usize>(avx: Isa) {
            let v = |s: f64| -> [f64; N] { std::array::from_fn(|i| (s + i as f64).sin() * 1e3) };
            let (y, k0, k1, k2) = (v(0.1), v(1.7), v(-2.3), v(4.9));
            let a = [0.3, -1.7, 2.0 / 3.0];
            for y in [Some(&y), None] {
                let (mut fast, mut plain) = ([0.0; N], [0.0; N]);
                avx.combination(y, 1e-5, a, [&k0, &k1, &k2], &mut fast);
                Isa::Portable.combination(y, 1e-5, a, [&k0, &k1, &k2], &mut plain);
                assert_eq!(fast.map(f64::to_bits), plain.map(f64::to_bits), "N = {N}");
            }
        }
        let avx = avx_to_compare();
        compare::<7>(avx);
        compare::<8>(avx);
        compare::<12>(avx);
    }

    #[test]
    #[cfg_attr(not(target_arch = "x86_64"), ignore = "AVX exists only on x86-64")]
    fn the_avx_path_of_the_pair_store_writes_the_pairs() {
        let avx = avx_to_compare();
        let pairs = [[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]];
        for isa in [avx, Isa::Portable] {
            let mut even = [0.0; 5];
            isa.put_pairs(&mut even, [pairs[0], pairs[1]]);
            assert_eq!(even, [1.0, 2.0, 3.0, 4.0, 0.0]);
            let mut odd = [0.0; 6];
            isa.put_pairs(&mut odd, pairs);
            assert_eq!(odd, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        }
    }
}
