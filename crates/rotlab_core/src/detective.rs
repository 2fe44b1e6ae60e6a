//! The convention detective: given numbers pasted from another tool and what the user
//! expected, find every reading of the numbers that reproduces them.
//!
//! A reading is one choice on each axis of confusion: for nine numbers the storage
//! (row-/column-major), the vectors (column `R·v` or row `v·R`) and active/passive; for four
//! the order (scalar first/last), the product (Hamilton/JPL) and active/passive; for three
//! the Euler convention (the 24 of `SciPy`, or Unity's and Unreal's own), degrees or radians
//! and active/passive. What was expected is three Euler angles (in any of the 24 conventions
//! or a frame preset's own, degrees or radians) or vectors and their images. The frame preset
//! matters where one side is in a system's own Euler angles: the numbers may be in any preset's
//! axes; otherwise both sides are taken from the same tool, whose axes then cancel.
//!
//! Every fit reproduces the numbers within the tolerance, best first (smallest error, then
//! fewest departures from rotlab's reading); when several fit, [`Identification::why`] says
//! what makes the input ambiguous.
//!
//! ```
//! use rotlab_core::detective::{identify, Expected};
//! use rotlab_core::{EulerConvention, Rotation};
//! use rotlab_core::conventions::MatrixLayout;
//! // A passive DCM of intrinsic ZYX (30°, 20°, 10°), as MATLAB's angle2dcm writes it:
//! let zyx = EulerConvention::parse("ZYX")?;
//! let r = Rotation::from_euler(zyx, [30f64, 20.0, 10.0].map(f64::to_radians))?;
//! let numbers = r.to_matrix().to_cols_array(); // Rᵀ row by row
//! let found = identify(&numbers, &Expected::Euler([30.0, 20.0, 10.0]), 1e-6)?;
//! let best = &found.fits[0];
//! assert!(best.call.contains("from_euler('ZYX', [30, 20, 10], degrees=True)"));
//! assert!(best.words.contains("passive"), "{}", best.words);
//! assert!(found.fits.iter().all(|f| f.error <= 1e-6));
//! # Ok::<(), rotlab_core::RotationError>(())
//! ```

use glam::DVec3;

use crate::conventions::{MatrixLayout, QuatLayout, QuatProduct, Reading};
use crate::text::QuatOrder;
use crate::{EulerConvention, Frame, Rotation, RotationError};

/// What the user expected the numbers to be.
#[derive(Clone, Debug, PartialEq)]
pub enum Expected {
    /// Three Euler angles, degrees or radians (both are tried).
    Euler([f64; 3]),
    /// Vectors and their images under the rotation, in the numbers' own axes.
    Vectors(Vec<(DVec3, DVec3)>),
}

/// Degrees or radians.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AngleUnit {
    /// Degrees.
    Degrees,
    /// Radians.
    Radians,
}

impl AngleUnit {
    fn to_radians(self, a: [f64; 3]) -> [f64; 3] {
        match self {
            AngleUnit::Degrees => a.map(f64::to_radians),
            AngleUnit::Radians => a,
        }
    }
}

/// Where Euler angles come from: a `SciPy` convention (in the tool's own axes), or a frame
/// preset's own Euler angles (in that preset's axes).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EulerSource {
    /// `Rotation.from_euler(name, …)`.
    Scipy(EulerConvention),
    /// The preset's own call, e.g. Unity's `Quaternion.Euler(x, y, z)`.
    Native(Frame),
}

impl EulerSource {
    /// The rotation, in the tool's own axes (`Scipy`) or rotlab's world (`Native`).
    fn rotation(self, radians: [f64; 3]) -> Result<Rotation, RotationError> {
        match self {
            EulerSource::Scipy(c) => Rotation::from_euler(c, radians),
            EulerSource::Native(f) => f.from_euler(radians),
        }
    }

    /// The call with the angles written in, e.g. `Rotation.from_euler('ZYX', [30, 20, 10],
    /// degrees=True)`.
    fn call(self, angles: [f64; 3], unit: AngleUnit) -> String {
        let list = angles.map(short).join(", ");
        match (self, unit) {
            (EulerSource::Scipy(c), AngleUnit::Degrees) => {
                format!(
                    "Rotation.from_euler('{}', [{list}], degrees=True)",
                    c.name()
                )
            }
            (EulerSource::Scipy(c), AngleUnit::Radians) => {
                format!("Rotation.from_euler('{}', [{list}])", c.name())
            }
            (EulerSource::Native(f), unit) => {
                let e = f.euler();
                let name = e.call.split('(').next().unwrap_or(e.call);
                let tail = match unit {
                    AngleUnit::Degrees => "degrees",
                    AngleUnit::Radians => "radians",
                };
                format!("{} {name}({list}) [{tail}]", f.name())
            }
        }
    }

    fn words(self) -> String {
        match self {
            EulerSource::Scipy(c) => c.describe(),
            EulerSource::Native(f) => format!("{}'s own {}", f.name(), f.euler().call),
        }
    }
}

/// How the pasted numbers were read.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum NumbersReading {
    /// Nine numbers.
    Matrix(MatrixLayout),
    /// Four numbers.
    Quaternion(QuatLayout),
    /// Three Euler angles.
    Angles {
        /// Their convention.
        source: EulerSource,
        /// Their unit.
        unit: AngleUnit,
        /// Active or passive.
        reading: Reading,
    },
}

/// One reading that reproduces the numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Fit {
    /// How the numbers were read.
    pub numbers: NumbersReading,
    /// How the expected Euler angles were read (none for vectors).
    pub expected: Option<(EulerSource, AngleUnit)>,
    /// The axes the numbers are in.
    pub frame: Frame,
    /// The largest absolute difference between the pasted numbers and the ones this reading
    /// produces (for angles: between the two rotation matrices; for vectors: of the images).
    pub error: f64,
    /// The rotation the numbers stand for, in rotlab's world.
    pub rotation: Rotation,
    /// The reading in words.
    pub words: String,
    /// The library call that would produce the numbers.
    pub call: String,
    /// How far the reading departs from rotlab's own (weighted count of the choices that
    /// differ; smaller first).
    pub departures: usize,
}

/// Every fit, best first, and why there is more than one.
#[derive(Clone, Debug, PartialEq)]
pub struct Identification {
    /// The readings that reproduce the numbers, best first.
    pub fits: Vec<Fit>,
    /// Why several readings fit (none when at most one does).
    pub why: Option<String>,
    /// How many readings were tried.
    pub tried: usize,
}

/// The numbers' kind, from their count.
fn kind_error(n: usize) -> RotationError {
    RotationError::text(format!(
        "expected 3 numbers (Euler angles), 4 (a quaternion) or 9 (a matrix), got {n}"
    ))
}

/// A numbers-side candidate: how it was read, the axes, and the rotation in rotlab's world
/// (`None` when the reading gives no rotation, e.g. a matrix that is not one in that layout).
struct Candidate {
    reading: NumbersReading,
    native: Option<Frame>,
}

fn candidates(n: usize) -> Vec<Candidate> {
    let mut out = Vec::new();
    let readings = [Reading::Active, Reading::Passive];
    match n {
        9 => {
            for layout in MatrixLayout::all() {
                out.push(Candidate {
                    reading: NumbersReading::Matrix(layout),
                    native: None,
                });
            }
        }
        4 => {
            for reading in readings {
                for product in [QuatProduct::Hamilton, QuatProduct::Jpl] {
                    for order in [QuatOrder::Wxyz, QuatOrder::Xyzw] {
                        out.push(Candidate {
                            reading: NumbersReading::Quaternion(QuatLayout {
                                reading,
                                product,
                                order,
                            }),
                            native: None,
                        });
                    }
                }
            }
        }
        _ => {
            let mut sources: Vec<EulerSource> = EulerConvention::ALL
                .into_iter()
                .map(EulerSource::Scipy)
                .collect();
            sources.extend(NATIVE_ONLY.map(EulerSource::Native));
            for source in sources {
                for unit in [AngleUnit::Degrees, AngleUnit::Radians] {
                    for reading in readings {
                        out.push(Candidate {
                            reading: NumbersReading::Angles {
                                source,
                                unit,
                                reading,
                            },
                            native: match source {
                                EulerSource::Native(f) => Some(f),
                                EulerSource::Scipy(_) => None,
                            },
                        });
                    }
                }
            }
        }
    }
    out
}

/// The presets whose own Euler angles are no `SciPy` convention in their own axes (other
/// order or signs); the others' are the same numbers as a `SciPy` name.
const NATIVE_ONLY: [Frame; 2] = [Frame::Unity, Frame::Unreal];

/// The rotation, in the numbers' frame `frame` (or rotlab's world for a native reading), that
/// `numbers` stand for under `reading`.
fn read_numbers(numbers: &[f64], reading: NumbersReading) -> Option<Rotation> {
    match reading {
        NumbersReading::Matrix(layout) => layout.read(numbers.try_into().ok()?).ok(),
        NumbersReading::Quaternion(layout) => layout.read(numbers.try_into().ok()?).ok(),
        NumbersReading::Angles {
            source,
            unit,
            reading,
        } => {
            let a: [f64; 3] = numbers.try_into().ok()?;
            let r = source.rotation(unit.to_radians(a)).ok()?;
            Some(reading.apply(&r))
        }
    }
}

/// How far `numbers` are from what `reading` writes for `in_frame` (a rotation in the numbers'
/// frame, or in rotlab's world for a native reading).
fn numbers_error(numbers: &[f64], reading: NumbersReading, in_frame: &Rotation) -> f64 {
    let max_diff = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    match reading {
        NumbersReading::Matrix(layout) => max_diff(numbers, &layout.write(in_frame)),
        NumbersReading::Quaternion(layout) => {
            let q = layout.write(in_frame);
            let neg = q.map(|c| -c);
            max_diff(numbers, &q).min(max_diff(numbers, &neg))
        }
        NumbersReading::Angles { .. } => {
            read_numbers(numbers, reading).map_or(f64::INFINITY, |r| {
                let (a, b) = (r.to_matrix(), in_frame.to_matrix());
                max_diff(&a.to_cols_array(), &b.to_cols_array())
            })
        }
    }
}

/// Every reading of `numbers` (3, 4 or 9 of them) that reproduces `expected` within
/// `tolerance`, best first.
///
/// # Errors
///
/// If there are not 3, 4 or 9 numbers, or a number is not finite, or `expected` has no vectors.
pub fn identify(
    numbers: &[f64],
    expected: &Expected,
    tolerance: f64,
) -> Result<Identification, RotationError> {
    if ![3, 4, 9].contains(&numbers.len()) {
        return Err(kind_error(numbers.len()));
    }
    if numbers.iter().any(|x| !x.is_finite()) {
        return Err(RotationError::value("every number must be finite"));
    }
    if let Expected::Vectors(pairs) = expected
        && pairs.is_empty()
    {
        return Err(RotationError::value(
            "give at least one vector and its image",
        ));
    }
    let mut fits = Vec::new();
    let mut tried = 0;
    for cand in candidates(numbers.len()) {
        match expected {
            Expected::Euler(angles) => {
                for (source, unit) in expected_sources() {
                    // The numbers' frame is free only when the expectation names its own axes
                    // and the numbers do not; otherwise it cancels (both from one tool).
                    let frames: Vec<Frame> = match (cand.native, source) {
                        (Some(f), _) => vec![f],
                        (None, EulerSource::Native(_)) => Frame::ALL.to_vec(),
                        (None, EulerSource::Scipy(_)) => vec![Frame::Ros],
                    };
                    for frame in frames {
                        if let EulerSource::Native(g) = source
                            && g == frame
                            && !NATIVE_ONLY.contains(&g)
                        {
                            continue; // the same numbers as a SciPy name in the same axes
                        }
                        tried += 1;
                        let Ok(world) = expected_world(source, unit, *angles, frame) else {
                            continue;
                        };
                        let in_frame = match cand.native {
                            Some(_) => world,
                            None => frame.rotation_in(&world),
                        };
                        let error = numbers_error(numbers, cand.reading, &in_frame);
                        if error <= tolerance {
                            fits.push(fit(
                                cand.reading,
                                Some((source, unit, *angles)),
                                frame,
                                error,
                                world,
                            ));
                        }
                    }
                }
            }
            Expected::Vectors(pairs) => {
                tried += 1;
                let frame = cand.native.unwrap_or(Frame::Ros);
                let Some(r) = read_numbers(numbers, cand.reading) else {
                    continue;
                };
                // The vectors are in the numbers' axes.
                let in_frame = frame.rotation_in(&match cand.native {
                    Some(_) => r,
                    None => frame.rotation_from(&r),
                });
                let error = pairs
                    .iter()
                    .map(|(v, w)| (in_frame.apply(*v) - *w).abs().max_element())
                    .fold(0.0, f64::max);
                if error <= tolerance {
                    let world = frame.rotation_from(&in_frame);
                    fits.push(fit(cand.reading, None, frame, error, world));
                }
            }
        }
    }
    fits.sort_by(|a, b| {
        let key = |f: &Fit| (if f.error > 1e-9 { f.error } else { 0.0 }, f.departures);
        let (ka, kb) = (key(a), key(b));
        ka.0.total_cmp(&kb.0).then(ka.1.cmp(&kb.1))
    });
    let why = why_ambiguous(&fits, expected);
    Ok(Identification { fits, why, tried })
}

fn expected_sources() -> Vec<(EulerSource, AngleUnit)> {
    let mut sources: Vec<EulerSource> = EulerConvention::ALL
        .into_iter()
        .map(EulerSource::Scipy)
        .collect();
    sources.extend(Frame::ALL.map(EulerSource::Native));
    let mut out = Vec::new();
    for s in sources {
        for unit in [AngleUnit::Degrees, AngleUnit::Radians] {
            out.push((s, unit));
        }
    }
    out
}

/// The expected rotation in rotlab's world, with the numbers in `frame`'s axes.
fn expected_world(
    source: EulerSource,
    unit: AngleUnit,
    angles: [f64; 3],
    frame: Frame,
) -> Result<Rotation, RotationError> {
    let r = source.rotation(unit.to_radians(angles))?;
    Ok(match source {
        EulerSource::Native(_) => r,
        EulerSource::Scipy(_) => frame.rotation_from(&r),
    })
}

fn fit(
    reading: NumbersReading,
    expected: Option<(EulerSource, AngleUnit, [f64; 3])>,
    frame: Frame,
    error: f64,
    world: Rotation,
) -> Fit {
    let (numbers_words, suffix, mut departures) = describe_numbers(reading);
    let (expected_words, base) = match expected {
        Some((source, unit, angles)) => {
            if source != EulerSource::Scipy(EulerConvention::NOTES_XYZ) {
                departures += 1;
            }
            if unit == AngleUnit::Radians {
                departures += 1;
            }
            (source.words(), source.call(angles, unit))
        }
        None => (
            "the vectors and their images".to_owned(),
            "(the rotation)".to_owned(),
        ),
    };
    let native_numbers = matches!(
        reading,
        NumbersReading::Angles {
            source: EulerSource::Native(_),
            ..
        }
    );
    let axes = if frame == Frame::Ros || native_numbers {
        String::new()
    } else {
        departures += 1;
        let [x, y, z] = frame.axis_meanings();
        format!(", in {}'s axes (x {x}, y {y}, z {z})", frame.name())
    };
    Fit {
        numbers: reading,
        expected: expected.map(|(s, u, _)| (s, u)),
        frame,
        error,
        rotation: world,
        words: format!("{numbers_words} of {expected_words}{axes}"),
        call: format!("{base}{suffix}"),
        departures,
    }
}

/// [`identify`] on text as pasted: the numbers (3, 4 or 9, read by
/// [`text::parse_numbers`](crate::text::parse_numbers)) and what was expected (read by
/// [`text::parse_expected`](crate::text::parse_expected)), with the tolerance their printed
/// digits allow ([`text::printed_tolerance`](crate::text::printed_tolerance)).
///
/// # Errors
///
/// If either text cannot be read, or there are not 3, 4 or 9 numbers.
///
/// ```
/// use rotlab_core::detective::identify_text;
/// // MATLAB's angle2dcm(0.7854, 0.1, 0), as printed with 4 decimals:
/// let found = identify_text(
///     "0.7036 0.7036 -0.0998; -0.7071 0.7071 0; 0.0706 0.0706 0.9950",
///     "0.7854, 0.1, 0",
/// )?;
/// assert!(found.fits[0].call.contains("from_euler('ZYX', [0.7854, 0.1, 0])"), "{}", found.fits[0].call);
/// assert!(found.fits[0].words.starts_with("the passive matrix"));
/// # Ok::<(), rotlab_core::RotationError>(())
/// ```
pub fn identify_text(numbers: &str, expected: &str) -> Result<Identification, RotationError> {
    let n = crate::text::parse_numbers(numbers)?;
    let e = crate::text::parse_expected(expected)?;
    let tol = crate::text::printed_tolerance(numbers).max(crate::text::printed_tolerance(expected));
    identify(&n, &e, tol)
}

/// A number as short as it reads back (`30`, `0.5`, `-1e-7`).
fn short(x: f64) -> String {
    if x == x.trunc() && x.abs() < 1e15 {
        format!("{x:.0}")
    } else {
        format!("{x}")
    }
}

mod words;

use words::{describe_numbers, why_ambiguous};

#[cfg(test)]
mod tests;
