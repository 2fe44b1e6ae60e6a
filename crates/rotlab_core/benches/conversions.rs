//! `rotlab_core`'s conversions beside glam's `DQuat` and nalgebra's
//! `UnitQuaternion` doing the same job.
//!
//! `cargo bench -p rotlab_core --bench conversions`
//!
//! Each measurement runs the operation over the same 64 random rotations.
//! Conventions are matched: glam's `EulerRot::XYZ` is intrinsic
//! `Rx·Ry·Rz` (our `"XYZ"`); nalgebra's `euler_angles` is roll-pitch-yaw,
//! `Rz·Ry·Rx` (our extrinsic `"xyz"`).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use glam::EulerRot;
use nalgebra as na;
use rotlab_core::interp::slerp;
use rotlab_core::{DMat3, DQuat, DVec3, EulerConvention, Rotation, SplitMix64, random_rotation};

const N: usize = 64;

struct Inputs {
    ours: Vec<Rotation>,
    glam: Vec<DQuat>,
    na: Vec<na::UnitQuaternion<f64>>,
    angles: Vec<[f64; 3]>,
    matrices: Vec<DMat3>,
    na_matrices: Vec<na::Rotation3<f64>>,
    vectors: Vec<DVec3>,
}

fn inputs() -> Inputs {
    let mut rng = SplitMix64::new(42);
    let ours: Vec<Rotation> = (0..N).map(|_| random_rotation(&mut rng)).collect();
    let glam: Vec<DQuat> = ours.iter().map(Rotation::quat).collect();
    let na: Vec<_> = glam
        .iter()
        .map(|q| na::UnitQuaternion::new_unchecked(na::Quaternion::new(q.w, q.x, q.y, q.z)))
        .collect();
    let angles = (0..N)
        .map(|_| {
            [
                rng.range(-3.0, 3.0),
                rng.range(-1.5, 1.5),
                rng.range(-3.0, 3.0),
            ]
        })
        .collect();
    let matrices = ours.iter().map(Rotation::to_matrix).collect();
    let na_matrices = na.iter().map(|q| q.to_rotation_matrix()).collect();
    let vectors = (0..N)
        .map(|_| {
            DVec3::new(
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
            )
        })
        .collect();
    Inputs {
        ours,
        glam,
        na,
        angles,
        matrices,
        na_matrices,
        vectors,
    }
}

/// Runs `op` over every input, keeping each whole result alive.
fn each<T, R>(items: &[T], op: impl Fn(&T) -> R) {
    for item in items {
        black_box(op(black_box(item)));
    }
}

fn euler(c: &mut Criterion, x: &Inputs) {
    let xyz_intrinsic = EulerConvention::parse("XYZ").unwrap_or(EulerConvention::NOTES_XYZ);
    let xyz_extrinsic = EulerConvention::NOTES_XYZ;
    let mut g = c.benchmark_group("to_euler");
    g.bench_function("rotlab XYZ", |b| {
        b.iter(|| each(&x.ours, |r| r.to_euler(xyz_intrinsic).angles));
    });
    g.bench_function("rotlab xyz", |b| {
        b.iter(|| each(&x.ours, |r| r.to_euler(xyz_extrinsic).angles));
    });
    g.bench_function("rotlab xyz + report", |b| {
        b.iter(|| each(&x.ours, |r| r.to_euler(xyz_extrinsic)));
    });
    g.bench_function("glam XYZ", |b| {
        b.iter(|| each(&x.glam, |q| q.to_euler(EulerRot::XYZ)));
    });
    g.bench_function("nalgebra xyz", |b| {
        b.iter(|| each(&x.na, na::UnitQuaternion::euler_angles));
    });
    g.finish();

    let mut g = c.benchmark_group("from_euler");
    g.bench_function("rotlab XYZ", |b| {
        b.iter(|| each(&x.angles, |a| Rotation::from_euler(xyz_intrinsic, *a)));
    });
    g.bench_function("glam XYZ", |b| {
        b.iter(|| {
            each(&x.angles, |a| {
                DQuat::from_euler(EulerRot::XYZ, a[0], a[1], a[2])
            });
        });
    });
    g.bench_function("nalgebra xyz", |b| {
        b.iter(|| {
            each(&x.angles, |a| {
                na::UnitQuaternion::from_euler_angles(a[0], a[1], a[2])
            });
        });
    });
    g.finish();
}

fn matrices(c: &mut Criterion, x: &Inputs) {
    let mut g = c.benchmark_group("to_matrix");
    g.bench_function("rotlab", |b| b.iter(|| each(&x.ours, Rotation::to_matrix)));
    g.bench_function("glam", |b| {
        b.iter(|| each(&x.glam, |q| DMat3::from_quat(*q)));
    });
    g.bench_function("nalgebra", |b| {
        b.iter(|| each(&x.na, |q| q.to_rotation_matrix()));
    });
    g.finish();

    let mut g = c.benchmark_group("from_matrix");
    g.bench_function("rotlab (validated)", |b| {
        b.iter(|| each(&x.matrices, |m| Rotation::from_matrix(*m)));
    });
    g.bench_function("glam", |b| b.iter(|| each(&x.matrices, DQuat::from_mat3)));
    g.bench_function("nalgebra", |b| {
        b.iter(|| each(&x.na_matrices, na::UnitQuaternion::from_rotation_matrix));
    });
    g.finish();
}

fn motion(c: &mut Criterion, x: &Inputs) {
    let pairs: Vec<(Rotation, Rotation)> = x.ours.windows(2).map(|w| (w[0], w[1])).collect();
    let glam_pairs: Vec<(DQuat, DQuat)> = x.glam.windows(2).map(|w| (w[0], w[1])).collect();
    let na_pairs: Vec<_> = x.na.windows(2).map(|w| (w[0], w[1])).collect();
    let mut g = c.benchmark_group("slerp");
    g.bench_function("rotlab", |b| {
        b.iter(|| each(&pairs, |(p, q)| slerp(p, q, 0.3)));
    });
    g.bench_function("glam", |b| {
        b.iter(|| each(&glam_pairs, |(p, q)| p.slerp(*q, 0.3)));
    });
    g.bench_function("nalgebra", |b| {
        b.iter(|| each(&na_pairs, |(p, q)| p.slerp(q, 0.3)));
    });
    g.finish();

    let with_vectors: Vec<(Rotation, DVec3)> = x
        .ours
        .iter()
        .copied()
        .zip(x.vectors.iter().copied())
        .collect();
    let glam_vectors: Vec<(DQuat, DVec3)> = x
        .glam
        .iter()
        .copied()
        .zip(x.vectors.iter().copied())
        .collect();
    let na_vectors: Vec<_> =
        x.na.iter()
            .zip(&x.vectors)
            .map(|(q, v)| (*q, na::Vector3::new(v.x, v.y, v.z)))
            .collect();
    let mut g = c.benchmark_group("apply");
    g.bench_function("rotlab", |b| {
        b.iter(|| each(&with_vectors, |(r, v)| r.apply(*v)));
    });
    g.bench_function("glam", |b| b.iter(|| each(&glam_vectors, |(q, v)| *q * *v)));
    g.bench_function("nalgebra", |b| b.iter(|| each(&na_vectors, |(q, v)| q * v)));
    g.finish();
}

fn all(c: &mut Criterion) {
    let x = inputs();
    euler(c, &x);
    matrices(c, &x);
    motion(c, &x);
}

criterion_group!(benches, all);
criterion_main!(benches);
