//! Interpolation, powers, the spline and the mean.
#![allow(clippy::unwrap_used, reason = "tests: a panic is the failure report")]

use std::f64::consts::PI;

use rotlab_core::interp::{Arc, Spline, mean, nlerp, slerp, slerp_long, slerp_with};
use rotlab_core::{Axis, DVec3, Rotation, SplitMix64, random_rotation};

mod support;
use support::EPS;

#[test]
fn slerp_has_constant_speed_on_the_short_arc() {
    let mut rng = SplitMix64::new(10);
    for _ in 0..500 {
        let (a, b) = (random_rotation(&mut rng), random_rotation(&mut rng));
        let total = a.angle_to(&b);
        assert!(slerp(&a, &b, 0.0).approx_eq(&a, 4.0 * EPS));
        assert!(slerp(&a, &b, 1.0).approx_eq(&b, 4.0 * EPS));
        for t in [0.1, 0.5, 0.9] {
            let m = slerp(&a, &b, t);
            assert!((a.angle_to(&m) - t * total).abs() < 1e-13, "{t}");
            assert!((m.angle_to(&b) - (1.0 - t) * total).abs() < 1e-13);
        }
        // The sign of either end does not matter on the short arc.
        assert!(slerp(&a.negated(), &b, 0.3).approx_eq(&slerp(&a, &b, 0.3), 1e-15));
    }
}

#[test]
fn long_arc_goes_the_other_way() {
    let a = Rotation::IDENTITY;
    let b = Rotation::elementary(Axis::Z, 1.0);
    let mid = slerp_long(&a, &b, 0.5);
    // The long way round: 1 − 2π in total, so −(π − 0.5) halfway.
    assert!(mid.approx_eq(&Rotation::elementary(Axis::Z, 0.5 - PI), 1e-15));
    assert!(slerp_with(&a, &b, 1.0, Arc::Long).approx_eq(&b, 1e-15));
    assert!(slerp_long(&a, &a, 0.5).approx_eq(&a, 0.0));
}

#[test]
fn slerp_of_nearly_equal_rotations_is_accurate() {
    let a = Rotation::from_axis_angle(DVec3::new(1.0, 2.0, 3.0), 0.7).unwrap();
    for delta in [1e-6, 1e-10, 1e-14] {
        let b = Rotation::elementary(Axis::X, delta) * a;
        let mid = slerp(&a, &b, 0.5);
        let want = Rotation::elementary(Axis::X, delta / 2.0) * a;
        assert!(mid.approx_eq(&want, 2.0 * EPS), "{delta}");
    }
}

#[test]
fn nlerp_stays_on_the_slerp_path() {
    let a = Rotation::elementary(Axis::Y, 0.1);
    let b = Rotation::elementary(Axis::Y, 1.3);
    let n = nlerp(&a, &b, 0.5);
    assert!(n.approx_eq(&Rotation::elementary(Axis::Y, 0.7), 1e-15));
    let q = nlerp(&a, &b, 0.25).to_axis_angle();
    assert!((q.0 - DVec3::Y).length() < 1e-15 && q.1 > 0.1 && q.1 < 0.7);
}

#[test]
fn powers_and_square_roots() {
    let mut rng = SplitMix64::new(11);
    for _ in 0..500 {
        let t = random_rotation(&mut rng);
        let s = t.sqrt();
        assert!((s * s).approx_eq(&t, 4.0 * EPS));
        assert!(s.approx_eq(&t.powf(0.5), 4.0 * EPS));
        assert!(t.powf(1.0).approx_eq(&t, 4.0 * EPS));
        assert!(t.powf(0.0).approx_eq(&Rotation::IDENTITY, 0.0));
        assert!((t.powf(0.3) * t.powf(0.4)).approx_eq(&t.powf(0.7), 8.0 * EPS));
        assert!(t.powf(-1.0).approx_eq(&t.inverse(), 4.0 * EPS));
        let back = Rotation::exp(t.log()).unwrap();
        assert!(
            (back.quat() - t.quat()).length() < 4.0 * EPS,
            "exp∘log keeps the sign"
        );
        assert!((2.0 * t.canonical().log() - t.to_rotation_vector()).length() < 8.0 * EPS);
    }
    assert_eq!(Rotation::IDENTITY.negated().log(), DVec3::X * PI);
    assert!(Rotation::exp(DVec3::new(f64::NAN, 0.0, 0.0)).is_err());
}

/// Finite-difference angular velocity of the spline just left and right of `t`.
fn one_sided_velocities(spline: &Spline, t: f64, h: f64) -> (DVec3, DVec3) {
    let at = spline.sample(t);
    let left = (at * spline.sample(t - h).inverse()).to_rotation_vector() / h;
    let right = (spline.sample(t + h) * at.inverse()).to_rotation_vector() / h;
    (left, right)
}

#[test]
fn spline_interpolates_and_is_c1() {
    let mut rng = SplitMix64::new(12);
    let keys: Vec<Rotation> = (0..6).map(|_| random_rotation(&mut rng)).collect();
    let spline = Spline::new(&keys).unwrap();
    assert_eq!(spline.len(), 6);
    for (i, k) in keys.iter().enumerate() {
        assert!(spline.sample(i as f64).approx_eq(k, 1e-14), "key {i}");
    }
    let h = 1e-6;
    for i in 1..5 {
        let (l, r) = one_sided_velocities(&spline, f64::from(i), h);
        assert!(
            (l - r).length() < 1e-4 * (1.0 + l.length()),
            "kink at {i}: {l} vs {r}"
        );
    }
    // The check can see a kink: piecewise slerp through the same keys has one.
    let kinked = |t: f64| {
        let i = if t < 2.0 { 1 } else { 2 };
        slerp(&keys[i], &keys[i + 1], t - f64::from(i as u8))
    };
    let at = kinked(2.0);
    let l = (at * kinked(2.0 - h).inverse()).to_rotation_vector() / h;
    let r = (kinked(2.0 + h) * at.inverse()).to_rotation_vector() / h;
    assert!((l - r).length() > 1e-2);
    assert!(spline.sample(-1.0).approx_eq(&keys[0], 1e-15));
    assert!(spline.sample(f64::NAN).approx_eq(&keys[0], 1e-15));
    assert!(spline.sample(99.0).approx_eq(&keys[5], 1e-14));
}

#[test]
fn spline_edge_cases() {
    assert!(Spline::new(&[]).is_err());
    let one = Spline::new(&[Rotation::elementary(Axis::X, 1.0)]).unwrap();
    assert!(
        one.sample(0.3)
            .approx_eq(&Rotation::elementary(Axis::X, 1.0), 0.0)
    );
    let two = Spline::new(&[
        Rotation::IDENTITY,
        Rotation::elementary(Axis::Z, 1.0).negated(),
    ])
    .unwrap();
    assert!(
        two.sample(0.5)
            .approx_eq(&Rotation::elementary(Axis::Z, 0.5), 1e-15)
    );
}

#[test]
fn mean_of_a_symmetric_cloud_is_its_centre() {
    let mut rng = SplitMix64::new(13);
    let centre = random_rotation(&mut rng);
    let mut cloud = Vec::new();
    for axis in [DVec3::X, DVec3::Y, DVec3::Z] {
        for angle in [0.3, -0.3] {
            let r = Rotation::from_axis_angle(axis, angle).unwrap() * centre;
            cloud.push(if angle > 0.0 { r } else { r.negated() });
        }
    }
    assert!(mean(&cloud).unwrap().approx_eq(&centre, 1e-14));
    assert!(mean(&[centre]).unwrap().approx_eq(&centre, 4.0 * EPS));
    assert!(mean(&[]).is_err());
}

#[test]
fn random_rotations_are_uniform_and_seeded() {
    let mut rng = SplitMix64::new(14);
    let n = 100_000;
    let mut sums = [0.0; 4];
    for _ in 0..n {
        let q = random_rotation(&mut rng).wxyz();
        for (s, c) in sums.iter_mut().zip(q) {
            *s += c * c;
        }
    }
    for s in sums {
        assert!((s / f64::from(n) - 0.25).abs() < 0.005, "{sums:?}");
    }
    let a: Vec<_> = (0..5).map(|_| SplitMix64::new(99).next_u64()).collect();
    assert!(a.windows(2).all(|w| w[0] == w[1]));
    let mut r = SplitMix64::new(0);
    assert!((0..1000).all(|_| (0.0..1.0).contains(&r.next_f64())));
}
