//! The bitmap backend of every figure, drawing text with the embedded DejaVu Sans.

use ab_glyph::{point, Font, FontRef, PxScale, ScaleFont};
use plotters::prelude::*;
use plotters_backend::text_anchor::{HPos as BHPos, VPos as BVPos};
use plotters_backend::{BackendColor, BackendCoord, BackendTextStyle, DrawingErrorKind};
use std::path::Path;
use std::sync::OnceLock;

/// The embedded fonts: regular and bold DejaVu Sans.
pub(super) struct Fonts {
    regular: FontRef<'static>,
    bold: FontRef<'static>,
}

pub(super) fn fonts() -> Result<&'static Fonts, String> {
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
