//! Ball passes over a spall in an envelope: one event per fault period, tracked on a grid
//! refitted to the strong events (so that the slowly drifting slip of the cage is followed).

/// One ball pass: the envelope's largest sample within its fault period.
#[derive(Debug, Clone, Copy)]
pub struct Pass {
    /// The sample of the envelope's maximum (the exit impact when the exit is the stronger event).
    pub index: usize,
    /// The envelope there.
    pub peak: f64,
    /// The pass stands out: its peak is at least half of the strong passes' level (the 90th
    /// percentile); inner-race and ball spalls outside the load zone give weak passes.
    pub strong: bool,
}

/// Largest sample of `e` in [a, b) (clipped to the record).
fn argmax(e: &[f64], a: isize, b: isize) -> Option<(usize, f64)> {
    let a = a.max(0) as usize;
    let b = (b.max(0) as usize).min(e.len());
    (a..b).map(|i| (i, e[i])).max_by(|x, y| x.1.total_cmp(&y.1))
}

/// The q-quantile (0..1) of `v` (a copy is sorted).
pub fn quantile(v: &[f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    let mut s = v.to_vec();
    s.sort_by(|a, b| a.total_cmp(b));
    let pos = q.clamp(0.0, 1.0) * (s.len() - 1) as f64;
    let (i, f) = (pos.floor() as usize, pos.fract());
    if i + 1 < s.len() {
        s[i] * (1.0 - f) + s[i + 1] * f
    } else {
        s[i]
    }
}

/// Passes at `period` samples in `e`: the maximum in each period-long window of a grid
/// `t0 + k·period`, the grid least-squares refitted once to the strong passes. The first and
/// last half period are left out (the record's edges and the diagnosis's taper).
pub fn track(e: &[f64], period: f64) -> Vec<Pass> {
    if period.is_nan() || period < 4.0 || e.len() < (3.0 * period) as usize {
        return Vec::new();
    }
    let p = period;
    let Some((first, _)) = argmax(e, p as isize, (2.0 * p) as isize) else {
        return Vec::new();
    };
    let mut t0 = first as f64;
    let mut step = p;
    let mut passes = Vec::new();
    for round in 0..2 {
        passes.clear();
        // Round 0 follows the events (each window centred on the last clear pass plus whole
        // periods); round 1 uses the grid refitted to them.
        let mut anchor = (0.0, t0);
        let mut best = 0.0f64;
        let k0 = -((t0 - 0.5 * p) / step).floor();
        let mut k = k0;
        loop {
            let c = if round == 0 {
                anchor.1 + (k - anchor.0) * step
            } else {
                t0 + k * step
            };
            if c + 0.5 * step >= e.len() as f64 - 0.5 * p {
                break;
            }
            if let Some((i, v)) = argmax(e, (c - 0.5 * step) as isize, (c + 0.5 * step) as isize) {
                if round == 0 && k >= 0.0 && v >= 0.3 * best {
                    anchor = (k, i as f64);
                }
                best = best.max(v);
                passes.push((
                    k,
                    Pass {
                        index: i,
                        peak: v,
                        strong: false,
                    },
                ));
            }
            k += 1.0;
        }
        let peaks: Vec<f64> = passes.iter().map(|(_, q)| q.peak).collect();
        let level = 0.5 * quantile(&peaks, 0.9);
        for (_, q) in passes.iter_mut() {
            q.strong = q.peak >= level;
        }
        if round == 0 {
            // Refit the grid to the strong passes: index = t0 + k·step.
            let pts: Vec<(f64, f64)> = passes
                .iter()
                .filter(|(_, q)| q.strong)
                .map(|(k, q)| (*k, q.index as f64))
                .collect();
            if pts.len() >= 3 {
                let n = pts.len() as f64;
                let (sk, si) = pts.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
                let (mk, mi) = (sk / n, si / n);
                let (num, den) = pts.iter().fold((0.0, 0.0), |a, p| {
                    (a.0 + (p.0 - mk) * (p.1 - mi), a.1 + (p.0 - mk).powi(2))
                });
                if den > 0.0 {
                    let s = num / den;
                    // Slip and speed error move the period by a few per cent at most.
                    if (s / p - 1.0).abs() < 0.05 {
                        step = s;
                        t0 = mi - s * mk;
                    }
                }
            }
        }
    }
    passes.into_iter().map(|(_, q)| q).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn passes_follow_a_period_slightly_off_the_nominal_one() {
        // Spikes every 101.3 samples, tracked with the nominal 100: the refit follows the drift.
        let mut e = vec![0.1; 20000];
        let mut t = 50.0;
        while t < 19990.0 {
            e[t as usize] = 1.0;
            t += 101.3;
        }
        let p = track(&e, 100.0);
        assert!(p.len() > 190, "{}", p.len());
        assert!(p.iter().all(|q| q.strong && q.peak == 1.0));
    }
}
