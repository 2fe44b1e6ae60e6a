//! The two web builds of one app: what each is, and the check that keeps them apart and cheap.
//!
//! The WebGPU build is `rotlab_app` without its `webgl` feature: wgpu's WebGPU backend only. The
//! WebGL2 build is `crates/rotlab_webgl` (`rotlab_app` with `webgl`: wgpu-core, wgpu-hal, naga and
//! glow as well). [`check_dependencies`] reads both dependency trees for wasm32 (`cargo tree`,
//! nothing compiled): the WebGPU build must contain none of the WebGL2 path, and every crate both
//! builds compile must have the same features in both, or the second build compiles it again.

use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

use crate::{Result, WASM_TARGET, cargo_program, list_files, root};

/// One of the two web builds of the app (`web/rotlab.js` imports one of them).
pub(crate) struct WebBuild {
    /// The backend the loader picks this build for (`?backend=`).
    pub(crate) backend: &'static str,
    /// The package built as a cdylib, and the features it is built with.
    pub(crate) package: &'static str,
    pub(crate) features: &'static [&'static str],
    /// Its glue `DIR/NAME.js` and wasm `DIR/NAME_bg.wasm` in `dist/`. Each build has a directory
    /// of its own: wasm-bindgen numbers the `inline_js` snippets (`DIR/snippets/…/inlineN.js`) in
    /// the order the build's wasm lists them, which differs between the two builds.
    pub(crate) dir: &'static str,
    pub(crate) name: &'static str,
}

/// The lean build with wgpu's WebGPU backend only, and the WebGL2-capable one (`rotlab_app`'s
/// `webgl` feature, through `crates/rotlab_webgl` so that its wasm is an artifact of its own).
pub(crate) const WEB_BUILDS: [WebBuild; 2] = [
    WebBuild {
        backend: "webgpu",
        package: "rotlab_app",
        features: &["--no-default-features"],
        dir: "pkg",
        name: "rotlab",
    },
    WebBuild {
        backend: "webgl2",
        package: "rotlab_webgl",
        features: &[],
        dir: "pkg/webgl",
        name: "rotlab_webgl",
    },
];

impl WebBuild {
    /// The files of this build in `dist/` (paths relative to it): its snippets, its glue and its
    /// wasm (last).
    pub(crate) fn files(&self, dist: &Path) -> Result<Vec<String>> {
        let mut files = Vec::new();
        let snippets = dist.join(self.dir).join("snippets");
        if snippets.exists() {
            list_files(dist, &snippets, &mut files)?;
            files.sort();
        }
        files.push(format!("{}/{}.js", self.dir, self.name));
        files.push(format!("{}/{}_bg.wasm", self.dir, self.name));
        Ok(files)
    }
}

/// Crates that only the WebGL2 path brings in (the WebGPU build must have none of them).
const WEBGL_ONLY: [&str; 4] = ["wgpu-core", "wgpu-hal", "naga", "glow"];

/// The crates whose features differ between the builds by design: the renderer and the app.
const RENDERER: [&str; 4] = ["eframe", "egui-wgpu", "wgpu", "rotlab_app"];

/// Fails if the WebGPU build's dependencies include a [`WEBGL_ONLY`] crate, or if a crate both
/// builds compile (other than the [`RENDERER`]) has different features in the two.
pub(crate) fn check_dependencies() -> Result {
    let [lean, full] = [&WEB_BUILDS[0], &WEB_BUILDS[1]].map(features);
    compare(&lean?, &full?)?;
    eprintln!(
        "xtask: web builds ok (no {} in the WebGPU build; shared crates built once)",
        WEBGL_ONLY.join(", ")
    );
    Ok(())
}

/// [`check_dependencies`] on the two builds' dependencies ("name version" → features).
fn compare(lean: &BTreeMap<String, String>, full: &BTreeMap<String, String>) -> Result {
    let name = |package: &str| package.split(' ').next().unwrap_or_default().to_owned();
    let heavy: Vec<&String> = lean
        .keys()
        .filter(|p| WEBGL_ONLY.contains(&name(p).as_str()))
        .collect();
    if !heavy.is_empty() {
        return Err(format!(
            "the WebGPU build must not depend on wgpu's WebGL2 path, but has {heavy:?}"
        ));
    }
    let differ: Vec<String> = lean
        .iter()
        .filter(|(p, _)| !RENDERER.contains(&name(p).as_str()))
        .filter_map(|(p, f)| {
            let g = full.get(p)?;
            (f != g).then(|| format!("{p}: [{f}] in the WebGPU build, [{g}] in the WebGL2 one"))
        })
        .collect();
    if differ.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "crates both web builds compile have different features, so the second build \
             compiles them again; switch the WebGL2 build's on in rotlab_app's wasm32 \
             dependencies too (crates/rotlab_app/Cargo.toml):\n  {}",
            differ.join("\n  ")
        ))
    }
}

/// `build`'s wasm32 dependencies: "name version" → its features, comma-separated.
fn features(build: &WebBuild) -> Result<BTreeMap<String, String>> {
    let mut args = vec![
        "tree",
        "--target",
        WASM_TARGET,
        "-p",
        build.package,
        "-e",
        "normal",
        "--prefix",
        "none",
        "-f",
        "{p} [{f}]",
    ];
    args.extend(build.features);
    let output = Command::new(cargo_program())
        .args(&args)
        .current_dir(root())
        .output()
        .map_err(|e| format!("cannot run cargo tree: {e}"))?;
    if !output.status.success() {
        return Err(format!(
            "cargo tree for the {} build failed: {}",
            build.backend,
            String::from_utf8_lossy(&output.stderr)
        ));
    }
    Ok(parse_tree(&String::from_utf8_lossy(&output.stdout)))
}

/// Lines `name vX.Y.Z [(path)] [f1,f2]`, repeated ones ending in ` (*)`.
fn parse_tree(text: &str) -> BTreeMap<String, String> {
    text.lines()
        .filter_map(|line| {
            let line = line.trim_end().trim_end_matches(" (*)");
            let (package, features) = line.rsplit_once(" [")?;
            let package = package.split(" (").next().unwrap_or(package);
            Some((
                package.to_owned(),
                features.trim_end_matches(']').to_owned(),
            ))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::{compare, parse_tree};

    #[test]
    fn reads_packages_and_features_from_cargo_tree() {
        let tree = parse_tree(
            "rotlab_app v0.1.0 (/src/crates/rotlab_app) []\n\
             web-sys v0.3.107 [Window,default]\n\
             web-sys v0.3.107 [Window,default] (*)\n\
             wgpu v30.0.2 [std,webgpu]\n",
        );
        assert_eq!(tree.len(), 3);
        assert_eq!(tree["rotlab_app v0.1.0"], "");
        assert_eq!(tree["web-sys v0.3.107"], "Window,default");
        assert_eq!(tree["wgpu v30.0.2"], "std,webgpu");
    }

    #[test]
    fn the_webgl2_path_in_the_webgpu_build_fails() {
        let lean = parse_tree("wgpu v30.0.2 [webgpu]\nwgpu-hal v30.0.2 [gles]\n");
        let full = parse_tree("wgpu v30.0.2 [webgl,webgpu]\nwgpu-hal v30.0.2 [gles]\n");
        let error = compare(&lean, &full).expect_err("wgpu-hal in the WebGPU build");
        assert!(error.contains("wgpu-hal v30.0.2"), "{error}");
    }

    #[test]
    fn shared_crates_must_have_equal_features_but_the_renderer_may_differ() {
        let lean = parse_tree("wgpu v30.0.2 [webgpu]\negui v0.37.0 [default]\n");
        let same =
            parse_tree("wgpu v30.0.2 [webgl,webgpu]\negui v0.37.0 [default]\nnaga v30.0.2 []\n");
        assert_eq!(compare(&lean, &same), Ok(()));
        let other = parse_tree("wgpu v30.0.2 [webgpu]\negui v0.37.0 [default,log]\n");
        let error = compare(&lean, &other).expect_err("egui's features differ");
        assert!(
            error.contains("egui v0.37.0: [default] in the WebGPU build, [default,log]"),
            "{error}"
        );
    }
}
