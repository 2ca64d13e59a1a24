//! The seeds a plan derives: each run's slip and sensor-noise seeds, and the generator of each
//! random draw. They are functions of the plan's `seed` and the run's place in the plan only,
//! so a run's bits never depend on which worker ran it, or in what order.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The slip generator's seed parameter.
pub const SLIP: &str = "slip.seed";
/// The sensor-noise generator's seed parameter.
pub const NOISE: &str = "sensor.noise_seed";

/// SplitMix64's finaliser: a bijection of u64 that spreads every input bit over the output
/// (Steele, Lea and Flood, "Fast splittable pseudorandom number generators", 2014).
fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// A 64-bit key from the plan seed, a stream name and two indices (chained, so that no two
/// (stream, a, b) give the same key by arithmetic accident).
fn key(plan_seed: u64, stream: &str, a: u64, b: u64) -> u64 {
    let mut h = splitmix64(plan_seed);
    for byte in stream.bytes() {
        h = splitmix64(h ^ u64::from(byte));
    }
    splitmix64(splitmix64(h ^ a) ^ b)
}

/// The run's seed for `stream` (SLIP or NOISE): a non-negative 31-bit value, since the seed
/// parameters are FMI Integers (i32).
pub fn run_seed(plan_seed: u64, run_id: u64, stream: &str) -> i32 {
    (key(plan_seed, stream, run_id, 0) >> 33) as i32
}

/// The rig generator's seed parameter (`rig.seed`), derived per run like the others.
pub const RIG: &str = "rig.seed";

/// The generator of run `run_id`'s `randomize = "field"` draws (a stream of its own: a plan
/// that adds the key leaves every other draw and seed as it was).
pub fn field_rng(plan_seed: u64, run_id: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(key(plan_seed, "field", run_id, 0))
}

/// The generator of draw `draw_id` (point × draws + draw) of the `axis`-th `[vary]` entry.
pub fn draw_rng(plan_seed: u64, draw_id: u64, axis: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(key(plan_seed, "draw", draw_id, axis))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn run_seeds_are_non_negative_and_differ_between_runs_and_streams() {
        let slips: Vec<i32> = (0..1000).map(|r| run_seed(7, r, SLIP)).collect();
        assert!(slips.iter().all(|&s| s >= 0));
        let mut unique = slips.clone();
        unique.sort();
        unique.dedup();
        // 1000 draws from 2^31 values: a collision has probability ~2e-4
        assert_eq!(unique.len(), slips.len());
        assert_ne!(run_seed(7, 3, SLIP), run_seed(7, 3, NOISE));
        assert_ne!(run_seed(7, 3, SLIP), run_seed(8, 3, SLIP));
    }

    #[test]
    fn the_derivation_is_pinned() {
        // Datasets promise the same bits for the same plan and tool version: a change of these
        // numbers changes every dataset's seeds, and must be a stated format change.
        assert_eq!(run_seed(7, 0, SLIP), 2085285202);
        assert_eq!(run_seed(7, 0, NOISE), 1299032895);
        assert_ne!(key(1, "draw", 2, 3), key(1, "draw", 3, 2));
    }
}
