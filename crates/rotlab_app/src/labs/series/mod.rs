//! `lab=series`: a recorded orientation time series, imported (paste, file drop, an example,
//! `rotlab.loadSeries`), cleaned pass by pass, and replayed with the body following it, trails of
//! its axes and charts over time; or the device's own orientation (`deviceorientation`).
//!
//! Not in the notes (which treat one rotation at a time). Reading, cleaning, |ω| and the W3C
//! convention are `rotlab_core::series`; this module only keeps the recording and the clock, and
//! `load` reads it in.

mod controls;
mod device;
mod load;
mod options;
mod view;

use std::sync::Arc;

use rotlab_core::series::clean::{Passes, Report};
use rotlab_core::series::rows::{Cleaning, LockSpans, Rows};
use rotlab_core::series::{Import, Mapping};
use rotlab_core::{EulerConvention, Rotation};

use super::common::Player;
use crate::state::api::SeriesSummary;
use load::{Loading, Stream};

/// The gimbal margin under which a moment is marked as near the lock on the time axis.
pub const LOCK_WITHIN_DEGREES: f64 = 5.0;
/// The example recordings (made by `cargo run -p rotlab_core --example make_series`).
pub const EXAMPLES: [(&str, &str); 2] = [
    (
        "aircraft-loop.csv",
        include_str!("../../../../../assets/series/aircraft-loop.csv"),
    ),
    (
        "imu-record.csv",
        include_str!("../../../../../assets/series/imu-record.csv"),
    ),
];

/// A recording's text, shared by the loader and the loaded series (kept to read it again with
/// other columns). `Arc<String>`, not `Arc<str>`: a text kept while it was read (`load`) is
/// wrapped as it is, not copied.
type Text = Arc<String>;

/// What is derived from the recording for the chosen passes and convention.
#[derive(Debug)]
struct Derived {
    key: (EulerConvention, Passes, bool),
    /// What the passes decided, applied to a row when it is needed.
    cleaning: Cleaning,
    report: Report,
    jumps: usize,
    /// The charts: Euler angles (degrees, in the key's convention), quaternion components, |ω|
    /// (degrees per second).
    plots: [view::Plot; 3],
    /// Spans of time (seconds) within [`LOCK_WITHIN_DEGREES`] of the lock.
    locks: Vec<(f64, f64)>,
}

/// A recording that has been read.
#[derive(Debug)]
struct Loaded {
    /// The text, to read it again with other columns; not kept past 16 MiB (`load`).
    text: Option<Text>,
    name: String,
    import: Import,
    derived: Option<Derived>,
}

/// The series lab's state.
#[derive(Debug)]
pub struct SeriesLab {
    paste: String,
    loading: Option<Loading>,
    loaded: Option<Loaded>,
    /// Why the last text could not be read.
    error: Option<String>,
    passes: Passes,
    unwrap: bool,
    /// Seconds from the first row.
    pub player: Player,
    /// The mapping being edited (from the loaded one).
    mapping: Option<Mapping>,
    /// A confirmation of the last export.
    exported: Option<String>,
    device: device::Device,
    /// A text being handed over by `rotlab.loadSeries`.
    stream: Option<Stream>,
}

impl Default for SeriesLab {
    fn default() -> Self {
        Self {
            paste: String::new(),
            loading: None,
            loaded: None,
            error: None,
            passes: Passes::default(),
            unwrap: true,
            player: Player::new(1.0, 1.0),
            mapping: None,
            exported: None,
            device: device::Device::default(),
            stream: None,
        }
    }
}

impl SeriesLab {
    /// Moves the scrubber (`&t=`), clamped to the recording; pauses.
    pub fn set_time(&mut self, t: f64) {
        self.player.t = t.clamp(0.0, self.player.end);
        self.player.playing = false;
    }

    /// `rotlab.state().series`, if a recording is loaded.
    #[must_use]
    pub fn info(&self) -> Option<SeriesSummary> {
        self.loaded.as_ref().map(|l| SeriesSummary {
            rows: l.import.series.len(),
            duration_s: l.import.series.duration(),
            t: self.player.t,
        })
    }

    /// Whether anything needs frames: playing, loading, or listening to the device.
    #[must_use]
    pub fn busy(&self) -> bool {
        self.player.playing || self.loading.is_some() || self.device.on
    }

    /// Derives the cleaned series, the angles, |ω| and the lock spans for `convention`, if the
    /// passes or the convention changed.
    fn derive(&mut self, convention: EulerConvention) {
        let (passes, unwrap) = (self.passes, self.unwrap);
        let Some(loaded) = &mut self.loaded else {
            return;
        };
        let key = (convention, passes, unwrap);
        if loaded.derived.as_ref().is_some_and(|d| d.key == key) {
            return;
        }
        // One pass over the rows, nothing kept per row but what the passes decided (a bit a
        // row): a 10⁶-row recording is 40 MB, and each vector per row beside it would be 8–32 MB.
        let series = &loaded.import.series;
        let (cleaning, report) = Cleaning::new(series, passes);
        let (t0, end) = (
            series.time.first().copied().unwrap_or(0.0),
            series.duration(),
        );
        let n = series.len();
        let mut plots = [3, 4, 1].map(|curves| view::PlotBuilder::new(curves, n, t0, end));
        let mut locks = LockSpans::new(LOCK_WITHIN_DEGREES.to_radians());
        let mut rows = Rows::new(series, &cleaning, convention, unwrap);
        for row in rows.by_ref() {
            let [a, b, c] = row.angles.map(f64::to_degrees);
            let q = row.quat;
            plots[0].push(row.t, &[a, b, c]);
            plots[1].push(row.t, &[q.w, q.x, q.y, q.z]);
            plots[2].push(row.t, &[row.speed.to_degrees()]);
            locks.push(row.t, row.margin);
        }
        let jumps = rows.jumps();
        let plots = plots.map(view::PlotBuilder::finish);
        let locks = locks.spans;
        loaded.derived = Some(Derived {
            key,
            cleaning,
            report,
            jumps,
            plots,
            locks,
        });
    }

    /// The orientation at the scrubber, if a recording is loaded.
    fn now(&self) -> Option<Rotation> {
        let loaded = self.loaded.as_ref()?;
        let series = &loaded.import.series;
        let t0 = *series.time.first()?;
        series.rotation_at(t0 + self.player.t)
    }
}
