//! PNG plots of the study (SPEC section 5, the paper's Figs. 5, 8, 9, 12 and 13), drawn with
//! `plotters` on its bitmap backend. Text is rasterized here with `ab_glyph` from the DejaVu Sans
//! font embedded by the `dejavu` crate ([`Canvas`] wraps the bitmap backend and replaces its
//! text drawing), so nothing is read from the system at run time: no font files, no fontconfig.
//!
//! [`write_study_plots`] writes every figure whose cases are present and skips the others.

use crate::cosim::Record;
use crate::study::{Case, Metrics};
use ab_glyph::{point, Font, FontRef, PxScale, ScaleFont};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters_backend::text_anchor::{HPos as BHPos, VPos as BVPos};
use plotters_backend::{BackendColor, BackendCoord, BackendTextStyle, DrawingErrorKind};
use std::error::Error;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

type DrawResult<T = ()> = Result<T, Box<dyn Error>>;
type Area<'a> = DrawingArea<Canvas<'a>, Shift>;
type Chart<'a, 'b> = ChartContext<'a, Canvas<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Image size of every figure [px].
pub const SIZE: (u32, u32) = (1200, 800);
/// Length of the time window of the force-tracking and hysteresis figures [s].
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
    results: &[(Case, &Record, &Metrics)],
) -> Result<Vec<PathBuf>, String> {
    fonts()?;
    std::fs::create_dir_all(out_dir)
        .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let find = |c: Case| {
        results.iter().find(|r| r.0 == c).map(|r| CaseRef {
            case: r.0,
            rec: r.1,
            metrics: r.2,
        })
    };
    let n = stories.max(1);
    let mut written = Vec::new();
    let mut emit = |file: &str, draw: &dyn Fn(&Path) -> DrawResult| -> Result<(), String> {
        let path = out_dir.join(file);
        draw(&path).map_err(|e| format!("plotting {}: {e}", path.display()))?;
        written.push(path);
        Ok(())
    };
    if let (Some(d), Some(b)) = (find(Case::D), find(Case::B)) {
        emit(FIG12, &|p| fig12(p, motion_name, n, &d, &b))?;
    }
    let present: Vec<CaseRef> = results
        .iter()
        .map(|r| CaseRef {
            case: r.0,
            rec: r.1,
            metrics: r.2,
        })
        .collect();
    if !present.is_empty() {
        emit(FIG13, &|p| fig13(p, motion_name, n, &present))?;
    }
    if let (Some(d), Some(g)) = (find(Case::D), find(Case::G)) {
        emit(FIG9, &|p| fig9(p, motion_name, &[d, g]))?;
        emit(FIG8, &|p| fig8(p, motion_name, &[g, d]))?;
    }
    if find(Case::D).is_some() {
        // Drawing order: (d) last, on top.
        let loops: Vec<CaseRef> = [Case::E, Case::C, Case::D]
            .into_iter()
            .filter_map(find)
            .collect();
        emit(FIG5, &|p| fig5(p, motion_name, &loops))?;
    }
    Ok(written)
}

#[derive(Clone, Copy)]
struct CaseRef<'a> {
    case: Case,
    rec: &'a Record,
    metrics: &'a Metrics,
}

impl CaseRef<'_> {
    fn col(&self, name: &str) -> DrawResult<Vec<f64>> {
        self.rec.column(name).ok_or_else(|| {
            format!(
                "the record of case ({}) has no column \"{name}\"",
                self.case.letter()
            )
            .into()
        })
    }

    fn title(&self) -> String {
        format!("({}) {}", self.case.letter(), self.case.label())
    }

    /// The force applied at the isolation layer: damper force plus ideal-actuator force.
    fn applied_force(&self) -> DrawResult<Vec<f64>> {
        let f = self.col("plant.f")?;
        let a = self.col("plant.f_act")?;
        Ok(f.iter().zip(&a).map(|(f, a)| f + a).collect())
    }
}

/// The embedded fonts: regular and bold DejaVu Sans.
struct Fonts {
    regular: FontRef<'static>,
    bold: FontRef<'static>,
}

fn fonts() -> Result<&'static Fonts, String> {
    static FONTS: OnceLock<Result<Fonts, String>> = OnceLock::new();
    FONTS
        .get_or_init(|| {
            let parse = |b: &'static [u8]| {
                FontRef::try_from_slice(b)
                    .map_err(|e| format!("the embedded DejaVu Sans font does not parse: {e}"))
            };
            Ok(Fonts {
                regular: parse(dejavu::sans::regular())?,
                bold: parse(dejavu::sans::bold())?,
            })
        })
        .as_ref()
        .map_err(|e| e.clone())
}

/// A PNG canvas: plotters' bitmap backend with its own text rendering. (plotters' `ab_glyph`
/// text drops each glyph's left side bearing, which spaces digits unevenly; its other font
/// option needs the system's fonts.) Text is laid out with the font's advances and kerning,
/// anchored and rotated the way plotters' default `draw_text` does it.
pub struct Canvas<'a> {
    inner: BitMapBackend<'a>,
}

impl<'a> Canvas<'a> {
    pub fn new(path: &'a Path, size: (u32, u32)) -> Self {
        Canvas {
            inner: BitMapBackend::new(path, size),
        }
    }
}

/// The glyphs of `text` at `px` pixels: (glyph, x of its origin), the width and the height
/// (ascent - descent) of the line, and its ascent.
fn layout(
    font: &FontRef<'static>,
    px: f64,
    text: &str,
) -> (Vec<(ab_glyph::GlyphId, f32)>, f32, f32, f32) {
    let f = font.as_scaled(PxScale::from(px as f32));
    let mut x = 0.0f32;
    let mut prev = None;
    let mut glyphs = Vec::with_capacity(text.len());
    for c in text.chars() {
        let id = f.glyph_id(c);
        if let Some(p) = prev {
            x += f.kern(p, id);
        }
        glyphs.push((id, x));
        x += f.h_advance(id);
        prev = Some(id);
    }
    (glyphs, x, f.ascent() - f.descent(), f.ascent())
}

fn text_font<S: BackendTextStyle>(style: &S) -> Result<&'static FontRef<'static>, String> {
    let fonts = fonts()?;
    Ok(match style.style() {
        plotters_backend::FontStyle::Bold => &fonts.bold,
        _ => &fonts.regular,
    })
}

impl DrawingBackend for Canvas<'_> {
    type ErrorType = <BitMapBackend<'static> as DrawingBackend>::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }
    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.ensure_prepared()
    }
    fn present(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.present()
    }
    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_pixel(point, color)
    }
    fn draw_line<S: plotters_backend::BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_line(from, to, style)
    }
    fn draw_rect<S: plotters_backend::BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }
    fn draw_path<S: plotters_backend::BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_path(path, style)
    }
    fn draw_circle<S: plotters_backend::BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_circle(center, radius, style, fill)
    }
    fn fill_polygon<S: plotters_backend::BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.fill_polygon(vert, style)
    }
    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        (w, h): (u32, u32),
        src: &[u8],
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.blit_bitmap(pos, (w, h), src)
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), DrawingErrorKind<Self::ErrorType>> {
        let font = text_font(style).map_err(|e| DrawingErrorKind::FontError(e.into()))?;
        let (_, w, h, _) = layout(font, style.size(), text);
        Ok((w.ceil() as u32, h.ceil() as u32))
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let font = text_font(style).map_err(|e| DrawingErrorKind::FontError(e.into()))?;
        let scale = PxScale::from(style.size() as f32);
        let (glyphs, w, h, ascent) = layout(font, style.size(), text);
        let (w, h) = (w.ceil() as i32, h.ceil() as i32);
        let dx = match style.anchor().h_pos {
            BHPos::Left => 0,
            BHPos::Right => -w,
            BHPos::Center => -w / 2,
        };
        let dy = match style.anchor().v_pos {
            BVPos::Top => 0,
            BVPos::Center => -h / 2,
            BVPos::Bottom => -h,
        };
        let trans = style.transform();
        let (cw, ch) = self.get_size();
        for (id, x) in glyphs {
            let Some(outline) =
                font.outline_glyph(id.with_scale_and_position(scale, point(x, ascent)))
            else {
                continue;
            };
            let b = outline.px_bounds();
            let (bx, by) = (b.min.x as i32, b.min.y as i32);
            let mut pixels = Vec::new();
            outline.draw(|px, py, cov| {
                if cov > 0.0 {
                    pixels.push((bx + px as i32, by + py as i32, cov));
                }
            });
            for (px, py, cov) in pixels {
                let (tx, ty) = trans.transform(px + dx, py + dy);
                let (tx, ty) = (pos.0 + tx, pos.1 + ty);
                if tx >= 0 && ty >= 0 && (tx as u32) < cw && (ty as u32) < ch {
                    let alpha = color.alpha * cov.min(1.0) as f64;
                    self.inner.draw_pixel(
                        (tx, ty),
                        BackendColor {
                            alpha,
                            rgb: color.rgb,
                        },
                    )?;
                }
            }
        }
        Ok(())
    }
}

/// The color of a case; (a)-(d) strong, the rest distinct but weaker hues.
fn case_color(c: Case) -> RGBColor {
    match c {
        Case::A => RGBColor(70, 70, 70),
        Case::B => RGBColor(230, 120, 20),
        Case::C => RGBColor(40, 150, 60),
        Case::D => RGBColor(25, 75, 200),
        Case::E => RGBColor(200, 60, 160),
        Case::F => RGBColor(150, 100, 50),
        Case::G => RGBColor(215, 35, 35),
        Case::H => RGBColor(20, 165, 175),
        Case::I => RGBColor(140, 80, 200),
        Case::J => RGBColor(165, 165, 30),
    }
}

fn emphasized(c: Case) -> bool {
    matches!(c, Case::A | Case::B | Case::C | Case::D)
}

/// `c` moved towards white by `t` in [0, 1].
fn lighter(c: RGBColor, t: f64) -> RGBColor {
    let m = |v: u8| (v as f64 + (255.0 - v as f64) * t).round() as u8;
    RGBColor(m(c.0), m(c.1), m(c.2))
}

fn font(px: u32) -> TextStyle<'static> {
    (FONT, px).into_font().color(&BLACK)
}

fn bold(px: u32) -> TextStyle<'static> {
    (FONT, px, FontStyle::Bold).into_font().color(&BLACK)
}

/// Fill the figure white, draw the title and the motion name, return the area below.
fn frame<'a>(root: &Area<'a>, title: &str, motion_name: &str) -> DrawResult<Area<'a>> {
    root.fill(&WHITE)?;
    let (w, _) = root.dim_in_pixel();
    let (head, body) = root.split_vertically(70);
    let center = |px| font(px).pos(Pos::new(HPos::Center, VPos::Top));
    head.draw(&Text::new(
        title.to_string(),
        (w as i32 / 2, 10),
        bold(TITLE_PX).pos(Pos::new(HPos::Center, VPos::Top)),
    ))?;
    head.draw(&Text::new(
        format!("ground motion: {motion_name}"),
        (w as i32 / 2, 44),
        center(SUBTITLE_PX),
    ))?;
    Ok(body)
}

fn absmax(v: &[f64]) -> f64 {
    v.iter()
        .filter(|x| x.is_finite())
        .fold(0.0, |m, x| m.max(x.abs()))
}

/// A symmetric range ±(1 + pad)·max|v| over all `vs`, never empty.
fn sym_range(vs: &[&[f64]], pad: f64) -> std::ops::Range<f64> {
    let m = vs.iter().map(|v| absmax(v)).fold(0.0, f64::max);
    let m = if m > 0.0 { m * (1.0 + pad) } else { 1.0 };
    -m..m
}

fn span(v: &[f64]) -> std::ops::Range<f64> {
    let lo = v
        .iter()
        .copied()
        .filter(|x| x.is_finite())
        .fold(f64::INFINITY, f64::min);
    let hi = v
        .iter()
        .copied()
        .filter(|x| x.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    if lo.is_finite() && hi > lo {
        lo..hi
    } else if lo.is_finite() {
        lo - 0.5..lo + 0.5
    } else {
        0.0..1.0
    }
}

/// A number in a legend or caption: 3 significant digits, scientific when far from 1.
fn num(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if !(0.01..1000.0).contains(&x.abs()) {
        format!("{x:.2e}")
    } else {
        let digits = (2 - x.abs().log10().floor() as i32).max(0) as usize;
        format!("{x:.digits$}")
    }
}

/// Tick labels with just enough decimals for the tick spacing of `range`.
/// Tick labels: rounded to a thousandth of the axis span, trailing zeros dropped.
fn tick_formatter(range: &std::ops::Range<f64>) -> impl Fn(&f64) -> String {
    let span = (range.end - range.start).abs();
    let digits = if span > 0.0 {
        (3 - span.log10().floor() as i32).clamp(0, 10) as usize
    } else {
        3
    };
    move |v: &f64| {
        let s = format!("{v:.digits$}");
        let s = if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        };
        if s == "-0" {
            "0".into()
        } else {
            s
        }
    }
}

/// The indices [i0, i1) of the `len`-second window with the largest ground-acceleration energy
/// (the whole record when shorter).
fn strongest_window(t: &[f64], ag: &[f64], len: f64) -> (usize, usize) {
    let n = t.len().min(ag.len());
    if n < 2 || t[n - 1] - t[0] <= len {
        return (0, n);
    }
    let mut cum = vec![0.0; n + 1];
    for k in 0..n {
        cum[k + 1] = cum[k] + ag[k] * ag[k];
    }
    let (mut best, mut best_e) = ((0, n), -1.0);
    let mut j = 0;
    for i in 0..n {
        while j < n && t[j] - t[i] <= len {
            j += 1;
        }
        if j == n && t[n - 1] - t[i] < len * 0.999 {
            break;
        }
        let e = cum[j] - cum[i];
        if e > best_e {
            best_e = e;
            best = (i, j);
        }
    }
    best
}

/// Every `stride`-th point so that at most `max` remain.
fn thin<T: Copy>(v: &[T], max: usize) -> impl Iterator<Item = T> + '_ {
    let stride = v.len().div_ceil(max.max(1)).max(1);
    v.iter().step_by(stride).copied()
}

fn chart<'a, 'b>(
    area: &'a Area<'b>,
    caption: &str,
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
) -> DrawResult<Chart<'a, 'b>> {
    Ok(ChartBuilder::on(area)
        .caption(caption, font(CAPTION_PX))
        .margin(12)
        .margin_right(28)
        .x_label_area_size(52)
        .y_label_area_size(88)
        .build_cartesian_2d(x, y)?)
}

fn mesh(chart: &mut Chart, x_desc: &str, y_desc: &str) -> DrawResult {
    let xf = tick_formatter(&chart.x_range());
    let yf = tick_formatter(&chart.y_range());
    // At most one x label per 75 px, so that long labels never touch.
    let width = chart.plotting_area().dim_in_pixel().0 as usize;
    chart
        .configure_mesh()
        .x_labels((width / 75).clamp(3, 14))
        .y_labels(10)
        .max_light_lines(1)
        .x_desc(x_desc)
        .y_desc(y_desc)
        .axis_desc_style(font(DESC_PX))
        .label_style(font(LABEL_PX))
        .x_label_formatter(&xf)
        .y_label_formatter(&yf)
        .light_line_style(RGBColor(240, 240, 240))
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()?;
    Ok(())
}

/// The key of a legend entry.
#[derive(Clone, Copy)]
enum Key {
    /// A line of the given width.
    Line(RGBAColor, u32),
    /// A filled dot.
    Dot(RGBAColor),
    /// A filled box.
    Patch(RGBAColor),
}

const KEY_W: i32 = 30;
const ROW_H: i32 = 26;

/// Draw `items` as a legend under the charts of `body` (rows wrap to the width) and return the
/// area left above it.
fn with_legend<'a>(body: &Area<'a>, items: &[(String, Key)]) -> DrawResult<Area<'a>> {
    let (w, h) = body.dim_in_pixel();
    let gap = 34;
    let widths: Vec<i32> = items
        .iter()
        .map(|(label, _)| {
            Ok(KEY_W + 8 + body.estimate_text_size(label, &font(LEGEND_PX))?.0 as i32)
        })
        .collect::<DrawResult<_>>()?;
    // Greedy rows.
    let mut rows: Vec<Vec<usize>> = vec![vec![]];
    let mut used = 0;
    for (k, &iw) in widths.iter().enumerate() {
        let row = rows.last_mut().unwrap();
        if !row.is_empty() && used + gap + iw > w as i32 - 40 {
            rows.push(vec![k]);
            used = iw;
        } else {
            used += if row.is_empty() { iw } else { gap + iw };
            row.push(k);
        }
    }
    let strip_h = ROW_H * rows.len() as i32 + 14;
    let (top, strip) = body.split_vertically(h as i32 - strip_h);
    for (r, row) in rows.iter().enumerate() {
        let total: i32 = row.iter().map(|&k| widths[k]).sum::<i32>() + gap * (row.len() as i32 - 1);
        let mut x = (w as i32 - total) / 2;
        let y = 6 + r as i32 * ROW_H + ROW_H / 2;
        for &k in row {
            let (label, key) = &items[k];
            match *key {
                Key::Line(c, width) => strip.draw(&PathElement::new(
                    vec![(x, y), (x + KEY_W, y)],
                    c.stroke_width(width),
                ))?,
                Key::Dot(c) => strip.draw(&Circle::new((x + KEY_W / 2, y), 5, c.filled()))?,
                Key::Patch(c) => strip.draw(&Rectangle::new(
                    [(x, y - 8), (x + KEY_W, y + 8)],
                    c.filled(),
                ))?,
            }
            strip.draw(&Text::new(
                label.clone(),
                (x + KEY_W + 8, y),
                font(LEGEND_PX).pos(Pos::new(HPos::Left, VPos::Center)),
            ))?;
            x += widths[k] + gap;
        }
    }
    Ok(top)
}

/// Fig. 12: absolute accelerations of floor 1 and floor N, (d) solid vs (b) lighter.
fn fig12(path: &Path, motion_name: &str, n: usize, d: &CaseRef, b: &CaseRef) -> DrawResult {
    let root = Canvas::new(path, SIZE).into_drawing_area();
    let body = frame(
        &root,
        "Fig. 12  Absolute floor accelerations: proposed control (d) vs no damper (b)",
        motion_name,
    )?;
    let dc = case_color(Case::D).to_rgba();
    let bc = lighter(case_color(Case::B), 0.1).mix(0.6);
    let body = with_legend(
        &body,
        &[
            (format!("{} (solid)", d.title()), Key::Line(dc, 3)),
            (format!("{} (lighter, on top)", b.title()), Key::Line(bc, 3)),
        ],
    )?;
    let floors: Vec<usize> = if n > 1 { vec![1, n] } else { vec![1] };
    let panels = body.split_evenly((floors.len(), 1));
    let (td, tb) = (d.col("time")?, b.col("time")?);
    for (panel, &floor) in panels.iter().zip(&floors) {
        let name = format!("plant.a[{floor}]");
        let (ad, ab) = (d.col(&name)?, b.col(&name)?);
        let t = span(&[td.as_slice(), tb.as_slice()].concat());
        let top = if floor == n && n > 1 {
            " (top floor)"
        } else {
            ""
        };
        let rms = |m: &Metrics| {
            m.rms_accel
                .get(floor - 1)
                .map(|v| num(*v))
                .unwrap_or_else(|| "-".into())
        };
        let caption = format!(
            "floor {floor}{top}: RMS (d) {} m/s², (b) {} m/s²",
            rms(d.metrics),
            rms(b.metrics)
        );
        let mut c = chart(panel, &caption, t, sym_range(&[&ad, &ab], 0.1))?;
        mesh(&mut c, "time [s]", &format!("a{floor} (absolute) [m/s²]"))?;
        c.draw_series(LineSeries::new(
            td.iter().copied().zip(ad.iter().copied()),
            dc.stroke_width(1),
        ))?;
        c.draw_series(LineSeries::new(
            tb.iter().copied().zip(ab.iter().copied()),
            bc.stroke_width(1),
        ))?;
    }
    root.present()?;
    Ok(())
}

/// Fig. 13: RMS absolute acceleration of every floor, grouped bars per floor, one per case.
fn fig13(path: &Path, motion_name: &str, n: usize, cases: &[CaseRef]) -> DrawResult {
    let root = Canvas::new(path, SIZE).into_drawing_area();
    let body = frame(
        &root,
        "Fig. 13  RMS absolute acceleration per floor",
        motion_name,
    )?;
    let rows = cases.len().div_ceil(2);
    let legend_h = 24 * rows as i32 + 24;
    let (top, bottom) = body.split_vertically(body.dim_in_pixel().1 as i32 - legend_h);
    let ymax = cases
        .iter()
        .flat_map(|c| c.metrics.rms_accel.iter().take(n))
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    let ymax = if ymax > 0.0 { ymax * 1.08 } else { 1.0 };
    let mut c = chart(
        &top,
        "(a)-(d): the paper's Fig. 13 cases (strong colours); the other cases lighter",
        0.5..n as f64 + 0.5,
        0.0..ymax,
    )?;
    let yf = tick_formatter(&(0.0..ymax));
    let xf = move |v: &f64| {
        let r = v.round();
        if (v - r).abs() < 1e-6 && r >= 1.0 && r <= n as f64 {
            format!("{r:.0}")
        } else {
            String::new()
        }
    };
    c.configure_mesh()
        .disable_x_mesh()
        .x_labels(n + 1)
        .y_labels(10)
        .max_light_lines(1)
        .x_desc("floor")
        .y_desc("RMS absolute acceleration [m/s²]")
        .axis_desc_style(font(DESC_PX))
        .label_style(font(LABEL_PX))
        .x_label_formatter(&xf)
        .y_label_formatter(&yf)
        .light_line_style(RGBColor(240, 240, 240))
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()?;
    let group = 0.84;
    let w = group / cases.len() as f64;
    let bar_colors = |case: Case| {
        if emphasized(case) {
            (case_color(case).to_rgba(), BLACK.mix(0.8))
        } else {
            (
                lighter(case_color(case), 0.55).to_rgba(),
                lighter(case_color(case), 0.3).to_rgba(),
            )
        }
    };
    for (k, cr) in cases.iter().enumerate() {
        let (fill, border) = bar_colors(cr.case);
        let bars = cr
            .metrics
            .rms_accel
            .iter()
            .take(n)
            .enumerate()
            .flat_map(move |(i, &v)| {
                let x0 = (i + 1) as f64 - group / 2.0 + k as f64 * w;
                let r = [(x0, 0.0), (x0 + w * 0.92, v)];
                [
                    Rectangle::new(r, fill.filled()),
                    Rectangle::new(r, border.stroke_width(1)),
                ]
            });
        c.draw_series(bars)?;
    }
    // The legend, two columns under the chart, in the bars' order.
    let (lw, _) = bottom.dim_in_pixel();
    for (k, cr) in cases.iter().enumerate() {
        let (col, row) = (k / rows, k % rows);
        let x = 110 + col as i32 * (lw as i32 - 110) / 2;
        let y = 12 + row as i32 * 24;
        let (fill, border) = bar_colors(cr.case);
        bottom.draw(&Rectangle::new([(x, y), (x + 28, y + 16)], fill.filled()))?;
        bottom.draw(&Rectangle::new(
            [(x, y), (x + 28, y + 16)],
            border.stroke_width(1),
        ))?;
        let style = if emphasized(cr.case) {
            bold(LEGEND_PX)
        } else {
            font(LEGEND_PX)
        };
        bottom.draw(&Text::new(
            cr.title(),
            (x + 38, y + 8),
            style.pos(Pos::new(HPos::Left, VPos::Center)),
        ))?;
    }
    root.present()?;
    Ok(())
}

/// Fig. 9: desired force f_d and applied force against time, one panel per case.
fn fig9(path: &Path, motion_name: &str, cases: &[CaseRef]) -> DrawResult {
    let root = Canvas::new(path, SIZE).into_drawing_area();
    let t0 = cases[0].col("time")?;
    let (i0, i1) = strongest_window(&t0, &cases[0].col("ag")?, WINDOW);
    let title = format!(
        "Fig. 9  Tracking of the desired force f_d, t = {:.1}-{:.1} s",
        t0[i0],
        t0[i1 - 1]
    );
    let body = frame(&root, &title, motion_name)?;
    let fc = RGBColor(25, 75, 200).to_rgba();
    let dc = RGBColor(215, 35, 35).to_rgba();
    let body = with_legend(
        &body,
        &[
            (
                "applied force f = plant.f + plant.f_act (damper + ideal actuator)".into(),
                Key::Line(fc, 3),
            ),
            ("desired force f_d (controller)".into(), Key::Line(dc, 3)),
        ],
    )?;
    let panels = body.split_evenly((cases.len(), 1));
    for (panel, cr) in panels.iter().zip(cases) {
        let t = cr.col("time")?;
        let (i0, i1) = (i0.min(t.len()), i1.min(t.len()));
        let fd = &cr.col("ctrl.f_d")?[i0..i1];
        let f = &cr.applied_force()?[i0..i1];
        let t = &t[i0..i1];
        let caption = format!(
            "{}: RMS(f - f_d)/RMS(f_d) = {}",
            cr.title(),
            num(cr.metrics.tracking_error)
        );
        let mut c = chart(panel, &caption, span(t), sym_range(&[fd, f], 0.1))?;
        mesh(&mut c, "time [s]", "force [N]")?;
        c.draw_series(LineSeries::new(
            t.iter().copied().zip(f.iter().copied()),
            fc.stroke_width(2),
        ))?;
        c.draw_series(LineSeries::new(
            t.iter().copied().zip(fd.iter().copied()),
            dc.stroke_width(2),
        ))?;
    }
    root.present()?;
    Ok(())
}

/// Fig. 8: desired force against isolation-layer velocity, dissipative quadrants shaded.
fn fig8(path: &Path, motion_name: &str, cases: &[CaseRef]) -> DrawResult {
    let root = Canvas::new(path, SIZE).into_drawing_area();
    let body = frame(
        &root,
        "Fig. 8  Desired force f_d against isolation-layer velocity",
        motion_name,
    )?;
    let shade = RGBColor(60, 170, 80).mix(0.13);
    let mut items: Vec<(String, Key)> = cases
        .iter()
        .map(|cr| {
            let share = 100.0 * cr.metrics.dissipative_share;
            (
                format!(
                    "({}) f_d samples: {share:.0} % of their energy dissipative",
                    cr.case.letter()
                ),
                Key::Dot(case_color(cr.case).to_rgba()),
            )
        })
        .collect();
    items.push((
        "shaded: dissipative quadrants I and III (f_d xd[1] > 0)".into(),
        Key::Patch(RGBColor(60, 170, 80).mix(0.35)),
    ));
    let body = with_legend(&body, &items)?;
    let panels = body.split_evenly((1, cases.len()));
    for (panel, cr) in panels.iter().zip(cases) {
        let v = cr.col("plant.xd[1]")?;
        let fd = cr.col("ctrl.f_d")?;
        let (xr, yr) = (sym_range(&[&v], 0.1), sym_range(&[&fd], 0.1));
        let mut c = chart(panel, &cr.title(), xr.clone(), yr.clone())?;
        mesh(&mut c, "velocity xd[1] [m/s]", "desired force f_d [N]")?;
        c.draw_series([
            Rectangle::new([(0.0, 0.0), (xr.end, yr.end)], shade.filled()),
            Rectangle::new([(xr.start, yr.start), (0.0, 0.0)], shade.filled()),
        ])?;
        let axis = BLACK.stroke_width(1);
        c.draw_series([
            PathElement::new(vec![(xr.start, 0.0), (xr.end, 0.0)], axis),
            PathElement::new(vec![(0.0, yr.start), (0.0, yr.end)], axis),
        ])?;
        let q = |s: &str, x: f64, y: f64, h: HPos, vp: VPos| {
            Text::new(
                s.to_string(),
                (x, y),
                bold(22)
                    .color(&RGBColor(100, 100, 100))
                    .pos(Pos::new(h, vp)),
            )
        };
        let (qx, qy) = (xr.end * 0.96, yr.end * 0.96);
        c.draw_series([
            q("I", qx, qy, HPos::Right, VPos::Top),
            q("II", -qx, qy, HPos::Left, VPos::Top),
            q("III", -qx, -qy, HPos::Left, VPos::Bottom),
            q("IV", qx, -qy, HPos::Right, VPos::Bottom),
        ])?;
        let color = case_color(cr.case).mix(0.35);
        let pts: Vec<(f64, f64)> = v.iter().copied().zip(fd.iter().copied()).collect();
        c.draw_series(thin(&pts, 20_000).map(|p| Circle::new(p, 1, color.filled())))?;
    }
    root.present()?;
    Ok(())
}

/// Fig. 5: damper hysteresis, force against displacement and against velocity.
fn fig5(path: &Path, motion_name: &str, cases: &[CaseRef]) -> DrawResult {
    let root = Canvas::new(path, SIZE).into_drawing_area();
    let t0 = cases[0].col("time")?;
    let (i0, i1) = strongest_window(&t0, &cases[0].col("ag")?, WINDOW);
    let title = format!(
        "Fig. 5  MR damper hysteresis, t = {:.1}-{:.1} s",
        t0[i0],
        t0[i1 - 1]
    );
    let body = frame(&root, &title, motion_name)?;
    // (d) last, and thinner when (c) is there, so that it stays visible over an identical (c).
    let thin_d = if cases.iter().any(|c| c.case == Case::C) {
        1
    } else {
        2
    };
    let style = |case: Case| {
        let c = case_color(case).to_rgba();
        if case == Case::D {
            (c, thin_d)
        } else {
            (c.mix(0.6), 3)
        }
    };
    let items: Vec<(String, Key)> = cases
        .iter()
        .map(|cr| (cr.title(), Key::Line(style(cr.case).0, 3)))
        .collect();
    let body = with_legend(&body, &items)?;
    let panels = body.split_evenly((1, 2));
    let mut data = Vec::new();
    for cr in cases {
        let m = cr.rec.rows.len();
        let (a, b) = (i0.min(m), i1.min(m));
        let x: Vec<f64> = cr.col("plant.x[1]")?[a..b]
            .iter()
            .map(|x| x * 1e3)
            .collect();
        data.push((
            cr,
            x,
            cr.col("plant.xd[1]")?[a..b].to_vec(),
            cr.col("plant.f")?[a..b].to_vec(),
        ));
    }
    let xs: Vec<&[f64]> = data.iter().map(|d| d.1.as_slice()).collect();
    let vs: Vec<&[f64]> = data.iter().map(|d| d.2.as_slice()).collect();
    let fs: Vec<&[f64]> = data.iter().map(|d| d.3.as_slice()).collect();
    let fr = sym_range(&fs, 0.1);
    for (k, panel) in panels.iter().enumerate() {
        let (caption, xdesc, xr) = if k == 0 {
            (
                "force against isolation displacement",
                "displacement x[1] [mm]",
                sym_range(&xs, 0.1),
            )
        } else {
            (
                "force against isolation velocity",
                "velocity xd[1] [m/s]",
                sym_range(&vs, 0.1),
            )
        };
        let mut c = chart(panel, caption, xr, fr.clone())?;
        mesh(&mut c, xdesc, "damper force f [N]")?;
        for (cr, x, v, f) in &data {
            let horiz = if k == 0 { x } else { v };
            let (color, width) = style(cr.case);
            c.draw_series(LineSeries::new(
                horiz.iter().copied().zip(f.iter().copied()),
                color.stroke_width(width),
            ))?;
        }
    }
    root.present()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn window_is_where_the_energy_is() {
        let t: Vec<f64> = (0..1000).map(|k| k as f64 * 0.01).collect();
        let ag: Vec<f64> = t
            .iter()
            .map(|&t| if (6.0..7.0).contains(&t) { 1.0 } else { 0.1 })
            .collect();
        let (i0, i1) = strongest_window(&t, &ag, 2.0);
        assert!(t[i0] <= 6.0 && t[i1 - 1] >= 6.99, "{} {}", t[i0], t[i1 - 1]);
        assert!((t[i1 - 1] - t[i0] - 2.0).abs() < 0.02);
        assert_eq!(strongest_window(&t[..100], &ag[..100], 2.0), (0, 100));
    }

    #[test]
    fn numbers() {
        assert_eq!(num(194.13), "194");
        assert_eq!(num(0.3976), "0.398");
        assert_eq!(num(1.8335), "1.83");
        assert_eq!(num(0.0023636), "2.36e-3");
    }
}
