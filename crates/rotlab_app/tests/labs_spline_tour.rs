//! The keyframe and tour labs, driven through the whole app, and the lab keys (N, P, Space).
//!
//! Update the PNGs with `UPDATE_SNAPSHOTS=1 cargo test -p rotlab_app --test labs_spline_tour`.

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use rotlab_app::RotlabApp;
use rotlab_app::state::Edit;
use rotlab_core::interp::Spline;
use rotlab_core::{DVec3, Rotation};

fn app(fragment: &str) -> Harness<'static, RotlabApp> {
    let fragment = fragment.to_owned();
    let mut harness = Harness::builder()
        .with_size([1280.0, 720.0])
        .wgpu()
        .build_eframe(move |cc| RotlabApp::new(cc, Some(&fragment)));
    settle(&mut harness);
    harness
}

/// A few frames. Not `run()`: the main panel may keep re-emitting its rotation for a while.
fn settle(harness: &mut Harness<'_, RotlabApp>) {
    harness.run_steps(6);
}

/// The text of the label starting with `prefix`.
fn text(harness: &Harness<'_, RotlabApp>, prefix: &str) -> String {
    let node = harness.get_by(move |n| {
        n.role() == Role::Label && n.value().is_some_and(|v| v.starts_with(prefix))
    });
    node.value().unwrap_or_default()
}

/// The number at the end of the label starting with `prefix` (`"name = 1.2e-16"`, `"… 3.1°/key"`).
fn number(harness: &Harness<'_, RotlabApp>, prefix: &str) -> f64 {
    let text = text(harness, prefix);
    let tail = text
        .rsplit(['=', ' '])
        .find(|s| !s.is_empty())
        .unwrap_or("");
    tail.trim_end_matches("°/key")
        .trim_end_matches('°')
        .parse()
        .unwrap_or_else(|e| panic!("'{text}': {e}"))
}

fn rotation(harness: &Harness<'_, RotlabApp>) -> Rotation {
    harness.state().state.world_from_body
}

/// Selects keyframe `k` and shows it in the main panel; returns it.
fn key(harness: &mut Harness<'_, RotlabApp>, k: usize) -> Rotation {
    let prefix = format!("key {k}:");
    harness
        .get_by(move |n| n.label().is_some_and(|l| l.starts_with(&prefix)))
        .click();
    settle(harness);
    harness.get_by_label(&format!("show key {k}")).click();
    settle(harness);
    rotation(harness)
}

/// Sets t and shows spline(t) in the main panel; returns it.
fn spline_at(harness: &mut Harness<'_, RotlabApp>, t: f64) -> Rotation {
    harness
        .get_by_role_and_label(Role::Slider, "t (keyframes)")
        .set_value_accesskit(t);
    settle(harness);
    harness.get_by_label("show spline(t) in the panel").click();
    settle(harness);
    rotation(harness)
}

#[test]
fn spline_passes_through_every_keyframe_and_is_smooth() {
    let mut harness = app("lab=spline");
    let keys: Vec<Rotation> = (0..4).map(|k| key(&mut harness, k)).collect();
    assert!(
        keys.windows(2).all(|w| w[0].angle_to(&w[1]) > 0.1),
        "the default keyframes differ"
    );
    for (k, want) in keys.iter().enumerate() {
        let got = spline_at(&mut harness, k as f64);
        assert!(
            got.approx_eq(want, 1e-12),
            "spline({k}) {got:?} vs key {want:?}"
        );
    }
    // Between the keys the lab shows the core's spline through the same keys.
    let core = Spline::new(&keys).expect("four keys");
    for t in [0.25, 1.5, 2.8] {
        let got = spline_at(&mut harness, t);
        assert!(got.approx_eq(&core.sample(t), 1e-12), "t = {t}");
    }
    // Continuous (no jump across a keyframe) and C¹ (the angular velocity too), unlike
    // piecewise slerp.
    for k in 1..3 {
        let t = f64::from(k);
        let (a, b) = (core.sample(t - 1e-9), core.sample(t + 1e-9));
        assert!(a.angle_to(&b) < 1e-7, "jump at key {k}");
    }
    assert!(number(&harness, "max over k of ‖spline(k) − key k‖∞") < 1e-12);
    assert!(number(&harness, "largest turn between samples") < 10.0);
    let smooth = number(&harness, "angular velocity jump at a key: spline");
    let cornered = number(&harness, "angular velocity jump at a key: piecewise slerp");
    assert!(smooth < 0.1, "spline velocity jump {smooth}");
    assert!(cornered > 10.0, "piecewise slerp velocity jump {cornered}");
}

#[test]
fn spline_adds_and_removes_keyframes() {
    let mut harness = app("lab=spline");
    let current = Rotation::from_axis_angle(DVec3::new(0.3, 1.0, -0.2), 2.0).expect("valid");
    harness.state_mut().state.apply(Edit::Rotation(current));
    settle(&mut harness);
    // The main rotation as it is now (the panel may have re-expressed it in its own numbers).
    let current = rotation(&harness);
    harness
        .get_by_label("add current rotation as keyframe")
        .click();
    settle(&mut harness);
    assert!(text(&harness, "5 keyframes").starts_with("5 keyframes"));
    harness.state_mut().state.apply(Edit::Reset);
    settle(&mut harness);
    let got = key(&mut harness, 4);
    assert!(got.approx_eq(&current, 1e-15), "{got:?} vs {current:?}");
    // The spline ends at the new keyframe.
    assert!(spline_at(&mut harness, 4.0).approx_eq(&current, 1e-12));
    harness.get_by_label("remove key 4").click();
    settle(&mut harness);
    assert!(text(&harness, "4 keyframes").starts_with("4 keyframes"));
}

#[test]
fn spline_plays_and_space_pauses() {
    let mut harness = app("lab=spline");
    assert!(number(&harness, "At t =").abs() < 1e-12);
    harness.get_by_label("Play").click();
    harness.run_steps(20);
    let t = number(&harness, "At t =");
    assert!(t > 0.05, "playing advances t: {t}");
    // Space pauses (the lab keys go through chrome.rs and app.rs to the open lab).
    harness.key_press(egui::Key::Space);
    settle(&mut harness);
    let paused = number(&harness, "At t =");
    harness.run_steps(20);
    assert!(
        (number(&harness, "At t =") - paused).abs() < 1e-12,
        "paused"
    );
    // N and P jump to the next and previous keyframe.
    harness.key_press(egui::Key::N);
    settle(&mut harness);
    let next = number(&harness, "At t =");
    assert!(
        (next - paused.floor() - 1.0).abs() < 1e-12,
        "N: {paused} to {next}"
    );
    harness.key_press(egui::Key::P);
    settle(&mut harness);
    let previous = number(&harness, "At t =");
    assert!(
        (previous - next + 1.0).abs() < 1e-12,
        "P: {next} to {previous}"
    );
}

#[test]
fn labs_spline_snapshot() {
    let mut harness = app("lab=spline");
    harness
        .get_by_role_and_label(Role::Slider, "t (keyframes)")
        .set_value_accesskit(1.4);
    settle(&mut harness);
    harness.snapshot("labs_spline");
}
