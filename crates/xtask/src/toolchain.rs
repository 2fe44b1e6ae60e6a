//! The pinned toolchain must have the wasm32 target before anything is built for the web.
//!
//! rustup installs the `targets` of `rust-toolchain.toml` only when it installs the toolchain
//! itself; on a machine that already had the pinned version, a wasm build fails with
//! "can't find crate for `core`". So every command that builds for the web checks first and, when
//! the target is missing, adds it (printing the command it runs).

use std::path::Path;
use std::process::Command;

use crate::{Result, WASM_TARGET, root, run};

/// What to do before a wasm32 build.
#[derive(Debug, PartialEq, Eq)]
pub(crate) enum Step {
    /// The target is installed.
    Ready,
    /// Run `rustup` with these arguments.
    Rustup(Vec<String>),
}

/// The `channel` of the `[toolchain]` table of a `rust-toolchain.toml` (`None` without one).
#[must_use]
pub(crate) fn pinned_channel(toml: &str) -> Option<String> {
    let mut in_toolchain = false;
    for line in toml.lines() {
        let line = line.split('#').next().unwrap_or_default().trim();
        if line.starts_with('[') {
            in_toolchain = line == "[toolchain]";
            continue;
        }
        let Some((key, value)) = line.split_once('=') else {
            continue;
        };
        if in_toolchain && key.trim() == "channel" {
            let value = value.trim().trim_matches(|c| c == '"' || c == '\'').trim();
            return (!value.is_empty()).then(|| value.to_owned());
        }
    }
    None
}

/// The step for `target` given the output of `rustup target list --installed --toolchain
/// CHANNEL` (`None` when that command failed: the toolchain itself is not installed).
#[must_use]
pub(crate) fn step(installed: Option<&str>, channel: Option<&str>, target: &str) -> Step {
    let args = |a: &[&str]| Step::Rustup(a.iter().map(|s| (*s).to_owned()).collect());
    match (installed, channel) {
        (Some(list), _) if list.lines().any(|l| l.trim() == target) => Step::Ready,
        (Some(_), Some(channel)) => args(&["target", "add", target, "--toolchain", channel]),
        (Some(_), None) => args(&["target", "add", target]),
        // Without an argument, rustup installs the toolchain of rust-toolchain.toml with its
        // components and targets.
        (None, _) => args(&["toolchain", "install"]),
    }
}

/// Makes sure the pinned toolchain has the wasm32 target, installing it when missing.
pub(crate) fn ensure_wasm_target() -> Result {
    let toml_path = root().join("rust-toolchain.toml");
    let channel = std::fs::read_to_string(&toml_path)
        .ok()
        .and_then(|t| pinned_channel(&t));
    let mut list = vec!["target", "list", "--installed"];
    if let Some(channel) = &channel {
        list.extend(["--toolchain", channel.as_str()]);
    }
    let Ok(output) = Command::new("rustup")
        .args(&list)
        .current_dir(root())
        .output()
    else {
        return without_rustup();
    };
    let installed = String::from_utf8_lossy(&output.stdout);
    let installed = output.status.success().then_some(installed.as_ref());
    match step(installed, channel.as_deref(), WASM_TARGET) {
        Step::Ready => Ok(()),
        Step::Rustup(args) => {
            eprintln!(
                "xtask: the pinned toolchain ({}) has no {WASM_TARGET} target; installing it",
                channel.as_deref().unwrap_or("from rust-toolchain.toml")
            );
            let args: Vec<&str> = args.iter().map(String::as_str).collect();
            run("rustup", &args)
        }
    }
}

/// Without rustup, the active `rustc` must already have the target in its sysroot.
fn without_rustup() -> Result {
    let sysroot = Command::new("rustc")
        .args(["--print", "sysroot"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_owned());
    let has_target = sysroot.as_ref().is_some_and(|s| {
        Path::new(s)
            .join("lib/rustlib")
            .join(WASM_TARGET)
            .join("lib")
            .is_dir()
    });
    if has_target {
        Ok(())
    } else {
        Err(format!(
            "rustup was not found, and the Rust toolchain has no {WASM_TARGET} target. Install rustup \
             (https://rustup.rs): it reads rust-toolchain.toml, and `cargo xtask` then adds the \
             target itself. Or install the {WASM_TARGET} standard library for your Rust by other \
             means."
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TOML: &str = "[toolchain]\nchannel = \"1.95.0\"\ncomponents = [\"rustfmt\", \"clippy\"]\n\
                        targets = [\"wasm32-unknown-unknown\"]\nprofile = \"minimal\"\n";

    fn rustup(args: &[&str]) -> Step {
        Step::Rustup(args.iter().map(|s| (*s).to_owned()).collect())
    }

    #[test]
    fn the_channel_is_read_from_the_toolchain_table() {
        assert_eq!(pinned_channel(TOML).as_deref(), Some("1.95.0"));
        assert_eq!(
            pinned_channel("# pinned\n[toolchain]\n  channel='nightly-2026-01-01' # why\n")
                .as_deref(),
            Some("nightly-2026-01-01")
        );
    }

    #[test]
    fn no_channel_outside_the_toolchain_table() {
        assert_eq!(pinned_channel("[other]\nchannel = \"1.0.0\"\n"), None);
        assert_eq!(pinned_channel("[toolchain]\nprofile = \"minimal\"\n"), None);
        assert_eq!(pinned_channel("[toolchain]\nchannel = \"\"\n"), None);
    }

    #[test]
    fn an_installed_target_needs_nothing() {
        let list = "wasm32-unknown-unknown\nx86_64-unknown-linux-gnu\n";
        assert_eq!(step(Some(list), Some("1.95.0"), WASM_TARGET), Step::Ready);
    }

    #[test]
    fn a_missing_target_is_added_to_the_pinned_toolchain() {
        // Similar names are not the target.
        let list = "x86_64-unknown-linux-gnu\nwasm32-unknown-emscripten\nwasm32-unknown-unknownx\n";
        assert_eq!(
            step(Some(list), Some("1.95.0"), WASM_TARGET),
            rustup(&[
                "target",
                "add",
                "wasm32-unknown-unknown",
                "--toolchain",
                "1.95.0"
            ])
        );
        assert_eq!(
            step(Some(""), None, WASM_TARGET),
            rustup(&["target", "add", "wasm32-unknown-unknown"])
        );
    }

    #[test]
    fn a_missing_toolchain_is_installed_from_the_file() {
        assert_eq!(
            step(None, Some("1.95.0"), WASM_TARGET),
            rustup(&["toolchain", "install"])
        );
    }

    #[test]
    fn the_checkout_pins_a_toolchain() {
        let toml = std::fs::read_to_string(root().join("rust-toolchain.toml"))
            .expect("rust-toolchain.toml is readable");
        assert!(pinned_channel(&toml).is_some());
    }
}
