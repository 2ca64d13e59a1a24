//! The entry–exit interval of a spall from the passes' envelope averaged on the exit impact
//! (Sawalhi & Randall 2011): the ball's entry into the spall (the race de-stresses: a step) and
//! its strike on the exit edge (an impact) each excite the structure; averaged over many passes
//! aligned on the exit impact, the entry shows as a separate bump before it, whatever the slip
//! jitter of the passes (it moves the pair, not the interval within it).

use super::passes::{Pass, quantile};

/// The interval read from an averaged envelope, in samples.
#[derive(Debug, Clone)]
pub struct Interval {
    /// The averaged interval (samples), entry to exit.
    pub samples: f64,
    /// 10th and 90th percentile of the single-pass readings (samples).
    pub spread: (f64, f64),
    /// Passes averaged.
    pub passes: usize,
    /// Passes whose own envelope showed the entry near the averaged interval.
    pub readings: usize,
    /// The (entry, exit) sample of each pass that was read.
    pub pairs: Vec<(usize, usize)>,
}

/// Why no interval could be read.
#[derive(Debug, Clone)]
pub enum NoInterval {
    /// Too few strong passes to average.
    TooFewPasses {
        /// The strong passes found.
        strong: usize,
        /// The fewest the average takes.
        needed: usize,
    },
    /// No bump before the exit rises clear of the averaged noise; `resolution` is the rise of
    /// the exit event (samples): an entry closer than that merges with it.
    NotResolved {
        /// The exit event's rise (samples).
        resolution: f64,
        /// The best bump's height in standard errors of the average.
        snr: f64,
    },
}

/// The fewest strong passes the average takes (the noise of the mean falls as 1/√passes).
pub const MIN_PASSES: usize = 10;
/// A bump counts as the entry when it stands this many standard errors of the average above
/// the valley between it and the exit (and above the envelope's floor).
pub const MIN_BUMP_SNR: f64 = 4.0;

/// Reads the entry–exit interval from envelope `e` and its `passes`; the entry is looked for
/// up to `max_lead` samples before the exit (the widest spall the ball allows, at most half a
/// period: beyond, the exit of the previous pass would pair with this entry).
pub fn read(e: &[f64], passes: &[Pass], max_lead: usize) -> Result<Interval, NoInterval> {
    let strong: Vec<usize> = passes
        .iter()
        .filter(|p| p.strong)
        .map(|p| p.index)
        .collect();
    let lead = max_lead.max(4);
    let after = 4usize;
    let used: Vec<usize> = strong
        .iter()
        .copied()
        .filter(|&i| i >= lead && i + after < e.len())
        .collect();
    if used.len() < MIN_PASSES {
        return Err(NoInterval::TooFewPasses {
            strong: used.len(),
            needed: MIN_PASSES,
        });
    }
    let len = lead + after + 1;
    let n = used.len() as f64;
    let mut mean = vec![0.0; len];
    let mut sq = vec![0.0; len];
    for &i in &used {
        for (j, v) in e[i - lead..=i + after].iter().enumerate() {
            mean[j] += v / n;
            sq[j] += v * v / n;
        }
    }
    let se: Vec<f64> = (0..len)
        .map(|j| ((sq[j] - mean[j] * mean[j]).max(0.0) / n).sqrt())
        .collect();
    let floor = quantile(e, 0.5);
    let top = mean[lead];
    // The exit's rise: back from its peak to where the average falls below half way up.
    let half = floor + 0.5 * (top - floor);
    let mut rise = 0usize;
    while rise < lead && mean[lead - rise] >= half {
        rise += 1;
    }
    let min_lead = rise + 2;
    // The highest local maximum in [lead − max_lead, lead − min_lead] over the valley between
    // it and the exit; it must then stand out of the averaged noise (a wiggle of a noise-free
    // signal has a tiny standard error: ranking by it would pick the wiggle).
    let mut best: Option<(usize, f64, f64)> = None;
    if min_lead < lead {
        for j in 1..=(lead - min_lead) {
            if j + 1 >= len || mean[j] < mean[j - 1] || mean[j] < mean[j + 1] {
                continue;
            }
            let valley = mean[j..=lead - rise]
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min);
            let height = mean[j] - valley.max(floor);
            if best.is_none_or(|b| height > b.1) {
                best = Some((j, height, height / se[j].max(f64::MIN_POSITIVE)));
            }
        }
    }
    let Some((j, _, _)) = best.filter(|b| b.2 >= MIN_BUMP_SNR) else {
        return Err(NoInterval::NotResolved {
            resolution: rise as f64,
            snr: best.map_or(0.0, |b| b.2),
        });
    };
    // Parabolic refinement of the bump's position.
    let refine = |m: &[f64], j: usize| -> f64 {
        if j == 0 || j + 1 >= m.len() {
            return j as f64;
        }
        let d = m[j - 1] - 2.0 * m[j] + m[j + 1];
        if d < 0.0 {
            j as f64 + 0.5 * (m[j - 1] - m[j + 1]) / d
        } else {
            j as f64
        }
    };
    let interval = lead as f64 - refine(&mean, j);
    // Single passes: the largest sample within ±25 % (at least ±2 samples) of the averaged
    // entry, when it rises above the envelope's floor.
    let w = (0.25 * interval).max(2.0) as usize;
    let mut single = Vec::new();
    let mut pairs = Vec::new();
    for &i in &used {
        let a = (i - lead + j).saturating_sub(w);
        let b = (i - lead + j + w).min(i - min_lead.min(i));
        if b <= a {
            continue;
        }
        let (k, v) = (a..=b)
            .map(|k| (k, e[k]))
            .max_by(|x, y| x.1.total_cmp(&y.1))
            .expect("non-empty window");
        if v > floor + se[j] * n.sqrt() {
            single.push((i - k) as f64);
            pairs.push((k, i));
        }
    }
    let spread = if single.len() >= 3 {
        (quantile(&single, 0.1), quantile(&single, 0.9))
    } else {
        (interval, interval)
    };
    Ok(Interval {
        samples: interval,
        spread,
        passes: used.len(),
        readings: single.len(),
        pairs,
    })
}
