//! Wahba's problem: `align_vectors`.
#![allow(clippy::unwrap_used, reason = "tests: a panic is the failure report")]

use std::f64::consts::PI;

use rotlab_core::align::{VectorPair, align_vectors};
use rotlab_core::{DVec3, ErrorKind, Rotation, SplitMix64, random_rotation};

fn random_vector(rng: &mut SplitMix64) -> DVec3 {
    DVec3::new(
        rng.range(-2.0, 2.0),
        rng.range(-2.0, 2.0),
        rng.range(-2.0, 2.0),
    )
}

#[test]
fn recovers_a_known_rotation_from_three_exact_pairs() {
    let mut rng = SplitMix64::new(20);
    for _ in 0..200 {
        let r = random_rotation(&mut rng);
        let pairs: Vec<VectorPair> = (0..3)
            .map(|_| {
                let b = random_vector(&mut rng);
                VectorPair::new(b, r.apply(b))
            })
            .collect();
        let found = align_vectors(&pairs).unwrap();
        assert!(
            found.rotation.approx_eq(&r, 1e-12),
            "{:?} vs {r:?}",
            found.rotation
        );
        assert!(found.rms < 1e-12 && found.rssd < 1e-12);
    }
}

#[test]
fn two_pairs_suffice_and_weights_matter() {
    let r = Rotation::from_axis_angle(DVec3::new(1.0, -1.0, 0.5), 2.0).unwrap();
    let pairs = [DVec3::X, DVec3::Y].map(|b| VectorPair::new(b, r.apply(b)));
    assert!(align_vectors(&pairs).unwrap().rotation.approx_eq(&r, 1e-14));
    // Inconsistent data: the heavier pair is matched more closely.
    let mut bad = [
        VectorPair::new(DVec3::X, DVec3::X),
        VectorPair::new(DVec3::Y, DVec3::Z),
    ];
    bad[0].weight = 100.0;
    let fit = align_vectors(&bad).unwrap();
    let err0 = (fit.rotation.apply(DVec3::X) - DVec3::X).length();
    let err1 = (fit.rotation.apply(DVec3::Y) - DVec3::Z).length();
    assert!(err0 < err1);
    assert!(fit.rms > 0.0 && (fit.rssd - fit.rms * 101f64.sqrt()).abs() < 1e-12);
}

#[test]
fn one_pair_gives_the_smallest_rotation() {
    let mut rng = SplitMix64::new(21);
    for _ in 0..200 {
        let (b, a) = (random_vector(&mut rng), random_vector(&mut rng));
        let r = align_vectors(&[VectorPair::new(b, a)]).unwrap().rotation;
        assert!((r.apply(b.normalize()) - a.normalize()).length() < 1e-14);
        let angle = b.angle_between(a);
        assert!((r.to_axis_angle().1 - angle).abs() < 1e-12);
    }
    for b in [
        DVec3::X,
        DVec3::new(0.0, 3.0, 0.0),
        DVec3::new(1.0, 2.0, 3.0),
    ] {
        let r = align_vectors(&[VectorPair::new(b, -b)]).unwrap().rotation;
        assert!((r.apply(b) + b).length() < 1e-14, "antiparallel {b}");
        assert!((r.to_axis_angle().1 - PI).abs() < 1e-15);
        let same = align_vectors(&[VectorPair::new(b, 2.0 * b)])
            .unwrap()
            .rotation;
        assert!(same.approx_eq(&Rotation::IDENTITY, 1e-15));
    }
    // Nearly opposite: still takes b to a.
    let b = DVec3::X;
    let a = DVec3::new(-1.0, 1e-9, 0.0);
    let r = align_vectors(&[VectorPair::new(b, a)]).unwrap().rotation;
    assert!((r.apply(b) - a.normalize()).length() < 1e-14);
}

#[test]
fn degenerate_input_is_explained() {
    let msg = |pairs: &[VectorPair]| align_vectors(pairs).unwrap_err().to_string();
    assert_eq!(msg(&[]), "no vector pairs given");
    let zero = VectorPair::new(DVec3::ZERO, DVec3::X);
    assert!(msg(&[zero]).contains("pair 1: the before vector is zero"));
    let nan = VectorPair::new(DVec3::X, DVec3::new(f64::NAN, 0.0, 0.0));
    assert!(msg(&[VectorPair::new(DVec3::X, DVec3::Y), nan]).starts_with("pair 2:"));
    let mut neg = VectorPair::new(DVec3::X, DVec3::Y);
    neg.weight = -1.0;
    assert!(msg(&[neg]).contains("weight must be ≥ 0"));
    neg.weight = 0.0;
    assert_eq!(msg(&[neg]), "all weights are zero");
    let collinear = [
        VectorPair::new(DVec3::X, DVec3::Y),
        VectorPair::new(DVec3::new(-2.0, 0.0, 0.0), DVec3::new(0.0, -2.0, 0.0)),
    ];
    assert!(
        msg(&collinear).contains("lie on one line"),
        "{}",
        msg(&collinear)
    );
    let kind = align_vectors(&collinear).unwrap_err().kind();
    assert_eq!(kind, ErrorKind::Alignment);
}
