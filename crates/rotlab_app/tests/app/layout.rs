//! Nothing cut off, nothing printed over something else: every text painted in a frame (widget
//! labels and the painter's labels in scenes and charts alike, read from the frame's shapes) lies
//! inside the rectangle it is clipped to (its panel, view or chart) and inside the window, and no
//! two texts overlap.
//!
//! The matrix (one window per row; the tour is stepped through in its window):
//!
//! | states | sizes (points) | theme |
//! |---|---|---|
//! | the plain page, every lab, every tour step | 1280×720, 1920×1080, 390×844 | dark |
//! | the plain page, every lab, every tour step, lecture mode | 1280×720 (914×514 points) | dark |
//! | the plain page, the interp, 2d and euler labs, the tour's first steps | 1280×720 | light |
//!
//! The windows are laid out without a GPU (`app_unrendered`): the layout and the shapes are those
//! of a rendered frame, and the module runs in a fraction of the time.

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use rotlab_app::RotlabApp;
use rotlab_app::layout_probe::Viewport;
use rotlab_app::state::LabKind;

use crate::common::{
    PaintedText, app_lecture_1280x720, app_unrendered, label_text, painted_texts, settle,
};

/// How far (points) a text may reach past its clip rectangle or into another text: antialiasing
/// and rounding, not a visible cut.
const TOLERANCE: f32 = 1.0;

/// How far outside a scrolled viewport egui's clip rectangle of its content may lie (points).
const VIEWPORT_MARGIN: f32 = 10.0;

const LAPTOP: [f32; 2] = [1280.0, 720.0];
const WIDE: [f32; 2] = [1920.0, 1080.0];
const PHONE: [f32; 2] = [390.0, 844.0];
/// 1280×720 pixels in lecture mode (1.4× zoom) are 914×514 points. The harness keeps egui's zoom
/// at 1, so lecture mode is tested in a window of that many points.
const LECTURE: [f32; 2] = [1280.0 / 1.4, 720.0 / 1.4];

/// What is wrong with the last frame's texts, one line each, prefixed with `state`.
fn problems(harness: &Harness<'_, RotlabApp>, state: &str) -> Vec<String> {
    let screen = harness.ctx.content_rect();
    let texts = painted_texts(harness);
    let viewports = rotlab_app::layout_probe::viewports(&harness.ctx);
    let mut found = Vec::new();
    let visible = |t: &PaintedText| t.rect.intersect(t.clip).intersect(screen);
    for t in &texts {
        let seen = visible(t);
        if !seen.is_positive() {
            continue; // scrolled out of its view: not painted
        }
        let cut_x = t.rect.min.x < t.clip.min.x.max(screen.min.x) - TOLERANCE
            || t.rect.max.x > t.clip.max.x.min(screen.max.x) + TOLERANCE;
        let cut_y = t.rect.min.y < t.clip.min.y.max(screen.min.y) - TOLERANCE
            || t.rect.max.y > t.clip.max.y.min(screen.max.y) + TOLERANCE;
        // Crossing a scrolled viewport's edge is scrolled, not cut.
        let scrolled = |v: &Viewport, sideways: bool| {
            let (lo, hi, clo, chi, vlo, vhi) = if sideways {
                (
                    t.rect.min.x,
                    t.rect.max.x,
                    t.clip.min.x,
                    t.clip.max.x,
                    v.rect.min.x,
                    v.rect.max.x,
                )
            } else {
                (
                    t.rect.min.y,
                    t.rect.max.y,
                    t.clip.min.y,
                    t.clip.max.y,
                    v.rect.min.y,
                    v.rect.max.y,
                )
            };
            // egui clips a scroll area's content a few points outside its viewport (and the
            // panel's margin), never more than VIEWPORT_MARGIN.
            v.rect.expand(VIEWPORT_MARGIN).contains_rect(t.clip)
                && (sideways <= v.sideways)
                && ((lo < clo && (clo - vlo).abs() <= VIEWPORT_MARGIN)
                    || (hi > chi && (chi - vhi).abs() <= VIEWPORT_MARGIN))
        };
        let cut_x = cut_x && !viewports.iter().any(|v| scrolled(v, true));
        let cut_y = cut_y && !viewports.iter().any(|v| scrolled(v, false));
        if cut_x || cut_y {
            found.push(format!(
                "{state}: {:?} cut ({}) : text {:?}, clip {:?}",
                t.text,
                if cut_x { "sideways" } else { "top/bottom" },
                t.rect,
                t.clip
            ));
        }
    }
    for (i, a) in texts.iter().enumerate() {
        let va = visible(a);
        if !va.is_positive() {
            continue;
        }
        for b in &texts[i + 1..] {
            let both = va.intersect(visible(b));
            if both.width() > TOLERANCE && both.height() > TOLERANCE {
                found.push(format!(
                    "{state}: {:?} over {:?} ({:?} / {:?})",
                    b.text, a.text, b.rect, a.rect
                ));
            }
        }
    }
    found
}

fn size_name(size: [f32; 2]) -> String {
    format!("{}×{}", size[0], size[1])
}

/// The problems of the plain page and every lab but the tour in windows of `size`.
fn labs_at(size: [f32; 2], extra: &str, labs: &[Option<LabKind>], light: bool) -> Vec<String> {
    let mut found = Vec::new();
    for lab in labs {
        let name = lab.map_or("none", LabKind::name);
        let mut harness = if size == LECTURE {
            app_lecture_1280x720(&format!("lab={name}"))
        } else {
            app_unrendered(&format!("lab={name}{extra}"), size)
        };
        if light {
            harness.state_mut().dark = false;
            settle(&mut harness);
        }
        let state = format!(
            "{name} at {}{extra}{}",
            size_name(size),
            if light { " light" } else { "" }
        );
        found.extend(problems(&harness, &state));
    }
    found
}

/// The problems of the tour's steps (all, or the first `limit`) in a window of `size`.
fn tour_at(size: [f32; 2], extra: &str, limit: usize, light: bool) -> Vec<String> {
    let mut harness = if size == LECTURE {
        app_lecture_1280x720("lab=tour")
    } else {
        app_unrendered(&format!("lab=tour{extra}"), size)
    };
    if light {
        harness.state_mut().dark = false;
        settle(&mut harness);
    }
    let mut found = Vec::new();
    let mut last = String::new();
    for _ in 0..limit {
        let step = label_text(&harness, "step ");
        if step == last {
            break;
        }
        let state = format!(
            "tour {step} at {}{extra}{}",
            size_name(size),
            if light { " light" } else { "" }
        );
        found.extend(problems(&harness, &state));
        if size == LECTURE {
            crate::common::assert_lecture_1280x720(&harness);
        }
        last = step;
        harness.key_press(egui::Key::N);
        settle(&mut harness);
    }
    assert!(last.starts_with("step "), "the tour shows its step");
    found
}

fn every_lab_but_the_tour() -> Vec<Option<LabKind>> {
    std::iter::once(None)
        .chain(
            LabKind::ALL
                .into_iter()
                .filter(|&l| l != LabKind::Tour)
                .map(Some),
        )
        .collect()
}

fn assert_none(found: &[String]) {
    assert!(
        found.is_empty(),
        "{} layout problems:\n{}",
        found.len(),
        found.join("\n")
    );
}

#[test]
fn layout_labs_laptop() {
    assert_none(&labs_at(LAPTOP, "", &every_lab_but_the_tour(), false));
}

#[test]
fn layout_labs_wide() {
    assert_none(&labs_at(WIDE, "", &every_lab_but_the_tour(), false));
}

#[test]
fn layout_labs_phone() {
    assert_none(&labs_at(PHONE, "", &every_lab_but_the_tour(), false));
}

#[test]
fn layout_labs_lecture() {
    assert_none(&labs_at(
        LAPTOP,
        "&lecture=1",
        &every_lab_but_the_tour(),
        false,
    ));
}

#[test]
fn layout_labs_light() {
    let some = [
        None,
        Some(LabKind::Interp),
        Some(LabKind::TwoD),
        Some(LabKind::Euler),
    ];
    assert_none(&labs_at(LAPTOP, "", &some, true));
}

#[test]
fn layout_tour() {
    let mut found = Vec::new();
    for size in [LAPTOP, WIDE, PHONE] {
        found.extend(tour_at(size, "", usize::MAX, false));
    }
    found.extend(tour_at(LECTURE, "&lecture=1", usize::MAX, false));
    found.extend(tour_at(LAPTOP, "", 4, true));
    assert_none(&found);
}

#[test]
fn on_a_phone_the_scene_keeps_at_least_40_percent_of_the_height() {
    for lab in every_lab_but_the_tour()
        .into_iter()
        .chain([Some(LabKind::Tour)])
    {
        let name = lab.map_or("none", LabKind::name);
        let harness = app_unrendered(&format!("lab={name}"), PHONE);
        let scene = harness.state().scene_rect();
        assert!(
            scene.height() >= 0.4 * PHONE[1],
            "{name}: the scene is {scene:?}, {:.0} % of the height",
            100.0 * scene.height() / PHONE[1]
        );
    }
}

#[test]
fn where_space_is_short_a_labs_controls_and_the_views_share_a_drawer() {
    for (fragment, size) in [("lab=interp", PHONE), ("lab=interp&lecture=1", LECTURE)] {
        let mut harness = if size == LECTURE {
            app_lecture_1280x720("lab=interp")
        } else {
            app_unrendered(fragment, size)
        };
        // The lab's controls first; the views one tab away, not a second panel.
        assert!(
            crate::common::shows(&harness, "B α"),
            "{fragment}: lab controls"
        );
        assert!(
            !crate::common::shows(&harness, "Quaternion"),
            "{fragment}: no views panel"
        );
        let open = harness.state().scene_rect();
        harness.get_by_label("Rotation views").click();
        settle(&mut harness);
        assert!(
            crate::common::shows(&harness, "Quaternion"),
            "{fragment}: the views tab"
        );
        assert!(
            !crate::common::shows(&harness, "B α"),
            "{fragment}: one tab at a time"
        );
        harness.get_by_label("Hide controls").click();
        settle(&mut harness);
        let hidden = harness.state().scene_rect();
        assert!(
            hidden.area() > open.area() * 1.3,
            "{fragment}: hiding gives the scene the room: {open:?} → {hidden:?}"
        );
        harness.get_by_label("Show controls").click();
        settle(&mut harness);
        assert!(
            crate::common::shows(&harness, "B α"),
            "{fragment}: shown again"
        );
    }
    // With room for both (1280×720 without lecture mode) they stay two panels.
    let harness = app_unrendered("lab=interp", LAPTOP);
    assert!(crate::common::shows(&harness, "B α") && crate::common::shows(&harness, "Quaternion"));
}

#[test]
fn on_a_phone_the_lock_warning_sits_by_the_sliders() {
    // The tour's gimbal-lock step, the views' tab: the warning right under the last slider, and
    // the three sliders and the warning fit in the drawer together (one scroll shows them all).
    let mut harness = app_unrendered("lab=tour", PHONE);
    for _ in 0..5 {
        harness.key_press(egui::Key::N);
        settle(&mut harness);
    }
    assert_eq!(label_text(&harness, "step "), "step 6 of 22");
    harness.get_by_label("Rotation views").click();
    settle(&mut harness);
    let slider = |name: &str| harness.get_by_role_and_label(Role::Slider, name).rect();
    let (first, last) = (slider("α"), slider("γ"));
    let warning = harness
        .get_by(|n| {
            n.label()
                .or(n.value())
                .is_some_and(|v| v.contains("gimbal lock"))
        })
        .rect();
    assert!(
        warning.min.y > last.max.y && warning.min.y - last.max.y < 40.0,
        "last slider {last:?}, warning {warning:?}"
    );
    let drawer = rotlab_app::layout_probe::viewports(&harness.ctx)
        .into_iter()
        .map(|v| v.rect)
        .find(|r| r.min.y > PHONE[1] * 0.4)
        .expect("the drawer's scrolled area");
    assert!(
        warning.max.y - first.min.y < drawer.height(),
        "sliders and warning span {} points, the drawer shows {}",
        warning.max.y - first.min.y,
        drawer.height()
    );
}

/// What a lecturer at 1280×720 in lecture mode and a student on a phone see: the tour's
/// interpolation step, and its gimbal-lock step on the views' tab.
#[test]
fn drawer_snapshots() {
    let mut results = Vec::new();
    let mut harness = crate::common::app_with_size("lab=tour&lecture=1", LAPTOP);
    for _ in 0..18 {
        harness.key_press(egui::Key::N);
        settle(&mut harness);
    }
    results.push(harness.try_snapshot("drawer_lecture_tour_interp"));
    let mut harness = crate::common::app_with_size("lab=tour", PHONE);
    for _ in 0..5 {
        harness.key_press(egui::Key::N);
        settle(&mut harness);
    }
    results.push(harness.try_snapshot("drawer_phone_tour_lock"));
    harness.get_by_label("Rotation views").click();
    settle(&mut harness);
    results.push(harness.try_snapshot("drawer_phone_tour_lock_views"));
    for result in results {
        if let Err(e) = result {
            panic!("{e}");
        }
    }
}
