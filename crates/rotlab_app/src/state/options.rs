//! The fragment keys that are about the app rather than the rotation: `lab`, `lecture`, `embed`.

/// The experiments of the notes, each opened from the menu or with `&lab=NAME`.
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
}

impl LabKind {
    /// Every lab, in menu order.
    pub const ALL: [LabKind; 8] = [
        LabKind::Interp,
        LabKind::Spline,
        LabKind::Compose,
        LabKind::Apply,
        LabKind::Infer,
        LabKind::Euler,
        LabKind::TwoD,
        LabKind::Tour,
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
                "lecture" => {
                    options.lecture = Some(match value.as_str() {
                        "1" | "true" | "on" => true,
                        "0" | "false" | "off" => false,
                        other => {
                            return Err(format!("lecture: expected 1 or 0, got '{}'", clip(other)));
                        }
                    });
                }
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
                other => {
                    return Err(format!(
                        "unknown key '{}' (expected q, m, euler, axis and angle, conv, lab, lecture or embed)",
                        clip(other)
                    ));
                }
            }
        }
        Ok(options)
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
