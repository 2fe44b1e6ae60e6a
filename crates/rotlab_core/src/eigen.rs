//! A small symmetric eigen-solver (cyclic Jacobi), enough for 3×3 and 4×4.

/// Eigenvalues and eigenvectors of the symmetric matrix `a` (row-major).
///
/// Returns `(values, vectors)` where column `i` of `vectors` (`vectors[row][i]`)
/// is the unit eigenvector for `values[i]`. Only the upper triangle's symmetry
/// is assumed, not checked. Cyclic Jacobi is slow for big matrices but for
/// N ≤ 4 it converges in a handful of sweeps to full f64 accuracy.
pub(crate) fn symmetric_eigen<const N: usize>(mut a: [[f64; N]; N]) -> ([f64; N], [[f64; N]; N]) {
    let mut v = [[0.0; N]; N];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    let norm2: f64 = a.iter().flatten().map(|x| x * x).sum();
    for _sweep in 0..64 {
        let off2: f64 = (0..N)
            .flat_map(|p| (p + 1..N).map(move |q| (p, q)))
            .map(|(p, q)| a[p][q] * a[p][q])
            .sum();
        if off2 <= f64::MIN_POSITIVE || off2 <= 1e-40 * norm2 {
            break;
        }
        for p in 0..N {
            for q in p + 1..N {
                rotate_away(&mut a, &mut v, p, q);
            }
        }
    }
    let mut values = [0.0; N];
    for (i, value) in values.iter_mut().enumerate() {
        *value = a[i][i];
    }
    (values, v)
}

/// One Jacobi rotation zeroing `a[p][q]`: `a ← Pᵀ a P`, `v ← v P`.
fn rotate_away<const N: usize>(a: &mut [[f64; N]; N], v: &mut [[f64; N]; N], p: usize, q: usize) {
    let apq = a[p][q];
    if apq == 0.0 {
        return;
    }
    let theta = (a[q][q] - a[p][p]) / (2.0 * apq);
    let t = if theta.abs() > 1e150 {
        0.5 / theta
    } else {
        theta.signum() / (theta.abs() + theta.mul_add(theta, 1.0).sqrt())
    };
    let c = 1.0 / t.mul_add(t, 1.0).sqrt();
    let s = t * c;
    for row in a.iter_mut() {
        let (kp, kq) = (row[p], row[q]);
        row[p] = c * kp - s * kq;
        row[q] = s * kp + c * kq;
    }
    let (rp, rq) = (a[p], a[q]);
    a[p] = std::array::from_fn(|k| c * rp[k] - s * rq[k]);
    a[q] = std::array::from_fn(|k| s * rp[k] + c * rq[k]);
    for row in v.iter_mut() {
        let (kp, kq) = (row[p], row[q]);
        row[p] = c * kp - s * kq;
        row[q] = s * kp + c * kq;
    }
}

/// The unit eigenvector of the largest eigenvalue of the symmetric `a`, and
/// that eigenvalue.
pub(crate) fn top_eigenvector<const N: usize>(a: [[f64; N]; N]) -> ([f64; N], f64) {
    let (values, vectors) = symmetric_eigen(a);
    let mut best = 0;
    for i in 1..N {
        if values[i] > values[best] {
            best = i;
        }
    }
    let mut out = [0.0; N];
    for (i, x) in out.iter_mut().enumerate() {
        *x = vectors[i][best];
    }
    (out, values[best])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diagonalises_a_known_matrix() {
        let a = [[2.0, 1.0, 0.0], [1.0, 2.0, 0.0], [0.0, 0.0, 5.0]];
        let (values, vectors) = symmetric_eigen(a);
        let mut sorted = values;
        sorted.sort_by(f64::total_cmp);
        for (got, want) in sorted.iter().zip([1.0, 3.0, 5.0]) {
            assert!((got - want).abs() < 1e-14, "{sorted:?}");
        }
        for i in 0..3 {
            for r in 0..3 {
                let av: f64 = (0..3).map(|c| a[r][c] * vectors[c][i]).sum();
                assert!((av - values[i] * vectors[r][i]).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn top_of_four_by_four() {
        let a = [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 3.0, 0.0, 0.0],
            [0.0, 0.0, -2.0, 0.0],
            [0.0, 0.0, 0.0, 0.5],
        ];
        let (v, value) = top_eigenvector(a);
        assert!((value - 3.0).abs() < 1e-15);
        assert!((v[1].abs() - 1.0).abs() < 1e-15);
    }
}
