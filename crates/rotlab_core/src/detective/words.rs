//! The detective's words: what a reading of the numbers says in a sentence, with the suffix to
//! the library call, and why an input that more than one reading fits is ambiguous.

use super::{AngleUnit, EulerSource, Expected, Fit, NumbersReading};
use crate::EulerConvention;
use crate::conventions::{QuatProduct, Reading, Storage, VectorSide};
use crate::text::QuatOrder;

/// Words for the numbers' reading, the suffix to the library call, and how many of its
/// choices depart from rotlab's.
pub(super) fn describe_numbers(reading: NumbersReading) -> (String, String, usize) {
    match reading {
        NumbersReading::Matrix(l) => {
            let mut words = vec![match l.reading {
                Reading::Active => "the active matrix (rotating vectors)",
                Reading::Passive => {
                    "the passive matrix (a change of coordinates, the DCM of MATLAB's \
                     angle2dcm: the transpose of the active one)"
                }
            }];
            words.push(match l.storage {
                Storage::RowMajor => "stored row by row",
                Storage::ColumnMajor => "stored column by column (Fortran, Eigen, OpenGL order)",
            });
            words.push(match l.vectors {
                VectorSide::Column => "for column vectors R·v",
                VectorSide::Row => "for row vectors v·R (numpy's v @ R)",
            });
            let mut suffix = ".as_matrix()".to_owned();
            if l.reading == Reading::Passive {
                suffix.push_str(".T");
            }
            if l.vectors == VectorSide::Row {
                suffix.push_str(".T");
            }
            if l.storage == Storage::ColumnMajor {
                suffix.push_str(".flatten(order='F')");
            }
            let suffix = suffix.replace(".T.T", "");
            // Weighted so that readings which print the same numbers never tie: a passive DCM
            // is the commonest, then column-major storage, then row vectors.
            let departures = usize::from(l.reading == Reading::Passive)
                + 2 * usize::from(l.storage == Storage::ColumnMajor)
                + 3 * usize::from(l.vectors == VectorSide::Row);
            (words.join(", "), suffix, departures)
        }
        NumbersReading::Quaternion(l) => {
            let mut words = vec![match l.order {
                QuatOrder::Wxyz => "the quaternion (w, x, y, z), scalar first",
                QuatOrder::Xyzw => "the quaternion (x, y, z, w), scalar last",
            }];
            if l.product == QuatProduct::Jpl {
                words.push("in JPL's convention (ij = −k: the conjugate numbers)");
            }
            if l.reading == Reading::Passive {
                words.push("read passively (the conjugate)");
            }
            let inverted = (l.product == QuatProduct::Jpl) != (l.reading == Reading::Passive);
            let suffix = format!(
                "{}{}",
                if inverted { ".inv()" } else { "" },
                match l.order {
                    QuatOrder::Wxyz => ".as_quat(scalar_first=True)",
                    QuatOrder::Xyzw => ".as_quat()",
                }
            );
            let departures = usize::from(l.order == QuatOrder::Xyzw)
                + 2 * usize::from(l.product == QuatProduct::Jpl)
                + usize::from(l.reading == Reading::Passive);
            (words.join(", "), suffix, departures)
        }
        NumbersReading::Angles {
            source,
            unit,
            reading,
        } => {
            let unit_word = match unit {
                AngleUnit::Degrees => "degrees",
                AngleUnit::Radians => "radians",
            };
            let mut words = format!("the Euler angles ({unit_word}) of {}", source.words());
            let mut departures = usize::from(unit == AngleUnit::Radians)
                + usize::from(source != EulerSource::Scipy(EulerConvention::NOTES_XYZ));
            if reading == Reading::Passive {
                words.push_str(", read passively (the inverse rotation)");
                departures += 1;
            }
            let suffix = match reading {
                Reading::Active => " (same rotation)".to_owned(),
                Reading::Passive => " (its inverse)".to_owned(),
            };
            (words, suffix, departures)
        }
    }
}

/// Why more than one reading fits, from what the fits differ in.
pub(super) fn why_ambiguous(fits: &[Fit], expected: &Expected) -> Option<String> {
    if fits.len() < 2 {
        return None;
    }
    let mut why = Vec::new();
    let any = |p: &dyn Fn(&Fit) -> bool| fits.iter().any(p);
    let all_same = |key: &dyn Fn(&Fit) -> String| {
        let first = key(&fits[0]);
        fits.iter().all(|f| key(f) == first)
    };
    if any(&|f| matches!(f.numbers, NumbersReading::Matrix(_))) {
        why.push(
            "passive, column-major and row vectors each transpose the matrix, so any two of \
             them cancel and print the same nine numbers"
                .to_owned(),
        );
    }
    if any(&|f| matches!(f.numbers, NumbersReading::Quaternion(_))) {
        why.push(
            "JPL's flipped product and the passive reading each conjugate the quaternion, so \
             JPL read passively prints Hamilton's active numbers"
                .to_owned(),
        );
        if !all_same(&|f| match f.numbers {
            NumbersReading::Quaternion(l) => format!("{:?}", l.order),
            _ => String::new(),
        }) {
            why.push(
                "the numbers read the same scalar first and scalar last (they are symmetric \
                 under that reordering)"
                    .to_owned(),
            );
        }
    }
    if !all_same(&|f| {
        f.expected
            .map_or(String::new(), |(s, _)| format!("{s:?}"))
            .replace("Native", "")
    }) {
        why.push(
            "several Euler conventions give this rotation: with an angle of 0, a rotation \
             about a single axis, or at gimbal lock, conventions share their matrices"
                .to_owned(),
        );
    }
    if !all_same(&|f| format!("{:?}", f.expected.map(|(_, u)| u))) {
        why.push("the angles read the same in degrees and radians (they are 0)".to_owned());
    }
    if !all_same(&|f| format!("{:?}", f.frame)) {
        why.push(
            "several frame presets fit: one preset's axes relabel another's (glTF's x, y, z are \
             rotlab's y, z, x), so one system's Euler angles are another convention in the \
             other's axes"
                .to_owned(),
        );
    }
    if let Expected::Vectors(pairs) = expected
        && pairs.len() == 1
    {
        why.push(
            "one vector and its image fix a rotation only up to a turn about the image: give \
             a second pair"
                .to_owned(),
        );
    }
    if why.is_empty() {
        why.push("the fits are different readings of the same numbers".to_owned());
    }
    Some(why.join("; "))
}
