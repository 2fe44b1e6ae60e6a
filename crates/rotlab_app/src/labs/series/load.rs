//! Reading a recording into the series lab: a text in memory a chunk per frame, a dropped file a
//! slice per frame, or a text handed over in parts by `rotlab.loadSeries`. A long recording never
//! enters the wasm memory whole (docs/perf.md, "A 10⁶-row recording in the wasm memory").

use std::sync::Arc;

use rotlab_core::series::{Import, Mapping, SeriesParser};

use super::{Loaded, SeriesLab, Text, options};
use crate::labs::common::Player;

/// How many bytes of text are read per frame while a recording loads (a 10⁶-row CSV is ~66 MiB:
/// about 33 frames of ~20 ms of reading each, with a progress bar, instead of one frozen one).
const CHUNK_BYTES: usize = 2 * 1024 * 1024;
/// The largest text kept to be read again with other columns: a 10⁶-row CSV (~66 MiB) would
/// otherwise stay in the wasm memory beside its series (measured: 257 MiB after such a load
/// with the text kept).
const KEEP_TEXT_BYTES: usize = 16 * 1024 * 1024;

/// A recording being read a part per frame.
pub(super) struct Loading {
    source: Source,
    name: String,
    parser: SeriesParser,
}

/// Where a loading recording's text comes from.
enum Source {
    /// A text already in memory (a paste, an example, a text read again): a chunk per frame.
    Text { text: Text, at: usize },
    /// A dropped file, read a part at a time as the browser hands the parts over, so that the
    /// wasm memory never holds a long file whole.
    File(FileRead),
}

/// A dropped file being read part by part.
struct FileRead {
    file: egui::DroppedFileHandle,
    /// Bytes received so far, and the file's size (known once the first part has come).
    at: u64,
    total: Option<u64>,
    /// The bytes after the last line end received (a line, or a character, cut by a part).
    carry: Vec<u8>,
    /// The text so far, while it is short enough to keep ([`KEEP_TEXT_BYTES`]).
    kept: Option<String>,
    /// Where the part being read arrives.
    part: Part,
    waker: egui::Context,
}

/// Where a part of a dropped file arrives: its bytes and the file's size, or why not.
type Part = Arc<std::sync::Mutex<Option<Result<(Vec<u8>, u64), String>>>>;

impl std::fmt::Debug for Loading {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.source {
            Source::Text { text, at } => write!(f, "Loading({}, {at}/{})", self.name, text.len()),
            Source::File(r) => write!(f, "Loading({}, {}/{:?})", self.name, r.at, r.total),
        }
    }
}

/// A text handed over in parts by `rotlab.loadSeries` ([`SeriesLab::stream_begin`]), so that the
/// wasm memory never holds a long text whole.
#[derive(Debug)]
pub(super) struct Stream {
    /// With options: the options (the JSON of the JS object), a parser that only detects the
    /// columns, and the text it has seen; the real parser is made once the columns are known.
    options: Option<(String, SeriesParser, String)>,
    parser: Option<SeriesParser>,
    /// The text so far, while it is short enough to keep ([`KEEP_TEXT_BYTES`]).
    kept: Option<String>,
    /// Why it cannot be read (an option that does not fit the columns).
    error: Option<String>,
    /// The whole text's length (bytes, or UTF-16 units from JS), if known, until room for its
    /// rows has been made.
    total: Option<usize>,
}

impl Stream {
    /// The parser made from the detected columns and the options, fed what detection has seen.
    fn with_options(json: &str, detected: &Mapping, head: &str) -> Result<SeriesParser, String> {
        let mut parser = SeriesParser::new(Some(options::mapping_from_options(detected, json)?));
        parser.feed(head);
        Ok(parser)
    }
}

/// Makes room in `parser` for the rows of a text of `total` bytes, estimated from the rows of what
/// it has read so far (5 % more: an estimate a little short would grow the vectors by a copy).
fn reserve_for(parser: &mut SeriesParser, total: usize) {
    let (rows, fed) = (parser.rows(), parser.bytes());
    if rows > 0 && fed > 0 && fed < total {
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "a row count from a positive estimate"
        )]
        let estimate = (rows as f64 * total as f64 / fed as f64 * 1.05) as usize;
        parser.reserve(estimate.saturating_sub(rows));
    }
}

/// Appends `part` to a kept text, or stops keeping it once it is longer than [`KEEP_TEXT_BYTES`].
fn keep(kept: &mut Option<String>, part: &str) {
    if kept
        .as_ref()
        .is_some_and(|k| k.len() + part.len() > KEEP_TEXT_BYTES)
    {
        *kept = None;
    }
    if let Some(k) = kept {
        k.push_str(part);
    }
}

impl FileRead {
    /// Asks the browser for the next part ([`CHUNK_BYTES`] from [`Self::at`]); it arrives in
    /// [`Self::part`] and wakes the app.
    fn request(&self) {
        let (slot, waker) = (Arc::clone(&self.part), self.waker.clone());
        crate::platform::read_dropped_part(&self.file, self.at, CHUNK_BYTES as u64, move |part| {
            if let Ok(mut slot) = slot.lock() {
                *slot = Some(part);
            }
            waker.request_repaint();
        });
    }

    /// Feeds the lines of a part that has arrived (`total`: the file's size) and asks for the
    /// next; returns whether the file has been read to its end.
    fn take(&mut self, bytes: &[u8], total: u64, parser: &mut SeriesParser) -> bool {
        let first = self.total.is_none();
        self.at += bytes.len() as u64;
        self.total = Some(total);
        let last = self.at >= total || bytes.is_empty();
        let total = usize::try_from(total).unwrap_or(usize::MAX);
        if first && total > KEEP_TEXT_BYTES {
            self.kept = None;
        }
        if !last {
            // The browser reads the next part while this one is parsed.
            self.request();
        }
        self.carry.extend_from_slice(bytes);
        // A line end is never inside a UTF-8 character: what is fed is whole characters.
        let cut = if last {
            self.carry.len()
        } else {
            self.carry
                .iter()
                .rposition(|&b| b == b'\n')
                .map_or(0, |p| p + 1)
        };
        let text = String::from_utf8_lossy(&self.carry[..cut]);
        parser.feed(&text);
        if first {
            reserve_for(parser, total);
        }
        keep(&mut self.kept, &text);
        self.carry.drain(..cut);
        last
    }
}

impl SeriesLab {
    /// Starts reading `text` (a chunk per frame) with the mapping given, or detected.
    pub(super) fn start(&mut self, text: Text, name: String, mapping: Option<Mapping>) {
        self.error = None;
        self.exported = None;
        self.loading = Some(Loading {
            source: Source::Text { text, at: 0 },
            name,
            parser: SeriesParser::new(mapping),
        });
    }

    /// Reads the next chunk of a loading text, or the part of a dropped file that has arrived;
    /// returns whether it is still loading.
    pub(super) fn pump(&mut self) -> bool {
        let Some(loading) = &mut self.loading else {
            return false;
        };
        let done = match &mut loading.source {
            Source::Text { text, at } => {
                let mut end = (*at + CHUNK_BYTES).min(text.len());
                while !text.is_char_boundary(end) {
                    end += 1;
                }
                loading.parser.feed(&text[*at..end]);
                *at = end;
                end == text.len()
            }
            Source::File(read) => {
                let arrived = read.part.lock().ok().and_then(|mut slot| slot.take());
                match arrived {
                    None => false,
                    Some(Err(e)) => {
                        self.error = Some(format!("could not read {}: {e}", loading.name));
                        self.loading = None;
                        return false;
                    }
                    Some(Ok((bytes, total))) => read.take(&bytes, total, &mut loading.parser),
                }
            }
        };
        if !done {
            return true;
        }
        if let Some(done) = self.loading.take() {
            let text = match done.source {
                Source::Text { text, .. } => (text.len() <= KEEP_TEXT_BYTES).then_some(text),
                Source::File(read) => read.kept.map(Arc::new),
            };
            let result = done.parser.finish();
            self.finished(text, done.name, result);
        }
        false
    }

    fn finished(&mut self, text: Option<Text>, name: String, result: Result<Import, String>) {
        match result {
            Ok(import) => {
                self.mapping = Some(import.mapping.clone());
                self.player = Player::new(import.series.duration().max(1e-9), 1.0);
                self.loaded = Some(Loaded {
                    text,
                    name,
                    import,
                    derived: None,
                });
                self.error = None;
            }
            Err(e) => self.error = Some(e),
        }
    }

    /// The fraction of the loading text read and the rows read so far, if one is loading.
    pub(super) fn progress(&self) -> Option<(f32, usize)> {
        self.loading.as_ref().map(|l| {
            let fraction = match &l.source {
                Source::Text { text, at } => *at as f32 / text.len().max(1) as f32,
                Source::File(read) => read.total.map_or(0.0, |t| read.at as f32 / t.max(1) as f32),
            };
            (fraction, l.parser.rows())
        })
    }

    /// Starts reading a text handed over in parts (`rotlab.loadSeries`: [`Self::stream_part`]
    /// for each, then [`Self::stream_end`]); `options` is the JSON of the JS options object
    /// (see [`options::mapping_from_options`]), applied to the columns detected from the first
    /// rows, as for a whole text.
    /// `total`: the text's length, if known (room for its rows is made once the first rows are
    /// read, and a text longer than [`KEEP_TEXT_BYTES`] is not kept).
    pub fn stream_begin(&mut self, options: Option<&str>, total: Option<usize>) {
        let options = options
            .map(str::trim)
            .filter(|o| !o.is_empty() && *o != "null")
            .map(|o| (o.to_owned(), SeriesParser::new(None), String::new()));
        self.stream = Some(Stream {
            parser: options.is_none().then(|| SeriesParser::new(None)),
            options,
            kept: (total.unwrap_or(0) <= KEEP_TEXT_BYTES).then(String::new),
            error: None,
            total,
        });
    }

    /// Reads the next part of the text being handed over (cut anywhere, even inside a line).
    pub fn stream_part(&mut self, part: &str) {
        let Some(stream) = &mut self.stream else {
            return;
        };
        keep(&mut stream.kept, part);
        if stream.error.is_some() {
            return;
        }
        if let Some(parser) = &mut stream.parser {
            parser.feed(part);
            if parser.rows() > 0
                && let Some(total) = stream.total.take()
            {
                reserve_for(parser, total);
            }
            return;
        }
        let Some((json, detector, head)) = &mut stream.options else {
            return;
        };
        detector.feed(part);
        head.push_str(part);
        if let Some(detected) = detector.mapping() {
            match Stream::with_options(json, detected, head) {
                Ok(parser) => stream.parser = Some(parser),
                Err(e) => stream.error = Some(e),
            }
            stream.options = None;
        }
    }

    /// Finishes the text handed over: the recording is replaced if any row could be read.
    ///
    /// # Errors
    /// A sentence: no rows could be read, or an option is wrong. The loaded series is unchanged.
    pub fn stream_end(&mut self) -> Result<(), String> {
        let stream = self
            .stream
            .take()
            .ok_or_else(|| "no text was handed over".to_owned())?;
        if let Some(e) = stream.error {
            return Err(e);
        }
        let parser = match (stream.parser, stream.options) {
            (Some(parser), _) => parser,
            // A text shorter than detection needs: the columns detected from all of it.
            (None, Some((json, detector, head))) => {
                Stream::with_options(&json, &detector.finish()?.mapping, &head)?
            }
            (None, None) => return Err("no text was handed over".to_owned()),
        };
        let import = parser.finish()?;
        if import.series.is_empty() {
            return Err(import.errors.first().map_or_else(
                || "no rows could be read".to_owned(),
                |e| format!("no rows could be read; the first error: {e}"),
            ));
        }
        self.loading = None;
        let text = stream.kept.map(Arc::new);
        self.finished(text, "rotlab.loadSeries".to_owned(), Ok(import));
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
        self.error = None;
        self.exported = None;
        let read = FileRead {
            file,
            at: 0,
            total: None,
            carry: Vec::new(),
            kept: Some(String::new()),
            part: Part::default(),
            waker: ctx.clone(),
        };
        read.request();
        self.loading = Some(Loading {
            source: Source::File(read),
            name,
            parser: SeriesParser::new(None),
        });
        true
    }
}
