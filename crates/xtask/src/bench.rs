//! `cargo xtask bench`: every performance figure of the issue, measured in one run, in one table.
//!
//! 1. Builds `dist/` (as `cargo xtask build`) and a bare eframe + wgpu page (`crates/hello`) into
//!    `target/hello-dist/`, the same way (the web profile, wasm-bindgen as a library), and the same
//!    page with wgpu's WebGPU backend only (`hello` without `webgl`) into
//!    `target/hello-webgpu-dist/`: the floor of rotlab's WebGPU build.
//! 2. Sizes: each `.wasm` raw, gzip -9 and brotli (quality 11, window 22), and the transfer of
//!    `dist/` as a server that gzips every file would send it and as `dist/`'s own `.br` copies
//!    are sent.
//! 3. Browser (`tests/bench/browser.mjs`, headless Chromium on loopback): navigation to
//!    `rotlab.ready` over cold loads of both pages, main-thread CPU per frame while the body is
//!    dragged, and frames drawn in 5 s of idle.
//! 4. Core: ns per conversion from the core's criterion benches (short measurement), beside glam
//!    and nalgebra.
//!
//! It prints figures only; nothing here asserts a time.

use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use crate::{Result, WASM_TARGET, compress, root, serve};

/// Rotations per criterion iteration in `crates/rotlab_core/benches/conversions.rs` (slerp runs
/// over the 63 neighbouring pairs of the 64).
const CORE_BATCH: f64 = 64.0;
const CORE_PAIRS: f64 = 63.0;
/// Cold loads per page (the median is reported).
const LOADS: u32 = 10;
/// The core benchmarks that are the app's hot paths, as `group/function` for rotlab, glam and
/// nalgebra (`None` where that library has no counterpart).
const CORE_ROWS: [(&str, &str, Option<&str>, Option<&str>); 6] = [
    (
        "to_euler (XYZ)",
        "to_euler/rotlab XYZ",
        Some("to_euler/glam XYZ"),
        Some("to_euler/nalgebra xyz"),
    ),
    (
        "from_euler (XYZ)",
        "from_euler/rotlab XYZ",
        Some("from_euler/glam XYZ"),
        Some("from_euler/nalgebra xyz"),
    ),
    (
        "to_matrix",
        "to_matrix/rotlab",
        Some("to_matrix/glam"),
        Some("to_matrix/nalgebra"),
    ),
    (
        "from_matrix (rotlab validates)",
        "from_matrix/rotlab (validated)",
        Some("from_matrix/glam"),
        Some("from_matrix/nalgebra"),
    ),
    (
        "slerp",
        "slerp/rotlab",
        Some("slerp/glam"),
        Some("slerp/nalgebra"),
    ),
    (
        "apply to a vector",
        "apply/rotlab",
        Some("apply/glam"),
        Some("apply/nalgebra"),
    ),
];

/// Sizes of one file.
struct Sizes {
    raw: u64,
    gzip: u64,
    brotli: u64,
}

/// Everything one run measured.
struct Measured {
    /// The WebGPU-only build (what a browser with WebGPU loads) and the WebGL2-capable one.
    rotlab_wasm: Sizes,
    webgl_wasm: Sizes,
    hello_wasm: Sizes,
    /// `crates/hello` without `webgl`: what any eframe + wgpu WebGPU page costs.
    hello_webgpu_wasm: Sizes,
    /// Files in `dist/`, their raw bytes, the sum of their gzip -9 sizes, and the bytes sent
    /// with the precompressed `.br` copies.
    dist: (u64, u64, u64, u64),
    /// `key=value` lines of `tests/bench/browser.mjs`.
    browser: BTreeMap<String, String>,
    /// ns per criterion iteration by `group/function`.
    core: BTreeMap<String, f64>,
    /// µs of picking the scene's handles per pointer move (native, release).
    pick_us: Option<f64>,
}

impl Measured {
    fn browser(&self, key: &str) -> String {
        self.browser
            .get(key)
            .map_or_else(|| "?".to_owned(), Clone::clone)
    }
}

pub(crate) fn run(args: &[String]) -> Result {
    let started = Instant::now();
    let (dist, hello, hello_webgpu) = if args.iter().any(|a| a == "--no-build") {
        (
            root().join("dist"),
            target_dir().join(Hello::Stock.dir()),
            target_dir().join(Hello::WebGpuOnly.dir()),
        )
    } else {
        (
            crate::build_dist()?,
            build_hello(Hello::Stock)?,
            build_hello(Hello::WebGpuOnly)?,
        )
    };
    let build_s = started.elapsed().as_secs_f64();

    eprintln!("xtask: bench: compressing");
    let rotlab_wasm = sizes(&dist.join("pkg/rotlab_bg.wasm"), true)?;
    let webgl_wasm = sizes(&dist.join("pkg/webgl/rotlab_webgl_bg.wasm"), true)?;
    let hello_wasm = sizes(&hello.join("pkg/hello_bg.wasm"), true)?;
    let hello_webgpu_wasm = sizes(&hello_webgpu.join("pkg/hello_bg.wasm"), true)?;
    let transfer = transfer(&dist)?;
    let browser = browser(&dist, &hello, &hello_webgpu)?;
    let core = core()?;
    let pick_us = picking()?;
    let m = Measured {
        rotlab_wasm,
        webgl_wasm,
        hello_wasm,
        hello_webgpu_wasm,
        dist: transfer,
        browser,
        core,
        pick_us,
    };

    let mut out = std::io::stdout().lock();
    let write = |out: &mut std::io::StdoutLock, text: String| {
        writeln!(out, "{text}").map_err(|e| e.to_string())
    };
    write(
        &mut out,
        format!(
            "\nrotlab bench: headless Chromium ({} backend, software rendering) on loopback; \
             baseline = the bare eframe + wgpu page (crates/hello) for page rows, glam and \
             nalgebra for core rows; hello (WebGPU only) = that page with wgpu's WebGPU backend \
             only, the floor of the WebGPU build",
            m.browser("backend")
        ),
    )?;
    table(&m).print(&mut out).map_err(|e| e.to_string())?;
    write(
        &mut out,
        format!(
            "(builds {build_s:.0} s, whole bench {:.0} s)",
            started.elapsed().as_secs_f64()
        ),
    )?;
    write(
        &mut out,
        format!(
            "summary: wasm_gzip_kb={} ready_ms={} hello_ready_ms={} frame_ms_p50={} \
             frame_ms_p95={} idle_frames={} webgl_wasm_gzip_kb={} webgl_ready_ms={} \
             hello_webgpu_wasm_gzip_kb={} hello_webgpu_ready_ms={}",
            m.rotlab_wasm.gzip.div_ceil(1024),
            m.browser("ready_ms"),
            m.browser("hello_ready_ms"),
            m.browser("frame_ms_p50"),
            m.browser("frame_ms_p95"),
            m.browser("idle_frames"),
            m.webgl_wasm.gzip.div_ceil(1024),
            m.browser("webgl_ready_ms"),
            m.hello_webgpu_wasm.gzip.div_ceil(1024),
            m.browser("hello_webgpu_ready_ms"),
        ),
    )
}

fn table(m: &Measured) -> Table {
    let mut table = Table::default();
    let mib = |b: u64| format!("{:.2} MiB", b as f64 / 1_048_576.0);
    let (files, raw, gz, served) = m.dist;
    let sizes = |s: &Sizes| format!("{} / {} / {}", mib(s.raw), mib(s.gzip), mib(s.brotli));
    table.row_beside_floor(
        "wasm of the WebGPU build (what a browser with WebGPU loads): raw / gzip -9 / brotli q11",
        &sizes(&m.rotlab_wasm),
        &sizes(&m.hello_wasm),
        &sizes(&m.hello_webgpu_wasm),
        "gzip ≤ 1.20 MiB",
    );
    table.row(
        "wasm of the WebGL2 build (?backend=webgl2, or no WebGPU adapter): raw / gzip / brotli",
        &sizes(&m.webgl_wasm),
        "",
        "gzip ≤ 2.00 MiB, brotli ≤ 1.50",
    );
    table.row(
        &format!(
            "dist/ (both builds; a page loads one): {files} files, sum of per-file gzip -9 (raw)"
        ),
        &format!("{} ({})", mib(gz), mib(raw)),
        "",
        "",
    );
    table.row(
        "dist/ as served with its precompressed .br copies (br accepted)",
        &mib(served),
        "",
        "",
    );
    ready_rows(&mut table, m);
    frame_rows(&mut table, m);
    table.row(
        &format!(
            "frames drawn in 5 s idle (after {} ms for the last animation to end)",
            m.browser("settle_ms")
        ),
        &m.browser("idle_frames"),
        "",
        "0",
    );
    table.row(
        "µs to find the handle under the pointer, per pointer move (native release, 1280×720)",
        &m.pick_us
            .map_or_else(|| "?".to_owned(), |us| format!("{us:.1}")),
        "",
        "≪ 1000",
    );
    let per_op = |name: &str| m.core.get(name).map(|ns| ns / batch(name));
    for (label, ours, glam, nalgebra) in CORE_ROWS {
        let baseline = [("glam", glam), ("nalgebra", nalgebra)]
            .iter()
            .filter_map(|(lib, name)| name.and_then(&per_op).map(|ns| format!("{lib} {ns:.1}")))
            .collect::<Vec<_>>()
            .join(", ");
        table.row(
            &format!("core ns/op: {label}"),
            &per_op(ours).map_or_else(|| "?".to_owned(), |ns| format!("{ns:.1}")),
            &baseline,
            "",
        );
    }
    table
}

/// The rows of the cold loads: each build's time to `rotlab.ready` and its steps on the way.
fn ready_rows(table: &mut Table, m: &Measured) {
    let range = |key: &str| {
        format!(
            "{} ({}–{})",
            m.browser(&format!("{key}_ms")),
            m.browser(&format!("{key}_min_ms")),
            m.browser(&format!("{key}_max_ms"))
        )
    };
    table.row_beside_floor(
        &format!(
            "ready ms: navigation → rotlab.ready, median of {LOADS} cold loads (min–max); \
             WebGPU build ({})",
            m.browser("ready_wasm")
        ),
        &range("ready"),
        &range("hello_ready"),
        &range("hello_webgpu_ready"),
        "≤ 400",
    );
    table.row(
        &format!(
            "  the same for the WebGL2 build, ?backend=webgl2 ({})",
            m.browser("webgl_ready_wasm")
        ),
        &range("webgl_ready"),
        "",
        "≤ 1000",
    );
    for (key, build) in [("ready", "WebGPU"), ("webgl_ready", "WebGL2")] {
        table.row(
            &format!(
                "  {build} build, median ms from navigation: build picked / wasm instantiated / \
                 app started / first frame submitted"
            ),
            &format!(
                "{} / {} / {} / {}",
                m.browser(&format!("{key}_picked_ms")),
                m.browser(&format!("{key}_wasm_ms")),
                m.browser(&format!("{key}_started_ms")),
                m.browser(&format!("{key}_first_frame_ms"))
            ),
            "",
            "",
        );
    }
}

/// The rows of per-frame CPU time: orbiting the view, the same under a trace, turning the body.
fn frame_rows(table: &mut Table, m: &Measured) {
    table.row(
        &format!(
            "frame CPU ms while dragging on the scene (the view orbits): p50 / p95 over {} frames",
            m.browser("drag_frames")
        ),
        &format!(
            "{} / {}",
            m.browser("frame_ms_p50"),
            m.browser("frame_ms_p95")
        ),
        "",
        "≤ 4",
    );
    table.row(
        &format!(
            "  of which the main thread's own CPU (Chrome trace, {} more frames): p50 / p95; \
             rAF task wall p50",
            m.browser("traced_frames")
        ),
        &format!(
            "{} / {}; {}",
            m.browser("frame_cpu_ms_p50"),
            m.browser("frame_cpu_ms_p95"),
            m.browser("frame_wall_ms_p50")
        ),
        "",
        "",
    );
    table.row(
        &format!(
            "frame CPU ms while the α slider turns the body (every view and the overlays \
             rebuilt): p50 / p95 over {} frames",
            m.browser("turn_frames")
        ),
        &format!(
            "{} / {}",
            m.browser("turn_ms_p50"),
            m.browser("turn_ms_p95")
        ),
        "",
        "",
    );
    table.row(
        &format!(
            "  of which the main thread's own CPU (Chrome trace, {} more frames): p50 / p95; \
             rAF task wall p50",
            m.browser("turn_traced_frames")
        ),
        &format!(
            "{} / {}; {}",
            m.browser("turn_frame_cpu_ms_p50"),
            m.browser("turn_frame_cpu_ms_p95"),
            m.browser("turn_frame_wall_ms_p50")
        ),
        "",
        "",
    );
    table.row(
        "frames drawn per second during those two drags (orbit / turn)",
        &format!("{} / {}", m.browser("drag_fps"), m.browser("turn_fps")),
        "",
        "",
    );
    series_rows(table, m);
}

/// The 10⁶-row recording, read by `rotlab.loadSeries` and dropped as a file (`series_…` and
/// `series_drop_…` figures).
fn series_rows(table: &mut Table, m: &Measured) {
    for (p, how) in [
        (
            "series_",
            format!(
                "rotlab.loadSeries of a {}-row CSV ({} MiB): read / first frames of the series lab",
                m.browser("series_rows"),
                m.browser("series_mib")
            ),
        ),
        (
            "series_drop_",
            "the same CSV dropped as a file (fresh page): read in slices / first frames".to_owned(),
        ),
    ] {
        let f = |key: &str| m.browser(&format!("{p}{key}"));
        table.row(
            &how,
            &format!("{} ms / {} ms", f("load_ms"), f("first_frames_ms")),
            "",
            "",
        );
        table.row(
            "  wasm memory before → after (a wasm memory only grows: the peak)",
            &format!("{} → {} MiB", f("wasm_mib_before"), f("wasm_mib_after")),
            "",
            "",
        );
    }
}

fn target_dir() -> PathBuf {
    std::env::var("CARGO_TARGET_DIR").map_or_else(|_| root().join("target"), PathBuf::from)
}

/// The two builds of `crates/hello`.
#[derive(Clone, Copy)]
enum Hello {
    /// As it comes: eframe's `wgpu` (WebGPU and WebGL2), the stock baseline.
    Stock,
    /// Without `webgl`: wgpu's WebGPU backend only, as rotlab's WebGPU build.
    WebGpuOnly,
}

impl Hello {
    /// The output directory under the target directory.
    fn dir(self) -> &'static str {
        match self {
            Self::Stock => "hello-dist",
            Self::WebGpuOnly => "hello-webgpu-dist",
        }
    }
}

/// Builds `crates/hello` for the web into `target/hello-dist/` or `target/hello-webgpu-dist/`
/// (the flow of `build_dist`). Both write the same `hello.wasm`, so each is bindgen'd right after
/// its own build.
fn build_hello(variant: Hello) -> Result<PathBuf> {
    let mut args = vec![
        "rustc",
        "--profile",
        crate::WEB_PROFILE,
        "--target",
        WASM_TARGET,
        "-p",
        "hello",
        "--lib",
        "--crate-type",
        "cdylib",
    ];
    if let Hello::WebGpuOnly = variant {
        args.push("--no-default-features");
    }
    crate::cargo(&args)?;
    let wasm = target_dir()
        .join(WASM_TARGET)
        .join(crate::WEB_PROFILE)
        .join("hello.wasm");
    let out = target_dir().join(variant.dir());
    if out.exists() {
        std::fs::remove_dir_all(&out)
            .map_err(|e| format!("cannot clear {}: {e}", out.display()))?;
    }
    crate::bindgen(&wasm, "hello", &out.join("pkg"))?;
    for file in ["index.html", "hello.js"] {
        let from = root().join("crates/hello/web").join(file);
        std::fs::copy(&from, out.join(file))
            .map_err(|e| format!("cannot copy {}: {e}", from.display()))?;
    }
    Ok(out)
}

fn sizes(path: &Path, with_brotli: bool) -> Result<Sizes> {
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    Ok(Sizes {
        raw: bytes.len() as u64,
        gzip: compress::gzip(&bytes)?.len() as u64,
        brotli: if with_brotli {
            compress::brotli(&bytes)?.len() as u64
        } else {
            0
        },
    })
}

/// Every file under `dir` but the precompressed copies: (count, raw bytes, sum of each file's
/// gzip -9 size, sum of what a brotli-accepting browser is sent: the `.br` copy where `dist`
/// wrote one, else the file).
fn transfer(dir: &Path) -> Result<(u64, u64, u64, u64)> {
    let mut totals = (0, 0, 0, 0);
    let entries =
        std::fs::read_dir(dir).map_err(|e| format!("cannot read {}: {e}", dir.display()))?;
    for entry in entries.flatten() {
        let path = entry.path();
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        let (files, raw, gz, served) = if path.is_dir() {
            transfer(&path)?
        } else if ext == "br" || ext == "gz" {
            continue;
        } else {
            let s = sizes(&path, false)?;
            let mut br = path.as_os_str().to_owned();
            br.push(".br");
            let served = std::fs::metadata(PathBuf::from(br)).map_or(s.raw, |m| m.len());
            (1, s.raw, s.gzip, served)
        };
        totals = (
            totals.0 + files,
            totals.1 + raw,
            totals.2 + gz,
            totals.3 + served,
        );
    }
    Ok(totals)
}

/// Serves the three pages and runs `tests/bench/browser.mjs`; returns its `key=value` lines.
fn browser(dist: &Path, hello: &Path, hello_webgpu: &Path) -> Result<BTreeMap<String, String>> {
    let tests = root().join("tests");
    if !tests.join("node_modules/playwright-core").exists() {
        crate::run(
            "npm",
            &["ci", "--prefix", "tests", "--no-audit", "--no-fund"],
        )?;
    }
    let rotlab = serve::spawn(dist, 0)?;
    let baseline = serve::spawn(hello, 0)?;
    let floor = serve::spawn(hello_webgpu, 0)?;
    eprintln!("xtask: bench: browser ({LOADS} cold loads of each page, drag, idle)");
    let output = Command::new("node")
        .arg("tests/bench/browser.mjs")
        .env("ROTLAB_URL", format!("http://127.0.0.1:{}/", rotlab.port))
        .env("HELLO_URL", format!("http://127.0.0.1:{}/", baseline.port))
        .env(
            "HELLO_WEBGPU_URL",
            format!("http://127.0.0.1:{}/", floor.port),
        )
        .env("BENCH_LOADS", LOADS.to_string())
        .current_dir(root())
        .stderr(std::process::Stdio::inherit())
        .output()
        .map_err(|e| format!("cannot run node: {e}"))?;
    if !output.status.success() {
        return Err(format!(
            "tests/bench/browser.mjs failed ({})",
            output.status
        ));
    }
    Ok(String::from_utf8_lossy(&output.stdout)
        .lines()
        .filter_map(|l| l.split_once('='))
        .map(|(k, v)| (k.trim().to_owned(), v.trim().to_owned()))
        .collect())
}

/// Runs the core's criterion benches briefly; returns ns per iteration by `group/function`.
fn core() -> Result<BTreeMap<String, f64>> {
    eprintln!("xtask: bench: core (criterion, short measurement)");
    let stdout = cargo_stdout(
        "cargo bench",
        &[
            "bench",
            "-p",
            "rotlab_core",
            "--bench",
            "conversions",
            "--",
            "--output-format",
            "bencher",
            "--warm-up-time",
            "0.5",
            "--measurement-time",
            "1",
            "--noplot",
        ],
    )?;
    // bencher format: `test to_euler/rotlab XYZ ... bench:         512 ns/iter (+/- 7)`
    Ok(stdout
        .lines()
        .filter_map(|line| {
            let rest = line.strip_prefix("test ")?;
            let (name, figures) = rest.split_once(" ... bench:")?;
            let ns = figures.split_whitespace().next()?.replace(',', "");
            Some((name.trim().to_owned(), ns.parse().ok()?))
        })
        .collect())
}

/// The picking measurement: the app's ignored test `picking_cost_per_pointer_move` in release,
/// which prints `pick_us_per_move=N`.
fn picking() -> Result<Option<f64>> {
    eprintln!("xtask: bench: picking the scene's handles (native release test)");
    let stdout = cargo_stdout(
        "the picking measurement",
        &[
            "test",
            "--release",
            "-p",
            "rotlab_app",
            "--lib",
            "picking_cost_per_pointer_move",
            "--",
            "--ignored",
            "--nocapture",
        ],
    )?;
    Ok(stdout
        .lines()
        .find_map(|line| line.trim().strip_prefix("pick_us_per_move="))
        .and_then(|v| v.split_whitespace().next()?.parse().ok()))
}

/// The standard output of `cargo ARGS` in the workspace (its errors go to ours); `what` names
/// it in the error when it fails.
fn cargo_stdout(what: &str, args: &[&str]) -> Result<String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let output = Command::new(cargo)
        .args(args)
        .current_dir(root())
        .stderr(std::process::Stdio::inherit())
        .output()
        .map_err(|e| format!("cannot run {what}: {e}"))?;
    if !output.status.success() {
        return Err(format!("{what} failed ({})", output.status));
    }
    Ok(String::from_utf8_lossy(&output.stdout).into_owned())
}

fn batch(name: &str) -> f64 {
    if name.starts_with("slerp/") {
        CORE_PAIRS
    } else {
        CORE_BATCH
    }
}

/// A Markdown table: measure | rotlab | baseline | hello (WebGPU only) | goal.
#[derive(Default)]
struct Table {
    rows: Vec<[String; 5]>,
}

impl Table {
    /// A row with nothing in the floor's column.
    fn row(&mut self, what: &str, ours: &str, baseline: &str, goal: &str) {
        self.row_beside_floor(what, ours, baseline, "", goal);
    }

    fn row_beside_floor(
        &mut self,
        what: &str,
        ours: &str,
        baseline: &str,
        floor: &str,
        goal: &str,
    ) {
        self.rows.push([
            what.to_owned(),
            ours.to_owned(),
            baseline.to_owned(),
            floor.to_owned(),
            goal.to_owned(),
        ]);
    }

    fn print(&self, out: &mut impl Write) -> std::io::Result<()> {
        let header = [
            "measure".to_owned(),
            "rotlab".to_owned(),
            "baseline".to_owned(),
            "hello (WebGPU only)".to_owned(),
            "goal".to_owned(),
        ];
        let mut widths = [0; 5];
        for row in std::iter::once(&header).chain(&self.rows) {
            for (w, cell) in widths.iter_mut().zip(row) {
                *w = (*w).max(cell.chars().count());
            }
        }
        let line = |out: &mut dyn Write, row: &[String; 5]| -> std::io::Result<()> {
            let cells: Vec<String> = row
                .iter()
                .zip(widths)
                .map(|(cell, w)| format!("{cell}{}", " ".repeat(w - cell.chars().count())))
                .collect();
            writeln!(out, "| {} |", cells.join(" | "))
        };
        line(out, &header)?;
        let rule: Vec<String> = widths.iter().map(|w| "-".repeat(*w)).collect();
        writeln!(out, "|-{}-|", rule.join("-|-"))?;
        for row in &self.rows {
            line(out, row)?;
        }
        Ok(())
    }
}
