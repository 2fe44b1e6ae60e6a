//! `cargo xtask <command>`: build the web bundle, serve it, run every check.
//!
//! - `build` (alias `dist`): the two wasm32 builds of the `web` profile (WebGPU only, and WebGL2-capable;
//!   `WEB_BUILDS`), wasm-bindgen (as a library, no CLI download), and a static `dist/` that works
//!   from any static host and from a sub-path, with `.br` and `.gz` copies beside every file of at
//!   least 1 KiB that compresses (`compress.rs`).
//! - `serve [--port N]`: `build`, then serve `dist/` on <http://127.0.0.1:8080> (or N).
//! - `test`: fmt, clippy (native and wasm32), the layering check, `cargo doc` with warnings
//!   denied, `cargo test`, the wasm build and the browser end-to-end tests in `tests/`. This is the one command CI runs.
//!
//! Commands that build for the web first add the `wasm32-unknown-unknown` target to the pinned
//! toolchain when it is missing (`toolchain.rs`).

mod bench;
mod compress;
mod serve;
#[cfg(test)]
mod testdir;
mod toolchain;
mod web_builds;

use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::Command;

use web_builds::WEB_BUILDS;

type Result<T = ()> = std::result::Result<T, String>;

const WASM_TARGET: &str = "wasm32-unknown-unknown";
/// Crates the rotation core must never depend on (it is pure mathematics).
const FORBIDDEN_IN_CORE: [&str; 5] = ["wgpu", "egui", "eframe", "winit", "wasm-bindgen"];

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let command = args.first().map(String::as_str);
    // Every command that builds for the web first makes sure the toolchain can.
    let ready = if matches!(
        command,
        Some("build" | "dist" | "serve" | "test" | "bench" | "soak")
    ) {
        toolchain::ensure_wasm_target()
    } else {
        Ok(())
    };
    let result = ready.and_then(|()| match command {
        Some("build" | "dist") => build_dist_with(profile_arg(&args)).map(|_| ()),
        Some("serve") => port_arg(&args).and_then(|port| {
            let dist = build_dist_with(profile_arg(&args))?;
            serve::serve_forever(&dist, port)
        }),
        Some("test") => test(),
        Some("bench") => bench::run(&args[1..]),
        Some("fuzz") => fuzz(),
        Some("soak") => minutes_arg(&args).and_then(soak),
        _ => Err(
            "usage: cargo xtask <build|dist [--profiling]|serve [--port N] [--profiling]|test|bench [--no-build]|fuzz|soak [--minutes N]>"
                .to_owned(),
        ),
    });
    if let Err(e) = result {
        eprintln!("xtask: {e}");
        std::process::exit(1);
    }
}

/// The value after `--name`, or `default` when the flag is absent.
fn flag<T: std::str::FromStr>(
    args: &[String],
    name: &str,
    default: T,
    ok: impl Fn(&T) -> bool,
) -> Result<T> {
    match args.iter().position(|a| a == name) {
        None => Ok(default),
        Some(i) => args
            .get(i + 1)
            .and_then(|v| v.parse().ok())
            .filter(|v| ok(v))
            .ok_or_else(|| format!("{name} needs a valid value")),
    }
}

fn minutes_arg(args: &[String]) -> Result<f64> {
    flag(args, "--minutes", 10.0, |m: &f64| m.is_finite() && *m > 0.0)
}

/// 10⁶ arbitrary strings through every parser: the core's text parsers (a dev build, so a panic
/// is caught and counted) and the app's fragment handling (state unchanged on every rejection).
fn fuzz() -> Result {
    cargo(&[
        "run",
        "-p",
        "rotlab_core",
        "--example",
        "fuzz_parsers",
        "--",
        "1000000",
    ])?;
    cargo(&[
        "test",
        "-p",
        "rotlab_app",
        "--lib",
        "a_million_arbitrary_fragments",
        "--",
        "--ignored",
    ])
}

/// Plays an animation for `minutes` in headless Chromium and prints wasm memory over time.
fn soak(minutes: f64) -> Result {
    let dist = build_dist()?;
    let server = serve::spawn(&dist, 0)?;
    let status = Command::new("node")
        .args(["tests/soak/soak.mjs"])
        .env("ROTLAB_URL", format!("http://127.0.0.1:{}/", server.port))
        .env("ROTLAB_SOAK_MINUTES", minutes.to_string())
        .current_dir(root())
        .status()
        .map_err(|e| format!("cannot run node: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("soak failed ({status})"))
    }
}

fn port_arg(args: &[String]) -> Result<u16> {
    flag(args, "--port", 8080, |_| true)
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Runs a command in the workspace root; fails with the command line if it fails.
fn run(program: &str, args: &[&str]) -> Result {
    run_with_env(program, args, &[])
}

/// [`run`] with extra environment variables.
fn run_with_env(program: &str, args: &[&str], envs: &[(&str, &str)]) -> Result {
    eprintln!("xtask: $ {program} {}", args.join(" "));
    let status = Command::new(program)
        .args(args)
        .envs(envs.iter().copied())
        .current_dir(root())
        .status()
        .map_err(|e| format!("cannot run {program}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("`{program} {}` failed ({status})", args.join(" ")))
    }
}

/// `cargo` through rustup's proxy, so `rust-toolchain.toml` picks the toolchain.
fn cargo_program() -> String {
    "cargo".to_owned()
}

fn cargo(args: &[&str]) -> Result {
    run(&cargo_program(), args)
}

/// The cargo profile of the web builds: release at `opt-level = "z"` (see the workspace Cargo.toml).
const WEB_PROFILE: &str = "web";

/// `--profiling`: the `profiling` cargo profile (the web profile with function names kept, so a
/// browser profile or a size breakdown names Rust functions); else [`WEB_PROFILE`].
fn profile_arg(args: &[String]) -> &'static str {
    if args.iter().any(|a| a == "--profiling") {
        "profiling"
    } else {
        WEB_PROFILE
    }
}

/// Builds the app for the web ([`WEB_PROFILE`]) and assembles `dist/`. Returns the path of `dist/`.
fn build_dist() -> Result<PathBuf> {
    build_dist_with(WEB_PROFILE)
}

/// [`build_dist`] with the cargo profile `profile` ([`WEB_PROFILE`] or `profiling`).
fn build_dist_with(profile: &str) -> Result<PathBuf> {
    // The build id shown in the UI ("rotlab 0.1.0 (abc1234)") names the commit.
    let build_id = git_short_hash().unwrap_or_else(|| "dev build".to_owned());
    let root = root();
    let target_dir =
        std::env::var("CARGO_TARGET_DIR").map_or_else(|_| root.join("target"), PathBuf::from);
    let mut wasms = Vec::new();
    for build in &WEB_BUILDS {
        // `rustc --crate-type cdylib` so native builds of the lib stay a plain rlib (no slow .so
        // link). The dependencies both builds share with the same features are built once.
        let mut args = vec![
            "rustc",
            "--profile",
            profile,
            "--target",
            WASM_TARGET,
            "-p",
            build.package,
            "--lib",
            "--crate-type",
            "cdylib",
        ];
        args.extend(build.features);
        let started = std::time::Instant::now();
        run_with_env(&cargo_program(), &args, &[("ROTLAB_BUILD", &build_id)])?;
        eprintln!(
            "xtask: the {} build took {:.0} s",
            build.backend,
            started.elapsed().as_secs_f64()
        );
        let wasm = target_dir
            .join(WASM_TARGET)
            .join(profile)
            .join(format!("{}.wasm", build.package));
        wasms.push((wasm, build));
    }
    let dist = root.join("dist");
    if dist.exists() {
        std::fs::remove_dir_all(&dist).map_err(|e| format!("cannot clear dist/: {e}"))?;
    }
    for (wasm, build) in &wasms {
        let out = dist.join(build.dir);
        eprintln!(
            "xtask: wasm-bindgen {} -> {}",
            wasm.display(),
            out.display()
        );
        bindgen(wasm, build.name, &out)?;
    }
    copy_file(&root.join("index.html"), &dist.join("index.html"))?;
    copy_dir(&root.join("web"), &dist)?;
    // The fonts are compiled into the wasm (rotlab_app/src/fonts.rs); the page never fetches them.
    copy_dir_except(&root.join("assets"), &dist.join("assets"), &["fonts"])?;
    write_service_worker(&dist)?;
    // Last, so the copies are of the final files (sw.js with its list filled in).
    let started = std::time::Instant::now();
    let compressed = compress::precompress(&dist)?;
    eprint!("{}", compress::report(&compressed));
    eprintln!(
        "xtask: dist/ ready; .br and .gz beside the {} files of at least {} bytes ({:.1} s)",
        compressed.len(),
        compress::MIN_BYTES,
        started.elapsed().as_secs_f64()
    );
    Ok(dist)
}

fn git_short_hash() -> Option<String> {
    let out = Command::new("git")
        .args(["rev-parse", "--short", "HEAD"])
        .current_dir(root())
        .output()
        .ok()?;
    let hash = String::from_utf8(out.stdout).ok()?.trim().to_owned();
    (out.status.success() && !hash.is_empty()).then_some(hash)
}

/// Fills in the service worker's build id (a hash of every other file of `dist/`, so that any
/// change makes a new cache), its list of files to cache on install (all but the builds) and each
/// build's files (cached once a page has used that build).
fn write_service_worker(dist: &Path) -> Result {
    let sw = dist.join("sw.js");
    let text =
        std::fs::read_to_string(&sw).map_err(|e| format!("cannot read {}: {e}", sw.display()))?;
    let mut files = Vec::new();
    list_files(dist, dist, &mut files)?;
    files.retain(|f| f.as_str() != "sw.js");
    files.sort();
    let mut hash = Vec::new();
    for file in &files {
        let bytes =
            std::fs::read(dist.join(file)).map_err(|e| format!("cannot read {file}: {e}"))?;
        hash.extend(file.as_bytes());
        hash.extend(fnv1a(&bytes).to_le_bytes());
    }
    let mut built = Vec::new();
    let mut builds = Vec::new();
    for build in &WEB_BUILDS {
        let files = build.files(dist)?;
        let quoted: Vec<String> = files.iter().map(|f| format!("'{f}'")).collect();
        builds.push(format!("{}: [{}]", build.backend, quoted.join(", ")));
        built.extend(files);
    }
    let listed: Vec<String> = files
        .iter()
        .filter(|f| !built.contains(f))
        .map(|f| format!("'{f}'"))
        .collect();
    let text = text
        .replace("__ROTLAB_BUILD__", &format!("{:016x}", fnv1a(&hash)))
        .replace("/*__ROTLAB_FILES__*/", &listed.join(", "))
        .replace("/*__ROTLAB_BUILDS__*/", &builds.join(", "));
    std::fs::write(&sw, text).map_err(|e| format!("cannot write {}: {e}", sw.display()))
}

fn list_files(base: &Path, dir: &Path, out: &mut Vec<String>) -> Result {
    let entries =
        std::fs::read_dir(dir).map_err(|e| format!("cannot read {}: {e}", dir.display()))?;
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            list_files(base, &path, out)?;
        } else if let Ok(rel) = path.strip_prefix(base) {
            out.push(rel.to_string_lossy().replace('\\', "/"));
        }
    }
    Ok(())
}

/// 64-bit FNV-1a: a stable content hash for cache names.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// wasm-bindgen (as a library) for the web: `out/NAME.js` and `out/NAME_bg.wasm`.
#[cfg(feature = "bindgen")]
pub(crate) fn bindgen(wasm: &Path, name: &str, out: &Path) -> Result {
    wasm_bindgen_cli_support::Bindgen::new()
        .input_path(wasm)
        .web(true)
        .map_err(|e| format!("wasm-bindgen: {e}"))?
        // Without this, init() has no default wasm URL.
        .omit_default_module_path(false)
        .typescript(false)
        .out_name(name)
        .generate(out)
        .map_err(|e| format!("wasm-bindgen: {e:#}"))
}

/// Without the `bindgen` feature (the unit-test build) there is no web build.
#[cfg(not(feature = "bindgen"))]
pub(crate) fn bindgen(_wasm: &Path, _name: &str, _out: &Path) -> Result {
    Err("this xtask was built without its `bindgen` feature: use `cargo xtask`".to_owned())
}

fn copy_file(from: &Path, to: &Path) -> Result {
    std::fs::copy(from, to)
        .map(|_| ())
        .map_err(|e| format!("cannot copy {} to {}: {e}", from.display(), to.display()))
}

fn copy_dir(from: &Path, to: &Path) -> Result {
    copy_dir_except(from, to, &[])
}

/// [`copy_dir`] without the entries of `from` named in `skip` (at the top level only).
fn copy_dir_except(from: &Path, to: &Path, skip: &[&str]) -> Result {
    std::fs::create_dir_all(to).map_err(|e| format!("cannot create {}: {e}", to.display()))?;
    let entries =
        std::fs::read_dir(from).map_err(|e| format!("cannot read {}: {e}", from.display()))?;
    for entry in entries.flatten() {
        if skip.iter().any(|s| entry.file_name() == *s) {
            continue;
        }
        let path = entry.path();
        let dest = to.join(entry.file_name());
        if path.is_dir() {
            copy_dir(&path, &dest)?;
        } else {
            copy_file(&path, &dest)?;
        }
    }
    Ok(())
}

/// The one test command: every check, in the order that fails fastest.
fn test() -> Result {
    ensure_system_packages()?;
    cargo(&["fmt", "--all", "--check"])?;
    check_core_layering()?;
    web_builds::check_dependencies()?;
    // xtask natively (a check build of its own dependencies only); the web crates for wasm32.
    cargo(&[
        "clippy",
        "-p",
        "xtask",
        "--all-targets",
        "--",
        "-D",
        "warnings",
    ])?;
    // The crates that run in the browser, checked and documented for wasm32.
    let web = [
        "-p",
        "rotlab_app",
        "-p",
        "rotlab_core",
        "-p",
        "hello",
        "-p",
        "rotlab_webgl",
        "--target",
        WASM_TARGET,
    ];
    cargo(&[&["clippy"][..], &web, &["--", "-D", "warnings"]].concat())?;
    // The WebGPU-only builds' configuration: the app and hello without `webgl` compile against
    // other features of eframe, egui-wgpu and wgpu (only those, the app and hello are checked
    // again; hello gives egui the same features as in the first pass).
    let lean = [
        "-p",
        "rotlab_app",
        "-p",
        "hello",
        "--no-default-features",
        "--target",
        WASM_TARGET,
    ];
    cargo(&[&["clippy"][..], &lean, &["--", "-D", "warnings"]].concat())?;
    // Broken intra-doc links and malformed doc comments fail like lints do. The web crates are
    // documented for wasm32 and xtask for the host, right after their clippy passes: rustdoc then
    // reuses the dependencies' metadata those passes built (a host doc of the whole workspace
    // checked eframe and wgpu once more, 2 min 40 s cold) and also sees the web-only code.
    let doc_env = [("RUSTDOCFLAGS", "-D warnings")];
    run_with_env(
        &cargo_program(),
        &[&["doc", "--no-deps"][..], &web].concat(),
        &doc_env,
    )?;
    run_with_env(
        &cargo_program(),
        &["doc", "--no-deps", "-p", "xtask"],
        &doc_env,
    )?;
    // xtask's own unit tests (the dev server, the compression, the toolchain check) without the
    // bindgen feature: no debug build of wasm-bindgen, about 10 s cold.
    cargo(&["test", "-p", "xtask", "--no-default-features"])?;
    // The test build is the native lint of the tested crates: clippy-driver, as cargo's
    // workspace wrapper, compiles every target (benches and examples too) and lints it with
    // `-D warnings`, so the dependencies are built once instead of once for clippy and once for
    // the tests. xtask (tested above) and hello (no tests) are left out: that saves a debug build
    // of wasm-bindgen and keeps hello's default fonts out of the app's test build.
    let clippy_driver = clippy_driver()?;
    let lint_env = [
        ("RUSTC_WORKSPACE_WRAPPER", clippy_driver.as_str()),
        (
            "CLIPPY_ARGS",
            "-D__CLIPPY_HACKERY__warnings__CLIPPY_HACKERY__",
        ),
    ];
    let tested = ["--workspace", "--exclude", "xtask", "--exclude", "hello"];
    let mut build = vec!["test", "--no-run", "--all-targets"];
    build.extend(tested);
    run_with_env(&cargo_program(), &build, &lint_env)?;
    let mut test = vec!["test"];
    test.extend(tested);
    run_with_env(&cargo_program(), &test, &lint_env)?;
    let dist = build_dist()?;
    browser_tests(&dist)
}

/// The pinned toolchain's `clippy-driver` (rust-toolchain.toml lists the clippy component).
fn clippy_driver() -> Result<String> {
    let out = Command::new("rustc")
        .args(["--print", "sysroot"])
        .current_dir(root())
        .output()
        .map_err(|e| format!("cannot run rustc: {e}"))?;
    let sysroot = String::from_utf8_lossy(&out.stdout).trim().to_owned();
    let driver = Path::new(&sysroot).join("bin").join("clippy-driver");
    if out.status.success() && driver.exists() {
        Ok(driver.to_string_lossy().into_owned())
    } else {
        Err(format!(
            "no clippy-driver in {sysroot}/bin: `rustup component add clippy`"
        ))
    }
}

/// Debian's Chromium and Firefox ESR (with Xvfb: Firefox has no WebGL without an X display) drive
/// the browser tests; Mesa's lavapipe renders the native snapshots. Installed with apt-get when
/// running as root, otherwise the exact command is printed.
fn ensure_system_packages() -> Result {
    let lavapipe = std::fs::read_dir("/usr/share/vulkan/icd.d").is_ok_and(|d| {
        d.flatten()
            .any(|e| e.file_name().to_string_lossy().starts_with("lvp"))
    });
    let browsers = ["/usr/bin/chromium", "/usr/bin/firefox-esr", "/usr/bin/Xvfb"]
        .iter()
        .all(|p| Path::new(p).exists());
    if lavapipe && browsers {
        return Ok(());
    }
    let packages = ["chromium", "firefox-esr", "xvfb", "mesa-vulkan-drivers"];
    let root_user = Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| o.stdout.starts_with(b"0\n"));
    if !root_user {
        return Err(format!(
            "missing system packages: run `sudo apt-get install -y {}` and retry",
            packages.join(" ")
        ));
    }
    run("apt-get", &["update"])?;
    let mut args = vec!["install", "-y", "--no-install-recommends"];
    args.extend(packages);
    run("apt-get", &args)
}

/// `cargo tree -p rotlab_core` must not contain graphics or web crates.
fn check_core_layering() -> Result {
    let output = Command::new(cargo_program())
        .args([
            "tree",
            "-p",
            "rotlab_core",
            "-e",
            "normal",
            "--prefix",
            "none",
        ])
        .current_dir(root())
        .output()
        .map_err(|e| format!("cannot run cargo tree: {e}"))?;
    let tree = String::from_utf8_lossy(&output.stdout);
    let bad: Vec<&str> = tree
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .filter(|name| FORBIDDEN_IN_CORE.iter().any(|f| name.starts_with(f)))
        .collect();
    if bad.is_empty() {
        eprintln!("xtask: rotlab_core layering ok (no graphics or web dependencies)");
        Ok(())
    } else {
        Err(format!("rotlab_core must not depend on {}", bad.join(", ")))
    }
}

/// How long one browser pass may take before it is stopped as hung (a pass takes 5–8 min on two
/// busy cores).
const BROWSER_PASS_LIMIT: std::time::Duration = std::time::Duration::from_mins(25);

/// The browser suite's passes: every test file on each browser and graphics backend.
const BROWSER_PASSES: [(&str, &str); 3] = [
    ("chromium", "webgl2"),
    ("chromium", "webgpu"),
    ("firefox", "webgl2"),
];

/// Serves `dist/` on a free loopback port and runs the Node test suite in `tests/` against it,
/// once per [`BROWSER_PASSES`] entry. The passes run side by side (at most `ROTLAB_E2E_JOBS` at
/// once, default all three), each against its own server. Each pass writes its output to
/// `target/e2e/<browser>-<backend>.log` (printed whole if the pass fails) and its screenshots to
/// `target/screenshots/<browser>-<backend>/`; its duration and counts are printed as it ends.
fn browser_tests(dist: &Path) -> Result {
    let tests = root().join("tests");
    let modules = ["playwright-core", "puppeteer-core", "pngjs"];
    if !modules
        .iter()
        .all(|m| tests.join("node_modules").join(m).exists())
    {
        // The suite drives Debian's browsers: no browser download.
        run_with_env(
            "npm",
            &["ci", "--prefix", "tests", "--no-audit", "--no-fund"],
            &[("PUPPETEER_SKIP_DOWNLOAD", "1")],
        )?;
    }
    let jobs = match std::env::var("ROTLAB_E2E_JOBS") {
        Ok(n) => n
            .parse::<usize>()
            .ok()
            .filter(|&n| n >= 1)
            .ok_or_else(|| format!("ROTLAB_E2E_JOBS: expected a number ≥ 1, got '{n}'"))?,
        Err(_) => BROWSER_PASSES.len(),
    };
    let logs = root().join("target/e2e");
    std::fs::create_dir_all(&logs).map_err(|e| format!("cannot create {}: {e}", logs.display()))?;
    eprintln!(
        "xtask: browser tests, {jobs} pass(es) at once, logs in {}",
        logs.display()
    );
    let started = std::time::Instant::now();
    let mut waiting: Vec<(&str, &str)> = BROWSER_PASSES.to_vec();
    waiting.reverse();
    let mut running = Vec::new();
    let mut failed = Vec::new();
    while !waiting.is_empty() || !running.is_empty() {
        while running.len() < jobs {
            let Some((browser, backend)) = waiting.pop() else {
                break;
            };
            running.push(spawn_pass(browser, backend, dist, &logs)?);
        }
        std::thread::sleep(std::time::Duration::from_millis(200));
        let mut still = Vec::new();
        for (pass, log_path, since, mut child) in running {
            match child
                .try_wait()
                .map_err(|e| format!("waiting for node: {e}"))?
            {
                None if since.elapsed() > BROWSER_PASS_LIMIT => {
                    let group = format!("-{}", child.id());
                    let _ = Command::new("kill").args(["-KILL", "--", &group]).status();
                    let _ = child.wait();
                    let log = std::fs::read_to_string(&log_path).unwrap_or_default();
                    eprintln!(
                        "xtask: browser tests on {pass} stopped after {} min FAILED\n----- {} -----\n{log}",
                        BROWSER_PASS_LIMIT.as_secs() / 60,
                        log_path.display()
                    );
                    failed.push(pass);
                }
                None => still.push((pass, log_path, since, child)),
                Some(status) => {
                    let log = std::fs::read_to_string(&log_path).unwrap_or_default();
                    eprintln!(
                        "xtask: browser tests on {pass}: {:.0} s, {}{}",
                        since.elapsed().as_secs_f64(),
                        suite_counts(&log),
                        if status.success() { "" } else { " FAILED" }
                    );
                    if !status.success() {
                        eprintln!("----- {} -----\n{log}", log_path.display());
                        failed.push(pass);
                    }
                }
            }
        }
        running = still;
    }
    eprintln!(
        "xtask: browser tests: {:.0} s in all",
        started.elapsed().as_secs_f64()
    );
    if failed.is_empty() {
        Ok(())
    } else {
        Err(format!("browser tests failed on {}", failed.join(", ")))
    }
}

/// Starts one browser pass (`node --test` on every file) against a server of its own, writing
/// its output to `logs/<browser>-<backend>.log`. Returns the pass's name, its log, when it
/// started and the running node.
fn spawn_pass(
    browser: &str,
    backend: &str,
    dist: &Path,
    logs: &Path,
) -> Result<(String, PathBuf, std::time::Instant, std::process::Child)> {
    let pass = format!("{browser}-{backend}");
    let log_path = logs.join(format!("{pass}.log"));
    let log = std::fs::File::create(&log_path)
        .map_err(|e| format!("cannot create {}: {e}", log_path.display()))?;
    let err = log.try_clone().map_err(|e| e.to_string())?;
    // A server per pass: a browser's idle speculative connections then hold only its own
    // pass's workers.
    let server = serve::spawn(dist, 0)?;
    let url = format!("http://127.0.0.1:{}/", server.port);
    let child = Command::new("node")
        .args([
            "--test",
            "--test-concurrency=1",
            "--test-reporter=spec",
            "tests/e2e/",
        ])
        .env("ROTLAB_URL", &url)
        .env("ROTLAB_BROWSER", browser)
        .env("ROTLAB_BACKEND", backend)
        .env("ROTLAB_DIST", dist)
        .env(
            "ROTLAB_SCREENSHOTS",
            root().join("target/screenshots").join(&pass),
        )
        .stdout(log)
        .stderr(err)
        .current_dir(root())
        // Its own process group, so a pass over its time limit is stopped whole
        // (node, each test file's node, their browsers).
        .process_group(0)
        .spawn()
        .map_err(|e| format!("cannot run node: {e}"))?;
    eprintln!("xtask: browser tests on {pass} against {url}");
    Ok((pass, log_path, std::time::Instant::now(), child))
}

/// "59 tests: 55 passed, 3 skipped, 1 failed" from the summary of node's spec reporter
/// (`ℹ tests 59`, `ℹ pass 55`, …).
fn suite_counts(log: &str) -> String {
    let count = |key: &str| {
        log.lines()
            .rev()
            .find_map(|l| {
                l.strip_prefix("ℹ ")?
                    .strip_prefix(key)?
                    .trim()
                    .parse::<u32>()
                    .ok()
            })
            .map_or_else(|| "?".to_owned(), |n| n.to_string())
    };
    format!(
        "{} tests: {} passed, {} skipped, {} failed",
        count("tests "),
        count("pass "),
        count("skipped "),
        count("fail ")
    )
}

#[cfg(test)]
mod browser_pass_tests {
    use super::suite_counts;

    #[test]
    fn suite_counts_reads_the_spec_reporters_summary() {
        let log = "✔ a test (12ms)\nℹ tests 59\nℹ suites 0\nℹ pass 55\nℹ fail 1\nℹ cancelled 0\n\
                   ℹ skipped 3\nℹ todo 0\nℹ duration_ms 388091.4\n";
        assert_eq!(
            suite_counts(log),
            "59 tests: 55 passed, 3 skipped, 1 failed"
        );
        assert_eq!(
            suite_counts("node: bad option"),
            "? tests: ? passed, ? skipped, ? failed"
        );
    }
}
