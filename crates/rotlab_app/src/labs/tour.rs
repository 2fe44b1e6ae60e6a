//! `lab=tour`: a guided sequence of presets for a 50-minute lecture. It follows the notes for
//! matrices, the plane, Euler angles and gimbal lock, order matters, quaternions and the double
//! cover, and applying a rotation; intrinsic vs extrinsic, interpolation, keyframes and inference
//! are rotlab's additions (the notes only pose interpolation and inference as questions). The
//! notes' worked examples are steps of their own (M_{π/6} on (1, 0), Z(π/2) on (0, 1, 0), u = x
//! with α = π/4), and so are the `notes` lab's sections where the lecture reaches them.
//!
//! Each step sets the main rotation and convention with one [`Preset`] (one edit, one undo entry,
//! applied in the frame the step is chosen) and either lets the ordinary scene show it or opens
//! another lab's view inside the tour. Steps given by Euler angles show exactly those angles.

use rotlab_core::{Axis, DVec3, EulerConvention, Rotation};

use super::common::math;
use super::notes::Section;
use crate::state::{Edit, GivenEuler, LabKind, Preset, Target};

/// What a step sets in the lab it shows, besides the main rotation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Setup {
    /// Nothing.
    None,
    /// The 2D lab's θ (degrees) and v.
    Plane { theta_degrees: f64, v: [f64; 2] },
    /// The apply lab's v.
    Apply { v: [f64; 3] },
    /// The notes lab's section.
    Notes(Section),
}

/// What the central area shows during a step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TourView {
    /// The ordinary scene of the main rotation.
    Scene,
    /// Another lab's view (with that lab's own settings).
    Lab(LabKind),
}

/// One step of the tour.
struct Step {
    title: &'static str,
    /// Two to four sentences, in proportional type (no glyphs the default fonts lack).
    text: &'static str,
    /// A formula in monospace (may be empty).
    formula: &'static str,
    /// The Euler convention, as `SciPy` names it.
    convention: &'static str,
    rotation: fn() -> Target,
    view: TourView,
    setup: Setup,
}

/// Angles in the notes' x-y-z convention, shown as given.
fn degrees_xyz(degrees: [f64; 3]) -> Target {
    Target::Euler(GivenEuler {
        convention: EulerConvention::NOTES_XYZ,
        degrees,
    })
}

fn axis_degrees(axis: DVec3, degrees: f64) -> Target {
    Target::Rotation(
        Rotation::from_axis_angle(axis, degrees.to_radians()).unwrap_or(Rotation::IDENTITY),
    )
}

/// The notes' example of a 3×3 special orthogonal matrix (section 3), which they say was built
/// from "some convenient Euler angles": it is Rx(30°)·Rz(60°), intrinsic XYZ (30°, 0°, 60°)
/// (the core's `notes_example_matrix_is_intrinsic_xyz_30_0_60` checks it against the rows as
/// printed), so the panel shows exactly those angles.
fn notes_matrix() -> Target {
    Target::Euler(GivenEuler {
        convention: EulerConvention::parse("XYZ").unwrap_or(EulerConvention::NOTES_XYZ),
        degrees: [30.0, 0.0, 60.0],
    })
}

const STEPS: [Step; 22] = [
    Step {
        title: "One rotation, every view",
        text: "rotlab shows one rotation at a time: as a 3×3 matrix, as three Euler angles and \
               as a unit quaternion, beside a body that turns with it. Edit any view and the \
               others follow. Rotations are active and act on column vectors.",
        formula: "v' = R v",
        convention: "xyz",
        rotation: || degrees_xyz([20.0, -15.0, 35.0]),
        view: TourView::Scene,
        setup: Setup::None,
    },
    Step {
        title: "Rotations as matrices",
        text: "A rotation is a special orthogonal matrix: its columns are the images of x, y \
               and z, they are orthonormal, and its determinant is 1. This is the notes' example \
               matrix, built, they say, from \"some convenient Euler angles\": it is intrinsic \
               X-Y′-Z″ (30°, 0°, 60°), Rx(30°)·Rz(60°), so every entry is a product of sines and \
               cosines of 30° and 60° (halves and quarters of 1 and √3); in the notes' own x-y-z \
               convention its angles would be (16.10°, −25.66°, 56.31°). Composing rotations \
               multiplies their matrices; the inverse is the transpose.",
        formula: "R^T R = I,  det R = 1,  R⁻¹ = R^T",
        convention: "XYZ",
        rotation: notes_matrix,
        view: TourView::Scene,
        setup: Setup::None,
    },
    Step {
        title: "Rotations of the plane",
        text: "In 2D a rotation is one angle θ: the matrix with columns (cos θ, sin θ) and \
               (−sin θ, cos θ), or the unit complex number e^(iθ) acting by multiplication. \
               This is the notes' example: M_π/6 takes v = (1, 0) to (√3/2, 1/2) ≈ (0.87, 0.5). \
               Composing adds the angles, so rotations of the plane commute; the r slider goes \
               off the unit circle, where r·e^(iθ) scales as well as turns. Play (or Space) runs it.",
        formula: "e^(iφ) e^(iθ) = e^(i(φ+θ))",
        convention: "xyz",
        rotation: || Target::Rotation(Rotation::elementary(Axis::Z, 30.0_f64.to_radians())),
        view: TourView::Lab(LabKind::TwoD),
        setup: Setup::Plane {
            theta_degrees: 30.0,
            v: [1.0, 0.0],
        },
    },
    Step {
        title: "Euler angles",
        text: "The notes' x-y-z rotation turns about the fixed x axis by α, then about y by β, \
               then about z by γ; the matrices multiply in reverse order because the vector is \
               on the right. Every rotation has such angles (the gimbal rings show them), but \
               you cannot simply add or negate them to compose or invert.",
        formula: "xyz: R = Rz(γ)·Ry(β)·Rx(α)",
        convention: "xyz",
        rotation: || degrees_xyz([30.0, 20.0, 40.0]),
        view: TourView::Scene,
        setup: Setup::None,
    },
    Step {
        title: "Three degrees of freedom",
        text: "Why three angles? Orient a frame a, b, c: the tip of a can go anywhere on the \
               unit sphere (two degrees of freedom); b must be perpendicular to a, so it lies on \
               a circle (one more); then c is fixed by the right-hand rule (none). Three in all, \
               as the notes count them, and as many as the Euler angles.",
        formula: "2 (where a goes) + 1 (b on a circle) + 0 (c) = 3",
        convention: "xyz",
        rotation: || degrees_xyz([-25.0, 30.0, 50.0]),
        view: TourView::Scene,
        setup: Setup::None,
    },
    Step {
        title: "Gimbal lock",
        text: "At β = 90° the entry m31 = −sin β is −1: the outer and inner gimbal rings line \
               up and the rotation depends only on γ − α. The angles lose a degree of \
               freedom, not the body, like longitude at the poles; just short of 90° they are \
               unique but imprecise. Drag α in the panel: the body turns as changing γ the \
               other way would.",
        formula: "β = 90°: R depends on γ − α only",
        convention: "xyz",
        rotation: || degrees_xyz([30.0, 90.0, 20.0]),
        view: TourView::Scene,
        setup: Setup::None,
    },
    Step {
        title: "Gimbal lock at β = −90°",
        text: "At the other lock, β = −90°, m31 = +1 and the matrix depends only on γ + α: \
               the notes' locked matrix, written out here with the current numbers. Turning α \
               up and γ down by the same amount changes nothing.",
        formula: "β = −90°: R depends on γ + α only",
        convention: "xyz",
        rotation: || degrees_xyz([30.0, -90.0, 20.0]),
        view: TourView::Lab(LabKind::Notes),
        setup: Setup::Notes(Section::Symbolic),
    },
    Step {
        title: "Euler angles do not add",
        text: "Compose two x-y-z rotations and re-express the result as one x-y-z triple: it is \
               not the sum of the angles (left: composed, right: added). And the inverse of an \
               x-y-z rotation (α, β, γ) is the z-y-x rotation (−γ, −β, −α), not x-y-z \
               (−α, −β, −γ). Drag the sliders of S.",
        formula: "(Z_γY_βX_α)⁻¹ = X_(−α)Y_(−β)Z_(−γ)",
        convention: "xyz",
        rotation: || degrees_xyz([30.0, 20.0, 40.0]),
        view: TourView::Lab(LabKind::Notes),
        setup: Setup::Notes(Section::Arithmetic),
    },
    Step {
        title: "Extracting the angles",
        text: "The notes' recipe: m31 = −sin β gives β = −arcsin m31 or π + arcsin m31; then α \
               from m33 and m32, γ from m11 and m21, dividing by cos β; then check. Both \
               choices pass: every rotation has two x-y-z triples, (α, β, γ) and \
               (π − β, α + π, γ + π) rearranged (the two gimbals below).",
        formula: "β = −arcsin m31  or  π + arcsin m31",
        convention: "xyz",
        rotation: || degrees_xyz([30.0, 20.0, 40.0]),
        view: TourView::Lab(LabKind::Notes),
        setup: Setup::Notes(Section::Recipe),
    },
    Step {
        title: "Intrinsic vs extrinsic",
        text: "Aircraft use intrinsic ZYX: yaw about the body's Z axis, then pitch about the \
               new Y, then roll about the newest X. Read about the fixed world axes, the same \
               product is extrinsic xyz, taken in the reverse order: both end in the same \
               orientation. Play (or Space) runs the three turns one at a time.",
        formula: "ZYX(a, b, c) = xyz(c, b, a) = Rz(a)·Ry(b)·Rx(c)",
        convention: "ZYX",
        rotation: || {
            Target::Euler(GivenEuler {
                convention: EulerConvention::parse("ZYX").unwrap_or(EulerConvention::NOTES_XYZ),
                degrees: [40.0, 35.0, 60.0],
            })
        },
        view: TourView::Lab(LabKind::Euler),
        setup: Setup::None,
    },
    Step {
        title: "Order matters",
        text: "First T, then S: the composition's matrix is the product N·M of their \
               matrices, written in reverse order because the vector sits on the right. With T a quarter turn about x and S a quarter turn \
               about z the two orders end in different orientations. The inverse undoes the \
               last step first. Play (or Space) runs both orders.",
        formula: "(S∘T)(v) = S(T(v)),  (S∘T)⁻¹ = T⁻¹∘S⁻¹",
        convention: "xyz",
        rotation: || {
            let quarter = std::f64::consts::FRAC_PI_2;
            Target::Rotation(
                Rotation::elementary(Axis::Z, quarter) * Rotation::elementary(Axis::X, quarter),
            )
        },
        view: TourView::Lab(LabKind::Compose),
        setup: Setup::None,
    },
    Step {
        title: "Inverting",
        text: "Three ways to write T⁻¹: the transposed matrix M^T, the quaternion a − b, and \
               −α about u, which is α about −u. Press invert to turn the body back; press it \
               again (or undo) to return.",
        formula: "M⁻¹ = M^T,  q⁻¹ = a − b,  e^(u(−α)) = e^((−u)α)",
        convention: "xyz",
        rotation: || degrees_xyz([30.0, 20.0, 40.0]),
        view: TourView::Lab(LabKind::Notes),
        setup: Setup::Notes(Section::Inverting),
    },
    Step {
        title: "Quaternions",
        text: "A unit quaternion cos α + u sin α, with u a unit vector, rotates by 2α about u; \
               it acts on a vector by conjugation. Here u points along (1, 1, 1) and 2α = 120°, \
               so q = (½, ½, ½, ½): it takes x to y, y to z and z to x.",
        formula: "q = cos α + u sin α  turns by 2α about u",
        convention: "xyz",
        rotation: || axis_degrees(DVec3::ONE, 120.0),
        view: TourView::Scene,
        setup: Setup::None,
    },
    Step {
        title: "The notes' quaternion example",
        text: "With u = (1, 0, 0) and α = π/4, e^(uα) = cos π/4 + i sin π/4 = (0.707, 0.707, 0, \
               0) turns about the x axis by 2α = π/2: y goes to z and z to −y.",
        formula: "e^(x·π/4): a quarter turn about x",
        convention: "xyz",
        rotation: || axis_degrees(DVec3::X, 90.0),
        view: TourView::Scene,
        setup: Setup::None,
    },
    Step {
        title: "Quaternion algebra",
        text: "i² = j² = k² = −1 and ij = k, jk = i, ki = j; so ijk = −1 and the units \
               anticommute. The product of a + b and c + d is (ac − b·d) + (a d + c b + b × d): \
               only b × d changes sign when the factors swap, so pq ≠ qp. Nor is \
               e^(vβ)e^(uα) = e^(vβ + uα) for distinct u and v.",
        formula: "(a + b)(c + d) = (ac − b·d) + (a d + c b + b × d)",
        convention: "xyz",
        rotation: || axis_degrees(DVec3::new(1.0, -2.0, 0.5), 74.5),
        view: TourView::Lab(LabKind::Notes),
        setup: Setup::Notes(Section::Algebra),
    },
    Step {
        title: "The double cover",
        text: "−q = cos(α + π) + u sin(α + π) turns by 2α + 2π, the same as 2α: q and −q are \
               the same rotation, and no other unit quaternion is. Turning 240° about z is \
               q = (−½, 0, 0, 0.866); −q = (½, 0, 0, −0.866) turns 120° about −z. Press the \
               panel's −q button: nothing else moves.",
        formula: "q and −q: the same rotation",
        convention: "xyz",
        rotation: || axis_degrees(DVec3::Z, 240.0),
        view: TourView::Scene,
        setup: Setup::None,
    },
    Step {
        title: "The right-hand rule",
        text: "The notes' example: Z(π/2), a quarter turn about z, counter-clockwise seen from \
               the tip of z (thumb along z, fingers curling), takes v = (0, 1, 0) to \
               (−1, 0, 0). A left-handed convention would give (1, 0, 0).",
        formula: "Z(π/2) (0, 1, 0) = (−1, 0, 0)",
        convention: "xyz",
        rotation: || Target::Rotation(Rotation::elementary(Axis::Z, std::f64::consts::FRAC_PI_2)),
        view: TourView::Lab(LabKind::Apply),
        setup: Setup::Apply { v: [0.0, 1.0, 0.0] },
    },
    Step {
        title: "Applying a rotation",
        text: "To rotate v, regard it as the quaternion 0 + v and conjugate by q = a + b. The \
               result has real part 0, and its vector part is T(v), which the lab evaluates \
               with the notes' formula. Drag v to see it follow.",
        formula: "T(v) = v + 2a(b×v) − 2(b×v)×b",
        convention: "xyz",
        rotation: || axis_degrees(DVec3::new(1.0, -2.0, 0.5), 74.5),
        view: TourView::Lab(LabKind::Apply),
        setup: Setup::None,
    },
    Step {
        title: "Interpolation",
        text: "Four ways from A to B. Slerp follows the great circle at constant speed; \
               interpolating the Euler angles as numbers takes a detour, and blending matrix \
               entries leaves the rotations midway (the determinant drops below 1). q and −q \
               give the short and the long way round. Play (or Space) runs it.",
        formula: "slerp(½) = S∘A  with  S∘S = B∘A⁻¹",
        convention: "xyz",
        rotation: || degrees_xyz([150.0, 50.0, 120.0]),
        view: TourView::Lab(LabKind::Interp),
        setup: Setup::None,
    },
    Step {
        title: "Keyframes",
        text: "A smooth path through several keyframes: the squad spline passes through every \
               key with a continuous angular velocity, where piecewise slerp (grey) turns a \
               corner at each key. Play (or Space) runs it; the lab 'A smooth path through \
               keyframes' adds and removes keys.",
        formula: "",
        convention: "xyz",
        rotation: || Target::Rotation(Rotation::IDENTITY),
        view: TourView::Lab(LabKind::Spline),
        setup: Setup::None,
    },
    Step {
        title: "Inferring a rotation",
        text: "Given some vectors before and after, find the rotation that took one to the \
               other. Three exact pairs recover it to rounding; with noise the best fit in the \
               least-squares sense leaves a small residual. One pair alone leaves a turn about \
               the 'after' vector free.",
        formula: "",
        convention: "xyz",
        rotation: || degrees_xyz([30.0, -20.0, 50.0]),
        view: TourView::Lab(LabKind::Infer),
        setup: Setup::None,
    },
    Step {
        title: "Where to go next",
        text: "That was the whole tour. Each lab below takes one idea further at your own pace: \
               open it, turn the rotations yourself and watch the views follow. The panel on \
               the left stays live in every lab, and the Lab menu (or the list below) brings \
               you back here.",
        formula: "",
        convention: "xyz",
        // The last step's rotation, kept: closing the tour changes nothing on screen.
        rotation: || degrees_xyz([30.0, -20.0, 50.0]),
        view: TourView::Scene,
        setup: Setup::None,
    },
];

/// The labs the closing step points to, in the order a course meets them (every lab but the tour).
const NEXT_LABS: [LabKind; 13] = [
    LabKind::TwoD,
    LabKind::Euler,
    LabKind::Compose,
    LabKind::Apply,
    LabKind::Notes,
    LabKind::Sphere,
    LabKind::Ball,
    LabKind::Interp,
    LabKind::Spline,
    LabKind::Compare,
    LabKind::Spin,
    LabKind::Belt,
    LabKind::Infer,
];

/// The tour's state: the step shown.
#[derive(Debug, Default)]
pub struct TourLab {
    step: usize,
    /// The setup of a step just chosen, for the lab it shows (taken by [`Self::take_setup`]).
    pending: Option<Setup>,
}

impl TourLab {
    /// What the central area shows now.
    #[must_use]
    pub fn view(&self) -> TourView {
        STEPS.get(self.step).map_or(TourView::Scene, |s| s.view)
    }

    /// The current step's rotation and convention, as one edit.
    #[must_use]
    pub fn preset(&self) -> Edit {
        let (convention, rotation) = STEPS.get(self.step).map_or(
            (
                EulerConvention::NOTES_XYZ,
                Target::Rotation(Rotation::IDENTITY),
            ),
            |s| {
                (
                    EulerConvention::parse(s.convention).unwrap_or(EulerConvention::NOTES_XYZ),
                    (s.rotation)(),
                )
            },
        );
        Edit::Preset(Preset {
            rotation: Some(rotation),
            convention: Some(convention),
            lab: None,
        })
    }

    /// Goes to step `k` (clamped); returns its preset.
    pub fn go(&mut self, k: usize) -> Edit {
        self.step = k.min(STEPS.len() - 1);
        self.pending = STEPS.get(self.step).map(|s| s.setup);
        self.preset()
    }

    /// What the step just chosen sets in its lab, once.
    pub fn take_setup(&mut self) -> Option<Setup> {
        self.pending.take()
    }

    /// The next (or previous) step, as N and P do.
    pub fn next(&mut self, forward: bool) -> Edit {
        let k = if forward {
            self.step + 1
        } else {
            self.step.saturating_sub(1)
        };
        self.go(k)
    }

    pub fn controls(&mut self, ui: &mut egui::Ui) -> Option<Edit> {
        let mut edit = None;
        let n = STEPS.len();
        ui.heading("Tour");
        ui.horizontal(|ui| {
            if ui
                .add_enabled(self.step > 0, egui::Button::new("Previous"))
                .on_hover_text("previous step (P)")
                .clicked()
            {
                edit = Some(self.next(false));
            }
            if ui
                .add_enabled(self.step + 1 < n, egui::Button::new("Next"))
                .on_hover_text("next step (N)")
                .clicked()
            {
                edit = Some(self.next(true));
            }
            ui.label(format!("step {} of {n}", self.step + 1));
        });
        ui.separator();
        if let Some(step) = STEPS.get(self.step) {
            math::heading(ui, step.title);
            // Maths markup laid out, or the glossary's terms explained (hover or tap).
            if step.text.contains(['^', '_']) {
                math::label(ui, step.text, false);
            } else {
                crate::ui::glossary::text(ui, step.text, crate::ui::glossary::plain);
            }
            if !step.formula.is_empty() {
                math::label(ui, step.formula, true);
            }
            if self.step + 1 == n {
                // The closing step: every lab, by name, one click away.
                for lab in NEXT_LABS {
                    if ui
                        .link(lab.title())
                        .on_hover_text(format!("open the lab (&lab={})", lab.name()))
                        .clicked()
                    {
                        edit = Some(Edit::Lab(Some(lab)));
                    }
                }
            }
            if ui
                .button("apply this step again")
                .on_hover_text("set the step's rotation and convention again")
                .clicked()
            {
                edit = Some(self.go(self.step));
            }
        }
        ui.separator();
        egui::CollapsingHeader::new("All steps")
            .default_open(false)
            .show(ui, |ui| {
                for (k, step) in STEPS.iter().enumerate() {
                    if ui
                        .selectable_label(k == self.step, format!("{}. {}", k + 1, step.title))
                        .clicked()
                    {
                        edit = Some(self.go(k));
                    }
                }
            });
        edit
    }
}
