//! Each input form and header variant, row and column errors, chunked feeding, cleaning.

use std::fmt::Write as _;

use glam::DQuat;

use super::clean::{self, Passes};
use super::{Kind, Mapping, SeriesParser, TimeColumn, export, parse};
use crate::text::QuatOrder;
use crate::{Axis, EulerConvention, Rotation};

fn quat_close(a: DQuat, b: DQuat) -> bool {
    (a - b).length() < 1e-12 || (a + b).length() < 1e-12
}

fn z(angle_degrees: f64) -> DQuat {
    Rotation::elementary(Axis::Z, angle_degrees.to_radians()).quat()
}

#[test]
fn every_separator_reads_the_same_series() {
    let texts = [
        "t,w,x,y,z\n0,1,0,0,0\n0.5,0.7071067811865476,0,0,0.7071067811865476\n",
        "t\tw\tx\ty\tz\n0\t1\t0\t0\t0\n0.5\t0.7071067811865476\t0\t0\t0.7071067811865476\n",
        "t w x y z\n0 1 0 0 0\n0.5   0.7071067811865476 0 0 0.7071067811865476\n",
        "t;w;x;y;z\n0;1;0;0;0\n0,5;0,7071067811865476;0;0;0,7071067811865476\n",
        "{\"t\": 0, \"w\": 1, \"x\": 0, \"y\": 0, \"z\": 0}\n{\"t\": 0.5, \"w\": 0.7071067811865476, \"x\": 0, \"y\": 0, \"z\": 0.7071067811865476}\n",
        "{\"t\": 0, \"q\": {\"w\": 1, \"x\": 0, \"y\": 0, \"z\": 0}}\n{\"t\": 0.5, \"q\": {\"x\": 0, \"y\": 0, \"z\": 0.7071067811865476, \"w\": 0.7071067811865476}}\n",
        "[0, 1, 0, 0, 0]\n[0.5, 0.7071067811865476, 0, 0, 0.7071067811865476]\n",
        "0,1,0,0,0\r\n0.5,0.7071067811865476,0,0,0.7071067811865476\r\n",
        "# a comment\n\n\"t\",\"w\",\"x\",\"y\",\"z\"\n\"0\",\"1\",\"0\",\"0\",\"0\"\n0.5,0.7071067811865476,0,0,0.7071067811865476",
    ];
    for text in texts {
        let import = parse(text, None).unwrap_or_else(|e| panic!("{text:?}: {e}"));
        assert_eq!(import.errors, vec![], "{text:?}");
        assert_eq!(import.series.time, vec![0.0, 0.5], "{text:?}");
        assert!(quat_close(import.series.quats[1], z(90.0)), "{text:?}");
    }
}

#[test]
fn header_variants_are_recognised() {
    let half = 0.5_f64.sqrt();
    let cases: [(&str, &str, TimeColumn); 9] = [
        (
            "time_ms,qx,qy,qz,qw",
            "0,0,0,{h},{h}",
            TimeColumn::Millis(0),
        ),
        (
            "timestamp,q_w,q_x,q_y,q_z",
            "0,{h},0,0,{h}",
            TimeColumn::Seconds(0),
        ),
        (
            "orientation.x,orientation.y,orientation.z,orientation.w,t",
            "0,0,{h},{h},0",
            TimeColumn::Seconds(4),
        ),
        ("q0,q1,q2,q3", "{h},0,0,{h}", TimeColumn::RowIndex),
        (
            "t,roll_deg,pitch_deg,yaw_deg",
            "0,0,0,90",
            TimeColumn::Seconds(0),
        ),
        (
            "t,yaw,pitch,roll",
            "0,1.5707963267948966,0,0",
            TimeColumn::Seconds(0),
        ),
        (
            "t,rx,ry,rz",
            "0,0,0,1.5707963267948966",
            TimeColumn::Seconds(0),
        ),
        (
            "t,r11,r12,r13,r21,r22,r23,r31,r32,r33",
            "0,0,-1,0,1,0,0,0,0,1",
            TimeColumn::Seconds(0),
        ),
        (
            "t,m00,m01,m02,m10,m11,m12,m20,m21,m22",
            "0,0,-1,0,1,0,0,0,0,1",
            TimeColumn::Seconds(0),
        ),
    ];
    for (header, row, time) in cases {
        let text = format!("{header}\n{}\n", row.replace("{h}", &half.to_string()));
        let import = parse(&text, None).unwrap_or_else(|e| panic!("{header}: {e}"));
        assert_eq!(import.errors, vec![], "{header}");
        assert_eq!(import.mapping.time, time, "{header}");
        assert!(
            quat_close(import.series.quats[0], z(90.0)),
            "{header}: {:?} ({})",
            import.series.quats[0],
            import.mapping.describe()
        );
    }
}

#[test]
fn without_a_header_the_column_count_decides() {
    let import = parse("10 20 30\n11 21 31\n", None).expect("reads");
    assert!(matches!(
        import.mapping.kind,
        Kind::Euler { degrees: true, .. }
    ));
    assert_eq!(import.mapping.time, TimeColumn::RowIndex);
    assert_eq!(import.series.time, vec![0.0, 1.0]);
    let want = Rotation::from_euler(
        EulerConvention::NOTES_XYZ,
        [10f64, 20.0, 30.0].map(f64::to_radians),
    )
    .expect("finite");
    assert!(quat_close(import.series.quats[0], want.quat()));

    let import = parse("0 0 0 1\n0 0 0.6 0.8\n", None).expect("reads");
    assert_eq!(import.mapping.kind, Kind::Quaternion(QuatOrder::Wxyz));
    assert_eq!(import.mapping.time, TimeColumn::RowIndex);

    let import = parse("0 0.1 0.2 0.3\n10 0.1 0.2 0.3\n", None).expect("reads");
    assert!(matches!(
        import.mapping.kind,
        Kind::Euler { degrees: false, .. }
    ));
    assert_eq!(import.mapping.time, TimeColumn::Millis(0));
    assert_eq!(import.series.time, vec![0.0, 0.01]);

    let import = parse("1,0,0,0,1,0,0,0,1\n", None).expect("reads");
    assert_eq!(import.mapping.kind, Kind::Matrix { row_major: true });

    assert!(parse("1 2\n3 4\n", None).is_err_and(|e| e.contains("at least 3 numbers")));
    assert!(parse("# only a comment\n", None).is_err_and(|e| e.contains("no data rows")));
}

#[test]
fn a_mapping_can_be_given() {
    let text = "0,0,0,0.6,0.8\n";
    let xyzw = Mapping::consecutive(TimeColumn::Seconds(0), Kind::Quaternion(QuatOrder::Xyzw), 1);
    let import = parse(text, Some(xyzw)).expect("reads");
    assert!(quat_close(
        import.series.quats[0],
        DQuat::from_xyzw(0.0, 0.0, 0.6, 0.8)
    ));
    let zyx = Mapping::consecutive(
        TimeColumn::RowIndex,
        Kind::Euler {
            convention: EulerConvention::parse("ZYX").expect("valid"),
            degrees: true,
        },
        2,
    );
    let import = parse("7,8,90,0,0\n", Some(zyx)).expect("reads");
    assert!(quat_close(import.series.quats[0], z(90.0)));
    let cols = Mapping::consecutive(TimeColumn::RowIndex, Kind::Matrix { row_major: false }, 0);
    let import = parse("0,1,0,-1,0,0,0,0,1\n", Some(cols)).expect("reads");
    assert!(quat_close(import.series.quats[0], z(90.0)));
}

#[test]
fn errors_name_the_row_and_the_column_and_the_good_rows_stay() {
    let text = "t,qw,qx,qy,qz\n0,1,0,0,0\n0.1,1,abc,0,0\n0.2,0,0,0,0\n0.3,1,0\n0.4,1,0,0,nan\n0.5,1,0,0,0\n";
    let import = parse(text, None).expect("reads");
    assert_eq!(import.series.time, vec![0.0, 0.5]);
    assert_eq!(import.error_count, 4);
    let messages: Vec<&str> = import.errors.iter().map(|e| e.message.as_str()).collect();
    assert_eq!(
        messages,
        [
            "row 3, column 3 'qx': expected a number, got 'abc'",
            "row 4, columns 2–5 (w, x, y, z): zero quaternion has no direction",
            "row 5: expected at least 5 columns, got 3",
            "row 6, column 5 'qz': expected a finite number, got 'nan'",
        ]
    );
    assert_eq!(
        (import.errors[0].row, import.errors[0].column),
        (3, Some(2))
    );
    let bad_json = parse(
        "{\"t\": 0, \"w\": 1, \"x\": 0, \"y\": 0, \"z\": 0}\n{\"t\": 1, \"w\" 1}\n",
        None,
    )
    .expect("reads");
    assert_eq!(bad_json.series.len(), 1);
    assert_eq!(
        bad_json.errors[0].message,
        "row 2: expected ':' at character 14 of the JSON line"
    );
    let far = parse(
        "t,r11,r12,r13,r21,r22,r23,r31,r32,r33\n0,1,1,0,0,1,0,0,0,1\n",
        None,
    )
    .expect("reads");
    assert!(
        far.errors[0]
            .message
            .starts_with("row 2, columns 2–10 (m11, m12"),
        "{}",
        far.errors[0]
    );
}

#[test]
fn chunks_split_anywhere_give_the_same_import() {
    let mut text = String::from("t,w,x,y,z\n");
    for k in 0..500 {
        let q = z(f64::from(k));
        writeln!(
            text,
            "{},{},{},{},{}",
            f64::from(k) * 0.01,
            q.w,
            q.x,
            q.y,
            q.z
        )
        .expect("a String");
    }
    let whole = parse(&text, None).expect("reads");
    for size in [1, 7, 64, 1000] {
        let mut p = SeriesParser::new(None);
        let bytes = text.as_bytes();
        let mut at = 0;
        while at < bytes.len() {
            let end = (at + size).min(bytes.len());
            p.feed(&text[at..end]);
            at = end;
        }
        assert_eq!(p.bytes(), text.len());
        assert_eq!(p.finish().expect("reads"), whole, "chunks of {size}");
    }
}

#[test]
fn export_reads_back_bit_for_bit() {
    let mut rng = crate::SplitMix64::new(22);
    let quats: Vec<DQuat> = (0..300)
        .map(|_| crate::random_rotation(&mut rng).quat() * 1.001)
        .collect();
    let time: Vec<f64> = (0..300).map(|k| f64::from(k) / 3.0 + 1e-9).collect();
    let s = super::Series { time, quats };
    let back = parse(&export::to_csv(&s), None).expect("reads");
    assert_eq!(back.errors, vec![]);
    assert_eq!(back.series, s);
}

#[test]
fn cleaning_fixes_flips_and_reports_norms_and_gaps() {
    let mut quats: Vec<DQuat> = (0..10).map(|k| z(f64::from(k) * 10.0)).collect();
    quats[3] = -quats[3];
    quats[4] = -quats[4];
    quats[7] *= 1.01;
    let time = vec![0.0, 0.1, 0.2, 0.3, 0.4, 1.4, 1.5, 1.6, 1.7, 1.8];
    let s = super::Series { time, quats };
    let (c, report) = clean::clean(&s, Passes::default());
    assert_eq!(report.flips, Some(2));
    assert_eq!(report.switches, 2);
    assert!((report.worst_norm_error - 0.01).abs() < 1e-12);
    assert_eq!(report.gaps.gaps.len(), 1);
    assert_eq!(report.gaps.gaps[0].row, 5);
    assert!(c.quats.windows(2).all(|w| w[1].dot(w[0]) > 0.0));
    for (a, b) in c.quats.iter().zip(&s.quats) {
        assert!(quat_close(*a, b.normalize()));
    }
    let (off, report) = clean::clean(
        &s,
        Passes {
            renormalise: false,
            sign: false,
        },
    );
    assert_eq!(off, s);
    assert_eq!((report.flips, report.switches), (None, 2));
}

/// A short fuzz run (the long one is `cargo xtask fuzz`, through `examples/fuzz_parsers.rs`):
/// arbitrary texts never panic, and every row error names its row.
#[test]
fn arbitrary_texts_never_panic() {
    const PIECES: [&str; 24] = [
        "\n",
        ",",
        "\t",
        " ",
        ";",
        "{",
        "}",
        "[",
        "]",
        "\"",
        ":",
        "t",
        "qw",
        "x",
        "time_ms,",
        "roll_deg,",
        "1",
        "-0.5",
        "1e400",
        "nan",
        "0.7071",
        "γ",
        "#",
        "\r",
    ];
    let mut rng = crate::SplitMix64::new(7);
    for _ in 0..10_000 {
        let n = (rng.next_u64() % 60) as usize;
        let text: String = (0..n)
            .map(|_| PIECES[(rng.next_u64() % PIECES.len() as u64) as usize])
            .collect();
        if let Ok(import) = parse(&text, None) {
            assert_eq!(import.series.time.len(), import.series.quats.len());
            for e in &import.errors {
                assert!(
                    e.message.starts_with(&format!("row {}", e.row)),
                    "{text:?}: {e}"
                );
            }
        }
    }
}

const AIRCRAFT: &str = include_str!("../../../../assets/series/aircraft-loop.csv");
const IMU: &str = include_str!("../../../../assets/series/imu-record.csv");

#[test]
fn the_imu_example_has_its_flips_noise_and_gap_found() {
    let import = parse(IMU, None).expect("reads");
    assert_eq!(import.errors, vec![]);
    assert_eq!(import.mapping.time, TimeColumn::Millis(0));
    assert_eq!(import.mapping.columns, vec![4, 1, 2, 3]);
    assert_eq!(import.series.len(), 2920);
    let (cleaned, report) = clean::clean(&import.series, Passes::default());
    // The w ≥ 0 storage switches sign where the rotation angle passes 180° (once), and each
    // of the three glitch rows switches twice.
    assert_eq!(report.switches, 1 + 3 * 2, "{report:?}");
    assert!(report.flips.is_some_and(|f| f > 3));
    assert!(cleaned.quats.windows(2).all(|w| w[1].dot(w[0]) > 0.0));
    assert!(
        report.worst_norm_error > 1e-4 && report.worst_norm_error < 0.01,
        "{report:?}"
    );
    assert_eq!(report.gaps.gaps.len(), 1);
    assert!((report.gaps.gaps[0].start - 19.99).abs() < 1e-9);
    assert!((report.gaps.gaps[0].length - 0.81).abs() < 1e-9);
}

#[test]
fn the_aircraft_example_passes_the_lock_and_its_wraps_are_unwrapped() {
    let import = parse(AIRCRAFT, None).expect("reads");
    assert_eq!(import.errors, vec![]);
    assert!(matches!(
        import.mapping.kind,
        Kind::Euler {
            convention: EulerConvention::NOTES_XYZ,
            degrees: true
        }
    ));
    let (_, margins, jumps) =
        clean::euler_angles(&import.series.quats, EulerConvention::NOTES_XYZ, true);
    let spans = clean::lock_spans(&import.series.time, &margins, 1f64.to_radians());
    assert_eq!(spans.len(), 2, "{spans:?}");
    assert!(spans[0].0 <= 4.0 && 4.0 <= spans[0].1);
    assert!(spans[1].0 <= 8.0 && 8.0 <= spans[1].1);
    // The yaw wrap of the turn (and the roll's ±180° over the top) are jumps the pass removes.
    assert!(jumps >= 1);
    let (raw, _, none) =
        clean::euler_angles(&import.series.quats, EulerConvention::NOTES_XYZ, false);
    assert_eq!(none, 0);
    let biggest = |a: &[[f64; 3]]| {
        a.windows(2)
            .filter(|w| w[0][1].abs() < 1.4) // away from the lock, where the angles may race
            .map(|w| (w[1][2] - w[0][2]).abs())
            .fold(0.0_f64, f64::max)
    };
    assert!(biggest(&raw) > 6.0, "the recorded yaw wraps");
    let (unwrapped, _, _) =
        clean::euler_angles(&import.series.quats, EulerConvention::NOTES_XYZ, true);
    assert!(biggest(&unwrapped) < 0.1);
}

/// `rows` (what the series lab derives from a long recording, row by row) gives exactly what the
/// whole-series functions give, for every combination of passes, on both example sets.
#[test]
fn rows_one_at_a_time_equal_the_whole_series_functions() {
    use super::rows::{Cleaning, Rows};
    for text in [IMU, AIRCRAFT] {
        let series = parse(text, None).expect("reads").series;
        for (renormalise, sign, unwrap) in (0..8).map(|k| (k & 1 == 1, k & 2 == 2, k & 4 == 4)) {
            let passes = Passes { renormalise, sign };
            let (cleaned, report) = clean::clean(&series, passes);
            let (cleaning, report_rows) = Cleaning::new(&series, passes);
            assert_eq!(report_rows, report);
            let conv = EulerConvention::NOTES_XYZ;
            let (angles, margins, jumps) = clean::euler_angles(&cleaned.quats, conv, unwrap);
            let speed = clean::angular_speed(&cleaned);
            let mut rows = Rows::new(&series, &cleaning, conv, unwrap);
            let mut n = 0;
            for (i, row) in rows.by_ref().enumerate() {
                assert_eq!(row.t, cleaned.time[i]);
                assert_eq!(row.quat, cleaned.quats[i], "row {i} {passes:?}");
                assert_eq!(row.angles, angles[i], "row {i} {passes:?} unwrap {unwrap}");
                assert_eq!(row.margin, margins[i]);
                assert_eq!(row.speed, speed[i], "row {i}");
                n += 1;
            }
            assert_eq!(n, series.len());
            assert_eq!(rows.jumps(), jumps);
            assert_eq!(cleaning.apply(&series), cleaned);
        }
    }
}
