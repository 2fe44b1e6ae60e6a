//! Contrast measured on rendered frames: every text of the panel against the pixels around it,
//! in the dark and the light theme and in lecture mode, as a student's screen shows it.
//!
//! The text's own colour is taken where its glyphs are fully covered: the pixel of its rectangle
//! that differs most from the background (the rectangle's most common colour). Small type is
//! anti-aliased, so that pixel can only be nearer the background than the text's colour: the
//! measured ratio is a lower bound of the real one.

use egui_kittest::Harness;
use rotlab_app::RotlabApp;
use rotlab_app::palette::contrast_ratio;

use crate::common::{app, painted_texts, settle};

/// WCAG 2.x AA for body text.
const AA: f32 = 4.5;

/// The worst texts (ratio, text) of the left panel in the frame last rendered.
fn panel_contrasts(harness: &mut Harness<'_, RotlabApp>) -> Vec<(f32, String)> {
    let image = harness.render().expect("rendered");
    let ppp = harness.ctx.pixels_per_point();
    let panel = harness
        .ctx
        .content_rect()
        .with_max_x(330.0)
        .with_min_y(30.0);
    let mut out = Vec::new();
    for t in painted_texts(harness) {
        let rect = t.rect.intersect(t.clip);
        if !panel.contains_rect(rect) || rect.width() < 4.0 || rect.height() < 6.0 {
            continue;
        }
        // Pixels of the rectangle (inside the window, so non-negative and within the image).
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "a point inside the window, in pixels"
        )]
        let px = |v: f32| (v * ppp).max(0.0) as u32;
        let (x0, y0) = (px(rect.min.x), px(rect.min.y));
        let (x1, y1) = (
            px(rect.max.x).min(image.width()),
            px(rect.max.y).min(image.height()),
        );
        let mut counts = std::collections::HashMap::<[u8; 3], usize>::new();
        for y in y0..y1 {
            for x in x0..x1 {
                let p = image.get_pixel(x, y).0;
                *counts.entry([p[0], p[1], p[2]]).or_default() += 1;
            }
        }
        let Some((&bg, _)) = counts.iter().max_by_key(|&(c, n)| (*n, *c)) else {
            continue;
        };
        let rgb = |c: [u8; 3]| egui::Color32::from_rgb(c[0], c[1], c[2]);
        let best = counts
            .keys()
            .map(|&c| contrast_ratio(rgb(c), rgb(bg)))
            .fold(1.0_f32, f32::max);
        out.push((best, t.text));
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

fn assert_readable(name: &str, harness: &mut Harness<'_, RotlabApp>) {
    let found = panel_contrasts(harness);
    assert!(
        found.len() > 20,
        "{name}: only {} texts measured",
        found.len()
    );
    let low: Vec<_> = found.iter().filter(|(r, _)| *r < AA).collect();
    assert!(
        low.is_empty(),
        "{name}: texts below {AA}:1 (measured on the frame): {low:?}"
    );
}

#[test]
fn every_panel_text_reads_at_4_5_to_1_on_the_rendered_frame() {
    let mut dark = app("euler=xyz,30,20,10");
    assert_readable("dark", &mut dark);
    let mut light = app("euler=xyz,30,20,10");
    light.state_mut().dark = false;
    settle(&mut light);
    assert_readable("light", &mut light);
    // The warnings: near the lock and at it, in both themes.
    for (name, fragment) in [
        ("near the lock", "euler=xyz,30,89.5,10&colors=safe"),
        ("at the lock", "euler=xyz,30,90,10"),
    ] {
        for dark in [true, false] {
            let mut harness = app(fragment);
            harness.state_mut().dark = dark;
            settle(&mut harness);
            assert_readable(&format!("{name}, dark {dark}"), &mut harness);
        }
    }
}
