//! Long chains of compositions stay unit quaternions and proper rotations (no drift).

use rotlab_core::{Rotation, SplitMix64, matrix_check, random_rotation};

#[test]
fn a_million_compositions_keep_the_norm_within_4_eps() {
    let mut rng = SplitMix64::new(0x000D_21F7);
    // A few generators, reused so the chain is long but cheap; small and large angles both.
    let steps: Vec<Rotation> = (0..16).map(|_| random_rotation(&mut rng)).collect();
    let mut r = Rotation::IDENTITY;
    let mut worst = 0.0_f64;
    for i in 0..1_000_000 {
        r = steps[i % steps.len()].after(&r);
        let q = r.quat();
        worst = worst.max((q.length() - 1.0).abs());
    }
    assert!(
        worst <= 4.0 * f64::EPSILON,
        "‖q‖ drifted by {:.2} eps",
        worst / f64::EPSILON
    );
    let check = matrix_check(r.to_matrix());
    assert!(
        check.det > 0.0 && (check.det - 1.0).abs() < 1e-13,
        "det = {}",
        check.det
    );
    assert!(
        check.orthogonality_error < 1e-13,
        "‖MᵀM − I‖ = {}",
        check.orthogonality_error
    );
}
