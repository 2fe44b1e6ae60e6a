//! The keyframe and tour labs, driven through the whole app, and the lab keys (N, P, Space).
//!
//! Update the PNGs with `UPDATE_SNAPSHOTS=1 cargo test -p rotlab_app --test app labs_spline_tour`.

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use rotlab_app::RotlabApp;
use rotlab_app::state::Edit;
use rotlab_core::interp::Spline;
use rotlab_core::{Axis, DVec3, EulerConvention, Rotation};

use crate::common;
use common::{app, label_number as number, label_text as text, settle};

fn rotation(harness: &Harness<'_, RotlabApp>) -> Rotation {
    harness.state().state.world_from_body()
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

fn xyz(d: [f64; 3]) -> Rotation {
    Rotation::from_euler(EulerConvention::NOTES_XYZ, d.map(f64::to_radians)).expect("finite")
}

fn convention(harness: &Harness<'_, RotlabApp>) -> EulerConvention {
    harness.state().state.convention()
}

fn assert_step(harness: &Harness<'_, RotlabApp>, k: usize) {
    let shown = text(harness, "step ");
    assert_eq!(shown, format!("step {k} of 27"));
}

#[test]
fn tour_next_and_previous_apply_each_steps_preset() {
    // Opening the tour applies step 1, convention included.
    let mut harness = app("lab=tour&conv=zxz");
    assert_step(&harness, 1);
    assert_eq!(convention(&harness), EulerConvention::NOTES_XYZ);
    assert!(rotation(&harness).approx_eq(&xyz([20.0, -15.0, 35.0]), 1e-12));

    // The Next button: the notes' example matrix, which is X(30°)·Z(60°), in intrinsic XYZ.
    harness.get_by_label("Next").click();
    settle(&mut harness);
    assert_step(&harness, 2);
    let s = 3.0_f64.sqrt();
    let rows = [
        [0.5, -s / 2.0, 0.0],
        [0.75, s / 4.0, -0.5],
        [s / 4.0, 0.25, s / 2.0],
    ];
    let m = rotation(&harness).to_matrix();
    for (i, row) in rows.iter().enumerate() {
        for (j, want) in row.iter().enumerate() {
            assert!((m.col(j)[i] - want).abs() < 1e-12, "m{}{}", i + 1, j + 1);
        }
    }
    let x30_z60 = Rotation::elementary(Axis::X, 30_f64.to_radians())
        * Rotation::elementary(Axis::Z, 60_f64.to_radians());
    assert!(rotation(&harness).approx_eq(&x30_z60, 1e-12));
    // The notes built it from "some convenient Euler angles": intrinsic XYZ (30°, 0°, 60°),
    // which the panel shows exactly.
    assert_eq!(
        convention(&harness),
        EulerConvention::parse("XYZ").expect("valid")
    );
    assert_eq!(
        harness.state().state.snapshot().euler_degrees,
        [30.0, 0.0, 60.0]
    );

    // The N and P keys.
    harness.key_press(egui::Key::N);
    settle(&mut harness);
    assert_step(&harness, 3);
    assert!(
        rotation(&harness).approx_eq(&Rotation::elementary(Axis::Z, 30_f64.to_radians()), 1e-12)
    );
    harness.key_press(egui::Key::P);
    settle(&mut harness);
    assert_step(&harness, 2);
    assert!(rotation(&harness).approx_eq(&x30_z60, 1e-12));

    // Step 10 switches to intrinsic ZYX: yaw, pitch, roll = xyz with the angles reversed.
    press_n(&mut harness, 8);
    assert_step(&harness, 10);
    let zyx = EulerConvention::parse("ZYX").expect("valid");
    assert_eq!(convention(&harness), zyx);
    assert!(rotation(&harness).approx_eq(&xyz([60.0, 35.0, 40.0]), 1e-12));

    // The Previous button, back to the notes' other lock (β = −90°: γ + α survives), exactly
    // at the lock and shown with the step's own angles.
    for _ in 0..3 {
        harness.get_by_label("Previous").click();
        settle(&mut harness);
    }
    assert_step(&harness, 7);
    assert_eq!(convention(&harness), EulerConvention::NOTES_XYZ);
    assert_eq!(harness.state().state.euler_degrees(), [30.0, -90.0, 20.0]);
    assert!(common::shows(
        &harness,
        "β = −90°: only γ + α survives (now 50.000°)"
    ));
    // Gimbal lock at β = 90°.
    harness.get_by_label("Previous").click();
    settle(&mut harness);
    assert_step(&harness, 6);
    assert!(rotation(&harness).approx_eq(&xyz([30.0, 90.0, 20.0]), 1e-12));
    let euler = rotation(&harness).to_euler(EulerConvention::NOTES_XYZ);
    assert!(euler.gimbal.margin < 1e-6, "locked: {:?}", euler.gimbal);

    // Order matters: S∘T with T, S quarter turns about x and z.
    press_n(&mut harness, 5);
    assert_step(&harness, 11);
    let quarter = std::f64::consts::FRAC_PI_2;
    let st = Rotation::elementary(Axis::Z, quarter) * Rotation::elementary(Axis::X, quarter);
    assert!(rotation(&harness).approx_eq(&st, 1e-12));

    // Inverting shows the notes lab's section with its invert button under the tour.
    press_n(&mut harness, 1);
    assert_step(&harness, 12);
    let before = rotation(&harness);
    harness.get_by_label("invert: turn the body back").click();
    settle(&mut harness);
    assert!(rotation(&harness).approx_eq(&before.inverse(), 1e-15));

    // The notes' example (§8): u = x, α = π/4 is a quarter turn about x.
    press_n(&mut harness, 2);
    assert_step(&harness, 14);
    let h = std::f64::consts::FRAC_PI_4;
    let [w, x, y, z] = rotation(&harness).wxyz();
    assert!((w - h.cos()).abs() < 1e-15 && (x - h.sin()).abs() < 1e-15 && y == 0.0 && z == 0.0);

    // The double cover keeps the stored sign: 240° about z is q = (−½, 0, 0, √3/2).
    press_n(&mut harness, 2);
    assert_step(&harness, 16);
    let [w, x, y, z] = rotation(&harness).wxyz();
    assert!((w + 0.5).abs() < 1e-12 && x.abs() < 1e-12 && y.abs() < 1e-12);
    assert!((z - 3.0_f64.sqrt() / 2.0).abs() < 1e-12, "{z}");

    // Undo goes back through the presets (they are ordinary rotation edits): step 15's.
    harness.state_mut().state.apply(Edit::Undo);
    settle(&mut harness);
    let step15 = Rotation::from_axis_angle(DVec3::new(1.0, -2.0, 0.5), 74.5_f64.to_radians())
        .expect("valid");
    assert!(rotation(&harness).approx_eq(&step15, 1e-12));
}

fn press_n(harness: &mut Harness<'_, RotlabApp>, times: usize) {
    for _ in 0..times {
        harness.key_press(egui::Key::N);
        settle(harness);
    }
}

/// The notes' worked examples as tour steps: §4 "M_{π/6} … (1, 0) … (√3/2, 1/2) ≈ (0.87,
/// 0.5)"; §5 "the point (0, 1, 0) rotates to (−1, 0, 0)"; and §5's three degrees of freedom.
#[test]
fn tour_worked_examples() {
    let mut harness = app("lab=tour");
    press_n(&mut harness, 2);
    assert_step(&harness, 3);
    // The step set the 2D lab's θ and v: its own panel shows them.
    harness.state_mut().set_fragment("lab=2d").expect("valid");
    settle(&mut harness);
    assert!(common::shows(&harness, "Mθ v = (0.8660, 0.5000)"));
    harness.state_mut().set_fragment("lab=tour").expect("valid");
    settle(&mut harness);
    assert_step(&harness, 3);
    press_n(&mut harness, 2);
    assert_step(&harness, 5);
    assert!(common::shows(
        &harness,
        "2 (where a goes) + 1 (b on a circle) + 0 (c) = 3"
    ));
    press_n(&mut harness, 15);
    assert_step(&harness, 20);
    let quarter = Rotation::elementary(Axis::Z, std::f64::consts::FRAC_PI_2);
    assert!(rotation(&harness).approx_eq(&quarter, 1e-15));
    assert!(common::shows(
        &harness,
        "T(v) (core) = (-1.000000, 0.000000, 0.000000)"
    ));
}

#[test]
fn tour_space_plays_the_steps_lab() {
    let mut harness = app("lab=tour");
    // Step 3 shows the 2D lab, with its clock in the tour's panel.
    harness.key_press(egui::Key::N);
    settle(&mut harness);
    harness.key_press(egui::Key::N);
    settle(&mut harness);
    assert_step(&harness, 3);
    let t = |h: &Harness<'_, RotlabApp>| {
        h.get_by_role_and_label(Role::Slider, "t")
            .accesskit_node()
            .numeric_value()
            .unwrap_or(f64::NAN)
    };
    let before = t(&harness);
    harness.key_press(egui::Key::Space);
    harness.run_steps(20);
    harness.key_press(egui::Key::Space);
    settle(&mut harness);
    let after = t(&harness);
    assert!(
        after > before,
        "Space plays the 2D lab: {before} to {after}"
    );
    harness.run_steps(10);
    assert!((t(&harness) - after).abs() < 1e-12, "and pauses it");
}

#[test]
fn labs_tour_snapshot() {
    let mut harness = app("lab=tour");
    press_n(&mut harness, 5);
    assert_step(&harness, 6);
    harness.snapshot("labs_tour");
}

#[test]
fn tour_every_step_renders_and_n_stops_at_the_end() {
    // Every step's text and view is drawn (a glyph the fonts lack would panic here).
    let mut harness = app("lab=tour&lecture=1");
    for k in 1..=27 {
        assert_step(&harness, k);
        harness.key_press(egui::Key::N);
        settle(&mut harness);
    }
    assert_step(&harness, 27);
    // The closing step says where to go next: every lab by name, each a link that opens it.
    assert_eq!(text(&harness, "Where to go"), "Where to go next");
    for lab in rotlab_app::state::LabKind::ALL {
        if lab != rotlab_app::state::LabKind::Tour {
            assert!(common::shows(&harness, lab.title()), "{}", lab.title());
        }
    }
    harness.get_by_label("All steps").scroll_to_me();
    settle(&mut harness);
    harness.get_by_label("All steps").click();
    settle(&mut harness);
    harness.get_by_label("4. Euler angles").scroll_to_me();
    settle(&mut harness);
    harness.get_by_label("4. Euler angles").click();
    settle(&mut harness);
    assert_step(&harness, 4);
    assert!(rotation(&harness).approx_eq(&xyz([30.0, 20.0, 40.0]), 1e-12));
}

/// Presses `key` `n` times within one frame, as a clicker pressed quickly does.
fn presses_in_one_frame(harness: &mut Harness<'_, RotlabApp>, key: egui::Key, n: usize) {
    for _ in 0..n {
        for pressed in [true, false] {
            harness.input_mut().events.push(egui::Event::Key {
                key,
                physical_key: None,
                pressed,
                repeat: false,
                modifiers: egui::Modifiers::NONE,
            });
        }
    }
    harness.run();
}

#[test]
fn presenter_keys_step_the_tour_and_no_press_is_dropped() {
    let mut harness = app("lab=tour");
    let step = |harness: &Harness<'_, RotlabApp>| text(harness, "step ");
    assert!(step(&harness).starts_with("step 1 of"));
    // A clicker's PageDown, ten quick presses in one frame: ten steps.
    presses_in_one_frame(&mut harness, egui::Key::PageDown, 10);
    assert!(
        step(&harness).starts_with("step 11 of"),
        "{}",
        step(&harness)
    );
    presses_in_one_frame(&mut harness, egui::Key::PageUp, 3);
    assert!(
        step(&harness).starts_with("step 8 of"),
        "{}",
        step(&harness)
    );
    // With no ring selected, the arrows step too; with one selected they turn it.
    presses_in_one_frame(&mut harness, egui::Key::ArrowRight, 2);
    assert!(
        step(&harness).starts_with("step 10 of"),
        "{}",
        step(&harness)
    );
    presses_in_one_frame(&mut harness, egui::Key::ArrowLeft, 1);
    assert!(
        step(&harness).starts_with("step 9 of"),
        "{}",
        step(&harness)
    );
    // N twice in one frame is two steps as well.
    presses_in_one_frame(&mut harness, egui::Key::N, 2);
    assert!(
        step(&harness).starts_with("step 11 of"),
        "{}",
        step(&harness)
    );
}

#[test]
fn every_lab_opens_paused() {
    for lab in ["interp", "spline", "compose", "euler", "2d", "tour"] {
        let mut harness = app(&format!("lab={lab}"));
        settle(&mut harness);
        assert!(
            !harness.state().animating(),
            "{lab} must start paused (Space plays)"
        );
    }
}

#[test]
fn the_tours_closing_step_opens_a_lab_by_name() {
    let mut harness = app("lab=tour");
    press_n(&mut harness, 26);
    assert_step(&harness, 27);
    harness.get_by_label("Rotations of the plane").click();
    settle(&mut harness);
    assert_eq!(
        harness.state().state.lab(),
        Some(rotlab_app::state::LabKind::TwoD)
    );
}

/// The belt and compare steps show those labs' controls under the step: the 360°/720° choice and
/// the examples with the distances.
#[test]
fn the_belt_and_compare_steps_show_their_labs_controls() {
    let mut harness = app("lab=tour");
    press_n(&mut harness, 18);
    assert_step(&harness, 19);
    assert!(common::shows(&harness, "turn the body"));
    harness
        .get_by_role_and_label(Role::RadioButton, "360°")
        .click();
    settle(&mut harness);
    assert!(common::shows(&harness, "360°: the same deformation"));
    press_n(&mut harness, 4);
    assert_step(&harness, 23);
    assert!(common::shows(&harness, "example: 340° vs 20°"));
    assert!(common::shows(&harness, "geodesic angle θ = "));
}
