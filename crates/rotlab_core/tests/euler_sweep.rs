//! Sweeps over all 24 conventions: random angles, and the middle angle
//! 1e-3 … 1e-12 from each lock and exactly at it. Quaternions are compared up
//! to sign, matrices entry by entry, in multiples of `f64::EPSILON`.
#![allow(clippy::unwrap_used, reason = "tests: a panic is the failure report")]

use std::f64::consts::{FRAC_PI_2, PI};

use rotlab_core::{Axis, DMat3, DVec3, EulerConvention, Rotation, SplitMix64, random_rotation};

mod support;
use support::EPS;

/// The notes' `X_α`, `Y_β`, `Z_γ`, written out independently of the library.
fn notes_matrix(axis: Axis, t: f64) -> DMat3 {
    let (s, c) = t.sin_cos();
    let rows = match axis {
        Axis::X => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        Axis::Y => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        Axis::Z => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    };
    DMat3::from_cols_array_2d(&rows).transpose()
}

fn expected_matrix(conv: EulerConvention, angles: [f64; 3]) -> DMat3 {
    let m = |i: usize| notes_matrix(conv.axes[i], angles[i]);
    if conv.intrinsic {
        m(0) * m(1) * m(2)
    } else {
        m(2) * m(1) * m(0)
    }
}

fn middle_angles(conv: EulerConvention, rng: &mut SplitMix64) -> Vec<f64> {
    let locks = if conv.is_proper() {
        [0.0, PI]
    } else {
        [-FRAC_PI_2, FRAC_PI_2]
    };
    let mut out = vec![rng.range(locks[0], locks[1])];
    for lock in locks {
        for delta in [1e-3, 1e-6, 1e-9, 1e-12, 0.0] {
            out.push(if lock > 0.0 {
                lock - delta
            } else {
                lock + delta
            });
        }
    }
    out
}

#[test]
fn from_euler_matches_the_notes_matrices() {
    let mut rng = SplitMix64::new(30);
    for conv in EulerConvention::ALL {
        for _ in 0..200 {
            let angles = [rng.range(-PI, PI), rng.range(-PI, PI), rng.range(-PI, PI)];
            let got = Rotation::from_euler(conv, angles).unwrap().to_matrix();
            assert!(
                support::matrix_error(got, expected_matrix(conv, angles)) < 8.0 * EPS,
                "{conv}"
            );
        }
    }
}

#[test]
fn sweep_round_trips_within_4_and_12_eps() {
    let mut rng = SplitMix64::new(31);
    let (mut worst_q, mut worst_m) = (0.0_f64, 0.0_f64);
    for conv in EulerConvention::ALL {
        for _ in 0..400 {
            for middle in middle_angles(conv, &mut rng) {
                let angles = [rng.range(-PI, PI), middle, rng.range(-PI, PI)];
                let q = Rotation::from_euler(conv, angles).unwrap();
                let e = q.to_euler(conv);
                let [a, b, c] = e.angles;
                assert!(a > -PI && a <= PI && c > -PI && c <= PI);
                let range = if conv.is_proper() {
                    0.0..=PI
                } else {
                    -FRAC_PI_2..=FRAC_PI_2
                };
                assert!(range.contains(&b), "{conv}: {b}");
                let back = Rotation::from_euler(conv, e.angles).unwrap();
                worst_q = worst_q.max(q.max_abs_diff(&back) / EPS);
                let m = q.to_matrix();
                let via = Rotation::from_matrix(m).unwrap().to_euler(conv).angles;
                worst_m = worst_m.max(
                    support::matrix_error(m, Rotation::from_euler(conv, via).unwrap().to_matrix())
                        / EPS,
                );
            }
        }
    }
    assert!(worst_q <= 4.0, "quaternion round trip {worst_q} eps");
    assert!(worst_m <= 12.0, "matrix round trip {worst_m} eps");
}

#[test]
fn margin_is_accurate_near_lock() {
    for conv in EulerConvention::ALL {
        let locks = if conv.is_proper() {
            [0.0, PI]
        } else {
            [-FRAC_PI_2, FRAC_PI_2]
        };
        for lock in locks {
            for delta in [1e-3, 1e-6, 1e-9] {
                let middle = if lock > 0.0 {
                    lock - delta
                } else {
                    lock + delta
                };
                let e = Rotation::from_euler(conv, [0.3, middle, -1.2])
                    .unwrap()
                    .to_euler(conv);
                // The middle angle itself is only representable to ~1e-16 absolute.
                assert!(
                    (e.gimbal.margin - delta).abs() < 1e-15,
                    "{conv} {lock} {delta}: {}",
                    e.gimbal.margin
                );
                assert!(!e.gimbal.locked);
            }
        }
    }
}

#[test]
fn identity_and_axis_turns() {
    for conv in EulerConvention::ALL {
        let e = Rotation::IDENTITY.to_euler(conv);
        let back = Rotation::from_euler(conv, e.angles).unwrap();
        assert!(back.approx_eq(&Rotation::IDENTITY, 4.0 * EPS), "{conv}");
        for axis in [DVec3::X, DVec3::Y, DVec3::Z] {
            for angle in [PI, -FRAC_PI_2, 1e-10] {
                let r = Rotation::from_axis_angle(axis, angle).unwrap();
                let back = Rotation::from_euler(conv, r.to_euler(conv).angles).unwrap();
                assert!(back.approx_eq(&r, 4.0 * EPS), "{conv} {axis} {angle}");
            }
        }
    }
}

#[test]
fn every_angle_lies_in_the_stated_range() {
    let mut rng = SplitMix64::new(18);
    for conv in EulerConvention::ALL {
        let mut rotations: Vec<Rotation> = (0..500).map(|_| random_rotation(&mut rng)).collect();
        for middle in middle_angles(conv, &mut rng) {
            for outer in [-PI, -FRAC_PI_2, 0.0, FRAC_PI_2, PI] {
                rotations.push(Rotation::from_euler(conv, [outer, middle, -outer]).unwrap());
                rotations.push(Rotation::from_euler(conv, [outer, middle, outer]).unwrap());
            }
        }
        for axis in Axis::ALL {
            for t in [-PI, -1.0, 0.0, 1.0, PI] {
                rotations.push(Rotation::elementary(axis, t));
            }
        }
        for r in rotations {
            for (sign, r) in [(1, r), (-1, r.negated())] {
                let e = r.to_euler(conv);
                for (i, a) in e.angles.into_iter().enumerate() {
                    let (lo, hi) = conv.angle_range(i);
                    let (lo_deg, hi_deg) = conv.angle_range_degrees(i);
                    assert!(lo <= a && a <= hi, "{conv} angle {i} = {a} ({sign}q)");
                    if i != 1 {
                        assert!(a > lo, "{conv} angle {i} = {a}: −π is excluded");
                    }
                    assert!(lo_deg <= a.to_degrees() && a.to_degrees() <= hi_deg);
                }
            }
        }
    }
}
