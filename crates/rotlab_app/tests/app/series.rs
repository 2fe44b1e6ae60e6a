//! The series lab: an example loaded from its button, `load_series` (the JS `loadSeries`), `&t=`
//! scrubbing, the row errors and the cleaning reports in the panel, and a snapshot at the lock.

use std::fmt::Write as _;

use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;

use crate::common::{app, settle, shows};

fn series(harness: &egui_kittest::Harness<'_, rotlab_app::RotlabApp>) -> serde_json::Value {
    let v: serde_json::Value =
        serde_json::from_str(&harness.state().state_json()).expect("valid JSON");
    v["series"].clone()
}

const AIRCRAFT: &str = include_str!("../../../../assets/series/aircraft-loop.csv");

#[test]
fn the_lab_opens_paused_and_an_example_loads_from_its_button() {
    let mut harness = app("lab=series");
    assert_eq!(series(&harness), serde_json::Value::Null);
    harness.get_by_label("aircraft-loop").click();
    settle(&mut harness);
    let s = series(&harness);
    assert_eq!(s["rows"], 801);
    assert_eq!(s["duration_s"], 16.0);
    assert_eq!(s["t"], 0.0);
    assert!(!harness.state().animating(), "the lab opens paused");
    assert!(shows(
        &harness,
        "aircraft-loop.csv: 801 rows, 16.000 s (CSV)"
    ));
    assert!(shows(
        &harness,
        "Euler angles xyz in degrees (columns 2, 3, 4)"
    ));
    harness.get_by_label("Play").click();
    harness.step();
    harness.step();
    assert!(
        harness.query_by_label("Pause").is_some(),
        "it plays when asked"
    );
}

#[test]
fn load_series_then_t_moves_the_scrubber_to_the_lock() {
    let mut harness = app("");
    assert_eq!(
        harness
            .state_mut()
            .set_fragment("t=4")
            .map_err(|e| e.to_string()),
        Err("t: no recording is loaded (rotlab.loadSeries, or drop a file on the page)".to_owned())
    );
    harness
        .state_mut()
        .load_series(AIRCRAFT, None)
        .expect("reads");
    settle(&mut harness);
    assert_eq!(
        harness
            .state()
            .state
            .lab()
            .map(rotlab_app::state::LabKind::name),
        Some("series")
    );
    harness.state_mut().set_fragment("t=4").expect("a time");
    settle(&mut harness);
    assert_eq!(series(&harness)["t"], 4.0);
    assert!(
        shows(&harness, "0.0° from the gimbal lock of xyz"),
        "t = 4 s is the lock"
    );
    harness.state_mut().set_fragment("t=99").expect("clamped");
    settle(&mut harness);
    assert_eq!(series(&harness)["t"], 16.0);
    let bad = harness
        .state_mut()
        .set_fragment("t=soon")
        .map_err(|e| e.to_string());
    assert_eq!(
        bad,
        Err("t: expected a time in seconds (a number ≥ 0), got 'soon'".to_owned())
    );
    assert_eq!(series(&harness)["t"], 16.0, "a refused t changes nothing");
}

#[test]
fn load_series_options_and_errors() {
    let mut harness = app("");
    let text = "0,0,0,0.6,0.8\n1,0,0,0,1\n";
    harness
        .state_mut()
        .load_series(text, Some(r#"{"quaternion": "xyzw"}"#))
        .expect("reads");
    settle(&mut harness);
    assert!(shows(
        &harness,
        "quaternion x, y, z, w (columns 2, 3, 4, 5)"
    ));
    let app = harness.state_mut();
    assert_eq!(
        app.load_series(text, Some(r#"{"quaternion": "qxyz"}"#)),
        Err("loadSeries: quaternion must be 'wxyz' or 'xyzw', got \"qxyz\"".to_owned())
    );
    assert_eq!(
        app.load_series(text, Some(r#"{"speed": 2}"#))
            .map_err(|e| e.starts_with("loadSeries: unknown option 'speed'")),
        Err(true)
    );
    assert_eq!(
        app.load_series("1 2\n", None),
        Err(
            "each row needs at least 3 numbers (angles, a quaternion, a matrix…); got 2".to_owned()
        )
    );
    assert_eq!(
        series(&harness)["rows"],
        2,
        "a refused load keeps the recording"
    );
}

#[test]
fn row_errors_and_cleaning_reports_are_shown() {
    let mut harness = app("lab=series");
    let text = "t,qw,qx,qy,qz\n0,1,0,0,0\n0.1,1,oops,0,0\n0.2,-1,0,0,0\n0.3,1,0,0,0\n";
    harness.state_mut().load_series(text, None).expect("reads");
    settle(&mut harness);
    assert!(shows(
        &harness,
        "1 rows could not be read (the others are kept):"
    ));
    assert!(shows(
        &harness,
        "row 3, column 3 'qx': expected a number, got 'oops'"
    ));
    assert!(shows(
        &harness,
        "2 sign switches in the recording; 1 rows flipped"
    ));
    harness
        .get_by_role_and_label(Role::CheckBox, "sign continuity (−q where q·q_prev < 0)")
        .click();
    settle(&mut harness);
    assert!(shows(&harness, "2 sign switches in the recording"));
    assert!(!shows(&harness, "rows flipped"), "the pass is off again");
}

#[test]
fn series_snapshot_at_the_lock() {
    let mut harness = app("lab=series");
    harness
        .state_mut()
        .load_series(AIRCRAFT, None)
        .expect("reads");
    harness.state_mut().set_fragment("t=4.5").expect("a time");
    settle(&mut harness);
    harness.snapshot("labs_series_aircraft");
}

/// `rotlab.loadSeries` hands a long text over in parts (the loader cuts it after line ends every
/// 4 Mi characters): cut anywhere, with or without options, it reads as the whole text does.
#[test]
fn a_text_handed_over_in_parts_reads_as_the_whole_text() {
    // t (s), then a turn about x as x, y, z, w.
    let quats = (0..500).fold(String::new(), |mut out, k| {
        let a = f64::from(k) * 0.01;
        let _ = writeln!(out, "{},{},0,0,{}", f64::from(k) * 0.02, a.sin(), a.cos());
        out
    });
    for (text, options) in [
        (AIRCRAFT, None),
        (
            quats.as_str(),
            Some(r#"{"quaternion": "xyzw", "time": "s"}"#),
        ),
    ] {
        let whole = {
            let mut harness = app("");
            harness
                .state_mut()
                .load_series(text, options)
                .expect("reads");
            harness.state_mut().set_fragment("t=4").expect("t");
            settle(&mut harness);
            harness.state().state_json()
        };
        // Parts of 1, 7, 100 and 4000 bytes, each cut moved to the next character boundary.
        for size in [1, 7, 100, 4000] {
            let mut harness = app("");
            let app = harness.state_mut();
            app.load_series_begin(options, None);
            let mut at = 0;
            while at < text.len() {
                let mut end = (at + size).min(text.len());
                while !text.is_char_boundary(end) {
                    end += 1;
                }
                app.load_series_part(&text[at..end]);
                at = end;
            }
            app.load_series_end().expect("reads in parts");
            app.set_fragment("t=4").expect("t");
            settle(&mut harness);
            assert_eq!(harness.state().state_json(), whole, "parts of {size} bytes");
        }
    }
}
