//! `lab=spline`: keyframes and the core's C¹ squad spline through them, played as an animation,
//! with the path of the body's nose beside piecewise slerp (which turns a corner at every key).
//!
//! Not from the notes: their abstract names splines ("not finished yet"); squad is rotlab's.

use rotlab_core::interp::{self, Spline};
use rotlab_core::space::{AngularVelocity, angular_velocities};
use rotlab_core::{DVec3, EulerConvention, Rotation};

use super::common::{self, COLORS, MARKED_POINT, Player};
use crate::palette;
use crate::scene::{OrbitCamera, SceneDesc};
use crate::state::{AppState, Edit};

/// Path samples per segment (between two keyframes).
const SAMPLES_PER_SEGMENT: usize = 48;
/// Time step (in keyframes) for the one-sided angular velocities at a keyframe.
const VELOCITY_STEP: f64 = 1e-4;
/// Length of the ω(t) arrow per radian per keyframe.
const OMEGA_ARROW_SCALE: f64 = 0.5;

/// The keyframe lab's state.
#[derive(Debug)]
pub struct SplineLab {
    /// At least two keyframes; keyframe k is reached at t = k.
    keys: Vec<Rotation>,
    /// The keyframe being edited.
    selected: usize,
    /// t ∈ [0, n − 1], in keyframes.
    pub player: Player,
}

impl Default for SplineLab {
    fn default() -> Self {
        // A short flight: level, a climbing left turn, a dive while rolling, level heading −y.
        let keys: Vec<Rotation> = [
            [0.0, 0.0, 0.0],
            [30.0, -30.0, 90.0],
            [-20.0, 20.0, -160.0],
            [0.0, 0.0, -90.0],
        ]
        .into_iter()
        .map(|d| common::from_degrees(EulerConvention::NOTES_XYZ, d))
        .collect();
        let mut player = Player::new((keys.len() - 1) as f64, 0.5);
        player.looping = true;
        Self {
            keys,
            selected: 0,
            player,
        }
    }
}

impl SplineLab {
    fn spline(&self) -> Option<Spline> {
        Spline::new(&self.keys).ok()
    }

    /// Piecewise slerp through the keys, for comparison (continuous, but with corners).
    fn piecewise_slerp(&self, t: f64) -> Rotation {
        let last = self.keys.len().saturating_sub(1);
        let t = t.clamp(0.0, last as f64);
        #[allow(clippy::cast_sign_loss, reason = "t is clamped to [0, n − 1]")]
        let i = (t.floor() as usize).min(last.saturating_sub(1));
        match (self.keys.get(i), self.keys.get(i + 1)) {
            (Some(a), Some(b)) => interp::slerp(a, b, t - i as f64),
            (Some(a), None) => *a,
            _ => Rotation::IDENTITY,
        }
    }

    /// The keyframe segment `t` is in: (i, h) with t = i + h, h ∈ [0, 1].
    fn segment(&self, t: f64) -> (usize, f64) {
        let last = self.keys.len().saturating_sub(1).max(1);
        let t = t.clamp(0.0, last as f64);
        #[allow(clippy::cast_sign_loss, reason = "t is clamped to [0, n − 1]")]
        let i = (t.floor() as usize).min(last - 1);
        (i, t - i as f64)
    }

    /// The nose path of `f` over the whole range.
    fn path(&self, f: impl Fn(f64) -> Rotation) -> Vec<DVec3> {
        let n = SAMPLES_PER_SEGMENT * self.keys.len().saturating_sub(1);
        (0..=n)
            .map(|k| f(k as f64 / SAMPLES_PER_SEGMENT as f64).apply(MARKED_POINT))
            .collect()
    }

    /// The largest jump of the angular velocity (world frame, degrees per keyframe) across an
    /// inner keyframe: ~0 for a C¹ path.
    fn velocity_jump(&self, f: impl Fn(f64) -> Rotation) -> f64 {
        let h = VELOCITY_STEP;
        (1..self.keys.len().saturating_sub(1))
            .map(|k| {
                let t = k as f64;
                let before = (f(t) * f(t - h).inverse()).to_rotation_vector() / h;
                let after = (f(t + h) * f(t).inverse()).to_rotation_vector() / h;
                (after - before).length().to_degrees()
            })
            .fold(0.0, f64::max)
    }

    /// The angular velocity at `t` (radians per keyframe): the core's mean over a step of
    /// [`VELOCITY_STEP`] on each side of `t` (one-sided at the ends), in the world frame and as
    /// `ω_b = Rᵀω` in the body's.
    fn omega_at(&self, spline: &Spline, t: f64) -> AngularVelocity {
        let (lo, hi) = (
            (t - VELOCITY_STEP).max(0.0),
            (t + VELOCITY_STEP).min(self.player.end),
        );
        let step = AngularVelocity::between(&spline.sample(lo), &spline.sample(hi), hi - lo);
        AngularVelocity::of_world(&spline.sample(t), step.world)
    }

    /// |ω| (degrees per keyframe) over the whole range for the path `f`, from the core's
    /// central differences of the samples the paths are drawn with.
    fn speeds(&self, f: impl Fn(f64) -> Rotation) -> Vec<(f64, f64)> {
        let dt = 1.0 / SAMPLES_PER_SEGMENT as f64;
        let n = SAMPLES_PER_SEGMENT * self.keys.len().saturating_sub(1);
        let path: Vec<Rotation> = (0..=n).map(|k| f(k as f64 * dt)).collect();
        angular_velocities(&path, dt)
            .iter()
            .enumerate()
            .map(|(k, w)| (k as f64 * dt, w.world.length().to_degrees()))
            .collect()
    }

    /// The spline over its whole range as rotations, and the keyframes: the sphere lab draws
    /// them in S³.
    pub(super) fn rotation_path(&self) -> (Vec<Rotation>, Vec<Rotation>) {
        let Some(spline) = self.spline() else {
            return (Vec::new(), self.keys.clone());
        };
        let n = SAMPLES_PER_SEGMENT * self.keys.len().saturating_sub(1);
        let path = (0..=n)
            .map(|k| spline.sample(k as f64 / SAMPLES_PER_SEGMENT as f64))
            .collect();
        (path, self.keys.clone())
    }

    /// Jumps to the next or previous keyframe (the N and P keys), paused.
    pub fn step(&mut self, forward: bool) {
        self.player.step(forward);
        #[allow(clippy::cast_sign_loss, reason = "t ≥ 0")]
        let k = self.player.t.round().max(0.0) as usize;
        self.selected = k.min(self.keys.len().saturating_sub(1));
    }

    fn keys_changed(&mut self) {
        self.selected = self.selected.min(self.keys.len().saturating_sub(1));
        self.player.end = (self.keys.len().saturating_sub(1)) as f64;
        self.player.t = self.player.t.min(self.player.end);
    }

    pub fn controls(&mut self, ui: &mut egui::Ui, state: &AppState) -> Option<Edit> {
        let conv = state.convention();
        let current = state.world_from_body();
        let mut edit = None;
        ui.heading("Keyframes");
        ui.label(
            "A smooth C¹ spline (Shoemake's squad) through the keyframes: key k is reached at \
             t = k. The view shows the body at spline(t) and the path of its nose; grey is \
             piecewise slerp, which turns a corner at every key.",
        );
        ui.separator();
        ui.strong(format!("{} keyframes", self.keys.len()));
        for (k, key) in self.keys.iter().enumerate() {
            ui.selectable_value(
                &mut self.selected,
                k,
                egui::RichText::new(format!("key {k}: q = {}", common::quat_text(key, 2)))
                    .monospace(),
            );
        }
        ui.horizontal_wrapped(|ui| {
            if ui
                .button("add current rotation as keyframe")
                .on_hover_text("append the main panel's rotation as the last keyframe")
                .clicked()
            {
                self.keys.push(current);
                self.selected = self.keys.len() - 1;
                self.keys_changed();
            }
            let removable = self.keys.len() > 2;
            if ui
                .add_enabled(
                    removable,
                    egui::Button::new(format!("remove key {}", self.selected)),
                )
                .on_hover_text("a spline needs at least two keyframes")
                .clicked()
            {
                self.keys.remove(self.selected);
                self.keys_changed();
            }
        });
        let selected = self.selected;
        if let Some(key) = self.keys.get_mut(selected) {
            edit = edit.or(common::rotation_picker(
                ui,
                &format!("key {selected}"),
                conv,
                key,
                &current,
            ));
        }
        ui.separator();
        self.player.end = (self.keys.len().saturating_sub(1)) as f64;
        self.player.controls(ui, "t (keyframes)");
        let t = self.player.t;
        let Some(spline) = self.spline() else {
            return edit.map(Edit::Rotation);
        };
        if let Some(now) = self.at_t(ui, &spline, t) {
            edit = Some(now);
        }
        ui.separator();
        ui.strong("Checks");
        let through = self
            .keys
            .iter()
            .enumerate()
            .map(|(k, key)| spline.sample(k as f64).max_abs_diff(key))
            .fold(0.0, f64::max);
        common::number(ui, "max over k of ‖spline(k) − key k‖∞", through);
        let sample = |t: f64| spline.sample(t);
        let step = 1.0 / SAMPLES_PER_SEGMENT as f64;
        let samples = SAMPLES_PER_SEGMENT * self.keys.len().saturating_sub(1);
        let largest_turn = (0..samples)
            .map(|k| {
                let a = sample(k as f64 * step);
                a.angle_to(&sample((k + 1) as f64 * step)).to_degrees()
            })
            .fold(0.0, f64::max);
        ui.monospace(format!(
            "largest turn between samples {step:.4} apart = {largest_turn:.3}°"
        ));
        ui.monospace(format!(
            "angular velocity jump at a key: spline = {:.4}°/key",
            self.velocity_jump(sample)
        ));
        ui.monospace(format!(
            "angular velocity jump at a key: piecewise slerp = {:.4}°/key",
            self.velocity_jump(|t| self.piecewise_slerp(t))
        ));
        edit.map(Edit::Rotation)
    }

    /// The "At t" section: the segment, q(t), ω(t) and `ω_b`; the rotation to show in the panel
    /// when its button is clicked.
    fn at_t(&self, ui: &mut egui::Ui, spline: &Spline, t: f64) -> Option<Rotation> {
        let now = spline.sample(t);
        let (i, h) = self.segment(t);
        ui.strong(format!("At t = {t:.3}"));
        ui.label(format!(
            "segment: from key {i} to key {}, h = {h:.3}",
            i + 1
        ));
        ui.monospace(format!("q(t) = {}", common::quat_text(&now, 6)));
        let omega = self.omega_at(spline, t);
        ui.monospace(format!(
            "ω(t) = {} rad/key (world), |ω| = {:.2}°/key",
            common::vec_text(omega.world, 3),
            omega.world.length().to_degrees()
        ))
        .on_hover_text("the angular velocity: Ṙ Rᵀ = [ω]×, the axis and rate of the turn now");
        ui.monospace(format!(
            "ω_b = Rᵀω = {} (in the body's axes)",
            common::vec_text(omega.body, 3)
        ));
        ui.button("show spline(t) in the panel")
            .clicked()
            .then_some(now)
    }

    pub fn scene(&mut self, ui: &mut egui::Ui, camera: &mut OrbitCamera, state: &AppState) {
        self.player.advance(ui);
        let t = self.player.t;
        let rect = ui.available_rect_before_wrap();
        let Some(spline) = self.spline() else {
            return;
        };
        let now = spline.sample(t);
        let (i, h) = self.segment(t);
        let desc = SceneDesc {
            show_gimbal: false,
            show_axis_angle: false,
            show_ghost: false,
            ..SceneDesc::new(now, state.convention())
        };
        let title = format!(
            "spline(t), t = {t:.2}: key {i} to key {} (h = {h:.2})",
            i + 1
        );
        let (view_rect, plot) = common::split_rows(rect, 0.72);
        let overlay = common::view(ui, "spline", view_rect, camera, &desc, &title, COLORS[0]);
        overlay.path(
            &self.path(|t| self.piecewise_slerp(t)),
            palette::LAB_REFERENCE,
            1.0,
        );
        overlay.path(&self.path(|t| spline.sample(t)), COLORS[0], 2.5);
        for (k, key) in self.keys.iter().enumerate() {
            let p = key.apply(MARKED_POINT);
            let color = if k == self.selected {
                COLORS[1]
            } else {
                palette::LAB_MARK
            };
            overlay.dot(p, 4.5, color);
            overlay.label(p, &format!("key {k}"), color);
        }
        overlay.dot(now.apply(MARKED_POINT), 6.0, COLORS[0]);
        overlay.caption(
            1,
            "yellow: squad spline (C1), grey: piecewise slerp",
            palette::LAB_TITLE,
        );
        overlay.caption(
            0,
            &format!("q(t) = {}", common::quat_text(&now, 4)),
            COLORS[0],
        );
        // ω(t) on the body: the axis the body is turning about now, its length the rate.
        let omega = self.omega_at(&spline, t).world;
        overlay.arrow(
            DVec3::ZERO,
            omega * OMEGA_ARROW_SCALE,
            palette::SPACE_OMEGA,
            2.5,
            "ω(t)",
        );
        overlay.caption(
            2,
            &format!(
                "arrow: ω(t), {OMEGA_ARROW_SCALE} per rad/key; |ω| = {:.1}°/key",
                omega.length().to_degrees()
            ),
            palette::SPACE_OMEGA,
        );
        let series = [
            ("spline", COLORS[0], self.speeds(|t| spline.sample(t))),
            (
                "piecewise slerp",
                palette::LAB_REFERENCE,
                self.speeds(|t| self.piecewise_slerp(t)),
            ),
        ];
        common::chart(
            ui,
            plot,
            "|ω(t)| (°/keyframe) over t",
            (0.0, self.player.end),
            &series,
            t,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Piecewise slerp turns at a constant rate within a segment (the angle between its keys per
    /// keyframe) and changes rate abruptly at a key; the squad spline's |ω(t)| is continuous.
    #[test]
    fn angular_speed_chart_shows_slerps_corners_and_the_splines_smoothness() {
        let lab = SplineLab::default();
        let spline = lab.spline().expect("four keys");
        let slerp = lab.speeds(|t| lab.piecewise_slerp(t));
        let per_key = lab.keys[0].angle_to(&lab.keys[1]).to_degrees();
        for &(t, speed) in slerp.iter().filter(|(t, _)| *t > 0.05 && *t < 0.95) {
            assert!(
                (speed - per_key).abs() < 1e-6,
                "t = {t}: {speed} vs {per_key}"
            );
        }
        let largest_step = |speeds: &[(f64, f64)]| {
            speeds
                .windows(2)
                .map(|w| (w[1].1 - w[0].1).abs())
                .fold(0.0, f64::max)
        };
        let spline_speeds = lab.speeds(|t| spline.sample(t));
        assert!(largest_step(&slerp) > 10.0 * largest_step(&spline_speeds));
        // The arrow's ω at t is the one the chart plots there, and ω_b = Rᵀω.
        let t = 1.5;
        let omega = lab.omega_at(&spline, t);
        let k = SAMPLES_PER_SEGMENT * 3 / 2;
        let (arrow, plotted) = (omega.world.length().to_degrees(), spline_speeds[k].1);
        assert!(
            (arrow - plotted).abs() < 1e-3 * plotted,
            "{arrow} vs {plotted}"
        );
        let r = spline.sample(t);
        assert!((r.inverse().apply(omega.world) - omega.body).length() < 1e-12);
    }
}
