//! The panel driven by label (AccessKit), in the whole app: every view edits the one rotation and
//! the others follow; bad input is explained and changes nothing.

use crate::common;

use common::{app_with_size, field, shows, slider, wxyz};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use rotlab_app::RotlabApp;
use rotlab_app::ui::convention_choice_label;
use rotlab_core::{EulerConvention, Rotation};

/// Tall enough for every view at once: the panel lays out only the sections on screen
/// (`hidden_sections_are_laid_out_once_scrolled_into_view` scrolls a real-size window).
const TALL: [f32; 2] = [1280.0, 2400.0];

fn app_with(fragment: Option<&str>) -> Harness<'static, RotlabApp> {
    app_with_size(fragment.unwrap_or(""), TALL)
}

fn app() -> Harness<'static, RotlabApp> {
    app_with(None)
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a - b).abs() <= tol, "{what}: {a} vs {b}");
}

#[test]
fn panel_every_widget_is_named() {
    let harness = app_with(Some("euler=xyz,30,89.5,10"));
    let unnamed: Vec<String> = harness
        .unnamed_widgets()
        .into_iter()
        // The top bar (y < 40) is not the panel's.
        .filter(|w| {
            w.split_once("y0: ")
                .and_then(|(_, rest)| rest.split(',').next())
                .and_then(|y| y.parse::<f64>().ok())
                .is_none_or(|y| y >= 40.0)
        })
        .collect();
    assert!(
        unnamed.is_empty(),
        "unnamed widgets in the panel: {unnamed:#?}"
    );
}

#[test]
fn panel_euler_slider_moves_the_quaternion() {
    let mut harness = app();
    harness
        .get_by_role_and_label(Role::Slider, "α")
        .set_value_accesskit(30.0);
    harness.run();
    let h = 15f64.to_radians();
    let q = wxyz(&harness);
    for (got, want) in q.iter().zip([h.cos(), h.sin(), 0.0, 0.0]) {
        close(*got, want, 1e-12, "state q");
    }
    // The quaternion view followed: its fields show the same numbers.
    close(field(&harness, "w"), h.cos(), 1e-12, "w field");
    close(field(&harness, "x"), h.sin(), 1e-12, "x field");
    close(field(&harness, "y"), 0.0, 1e-12, "y field");
    // So did the matrix and the axis-angle view.
    close(
        field(&harness, "m22"),
        30f64.to_radians().cos(),
        1e-12,
        "m22",
    );
    close(field(&harness, "angle"), 30.0, 1e-9, "angle");
    close(field(&harness, "axis x"), 1.0, 1e-12, "axis x");
    assert!(harness.state().state_json().contains("\"seq\":\"xyz\""));
}

#[test]
fn panel_non_orthogonal_matrix_is_explained_and_changes_nothing() {
    let mut harness = app_with(Some("euler=xyz,30,0,0"));
    let before = wxyz(&harness);
    harness.get_by_label("m11").set_value_accesskit(2.0);
    harness.run();
    assert_eq!(
        wxyz(&harness),
        before,
        "an invalid matrix must not change the rotation"
    );
    assert!(shows(&harness, "Not a rotation matrix"));
    assert!(shows(&harness, "Orthogonality error ‖MᵀM − I‖ = 3.000000"));
    assert!(shows(&harness, "det M = 2.000000"));
    // The typed cell keeps the user's number, the quaternion did not move.
    close(field(&harness, "m11"), 2.0, 0.0, "m11 kept");
    close(field(&harness, "w"), before[0], 0.0, "w unchanged");
    // Snap: the nearest rotation to diag(2, 1, 1)·R is R, one unit away.
    harness
        .get_by_label("Snap to nearest rotation")
        .click_accesskit();
    harness.run();
    let after = Rotation::from_quat_wxyz(wxyz(&harness)).expect("unit");
    let want = Rotation::from_quat_wxyz(before).expect("unit");
    assert!(after.approx_eq(&want, 1e-9), "{after:?}");
    assert!(shows(&harness, "Snapped to the nearest rotation"));
    assert!(shows(&harness, "1.000000 away"));
    assert!(!shows(&harness, "Not a rotation matrix"));
}

#[test]
fn panel_reflection_is_named_and_discarded() {
    let mut harness = app();
    harness.get_by_label("m33").set_value_accesskit(-1.0);
    harness.run();
    assert_eq!(wxyz(&harness), [1.0, 0.0, 0.0, 0.0]);
    assert!(shows(&harness, "det M = -1.000000"));
    assert!(shows(&harness, "reflection"));
    harness
        .get_by_label("Discard typed matrix")
        .click_accesskit();
    harness.run();
    assert!(!shows(&harness, "reflection"));
    close(
        field(&harness, "m33"),
        1.0,
        0.0,
        "m33 back to the rotation's",
    );
}

#[test]
fn panel_minus_q_keeps_the_matrix() {
    let mut harness = app_with(Some("euler=xyz,30,20,10"));
    let before = wxyz(&harness);
    let matrix = harness.state().state.world_from_body().to_matrix();
    let angles = [
        slider(&harness, "α"),
        slider(&harness, "β"),
        slider(&harness, "γ"),
    ];
    harness.get_by_label("−q").click_accesskit();
    harness.run();
    let after = wxyz(&harness);
    assert_eq!(
        after,
        before.map(|c| -c),
        "−q stores the negated quaternion"
    );
    assert_eq!(harness.state().state.world_from_body().to_matrix(), matrix);
    close(field(&harness, "w"), -before[0], 0.0, "w field flipped");
    close(
        field(&harness, "m12"),
        matrix.row(0).y,
        0.0,
        "m12 unchanged",
    );
    let angles_after = [
        slider(&harness, "α"),
        slider(&harness, "β"),
        slider(&harness, "γ"),
    ];
    for (a, b) in angles.iter().zip(angles_after) {
        close(*a, b, 1e-9, "Euler angle after −q");
    }
    assert!(shows(&harness, "same rotation"));
}

#[test]
fn panel_switching_convention_expresses_the_same_rotation_anew() {
    let mut harness = app_with(Some("euler=xyz,30,20,10"));
    let before = wxyz(&harness);
    let zyx = EulerConvention::parse("ZYX").expect("valid");
    harness.get_by_label("Euler convention").click_accesskit();
    harness.run();
    harness
        .get_by_label(&convention_choice_label(zyx))
        .click_accesskit();
    harness.run();
    assert_eq!(harness.state().state.convention(), zyx);
    assert_eq!(wxyz(&harness), before, "the rotation does not change");
    let want = harness
        .state()
        .state
        .world_from_body()
        .to_euler(zyx)
        .angles
        .map(f64::to_degrees);
    close(slider(&harness, "α"), want[0], 1e-6, "α in ZYX");
    close(slider(&harness, "β"), want[1], 1e-6, "β in ZYX");
    close(slider(&harness, "γ"), want[2], 1e-6, "γ in ZYX");
    // Intrinsic ZYX is extrinsic xyz read backwards: α and γ swap places.
    close(want[0], 10.0, 1e-9, "ZYX α");
    close(want[2], 30.0, 1e-9, "ZYX γ");
    assert!(shows(&harness, &zyx.formula()));
    assert!(harness.state().state_json().contains("\"seq\":\"ZYX\""));

    // The extrinsic switch keeps the letters.
    harness.get_by_label("extrinsic").click_accesskit();
    harness.run();
    assert_eq!(harness.state().state.convention().name(), "zyx");
    assert_eq!(wxyz(&harness), before);
}

#[test]
fn panel_proper_euler_has_its_own_range() {
    let mut harness = app_with(Some("euler=zxz,10,0.5,20"));
    assert!(shows(&harness, "Proper Euler angles"));
    assert!(
        shows(&harness, "Near gimbal lock"),
        "β = 0.5° is within 1° of the lock at 0°"
    );
    harness
        .get_by_role_and_label(Role::Slider, "β")
        .set_value_accesskit(-30.0);
    harness.run();
    close(
        slider(&harness, "β"),
        0.0,
        0.0,
        "β is clamped to [0°, 180°]",
    );
}

#[test]
fn panel_beta_dragged_to_90_warns_and_the_sliders_do_not_jump() {
    let mut harness = app();
    harness
        .get_by_role_and_label(Role::Slider, "α")
        .set_value_accesskit(20.0);
    harness.run();
    harness
        .get_by_role_and_label(Role::Slider, "γ")
        .set_value_accesskit(10.0);
    harness.run();
    assert!(!shows(&harness, "Gimbal lock:"));

    // Drag β with the pointer, past the right end of its rail.
    let rect = harness.get_by_role_and_label(Role::Slider, "β").rect();
    let start = rect.center();
    common::press(&mut harness, start);
    for i in 1..=8 {
        common::move_to(
            &mut harness,
            start + egui::vec2(i as f32 * rect.width() / 8.0 + 5.0, 0.0),
        );
    }
    // Mid-drag, at the lock: β = 90°, and α and γ are still the user's 20° and 10°.
    close(slider(&harness, "β"), 90.0, 1e-9, "β");
    close(slider(&harness, "α"), 20.0, 0.0, "α did not jump");
    close(slider(&harness, "γ"), 10.0, 0.0, "γ did not jump");
    assert!(shows(&harness, "Gimbal lock: β ="));
    assert!(shows(&harness, "only γ − α is determined"));
    assert!(harness.state().state_json().contains("\"locked\":true"));
    common::release(&mut harness, start + egui::vec2(rect.width() + 5.0, 0.0));
    // After the drag, too, the numbers stay while they still describe the rotation.
    close(slider(&harness, "α"), 20.0, 0.0, "α after the drag");
    close(slider(&harness, "γ"), 10.0, 0.0, "γ after the drag");
    let want = Rotation::from_euler(
        EulerConvention::NOTES_XYZ,
        [20f64, 90.0, 10.0].map(f64::to_radians),
    )
    .expect("finite");
    assert!(common::rotation(&harness).approx_eq(&want, 1e-12));
}

#[test]
fn panel_gimbal_meter_is_graded() {
    let harness = app_with(Some("euler=xyz,0,80,0"));
    assert!(shows(&harness, "gimbal lock 10.00° away"));
    assert!(shows(&harness, "Approaching gimbal lock"));
    assert!(!shows(&harness, "Gimbal lock: β ="));
    // 0.01°/|cos 80°| = 0.0576°.
    assert!(shows(
        &harness,
        "can move α and γ by up to 0.058° each (0.01°/|cos β|)"
    ));
    let harness = app_with(Some("euler=xyz,0,30,0"));
    assert!(shows(&harness, "gimbal lock 60.00° away"));
    assert!(!shows(&harness, "Approaching gimbal lock"));
}

/// The notes (§5): "when cos β is nonzero but close to zero, numerical procedures to determine α
/// and γ are imprecise"; only at β = ±π/2 does "only γ ± α matter". Within 1° of the lock, but
/// not at it, the panel says the angles are unique but ill-conditioned, with the number.
#[test]
fn panel_near_lock_says_ill_conditioned_not_locked() {
    let harness = app_with(Some("euler=xyz,20,89.5,10"));
    assert!(shows(
        &harness,
        "Near gimbal lock: β = 89.500°, 0.500° from the lock at β = 90°"
    ));
    assert!(shows(
        &harness,
        "α and γ are still unique, but ill-conditioned"
    ));
    // 0.01°/|cos 89.5°| = 1.1459°.
    assert!(shows(
        &harness,
        "can move α and γ by up to 1.146° each (0.01°/|cos β|)"
    ));
    assert!(!shows(&harness, "Gimbal lock: β ="));
    assert!(!shows(&harness, "only γ − α is determined"));
    assert!(!shows(&harness, "body has lost"));
    assert!(harness.state().state_json().contains("\"locked\":true"));
    // Proper Euler angles: the number is 0.01°/|sin β|.
    let harness = app_with(Some("euler=zxz,0,179.5,0"));
    assert!(shows(
        &harness,
        "can move α and γ by up to 1.146° each (0.01°/|sin β|)"
    ));
    assert!(!shows(&harness, "only α + γ is determined"));
    assert!(!shows(&harness, "only γ − α is determined"));
    // At the core's exact lock (a quarter turn about y) the panel says what is determined.
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let harness = app_with(Some(&format!("q={s},0,{s},0")));
    assert!(shows(
        &harness,
        "Gimbal lock: β = 90°, the lock itself: only γ − α is determined"
    ));
    assert!(shows(
        &harness,
        "the angles lose a degree of freedom, not the body"
    ));
}

#[test]
fn panel_radians_toggle() {
    let mut harness = app_with(Some("euler=xyz,90,0,0"));
    harness.get_by_label("radians").click_accesskit();
    harness.run();
    close(
        slider(&harness, "α"),
        std::f64::consts::FRAC_PI_2,
        1e-6,
        "α in radians",
    );
    harness
        .get_by_role_and_label(Role::Slider, "α")
        .set_value_accesskit(std::f64::consts::PI / 6.0);
    harness.run();
    let want = Rotation::from_euler(
        EulerConvention::NOTES_XYZ,
        [std::f64::consts::PI / 6.0, 0.0, 0.0],
    )
    .expect("finite");
    assert!(common::rotation(&harness).approx_eq(&want, 1e-6));
    harness.get_by_label("degrees").click_accesskit();
    harness.run();
    close(slider(&harness, "α"), 30.0, 1e-4, "α back in degrees");
}

#[test]
fn panel_quaternion_fields_normalise_with_a_notice() {
    let mut harness = app();
    harness.get_by_label("x").set_value_accesskit(1.0);
    harness.run();
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let q = wxyz(&harness);
    close(q[0], s, 1e-15, "w");
    close(q[1], s, 1e-15, "x");
    assert!(shows(&harness, "|q| = 1.414214, not 1"));
    // The matrix followed: a quarter turn about x.
    close(field(&harness, "m23"), -1.0, 1e-12, "m23");
    // A zero quaternion is refused at the field.
    let mut harness = app();
    harness.get_by_label("w").set_value_accesskit(0.0);
    harness.run();
    assert_eq!(wxyz(&harness), [1.0, 0.0, 0.0, 0.0]);
    assert!(shows(&harness, "zero quaternion has no direction"));
}

/// Scalar first or last (issue 20: "scalar first/last in every view"): the quaternion view's order
/// switch puts w last, each field still edits its own component, and the world view follows.
#[test]
fn panel_quaternion_order_scalar_last() {
    let mut harness = app_with(Some("axis=0,0,1&angle=90"));
    let top = |h: &Harness<'_, RotlabApp>, name: &str| {
        h.get_by_role_and_label(Role::SpinButton, name).rect().top()
    };
    assert!(
        top(&harness, "w") < top(&harness, "x"),
        "scalar first by default"
    );
    // The quaternion view's switch (the paste box further down has one of its own).
    harness
        .query_all_by_role_and_label(Role::Button, "x y z w")
        .next()
        .expect("the order switch")
        .click();
    harness.run();
    assert!(top(&harness, "z") < top(&harness, "w"), "w is shown last");
    assert!(top(&harness, "x") < top(&harness, "y"));
    // The field labelled w still edits the scalar part: w = 0 is a half turn about z.
    harness
        .get_by_role_and_label(Role::SpinButton, "w")
        .set_value_accesskit(0.0);
    harness.run();
    let q = wxyz(&harness);
    close(q[0], 0.0, 1e-15, "w");
    close(q[3], 1.0, 1e-15, "z");
}

#[test]
fn panel_polar_form_shows_half_angle() {
    let harness = app_with(Some("axis=0,0,1&angle=90"));
    assert!(shows(&harness, "θ/2 = 45.0000° (half-angle)"));
    assert!(shows(&harness, "θ = 90.0000° (rotation angle)"));
}

/// The notes (§7): "−(cos α + u sin α) = cos(α + π) + u sin(α + π)", and "negating both α and u
/// leaves the quaternion unchanged", so −q is also cos(π − α) + (−u) sin(π − α). The panel
/// writes the notes' half-angle α as θ/2 (α is also the first Euler angle).
#[test]
fn panel_minus_q_is_read_both_ways() {
    let mut harness = app_with(Some("axis=0,0,1&angle=90"));
    harness.get_by_label("−q").click_accesskit();
    harness.run();
    assert!(shows(&harness, "half-angle θ/2 + π = 225.0000° about u"));
    assert!(shows(&harness, "180° − θ/2 = 135.0000° about −u"));
    // The polar form of the stored −q is the second reading.
    assert!(shows(&harness, "θ/2 = 135.0000° (half-angle)"));
    assert!(shows(
        &harness,
        "−q is half-angle θ/2 + π about u (the notes' form) or π − θ/2 about −u"
    ));
}

/// The notes (§7): "If |b| = 0, then α = 0 and it doesn't matter what u is". That holds for
/// q = 1; for q = −1 the polar form has α = π, and the panel says why.
#[test]
fn panel_polar_form_of_minus_one_explains_pi() {
    let harness = app_with(Some("q=-1,0,0,0"));
    assert_eq!(wxyz(&harness), [-1.0, 0.0, 0.0, 0.0]);
    assert!(shows(&harness, "θ/2 = 180.0000° (half-angle)"));
    assert!(shows(
        &harness,
        "q = −1: |b| = 0, yet θ/2 = 180.0000°, not 0"
    ));
    let harness = app_with(Some("q=1,0,0,0"));
    assert!(shows(&harness, "θ/2 = 0.0000° (half-angle)"));
    assert!(!shows(&harness, "yet θ/2 = 180"));
}

#[test]
fn panel_axis_angle_and_rotation_vector_edit() {
    let mut harness = app();
    // The identity's axis is x; a zero axis is refused at the field.
    harness.get_by_label("axis x").set_value_accesskit(0.0);
    harness.run();
    assert!(shows(&harness, "zero axis has no direction"));
    assert_eq!(wxyz(&harness), [1.0, 0.0, 0.0, 0.0]);

    harness.get_by_label("angle").set_value_accesskit(90.0);
    harness.run();
    harness.get_by_label("axis z").set_value_accesskit(1.0);
    harness.run();
    assert!(shows(
        &harness,
        "normalised to u = (0.707107, 0.000000, 0.707107)"
    ));
    harness.get_by_label("axis x").set_value_accesskit(0.0);
    harness.run();
    let want = Rotation::from_quat_wxyz([1.0, 0.0, 0.0, 1.0]).expect("nonzero");
    assert!(
        harness
            .state()
            .state
            .world_from_body()
            .approx_eq(&want, 1e-12),
        "{:?}",
        wxyz(&harness)
    );
    close(
        field(&harness, "rotation vector z"),
        std::f64::consts::FRAC_PI_2,
        1e-12,
        "θu z",
    );

    harness
        .get_by_label("rotation vector z")
        .set_value_accesskit(std::f64::consts::PI);
    harness.run();
    let half_turn = Rotation::from_quat_wxyz([0.0, 0.0, 0.0, 1.0]).expect("nonzero");
    assert!(common::rotation(&harness).approx_eq(&half_turn, 1e-12));
    close(field(&harness, "angle"), 180.0, 1e-9, "angle follows");
}

/// Issue 20 item 7: "Enter applies". A real key press in the focused box, not the button.
#[test]
fn panel_paste_box_enter_applies() {
    let mut harness = app();
    let s = "0.7071067811865476";
    harness.get_by_label("paste box").focus();
    harness.run();
    harness
        .get_by_label("paste box")
        .type_text(&format!("{s} 0 0 {s}"));
    harness.run();
    assert_eq!(
        wxyz(&harness),
        [1.0, 0.0, 0.0, 0.0],
        "typing alone applies nothing"
    );
    harness.key_press(egui::Key::Enter);
    harness.run();
    let q = wxyz(&harness);
    close(q[0], std::f64::consts::FRAC_1_SQRT_2, 1e-15, "w");
    close(q[3], std::f64::consts::FRAC_1_SQRT_2, 1e-15, "z");
    // Enter was the apply, not a new line in the box.
    let text = harness
        .get_by_label("paste box")
        .value()
        .unwrap_or_default();
    assert!(text.starts_with(s) && !text.contains('\n'), "{text:?}");
}

#[test]
fn panel_paste_box_reads_what_the_core_parses() {
    let mut harness = app();
    let s = "0.7071067811865476";
    // Scalar last: (x, y, z, w) = (0, 0, s, s) is a quarter turn about z.
    // The paste box's own order switch (the quaternion view above has one too).
    harness
        .query_all_by_label("x y z w")
        .last()
        .expect("the paste box's order switch")
        .click_accesskit();
    harness.run();
    harness
        .get_by_label("paste box")
        .set_text_value_accesskit(&format!("[0, 0, {s}, {s}]"));
    harness.run();
    assert!(shows(&harness, "4 numbers: a quaternion (x, y, z, w)"));
    harness.get_by_label("Apply pasted").click_accesskit();
    harness.run();
    let q = wxyz(&harness);
    close(q[0], std::f64::consts::FRAC_1_SQRT_2, 1e-15, "w");
    close(q[3], std::f64::consts::FRAC_1_SQRT_2, 1e-15, "z");

    harness
        .get_by_label("paste box")
        .set_text_value_accesskit("0 0 3.141592653589793");
    harness.run();
    assert!(shows(&harness, "rotation vector"));

    harness
        .get_by_label("paste box")
        .set_text_value_accesskit("1, 2");
    harness.run();
    assert!(shows(&harness, "got 2"));
    assert!(harness.query_by_label("Apply pasted").is_none());

    harness
        .get_by_label("paste box")
        .set_text_value_accesskit("np.array([[1, 0, 0], [0, 1, 0], [0, 0, -1]])");
    harness.run();
    assert!(shows(&harness, "reflection"));
    harness
        .get_by_label("Open in the matrix editor")
        .click_accesskit();
    harness.run();
    assert!(shows(&harness, "det M = -1.000000"));
    close(q[3], wxyz(&harness)[3], 0.0, "the rotation stays");

    harness
        .get_by_label("paste box")
        .set_text_value_accesskit("euler=ZYX,30,0,0");
    harness.run();
    harness.get_by_label("Apply pasted").click_accesskit();
    harness.run();
    assert_eq!(harness.state().state.convention().name(), "ZYX");
    let want = Rotation::from_euler(
        EulerConvention::parse("ZYX").expect("valid"),
        [30f64.to_radians(), 0.0, 0.0],
    )
    .expect("finite");
    assert!(common::rotation(&harness).approx_eq(&want, 1e-12));
}

#[test]
fn panel_copy_as_puts_code_on_the_clipboard() {
    let mut harness = app_with(Some("q=0.5,0.5,-0.5,0.5"));
    harness.get_by_label("Copy SciPy").click_accesskit();
    harness.step();
    let copied: Vec<String> = harness
        .output()
        .platform_output
        .commands
        .iter()
        .filter_map(|c| match c {
            egui::OutputCommand::CopyText(t) => Some(t.clone()),
            _ => None,
        })
        .collect();
    assert!(
        copied
            .iter()
            .any(|t| t.contains("Rotation.from_quat([0.5, -0.5, 0.5, 0.5])")),
        "{copied:?}"
    );
    harness.run();
    assert!(shows(&harness, "Copied as SciPy"));
    assert!(shows(&harness, "DQuat::from_xyzw(0.5, -0.5, 0.5, 0.5)"));
    assert!(shows(&harness, "\\begin{pmatrix}"));
}

#[test]
fn panel_undo_redo_and_reset() {
    let mut harness = app();
    harness
        .get_by_role_and_label(Role::Slider, "α")
        .set_value_accesskit(30.0);
    harness.run();
    let turned = wxyz(&harness);
    assert_ne!(turned, [1.0, 0.0, 0.0, 0.0]);

    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run();
    assert_eq!(wxyz(&harness), [1.0, 0.0, 0.0, 0.0]);
    close(slider(&harness, "α"), 0.0, 0.0, "α follows undo");
    harness.key_press_modifiers(
        egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
        egui::Key::Z,
    );
    harness.run();
    assert_eq!(wxyz(&harness), turned);
    close(slider(&harness, "α"), 30.0, 1e-9, "α follows redo");

    harness.get_by_label("Undo").click_accesskit();
    harness.run();
    assert_eq!(wxyz(&harness), [1.0, 0.0, 0.0, 0.0]);
    harness.get_by_label("Redo").click_accesskit();
    harness.run();
    assert_eq!(wxyz(&harness), turned);
    harness.get_by_label("Reset").click_accesskit();
    harness.run();
    assert_eq!(wxyz(&harness), [1.0, 0.0, 0.0, 0.0]);
    close(field(&harness, "w"), 1.0, 0.0, "w after reset");
}

#[test]
fn panel_embed_shows_one_view() {
    let harness = app_with(Some("euler=xyz,30,0,0&embed=matrix"));
    assert!(harness.query_by_label("m11").is_some());
    assert!(harness.query_by_role_and_label(Role::Slider, "α").is_none());
    let harness = app_with(Some("euler=xyz,30,0,0&embed=euler"));
    assert!(harness.query_by_role_and_label(Role::Slider, "α").is_some());
    assert!(harness.query_by_label("m11").is_none());
}

#[test]
fn hidden_sections_are_laid_out_once_scrolled_into_view() {
    let mut harness = Harness::builder()
        .with_size([1280.0, 720.0])
        .with_accessibility_check(false)
        .wgpu()
        .build_eframe(|cc| RotlabApp::new(cc, Some("axis=0,0,1&angle=90")));
    harness.run();
    // Below the fold the axis-and-angle view is only reserved space; the Euler sliders are there.
    assert!(harness.query_by_label("axis x").is_none());
    assert!(harness.query_by_role_and_label(Role::Slider, "α").is_some());

    // Scroll the panel down until the sliders are gone: now the view is laid out and editable.
    harness.hover_at(egui::pos2(150.0, 400.0));
    for _ in 0..40 {
        if harness.query_by_role_and_label(Role::Slider, "α").is_none() {
            break;
        }
        harness.event(egui::Event::MouseWheel {
            unit: egui::MouseWheelUnit::Point,
            delta: egui::vec2(0.0, -60.0),
            phase: egui::TouchPhase::Move,
            source: egui::MouseWheelSource::Unknown,
            modifiers: egui::Modifiers::NONE,
        });
        harness.run_steps(5);
    }
    assert!(harness.query_by_role_and_label(Role::Slider, "α").is_none());
    assert!(harness.query_by_label("axis z").is_some());
    close(field(&harness, "axis z"), 1.0, 1e-15, "axis z");
    harness.get_by_label("angle").set_value_accesskit(30.0);
    harness.run();
    close(
        harness.state().state.world_from_body().wxyz()[3],
        (15f64).to_radians().sin(),
        1e-15,
        "z",
    );
}
