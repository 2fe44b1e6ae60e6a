//! Round-trip accuracy of the Euler conversions, in multiples of
//! `f64::EPSILON`, per convention and per distance of the middle angle from
//! gimbal lock.
//!
//! `cargo run --release -p rotlab_core --example accuracy`
//!
//! * quat: `q → to_euler → from_euler → q'`, max |component| of `q − ±q'`.
//! * matrix: `M → from_matrix → to_euler → from_euler → to_matrix → M'`,
//!   max |entry| of `M − M'`.
//!
//! The last line is `max eps: quat=X matrix=Y` (the worst cell of each).

use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt::Write as _;

use rotlab_core::{EulerConvention, Rotation, SplitMix64};

#[path = "../tests/support/mod.rs"]
mod support;

const SAMPLES: usize = 2000;
const COLUMNS: [(&str, Option<f64>); 6] = [
    ("random", None),
    ("1e-3", Some(1e-3)),
    ("1e-6", Some(1e-6)),
    ("1e-9", Some(1e-9)),
    ("1e-12", Some(1e-12)),
    ("exact", Some(0.0)),
];

/// A middle angle: uniform in range, or `distance` inside a lock (either side).
fn middle(conv: EulerConvention, distance: Option<f64>, rng: &mut SplitMix64) -> f64 {
    let locks = if conv.is_proper() {
        [0.0, PI]
    } else {
        [-FRAC_PI_2, FRAC_PI_2]
    };
    match distance {
        None => rng.range(locks[0], locks[1]),
        Some(d) => {
            if rng.next_u64() & 1 == 0 {
                locks[0] + d
            } else {
                locks[1] - d
            }
        }
    }
}

/// The worst (quat, matrix) round-trip errors in eps for one table cell.
fn cell(conv: EulerConvention, distance: Option<f64>, rng: &mut SplitMix64) -> (f64, f64) {
    let (mut wq, mut wm) = (0.0_f64, 0.0_f64);
    for _ in 0..SAMPLES {
        let angles = [
            rng.range(-PI, PI),
            middle(conv, distance, rng),
            rng.range(-PI, PI),
        ];
        let Ok(r) = Rotation::from_euler(conv, angles) else {
            continue;
        };
        let back = Rotation::from_euler(conv, r.to_euler(conv).angles).unwrap_or_default();
        wq = wq.max(r.max_abs_diff(&back) / f64::EPSILON);
        let m = r.to_matrix();
        let Ok(from_m) = Rotation::from_matrix(m) else {
            continue;
        };
        let m_back = Rotation::from_euler(conv, from_m.to_euler(conv).angles)
            .unwrap_or_default()
            .to_matrix();
        wm = wm.max(support::matrix_error(m, m_back) / f64::EPSILON);
    }
    (wq, wm)
}

fn main() {
    let mut rng = SplitMix64::new(0xACC0_2A7E);
    let mut header = format!("{:<6}", "conv");
    for (name, _) in COLUMNS {
        let _ = write!(header, " | {name:>11}");
    }
    println!(
        "round-trip error in multiples of f64::EPSILON ({SAMPLES} samples per cell), cells are quat/matrix"
    );
    println!("{header}");
    println!("{}", "-".repeat(header.chars().count()));
    let (mut max_q, mut max_m) = (0.0_f64, 0.0_f64);
    for conv in EulerConvention::ALL {
        let mut line = format!("{:<6}", conv.name());
        for (_, distance) in COLUMNS {
            let (q, m) = cell(conv, distance, &mut rng);
            max_q = max_q.max(q);
            max_m = max_m.max(m);
            let _ = write!(line, " | {:>11}", format!("{q:.2}/{m:.2}"));
        }
        println!("{line}");
    }
    println!("max eps: quat={max_q:.2} matrix={max_m:.2}");
}
