//! The text formats: URL fragment and pasted numbers.
#![allow(
    clippy::unwrap_used,
    clippy::float_cmp,
    reason = "tests: a panic is the failure report, and exact float results are the point"
)]

use proptest::prelude::*;
use rotlab_core::text::{
    QuatOrder, format_fragment, parse_fragment, parse_matrix, parse_numbers, parse_quaternion,
};
use rotlab_core::{EulerConvention, Rotation};

fn err(s: &str) -> String {
    match parse_fragment(s) {
        Ok(spec) => panic!("{s:?} parsed: {spec:?}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn empty_fragment_is_nothing() {
    for s in ["", "#", "&&", "#&"] {
        let spec = parse_fragment(s).unwrap();
        assert!(spec.rotation.is_none() && spec.convention.is_none() && spec.other.is_empty());
    }
}

#[test]
fn each_rotation_key_parses() {
    let q = parse_fragment("#q=0,1,0,0").unwrap().rotation.unwrap();
    assert_eq!(q.wxyz(), [0.0, 1.0, 0.0, 0.0]);
    let q = parse_fragment("q=2,0,0,0").unwrap().rotation.unwrap();
    assert_eq!(q.wxyz(), [1.0, 0.0, 0.0, 0.0]);
    let m = parse_fragment("m=0,-1,0,1,0,0,0,0,1")
        .unwrap()
        .rotation
        .unwrap();
    let z90 =
        Rotation::from_axis_angle(rotlab_core::DVec3::Z, std::f64::consts::FRAC_PI_2).unwrap();
    assert!(m.approx_eq(&z90, 1e-15));
    let e = parse_fragment("euler=xyz,0,0,90").unwrap();
    assert!(e.rotation.unwrap().approx_eq(&z90, 1e-15));
    assert_eq!(e.convention, Some(EulerConvention::NOTES_XYZ));
    let e = parse_fragment("euler=xyz,0,0,90&conv=ZYZ").unwrap();
    assert_eq!(e.convention.unwrap().name(), "ZYZ");
    let a = parse_fragment("axis=0,0,2&angle=90")
        .unwrap()
        .rotation
        .unwrap();
    assert!(a.approx_eq(&z90, 1e-15));
    let c = parse_fragment("conv=zxz").unwrap();
    assert!(c.rotation.is_none());
    assert_eq!(c.convention.unwrap().name(), "zxz");
}

#[test]
fn percent_decoding_and_other_keys() {
    let spec = parse_fragment("q=1%2C0%2C%200%2C0&lab=gimbal&lecture=3&embed").unwrap();
    assert_eq!(spec.rotation.unwrap().wxyz(), [1.0, 0.0, 0.0, 0.0]);
    assert_eq!(
        spec.other,
        vec![
            ("lab".into(), "gimbal".into()),
            ("lecture".into(), "3".into()),
            ("embed".into(), String::new())
        ]
    );
    let odd = parse_fragment("note=100%25%zz%").unwrap();
    assert_eq!(odd.other[0].1, "100%%zz%");
}

#[test]
fn error_messages_say_what_is_wrong() {
    assert_eq!(err("q=1,0,0"), "q: expected 4 numbers, got 3");
    assert_eq!(err("q=0,0,0,0"), "q: zero quaternion has no direction");
    assert_eq!(
        err("m=1,0,0,0,1,0,0,0,-1"),
        "m: not a rotation: det = -1 (a reflection)"
    );
    assert_eq!(
        err("euler=xyq,1,2,3"),
        "euler: unknown convention 'xyq' (use three letters from x, y, z, e.g. xyz or ZYX)"
    );
    assert_eq!(err("axis=1,0,0&angle=abc"), "angle: 'abc' is not a number");
    assert_eq!(
        err("q=1,0,0,0&m=1,0,0,0,1,0,0,0,1"),
        "more than one rotation given (q and m)"
    );
    assert!(
        err("q=1,0,0,0&euler=xyz,0,0,0&axis=1,0,0&angle=3")
            .starts_with("more than one rotation given (q, euler and axis)")
    );
    assert!(err("axis=1,0,0").starts_with("axis:"));
    assert!(err("angle=30").starts_with("angle:"));
    assert!(err("q=inf,0,0,0").contains("not a finite number"));
    assert!(err("q=nan,0,0,0").contains("not a finite number"));
    assert!(err("q=1e309,0,0,0").contains("not a finite number"));
    assert!(err("q=1,,0,0").starts_with("q: a number is missing"));
    assert!(err("q=1,0,0,0&q=1,0,0,0").contains("more than once"));
    assert!(err("conv=xYz").starts_with("conv: convention 'xYz' mixes cases"));
    assert!(err("euler=xyz,1,2").starts_with("euler: expected a convention and 3 angles"));
    assert!(
        err("m=1,0,0,0,1,0,0,0,2")
            .starts_with("m: not a rotation: the columns are not orthonormal")
    );
    assert!(err("axis=0,0,0&angle=10").contains("zero axis"));
}

#[test]
fn pasted_numbers_in_many_dialects() {
    let identity = vec![1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    for s in [
        "[[1,0,0],[0,1,0],[0,0,1]]",
        "array([[1., 0., 0.],\n       [0., 1., 0.],\n       [0., 0., 1.]])",
        "np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)",
        "{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}",
        "1 0 0; 0 1 0; 0 0 1",
        "(1e0, 0E0, -0, 0, 1, 0, 0, 0, 1.0e+0)",
    ] {
        assert_eq!(parse_numbers(s).unwrap(), identity, "{s}");
    }
    assert!(
        parse_numbers("1, 2, x")
            .unwrap_err()
            .to_string()
            .contains("'x' is not a number")
    );
    assert!(parse_numbers("[1, -inf]").is_err());
    assert!(parse_numbers("1e400").is_err());
    assert_eq!(parse_numbers("").unwrap(), Vec::<f64>::new());
}

#[test]
fn pasted_quaternions_and_matrices() {
    let r = parse_quaternion("(0.5, 0.5, 0.5, 0.5)", QuatOrder::Wxyz).unwrap();
    assert_eq!(r.wxyz(), [0.5; 4]);
    let r = parse_quaternion("[1, 0, 0, 0]", QuatOrder::Xyzw).unwrap();
    assert_eq!(r.wxyz(), [0.0, 1.0, 0.0, 0.0]);
    assert_eq!(
        parse_quaternion("1 2 3", QuatOrder::Wxyz)
            .unwrap_err()
            .to_string(),
        "expected 4 numbers, got 3"
    );
    assert_eq!(
        parse_quaternion("0 0 0 0", QuatOrder::Wxyz)
            .unwrap_err()
            .to_string(),
        "zero quaternion has no direction"
    );
    assert!(
        parse_matrix("[[1,0,0],[0,1,0],[0,0,1]]")
            .unwrap()
            .approx_eq(&Rotation::IDENTITY, 0.0)
    );
    assert!(
        parse_matrix("[[1,0,0],[0,1,0]]")
            .unwrap_err()
            .to_string()
            .contains("expected 9 numbers, got 6")
    );
    assert_eq!(
        parse_matrix("-1 0 0 0 1 0 0 0 1").unwrap_err().to_string(),
        "not a rotation: det = -1 (a reflection)"
    );
}

fn any_rotation() -> impl Strategy<Value = Rotation> {
    prop::array::uniform4(-1.0f64..1.0)
        .prop_filter_map("zero", |q| Rotation::from_quat_wxyz(q).ok())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 2000,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn parsers_never_panic(s in any::<String>()) {
        let _ = parse_fragment(&s);
        let _ = parse_numbers(&s);
        let _ = parse_quaternion(&s, QuatOrder::Wxyz);
        let _ = parse_quaternion(&s, QuatOrder::Xyzw);
        let _ = parse_matrix(&s);
        let _ = EulerConvention::parse(&s);
    }

    #[test]
    fn fragment_like_strings_never_panic(s in "[#&=qmeulraxisngcov0-9.,%eE+-]{0,40}") {
        let _ = parse_fragment(&s);
    }

    #[test]
    fn fragments_round_trip_bit_exactly(r in any_rotation(), i in 0usize..24) {
        let conv = EulerConvention::ALL[i];
        let spec = parse_fragment(&format_fragment(&r, conv)).unwrap();
        prop_assert_eq!(spec.rotation.unwrap().wxyz().map(f64::to_bits), r.wxyz().map(f64::to_bits));
        prop_assert_eq!(spec.convention, Some(conv));
    }
}

#[test]
fn tiny_and_negative_zero_components_round_trip() {
    let r = Rotation::from_quat_wxyz([1.0, -0.0, 1e-300, -3e-17]).unwrap();
    let text = format_fragment(&r, EulerConvention::NOTES_XYZ);
    let back = parse_fragment(&text).unwrap().rotation.unwrap();
    assert_eq!(
        back.wxyz().map(f64::to_bits),
        r.wxyz().map(f64::to_bits),
        "{text}"
    );
}
