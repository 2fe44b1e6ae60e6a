//! `cargo xtask <command>`: build the web bundle, serve it, run every check.
//!
//! - `build` (alias `dist`): wasm32 release build, wasm-bindgen (as a library, no CLI download),
//!   and a static `dist/` that works from any static host and from a sub-path.
//! - `serve [--port N]`: `build`, then serve `dist/` on <http://127.0.0.1:8080> (or N).
//! - `test`: fmt, clippy (native and wasm32), the layering check, `cargo test`, the wasm build and
//!   the browser end-to-end tests in `tests/`. This is the one command CI runs.

mod serve;

use std::path::{Path, PathBuf};
use std::process::Command;

type Result<T = ()> = std::result::Result<T, String>;

const WASM_TARGET: &str = "wasm32-unknown-unknown";
/// Crates the rotation core must never depend on (it is pure mathematics).
const FORBIDDEN_IN_CORE: [&str; 5] = ["wgpu", "egui", "eframe", "winit", "wasm-bindgen"];

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("build" | "dist") => build_dist().map(|_| ()),
        Some("serve") => port_arg(&args).and_then(|port| {
            let dist = build_dist()?;
            serve::serve_forever(&dist, port)
        }),
        Some("test") => test(),
        _ => Err("usage: cargo xtask <build|dist|serve [--port N]|test>".to_owned()),
    };
    if let Err(e) = result {
        eprintln!("xtask: {e}");
        std::process::exit(1);
    }
}

fn port_arg(args: &[String]) -> Result<u16> {
    match args.iter().position(|a| a == "--port") {
        None => Ok(8080),
        Some(i) => args
            .get(i + 1)
            .and_then(|p| p.parse().ok())
            .ok_or_else(|| "--port needs a number".to_owned()),
    }
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Runs a command in the workspace root; fails with the command line if it fails.
fn run(program: &str, args: &[&str]) -> Result {
    eprintln!("xtask: $ {program} {}", args.join(" "));
    let status = Command::new(program)
        .args(args)
        .current_dir(root())
        .status()
        .map_err(|e| format!("cannot run {program}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("`{program} {}` failed ({status})", args.join(" ")))
    }
}

fn cargo(args: &[&str]) -> Result {
    run(
        &std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned()),
        args,
    )
}

/// Builds the app for the web and assembles `dist/`. Returns the path of `dist/`.
fn build_dist() -> Result<PathBuf> {
    // `rustc --crate-type cdylib` so native builds of the lib stay a plain rlib (no slow .so link).
    cargo(&[
        "rustc",
        "--release",
        "--target",
        WASM_TARGET,
        "-p",
        "rotlab_app",
        "--lib",
        "--crate-type",
        "cdylib",
    ])?;
    let root = root();
    let target_dir =
        std::env::var("CARGO_TARGET_DIR").map_or_else(|_| root.join("target"), PathBuf::from);
    let wasm = target_dir
        .join(WASM_TARGET)
        .join("release")
        .join("rotlab_app.wasm");
    let dist = root.join("dist");
    if dist.exists() {
        std::fs::remove_dir_all(&dist).map_err(|e| format!("cannot clear dist/: {e}"))?;
    }
    let pkg = dist.join("pkg");
    eprintln!(
        "xtask: wasm-bindgen {} -> {}",
        wasm.display(),
        pkg.display()
    );
    wasm_bindgen_cli_support::Bindgen::new()
        .input_path(&wasm)
        .web(true)
        .map_err(|e| format!("wasm-bindgen: {e}"))?
        .omit_default_module_path(false)
        .typescript(false)
        .out_name("rotlab")
        .generate(&pkg)
        .map_err(|e| format!("wasm-bindgen: {e:#}"))?;
    copy_file(&root.join("index.html"), &dist.join("index.html"))?;
    copy_dir(&root.join("web"), &dist)?;
    copy_dir(&root.join("assets"), &dist.join("assets"))?;
    let size = std::fs::metadata(pkg.join("rotlab_bg.wasm")).map_or(0, |m| m.len());
    eprintln!(
        "xtask: dist/ ready ({:.2} MiB of wasm)",
        size as f64 / 1_048_576.0
    );
    Ok(dist)
}

fn copy_file(from: &Path, to: &Path) -> Result {
    std::fs::copy(from, to)
        .map(|_| ())
        .map_err(|e| format!("cannot copy {} to {}: {e}", from.display(), to.display()))
}

fn copy_dir(from: &Path, to: &Path) -> Result {
    std::fs::create_dir_all(to).map_err(|e| format!("cannot create {}: {e}", to.display()))?;
    let entries =
        std::fs::read_dir(from).map_err(|e| format!("cannot read {}: {e}", from.display()))?;
    for entry in entries.flatten() {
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
    cargo(&[
        "clippy",
        "--workspace",
        "--all-targets",
        "--",
        "-D",
        "warnings",
    ])?;
    cargo(&[
        "clippy",
        "-p",
        "rotlab_app",
        "-p",
        "rotlab_core",
        "--target",
        WASM_TARGET,
        "--",
        "-D",
        "warnings",
    ])?;
    cargo(&["test", "--workspace"])?;
    let dist = build_dist()?;
    browser_tests(&dist)
}

/// Debian's Chromium drives the browser tests; Mesa's lavapipe renders the native snapshots.
/// Installed with apt-get when running as root, otherwise the exact command is printed.
fn ensure_system_packages() -> Result {
    let lavapipe = std::fs::read_dir("/usr/share/vulkan/icd.d").is_ok_and(|d| {
        d.flatten()
            .any(|e| e.file_name().to_string_lossy().starts_with("lvp"))
    });
    let chromium = Path::new("/usr/bin/chromium").exists();
    if lavapipe && chromium {
        return Ok(());
    }
    let packages = ["chromium", "mesa-vulkan-drivers"];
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
    let output = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned()))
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

/// Serves `dist/` on a free loopback port and runs the Node test suite in `tests/` against it.
fn browser_tests(dist: &Path) -> Result {
    let tests = root().join("tests");
    if !tests.join("node_modules/playwright-core").exists() {
        run(
            "npm",
            &["ci", "--prefix", "tests", "--no-audit", "--no-fund"],
        )?;
    }
    let server = serve::spawn(dist, 0)?;
    let url = format!("http://127.0.0.1:{}/", server.port);
    eprintln!("xtask: browser tests against {url}");
    let status = Command::new("node")
        .args(["--test", "--test-concurrency=1", "tests/e2e/"])
        .env("ROTLAB_URL", &url)
        .current_dir(root())
        .status()
        .map_err(|e| format!("cannot run node: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("browser tests failed ({status})"))
    }
}
