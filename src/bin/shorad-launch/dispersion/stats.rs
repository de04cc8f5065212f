//! The statistics table of a study: per quantity, over the launches that ran, the mean, the
//! sample standard deviation, the 5th, 50th and 95th percentiles (linear between order
//! statistics, p·(n−1) from the smallest, as numpy's default) and the extremes.

/// The statistics of one quantity.
#[derive(Clone, Debug, PartialEq)]
pub struct Stats {
    pub n: usize,
    pub mean: f64,
    pub sd: f64,
    pub p5: f64,
    pub p50: f64,
    pub p95: f64,
    pub min: f64,
    pub max: f64,
}

/// The percentile `p` (in [0, 1]) of sorted values.
fn percentile(sorted: &[f64], p: f64) -> f64 {
    let h = p * (sorted.len() - 1) as f64;
    let k = (h.floor() as usize).min(sorted.len() - 1);
    let next = sorted[(k + 1).min(sorted.len() - 1)];
    sorted[k] + (h - k as f64) * (next - sorted[k])
}

impl Stats {
    /// None for no values.
    pub fn of(values: &[f64]) -> Option<Self> {
        let n = values.len();
        if n == 0 {
            return None;
        }
        let mean = values.iter().sum::<f64>() / n as f64;
        let ss: f64 = values.iter().map(|v| (v - mean).powi(2)).sum();
        let sd = if n > 1 {
            (ss / (n - 1) as f64).sqrt()
        } else {
            0.0
        };
        let mut sorted = values.to_vec();
        sorted.sort_by(f64::total_cmp);
        Some(Self {
            n,
            mean,
            sd,
            p5: percentile(&sorted, 0.05),
            p50: percentile(&sorted, 0.50),
            p95: percentile(&sorted, 0.95),
            min: sorted[0],
            max: sorted[n - 1],
        })
    }

    /// The columns after the quantity's name, in the order of [`HEADER`].
    pub fn values(&self) -> [f64; 7] {
        [
            self.mean, self.sd, self.p5, self.p50, self.p95, self.min, self.max,
        ]
    }
}

/// The column names of the table after `quantity` and `n`.
pub const HEADER: [&str; 7] = ["mean", "sd", "P5", "P50", "P95", "min", "max"];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statistics_of_one_to_ten() {
        let v: Vec<f64> = (1..=10).rev().map(f64::from).collect();
        let s = Stats::of(&v).unwrap();
        assert_eq!(s.mean, 5.5);
        assert!((s.sd - (55.0f64 / 6.0).sqrt()).abs() < 1e-12);
        // numpy.percentile(range(1, 11), [5, 50, 95]) = 1.45, 5.5, 9.55
        assert!((s.p5 - 1.45).abs() < 1e-12 && (s.p50 - 5.5).abs() < 1e-12);
        assert!((s.p95 - 9.55).abs() < 1e-12);
        assert_eq!((s.min, s.max), (1.0, 10.0));
        assert_eq!(Stats::of(&[2.0]).unwrap().p95, 2.0);
        assert!(Stats::of(&[]).is_none());
    }
}
