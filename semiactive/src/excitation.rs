//! Ground motions built into the project.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Parameters of the built-in band-limited random excitation (the paper's shaker test: random
/// acceleration with frequency range 0-20 Hz).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BandLimitedRandom {
    pub seed: u64,
    /// Highest frequency [Hz]; components are spread evenly over (0, f_max].
    pub f_max: f64,
    /// RMS of the acceleration over the record [m/s2].
    pub rms: f64,
    pub duration: f64,
    pub dt: f64,
}

impl Default for BandLimitedRandom {
    /// 60 s at 1 kHz, 0-20 Hz, 0.5 m/s2 RMS (peak about 1.8 m/s2), seed 1.
    fn default() -> Self {
        BandLimitedRandom {
            seed: 1,
            f_max: 20.0,
            rms: 0.5,
            duration: 60.0,
            dt: 1e-3,
        }
    }
}

impl BandLimitedRandom {
    /// Samples at t = 0, dt, ..., duration: a sum of equal-amplitude cosines at frequencies
    /// k / duration up to f_max with phases uniform in [0, 2 pi) drawn from ChaCha8 with the
    /// seed (so the same seed gives the same record on every platform), scaled to the RMS.
    pub fn samples(&self) -> Vec<f64> {
        let n = (self.duration / self.dt).round() as usize + 1;
        let df = 1.0 / self.duration;
        let count = (self.f_max / df).floor().max(1.0) as usize;
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let comps: Vec<(f64, f64)> = (1..=count)
            .map(|k| {
                (
                    2.0 * std::f64::consts::PI * k as f64 * df,
                    rng.gen_range(0.0..2.0 * std::f64::consts::PI),
                )
            })
            .collect();
        // Each unit-amplitude cosine has mean square 1/2 over whole periods.
        let amp = self.rms * (2.0 / count as f64).sqrt();
        (0..n)
            .map(|i| {
                let t = i as f64 * self.dt;
                amp * comps.iter().map(|(w, p)| (w * t + p).cos()).sum::<f64>()
            })
            .collect()
    }
}
