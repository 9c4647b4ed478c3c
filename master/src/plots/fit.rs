use super::style::*;
use super::*;
use crate::fit::FitSummary;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Length of the plotted window [s].
const WINDOW_S: f64 = 0.25;

/// Measured and modelled force over a window at the start of the test part (after the first
/// second of it, when it is long enough): against time, against velocity and against
/// displacement. The measured force is drawn last (on top), the published set first.
fn fit_figure(path: &Path, record_name: &str, s: &FitSummary) -> DrawResult {
    let r = &s.record;
    let n = r.len();
    let t_test = r.t[s.split];
    let t_end = r.t[n - 1];
    let t0 = if t_end - t_test > 1.0 + WINDOW_S {
        t_test + 1.0
    } else {
        t_test
    };
    let i0 = r.t.iter().position(|&t| t >= t0).unwrap_or(s.split);
    let i1 = r.t.iter().position(|&t| t > t0 + WINDOW_S).unwrap_or(n);

    let root = Canvas::new(path, (1400, 1000)).into_drawing_area();
    root.fill(&WHITE)?;
    let (w, _) = root.dim_in_pixel();
    let (head, body) = root.split_vertically(78);
    head.draw(&Text::new(
        "Damper characterization: measured and modelled force on the test part".to_string(),
        (w as i32 / 2, 10),
        bold(TITLE_PX).pos(Pos::new(HPos::Center, VPos::Top)),
    ))?;
    let nrmse = |k: usize| s.models[k].judged.test.nrmse;
    head.draw(&Text::new(
        format!(
            "{record_name}: fitted on t < {t_test:.2} s, tested on t >= {t_test:.2} s; test NRMSE: \
             Bouc-Wen fitted {:.3}, LuGre fitted {:.3}, Bouc-Wen published {:.3}",
            nrmse(0),
            nrmse(1),
            nrmse(2)
        ),
        (w as i32 / 2, 46),
        font(SUBTITLE_PX).pos(Pos::new(HPos::Center, VPos::Top)),
    ))?;
    let measured = RGBColor(0, 0, 0).mix(0.75);
    let colors = [
        RGBColor(31, 119, 180).mix(0.9),
        RGBColor(214, 39, 40).mix(0.85),
        RGBColor(140, 140, 140).mix(0.8),
    ];
    let mut items = vec![("measured force".to_string(), Key::Line(measured, 3))];
    for (m, c) in s.models.iter().zip(colors) {
        items.push((m.label.to_string(), Key::Line(c, 2)));
    }
    let body = with_legend(&body, &items)?;
    let (top, bottom) = body.split_vertically(body.dim_in_pixel().1 as i32 / 2);
    let forces: Vec<&[f64]> = std::iter::once(&r.f[i0..i1])
        .chain(s.models.iter().map(|m| &m.judged.force[i0..i1]))
        .collect();
    let f_range = sym_range(&forces, 0.1);

    let t = &r.t[i0..i1];
    let mut c = chart(
        &top,
        &format!(
            "force against time, t = {:.2}-{:.2} s",
            t[0],
            t[t.len() - 1]
        ),
        span(t),
        f_range.clone(),
    )?;
    mesh(&mut c, "time t [s]", "force [N]")?;
    for (m, col) in s.models.iter().zip(colors).rev() {
        line(&mut c, t, &m.judged.force[i0..i1], col, 2)?;
    }
    line(&mut c, t, &r.f[i0..i1], measured, 3)?;

    let panels = bottom.split_evenly((1, 2));
    let xd = &r.xd[i0..i1];
    let x_mm: Vec<f64> = r.x[i0..i1].iter().map(|x| x * 1e3).collect();
    let span_s = format!("{:.2}-{:.2} s", r.t[i0], r.t[i1 - 1]);
    for (panel, (horiz, xdesc, what)) in panels.iter().zip([
        (xd, "piston velocity [m/s]", "velocity"),
        (&x_mm[..], "piston displacement [mm]", "displacement"),
    ]) {
        let mut c = chart(
            panel,
            &format!("force against {what}, t = {span_s}"),
            sym_range(&[horiz], 0.05),
            f_range.clone(),
        )?;
        mesh(&mut c, xdesc, "force [N]")?;
        for (m, col) in s.models.iter().zip(colors).rev() {
            line(&mut c, horiz, &m.judged.force[i0..i1], col, 2)?;
        }
        line(&mut c, horiz, &r.f[i0..i1], measured, 3)?;
    }
    root.present()?;
    Ok(())
}

/// Write `fit_figure` of `summary` into `path`.
pub fn write_fit_plot(path: &Path, record_name: &str, summary: &FitSummary) -> Result<(), String> {
    fonts()?;
    if let Some(d) = path.parent() {
        std::fs::create_dir_all(d).map_err(|e| format!("cannot create {}: {e}", d.display()))?;
    }
    fit_figure(path, record_name, summary).map_err(|e| format!("{}: {e}", path.display()))
}
