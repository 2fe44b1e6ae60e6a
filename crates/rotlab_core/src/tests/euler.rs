//! Unit tests of the Euler conventions: names, formulas, round trips, gimbal lock and the rings.

use super::*;

#[test]
fn all_conventions_are_distinct_ordered_and_parse_back() {
    let names: Vec<String> = EulerConvention::ALL
        .iter()
        .map(EulerConvention::name)
        .collect();
    assert_eq!(&names[..6], ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx"]);
    assert_eq!(&names[6..12], ["xyx", "xzx", "yxy", "yzy", "zxz", "zyz"]);
    assert_eq!(names[12], "XYZ");
    assert_eq!(names[23], "ZYZ");
    for conv in EulerConvention::ALL {
        assert_eq!(EulerConvention::parse(&conv.name()).unwrap(), conv);
        assert_eq!(conv.to_string(), conv.name());
    }
    let set: std::collections::HashSet<_> = EulerConvention::ALL.iter().collect();
    assert_eq!(set.len(), 24);
}

#[test]
fn convention_parse_errors_are_clear() {
    let bad = EulerConvention::parse("xyq").unwrap_err().to_string();
    assert_eq!(
        bad,
        "unknown convention 'xyq' (use three letters from x, y, z, e.g. xyz or ZYX)"
    );
    assert!(
        EulerConvention::parse("xyzx")
            .unwrap_err()
            .to_string()
            .contains("unknown")
    );
    assert!(EulerConvention::parse("").is_err());
    assert!(
        EulerConvention::parse("Xyz")
            .unwrap_err()
            .to_string()
            .contains("mixes cases")
    );
    assert!(
        EulerConvention::parse("zzy")
            .unwrap_err()
            .to_string()
            .contains("adjacent")
    );
    assert!(
        EulerConvention::parse("XYY")
            .unwrap_err()
            .to_string()
            .contains("adjacent")
    );
}

#[test]
fn formulas_and_descriptions() {
    let zxz = EulerConvention::parse("zxz").unwrap();
    assert_eq!(zxz.formula(), "R = Rz(γ)·Rx(β)·Rz(α)");
    assert!(zxz.is_proper() && !EulerConvention::NOTES_XYZ.is_proper());
    assert_eq!(
        EulerConvention::NOTES_XYZ.describe(),
        "extrinsic x-y-z: about the fixed world axes x, then y, then z"
    );
    assert!(
        EulerConvention::parse("ZYX")
            .unwrap()
            .describe()
            .starts_with("intrinsic Z-Y-X")
    );
}

#[test]
fn every_convention_matches_its_formula() {
    let mut rng = SplitMix64::new(6);
    for conv in EulerConvention::ALL {
        let angles = [rng.range(-PI, PI), rng.range(-PI, PI), rng.range(-PI, PI)];
        let r = Rotation::from_euler(conv, angles).unwrap();
        let e = |i: usize| Rotation::elementary(conv.axes[i], angles[i]);
        let want = if conv.intrinsic {
            e(0) * e(1) * e(2)
        } else {
            e(2) * e(1) * e(0)
        };
        assert!(r.approx_eq(&want, 4.0 * EPS), "{conv}");
        // Intrinsic ABC at (α, β, γ) is extrinsic cba at (γ, β, α).
        let reversed = EulerConvention {
            axes: [conv.axes[2], conv.axes[1], conv.axes[0]],
            intrinsic: !conv.intrinsic,
        };
        let other = Rotation::from_euler(reversed, [angles[2], angles[1], angles[0]]).unwrap();
        assert!(r.approx_eq(&other, 4.0 * EPS), "{conv}");
    }
    assert!(Rotation::from_euler(EulerConvention::NOTES_XYZ, [0.0, f64::NAN, 0.0]).is_err());
}

fn check_round_trip(conv: EulerConvention, angles: [f64; 3]) -> (f64, f64) {
    let r = Rotation::from_euler(conv, angles).unwrap();
    let e = r.to_euler(conv);
    let back = Rotation::from_euler(conv, e.angles).unwrap();
    let [a, b, c] = e.angles;
    assert!(
        a > -PI && a <= PI && c > -PI && c <= PI,
        "{conv} {angles:?} -> {:?}",
        e.angles
    );
    if conv.is_proper() {
        assert!((0.0..=PI).contains(&b), "{conv} {angles:?} -> {b}");
    } else {
        assert!(
            (-FRAC_PI_2..=FRAC_PI_2).contains(&b),
            "{conv} {angles:?} -> {b}"
        );
    }
    let m = r.to_matrix();
    let from_m = Rotation::from_matrix(m).unwrap();
    let m_back = Rotation::from_euler(conv, from_m.to_euler(conv).angles)
        .unwrap()
        .to_matrix();
    (
        r.max_abs_diff(&back) / EPS,
        support::matrix_error(m, m_back) / EPS,
    )
}

#[test]
fn euler_round_trips_everywhere_including_near_and_at_lock() {
    let mut rng = SplitMix64::new(7);
    let mut worst = (0.0_f64, 0.0_f64);
    for conv in EulerConvention::ALL {
        for _ in 0..300 {
            let middle = if conv.is_proper() {
                rng.range(0.0, PI)
            } else {
                rng.range(-FRAC_PI_2, FRAC_PI_2)
            };
            let angles = [rng.range(-PI, PI), middle, rng.range(-PI, PI)];
            let (q, m) = check_round_trip(conv, angles);
            worst = (worst.0.max(q), worst.1.max(m));
            for lock in locks(conv) {
                for delta in [1e-3, 1e-6, 1e-9, 1e-12, 0.0] {
                    let angles = [
                        rng.range(-PI, PI),
                        toward_inside(lock, delta),
                        rng.range(-PI, PI),
                    ];
                    let (q, m) = check_round_trip(conv, angles);
                    worst = (worst.0.max(q), worst.1.max(m));
                }
            }
        }
    }
    assert!(
        worst.0 <= 4.0 && worst.1 <= 12.0,
        "worst quat {} eps, matrix {} eps",
        worst.0,
        worst.1
    );
}

/// A quaternion at which `conv`'s decomposition is exactly degenerate.
fn exactly_locked(conv: EulerConvention, at_zero: bool, t: f64) -> Rotation {
    let seq = if conv.intrinsic {
        [conv.axes[2], conv.axes[1], conv.axes[0]]
    } else {
        conv.axes
    };
    let (i, j) = (seq[0].index(), seq[1].index());
    let proper = seq[0] == seq[2];
    let k = if proper { 3 - i - j } else { seq[2].index() };
    let sign = if (i + 1) % 3 == j { 1.0 } else { -1.0 };
    let (s, c) = t.sin_cos();
    let mut q = [0.0; 4]; // w, x, y, z
    if proper {
        // Zero side: c = q_j = 0, d = q_k = 0. π side: a = w = 0, b = q_i = 0.
        if at_zero {
            (q[0], q[1 + i]) = (c, s);
        } else {
            (q[1 + j], q[1 + k]) = (c, s);
        }
    } else if at_zero {
        // c = q_j + w = 0, d = sign q_k − q_i = 0.
        (q[0], q[1 + j], q[1 + i], q[1 + k]) = (c, -c, s, sign * s);
    } else {
        // a = w − q_j = 0, b = q_i + sign q_k = 0.
        (q[0], q[1 + j], q[1 + i], q[1 + k]) = (c, c, s, -sign * s);
    }
    Rotation::from_quat_wxyz(q).unwrap()
}

#[test]
fn exact_lock_is_reported_with_third_angle_zero() {
    for conv in EulerConvention::ALL {
        for at_zero in [true, false] {
            for t in [0.3, -2.0, 1.0] {
                let r = exactly_locked(conv, at_zero, t);
                let e = r.to_euler(conv);
                assert!(e.gimbal.locked, "{conv} {at_zero} {t}");
                assert_eq!(e.gimbal.margin, 0.0);
                assert_eq!(e.angles[2], 0.0);
                let back = Rotation::from_euler(conv, e.angles).unwrap();
                assert!(r.max_abs_diff(&back) <= 4.0 * EPS, "{conv}: {:?}", e.angles);
            }
        }
    }
}

#[test]
fn not_locked_unless_exactly_degenerate() {
    for conv in EulerConvention::ALL {
        for lock in locks(conv) {
            let r = Rotation::from_euler(conv, [0.4, toward_inside(lock, 1e-12), -0.9]).unwrap();
            let g = r.to_euler(conv).gimbal;
            assert!(!g.locked, "{conv}");
            assert!((g.margin - 1e-12).abs() < 1e-15, "{conv}: {}", g.margin);
        }
    }
}

#[test]
fn surviving_combination_is_the_one_that_is_determined() {
    for conv in EulerConvention::ALL {
        for lock in locks(conv) {
            let (a, c) = (0.7, -0.4);
            let r = Rotation::from_euler(conv, [a, lock, c]).unwrap();
            let report = r.to_euler(conv).gimbal;
            assert!(report.margin < 1e-15);
            let d = 0.9;
            // Keep the surviving combination fixed: Sum → (a + d, c − d); Difference → (a + d, c + d).
            let c2 = match report.survives {
                Surviving::Sum => c - d,
                Surviving::Difference => c + d,
            };
            let moved = Rotation::from_euler(conv, [a + d, lock, c2]).unwrap();
            assert!(
                r.approx_eq(&moved, 8.0 * EPS),
                "{conv} at {lock}: {:?}",
                report.survives
            );
            // ...while the other combination changes the rotation.
            let c3 = match report.survives {
                Surviving::Sum => c + d,
                Surviving::Difference => c - d,
            };
            let other = Rotation::from_euler(conv, [a + d, lock, c3]).unwrap();
            assert!(r.angle_to(&other) > 0.1, "{conv}");
        }
    }
    let xyz = EulerConvention::NOTES_XYZ;
    let at = |beta: f64| {
        Rotation::from_euler(xyz, [0.0, beta, 0.0])
            .unwrap()
            .to_euler(xyz)
            .gimbal
            .survives
    };
    assert_eq!(
        at(-FRAC_PI_2),
        Surviving::Sum,
        "notes: β = −π/2 leaves γ + α"
    );
    assert_eq!(
        at(FRAC_PI_2),
        Surviving::Difference,
        "notes: β = π/2 leaves γ − α"
    );
    assert!(
        Surviving::Difference
            .describe(xyz)
            .starts_with("only γ − α is determined")
    );
    assert!(
        Surviving::Sum
            .describe(xyz)
            .starts_with("only α + γ is determined")
    );
}

/// The notes (§5): "when cos β is nonzero but close to zero, numerical procedures to determine α
/// and γ are imprecise". By finite differences of `to_euler`: a small body rotation δ moves α and
/// γ by at most δ·`angle_sensitivity(β)`, and by that much about the direction no ring turns
/// about (outer spin axis × middle spin axis), while short of the lock the angles stay unique.
#[test]
fn notes_near_lock_angles_are_imprecise_by_the_angle_sensitivity() {
    let delta = 1e-9;
    let mut rng = SplitMix64::new(23);
    for conv in EulerConvention::ALL {
        for lock in locks(conv) {
            for margin_degrees in [0.1, 0.5, 1.0, 10.0] {
                let beta = toward_inside(lock, f64::to_radians(margin_degrees));
                let angles = [0.3, beta, -0.4];
                let r = Rotation::from_euler(conv, angles).unwrap();
                let e = r.to_euler(conv).angles;
                // Unique: the angles come back, not another triple.
                for (got, want) in e.iter().zip(angles) {
                    assert!((got - want).abs() < 1e-10, "{conv} β = {beta}: {e:?}");
                }
                let s = conv.angle_sensitivity(beta);
                // The first-order change of α and γ per radian of world-frame turn about `dir`.
                let rate = |dir: DVec3| {
                    let turn = Rotation::from_axis_angle(dir, delta).unwrap();
                    let moved = (turn * r).to_euler(conv).angles;
                    [
                        (moved[0] - e[0]).abs() / delta,
                        (moved[2] - e[2]).abs() / delta,
                    ]
                };
                let chain = conv.gimbal_chain(angles);
                let outer = chain[0].axis.unit();
                let middle = chain[0].frame.apply(chain[1].axis.unit());
                let worst = rate(outer.cross(middle).normalize());
                let most = worst[0].max(worst[1]);
                assert!(
                    (most / s - 1.0).abs() < 1e-4,
                    "{conv} β = {beta}: {worst:?} vs {s}"
                );
                for _ in 0..20 {
                    let dir = random_rotation(&mut rng).apply(DVec3::X);
                    for got in rate(dir) {
                        assert!(got <= s * (1.0 + 1e-4), "{conv} β = {beta}: {got} > {s}");
                    }
                }
            }
        }
    }
}

#[test]
fn gimbal_chain_builds_the_rotation_outer_ring_first() {
    let angles = [0.3, -0.8, 1.9];
    for conv in EulerConvention::ALL {
        let chain = conv.gimbal_chain(angles);
        let outer = if conv.intrinsic { 0 } else { 2 };
        assert_eq!(chain[0].angle_index, outer);
        assert_eq!(chain[2].angle_index, 2 - outer);
        assert_eq!(chain[0].axis, conv.axes[outer]);
        let inner = Rotation::from_euler(conv, angles).unwrap();
        assert!(chain[2].frame.approx_eq(&inner, 4.0 * EPS), "{conv}");
        let first = Rotation::elementary(chain[0].axis, angles[outer]);
        assert!(chain[0].frame.approx_eq(&first, 0.0));
        let mid = first * Rotation::elementary(chain[1].axis, angles[1]);
        assert!(chain[1].frame.approx_eq(&mid, 4.0 * EPS));
    }
}

#[test]
fn nearest_rotation_recovers_and_corrects() {
    let mut rng = SplitMix64::new(8);
    for _ in 0..200 {
        let r = random_rotation(&mut rng);
        let (got, dist) = nearest_rotation(r.to_matrix()).unwrap();
        assert!(got.max_abs_diff(&r) < 8.0 * EPS && dist < 1e-14);
        let noisy =
            r.to_matrix() * 1.5 + DMat3::from_cols_array(&[0; 9].map(|_| rng.range(-1e-3, 1e-3)));
        let (got, _) = nearest_rotation(noisy).unwrap();
        assert!(got.angle_to(&r) < 1e-2);
    }
    // A reflection maps to a rotation at distance 2 (one column flipped).
    let (got, dist) = nearest_rotation(DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0))).unwrap();
    assert!((dist - 2.0).abs() < 1e-14, "{dist}");
    assert!((matrix_check(got.to_matrix()).det - 1.0).abs() < 1e-14);
    assert!(nearest_rotation(DMat3::ZERO).is_ok());
    assert!(nearest_rotation(DMat3::from_diagonal(DVec3::splat(f64::NAN))).is_err());
}
