//! Hysteresis of the NEES prototype MR damper, measured against modelled: Spencer's Bouc-Wen
//! model with its published parameters and the modified LuGre model fitted on the first half of
//! the record (`semiactive::damper::fit`), both driven by the measured displacement, velocity
//! and command voltage (the validation of `semiactive/tests/nees_validation.rs`).
//!
//! ```text
//! cargo run --release -p master --example nees_hysteresis -- [DATA_DIR] [OUT_PNG]
//! ```
//!
//! DATA_DIR defaults to `$NEES_MR_DAMPER_DIR` or `<repo>/../shared/data/nees-mr-damper`;
//! OUT_PNG to `out/validation/nees_hysteresis.png`. The plotted window lies in the second half
//! of the record (the half the LuGre fit did not see).

use master::plots::Canvas;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use semiactive::damper::fit::{fit_lugre, force_error, simulate, DamperRecord};
use semiactive::damper::{BoucWenParams, Damper};
use std::path::PathBuf;

/// The plotted window [s].
const WINDOW: (f64, f64) = (16.0, 16.5);

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let repo = project_data::repo_root();
    let dir = args
        .first()
        .map(PathBuf::from)
        .or_else(|| project_data::nees_dir(&repo))
        .ok_or(project_data::NEES_HOW)?;
    let out = args
        .get(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| repo.join("out/validation/nees_hysteresis.png"));
    let csv = dir.join("ranran_50_converted.csv");
    let text = std::fs::read_to_string(&csv).map_err(|e| format!("{}: {e}", csv.display()))?;
    let rec = DamperRecord::parse_nees_csv(&text)?;
    let n = rec.len();
    let half = n / 2;

    let f_bw = simulate(
        &Damper::BoucWen(BoucWenParams::SPENCER_1997),
        &rec,
        BoucWenParams::V_MAX,
        1e-7,
        1e-7,
    )?;
    let fit = fit_lugre(&rec.slice(0, half), &rec.v[..half], true)?;
    let f_lg: Vec<f64> = simulate(&Damper::LuGre(fit.params), &rec, f64::INFINITY, 1e-7, 1e-7)?
        .into_iter()
        .map(|f| f + fit.offset)
        .collect();
    let e_bw = force_error(&f_bw, &rec.f, half, n);
    let e_lg = force_error(&f_lg, &rec.f, half, n);
    eprintln!(
        "second half: Spencer NRMSE {:.3}, LuGre (fit on first half, offset {:.1} N) NRMSE {:.3}",
        e_bw.nrmse, fit.offset, e_lg.nrmse
    );

    let (i0, i1) = (
        rec.t
            .iter()
            .position(|&t| t >= WINDOW.0)
            .ok_or("record too short")?,
        rec.t.iter().position(|&t| t >= WINDOW.1).unwrap_or(n),
    );
    if let Some(d) = out.parent() {
        std::fs::create_dir_all(d)?;
    }
    let root = Canvas::new(&out, (1500, 1000)).into_drawing_area();
    root.fill(&WHITE)?;
    let (head, body) = root.split_vertically(90);
    let w = head.dim_in_pixel().0 as i32;
    head.draw(&Text::new(
        "NEES prototype MR damper (Spencer et al. 1997), random test: measured vs modelled force",
        (w / 2, 12),
        ("sans-serif", 26, FontStyle::Bold)
            .into_font()
            .color(&BLACK)
            .pos(Pos::new(HPos::Center, VPos::Top)),
    ))?;
    head.draw(&Text::new(
        format!(
            "t = {:.1}-{:.1} s (second half, not used by the LuGre fit); NRMSE over the second half: \
             Spencer {:.3}, LuGre {:.3}",
            WINDOW.0, WINDOW.1, e_bw.nrmse, e_lg.nrmse
        ),
        (w / 2, 52),
        ("sans-serif", 18)
            .into_font()
            .color(&BLACK)
            .pos(Pos::new(HPos::Center, VPos::Top)),
    ))?;
    let (top, bottom) = body.split_vertically(560);
    let panels = top.split_evenly((1, 2));

    let measured = RGBColor(0, 0, 0).mix(0.75);
    let spencer = RGBColor(31, 119, 180).mix(0.85);
    let lugre = RGBColor(214, 39, 40).mix(0.85);
    let series: [(&str, &[f64], RGBAColor, u32); 3] = [
        ("measured F", &rec.f, measured, 3),
        ("Spencer Bouc-Wen, published parameters", &f_bw, spencer, 2),
        (
            "modified LuGre, fitted on the first half (with offset)",
            &f_lg,
            lugre,
            2,
        ),
    ];
    let fmax = series
        .iter()
        .flat_map(|s| s.1[i0..i1].iter())
        .fold(0.0f64, |m, f| m.max(f.abs()))
        * 1.1;
    let axis = |c: &mut ChartContext<
        '_,
        Canvas<'_>,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
                xdesc: &str|
     -> Result<(), Box<dyn std::error::Error>> {
        c.configure_mesh()
            .x_desc(xdesc)
            .y_desc("force [N]")
            .y_label_formatter(&|v| format!("{v:.0}"))
            .axis_desc_style(("sans-serif", 19))
            .label_style(("sans-serif", 16))
            .x_labels(8)
            .y_labels(9)
            .light_line_style(RGBColor(240, 240, 240))
            .bold_line_style(RGBColor(215, 215, 215))
            .draw()?;
        Ok(())
    };
    let absmax = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs())) * 1.1;
    let xs: Vec<f64> = rec.x[i0..i1].iter().map(|x| x * 1e3).collect();
    let vs: Vec<f64> = rec.xd[i0..i1].to_vec();
    for (k, panel) in panels.iter().enumerate() {
        let (caption, xdesc, horiz, range) = if k == 0 {
            (
                "force against displacement",
                "piston displacement x [mm]",
                &xs,
                absmax(&xs),
            )
        } else {
            (
                "force against velocity",
                "piston velocity xd [m/s]",
                &vs,
                absmax(&vs),
            )
        };
        let mut c = ChartBuilder::on(panel)
            .caption(caption, ("sans-serif", 20))
            .margin(12)
            .margin_right(28)
            .x_label_area_size(55)
            .y_label_area_size(80)
            .build_cartesian_2d(-range..range, -fmax..fmax)?;
        axis(&mut c, xdesc)?;
        for (_, f, color, width) in &series {
            c.draw_series(LineSeries::new(
                horiz.iter().copied().zip(f[i0..i1].iter().copied()),
                color.stroke_width(*width),
            ))?;
        }
    }
    // Time history of the first 0.25 s of the window, with the legend.
    let j1 = rec
        .t
        .iter()
        .position(|&t| t >= WINDOW.0 + 0.25)
        .unwrap_or(i1);
    let mut c = ChartBuilder::on(&bottom)
        .caption("force against time", ("sans-serif", 20))
        .margin(12)
        .margin_right(28)
        .x_label_area_size(55)
        .y_label_area_size(80)
        .build_cartesian_2d(rec.t[i0]..rec.t[j1], -fmax..1.6 * fmax)?;
    axis(&mut c, "time t [s]")?;
    for (label, f, color, width) in &series {
        let col = *color;
        c.draw_series(LineSeries::new(
            rec.t[i0..j1].iter().copied().zip(f[i0..j1].iter().copied()),
            col.stroke_width(*width),
        ))?
        .label(*label)
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 30, y)], col.stroke_width(3)));
    }
    c.configure_series_labels()
        .position(SeriesLabelPosition::UpperMiddle)
        .label_font(("sans-serif", 16))
        .background_style(WHITE.mix(0.9))
        .border_style(RGBColor(180, 180, 180))
        .draw()?;
    root.present()?;
    println!("{}", out.display());
    Ok(())
}
