//! `lab=2d`: rotations of the plane as an angle θ, the 2×2 matrix `M_θ` and the unit complex
//! number e^{iθ} on the unit circle; composing adds angles (and commutes); and the link to the
//! quaternion e^{kθ/2} that turns the x-y plane of space by θ; and beyond the unit circle (the
//! notes §6): (a + ib)(c + id), r·e^{iθ} with r ≠ 1 scaling as well as turning, and the inverse
//! e^{−iθ}.

use egui::{Color32, Pos2, Rect, Stroke, Vec2};
use rotlab_core::notes::complex::Complex;
use rotlab_core::{Axis, DVec2, DVec3, Rotation, Rotation2};

use super::common::{self, COLORS, Player};
use crate::palette;

/// A text of the plane view: where (and how aligned there), what, in which font and colour.
type PlaneText = (Pos2, egui::Align2, String, egui::FontId, Color32);

/// The plane lab's state.
#[derive(Debug)]
pub struct PlaneLab {
    /// θ in degrees; playing sweeps it over [0, 360].
    pub player: Player,
    /// φ in degrees (the second rotation).
    phi: f64,
    /// The vector rotated.
    v: DVec2,
    /// The norm r of z = r·e^{iθ} (1: a rotation).
    r: f64,
}

impl Default for PlaneLab {
    fn default() -> Self {
        let mut player = Player::new(360.0, 30.0);
        player.t = 30.0;
        player.looping = true;
        Self {
            player,
            phi: 45.0,
            v: DVec2::new(0.8, 0.3),
            r: 1.0,
        }
    }
}

/// A letter-F outline (so the orientation is visible), in plane units.
const SHAPE: [[f64; 2]; 10] = [
    [0.0, 0.0],
    [0.12, 0.0],
    [0.12, 0.25],
    [0.3, 0.25],
    [0.3, 0.37],
    [0.12, 0.37],
    [0.12, 0.5],
    [0.36, 0.5],
    [0.36, 0.62],
    [0.0, 0.62],
];

impl PlaneLab {
    fn theta(&self) -> Rotation2 {
        Rotation2::from_angle(self.player.t.to_radians())
    }

    fn phi(&self) -> Rotation2 {
        Rotation2::from_angle(self.phi.to_radians())
    }

    /// Sets θ (degrees) and v, and r = 1 (a tour step's worked example), paused.
    pub fn set_example(&mut self, theta_degrees: f64, v: DVec2) {
        self.player.t = theta_degrees;
        self.player.playing = false;
        self.v = v;
        self.r = 1.0;
    }

    /// z = r·e^{iθ}.
    fn z(&self) -> Complex {
        Complex::from_polar(self.r, self.player.t.to_radians())
    }

    /// The notes §6 off the unit circle: the product term by term, scaling, the inverse.
    fn beyond_the_circle(&mut self, ui: &mut egui::Ui) {
        common::math::strong(ui, "Beyond the unit circle: z = r·e^(iθ)");
        ui.add(egui::Slider::new(&mut self.r, 0.2..=1.8).text("r"));
        let z = self.z();
        let (a, b) = (z.re, z.im);
        let (c, d) = (self.v.x, self.v.y);
        let p = z * Complex::new(c, d);
        ui.monospace(format!(
            "(a + ib)(c + id) = (ac − bd) + i(ad + bc)\n  = ({a:.4}·{c:.4} − {b:.4}·{d:.4}) + i({a:.4}·{d:.4} + {b:.4}·{c:.4})\n  = {:.4} + {:.4}i",
            p.re, p.im
        ));
        let v = Complex::new(c, d);
        common::number(ui, "|z·v| / |v|", p.norm() / v.norm());
        common::number(
            ui,
            "turn of z·v (°)",
            (p.arg().unwrap_or(0.0) - v.arg().unwrap_or(0.0))
                .to_degrees()
                .rem_euclid(360.0),
        );
        ui.label(if (self.r - 1.0).abs() < 1e-12 {
            "r = 1: a rotation, lengths kept."
        } else {
            "r ≠ 1: z scales by r as well as turning by θ, so it is not a rotation."
        });
        let e = Complex::from_polar(1.0, self.player.t.to_radians());
        let inv = e.inverse().unwrap_or(e);
        common::math::label(
            ui,
            &format!("e^(−iθ) = {:.5} + {:.5}i = (e^(iθ))⁻¹", inv.re, inv.im),
            true,
        );
        let one = e * inv;
        common::number(ui, "|e^(iθ)·e^(−iθ) − 1|", (one.re - 1.0).hypot(one.im));
        if let Some(zi) = z.inverse() {
            ui.monospace(format!(
                "1/z = {:.5} + {:.5}i, |1/z| = 1/r = {:.5}",
                zi.re,
                zi.im,
                zi.norm()
            ));
        }
    }

    pub fn controls(&mut self, ui: &mut egui::Ui) -> Option<crate::state::Edit> {
        ui.heading("Rotations of the plane");
        ui.label("An angle, a 2×2 matrix and a unit complex number say the same thing.");
        ui.separator();
        self.player.controls(ui, "θ (°)");
        ui.add(egui::Slider::new(&mut self.phi, -180.0..=180.0).text("φ (°)"));
        ui.horizontal(|ui| {
            for (name, c) in [("vx", &mut self.v.x), ("vy", &mut self.v.y)] {
                let label = ui.label(name);
                ui.add(egui::DragValue::new(c).speed(0.01).range(-1.2..=1.2))
                    .labelled_by(label.id);
            }
        });
        ui.separator();

        let theta = self.theta();
        let (a, b) = theta.complex();
        let m = theta.to_matrix();
        ui.colored_label(
            COLORS[0],
            format!(
                "θ = {:.3}° (read back: {:.3}°)",
                self.player.t,
                theta.angle().to_degrees()
            ),
        );
        common::math::strong(ui, "M_θ = [[cos θ, −sin θ], [sin θ, cos θ]]");
        egui::Grid::new("m2").num_columns(2).show(ui, |ui| {
            for row in 0..2 {
                for col in 0..2 {
                    ui.monospace(format!("{:>9}", crate::ui::fixed(m.col(col)[row], 5)));
                }
                ui.end_row();
            }
        });
        common::math::label(
            ui,
            &format!("e^(iθ) = cos θ + i sin θ = {a:.5} + {b:.5}i"),
            true,
        );
        let image = theta.apply(self.v);
        common::math::label(
            ui,
            &format!("M_θ v = ({:.4}, {:.4}) = e^(iθ)·v", image.x, image.y),
            true,
        );
        ui.separator();

        ui.strong("Composing multiplies, so the angles add");
        let both = self.phi() * theta;
        let other = theta * self.phi();
        let (c, d) = both.complex();
        common::math::colored(
            ui,
            COLORS[2],
            &format!(
                "e^(iφ)·e^(iθ) = {c:.5} + {d:.5}i = e^(i·{:.3}°)",
                both.angle().to_degrees()
            ),
        );
        let sum = Rotation2::from_angle((self.phi + self.player.t).to_radians());
        let (e, f) = sum.complex();
        common::number(ui, "|e^(iφ)e^(iθ) − e^(i(φ+θ))|", (c - e).hypot(d - f));
        let (g, h) = other.complex();
        common::number(ui, "|e^(iφ)e^(iθ) − e^(iθ)e^(iφ)|", (c - g).hypot(d - h));
        ui.label("In the plane the order does not matter; in space it does (lab compose).");
        ui.separator();

        ui.strong("The link to quaternions");
        let q = Rotation::elementary(Axis::Z, self.player.t.to_radians());
        let polar = q.polar();
        common::math::label(
            ui,
            "Turning space about z by θ is the quaternion e^(kθ/2) = cos(θ/2) + k sin(θ/2):",
            false,
        );
        ui.monospace(format!("q = {}", common::quat_text(&q, 5)));
        common::math::label(
            ui,
            &format!(
                "its polar angle is α = {:.3}° = θ/2: q·v·q⁻¹ turns by 2α, where e^(iθ)·v turns by θ.",
                polar.half_angle.to_degrees()
            ),
            true,
        );
        let v3 = q.apply(DVec3::new(self.v.x, self.v.y, 0.0));
        common::number(
            ui,
            "|q·v·q⁻¹ − e^(iθ)v|",
            (DVec2::new(v3.x, v3.y) - image).length() + v3.z.abs(),
        );
        ui.separator();
        self.beyond_the_circle(ui);
        None
    }

    #[allow(clippy::too_many_lines, reason = "one picture, painted back to front")]
    pub fn scene(&mut self, ui: &mut egui::Ui) {
        self.player.advance(ui);
        let rect = ui.available_rect_before_wrap();
        let response = ui.allocate_rect(rect, egui::Sense::hover());
        response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Canvas, true, "plane view"));
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 0.0, crate::palette::BACKGROUND);
        // Every text is placed at the end, clear of the ones before it (the title first).
        let texts: std::cell::RefCell<Vec<PlaneText>> = std::cell::RefCell::default();
        let center = rect.center();
        let unit = rect.width().min(rect.height()) * 0.36;
        let to_screen =
            |p: DVec2| Pos2::new(center.x + p.x as f32 * unit, center.y - p.y as f32 * unit);
        let grid = Stroke::new(1.0, palette::PLANE_GRID);
        for k in -4..=4 {
            let s = f64::from(k) * 0.25;
            painter.line_segment(
                [
                    to_screen(DVec2::new(s, -1.3)),
                    to_screen(DVec2::new(s, 1.3)),
                ],
                grid,
            );
            painter.line_segment(
                [
                    to_screen(DVec2::new(-1.3, s)),
                    to_screen(DVec2::new(1.3, s)),
                ],
                grid,
            );
        }
        let axis = Stroke::new(1.5, palette::PLANE_AXIS);
        painter.line_segment(
            [
                to_screen(DVec2::new(-1.3, 0.0)),
                to_screen(DVec2::new(1.3, 0.0)),
            ],
            axis,
        );
        painter.line_segment(
            [
                to_screen(DVec2::new(0.0, -1.3)),
                to_screen(DVec2::new(0.0, 1.3)),
            ],
            axis,
        );
        let font = egui::FontId::proportional(15.0);
        let grey = palette::PLANE_LABEL;
        texts.borrow_mut().push((
            to_screen(DVec2::new(1.12, 0.03)),
            egui::Align2::LEFT_BOTTOM,
            "Re (x)".to_string(),
            font.clone(),
            grey,
        ));
        texts.borrow_mut().push((
            to_screen(DVec2::new(0.03, 1.28)),
            egui::Align2::LEFT_TOP,
            "Im (y)".to_string(),
            font.clone(),
            grey,
        ));
        painter.circle_stroke(center, unit, Stroke::new(1.5, palette::PLANE_CIRCLE));

        let theta = self.theta();
        let phi = self.phi();
        let both = phi * theta;
        // The arc of θ from 1 to e^{iθ}.
        let steps = 64;
        let arc: Vec<Pos2> = (0..=steps)
            .map(|k| {
                let r = Rotation2::from_angle(
                    self.player.t.to_radians() * f64::from(k) / f64::from(steps),
                );
                to_screen(r.apply(DVec2::X) * 0.3)
            })
            .collect();
        painter.add(egui::Shape::line(arc, Stroke::new(2.0, COLORS[0])));

        // The shape before (faint) and after M_θ.
        for (r, color) in [
            (Rotation2::IDENTITY, palette::PLANE_IDENTITY),
            (theta, COLORS[0].gamma_multiply(0.8)),
        ] {
            let points: Vec<Pos2> = SHAPE
                .iter()
                .map(|p| to_screen(r.apply(DVec2::new(p[0], p[1]) * 0.9 + DVec2::new(0.25, 0.15))))
                .collect();
            painter.add(egui::Shape::closed_line(points, Stroke::new(2.0, color)));
        }

        let vector = |p: DVec2, color: Color32, text: &str| {
            let (a, b) = (to_screen(DVec2::ZERO), to_screen(p));
            painter.arrow(a, b - a, Stroke::new(2.5, color));
            texts.borrow_mut().push((
                b + Vec2::new(6.0, -4.0),
                egui::Align2::LEFT_BOTTOM,
                text.to_string(),
                egui::FontId::proportional(15.0),
                color,
            ));
        };
        vector(self.v, COLORS[1].gamma_multiply(0.6), "v");
        vector(theta.apply(self.v), COLORS[1], "M_θ v");
        let z = self.z();
        if (self.r - 1.0).abs() > 1e-12 {
            vector(z.apply(self.v), COLORS[3], "z·v = r e^(iθ) v");
            let p = to_screen(DVec2::new(z.re, z.im));
            painter.circle_stroke(p, 6.0, Stroke::new(2.0, COLORS[3]));
            texts.borrow_mut().push((
                p + Vec2::new(9.0, 10.0),
                egui::Align2::LEFT_CENTER,
                format!("z, |z| = {:.2}", z.norm()).to_string(),
                font.clone(),
                COLORS[3],
            ));
        }
        let inverse = theta.inverse().complex();
        let p = to_screen(DVec2::new(inverse.0, inverse.1));
        painter.circle_stroke(p, 6.0, Stroke::new(2.0, COLORS[0]));
        texts.borrow_mut().push((
            p + Vec2::new(9.0, 0.0),
            egui::Align2::LEFT_CENTER,
            "e^(−iθ)".to_string(),
            font.clone(),
            COLORS[0],
        ));

        for (r, color, text) in [
            (theta, COLORS[0], "e^(iθ)"),
            (phi, COLORS[3], "e^(iφ)"),
            (both, COLORS[2], "e^(iφ)e^(iθ) = e^(i(φ+θ))"),
        ] {
            let (a, b) = r.complex();
            let p = to_screen(DVec2::new(a, b));
            painter.circle_filled(p, 6.0, color);
            painter.circle_stroke(p, 6.0, Stroke::new(1.0, palette::LAB_MARK_OUTLINE));
            texts.borrow_mut().push((
                p + Vec2::new(9.0, 0.0),
                egui::Align2::LEFT_CENTER,
                text.to_string(),
                font.clone(),
                color,
            ));
        }
        let title = painter.layout(
            format!(
                "θ = {:.1}°, φ = {:.1}°: the unit circle is the group of plane rotations",
                self.player.t, self.phi
            ),
            font,
            palette::LAB_TITLE,
            rect.width() - 20.0,
        );
        let title_rect = Rect::from_min_size(rect.left_top() + Vec2::new(10.0, 8.0), title.size());
        painter.galley(title_rect.min, title, palette::LAB_TITLE);
        let mut placed = vec![title_rect];
        let texts = texts.into_inner();
        let galleys: Vec<_> = texts
            .into_iter()
            .map(|(at, align, text, font, color)| {
                let galley =
                    painter.layout_job(common::math::job(&text, &font, color, f32::INFINITY));
                let centre = align.anchor_size(at, galley.size()).center();
                (centre, galley, color)
            })
            .collect();
        let anchors: Vec<_> = galleys
            .iter()
            .map(|(c, g, _)| (*c, g.size() + Vec2::new(2.0, 4.0)))
            .collect();
        let centres =
            crate::scene::label_placement::place_labels_among(&anchors, rect, &mut placed);
        // One with no free spot (a phone's small plane) is left out: the controls show each.
        for ((_, galley, color), (centre, free)) in galleys.into_iter().zip(centres) {
            if !free {
                continue;
            }
            painter.galley(centre - galley.size() / 2.0, galley, color);
        }
    }
}
