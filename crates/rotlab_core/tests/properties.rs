//! Property tests: group laws, SO(3), sign invariance, and round trips.
#![allow(
    clippy::unwrap_used,
    clippy::float_cmp,
    reason = "tests: a panic is the failure report, exact results are the point"
)]

use proptest::prelude::*;
use rotlab_core::{DVec3, EulerConvention, Rotation, matrix_check};

mod support;
use support::EPS;

fn rotation() -> impl Strategy<Value = Rotation> {
    prop::array::uniform4(-1.0f64..1.0).prop_filter_map("too short to normalise well", |q| {
        let n2: f64 = q.iter().map(|x| x * x).sum();
        (n2 > 1e-6).then(|| Rotation::from_quat_wxyz(q).unwrap())
    })
}

fn vector() -> impl Strategy<Value = DVec3> {
    prop::array::uniform3(-10.0f64..10.0).prop_map(DVec3::from_array)
}

fn convention() -> impl Strategy<Value = EulerConvention> {
    (0usize..24).prop_map(|i| EulerConvention::ALL[i])
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 1000,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn composition_is_associative(a in rotation(), b in rotation(), c in rotation()) {
        prop_assert!(((a * b) * c).max_abs_diff(&(a * (b * c))) <= 8.0 * EPS);
    }

    #[test]
    fn inverse_and_identity(a in rotation()) {
        prop_assert!((a * a.inverse()).max_abs_diff(&Rotation::IDENTITY) <= 4.0 * EPS);
        prop_assert!((a.inverse() * a).max_abs_diff(&Rotation::IDENTITY) <= 4.0 * EPS);
        prop_assert_eq!(a * Rotation::IDENTITY, a);
        prop_assert_eq!(Rotation::IDENTITY * a, a);
        prop_assert_eq!(a.inverse().inverse(), a);
    }

    #[test]
    fn inverse_of_a_composition_reverses_the_order(a in rotation(), b in rotation()) {
        prop_assert!((a * b).inverse().max_abs_diff(&(b.inverse() * a.inverse())) <= 4.0 * EPS);
    }

    #[test]
    fn matrices_are_in_so3_and_compose_like_rotations(a in rotation(), b in rotation(), v in vector()) {
        let check = matrix_check(a.to_matrix());
        prop_assert!(check.orthogonality_error <= 16.0 * EPS, "{}", check.orthogonality_error / EPS);
        prop_assert!((check.det - 1.0).abs() <= 8.0 * EPS);
        prop_assert!(support::matrix_error((a * b).to_matrix(), a.to_matrix() * b.to_matrix()) <= 8.0 * EPS);
        let tol = 8.0 * EPS * (1.0 + v.length());
        prop_assert!((a.to_matrix() * v - a.apply(v)).length() <= tol);
        prop_assert!(((a * b) * v - a * (b * v)).length() <= 2.0 * tol);
        prop_assert!((a.apply(v).length() - v.length()).abs() <= tol);
    }

    #[test]
    fn q_and_minus_q_act_the_same(a in rotation(), v in vector(), conv in convention()) {
        let n = a.negated();
        prop_assert_eq!(a, n);
        prop_assert!((a.apply(v) - n.apply(v)).length() <= 8.0 * EPS * (1.0 + v.length()));
        prop_assert_eq!(a.to_matrix(), n.to_matrix());
        prop_assert!(a.angle_to(&n) == 0.0);
        let (ea, en) = (a.to_euler(conv).angles, n.to_euler(conv).angles);
        let back = Rotation::from_euler(conv, en).unwrap();
        prop_assert!(a.max_abs_diff(&back) <= 4.0 * EPS, "{:?} vs {:?}", ea, en);
    }

    #[test]
    fn matrix_round_trip(a in rotation()) {
        let back = Rotation::from_matrix(a.to_matrix()).unwrap();
        prop_assert!(a.max_abs_diff(&back) <= 4.0 * EPS);
    }

    #[test]
    fn axis_angle_round_trip(a in rotation()) {
        let (axis, angle) = a.to_axis_angle();
        prop_assert!((0.0..=std::f64::consts::PI).contains(&angle));
        prop_assert!((axis.length() - 1.0).abs() <= 2.0 * EPS);
        prop_assert!(a.max_abs_diff(&Rotation::from_axis_angle(axis, angle).unwrap()) <= 4.0 * EPS);
    }

    #[test]
    fn rotation_vector_round_trip(a in rotation()) {
        let back = Rotation::from_rotation_vector(a.to_rotation_vector()).unwrap();
        prop_assert!(a.max_abs_diff(&back) <= 4.0 * EPS);
    }

    #[test]
    fn euler_round_trip_in_every_convention(a in rotation(), conv in convention()) {
        let e = a.to_euler(conv);
        let back = Rotation::from_euler(conv, e.angles).unwrap();
        prop_assert!(a.max_abs_diff(&back) <= 4.0 * EPS, "{} {:?}", conv, e);
        let m = a.to_matrix();
        let via = Rotation::from_matrix(m).unwrap().to_euler(conv);
        let m_back = Rotation::from_euler(conv, via.angles).unwrap().to_matrix();
        prop_assert!(support::matrix_error(m, m_back) <= 12.0 * EPS);
    }

    #[test]
    fn euler_angles_come_back_away_from_lock(conv in convention(), a in -3.1f64..3.1, b in 0.05f64..1.5, c in -3.1f64..3.1) {
        let middle = if conv.is_proper() { b * 2.0 } else { b - std::f64::consts::FRAC_PI_2 * 0.98 };
        let angles = [a, middle, c];
        let got = Rotation::from_euler(conv, angles).unwrap().to_euler(conv);
        prop_assert!(!got.gimbal.locked);
        for (g, w) in got.angles.iter().zip(angles) {
            prop_assert!((g - w).abs() < 1e-12, "{} {:?} -> {:?}", conv, angles, got.angles);
        }
    }

    #[test]
    fn canonical_form(a in rotation()) {
        let c = a.canonical();
        prop_assert_eq!(c, a);
        prop_assert!(c.quat().w >= 0.0);
        prop_assert_eq!(c.canonical().wxyz(), c.wxyz());
    }

    #[test]
    fn geodesic_angle_is_a_metric(a in rotation(), b in rotation(), c in rotation()) {
        let (ab, bc, ac) = (a.angle_to(&b), b.angle_to(&c), a.angle_to(&c));
        prop_assert!((0.0..=std::f64::consts::PI).contains(&ab));
        prop_assert!(ac <= ab + bc + 1e-12);
        prop_assert!((ab - b.angle_to(&a)).abs() <= 1e-15);
        prop_assert!((ab - (b * a.inverse()).to_axis_angle().1).abs() <= 1e-12);
    }
}
