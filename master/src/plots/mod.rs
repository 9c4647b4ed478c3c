//! PNG plots of the study (SPEC section 5, the paper's Figs. 5, 8, 9, 12 and 13), drawn with
//! `plotters` on its bitmap backend. Text is rasterized here with `ab_glyph` from the DejaVu Sans
//! font embedded by the `dejavu` crate ([`Canvas`] wraps the bitmap backend and replaces its
//! text drawing), so nothing is read from the system at run time: no font files, no fontconfig.
//!
//! The figures take plain series ([`CaseSeries`]: a case's record and metrics, its legend and
//! colour); [`write_study_plots`] and [`write_benchmark_plots`] write every figure whose cases are
//! present and skip the others.
//!
//! One file per concern: `canvas.rs` (the bitmap backend with embedded-font text), `style.rs`
//! (colors, fonts, frames, axes, legends), and one file per figure.

pub mod boxes;
mod canvas;
mod estimation;
mod fig12;
mod fig13;
mod fig5;
mod fig8;
mod fig9;
mod fit;
pub mod front;
mod style;

pub use canvas::Canvas;
pub use estimation::{write_estimation_plot, EstimateTraces};
pub use fit::write_fit_plot;

use crate::cases::Case;
use crate::cosim::Record;
use crate::metrics::Metrics;
use canvas::fonts;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::error::Error;
use std::path::{Path, PathBuf};

type DrawResult<T = ()> = Result<T, Box<dyn Error>>;
type Area<'a> = DrawingArea<Canvas<'a>, Shift>;
type Chart<'a, 'b> = ChartContext<'a, Canvas<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Image size of every figure \[px\].
pub const SIZE: (u32, u32) = (1200, 800);
/// Length of the time window of the force-tracking and hysteresis figures \[s\].
pub const WINDOW: f64 = 5.0;

/// The font family asked for (every family is drawn with the embedded DejaVu Sans).
const FONT: &str = "sans-serif";
const TITLE_PX: u32 = 26;
const SUBTITLE_PX: u32 = 17;
const CAPTION_PX: u32 = 19;
const DESC_PX: u32 = 19;
const LABEL_PX: u32 = 16;
const LEGEND_PX: u32 = 16;

/// The figure files, in the order they are written.
pub const FIG12: &str = "fig12_floor_accelerations.png";
pub const FIG13: &str = "fig13_rms_acceleration.png";
pub const FIG9: &str = "fig9_force_tracking.png";
pub const FIG8: &str = "fig8_force_velocity.png";
pub const FIG5: &str = "fig5_hysteresis.png";

/// The line a study prints after drawing its figures: "plots: PATH, PATH, ...".
pub fn print_written(plots: &[PathBuf]) {
    let paths: Vec<_> = plots.iter().map(|p| p.display().to_string()).collect();
    println!("plots: {}", paths.join(", "));
}

/// Write the study's PNG figures into `out_dir` (created if needed) and return the files
/// written. `motion_name` is shown under each title, `stories` is the number of floors N.
/// A figure whose cases are not all in `results` is skipped:
/// - `fig12_floor_accelerations.png`: a_1 and a_N against time, (d) vs (b);
/// - `fig13_rms_acceleration.png`: RMS absolute acceleration per floor, every case present;
/// - `fig9_force_tracking.png`: f_d and the applied force (plant.f + plant.f_act) against time
///   for (d) and (g), over the [`WINDOW`] s of the strongest ground motion;
/// - `fig8_force_velocity.png`: f_d against the isolation-layer velocity for (g) and (d);
/// - `fig5_hysteresis.png`: damper force against x_1 and against xd_1 for (c), (d), (e), as
///   present (needs (d)), over the same window as Fig. 9.
pub fn write_study_plots(
    out_dir: &Path,
    motion_name: &str,
    stories: usize,
    results: &[CaseSeries],
) -> Result<Vec<PathBuf>, String> {
    let find = |c: Case| results.iter().find(|r| r.case == c).cloned();
    let n = stories.max(1);
    let mut fig = Figures::new(out_dir)?;
    let mut emit = |file: &str, draw: &dyn Fn(&Path) -> DrawResult| fig.emit(file, draw);
    if let (Some(d), Some(b)) = (find(Case::D), find(Case::B)) {
        emit(FIG12, &|p| fig12::fig12(p, motion_name, n, &d, &b))?;
    }
    if !results.is_empty() {
        emit(FIG13, &|p| {
            fig13::fig13(
                p,
                "Fig. 13  RMS absolute acceleration per floor",
                "(a)-(d): the paper's Fig. 13 cases (strong colours); the other cases lighter",
                motion_name,
                n,
                results,
            )
        })?;
    }
    if let (Some(d), Some(g)) = (find(Case::D), find(Case::G)) {
        emit(FIG9, &|p| {
            fig9::fig9(p, motion_name, &[d.clone(), g.clone()])
        })?;
        emit(FIG8, &|p| {
            fig8::fig8(p, motion_name, &[g.clone(), d.clone()])
        })?;
    }
    if find(Case::D).is_some() {
        // Drawing order: (d) last, on top.
        let loops: Vec<CaseSeries> = [Case::E, Case::C, Case::D]
            .into_iter()
            .filter_map(find)
            .collect();
        emit(FIG5, &|p| fig5::fig5(p, motion_name, &loops))?;
    }
    Ok(fig.written)
}

/// One figure drawn into `path` with `draw` (the fonts loaded first); an error names the file.
fn draw_to(path: &Path, draw: impl FnOnce(&Path) -> DrawResult) -> Result<PathBuf, String> {
    fonts()?;
    draw(path).map_err(|e| format!("plotting {}: {e}", path.display()))?;
    Ok(path.to_path_buf())
}

/// The figures of one folder: created, then each drawn into it and listed.
struct Figures<'a> {
    dir: &'a Path,
    written: Vec<PathBuf>,
}

impl<'a> Figures<'a> {
    fn new(dir: &'a Path) -> Result<Self, String> {
        fonts()?;
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        Ok(Figures {
            dir,
            written: Vec::new(),
        })
    }

    /// Draw `file` with `draw`; an error names the file.
    fn emit(&mut self, file: &str, draw: &dyn Fn(&Path) -> DrawResult) -> Result<(), String> {
        let path = self.dir.join(file);
        draw(&path).map_err(|e| format!("plotting {}: {e}", path.display()))?;
        self.written.push(path);
        Ok(())
    }
}

/// The benchmark's PNG figures into `out_dir` (the files written); a figure whose cases are not
/// all present is skipped:
/// - `fig13_rms_acceleration.png`: RMS absolute acceleration per floor, every case;
/// - `fig8_force_velocity.png`: f_d against xd\[1\] for LQG (clipped-optimal) and the bilinear
///   H-infinity law with full state and with the Kalman estimate;
/// - `fig9_force_tracking.png`: f_d and f against time for the same three cases.
pub fn write_benchmark_plots(
    out_dir: &Path,
    motion_name: &str,
    stories: usize,
    refs: &[CaseSeries],
) -> Result<Vec<PathBuf>, String> {
    let find = |key: &str| refs.iter().find(|r| r.tag == key).cloned();
    let mut fig = Figures::new(out_dir)?;
    let mut emit = |file: &str, draw: &dyn Fn(&Path) -> DrawResult| fig.emit(file, draw);
    if !refs.is_empty() {
        emit(FIG13, &|p| {
            fig13::fig13(
                p,
                "Fig. 13-style  RMS absolute acceleration per floor, Dyke et al. (1996) benchmark",
                "strong colours: uncontrolled, passive-on, clipped-optimal and the proposed law",
                motion_name,
                stories.max(1),
                refs,
            )
        })?;
    }
    let laws: Option<Vec<CaseSeries>> = ["clipped-optimal", "proposed", "proposed-kalman"]
        .into_iter()
        .map(find)
        .collect();
    if let Some(laws) = laws {
        emit(FIG8, &|p| fig8::fig8(p, motion_name, &laws))?;
        emit(FIG9, &|p| fig9::fig9(p, motion_name, &laws))?;
    }
    Ok(fig.written)
}

/// A case as the figures draw it: `case` gives its colour (a benchmark case borrows the colour
/// of the study case it resembles), `tag` names it in legends and messages, `title` in captions,
/// `emphasized` draws it strong in Fig. 13; its record holds the study's recorded variables
/// ([`crate::cases::recorded`]).
#[derive(Clone)]
pub struct CaseSeries<'a> {
    pub case: Case,
    pub tag: String,
    pub title: String,
    pub emphasized: bool,
    pub record: &'a Record,
    pub metrics: &'a Metrics,
}

impl<'a> CaseSeries<'a> {
    /// A study case: its own colour, its letter, "(d) label", strong for (a)-(d).
    pub fn of_study(case: Case, record: &'a Record, metrics: &'a Metrics) -> CaseSeries<'a> {
        CaseSeries {
            case,
            tag: case.letter().to_string(),
            title: format!("({}) {}", case.letter(), case.label()),
            emphasized: style::emphasized(case),
            record,
            metrics,
        }
    }

    fn col(&self, name: &str) -> DrawResult<Vec<f64>> {
        self.record.column(name).ok_or_else(|| {
            format!("the record of case ({}) has no column \"{name}\"", self.tag).into()
        })
    }

    fn title(&self) -> String {
        self.title.clone()
    }

    /// The force applied at the isolation layer: damper force plus ideal-actuator force.
    fn applied_force(&self) -> DrawResult<Vec<f64>> {
        let f = self.col("plant.f")?;
        let a = self.col("plant.f_act")?;
        Ok(f.iter().zip(&a).map(|(f, a)| f + a).collect())
    }
}
