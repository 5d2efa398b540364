//! The PNG's drawing backend: plotters' `BitMapBackend` with its text and its wide strokes
//! drawn properly. Everything else is the bitmap backend's own.
//!
//! - Text. plotters 0.3.7's ab_glyph renderer (`style/font/ab_glyph.rs`) places each glyph's
//!   bitmap at the pen position without the glyph's left side bearing and truncates the
//!   vertical offset `size/2 + bounds.min.y` toward zero, which rounds the glyphs above the
//!   baseline one way and those on it the other. A period (bearing ≈ 0.1 em, bitmap on the
//!   baseline) lands a pixel high and against the previous digit: "0.5" reads "0·5". The SVG
//!   is right because its text is drawn by the viewer. Here each glyph is positioned by the
//!   font's own metrics (pen position, bearings, kerning), at the SVG backend's size (an em
//!   of size/1.24 px) and on its baseline (0.76 em below a top anchor, half an x-height below
//!   a centre anchor, half an x-height above a bottom one), so a period sits on the baseline
//!   between its digits, combining marks (m̂) sit over their letter, and the PNG's text is
//!   where the SVG's is.
//! - Wide strokes. plotters-backend polygonises a path wider than 1 px by intersecting the
//!   offset lines of consecutive segments; it caps the outer side of a sharp turn but not the
//!   inner one, where the intersection of two nearly antiparallel offset lines lies up to
//!   d/sin(½ angle) away: a sample that jumps down and comes back draws a spike hundreds of
//!   pixels long, out of its panel. SVG viewers limit the miter themselves. Here a path is cut
//!   at every turn sharper than 90° (the inner intersection then lies within √2·d of the
//!   vertex) and the pieces are drawn one by one.

use ab_glyph::{point, Font as _, FontRef, PxScale, ScaleFont as _};
use plotters::prelude::{BitMapBackend, DrawingBackend};
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind,
};

/// The embedded font as ab_glyph reads it.
pub(super) fn font() -> FontRef<'static> {
    // The embedded font is a valid TrueType file (checked by the tests).
    FontRef::try_from_slice(super::FONT).expect("the embedded DejaVu Sans parses")
}

/// The em of a plotters font size, in px: the SVG backend writes `font-size: size/1.24`.
fn em(size: f64) -> f32 {
    (size / 1.24) as f32
}

/// ab_glyph's scale (ascent − descent in px) for a plotters font size.
fn scale(font: &FontRef<'static>, size: f64) -> PxScale {
    let units = font.units_per_em().unwrap_or(2048.0);
    PxScale::from(em(size) * font.height_unscaled() / units)
}

/// Half the font's x-height at `size`, in px (the SVG backend's 0.5ex).
fn half_ex(font: &FontRef<'static>, size: f64) -> f32 {
    let units = font.units_per_em().unwrap_or(2048.0);
    let x_height = font
        .outline(font.glyph_id('x'))
        .map_or(0.5 * units, |o| o.bounds.max.y);
    0.5 * x_height / units * em(size)
}

/// Width of `text` at plotters font size `size` (advances and kerning), as drawn here.
pub(super) fn text_width(font: &FontRef<'static>, size: f64, text: &str) -> f64 {
    let font = font.as_scaled(scale(font, size));
    let mut width = 0.0;
    let mut prev = None;
    for c in text.chars() {
        let id = font.glyph_id(c);
        if let Some(p) = prev {
            width += font.kern(p, id);
        }
        width += font.h_advance(id);
        prev = Some(id);
    }
    f64::from(width)
}

/// A bitmap backend drawing text by the font's metrics and wide paths without miter spikes.
pub(super) struct Raster<'a> {
    inner: BitMapBackend<'a>,
    font: FontRef<'static>,
}

impl<'a> Raster<'a> {
    /// A backend drawing into `buffer` (RGB, `size.0 × size.1`).
    pub(super) fn with_buffer(buffer: &'a mut [u8], size: (u32, u32)) -> Self {
        Raster {
            inner: BitMapBackend::with_buffer(buffer, size),
            font: font(),
        }
    }
}

/// The pieces of a path (consecutive duplicates removed) between its turns sharper than 90°,
/// each piece ending where the next begins.
pub(super) fn split_at_sharp_turns(points: &[BackendCoord]) -> Vec<&[BackendCoord]> {
    let mut pieces = Vec::new();
    let mut start = 0;
    for k in 1..points.len().saturating_sub(1) {
        let (a, b, c) = (points[k - 1], points[k], points[k + 1]);
        let (u, v) = ((b.0 - a.0, b.1 - a.1), (c.0 - b.0, c.1 - b.1));
        let dot = i64::from(u.0) * i64::from(v.0) + i64::from(u.1) * i64::from(v.1);
        if dot < 0 {
            pieces.push(&points[start..=k]);
            start = k;
        }
    }
    pieces.push(&points[start..]);
    pieces
}

impl DrawingBackend for Raster<'_> {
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

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_line(from, to, style)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        if style.stroke_width() <= 1 {
            return self.inner.draw_path(path, style);
        }
        let mut points: Vec<BackendCoord> = path.into_iter().collect();
        points.dedup();
        for piece in split_at_sharp_turns(&points) {
            self.inner.draw_path(piece.iter().copied(), style)?;
        }
        Ok(())
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_circle(center, radius, style, fill)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.fill_polygon(vert, style)
    }

    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        size: (u32, u32),
        src: &[u8],
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.blit_bitmap(pos, size, src)
    }

    /// Width by the advances and kerning, height one em (as plotters estimates for the SVG).
    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), DrawingErrorKind<Self::ErrorType>> {
        let width = text_width(&self.font, style.size(), text);
        Ok((width.ceil() as u32, em(style.size()).ceil() as u32))
    }

    /// Glyph by glyph at the pen position (bearings, kerning) on the SVG backend's baseline
    /// for the anchor, then rotated about the anchor point as plotters does. The family is
    /// ignored: there is one embedded font.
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
        let size = style.size();
        let font = self.font.as_scaled(scale(&self.font, size));
        let width = text_width(&self.font, size, text) as f32;
        let anchor = style.anchor();
        let mut pen = match anchor.h_pos {
            HPos::Left => 0.0,
            HPos::Center => -width / 2.0,
            HPos::Right => -width,
        };
        let baseline = match anchor.v_pos {
            VPos::Top => 0.76 * em(size),
            VPos::Center => half_ex(&self.font, size),
            VPos::Bottom => -half_ex(&self.font, size),
        };
        let transform = style.transform();
        let mut ink = Vec::new();
        let mut prev = None;
        for c in text.chars() {
            let id = font.glyph_id(c);
            if let Some(p) = prev {
                pen += font.kern(p, id);
            }
            let glyph = id.with_scale_and_position(font.scale(), point(pen, baseline));
            if let Some(outline) = font.outline_glyph(glyph) {
                let bounds = outline.px_bounds();
                let (x0, y0) = (bounds.min.x as i32, bounds.min.y as i32);
                outline.draw(|x, y, coverage| {
                    if coverage > 0.0 {
                        ink.push((x0 + x as i32, y0 + y as i32, coverage.min(1.0)));
                    }
                });
            }
            pen += font.h_advance(id);
            prev = Some(id);
        }
        for (x, y, coverage) in ink {
            let (dx, dy) = transform.transform(x, y);
            let shade = BackendColor {
                alpha: color.alpha * f64::from(coverage),
                rgb: color.rgb,
            };
            self.inner.draw_pixel((pos.0 + dx, pos.1 + dy), shade)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use plotters::prelude::*;

    const W: u32 = 120;
    const H: u32 = 200;

    /// Pixels of an RGB buffer darker than `level`.
    fn darker(buffer: &[u8], level: u8) -> Vec<(i32, i32)> {
        (0..H as i32)
            .flat_map(|y| (0..W as i32).map(move |x| (x, y)))
            .filter(|&(x, y)| buffer[3 * (y as usize * W as usize + x as usize)] < level)
            .collect()
    }

    /// Pixels at least half covered.
    fn dark(buffer: &[u8]) -> Vec<(i32, i32)> {
        darker(buffer, 128)
    }

    fn distance_to_segment(p: (i32, i32), a: (i32, i32), b: (i32, i32)) -> f64 {
        let (px, py) = (f64::from(p.0), f64::from(p.1));
        let (ax, ay, bx, by) = (
            f64::from(a.0),
            f64::from(a.1),
            f64::from(b.0),
            f64::from(b.1),
        );
        let (dx, dy) = (bx - ax, by - ay);
        let len2 = dx * dx + dy * dy;
        let s = if len2 == 0.0 {
            0.0
        } else {
            (((px - ax) * dx + (py - ay) * dy) / len2).clamp(0.0, 1.0)
        };
        (px - ax - s * dx).hypot(py - ay - s * dy)
    }

    #[test]
    fn a_sample_that_jumps_and_returns_draws_no_spike() {
        // The shape of the capture's e1 at 3 s at the figure's scale: one sample down 160 px
        // within a pixel column, then back up slowly.
        let path = [
            (40, 20),
            (41, 180),
            (41, 170),
            (42, 160),
            (43, 150),
            (45, 140),
        ];
        let mut buffer = vec![255u8; (W * H * 3) as usize];
        {
            let area = Raster::with_buffer(&mut buffer, (W, H)).into_drawing_area();
            let style = ShapeStyle::from(&BLACK).stroke_width(2);
            area.draw(&PathElement::new(path.to_vec(), style))
                .expect("draw");
            area.present().expect("present");
        }
        let ink = dark(&buffer);
        assert!(ink.len() > 150, "the path is drawn: {} pixels", ink.len());
        for p in ink {
            let d = path
                .windows(2)
                .map(|s| distance_to_segment(p, s[0], s[1]))
                .fold(f64::INFINITY, f64::min);
            assert!(d <= 2.5, "pixel {p:?} is {d:.1} px off the path");
        }
    }

    #[test]
    fn paths_are_cut_only_at_turns_sharper_than_a_right_angle() {
        let path = [(0, 0), (10, 0), (10, 10), (0, 9), (5, 5), (9, 4)];
        let pieces = split_at_sharp_turns(&path);
        // (10,0) turns by 90° (kept); (10,10) turns back by more than 90° (cut); so does
        // (0,9); (5,5) turns by less than 90° (kept).
        assert_eq!(
            pieces,
            vec![&path[0..3], &path[2..4], &path[3..6]],
            "{pieces:?}"
        );
        assert_eq!(split_at_sharp_turns(&path[..2]), vec![&path[..2]]);
    }

    /// Pixels a glyph covers by a third or more, of text drawn at `size` px, anchored
    /// left-top at (4, 4).
    fn render(text: &str, size: f64) -> Vec<(i32, i32)> {
        let mut buffer = vec![255u8; (W * H * 3) as usize];
        {
            let area = Raster::with_buffer(&mut buffer, (W, H)).into_drawing_area();
            area.draw_text(
                text,
                &("sans-serif", size).into_font().color(&BLACK),
                (4, 4),
            )
            .expect("text");
            area.present().expect("present");
        }
        darker(&buffer, 170)
    }

    /// Runs of inked columns: (first, last, lowest inked row).
    fn glyph_runs(ink: &[(i32, i32)]) -> Vec<(i32, i32, i32)> {
        let mut runs: Vec<(i32, i32, i32)> = Vec::new();
        for x in 0..W as i32 {
            let column: Vec<i32> = ink.iter().filter(|p| p.0 == x).map(|p| p.1).collect();
            let Some(&bottom) = column.iter().max() else {
                continue;
            };
            match runs.last_mut() {
                Some(run) if run.1 == x - 1 => {
                    run.1 = x;
                    run.2 = run.2.max(bottom);
                }
                _ => runs.push((x, x, bottom)),
            }
        }
        runs
    }

    #[test]
    fn a_decimal_point_sits_on_the_baseline_between_its_digits() {
        for text in ["0.5", "6.5", "10.0", "-2.5"] {
            for size in [13.0, 14.0, 17.0, 22.0] {
                let ink = render(text, size);
                let runs = glyph_runs(&ink);
                // Every glyph apart from its neighbours: the point touches neither digit.
                assert_eq!(
                    runs.len(),
                    text.chars().count(),
                    "{text} at {size} px: {runs:?}"
                );
                let point = text.find('.').expect("a point");
                let (before, dot) = (runs[point - 1], runs[point]);
                assert!(
                    (dot.2 - before.2).abs() <= 1,
                    "{text} at {size} px: the point's bottom row {} is not on the digits' \
                     baseline {}",
                    dot.2,
                    before.2
                );
                // A point, not a middle dot: its top is in the lower third of the digit.
                let top = |run: (i32, i32, i32)| {
                    ink.iter()
                        .filter(|p| p.0 >= run.0 && p.0 <= run.1)
                        .map(|p| p.1)
                        .min()
                        .expect("ink")
                };
                let digit_height = before.2 - top(before);
                assert!(
                    3 * (top(dot) - top(before)) >= 2 * digit_height,
                    "{text} at {size} px: the point starts {} px below the digit's top of \
                     {digit_height} px",
                    top(dot) - top(before)
                );
            }
        }
    }

    #[test]
    fn measured_width_is_the_drawn_width() {
        let font = font();
        let ink = render("10.0", 13.0);
        let right = ink.iter().map(|p| p.0).max().expect("ink");
        let width = text_width(&font, 13.0, "10.0");
        assert!(
            f64::from(right - 4) <= width + 1.0 && f64::from(right - 4) >= width - 3.0,
            "inked to {} px of a {width:.1} px advance",
            right - 4
        );
    }
}
