//! `cosim tune`: the tuning study of the controller defaults (docs/tuning.md). Case (d) over a
//! grid of rho, m0 and gammaFactor, and cases (f), (g) over rForce, each against the passive
//! cases (b), (c) and (e), on the random excitation at each RMS and on El Centro when it is
//! installed. A table per motion on the terminal, all rows in `tuning.csv`.

use crate::cosim::Value;
use crate::study::{available_threads, run_case, run_cases, Case, Metrics, StudyConfig};
use semiactive::excitation::{BandLimitedRandom, GroundMotion};
use std::path::Path;

/// The communication step of the tuning runs [s].
const H: f64 = 1e-3;

/// The values tried.
#[derive(Clone, Debug)]
pub struct TuneGrid {
    pub rho: Vec<f64>,
    pub m0: Vec<f64>,
    pub gamma_factor: Vec<f64>,
    /// LQR rForce (cases (f) and (g)).
    pub r_force: Vec<f64>,
    /// RMS of the random excitation, one motion each [m/s2].
    pub rms: Vec<f64>,
    /// Duration of the random excitation \[s\].
    pub duration: f64,
}

impl TuneGrid {
    /// Closed-loop runs per motion: three passive cases, the (d) grid, (f) and (g) per rForce.
    fn runs_per_motion(&self) -> usize {
        3 + self.rho.len() * self.m0.len() * self.gamma_factor.len() + 2 * self.r_force.len()
    }
}

/// (mean over floors of rms a / rms a of (b), top floor's ratio, peak x1 ratio).
fn ratios_to_b(m: &Metrics, b: &Metrics) -> (f64, f64, f64) {
    let n = m.rms_accel.len();
    (
        m.rms_accel
            .iter()
            .zip(&b.rms_accel)
            .map(|(a, b)| a / b)
            .sum::<f64>()
            / n as f64,
        m.rms_accel[n - 1] / b.rms_accel[n - 1],
        m.peak_x1 / b.peak_x1,
    )
}

/// The motions: random at each RMS, and El Centro if `repo` has it.
fn motions(grid: &TuneGrid, repo: &Path) -> Result<Vec<(String, Vec<f64>)>, String> {
    let mut motions: Vec<(String, Vec<f64>)> = grid
        .rms
        .iter()
        .map(|&r| {
            (
                format!("random {r} m/s2 RMS"),
                BandLimitedRandom {
                    duration: grid.duration,
                    rms: r,
                    ..Default::default()
                }
                .samples(),
            )
        })
        .collect();
    if let Some(p) = project_data::el_centro_path(repo) {
        let g = GroundMotion::from_at2(
            "El Centro",
            &std::fs::read_to_string(p).map_err(|e| e.to_string())?,
        )?;
        motions.push(("el-centro".into(), g.resampled(H)));
    } else {
        eprintln!("cosim tune: El Centro not found (run scripts/python-env.sh); tuning on the random excitation only");
    }
    Ok(motions)
}

/// Run the grid on `base` (FMUs, stories, extra parameters; its `ag` and `h` are replaced) and
/// write `out/tuning.csv`.
pub fn tune(base: &StudyConfig, grid: &TuneGrid, repo: &Path, out: &Path) -> Result<(), String> {
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let motions = motions(grid, repo)?;
    let threads = available_threads();
    let total = motions.len() * grid.runs_per_motion();
    let pb = indicatif::ProgressBar::new(total as u64).with_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} closed-loop runs ({eta} left)",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let mut csv = String::from("motion,rho,m0,gammaFactor,case,mean_rms_a_ratio_to_b,rms_a_top_ratio_to_b,peak_x1_ratio_to_b,tracking_error,dissipative_share,rms_force\n");
    for (name, ag) in &motions {
        let base = StudyConfig {
            ag: ag.clone(),
            h: H,
            ..base.clone()
        };
        let mut passive: Vec<(String, Metrics)> = Vec::new();
        for (c, r) in run_cases(&base, &[Case::B, Case::C, Case::E], threads) {
            passive.push((format!("({})", c.letter()), r?.1));
        }
        let b = passive[0].1.clone();
        println!("Ground motion: {name}");
        println!(
            "{:<32}{:>14}{:>14}{:>14}{:>12}{:>12}{:>12}",
            "configuration",
            "mean rms a/b",
            "rms a_top/b",
            "peak x1/b",
            "track err",
            "dissip.",
            "rms f [N]"
        );
        // One table line and one CSV row; NaN for the grid values a case does not use.
        let mut line = |label: &str, rho: f64, m0: f64, gf: f64, case: &str, m: &Metrics| {
            let (s, top, x1) = ratios_to_b(m, &b);
            pb.inc(1);
            pb.println(format!(
                "{label:<32}{s:>14.4}{top:>14.4}{x1:>14.4}{:>12.4}{:>12.4}{:>12.4}",
                m.tracking_error, m.dissipative_share, m.rms_force
            ));
            csv.push_str(&format!(
                "{name},{rho},{m0},{gf},{case},{s},{top},{x1},{},{},{}\n",
                m.tracking_error, m.dissipative_share, m.rms_force
            ));
        };
        for (label, m) in &passive {
            line(label, f64::NAN, f64::NAN, f64::NAN, label, m);
        }
        for &r in &grid.rho {
            for &m in &grid.m0 {
                // The gammaFactor variants of one (rho, m0) run in parallel.
                let results: Vec<Result<Metrics, String>> = std::thread::scope(|s| {
                    let hs: Vec<_> = grid
                        .gamma_factor
                        .iter()
                        .map(|&gf| {
                            let mut cfg = base.clone();
                            cfg.controller_parameters.extend([
                                ("rho".to_string(), Value::Real(r)),
                                ("m0".into(), Value::Real(m)),
                                ("gammaFactor".into(), Value::Real(gf)),
                            ]);
                            s.spawn(move || run_case(&cfg, Case::D).map(|x| x.1))
                        })
                        .collect();
                    hs.into_iter()
                        .map(|h| h.join().unwrap_or(Err("panicked".into())))
                        .collect()
                });
                for (gf, res) in grid.gamma_factor.iter().zip(results) {
                    let met = res?;
                    line(&format!("(d) rho {r} m0 {m} gF {gf}"), r, m, *gf, "d", &met);
                }
            }
        }
        for &rf in &grid.r_force {
            let mut cfg = base.clone();
            cfg.controller_parameters
                .push(("rForce".to_string(), Value::Real(rf)));
            for (c, res) in run_cases(&cfg, &[Case::F, Case::G], threads) {
                let met = res?.1;
                line(
                    &format!("({}) rForce {rf}", c.letter()),
                    f64::NAN,
                    f64::NAN,
                    f64::NAN,
                    &c.letter().to_string(),
                    &met,
                );
            }
        }
        println!();
    }
    pb.finish_and_clear();
    let path = out.join("tuning.csv");
    std::fs::write(&path, csv).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    println!("tuning table in {}", path.display());
    Ok(())
}
