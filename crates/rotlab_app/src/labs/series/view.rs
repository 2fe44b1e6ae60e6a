//! The series lab's central view: the body at the scrubber with trails of its axes' tips over
//! the last seconds, and three charts over the whole recording (the Euler angles in the chosen
//! convention, the quaternion components, |ω|) with the moments near gimbal lock shaded, the
//! gaps marked and a cursor at the scrubber.

use egui::{Color32, Pos2, Rect, Stroke, Vec2};
use rotlab_core::{Axis, DVec3, Rotation};

use super::{Derived, LOCK_WITHIN_DEGREES, SeriesLab};
use crate::labs::common;
use crate::palette;
use crate::scene::{OrbitCamera, SceneDesc};
use crate::state::AppState;

/// Seconds of trail behind the body.
const TRAIL_S: f64 = 3.0;
/// Points per trail.
const TRAIL_POINTS: u32 = 120;
/// The body axes' drawn lengths (x′, y′, z′), where the trails are traced: the scene's own.
const TIPS: [f64; 3] = [1.75, 1.55, 1.3];
/// Columns (min/max pairs) a chart curve is reduced to.
const BINS: usize = 400;
/// A chart whose values span less than this fraction of their size is drawn flat, in a range of
/// ±1 about them: a steady |ω| computed from rounded times varies by about 10⁻¹⁰ of itself, which
/// a range fitted to the values would blow up into a band filling the chart.
const FLAT: f64 = 1e-7;

impl SeriesLab {
    pub fn scene(&mut self, ui: &mut egui::Ui, camera: &mut OrbitCamera, state: &AppState) {
        self.player.advance(ui);
        let conv = state.convention();
        let full = ui.available_rect_before_wrap();
        let bare = |r: Rotation| SceneDesc {
            show_axis_angle: false,
            show_ghost: false,
            grab_body: false,
            ..SceneDesc::new(r, conv)
        };
        if self.device.on || self.loaded.is_none() {
            let title = if self.device.on {
                "this device's orientation (W3C alpha, beta, gamma)"
            } else {
                "no recording yet: drop a file, paste text or load an example"
            };
            common::view(
                ui,
                "series-body",
                full,
                camera,
                &bare(state.world_from_body()),
                title,
                palette::LAB_TITLE,
            );
            return;
        }
        let Some(now) = self.now() else {
            return;
        };
        let (top, charts) = common::split_rows(full, 0.52);
        let t = self.player.t;
        let overlay = common::view(
            ui,
            "series-body",
            top,
            camera,
            &bare(now),
            &format!(
                "t = {t:.2} s; trails: the last {TRAIL_S} s of the nose (orange) and of y′, z′"
            ),
            palette::LAB_TITLE,
        );
        let Some(loaded) = &self.loaded else {
            return;
        };
        let series = &loaded.import.series;
        let t0 = series.time.first().copied().unwrap_or(0.0);
        let safe = palette::is_safe(ui.ctx());
        let axis_colors = palette::axis_hex(safe).map(color);
        for (k, axis) in Axis::ALL.into_iter().enumerate() {
            let points: Vec<DVec3> = (0..=TRAIL_POINTS)
                .filter_map(|i| {
                    let s = t - TRAIL_S * (1.0 - f64::from(i) / f64::from(TRAIL_POINTS));
                    (s >= 0.0)
                        .then(|| series.rotation_at(t0 + s))
                        .flatten()
                        .map(|r| r.apply(axis.unit() * TIPS[k]))
                })
                .collect();
            // The nose's trail in the nose's orange, thicker; y′ and z′ in their axis colours.
            let (ink, width) = if k == 0 {
                (color(palette::IMAGE_HEX), 3.0)
            } else {
                (axis_colors[k], 1.5)
            };
            overlay.path(&points, ink, width);
        }
        if let Some(d) = &loaded.derived {
            self.charts(ui, charts, d, t0, &conv.name());
        }
    }

    fn charts(&self, ui: &egui::Ui, rect: Rect, d: &Derived, t0: f64, conv: &str) {
        let (a, rest) = common::split_rows(rect, 1.0 / 3.0);
        let (b, c) = common::split_rows(rest, 0.5);
        let range = (0.0, self.player.end);
        let locks: Vec<(f64, f64)> = d.locks.iter().map(|(s, e)| (s - t0, e - t0)).collect();
        let gaps: Vec<(f64, f64)> = d
            .report
            .gaps
            .gaps
            .iter()
            .map(|g| (g.start - t0, g.start - t0 + g.length.max(0.0)))
            .collect();
        let marks = Marks {
            locks: &locks,
            gaps: &gaps,
            cursor: self.player.t,
        };
        let safe = palette::is_safe(ui.ctx());
        let angle = palette::angle_hex(safe).map(color);
        let axis = palette::axis_hex(safe).map(color);
        let names = rotlab_core::EulerConvention::ANGLE_NAMES;
        chart(
            ui,
            a,
            &format!(
                "Euler angles {conv} (°); shaded: within {LOCK_WITHIN_DEGREES}° of gimbal lock"
            ),
            range,
            (
                &d.plots[0],
                &[
                    (names[0], angle[0]),
                    (names[1], angle[1]),
                    (names[2], angle[2]),
                ],
            ),
            &marks,
        );
        chart(
            ui,
            b,
            "quaternion w, x, y, z (as cleaned)",
            range,
            (
                &d.plots[1],
                &[
                    ("w", palette::LAB_CAPTION),
                    ("x", axis[0]),
                    ("y", axis[1]),
                    ("z", axis[2]),
                ],
            ),
            &marks,
        );
        chart(
            ui,
            c,
            "|ω| (°/s) over t (s); red: gaps in time",
            range,
            (&d.plots[2], &[("|ω|", palette::SPACE_OMEGA)]),
            &marks,
        );
    }
}

fn color(hex: u32) -> Color32 {
    let [r, g, b] = [(hex >> 16) as u8, (hex >> 8) as u8, hex as u8];
    Color32::from_rgb(r, g, b)
}

/// One chart's curves, reduced once when the recording or the passes change (a recording may
/// have 10⁶ rows: nothing per row is done per frame): each curve's points (seconds from the
/// start, value), and the y range of them all.
#[derive(Debug, Default)]
pub struct Plot {
    lines: Vec<Vec<(f64, f64)>>,
    range: (f64, f64),
}

/// A [`Plot`] being made, fed the rows in time order ([`Self::push`]) so that no curve is ever
/// held whole: each curve is reduced to [`BINS`] columns as it comes (or kept point by point when
/// there are few rows).
#[derive(Debug)]
pub struct PlotBuilder {
    curves: Vec<Curve>,
}

impl PlotBuilder {
    /// A plot of `curves` curves over `rows` rows spanning `t0..t0 + end` seconds.
    pub fn new(curves: usize, rows: usize, t0: f64, end: f64) -> Self {
        let curve = Curve {
            t0,
            span: end.max(1e-12),
            every_point: rows <= BINS * 4,
            out: Vec::with_capacity(rows.min(BINS * 4)),
            bin: None,
        };
        Self {
            curves: vec![curve; curves],
        }
    }

    /// The next row: its time (seconds) and each curve's value.
    pub fn push(&mut self, t: f64, values: &[f64]) {
        for (curve, &v) in self.curves.iter_mut().zip(values) {
            curve.push(t, v);
        }
    }

    /// The plot, its y range that of every point.
    pub fn finish(self) -> Plot {
        let lines: Vec<Vec<(f64, f64)>> = self.curves.into_iter().map(Curve::finish).collect();
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for &(_, v) in lines.iter().flatten() {
            lo = lo.min(v);
            hi = hi.max(v);
        }
        let range = if !(lo.is_finite() && hi.is_finite()) {
            (-1.0, 1.0)
        } else if hi - lo < FLAT * lo.abs().max(hi.abs()).max(1.0) {
            (lo - 1.0, hi + 1.0)
        } else {
            (lo, hi)
        };
        Plot { lines, range }
    }
}

/// One curve being reduced: in each of [`BINS`] columns, the first, minimum, maximum and last
/// point in time order, so spikes and jumps survive and the line stays continuous.
#[derive(Clone, Debug)]
struct Curve {
    t0: f64,
    span: f64,
    every_point: bool,
    out: Vec<(f64, f64)>,
    /// The open column: its index and its first, minimum, maximum and last point.
    bin: Option<(usize, [(f64, f64); 4])>,
}

impl Curve {
    fn push(&mut self, seconds: f64, v: f64) {
        let p = (seconds - self.t0, v);
        if self.every_point {
            self.out.push(p);
            return;
        }
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "a bin index from a clamped fraction"
        )]
        let b = ((p.0 / self.span).clamp(0.0, 1.0) * (BINS as f64 - 1.0)) as usize;
        match &mut self.bin {
            Some((open, [_, min, max, last])) if *open == b => {
                if v < min.1 {
                    *min = p;
                }
                if v > max.1 {
                    *max = p;
                }
                *last = p;
            }
            _ => {
                self.flush();
                self.bin = Some((b, [p; 4]));
            }
        }
    }

    fn flush(&mut self) {
        if let Some((_, [first, min, max, last])) = self.bin.take() {
            let (a, b) = if min.0 <= max.0 {
                (min, max)
            } else {
                (max, min)
            };
            self.out.extend([first, a, b, last]);
        }
    }

    fn finish(mut self) -> Vec<(f64, f64)> {
        self.flush();
        self.out
    }
}

/// What every chart marks on its time axis.
struct Marks<'a> {
    locks: &'a [(f64, f64)],
    gaps: &'a [(f64, f64)],
    cursor: f64,
}

/// A chart of a [`Plot`] (its curves named and coloured by `legend`) over `x0..x1` seconds.
fn chart(
    ui: &egui::Ui,
    rect: Rect,
    title: &str,
    (x0, x1): (f64, f64),
    (plot, legend): (&Plot, &[(&str, Color32)]),
    marks: &Marks<'_>,
) {
    let painter = ui.painter_at(rect);
    let light = !ui.visuals().dark_mode;
    let ink = |c: Color32| palette::on_theme(c, light);
    painter.rect_filled(rect, 4.0, ink(palette::CHART_FILL));
    let area = Rect::from_min_max(
        rect.min + Vec2::new(48.0, 22.0),
        rect.max - Vec2::new(12.0, 18.0),
    );
    let (lo, hi) = plot.range;
    let pad = (hi - lo) * 0.05;
    let (lo, hi) = (lo - pad, hi + pad);
    let span = (x1 - x0).max(1e-12);
    let to_x = |t: f64| area.min.x + ((t - x0) / span) as f32 * area.width();
    let to_y = |v: f64| area.max.y - ((v - lo) / (hi - lo)) as f32 * area.height();
    let shade = |spans: &[(f64, f64)], fill: Color32| {
        for &(s, e) in spans {
            let (a, b) = (to_x(s), to_x(e).max(to_x(s) + 2.0));
            painter.rect_filled(
                Rect::from_min_max(Pos2::new(a, area.min.y), Pos2::new(b, area.max.y)),
                0.0,
                fill,
            );
        }
    };
    shade(marks.locks, palette::GIMBAL_NEAR.gamma_multiply(0.35));
    shade(
        marks.gaps,
        Color32::from_rgb(220, 60, 60).gamma_multiply(0.5),
    );
    let axis = Stroke::new(1.0, ink(palette::CHART_AXIS));
    painter.line_segment([area.left_bottom(), area.right_bottom()], axis);
    painter.line_segment([area.left_bottom(), area.left_top()], axis);
    if lo < 0.0 && hi > 0.0 {
        painter.line_segment(
            [
                Pos2::new(area.min.x, to_y(0.0)),
                Pos2::new(area.max.x, to_y(0.0)),
            ],
            Stroke::new(0.5, ink(palette::CHART_AXIS)),
        );
    }
    let small = egui::FontId::proportional(11.0);
    let grey = ink(palette::CHART_TEXT);
    painter.text(
        rect.min + Vec2::new(8.0, 3.0),
        egui::Align2::LEFT_TOP,
        title,
        egui::FontId::proportional(12.0),
        ink(palette::LAB_TITLE),
    );
    for v in [lo + pad, hi - pad] {
        painter.text(
            Pos2::new(area.min.x - 4.0, to_y(v)),
            egui::Align2::RIGHT_CENTER,
            format!("{v:.1}"),
            small.clone(),
            grey,
        );
    }
    for k in 0..=4 {
        let x = x0 + span * f64::from(k) / 4.0;
        painter.text(
            Pos2::new(to_x(x), area.max.y + 2.0),
            egui::Align2::CENTER_TOP,
            format!("{x:.1}"),
            small.clone(),
            grey,
        );
    }
    let mut legend_x = rect.max.x - 12.0;
    for (line, (name, color)) in plot.lines.iter().zip(legend).rev() {
        let color = ink(*color);
        painter.add(egui::Shape::line(
            line.iter()
                .map(|&(t, v)| Pos2::new(to_x(t), to_y(v)))
                .collect(),
            Stroke::new(1.5, color),
        ));
        let galley = painter.layout_no_wrap((*name).to_owned(), small.clone(), color);
        legend_x -= galley.size().x;
        painter.galley(Pos2::new(legend_x, rect.min.y + 4.0), galley, color);
        legend_x -= 12.0;
    }
    let c = to_x(marks.cursor);
    painter.line_segment(
        [Pos2::new(c, area.min.y), Pos2::new(c, area.max.y)],
        Stroke::new(1.0, ink(palette::LAB_CAPTION)),
    );
}

#[cfg(test)]
mod tests {
    use super::{BINS, PlotBuilder};

    fn plot(values: &[f64]) -> super::Plot {
        let n = values.len();
        let mut b = PlotBuilder::new(1, n, 10.0, (n - 1) as f64 * 0.01);
        for (i, &v) in values.iter().enumerate() {
            b.push(10.0 + i as f64 * 0.01, &[v]);
        }
        b.finish()
    }

    #[test]
    fn a_few_rows_are_drawn_point_by_point_from_t0() {
        let p = plot(&[1.0, 3.0, 2.0]);
        assert_eq!(p.lines[0].len(), 3);
        assert!((p.lines[0][1].0 - 0.01).abs() < 1e-12);
        assert_eq!(p.range, (1.0, 3.0));
    }

    #[test]
    fn many_rows_keep_their_spikes_and_end_points() {
        let mut values = vec![0.0; 100_000];
        values[54_321] = 7.0;
        values[99_999] = -2.0;
        let p = plot(&values);
        let line = &p.lines[0];
        assert!(line.len() <= BINS * 4, "{}", line.len());
        assert!(line.iter().any(|&(_, v)| v == 7.0), "the spike survives");
        assert_eq!(
            line.last().map(|p| p.1),
            Some(-2.0),
            "the last row ends the line"
        );
        assert!(line.windows(2).all(|w| w[0].0 <= w[1].0), "in time order");
        assert_eq!(p.range, (-2.0, 7.0));
    }

    #[test]
    fn a_steady_value_with_rounding_noise_is_drawn_flat() {
        let values: Vec<f64> = (0..5000)
            .map(|i| 57.295_779_51 * (1.0 + f64::from(i % 3) * 3e-11))
            .collect();
        let p = plot(&values);
        assert!((p.range.1 - p.range.0 - 2.0).abs() < 1e-6, "{:?}", p.range);
        let wavy: Vec<f64> = (0..5000).map(|i| 57.0 + f64::from(i % 3) * 1e-3).collect();
        assert_eq!(
            plot(&wavy).range,
            (57.0, 57.002),
            "a real variation is fitted"
        );
    }
}
