//! Cross-check against `SciPy`'s `Rotation` (answers stored in
//! `tests/data/scipy_reference.json` by `scripts/scipy_reference.py`; this
//! test never runs Python).
#![allow(clippy::unwrap_used, reason = "tests: a panic is the failure report")]

use std::f64::consts::TAU;

use rotlab_core::align::{VectorPair, align_vectors};
use rotlab_core::{DVec3, EulerConvention, Rotation};
use serde_json::Value;

mod support;
use support::EPS;

fn reference() -> Value {
    serde_json::from_str(include_str!("data/scipy_reference.json")).unwrap()
}

fn numbers<const N: usize>(v: &Value) -> [f64; N] {
    let list: Vec<f64> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    list.try_into().unwrap()
}

fn cases<'a>(data: &'a Value, key: &str) -> &'a Vec<Value> {
    data[key].as_array().unwrap()
}

/// The difference of two angles, modulo 2π.
fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(TAU);
    d.min(TAU - d)
}

#[test]
fn to_euler_agrees_with_scipy() {
    let data = reference();
    let mut compared_angles = 0;
    for case in cases(&data, "to_euler") {
        let conv = EulerConvention::parse(case["seq"].as_str().unwrap()).unwrap();
        let r = Rotation::from_quat_wxyz(numbers::<4>(&case["quat_wxyz"])).unwrap();
        let scipy = numbers::<3>(&case["euler"]);
        let ours = r.to_euler(conv);
        let back = Rotation::from_euler(conv, ours.angles).unwrap();
        assert!(back.max_abs_diff(&r) <= 4.0 * EPS, "{conv}: {case}");
        if case["distance"].is_null() && ours.gimbal.margin > 1e-2 {
            // Away from lock the angles are unique and well conditioned
            // (their error grows like eps/margin): they must agree.
            for (o, s) in ours.angles.iter().zip(scipy) {
                assert!(
                    angle_diff(*o, s) < 1e-12,
                    "{conv}: ours {:?} vs SciPy {scipy:?}",
                    ours.angles
                );
            }
            compared_angles += 1;
        } else {
            // Near lock SciPy's threshold moves its angles; both must still
            // describe the rotation, ours exactly, SciPy's to its threshold.
            let theirs = Rotation::from_euler(conv, scipy).unwrap();
            assert!(theirs.max_abs_diff(&r) < 1e-6, "{conv}: {case}");
        }
    }
    assert!(compared_angles >= 24 * 7, "{compared_angles}");
}

#[test]
fn from_euler_agrees_with_scipy() {
    let data = reference();
    for case in cases(&data, "from_euler") {
        let conv = EulerConvention::parse(case["seq"].as_str().unwrap()).unwrap();
        let ours = Rotation::from_euler(conv, numbers::<3>(&case["euler"])).unwrap();
        let scipy = Rotation::from_quat_wxyz(numbers::<4>(&case["quat_wxyz"])).unwrap();
        assert!(
            ours.max_abs_diff(&scipy) <= 4.0 * EPS,
            "{conv}: {ours:?} vs {scipy:?}"
        );
    }
}

#[test]
fn align_vectors_agrees_with_scipy() {
    let data = reference();
    for case in cases(&data, "align_vectors") {
        let vectors = |key: &str| -> Vec<DVec3> {
            case[key]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| DVec3::from_array(numbers::<3>(v)))
                .collect()
        };
        let (before, after) = (vectors("before"), vectors("after"));
        let weights: Vec<f64> = case["weights"]
            .as_array()
            .unwrap()
            .iter()
            .map(|w| w.as_f64().unwrap())
            .collect();
        let pairs: Vec<VectorPair> = (0..before.len())
            .map(|i| VectorPair {
                before: before[i],
                after: after[i],
                weight: weights[i],
            })
            .collect();
        let found = align_vectors(&pairs).unwrap();
        let scipy = Rotation::from_quat_wxyz(numbers::<4>(&case["quat_wxyz"])).unwrap();
        assert!(
            found.rotation.max_abs_diff(&scipy) < 1e-12,
            "{found:?} vs {scipy:?}"
        );
        let rssd = case["rssd"].as_f64().unwrap();
        assert!(
            (found.rssd - rssd).abs() < 1e-12 * (1.0 + rssd),
            "{} vs {rssd}",
            found.rssd
        );
    }
}
