//! Unit tests of the rotation core (sweeps and properties live in `tests/`).
#![allow(
    clippy::unwrap_used,
    clippy::float_cmp,
    reason = "tests: a panic is the failure report, and exact float results are the point"
)]

use std::f64::consts::{FRAC_PI_2, FRAC_PI_3, FRAC_PI_6, PI};

use crate::{
    Axis, DMat3, DQuat, DVec3, EulerConvention, MATRIX_TOLERANCE, Rotation, SplitMix64, Surviving,
    matrix_check, nearest_rotation, random_rotation,
};

#[path = "../../tests/support/mod.rs"]
mod support;
use support::EPS;

fn rows(m: [[f64; 3]; 3]) -> DMat3 {
    DMat3::from_cols_array_2d(&m).transpose()
}

/// The middle-angle values at which `conv` locks.
fn locks(conv: EulerConvention) -> [f64; 2] {
    if conv.is_proper() {
        [0.0, PI]
    } else {
        [-FRAC_PI_2, FRAC_PI_2]
    }
}

/// `lock` moved `delta` into the valid range.
fn toward_inside(lock: f64, delta: f64) -> f64 {
    if lock > 0.0 {
        lock - delta
    } else {
        lock + delta
    }
}

#[test]
fn zero_and_non_finite_quaternions_are_rejected() {
    let zero = Rotation::from_quat_wxyz([0.0, 0.0, -0.0, 0.0]).unwrap_err();
    assert_eq!(zero.to_string(), "zero quaternion has no direction");
    let nan = Rotation::from_quat_wxyz([f64::NAN, 0.0, 0.0, 1.0]).unwrap_err();
    assert!(nan.to_string().contains("finite"), "{nan}");
    let inf = Rotation::from_dquat(DQuat::from_xyzw(f64::INFINITY, 0.0, 0.0, 1.0)).unwrap_err();
    assert!(inf.to_string().contains("finite"), "{inf}");
}

#[test]
fn tiny_and_huge_quaternions_normalise() {
    let tiny = Rotation::from_quat_wxyz([1e-300, 1e-300, 0.0, 0.0]).unwrap();
    let huge = Rotation::from_quat_wxyz([1e300, 1e300, 0.0, 0.0]).unwrap();
    let want = Rotation::from_axis_angle(DVec3::X, FRAC_PI_2).unwrap();
    assert!(tiny.approx_eq(&want, 2.0 * EPS));
    assert!(huge.approx_eq(&want, 2.0 * EPS));
    let sub = Rotation::from_quat_wxyz([5e-324, 0.0, 0.0, 0.0]).unwrap();
    assert_eq!(sub.wxyz(), [1.0, 0.0, 0.0, 0.0]);
}

#[test]
fn normalising_is_idempotent() {
    let mut rng = SplitMix64::new(1);
    for _ in 0..10_000 {
        let raw = [0; 4].map(|_| rng.range(-3.0, 3.0));
        let r = Rotation::from_quat_wxyz(raw).unwrap();
        assert_eq!(Rotation::from_quat_wxyz(r.wxyz()).unwrap().wxyz(), r.wxyz());
    }
}

#[test]
fn stored_sign_is_kept_and_equality_ignores_it() {
    let r = Rotation::from_quat_wxyz([-0.5, 0.5, -0.5, 0.5]).unwrap();
    assert_eq!(r.wxyz(), [-0.5, 0.5, -0.5, 0.5]);
    assert_eq!(r.canonical().wxyz(), [0.5, -0.5, 0.5, -0.5]);
    assert_eq!(r, r.negated());
    assert_eq!(r.negated().wxyz(), [0.5, -0.5, 0.5, -0.5]);
    let half_turn = Rotation::from_quat_wxyz([0.0, -1.0, 0.0, 0.0]).unwrap();
    assert_eq!(half_turn.canonical().wxyz(), [0.0, 1.0, 0.0, 0.0]);
    let v = DVec3::new(0.3, -0.2, 0.9);
    assert!((r.apply(v) - r.negated().apply(v)).length() < 1e-15);
}

#[test]
fn reflection_messages_format_det_with_three_digits() {
    let flip = DMat3::from_diagonal(DVec3::new(-1.0, 1.0, 1.0));
    let err = Rotation::from_matrix(flip).unwrap_err();
    assert_eq!(err.to_string(), "not a rotation: det = -1 (a reflection)");
    let squashed = DMat3::from_diagonal(DVec3::new(-0.998, 1.0, 1.0));
    let err = Rotation::from_matrix(squashed).unwrap_err().to_string();
    assert!(
        err.starts_with("not a rotation: det = -0.998 (a reflection)"),
        "{err}"
    );
}

#[test]
fn non_orthogonal_matrices_are_rejected_with_the_error_and_det() {
    let sheared = rows([[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    let err = Rotation::from_matrix(sheared).unwrap_err().to_string();
    assert!(
        err.contains("not orthonormal") && err.contains("det = 1"),
        "{err}"
    );
    let check = matrix_check(sheared);
    assert!(check.orthogonality_error > MATRIX_TOLERANCE && check.finite);
    let nan = rows([[f64::NAN, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    assert!(
        Rotation::from_matrix(nan)
            .unwrap_err()
            .to_string()
            .contains("finite")
    );
    let almost = DMat3::from_diagonal(DVec3::splat(1.0 + 1e-8));
    assert!(Rotation::from_matrix(almost).is_ok());
}

#[test]
fn shepperd_round_trips_every_branch() {
    let mut rng = SplitMix64::new(2);
    let mut cases: Vec<Rotation> = (0..2000).map(|_| random_rotation(&mut rng)).collect();
    for axis in [DVec3::X, DVec3::Y, DVec3::Z, DVec3::new(1.0, -1.0, 2.0)] {
        cases.push(Rotation::from_axis_angle(axis, PI).unwrap());
        cases.push(Rotation::from_axis_angle(axis, PI - 1e-9).unwrap());
    }
    for r in cases {
        let back = Rotation::from_matrix(r.to_matrix()).unwrap();
        assert!(r.max_abs_diff(&back) <= 4.0 * EPS, "{r:?} -> {back:?}");
    }
}

#[test]
fn matrices_are_special_orthogonal() {
    let mut rng = SplitMix64::new(3);
    for _ in 0..1000 {
        let check = matrix_check(random_rotation(&mut rng).to_matrix());
        assert!(check.orthogonality_error < 8.0 * EPS, "{check:?}");
        assert!((check.det - 1.0).abs() < 8.0 * EPS);
    }
}

#[test]
fn axis_angle_conventions() {
    assert_eq!(Rotation::IDENTITY.to_axis_angle(), (DVec3::X, 0.0));
    let r = Rotation::from_axis_angle(DVec3::new(0.0, 0.0, -2.0), 0.5).unwrap();
    let (axis, angle) = r.to_axis_angle();
    assert!((axis - DVec3::new(0.0, 0.0, -1.0)).length() < 1e-15);
    assert!((angle - 0.5).abs() < 1e-15);
    let (axis, angle) = Rotation::from_axis_angle(DVec3::Y, -2.0)
        .unwrap()
        .to_axis_angle();
    assert!((axis + DVec3::Y).length() < 1e-15 && (angle - 2.0).abs() < 1e-15);
    assert!(
        Rotation::from_axis_angle(DVec3::ZERO, 1.0)
            .unwrap_err()
            .to_string()
            .contains("zero axis")
    );
    assert!(Rotation::from_axis_angle(DVec3::X, f64::NAN).is_err());
    assert!(Rotation::from_axis_angle(DVec3::new(f64::INFINITY, 0.0, 0.0), 1.0).is_err());
}

#[test]
fn tiny_angles_survive_axis_angle_and_rotation_vectors() {
    for angle in [1e-3, 1e-8, 1e-12, 1e-20, 1e-300] {
        let axis = DVec3::new(1.0, 2.0, -2.0) / 3.0;
        let r = Rotation::from_rotation_vector(axis * angle).unwrap();
        let (a, theta) = r.to_axis_angle();
        assert!(
            ((theta - angle) / angle).abs() < 4.0 * EPS,
            "{angle}: {theta}"
        );
        assert!((a - axis).length() < 4.0 * EPS);
        let v = r.to_rotation_vector();
        assert!(((v - axis * angle) / angle).length() < 4.0 * EPS);
        let same = Rotation::from_axis_angle(axis, angle).unwrap();
        assert!(r.max_abs_diff(&same) <= EPS);
    }
    assert_eq!(
        Rotation::from_rotation_vector(DVec3::ZERO).unwrap(),
        Rotation::IDENTITY
    );
    assert!(Rotation::from_rotation_vector(DVec3::new(f64::NAN, 0.0, 0.0)).is_err());
}

#[test]
fn rotation_vectors_round_trip() {
    let mut rng = SplitMix64::new(4);
    for _ in 0..2000 {
        let r = random_rotation(&mut rng);
        let back = Rotation::from_rotation_vector(r.to_rotation_vector()).unwrap();
        assert!(r.max_abs_diff(&back) <= 4.0 * EPS);
        let (axis, angle) = r.to_axis_angle();
        assert!((0.0..=PI).contains(&angle));
        assert!(r.max_abs_diff(&Rotation::from_axis_angle(axis, angle).unwrap()) <= 4.0 * EPS);
    }
}

#[test]
fn composition_order_matches_matrices() {
    let mut rng = SplitMix64::new(5);
    for _ in 0..200 {
        let (s, t) = (random_rotation(&mut rng), random_rotation(&mut rng));
        assert!(
            support::matrix_error((s * t).to_matrix(), s.to_matrix() * t.to_matrix()) < 8.0 * EPS
        );
        assert_eq!(s * t, s.after(&t));
        let v = DVec3::new(
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        );
        assert!((s * (t * v) - s.apply(t.apply(v))).length() < 8.0 * EPS);
        assert!((s.to_matrix() * v - s.apply(v)).length() < 8.0 * EPS);
        assert!((s * s.inverse()).approx_eq(&Rotation::IDENTITY, 4.0 * EPS));
    }
}

#[test]
fn geodesic_angle_is_accurate() {
    let a = Rotation::from_axis_angle(DVec3::new(1.0, 1.0, 0.0), 0.7).unwrap();
    for angle in [1e-14, 1e-6, 0.5, 3.0, PI] {
        let b = Rotation::from_axis_angle(DVec3::new(0.0, 0.3, 1.0), angle).unwrap() * a;
        let got = a.angle_to(&b);
        assert!(
            (got - angle).abs() <= 1e-15 + 8.0 * EPS * angle,
            "{angle}: {got}"
        );
        assert!((b.angle_to(&a) - got).abs() < 1e-15);
        assert!((a.angle_to(&b.negated()) - got).abs() < 1e-15);
    }
}

#[test]
fn polar_form_uses_the_stored_sign() {
    let r = Rotation::from_axis_angle(DVec3::Z, 1.0).unwrap();
    let p = r.polar();
    assert!((p.half_angle - 0.5).abs() < 1e-15 && (p.axis - DVec3::Z).length() < 1e-15);
    let n = r.negated().polar();
    // −q = cos(α + π) + u sin(α + π) = cos(π − α) + (−u) sin(π − α).
    assert!((n.half_angle - (PI - 0.5)).abs() < 1e-15 && (n.axis + DVec3::Z).length() < 1e-15);
    assert_eq!(Rotation::IDENTITY.polar().axis, DVec3::X);
}

// ---- the notes' worked examples ----

#[test]
fn notes_xyz_matrix_product() {
    let (a, b, c) = (0.4, -1.1, 2.5);
    let m = Rotation::from_euler(EulerConvention::NOTES_XYZ, [a, b, c])
        .unwrap()
        .to_matrix();
    let (sa, ca) = f64::sin_cos(a);
    let (sb, cb) = f64::sin_cos(b);
    let (sg, cg) = f64::sin_cos(c);
    let want = rows([
        [cg * cb, cg * sb * sa - sg * ca, cg * sb * ca + sg * sa],
        [sg * cb, sg * sb * sa + cg * ca, sg * sb * ca - cg * sa],
        [-sb, cb * sa, cb * ca],
    ]);
    assert!(support::matrix_error(m, want) < 8.0 * EPS);
    let z = Rotation::elementary(Axis::Z, c).to_matrix();
    let y = Rotation::elementary(Axis::Y, b).to_matrix();
    let x = Rotation::elementary(Axis::X, a).to_matrix();
    assert!(support::matrix_error(m, z * y * x) < 8.0 * EPS);
}

#[test]
fn notes_elementary_matrices() {
    let t: f64 = 0.8;
    let (s, c) = t.sin_cos();
    let cases = [
        (Axis::X, [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]),
        (Axis::Y, [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]),
        (Axis::Z, [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]),
    ];
    for (axis, m) in cases {
        assert!(
            support::matrix_error(Rotation::elementary(axis, t).to_matrix(), rows(m)) < 4.0 * EPS
        );
    }
}

/// The notes (§3): the second example matrix, "I constructed them using some convenient Euler
/// angles". In rotlab's conventions it is Rx(π/6)·Rz(π/3): intrinsic XYZ (30°, 0°, 60°), the
/// same as extrinsic zyx (60°, 0°, 30°); in the notes' own x-y-z it is (16.10°, −25.66°, 56.31°).
#[test]
fn notes_example_matrix_is_intrinsic_xyz_30_0_60() {
    let r3 = 3f64.sqrt();
    let m = rows([
        [0.5, -r3 / 2.0, 0.0],
        [0.75, r3 / 4.0, -0.5],
        [r3 / 4.0, 0.25, r3 / 2.0],
    ]);
    let r = Rotation::from_matrix(m).unwrap();
    let x_then_z =
        Rotation::elementary(Axis::X, FRAC_PI_6) * Rotation::elementary(Axis::Z, FRAC_PI_3);
    assert!(r.approx_eq(&x_then_z, 4.0 * EPS));
    let xyz_intrinsic = EulerConvention::parse("XYZ").unwrap();
    let want = Rotation::from_euler(xyz_intrinsic, [FRAC_PI_6, 0.0, FRAC_PI_3]).unwrap();
    assert!(r.approx_eq(&want, 4.0 * EPS));
    let e = r.to_euler(xyz_intrinsic).angles;
    assert!(
        (e[0] - FRAC_PI_6).abs() < 1e-15 && e[1].abs() < 1e-15 && (e[2] - FRAC_PI_3).abs() < 1e-15,
        "{e:?}"
    );
    let zyx = EulerConvention::parse("zyx").unwrap();
    let e = r.to_euler(zyx).angles;
    assert!(
        (e[0] - FRAC_PI_3).abs() < 1e-15 && e[1].abs() < 1e-15 && (e[2] - FRAC_PI_6).abs() < 1e-15
    );
    // Not convenient in the notes' x-y-z: the tour quotes these to two decimals.
    let e = r
        .to_euler(EulerConvention::NOTES_XYZ)
        .angles
        .map(f64::to_degrees);
    for (got, want) in e.into_iter().zip([16.10, -25.66, 56.31]) {
        assert!((got - want).abs() < 0.005, "{e:?}");
    }
}

#[test]
fn notes_gimbal_locked_matrix_depends_only_on_gamma_plus_minus_alpha() {
    for (beta, sign) in [(-FRAC_PI_2, 1.0), (FRAC_PI_2, -1.0)] {
        let (a, c) = (0.3, 1.2);
        let k: f64 = c + sign * a;
        let (s, co) = k.sin_cos();
        // Upper signs for β = −π/2 (γ + α), lower for β = π/2 (γ − α).
        let want = rows([
            [0.0, -s, -sign * co],
            [0.0, co, -sign * s],
            [sign, 0.0, 0.0],
        ]);
        let m = Rotation::from_euler(EulerConvention::NOTES_XYZ, [a, beta, c])
            .unwrap()
            .to_matrix();
        assert!(support::matrix_error(m, want) < 8.0 * EPS);
        let shifted =
            Rotation::from_euler(EulerConvention::NOTES_XYZ, [a + 0.5, beta, c - sign * 0.5])
                .unwrap();
        assert!(support::matrix_error(shifted.to_matrix(), want) < 8.0 * EPS);
    }
}

/// Not a notes example (their quaternion example is u = x, α = π/4, in `Rotation::polar`'s doc
/// test): 30° about x has the half-angle 15°.
#[test]
fn thirty_degrees_about_x_has_half_angle_fifteen() {
    let r =
        Rotation::from_euler(EulerConvention::NOTES_XYZ, [30f64.to_radians(), 0.0, 0.0]).unwrap();
    let h = 15f64.to_radians();
    let want = Rotation::from_quat_wxyz([h.cos(), h.sin(), 0.0, 0.0]).unwrap();
    assert!(r.max_abs_diff(&want) < 1e-12);
}

mod euler;
