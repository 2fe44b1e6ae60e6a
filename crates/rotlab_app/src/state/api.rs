//! The object `rotlab.state()` returns, written by one serializer (`serde_json`): every field
//! derived from the state, plus what the app knows of its surroundings (backend, camera, samples).

use serde::Serialize;

use super::{AppState, Part, Snapshot};

/// What the app adds to the state's own fields: the graphics backend, the orbit camera (degrees)
/// and the scene's samples per pixel.
#[derive(Clone, Copy, Debug)]
pub struct Surroundings<'a> {
    /// "webgpu", "webgl2", "vulkan", … or "none".
    pub backend: &'a str,
    /// The build: "webgpu" (WebGPU only), "webgl2" (can also draw with WebGL2) or "native".
    pub build: &'static str,
    /// The camera's yaw and pitch in degrees and its distance.
    pub camera: [f64; 3],
    /// Samples per pixel of the 3D scene.
    pub msaa: u32,
    /// The first visit's welcome card is shown.
    pub welcome: bool,
    /// The series lab's recording, if one is loaded.
    pub series: Option<SeriesSummary>,
}

/// `rotlab.state().series`: the loaded recording's rows, its duration and the scrubber.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SeriesSummary {
    /// Rows read.
    pub rows: usize,
    /// Seconds from the first row to the last.
    pub duration_s: f64,
    /// The scrubber: seconds from the first row.
    pub t: f64,
}

/// `rotlab.state()`, field for field as the README documents it (numbers with every digit;
/// a number that is not finite becomes `null`, as JSON has no NaN).
#[derive(Serialize)]
struct ApiState<'a> {
    quaternion: [f64; 4],
    matrix: [[f64; 3]; 3],
    euler: Euler,
    axis_angle: AxisAngle,
    gimbal_lock: GimbalLock,
    backend: &'a str,
    build: &'static str,
    lab: Option<&'static str>,
    camera: Camera,
    msaa: u32,
    welcome: bool,
    lecture: bool,
    embed: Option<&'static str>,
    views: Vec<&'static str>,
    shown: Shown,
    colors: &'static str,
    describe: String,
    frame: &'static str,
    reading: &'static str,
    quat_convention: &'static str,
    notation: &'static str,
    series: Option<SeriesSummary>,
}

/// The parts of the page shown (`&panel=`, `&axisangle=`, `&ghost=`).
#[derive(Serialize)]
struct Shown {
    panel: bool,
    axisangle: bool,
    ghost: bool,
}

#[derive(Serialize)]
struct Euler {
    seq: String,
    degrees: [f64; 3],
}

#[derive(Serialize)]
struct AxisAngle {
    axis: [f64; 3],
    degrees: f64,
}

#[derive(Serialize)]
struct GimbalLock {
    locked: bool,
    margin_degrees: f64,
}

#[derive(Serialize)]
struct Camera {
    yaw_degrees: f64,
    pitch_degrees: f64,
    distance: f64,
}

/// The `rotlab.state()` object of `state` (whose views are `snapshot`) as JSON.
#[must_use]
pub fn state_json(state: &AppState, snapshot: &Snapshot, around: Surroundings<'_>) -> String {
    let api = ApiState {
        quaternion: snapshot.quaternion,
        matrix: snapshot.matrix,
        euler: Euler {
            seq: snapshot.convention.name(),
            degrees: snapshot.euler_degrees,
        },
        axis_angle: AxisAngle {
            axis: snapshot.axis,
            degrees: snapshot.angle_degrees,
        },
        gimbal_lock: GimbalLock {
            locked: snapshot.near_gimbal_lock(),
            margin_degrees: snapshot.gimbal.margin.to_degrees(),
        },
        backend: around.backend,
        build: around.build,
        lab: state.lab().map(super::LabKind::name),
        camera: Camera {
            yaw_degrees: around.camera[0],
            pitch_degrees: around.camera[1],
            distance: around.camera[2],
        },
        msaa: around.msaa,
        welcome: around.welcome,
        lecture: state.lecture(),
        embed: state.embed().map(super::EmbedMode::name),
        views: state.views().names(),
        colors: state.colors().name(),
        shown: Shown {
            panel: state.shows(Part::Panel),
            axisangle: state.shows(Part::AxisAngle),
            ghost: state.shows(Part::Ghost),
        },
        describe: snapshot.describe(),
        frame: state.worlds().frame.key(),
        reading: state.worlds().reading.key(),
        quat_convention: state.worlds().quat.key(),
        notation: state.notation().name(),
        series: around.series,
    };
    // Plain structs of numbers, strings and booleans: serialising them cannot fail.
    serde_json::to_string(&api).unwrap_or_default()
}

/// One fit of `rotlab.identify`.
#[derive(Serialize)]
struct IdentifyFit {
    reading: String,
    call: String,
    error: f64,
    quaternion: [f64; 4],
}

/// `rotlab.identify(numbers, expected)`: the core's detective on the two texts as pasted (console
/// output allowed), as JSON: an array of `{ reading, call, error, quaternion }` best first, or
/// `{ "error": "…" }` saying what could not be read.
#[must_use]
pub fn identify_json(numbers: &str, expected: &str) -> String {
    let found = rotlab_core::text::pasted::console_numbers(numbers).and_then(|n| {
        let e = rotlab_core::text::parse_expected(expected)?;
        let tol = rotlab_core::text::printed_tolerance(numbers)
            .max(rotlab_core::text::printed_tolerance(expected));
        rotlab_core::detective::identify(&n, &e, tol)
    });
    let value = match found {
        Ok(found) => serde_json::to_value(
            found
                .fits
                .iter()
                .map(|f| IdentifyFit {
                    reading: f.words.clone(),
                    call: f.call.clone(),
                    error: f.error,
                    quaternion: f.rotation.wxyz(),
                })
                .collect::<Vec<_>>(),
        ),
        Err(e) => Ok(serde_json::json!({ "error": e.to_string() })),
    };
    value.map(|v| v.to_string()).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::LabKind;
    use crate::state::{Edit, GivenEuler, Preset, Target};
    use rotlab_core::EulerConvention;

    fn json(state: &AppState) -> serde_json::Value {
        let text = state_json(
            state,
            &state.snapshot(),
            Surroundings {
                backend: "webgl2",
                build: "webgl2",
                camera: [30.0, 20.0, 6.5],
                msaa: 4,
                welcome: false,
                series: None,
            },
        );
        serde_json::from_str(&text).expect("valid JSON")
    }

    #[test]
    fn every_documented_field_with_exact_numbers() {
        let mut state = AppState::default();
        state.apply(Edit::Preset(Preset {
            rotation: Some(Target::Euler(GivenEuler {
                convention: EulerConvention::NOTES_XYZ,
                degrees: [30.0, 0.0, 0.0],
            })),
            convention: None,
            lab: Some(Some(LabKind::TwoD)),
        }));
        let v = json(&state);
        let keys: Vec<&str> = v
            .as_object()
            .expect("an object")
            .keys()
            .map(String::as_str)
            .collect();
        let mut want = [
            "quaternion",
            "matrix",
            "euler",
            "axis_angle",
            "gimbal_lock",
            "backend",
            "build",
            "lab",
            "camera",
            "msaa",
            "welcome",
            "lecture",
            "embed",
            "views",
            "shown",
            "colors",
            "describe",
            "frame",
            "reading",
            "quat_convention",
            "notation",
            "series",
        ];
        want.sort_unstable();
        let mut keys = keys;
        keys.sort_unstable();
        assert_eq!(keys, want);
        assert_eq!(v["euler"]["seq"], "xyz");
        assert_eq!(v["notation"], "rotlab");
        assert_eq!(v["euler"]["degrees"][0], 30.0);
        assert_eq!(v["lab"], "2d");
        assert_eq!(v["series"], serde_json::Value::Null, "no recording loaded");
        assert_eq!(v["embed"], serde_json::Value::Null);
        assert_eq!(v["gimbal_lock"]["locked"], false);
        assert_eq!(v["camera"]["distance"], 6.5);
        // Every digit: the shortest text that reads back as the same f64 (serde_json's own
        // parser is not exact in the last bit without its float_roundtrip feature).
        let w = state.world_from_body().wxyz()[0];
        let text = state_json(
            &state,
            &state.snapshot(),
            Surroundings {
                backend: "webgl2",
                build: "webgl2",
                camera: [0.0; 3],
                msaa: 1,
                welcome: false,
                series: None,
            },
        );
        assert!(text.contains(&format!("\"quaternion\":[{w:?},")), "{text}");
        assert_eq!(v["views"].as_array().map(Vec::len), Some(8));
        assert_eq!(v["shown"]["panel"], true);
        state.apply_fragment("panel=0&ghost=0").expect("valid");
        let v = json(&state);
        assert_eq!(
            [
                &v["shown"]["panel"],
                &v["shown"]["axisangle"],
                &v["shown"]["ghost"]
            ],
            [false, true, false]
        );
        assert_eq!(v["frame"], "ros");
        assert_eq!(v["reading"], "active");
        assert_eq!(v["quat_convention"], "hamilton");
    }

    #[test]
    fn identify_lists_fits_best_first() {
        let v: serde_json::Value = serde_json::from_str(&identify_json(
            "0, 0, 0.7071067811865476, 0.7071067811865476",
            "0, 0, 90",
        ))
        .expect("JSON");
        let fits = v.as_array().expect("an array");
        assert!(!fits.is_empty());
        assert!(
            fits.iter()
                .all(|f| f["error"].as_f64().is_some_and(|e| e <= 1e-6))
        );
        assert!(
            fits[0]["reading"]
                .as_str()
                .is_some_and(|r| r.contains("scalar last"))
        );
        let bad: serde_json::Value =
            serde_json::from_str(&identify_json("1 2", "0 0 0")).expect("JSON");
        assert!(bad["error"].as_str().is_some_and(|e| e.contains("got 2")));
    }

    #[test]
    fn worlds_keys_are_validated_and_reported() {
        let mut state = AppState::default();
        state
            .apply_fragment("frame=unity&reading=passive&quat=jpl")
            .expect("valid");
        let v = json(&state);
        assert_eq!(
            (
                v["frame"].as_str(),
                v["reading"].as_str(),
                v["quat_convention"].as_str()
            ),
            (Some("unity"), Some("passive"), Some("jpl"))
        );
        assert!(
            state
                .fragment()
                .ends_with("&frame=unity&reading=passive&quat=jpl")
        );
        let before = state.worlds();
        for (bad, message) in [
            (
                "frame=maya",
                "frame: expected ros, ned, gl, unity, unreal or blender, got 'maya'",
            ),
            (
                "reading=both",
                "reading: expected active or passive, got 'both'",
            ),
            (
                "q=1,0,0,0&quat=ijk",
                "quat: expected hamilton or jpl, got 'ijk'",
            ),
        ] {
            let err = state.apply_fragment(bad).expect_err(bad);
            assert_eq!(err.to_string(), message);
        }
        assert_eq!(state.worlds(), before);
        // The body does not move: the world is a view setting.
        let q = state.world_from_body().wxyz();
        state.apply_fragment("frame=ned").expect("valid");
        assert_eq!(state.world_from_body().wxyz(), q);
    }

    #[test]
    fn near_lock_is_reported() {
        let mut state = AppState::default();
        state.apply_fragment("euler=xyz,17,89.5,11").expect("valid");
        assert_eq!(json(&state)["gimbal_lock"]["locked"], true);
        state.apply_fragment("euler=xyz,17,88,11").expect("valid");
        assert_eq!(json(&state)["gimbal_lock"]["locked"], false);
    }
}
