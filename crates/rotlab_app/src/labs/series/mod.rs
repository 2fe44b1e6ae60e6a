//! `lab=series`: a recorded orientation time series, imported (paste, file drop, an example,
//! `rotlab.loadSeries`), cleaned pass by pass, and replayed with the body following it, trails of
//! its axes and charts over time; or the device's own orientation (`deviceorientation`).
//!
//! Not in the notes (which treat one rotation at a time). Reading, cleaning, |ω| and the W3C
//! convention are `rotlab_core::series`; this module only keeps the recording and the clock.

mod controls;
mod device;
mod options;
mod view;

use std::sync::Arc;

use rotlab_core::series::clean::{self, Passes, Report};
use rotlab_core::series::{Import, Mapping, Series, SeriesParser};
use rotlab_core::{EulerConvention, Rotation};

use super::common::Player;
use crate::state::api::SeriesSummary;

/// How many bytes of text are read per frame while a recording loads (a 10⁶-row CSV is ~50 MB:
/// about a hundred frames, with a progress bar, instead of one frozen one).
const CHUNK_BYTES: usize = 512 * 1024;
/// The largest text kept to be read again with other columns: a 10⁶-row CSV (~66 MiB) would
/// otherwise stay in the wasm memory beside its series (measured: 257 MiB after such a load
/// with the text kept).
const KEEP_TEXT_BYTES: usize = 16 * 1024 * 1024;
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
/// other columns). `Arc<String>`, not `Arc<str>`: a `String` handed over (from JS) is not copied.
type Text = Arc<String>;

/// A text being read a chunk per frame.
struct Loading {
    text: Text,
    name: String,
    at: usize,
    parser: SeriesParser,
}

impl std::fmt::Debug for Loading {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Loading({}, {}/{})", self.name, self.at, self.text.len())
    }
}

/// What is derived from the recording for the chosen passes and convention.
#[derive(Debug)]
struct Derived {
    key: (EulerConvention, Passes, bool),
    cleaned: Series,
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
    /// The text, to read it again with other columns; not kept past [`KEEP_TEXT_BYTES`].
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
    /// A dropped file's name and bytes, once the browser has read them.
    dropped: Dropped,
}

/// Where a dropped file's bytes arrive (the browser reads them asynchronously).
type Dropped = Arc<std::sync::Mutex<Option<(String, Result<Vec<u8>, String>)>>>;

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
            dropped: Dropped::default(),
        }
    }
}

impl SeriesLab {
    /// Starts reading `text` (a chunk per frame) with the mapping given, or detected.
    fn start(&mut self, text: Text, name: String, mapping: Option<Mapping>) {
        self.error = None;
        self.exported = None;
        self.loading = Some(Loading {
            text,
            name,
            at: 0,
            parser: SeriesParser::new(mapping),
        });
    }

    /// Reads the next chunk of a loading text; returns whether it is still loading.
    fn pump(&mut self) -> bool {
        let arrived = self.dropped.lock().ok().and_then(|mut slot| slot.take());
        match arrived {
            Some((name, Ok(bytes))) => {
                let text = String::from_utf8(bytes)
                    .unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned());
                self.start(Arc::new(text), name, None);
            }
            Some((name, Err(e))) => self.error = Some(format!("could not read {name}: {e}")),
            None => {}
        }
        let Some(loading) = &mut self.loading else {
            return false;
        };
        let text = &loading.text;
        let mut end = (loading.at + CHUNK_BYTES).min(text.len());
        while !text.is_char_boundary(end) {
            end += 1;
        }
        loading.parser.feed(&text[loading.at..end]);
        loading.at = end;
        if end < text.len() {
            return true;
        }
        if let Some(done) = self.loading.take() {
            let result = done.parser.finish();
            self.finished(done.text, done.name, result);
        }
        false
    }

    fn finished(&mut self, text: Text, name: String, result: Result<Import, String>) {
        match result {
            Ok(import) => {
                self.mapping = Some(import.mapping.clone());
                self.player = Player::new(import.series.duration().max(1e-9), 1.0);
                self.loaded = Some(Loaded {
                    text: (text.len() <= KEEP_TEXT_BYTES).then_some(text),
                    name,
                    import,
                    derived: None,
                });
                self.error = None;
            }
            Err(e) => self.error = Some(e),
        }
    }

    /// The fraction of the loading text read, if one is loading.
    fn progress(&self) -> Option<f32> {
        self.loading
            .as_ref()
            .map(|l| l.at as f32 / l.text.len().max(1) as f32)
    }

    /// Reads `text` at once (`rotlab.loadSeries`): `options` is the JSON of the JS options object
    /// (see [`options::mapping_from_options`]).
    ///
    /// # Errors
    /// A sentence: no rows could be read, or an option is wrong. The loaded series is unchanged.
    pub fn load_now(&mut self, text: String, options: Option<&str>) -> Result<(), String> {
        let detected = rotlab_core::series::parse(&text, None)?;
        let import = match options.filter(|o| !o.trim().is_empty() && o.trim() != "null") {
            Some(o) => {
                let mapping = options::mapping_from_options(&detected.mapping, o)?;
                rotlab_core::series::parse(&text, Some(mapping))?
            }
            None => detected,
        };
        if import.series.is_empty() {
            return Err(import.errors.first().map_or_else(
                || "no rows could be read".to_owned(),
                |e| format!("no rows could be read; the first error: {e}"),
            ));
        }
        self.loading = None;
        self.finished(Arc::new(text), "rotlab.loadSeries".to_owned(), Ok(import));
        Ok(())
    }

    /// Starts reading a file dropped on the page this frame (the browser hands its bytes over
    /// later; [`Self::pump`] picks them up); returns whether one was dropped.
    pub fn take_dropped(&mut self, ctx: &egui::Context) -> bool {
        let Some(file) = ctx.input(|i| i.raw.dropped_files.first().cloned()) else {
            return false;
        };
        let name = file.path().file_name().map_or_else(
            || "dropped file".to_owned(),
            |n| n.to_string_lossy().into_owned(),
        );
        let slot = Arc::clone(&self.dropped);
        let waker = ctx.clone();
        crate::platform::read_dropped(&file, move |bytes| {
            if let Ok(mut slot) = slot.lock() {
                *slot = Some((name, bytes));
            }
            waker.request_repaint();
        });
        true
    }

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
        let (cleaned, report) = clean::clean(&loaded.import.series, passes);
        let (angles, margins, jumps) = clean::euler_angles(&cleaned.quats, convention, unwrap);
        let speed = clean::angular_speed(&cleaned);
        let (t0, end) = (
            cleaned.time.first().copied().unwrap_or(0.0),
            cleaned.duration(),
        );
        let plots = [
            view::plot(&cleaned.time, t0, end, 3, &|k, i| angles[i][k].to_degrees()),
            view::plot(&cleaned.time, t0, end, 4, &|k, i| {
                let q = cleaned.quats[i];
                [q.w, q.x, q.y, q.z][k]
            }),
            view::plot(&cleaned.time, t0, end, 1, &|_, i| speed[i].to_degrees()),
        ];
        let locks = clean::lock_spans(&cleaned.time, &margins, LOCK_WITHIN_DEGREES.to_radians());
        loaded.derived = Some(Derived {
            key,
            cleaned,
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
