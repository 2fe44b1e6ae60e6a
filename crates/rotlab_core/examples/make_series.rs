//! Writes the example orientation series of the `series` lab into `assets/series/`.
//!
//! `cargo run -p rotlab_core --example make_series` (from the repository root).
//!
//! **`aircraft-loop.csv`**: a simulated flight recorder, 50 Hz for 16 s, written as roll, pitch,
//! yaw in degrees (`t,roll_deg,pitch_deg,yaw_deg`: rotlab's extrinsic `xyz`, which is
//! aerospace's yaw-pitch-roll `Rz(yaw)·Ry(pitch)·Rx(roll)`), 6 decimals. The body is rotlab's
//! aircraft (x forward, y left wing, z up), driven by body rates integrated exactly
//! (`R ← R·exp([ω_b·dt]×)`, the rotation vector `ω_b·dt`):
//! - 0–2 s: level, heading 150° (yaw);
//! - 2–10 s: an inside loop, pitching nose up at 45°/s (`ω_b` = −45°/s about y; in z-up axes a
//!   nose-up pitch is negative): the nose points
//!   straight up at 4 s and straight down at 8 s, both times **the gimbal lock of `xyz`**
//!   (pitch ±90°); roll and yaw jump by 180° over the top, as a recorder writes them;
//! - 10–16 s: a level turn to the left at 22.5°/s (about z) through heading 180°, where the
//!   recorded yaw wraps from 180° to −180° (the unwrap pass removes that jump).
//!
//! **`imu-record.csv`**: an IMU-like record, 100 Hz for 30 s, `time_ms,qx,qy,qz,qw` (milliseconds;
//! quaternion scalar **last**), 5 decimals: yaw turning at 15°/s with pitch 10°·sin(2πt/5 s)
//! and roll 5°·sin(2πt/3 s) (extrinsic `xyz` angles), then
//! - each quaternion stored with w ≥ 0 (as many sensor-fusion outputs are), so its sign
//!   switches where the rotation angle passes 180° (once, near 12 s);
//! - three rows (500, 1700, 2600) negated, as a driver glitch would;
//! - uniform noise of ±0.002 on every component, not renormalised;
//! - no rows from 20.0 s to 20.8 s: a gap.
//!
//! Both are deterministic (`SplitMix64`, seed 22).

use std::fmt::Write as _;

use rotlab_core::{DVec3, EulerConvention, Rotation, SplitMix64};

fn aircraft() -> String {
    let dt = 0.02;
    let mut r = Rotation::from_euler(EulerConvention::NOTES_XYZ, [0.0, 0.0, 150f64.to_radians()])
        .expect("finite");
    let mut out = String::from("t,roll_deg,pitch_deg,yaw_deg\n");
    for k in 0..=800 {
        let t = f64::from(k) * dt;
        let e = r
            .to_euler(EulerConvention::NOTES_XYZ)
            .angles
            .map(f64::to_degrees);
        writeln!(out, "{t:.2},{:.6},{:.6},{:.6}", e[0], e[1], e[2]).expect("a String");
        let body_rate = if (2.0..10.0).contains(&(t + 1e-9)) {
            DVec3::new(0.0, -45f64.to_radians(), 0.0)
        } else if t + 1e-9 >= 10.0 {
            DVec3::new(0.0, 0.0, 22.5f64.to_radians())
        } else {
            DVec3::ZERO
        };
        r = r * Rotation::from_rotation_vector(body_rate * dt).expect("finite");
    }
    out
}

fn imu() -> String {
    let mut rng = SplitMix64::new(22);
    let mut out = String::from("time_ms,qx,qy,qz,qw\n");
    for k in 0..3000 {
        let t = f64::from(k) * 0.01;
        if (20.0..20.8).contains(&(t + 1e-9)) {
            continue;
        }
        let tau = std::f64::consts::TAU;
        let angles = [
            5f64.to_radians() * (tau * t / 3.0).sin(),
            10f64.to_radians() * (tau * t / 5.0).sin(),
            15f64.to_radians() * t,
        ];
        let r = Rotation::from_euler(EulerConvention::NOTES_XYZ, angles).expect("finite");
        let mut q = r.canonical().quat();
        if [500, 1700, 2600].contains(&k) {
            q = -q;
        }
        let n = |rng: &mut SplitMix64| rng.range(-0.002, 0.002);
        writeln!(
            out,
            "{},{:.5},{:.5},{:.5},{:.5}",
            k * 10,
            q.x + n(&mut rng),
            q.y + n(&mut rng),
            q.z + n(&mut rng),
            q.w + n(&mut rng)
        )
        .expect("a String");
    }
    out
}

fn main() -> std::io::Result<()> {
    std::fs::create_dir_all("assets/series")?;
    std::fs::write("assets/series/aircraft-loop.csv", aircraft())?;
    std::fs::write("assets/series/imu-record.csv", imu())?;
    println!("wrote assets/series/aircraft-loop.csv and assets/series/imu-record.csv");
    Ok(())
}
