//! The fragment keys that are about the app rather than the rotation: `lab`, `lecture`, `embed`,
//! `views`, `notation`, and the parts of the page that can be hidden (`panel`, `axisangle`,
//! `ghost`).

use rotlab_core::Frame;
use rotlab_core::conventions::{QuatProduct, Reading};

/// The experiments (which are the notes' and which rotlab adds: see `labs`), each opened from the
/// menu or with `&lab=NAME`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LabKind {
    /// `interp`: slerp, Euler lerp, matrix lerp and nlerp from A to B.
    Interp,
    /// `spline`: a smooth spline through keyframes.
    Spline,
    /// `compose`: S∘T versus T∘S, and the inverse.
    Compose,
    /// `apply`: T(v) and the quaternion conjugation step by step.
    Apply,
    /// `infer`: the rotation that best maps vector pairs (Wahba's problem).
    Infer,
    /// `euler`: intrinsic versus extrinsic, played one elementary rotation at a time.
    Euler,
    /// `2d`: rotations of the plane as angles, 2×2 matrices and unit complex numbers.
    TwoD,
    /// `tour`: a guided sequence of presets for a lecture.
    Tour,
    /// `sphere`: the quaternion sphere S³ (the w ≥ 0 ball, stereographic) and the double cover.
    Sphere,
    /// `ball`: the rotation-vector ball (the exponential map) and the Euler coordinate surfaces.
    Ball,
    /// `compare`: two rotations, the rotations between them and their distances.
    Compare,
    /// `spin`: constant angular velocity in the world and body frames.
    Spin,
    /// `belt`: the belt trick (720° untwists, 360° does not).
    Belt,
    /// `notes`: the notes' hand computations, section by section, on the current rotation.
    Notes,
    /// `series`: a recorded orientation time series (or the device's own orientation) replayed.
    Series,
}

impl LabKind {
    /// Every lab, in menu order.
    pub const ALL: [LabKind; 15] = [
        LabKind::Interp,
        LabKind::Spline,
        LabKind::Compose,
        LabKind::Apply,
        LabKind::Infer,
        LabKind::Euler,
        LabKind::TwoD,
        LabKind::Sphere,
        LabKind::Ball,
        LabKind::Compare,
        LabKind::Spin,
        LabKind::Belt,
        LabKind::Series,
        LabKind::Tour,
        LabKind::Notes,
    ];

    /// The name used in `&lab=NAME` and `rotlab.state().lab`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            LabKind::Interp => "interp",
            LabKind::Spline => "spline",
            LabKind::Compose => "compose",
            LabKind::Apply => "apply",
            LabKind::Infer => "infer",
            LabKind::Euler => "euler",
            LabKind::TwoD => "2d",
            LabKind::Tour => "tour",
            LabKind::Sphere => "sphere",
            LabKind::Ball => "ball",
            LabKind::Compare => "compare",
            LabKind::Spin => "spin",
            LabKind::Belt => "belt",
            LabKind::Notes => "notes",
            LabKind::Series => "series",
        }
    }

    /// What the menu calls it, in words (the URL keeps [`Self::name`]).
    #[must_use]
    pub fn title(self) -> &'static str {
        match self {
            LabKind::Interp => "Interpolating from A to B",
            LabKind::Spline => "A smooth path through keyframes",
            LabKind::Compose => "Composing two rotations",
            LabKind::Apply => "Rotating a vector",
            LabKind::Infer => "Finding a rotation from vectors",
            LabKind::Euler => "Euler angles, one turn at a time",
            LabKind::TwoD => "Rotations of the plane",
            LabKind::Tour => "The guided tour",
            LabKind::Sphere => "The quaternion sphere (double cover)",
            LabKind::Ball => "The ball of rotation vectors",
            LabKind::Compare => "How far apart are two rotations?",
            LabKind::Spin => "Angular velocity",
            LabKind::Belt => "The belt trick (720° is nothing)",
            LabKind::Notes => "The notes, worked by hand",
            LabKind::Series => "Recorded orientation data",
        }
    }

    /// The lab called `name`, if any.
    #[must_use]
    pub fn parse(name: &str) -> Option<LabKind> {
        LabKind::ALL.into_iter().find(|l| l.name() == name)
    }
}

/// What an embedded page (`&embed=…`) shows: the scene alone or the scene and one view.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EmbedMode {
    /// `embed=1`: the scene only.
    SceneOnly,
    /// `embed=matrix`: the scene and the matrix.
    Matrix,
    /// `embed=euler`: the scene and the Euler angles.
    Euler,
    /// `embed=quaternion`: the scene and the quaternion.
    Quaternion,
}

impl EmbedMode {
    const ALL: [EmbedMode; 4] = [
        EmbedMode::SceneOnly,
        EmbedMode::Matrix,
        EmbedMode::Euler,
        EmbedMode::Quaternion,
    ];

    /// The value used in `&embed=…`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            EmbedMode::SceneOnly => "1",
            EmbedMode::Matrix => "matrix",
            EmbedMode::Euler => "euler",
            EmbedMode::Quaternion => "quaternion",
        }
    }
}

/// How the panel names things (`&notation=notes`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Notation {
    /// rotlab's: Rx(α) for the elementary turns, θ for the rotation angle and θ/2 for the
    /// quaternion's half-angle (so it never collides with the Euler α), q* for the conjugate,
    /// degrees.
    #[default]
    Rotlab,
    /// The notes' own: `X_α`, the half-angle α with the rotation angle 2α, q⁻¹, radians.
    Notes,
}

impl Notation {
    /// The value used in `&notation=…`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Notation::Rotlab => "rotlab",
            Notation::Notes => "notes",
        }
    }

    fn parse(value: &str) -> Result<Notation, String> {
        [Notation::Rotlab, Notation::Notes]
            .into_iter()
            .find(|n| n.name() == value)
            .ok_or_else(|| format!("notation: expected notes or rotlab, got '{}'", clip(value)))
    }
}

/// A value a fragment sets, possibly to "off" (`Setting(None)`).
#[derive(Debug)]
pub(super) struct Setting<T>(pub Option<T>);

/// The app keys of one fragment, parsed and checked before anything is applied.
/// `None` means "not mentioned".
#[derive(Debug, Default)]
pub(super) struct FragmentOptions {
    pub lab: Option<Setting<LabKind>>,
    pub lecture: Option<bool>,
    pub embed: Option<Setting<EmbedMode>>,
    pub views: Option<PanelViews>,
    /// `panel=0|1`, `axisangle=0|1`, `ghost=0|1`, in the order given.
    pub parts: Vec<(Part, bool)>,
    /// `colors=safe|usual|auto` (`Setting(None)`: auto).
    pub colors: Option<Setting<Colors>>,
    pub notation: Option<Notation>,
    pub frame: Option<Frame>,
    pub reading: Option<Reading>,
    pub quat: Option<QuatProduct>,
    /// `t=SECONDS`: the series lab's scrubber (seconds from the first row).
    pub t: Option<f64>,
}

impl FragmentOptions {
    pub fn parse(pairs: &[(String, String)]) -> Result<Self, String> {
        let mut options = FragmentOptions::default();
        for (key, value) in pairs {
            match key.as_str() {
                "lab" => {
                    options.lab = Some(Setting(match value.as_str() {
                        "" | "none" => None,
                        name => Some(LabKind::parse(name).ok_or_else(|| {
                            let names: Vec<&str> = LabKind::ALL.iter().map(|l| l.name()).collect();
                            format!(
                                "lab: unknown lab '{}' (one of {})",
                                clip(name),
                                names.join(", ")
                            )
                        })?),
                    }));
                }
                "lecture" => options.lecture = Some(on_off("lecture", value)?),
                "embed" => {
                    options.embed = Some(Setting(match value.as_str() {
                        "0" => None,
                        "scene" => Some(EmbedMode::SceneOnly),
                        v => Some(
                            EmbedMode::ALL
                                .into_iter()
                                .find(|m| m.name() == v)
                                .ok_or_else(|| {
                                    format!(
                                        "embed: expected 1, matrix, euler or quaternion, got '{}'",
                                        clip(v)
                                    )
                                })?,
                        ),
                    }));
                }
                "views" => options.views = Some(PanelViews::parse(value)?),
                "notation" => options.notation = Some(Notation::parse(value)?),
                "frame" => {
                    options.frame = Some(Frame::parse(value).map_err(|_| {
                        format!(
                            "frame: expected ros, ned, gl, unity, unreal or blender, got '{}'",
                            clip(value)
                        )
                    })?);
                }
                "reading" => {
                    options.reading = Some(Reading::parse(value).map_err(|_| {
                        format!("reading: expected active or passive, got '{}'", clip(value))
                    })?);
                }
                "quat" => {
                    options.quat = Some(QuatProduct::parse(value).map_err(|_| {
                        format!("quat: expected hamilton or jpl, got '{}'", clip(value))
                    })?);
                }
                "t" => {
                    options.t = Some(
                        value
                            .parse::<f64>()
                            .ok()
                            .filter(|t| t.is_finite() && *t >= 0.0)
                            .ok_or_else(|| {
                                format!(
                                    "t: expected a time in seconds (a number ≥ 0), got '{}'",
                                    clip(value)
                                )
                            })?,
                    );
                }
                "colors" => {
                    options.colors = Some(Setting(match value.as_str() {
                        "auto" => None,
                        "safe" => Some(Colors::Safe),
                        "usual" => Some(Colors::Usual),
                        other => {
                            return Err(format!(
                                "colors: expected safe, usual or auto, got '{}'",
                                clip(other)
                            ));
                        }
                    }));
                }
                other => {
                    let Some(part) = Part::ALL.into_iter().find(|p| p.key() == other) else {
                        return Err(format!(
                            "unknown key '{}' (expected q, m, euler, axis and angle, conv, lab, lecture, embed, views, notation, frame, reading, quat, t, panel, axisangle, ghost or colors)",
                            clip(other)
                        ));
                    };
                    options.parts.push((part, on_off(other, value)?));
                }
            }
        }
        Ok(options)
    }
}

/// The colours of the axes and the angles (`&colors=safe|usual`; without the key: the safe ones
/// in lecture mode, the usual ones otherwise).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Colors {
    /// `usual`: red, green and blue.
    Usual,
    /// `safe`: Okabe and Ito's colour-blind-safe orange, bluish green and sky blue, and dashed
    /// rings for the second and third angles.
    Safe,
}

impl Colors {
    /// The value in `&colors=…` and `rotlab.state().colors`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Colors::Usual => "usual",
            Colors::Safe => "safe",
        }
    }
}

/// `1`/`0` (also `true`/`false`, `on`/`off`) of the key `key`.
fn on_off(key: &str, value: &str) -> Result<bool, String> {
    match value {
        "1" | "true" | "on" => Ok(true),
        "0" | "false" | "off" => Ok(false),
        other => Err(format!("{key}: expected 1 or 0, got '{}'", clip(other))),
    }
}

/// A part of the page that a lecturer, or a page embedding rotlab, can hide: `&panel=0` frees
/// the panel's space for the scene, `&axisangle=0` and `&ghost=0` take the rotation axis with its
/// angle arc and the ghost of the unrotated body out of the scene. All are shown by default.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Part {
    /// `panel`: the left panel of views (H, or the top bar's "Panel" button).
    Panel,
    /// `axisangle`: the rotation axis u and the arc of the angle θ in the scene.
    AxisAngle,
    /// `ghost`: the faint unrotated body in the scene.
    Ghost,
}

impl Part {
    /// Every part, in the fragment's order.
    pub const ALL: [Part; 3] = [Part::Panel, Part::AxisAngle, Part::Ghost];

    /// The fragment key (and the field of `rotlab.state().shown`).
    #[must_use]
    pub fn key(self) -> &'static str {
        match self {
            Part::Panel => "panel",
            Part::AxisAngle => "axisangle",
            Part::Ghost => "ghost",
        }
    }

    /// What it is, in words (the Views menu).
    #[must_use]
    pub fn what(self) -> &'static str {
        match self {
            Part::Panel => "the panel (H)",
            Part::AxisAngle => "rotation axis and angle arc (scene)",
            Part::Ghost => "ghost of the unrotated body (scene)",
        }
    }

    pub(super) fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

/// User text quoted in a message, cut to a readable length.
fn clip(s: &str) -> String {
    const MAX: usize = 40;
    if s.chars().count() <= MAX {
        s.to_owned()
    } else {
        format!("{}…", s.chars().take(MAX).collect::<String>())
    }
}

/// A view of the panel that a lecturer can show or hide (`&views=euler,quaternion`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PanelView {
    /// `euler`: the Euler angles with the convention picker and the gimbal-lock meter.
    Euler,
    /// `quaternion`: w, x, y, z, the polar form and −q.
    Quaternion,
    /// `matrix`: the rotation matrix.
    Matrix,
    /// `axis-angle`: axis and angle.
    AxisAngle,
    /// `rotation-vector`: the rotation vector θ·u.
    RotationVector,
    /// `paste`: the paste box.
    Paste,
    /// `copy`: "copy as" for other libraries.
    Copy,
    /// `world`: the frame preset, the active/passive reading, the quaternion convention and the
    /// numbers as that world writes them.
    World,
}

impl PanelView {
    /// Every view, top to bottom.
    pub const ALL: [PanelView; 8] = [
        PanelView::Euler,
        PanelView::Quaternion,
        PanelView::Matrix,
        PanelView::AxisAngle,
        PanelView::RotationVector,
        PanelView::Paste,
        PanelView::Copy,
        PanelView::World,
    ];

    /// The name used in `&views=…` and `rotlab.state().views`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            PanelView::Euler => "euler",
            PanelView::Quaternion => "quaternion",
            PanelView::Matrix => "matrix",
            PanelView::AxisAngle => "axis-angle",
            PanelView::RotationVector => "rotation-vector",
            PanelView::Paste => "paste",
            PanelView::Copy => "copy",
            PanelView::World => "world",
        }
    }

    fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

/// The set of panel views shown (all by default).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PanelViews(u8);

impl PanelViews {
    /// Every view shown.
    pub const ALL: PanelViews = PanelViews(0b1111_1111);

    /// Whether `view` is shown.
    #[must_use]
    pub fn contains(self, view: PanelView) -> bool {
        self.0 & view.bit() != 0
    }

    /// This set with `view` shown (`on`) or hidden.
    #[must_use]
    pub fn with(self, view: PanelView, on: bool) -> PanelViews {
        if on {
            PanelViews(self.0 | view.bit())
        } else {
            PanelViews(self.0 & !view.bit())
        }
    }

    /// The names of the shown views, top to bottom.
    #[must_use]
    pub fn names(self) -> Vec<&'static str> {
        PanelView::ALL
            .into_iter()
            .filter(|v| self.contains(*v))
            .map(PanelView::name)
            .collect()
    }

    /// Parses `euler,quaternion` (also `all` and `none`).
    fn parse(list: &str) -> Result<PanelViews, String> {
        match list {
            "all" => return Ok(PanelViews::ALL),
            "none" | "" => return Ok(PanelViews(0)),
            _ => {}
        }
        list.split(',').try_fold(PanelViews(0), |set, name| {
            PanelView::ALL
                .into_iter()
                .find(|v| v.name() == name.trim())
                .map(|v| set.with(v, true))
                .ok_or_else(|| {
                    format!(
                        "views: unknown view '{}' (use all, none, or a list of {})",
                        clip(name),
                        PanelViews::ALL.names().join(", ")
                    )
                })
        })
    }
}

impl Default for PanelViews {
    fn default() -> Self {
        PanelViews::ALL
    }
}
