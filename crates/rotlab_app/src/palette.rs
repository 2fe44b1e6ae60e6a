//! Every colour rotlab draws with: the scene's, the panel's and the labs', and the sRGB/linear
//! conversions between the two encodings they come in.
//!
//! Scene colours are sRGB hex (`0xRRGGBB`), as a designer picks them and as the labels are
//! painted; the GPU shades in linear space, so meshes get [`rgba`] of them. The panel and the
//! labs paint with egui's `Color32`, which is sRGB too. Below scene, ui and labs: it imports
//! nothing of the app.

use egui::Color32;

// The scene.

/// Background colour of the viewport, sRGB (dark neutral, good on a projector).
pub const BACKGROUND_SRGB: [f32; 3] = [0.106, 0.114, 0.129];
/// [`BACKGROUND_SRGB`] in 8 bits, for a lab's 2D view that stands in for the scene.
pub const BACKGROUND: Color32 = color32_from_srgb(BACKGROUND_SRGB);

/// Colours of the three Euler angles (sRGB hex): their gimbal rings, labels and sliders.
pub const ANGLE_HEX: [u32; 3] = [0xe8_575a, 0x5c_b85c, 0x4a_90d9];
/// [`ANGLE_HEX`] as **sRGB** components in 0..1, so a panel can colour its sliders the same:
/// `egui::Rgba::from_srgba_unmultiplied` or `Color32::from_rgb((c * 255.0) as u8, ..)`.
pub const ANGLE_COLORS: [[f32; 3]; 3] = [
    srgb_from_hex(ANGLE_HEX[0]),
    srgb_from_hex(ANGLE_HEX[1]),
    srgb_from_hex(ANGLE_HEX[2]),
];
/// Colours of the x, y, z body axes (sRGB hex): red, green, blue.
pub const AXIS_HEX: [u32; 3] = [0xf0_4a4a, 0x4c_c44c, 0x4a_86f0];

/// The colour-blind-safe colours of the axes and of the angles (the first, second and third, as
/// x, y, z): orange, bluish green and sky blue of Okabe and Ito's palette ("Color Universal
/// Design", <https://jfly.uni-koeln.de/color/>), which keep the red-green-blue order of the usual
/// colours and stay apart under deuteranopia and protanopia (see the tests: CIE ΔE of at least 40
/// between any two, where the usual red and green are 5 apart for a deuteranope). The rings of
/// the second and third angles are also dashed, so no hue is needed to tell them apart.
pub const SAFE_HEX: [u32; 3] = [0xe6_9f00, 0x00_9e73, 0x56_b4e9];

/// The colours of the three angles (rings, labels) and of the body axes x, y, z: the usual ones,
/// or the colour-blind-safe ones ([`SAFE_HEX`]).
#[must_use]
pub fn angle_hex(safe: bool) -> [u32; 3] {
    if safe { SAFE_HEX } else { ANGLE_HEX }
}

/// See [`angle_hex`].
#[must_use]
pub fn axis_hex(safe: bool) -> [u32; 3] {
    if safe { SAFE_HEX } else { AXIS_HEX }
}

/// The colours are the colour-blind-safe ones in this context (set by the app every frame from
/// `&colors=` and lecture mode; read where a widget or a scene paints).
#[must_use]
pub fn is_safe(ctx: &egui::Context) -> bool {
    ctx.data(|d| d.get_temp::<bool>(safe_id()).unwrap_or(false))
}

/// Sets what [`is_safe`] answers.
pub fn set_safe(ctx: &egui::Context, safe: bool) {
    if is_safe(ctx) != safe {
        ctx.data_mut(|d| d.insert_temp(safe_id(), safe));
    }
}

fn safe_id() -> egui::Id {
    egui::Id::unique("rotlab colour-blind-safe colours")
}
/// Paler versions for the fixed world axes.
pub const WORLD_AXIS_HEX: [u32; 3] = [0xb0_7878, 0x78_a878, 0x78_94c0];
/// The ground grid's minor and major lines.
pub const GRID_MINOR_HEX: u32 = 0x30_353d;
pub const GRID_MAJOR_HEX: u32 = 0x42_4953;
/// The rotation axis and its angle arc.
pub const ROTATION_AXIS_HEX: u32 = 0xf2_d16b;
/// The probe vector v and its image T(v).
pub const PROBE_HEX: u32 = 0x6f_d6e8;
pub const IMAGE_HEX: u32 = 0xff_9a3d;
/// The lost axis near gimbal lock.
pub const LOST_AXIS_HEX: u32 = 0xff_5fd2;
/// The shadow under a scene label, so it reads over any part.
pub const LABEL_SHADOW: Color32 = Color32::from_black_alpha(200);

/// What the scene's world looks like in a theme: the background, the ground grid, the fixed
/// world axes and the shadow under labels. The body, the rings and the overlays keep their
/// colours in both themes (they name the axes and angles everywhere in the page).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneTheme {
    /// The background (sRGB components, 0..1).
    pub background_srgb: [f32; 3],
    /// The ground grid's minor and major lines (sRGB hex).
    pub grid_minor_hex: u32,
    pub grid_major_hex: u32,
    /// The fixed world axes x, y, z (sRGB hex).
    pub world_axis_hex: [u32; 3],
    /// The shadow (a halo) under a label.
    pub label_shadow: Color32,
}

impl SceneTheme {
    /// The dark theme (the default): a dark neutral ground, good on a projector.
    pub const DARK: SceneTheme = SceneTheme {
        background_srgb: BACKGROUND_SRGB,
        grid_minor_hex: GRID_MINOR_HEX,
        grid_major_hex: GRID_MAJOR_HEX,
        world_axis_hex: WORLD_AXIS_HEX,
        label_shadow: LABEL_SHADOW,
    };

    /// The light theme: a pale ground a little darker than egui's light panels, a grey grid,
    /// world axes dark enough to read on it, and a light halo under labels.
    pub const LIGHT: SceneTheme = SceneTheme {
        background_srgb: [0.905, 0.913, 0.925],
        grid_minor_hex: 0xcf_d3d9,
        grid_major_hex: 0xb4_bac3,
        world_axis_hex: [0xa3_3c3c, 0x3c_7f3c, 0x3c_5ea3],
        label_shadow: Color32::from_rgba_premultiplied(220, 220, 220, 220),
    };

    /// The fixed world axes x, y, z: this theme's, or in the colour-blind-safe colours made as
    /// pale (dark theme) or dark (light theme) as this theme's are.
    #[must_use]
    pub fn world_axis_hex(&self, safe: bool) -> [u32; 3] {
        if !safe {
            return self.world_axis_hex;
        }
        let light_page = self.label_shadow != LABEL_SHADOW;
        SAFE_HEX.map(|hex| {
            let shade = |c: u32| {
                if light_page {
                    c * 7 / 10
                } else {
                    c * 55 / 100 + 77
                }
            };
            let [r, g, b] = [(hex >> 16) & 0xff, (hex >> 8) & 0xff, hex & 0xff].map(shade);
            (r << 16) | (g << 8) | b
        })
    }

    /// The theme of a scene on a light (`true`) or dark page.
    #[must_use]
    pub fn of(light: bool) -> &'static SceneTheme {
        if light { &Self::LIGHT } else { &Self::DARK }
    }
}

/// A lab's colour made readable on the light theme's scene and charts: neutral greys turn into
/// their opposite (a light title becomes a dark one, a dark chart fill a light one), other
/// colours are darkened to keep their hue. Unchanged on the dark theme.
#[must_use]
pub fn on_theme(color: Color32, light: bool) -> Color32 {
    if !light {
        return color;
    }
    let [r, g, b, a] = color.to_srgba_unmultiplied();
    if r == g && g == b {
        Color32::from_rgba_unmultiplied(255 - r, 255 - g, 255 - b, a)
    } else {
        let dark = |c: u8| (u16::from(c) * 5 / 8) as u8;
        Color32::from_rgba_unmultiplied(dark(r), dark(g), dark(b), a)
    }
}

/// Colour of model faces whose material is missing or unnamed (linear RGB, light grey).
pub const MODEL_DEFAULT_LINEAR: [f32; 3] = [0.6, 0.6, 0.6];
/// The box drawn when the aircraft model cannot be read (linear RGB): an orange nose (+x), a
/// light top, grey elsewhere, so its orientation still shows.
pub const FALLBACK_NOSE_LINEAR: [f32; 3] = [1.0, 0.25, 0.01];
pub const FALLBACK_TOP_LINEAR: [f32; 3] = [0.8, 0.8, 0.8];
pub const FALLBACK_SIDE_LINEAR: [f32; 3] = [0.5, 0.52, 0.55];

// The panel.

/// The scene's body axes x, y, z ([`AXIS_HEX`]) for egui: the panel writes the matrix's columns
/// in them on a dark background, where they keep a contrast of 4.7:1 or more against egui's
/// panel fill (grey 27).
pub const AXIS: [Color32; 3] = [
    color32_from_hex(AXIS_HEX[0]),
    color32_from_hex(AXIS_HEX[1]),
    color32_from_hex(AXIS_HEX[2]),
];
/// [`AXIS`] darkened for a light background: on egui's light panel fill (grey 248) the scene's
/// own colours reach only 2.1–3.4:1, these 4.9–7.2:1.
pub const AXIS_ON_LIGHT: [Color32; 3] = [
    Color32::from_rgb(180, 30, 30),
    Color32::from_rgb(30, 125, 40),
    Color32::from_rgb(30, 70, 200),
];
/// The gimbal meter's bar: amber near a lock, green away from it (at the lock it takes the
/// theme's error colour).
pub const GIMBAL_NEAR: Color32 = Color32::from_rgb(230, 160, 30);
pub const GIMBAL_CLEAR: Color32 = Color32::from_rgb(60, 160, 80);

/// The gimbal meter's fill, under the bar's text in the theme's text colour: dark fills under the
/// dark theme's light text and light fills under the light theme's dark text, each at least
/// 4.5:1 against it (the bright [`GIMBAL_NEAR`] and [`GIMBAL_CLEAR`] measured 2.4:1 under the
/// dark theme's text on the rendered frame).
#[must_use]
pub fn gimbal_bar_fill(near: bool, dark: bool) -> Color32 {
    match (near, dark) {
        (true, true) => Color32::from_rgb(110, 62, 0),
        (false, true) => Color32::from_rgb(20, 85, 35),
        (true, false) => Color32::from_rgb(245, 200, 120),
        (false, false) => Color32::from_rgb(140, 210, 150),
    }
}

// The labs.

/// Colours of the compared methods / paths (sRGB). The first two are the scene's rotation axis
/// and probe colours, so a lab's first path matches what the scene draws.
pub const LAB_PATHS: [Color32; 4] = [
    color32_from_hex(ROTATION_AXIS_HEX),
    color32_from_hex(PROBE_HEX),
    Color32::from_rgb(255, 120, 150),
    Color32::from_rgb(160, 230, 120),
];

/// The labs' neutral tones, by what they mark (all on the dark scene and chart backgrounds).
/// A view's title and a chart's title.
pub const LAB_TITLE: Color32 = Color32::from_gray(220);
/// The Euler lab's title, a little brighter over its busier view.
pub const LAB_TITLE_BRIGHT: Color32 = Color32::from_gray(230);
/// A caption or a chart's cursor line.
pub const LAB_CAPTION: Color32 = Color32::from_gray(200);
/// A path drawn for comparison (slerp under the other methods, piecewise slerp under the spline).
pub const LAB_REFERENCE: Color32 = Color32::from_gray(150);
/// The start and end points of a path, and the keyframes.
pub const LAB_MARK: Color32 = Color32::WHITE;
/// The outline of a marked point.
pub const LAB_MARK_OUTLINE: Color32 = Color32::BLACK;
/// A chart's background, axes, and secondary text.
pub const CHART_FILL: Color32 = Color32::from_gray(22);
pub const CHART_AXIS: Color32 = Color32::from_gray(110);
pub const CHART_TEXT: Color32 = Color32::from_gray(170);
/// The 2D lab's grid, axes, labels, unit circle and the identity's marker.
pub const PLANE_GRID: Color32 = Color32::from_gray(50);
pub const PLANE_AXIS: Color32 = Color32::from_gray(140);
pub const PLANE_LABEL: Color32 = Color32::from_gray(180);
pub const PLANE_CIRCLE: Color32 = Color32::from_gray(120);
pub const PLANE_IDENTITY: Color32 = Color32::from_gray(90);

// The panel's text: at least 4.5:1 against its background in both themes (WCAG 2.x AA for body
// text), the secondary ("weak") text included. egui's own weak text is its text at 60 % alpha:
// 2.7:1 on the dark panel, 2.9:1 on the light one.

/// Text, and secondary text, on the dark theme's panel (egui's grey 27): 9.3:1 and 5.1:1.
pub const TEXT_ON_DARK: Color32 = Color32::from_gray(190);
pub const WEAK_TEXT_ON_DARK: Color32 = Color32::from_gray(140);
/// Text, and secondary text, on the light theme's panel (egui's grey 248): 10.4:1 and 5.2:1.
pub const TEXT_ON_LIGHT: Color32 = Color32::from_gray(60);
pub const WEAK_TEXT_ON_LIGHT: Color32 = Color32::from_gray(105);
/// The warnings' red (gimbal lock, bad input) on each theme's panel: 5.6:1 and 6.2:1.
pub const ERROR_ON_DARK: Color32 = Color32::from_rgb(255, 90, 90);
pub const ERROR_ON_LIGHT: Color32 = Color32::from_rgb(190, 0, 0);

/// The relative luminance of an sRGB colour (WCAG 2.x), 0 for black to 1 for white.
#[must_use]
pub fn relative_luminance(c: Color32) -> f32 {
    let [r, g, b, _] = c.to_srgba_unmultiplied();
    let lin = |v: u8| linear_from_srgb(f32::from(v) / 255.0);
    0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b)
}

/// The contrast ratio of two colours (WCAG 2.x): 1 (none) to 21 (black on white).
#[must_use]
pub fn contrast_ratio(a: Color32, b: Color32) -> f32 {
    let (la, lb) = (relative_luminance(a), relative_luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

/// The space labs (sphere, ball, compare, spin, belt), on the dark background.
/// A ball's outline and its faint great circles.
pub const SPACE_BALL_OUTLINE: Color32 = Color32::from_gray(150);
pub const SPACE_BALL_CIRCLE: Color32 = Color32::from_gray(70);
/// The current rotation's point, and `−q` where it is a different point (stereographic).
pub const SPACE_CURRENT: Color32 = Color32::from_rgb(255, 255, 255);
pub const SPACE_NEGATED: Color32 = Color32::from_rgb(255, 95, 210);
/// A 360° turn (its lift ends at −q) and a 720° turn (back at q).
pub const SPACE_TURN_360: Color32 = Color32::from_rgb(255, 150, 60);
pub const SPACE_TURN_720: Color32 = Color32::from_rgb(110, 220, 150);
/// The spline's path in the sphere lab.
pub const SPACE_SPLINE: Color32 = Color32::from_rgb(190, 150, 255);
/// World ω, body `ω_b`, and the rotation vector's rate dφ/dt.
pub const SPACE_OMEGA: Color32 = color32_from_hex(ROTATION_AXIS_HEX);
pub const SPACE_OMEGA_BODY: Color32 = color32_from_hex(PROBE_HEX);
pub const SPACE_PHI_RATE: Color32 = Color32::from_rgb(255, 120, 150);
/// The Euler angles' colours ([`ANGLE_HEX`]) for the labs' painters.
pub const ANGLE_LAB: [Color32; 3] = [
    color32_from_hex(ANGLE_HEX[0]),
    color32_from_hex(ANGLE_HEX[1]),
    color32_from_hex(ANGLE_HEX[2]),
];
/// The belt: its two faces (so a twist shows as a change of colour) and the wall.
pub const BELT_FRONT: Color32 = Color32::from_rgb(235, 150, 60);
pub const BELT_BACK: Color32 = Color32::from_rgb(70, 150, 210);
pub const BELT_WALL: Color32 = Color32::from_rgb(90, 94, 104);

// The panel in lecture mode: text at full contrast.

/// Lecture mode's text on the dark theme, and on the light one.
pub const LECTURE_TEXT_ON_DARK: Color32 = Color32::WHITE;
pub const LECTURE_TEXT_ON_LIGHT: Color32 = Color32::BLACK;

// Conversions.

/// sRGB components (0..1) of a hex colour `0xRRGGBB`.
#[must_use]
pub const fn srgb_from_hex(hex: u32) -> [f32; 3] {
    [
        ((hex >> 16) & 0xff) as f32 / 255.0,
        ((hex >> 8) & 0xff) as f32 / 255.0,
        (hex & 0xff) as f32 / 255.0,
    ]
}

/// egui's colour of a hex colour `0xRRGGBB` (both sRGB, opaque).
#[must_use]
pub const fn color32_from_hex(hex: u32) -> Color32 {
    Color32::from_rgb((hex >> 16) as u8, (hex >> 8) as u8, hex as u8)
}

/// egui's colour of sRGB components in 0..1, rounded to the nearest 8-bit value.
#[expect(
    clippy::cast_sign_loss,
    reason = "components in 0..1 round into 0..=255"
)]
const fn color32_from_srgb([r, g, b]: [f32; 3]) -> Color32 {
    Color32::from_rgb(
        (r * 255.0 + 0.5) as u8,
        (g * 255.0 + 0.5) as u8,
        (b * 255.0 + 0.5) as u8,
    )
}

/// Converts one sRGB component (0..1) to linear.
#[must_use]
pub fn linear_from_srgb(c: f32) -> f32 {
    if c <= 0.040_45 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// Linear RGBA from an sRGB hex colour and an alpha.
#[must_use]
pub fn rgba(hex: u32, alpha: f32) -> [f32; 4] {
    let [r, g, b] = srgb_from_hex(hex).map(linear_from_srgb);
    [r, g, b, alpha]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Machado, Oliveira and Fernandes (2009), "A Physiologically-based Model for Simulation of
    /// Color Vision Deficiency", severity 1.0, on linear RGB.
    const DEUTERANOPIA: [[f32; 3]; 3] = [
        [0.367_322, 0.860_646, -0.227_968],
        [0.280_085, 0.672_501, 0.047_413],
        [-0.011_820, 0.042_940, 0.968_881],
    ];
    const PROTANOPIA: [[f32; 3]; 3] = [
        [0.152_286, 1.052_583, -0.204_868],
        [0.114_503, 0.786_281, 0.099_216],
        [-0.003_882, -0.048_116, 1.051_998],
    ];
    const NORMAL: [[f32; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

    /// CIE L*a*b* (D65) of a hex colour as seen with `vision`.
    fn lab_seen(hex: u32, vision: &[[f32; 3]; 3]) -> [f32; 3] {
        let linear = srgb_from_hex(hex).map(linear_from_srgb);
        let seen = vision.map(|row| {
            (row[0] * linear[0] + row[1] * linear[1] + row[2] * linear[2]).clamp(0.0, 1.0)
        });
        let [r, g, b] = seen;
        let x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.950_47;
        let y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
        let z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.088_83;
        let f = |t: f32| {
            if t > 0.008_856 {
                t.cbrt()
            } else {
                7.787 * t + 16.0 / 116.0
            }
        };
        [
            116.0 * f(y) - 16.0,
            500.0 * (f(x) - f(y)),
            200.0 * (f(y) - f(z)),
        ]
    }

    /// The least CIE76 ΔE between any two of `colours` as seen with `vision`.
    fn least_delta_e(colours: [u32; 3], vision: &[[f32; 3]; 3]) -> f32 {
        let labs = colours.map(|c| lab_seen(c, vision));
        let d = |a: [f32; 3], b: [f32; 3]| {
            ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
        };
        d(labs[0], labs[1])
            .min(d(labs[0], labs[2]))
            .min(d(labs[1], labs[2]))
    }

    /// The safe colours stay at least ΔE 40 apart for a deuteranope and a protanope (simulated),
    /// where the usual red and green of the angles come within ΔE 10 for a deuteranope.
    #[test]
    fn the_safe_colours_stay_apart_under_deuteranopia_and_protanopia() {
        for (name, vision) in [
            ("normal", &NORMAL),
            ("deuteranopia", &DEUTERANOPIA),
            ("protanopia", &PROTANOPIA),
        ] {
            let safe = least_delta_e(SAFE_HEX, vision);
            assert!(
                safe >= 40.0,
                "{name}: the safe colours are only ΔE {safe:.1} apart"
            );
        }
        let usual = least_delta_e(ANGLE_HEX, &DEUTERANOPIA);
        assert!(
            usual < 10.0,
            "the usual angle colours under deuteranopia: ΔE {usual:.1}"
        );
        let axes = least_delta_e(AXIS_HEX, &DEUTERANOPIA);
        assert!(
            axes < 10.0,
            "the usual axis colours under deuteranopia: ΔE {axes:.1}"
        );
    }

    /// The safe colours on the dark scene keep a readable contrast (labels are drawn in them).
    #[test]
    fn the_safe_colours_read_on_the_dark_background() {
        for hex in SAFE_HEX {
            let ratio = contrast_ratio(color32_from_hex(hex), BACKGROUND);
            assert!(ratio >= 4.5, "{hex:06x}: {ratio:.2}:1");
        }
    }

    /// The gimbal bar's text reads on its fill in every theme, lecture mode's included.
    #[test]
    fn the_gimbal_bar_text_reads_on_its_fill() {
        for near in [false, true] {
            for (dark, texts) in [
                (true, [TEXT_ON_DARK, LECTURE_TEXT_ON_DARK]),
                (false, [TEXT_ON_LIGHT, LECTURE_TEXT_ON_LIGHT]),
            ] {
                for text in texts {
                    let ratio = contrast_ratio(text, gimbal_bar_fill(near, dark));
                    assert!(ratio >= 4.5, "near {near}, dark {dark}: {ratio:.2}:1");
                }
            }
        }
    }

    #[test]
    fn the_8_bit_forms_are_the_colours_they_stand_for() {
        assert_eq!(BACKGROUND, Color32::from_rgb(27, 29, 33));
        assert_eq!(LAB_PATHS[0], Color32::from_rgb(242, 209, 107));
        assert_eq!(ANGLE_COLORS[0], [232.0 / 255.0, 87.0 / 255.0, 90.0 / 255.0]);
    }
}
