//! Helpers shared by the tests that drive the whole app through AccessKit.

#![allow(dead_code, reason = "not every helper is used by every test module")]

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use rotlab_app::RotlabApp;

/// The whole app in a 1280×720 window (wgpu: lavapipe in CI) with `fragment` applied.
pub fn app(fragment: &str) -> Harness<'static, RotlabApp> {
    app_with_size(fragment, [1280.0, 720.0])
}

/// The whole app in a window of `size` points with `fragment` applied.
pub fn app_with_size(fragment: &str, size: [f32; 2]) -> Harness<'static, RotlabApp> {
    let fragment = fragment.to_owned();
    let mut harness = Harness::builder()
        .with_size(size)
        .wgpu()
        .build_eframe(move |cc| RotlabApp::new(cc, Some(&fragment)));
    settle(&mut harness);
    harness
}

/// Runs frames until the app asks for no more (egui's `run`): every edit is applied in the
/// frame it is made, so one pass after an input shows its effect everywhere.
pub fn settle(harness: &mut Harness<'_, RotlabApp>) {
    harness.run();
}

/// The text of the label starting with `prefix`.
pub fn label_text(harness: &Harness<'_, RotlabApp>, prefix: &str) -> String {
    let node = harness.get_by(move |n| {
        n.role() == Role::Label && n.value().is_some_and(|v| v.starts_with(prefix))
    });
    node.value().unwrap_or_default()
}

/// The number at the end of the label starting with `prefix` (`"name = 1.2e-16"`, `"… 30°"`,
/// `"… 3.1°/key"`).
pub fn label_number(harness: &Harness<'_, RotlabApp>, prefix: &str) -> f64 {
    let text = label_text(harness, prefix);
    let tail = text
        .rsplit(['=', ' '])
        .find(|s| !s.is_empty())
        .unwrap_or("");
    tail.trim_end_matches("°/key")
        .trim_end_matches('°')
        .parse()
        .unwrap_or_else(|e| panic!("'{text}': {e}"))
}

/// The app's rotation.
pub fn rotation(harness: &Harness<'_, RotlabApp>) -> rotlab_core::Rotation {
    harness.state().state.world_from_body()
}

/// Where a press grabs the scene handle `id` (`ring:0`, `body`, …), as `rotlab.handles()` says.
///
/// # Panics
/// When there is no such handle on screen.
pub fn handle(harness: &Harness<'_, RotlabApp>, id: &str) -> egui::Pos2 {
    let (_, [x, y]) = harness
        .state()
        .handles()
        .into_iter()
        .find(|(h, _)| h == id)
        .unwrap_or_else(|| panic!("no {id} handle"));
    egui::pos2(x, y)
}

/// Hovers at `p` and presses the primary button there, a frame each.
pub fn press(harness: &mut Harness<'_, RotlabApp>, p: egui::Pos2) {
    harness.hover_at(p);
    harness.run();
    harness.drag_at(p);
    harness.run();
}

/// Moves the pointer (held or not) to `p` and runs a frame.
pub fn move_to(harness: &mut Harness<'_, RotlabApp>, p: egui::Pos2) {
    harness.hover_at(p);
    harness.run();
}

/// Releases the primary button at `p` and runs a frame.
pub fn release(harness: &mut Harness<'_, RotlabApp>, p: egui::Pos2) {
    harness.drop_at(p);
    harness.run();
}

/// The stored quaternion (w, x, y, z) of the app's rotation.
pub fn wxyz(harness: &Harness<'_, RotlabApp>) -> [f64; 4] {
    harness.state().state.world_from_body().wxyz()
}

/// The number a slider or numeric field shows, found by its label.
pub fn number(harness: &Harness<'_, RotlabApp>, role: Role, label: &str) -> f64 {
    harness
        .get_by_role_and_label(role, label)
        .accesskit_node()
        .numeric_value()
        .unwrap_or(f64::NAN)
}

/// The value of the slider called `label`.
pub fn slider(harness: &Harness<'_, RotlabApp>, label: &str) -> f64 {
    number(harness, Role::Slider, label)
}

/// The value of the numeric field called `label`.
pub fn field(harness: &Harness<'_, RotlabApp>, label: &str) -> f64 {
    number(harness, Role::SpinButton, label)
}

/// Whether some text on screen contains `needle`.
pub fn shows(harness: &Harness<'_, RotlabApp>, needle: &str) -> bool {
    harness
        .query_all_by(|node| {
            node.value().is_some_and(|v| v.contains(needle))
                || node.label().is_some_and(|v| v.contains(needle))
        })
        .next()
        .is_some()
}

/// The whole app without a GPU (no wgpu: nothing is rendered, everything is laid out and
/// painted into egui's shapes exactly as with one), `size` points, `fragment` applied. For tests
/// that read the frame's shapes, where building a device per window would cost most of the time.
pub fn app_unrendered(fragment: &str, size: [f32; 2]) -> Harness<'static, RotlabApp> {
    let fragment = fragment.to_owned();
    let mut harness = Harness::builder().with_size(size).build_eframe(move |cc| {
        rotlab_app::layout_probe::enable(&cc.egui_ctx);
        RotlabApp::new(cc, Some(&fragment))
    });
    settle(&mut harness);
    harness
}

/// The whole app unrendered (see [`app_unrendered`]) as a 1280×720 page in lecture mode shows
/// it: 914×514 points at 1.4× zoom. (The harness takes its size in points and, depending on the
/// frames run, divides it by the zoom or not: the window is sized so that the result is right,
/// and checked.)
pub fn app_lecture_1280x720(fragment: &str) -> Harness<'static, RotlabApp> {
    let fragment = format!("{fragment}&lecture=1");
    let points = egui::vec2(1280.0, 720.0) / 1.4;
    let mut harness = app_unrendered(&fragment, [1280.0, 720.0]);
    if harness.ctx.content_rect().width() > points.x + 1.0 {
        harness = app_unrendered(&fragment, points.into());
    }
    assert_lecture_1280x720(&harness);
    harness
}

/// The window is 1280×720 pixels in lecture mode (914×514 points).
pub fn assert_lecture_1280x720(harness: &Harness<'_, RotlabApp>) {
    let size = harness.ctx.content_rect().size();
    assert!(
        (size - egui::vec2(1280.0, 720.0) / 1.4).length() < 1.0,
        "the window is {size:?} points"
    );
}

/// One text painted in the last frame: its string, the rectangle of its glyphs (points) and the
/// rectangle it was clipped to.
#[derive(Clone, Debug)]
pub struct PaintedText {
    pub text: String,
    pub rect: egui::Rect,
    pub clip: egui::Rect,
}

/// Every text painted in the last frame, widgets' and painter-drawn alike (scene labels, chart
/// legends), in paint order. A galley painted twice (a label's shadow under it) counts once;
/// blank galleys (no glyphs) are left out.
pub fn painted_texts(harness: &Harness<'_, RotlabApp>) -> Vec<PaintedText> {
    fn walk(
        shape: &egui::Shape,
        clip: egui::Rect,
        seen: &mut Vec<(*const egui::Galley, egui::Pos2)>,
        out: &mut Vec<PaintedText>,
    ) {
        match shape {
            egui::Shape::Vec(shapes) => {
                for s in shapes {
                    walk(s, clip, seen, out);
                }
            }
            egui::Shape::Text(t) => {
                let ptr = std::sync::Arc::as_ptr(&t.galley);
                let rect = t.visual_bounding_rect();
                // A shadow is the same galley a point or so from the text; the same galley
                // elsewhere is another label with the same text (egui caches galleys).
                let shadow = seen
                    .iter()
                    .any(|&(p, at)| p == ptr && (at - t.pos).length() <= 2.0);
                if shadow || !rect.is_positive() || t.galley.text().trim().is_empty() {
                    return;
                }
                seen.push((ptr, t.pos));
                out.push(PaintedText {
                    text: t.galley.text().to_owned(),
                    rect,
                    clip,
                });
            }
            _ => {}
        }
    }
    let mut seen = Vec::new();
    let mut out = Vec::new();
    for clipped in &harness.output().shapes {
        walk(&clipped.shape, clipped.clip_rect, &mut seen, &mut out);
    }
    out
}
