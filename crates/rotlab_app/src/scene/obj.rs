//! A tiny Wavefront OBJ + MTL reader for the scene's models.
//!
//! Supported: `v x y z` (extra values ignored), `f` with `v`, `v/vt`, `v//vn` or `v/vt/vn` references
//! (1-based, negative = relative), polygons (fan-triangulated), `usemtl`; in MTL files `newmtl` and
//! `Kd r g b` (an sRGB colour in 0..1). Everything else (`vn`, `vt`, `o`, `g`, `s`, `mtllib`, comments)
//! is ignored: the scene shades faces flat, so normals come from the triangles.

use std::collections::HashMap;
use std::fmt;

use rotlab_core::DVec3;

use crate::palette::{
    FALLBACK_NOSE_LINEAR, FALLBACK_SIDE_LINEAR, FALLBACK_TOP_LINEAR, MODEL_DEFAULT_LINEAR,
    linear_from_srgb,
};

/// One flat-coloured triangle in model coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Triangle {
    /// Corners, counter-clockwise seen from outside (not relied upon: lighting is two-sided).
    pub corners: [DVec3; 3],
    /// Linear RGB colour of the face.
    pub color: [f32; 3],
}

/// A triangle soup with per-face colours.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Model {
    /// All triangles of the model.
    pub triangles: Vec<Triangle>,
}

/// What was wrong with an OBJ or MTL text, with the 1-based line number.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ObjError {
    /// 1-based line number in the offending file.
    pub line: usize,
    /// What was wrong.
    pub message: String,
}

impl fmt::Display for ObjError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}: {}", self.line, self.message)
    }
}

impl std::error::Error for ObjError {}

fn err(line: usize, message: impl Into<String>) -> ObjError {
    ObjError {
        line,
        message: message.into(),
    }
}

fn parse_floats<const N: usize>(
    line: usize,
    what: &str,
    words: &mut std::str::SplitWhitespace<'_>,
) -> Result<[f64; N], ObjError> {
    let mut out = [0.0; N];
    for slot in &mut out {
        let word = words
            .next()
            .ok_or_else(|| err(line, format!("{what}: expected {N} numbers")))?;
        let value: f64 = word
            .parse()
            .map_err(|_| err(line, format!("{what}: `{word}` is not a number")))?;
        if !value.is_finite() {
            return Err(err(line, format!("{what}: `{word}` is not finite")));
        }
        *slot = value;
    }
    Ok(out)
}

/// Parses an MTL text into material name → linear RGB colour.
///
/// # Errors
/// A `Kd` before any `newmtl`, or a `Kd` without three finite numbers.
pub fn parse_mtl(text: &str) -> Result<HashMap<String, [f32; 3]>, ObjError> {
    let mut materials = HashMap::new();
    let mut current: Option<String> = None;
    for (index, raw) in text.lines().enumerate() {
        let line = index + 1;
        let mut words = raw.split_whitespace();
        match words.next() {
            Some("newmtl") => {
                let name = words
                    .next()
                    .ok_or_else(|| err(line, "newmtl without a name"))?;
                materials.insert(name.to_owned(), MODEL_DEFAULT_LINEAR);
                current = Some(name.to_owned());
            }
            Some("Kd") => {
                let name = current
                    .as_ref()
                    .ok_or_else(|| err(line, "Kd before newmtl"))?;
                let [r, g, b] = parse_floats::<3>(line, "Kd", &mut words)?;
                let color = [r, g, b].map(|c| linear_from_srgb(c.clamp(0.0, 1.0) as f32));
                materials.insert(name.clone(), color);
            }
            _ => {}
        }
    }
    Ok(materials)
}

fn vertex_ref(line: usize, word: &str, vertex_count: usize) -> Result<usize, ObjError> {
    let first = word.split('/').next().unwrap_or_default();
    let index: i64 = first
        .parse()
        .map_err(|_| err(line, format!("face: `{word}` is not a vertex index")))?;
    let magnitude = usize::try_from(index.unsigned_abs()).unwrap_or(usize::MAX);
    let resolved = match index {
        0 => return Err(err(line, "face: vertex index 0 (OBJ indices start at 1)")),
        i if i > 0 => Some(magnitude - 1),
        _ => vertex_count.checked_sub(magnitude),
    };
    resolved.filter(|&i| i < vertex_count).ok_or_else(|| {
        err(
            line,
            format!("face: vertex {index} does not exist ({vertex_count} defined so far)"),
        )
    })
}

/// Parses an OBJ text; `materials` maps `usemtl` names to linear RGB colours.
///
/// # Errors
/// A malformed vertex, a face with fewer than three corners or a reference to a missing vertex,
/// or a model without any face.
pub fn parse_obj(text: &str, materials: &HashMap<String, [f32; 3]>) -> Result<Model, ObjError> {
    let mut positions: Vec<DVec3> = Vec::new();
    let mut model = Model::default();
    let mut color = MODEL_DEFAULT_LINEAR;
    for (index, raw) in text.lines().enumerate() {
        let line = index + 1;
        let mut words = raw.split_whitespace();
        match words.next() {
            Some("v") => {
                let [x, y, z] = parse_floats::<3>(line, "v", &mut words)?;
                positions.push(DVec3::new(x, y, z));
            }
            Some("f") => {
                let corners = words
                    .map(|word| vertex_ref(line, word, positions.len()).map(|i| positions[i]))
                    .collect::<Result<Vec<_>, _>>()?;
                if corners.len() < 3 {
                    return Err(err(line, "face with fewer than three corners"));
                }
                for k in 1..corners.len() - 1 {
                    model.triangles.push(Triangle {
                        corners: [corners[0], corners[k], corners[k + 1]],
                        color,
                    });
                }
            }
            Some("usemtl") => {
                color = words
                    .next()
                    .and_then(|name| materials.get(name))
                    .copied()
                    .unwrap_or_else(|| {
                        log::warn!("aircraft.obj line {line}: unknown material, using grey");
                        MODEL_DEFAULT_LINEAR
                    });
            }
            _ => {}
        }
    }
    if model.triangles.is_empty() {
        return Err(err(text.lines().count().max(1), "model has no faces"));
    }
    Ok(model)
}

/// A unit-ish box (x longest, +x face orange) used when the aircraft model cannot be read.
#[must_use]
pub fn fallback_box() -> Model {
    let (hx, hy, hz) = (1.0, 0.5, 0.25);
    let corner = |i: usize| {
        DVec3::new(
            if i & 1 == 0 { -hx } else { hx },
            if i & 2 == 0 { -hy } else { hy },
            if i & 4 == 0 { -hz } else { hz },
        )
    };
    let grey = FALLBACK_SIDE_LINEAR;
    let faces: [([usize; 4], [f32; 3]); 6] = [
        ([1, 3, 7, 5], FALLBACK_NOSE_LINEAR),
        ([0, 4, 6, 2], grey),
        ([2, 6, 7, 3], grey),
        ([0, 1, 5, 4], grey),
        ([4, 5, 7, 6], FALLBACK_TOP_LINEAR),
        ([0, 2, 3, 1], grey),
    ];
    let mut model = Model::default();
    for (quad, color) in faces {
        let [a, b, c, d] = quad.map(corner);
        model.triangles.push(Triangle {
            corners: [a, b, c],
            color,
        });
        model.triangles.push(Triangle {
            corners: [a, c, d],
            color,
        });
    }
    model
}

/// Parses `obj` with the materials of `mtl`; on any error logs it and returns [`fallback_box`].
#[must_use]
pub fn load_or_fallback(name: &str, obj: &str, mtl: &str) -> Model {
    let materials = parse_mtl(mtl).unwrap_or_else(|e| {
        log::error!("{name}: material file: {e}; using grey");
        HashMap::new()
    });
    parse_obj(obj, &materials).unwrap_or_else(|e| {
        log::error!("{name}: {e}; drawing a box instead");
        fallback_box()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_triangles_quads_and_references() {
        let mtl = "newmtl red\nKd 1 0 0\n";
        let obj =
            "# c\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nusemtl red\nf 1/1/1 2//2 3 4\nf -1 -2 -3\n";
        let materials = parse_mtl(mtl).expect("mtl");
        let model = parse_obj(obj, &materials).expect("obj");
        assert_eq!(model.triangles.len(), 3);
        assert!(
            model.triangles[0]
                .color
                .iter()
                .zip([1.0, 0.0, 0.0])
                .all(|(a, b)| (a - b).abs() < 1e-6)
        );
        assert_eq!(model.triangles[1].corners[2], DVec3::new(0.0, 1.0, 0.0));
        assert_eq!(
            model.triangles[2].corners,
            [
                DVec3::new(0.0, 1.0, 0.0),
                DVec3::new(1.0, 1.0, 0.0),
                DVec3::X
            ]
        );
    }

    #[test]
    fn srgb_is_converted_to_linear() {
        let materials = parse_mtl("newmtl m\nKd 0.5 1.0 0.0").expect("mtl");
        let [r, g, b] = materials["m"];
        assert!((r - 0.214).abs() < 1e-3);
        assert!((g - 1.0).abs() < 1e-6 && b == 0.0);
    }

    #[test]
    fn malformed_inputs_are_errors_with_line_numbers() {
        let none = HashMap::new();
        assert_eq!(parse_obj("v 0 0\n", &none).map_err(|e| e.line), Err(1));
        assert_eq!(
            parse_obj("v 0 0 0\nv 1 0 0\nf 1 2\n", &none).map_err(|e| e.line),
            Err(3)
        );
        assert_eq!(
            parse_obj("v 0 0 0\nf 1 2 3\n", &none).map_err(|e| e.line),
            Err(2)
        );
        assert_eq!(
            parse_obj("v 0 0 0\nf 0 1 1\n", &none).map_err(|e| e.line),
            Err(2)
        );
        assert_eq!(parse_obj("v 0 0 nan\n", &none).map_err(|e| e.line), Err(1));
        assert!(parse_obj("v 0 0 0\n", &none).is_err());
        assert!(parse_obj("", &none).is_err());
        assert_eq!(parse_mtl("Kd 1 1 1").map_err(|e| e.line), Err(1));
    }

    #[test]
    fn malformed_model_falls_back_to_the_box() {
        let model = load_or_fallback("test", "f 1 2 3", "");
        assert_eq!(model, fallback_box());
        assert_eq!(model.triangles.len(), 12);
    }

    #[test]
    fn the_shipped_aircraft_parses_and_is_oriented() {
        let materials = parse_mtl(super::super::AIRCRAFT_MTL).expect("aircraft.mtl");
        let model = parse_obj(super::super::AIRCRAFT_OBJ, &materials).expect("aircraft.obj");
        assert!(model.triangles.len() > 40);
        let corners = || model.triangles.iter().flat_map(|t| t.corners);
        let max = corners().fold(DVec3::splat(f64::MIN), DVec3::max);
        let min = corners().fold(DVec3::splat(f64::MAX), DVec3::min);
        // Nose along +x, wings along ±y, fin up along +z; the body fits inside the inner ring.
        assert!(max.x > -min.x && max.z > -min.z * 3.0);
        assert!((max.y + min.y).abs() < 1e-9);
        assert!(corners().all(|c| c.length() < 1.7));
        let nose = materials["nose"];
        let is_nose = |t: &Triangle| t.color.iter().zip(nose).all(|(a, b)| (a - b).abs() < 1e-6);
        assert!(
            model
                .triangles
                .iter()
                .any(|t| is_nose(t) && t.corners.iter().any(|c| c.x > 1.3))
        );
    }
}
