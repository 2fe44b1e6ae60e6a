//! `nearest_rotation` against an independent SVD (nalgebra's): the special
//! orthogonal polar factor `U·diag(1, 1, det UVᵀ)·Vᵀ`.
#![allow(clippy::unwrap_used, reason = "tests: a panic is the failure report")]

use nalgebra as na;
use rotlab_core::{DMat3, SplitMix64, nearest_rotation};

fn svd_nearest(m: DMat3) -> na::Matrix3<f64> {
    let a = na::Matrix3::from_fn(|r, c| m.col(c)[r]);
    let svd = a.svd(true, true);
    let (u, v_t) = (svd.u.unwrap(), svd.v_t.unwrap());
    let d = (u * v_t).determinant().signum();
    u * na::Matrix3::from_diagonal(&na::Vector3::new(1.0, 1.0, d)) * v_t
}

#[test]
fn matches_the_svd_polar_factor() {
    let mut rng = SplitMix64::new(40);
    let mut checked = 0;
    for _ in 0..500 {
        let m = DMat3::from_cols_array(&[0; 9].map(|_| rng.range(-1.0, 1.0)));
        let want = svd_nearest(m);
        // Skip the rare nearly non-unique cases (two small singular values).
        let s = na::Matrix3::from_fn(|r, c| m.col(c)[r]).singular_values();
        if s[2] + s[1] < 1e-3 * s[0] {
            continue;
        }
        let (r, distance) = nearest_rotation(m).unwrap();
        let got = r.to_matrix();
        let err = (0..3)
            .flat_map(|i| (0..3).map(move |j| (i, j)))
            .map(|(i, j)| (got.col(j)[i] - want[(i, j)]).abs())
            .fold(0.0, f64::max);
        assert!(err < 1e-9, "{m:?}: error {err}");
        let direct = (0..3)
            .flat_map(|i| (0..3).map(move |j| (i, j)))
            .map(|(i, j)| (m.col(j)[i] - want[(i, j)]).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!((distance - direct).abs() < 1e-9);
        checked += 1;
    }
    assert!(checked > 400);
}
