//! `rigid-header ROOT OUT`: writes to OUT the header that the pinned cbindgen
//! generates from `ROOT/src/ffi/mod.rs` with `ROOT/cbindgen.toml`, plus the
//! version macros from `ROOT/Cargo.toml` (the version's one source).
//! tests/header.rs runs it and compares OUT with `include/rigid.h`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// `version = "MAJOR.MINOR.PATCH"` of the `[package]` table's first lines.
fn version(manifest: &str) -> Option<[String; 3]> {
    let line = manifest.lines().find(|l| l.starts_with("version = \""))?;
    let v = line.strip_prefix("version = \"")?.strip_suffix('"')?;
    let mut parts = v.split('.').map(str::to_owned);
    let out = [parts.next()?, parts.next()?, parts.next()?];
    parts.next().is_none().then_some(out)
}

/// The header for the crate at `root`, written to `out`.
fn run(root: &Path, out: &Path) -> Result<(), String> {
    let manifest_path = root.join("Cargo.toml");
    let manifest = std::fs::read_to_string(&manifest_path).map_err(|e| format!("{}: {e}", manifest_path.display()))?;
    let [major, minor, patch] = version(&manifest).ok_or("no `version = \"X.Y.Z\"` line in Cargo.toml")?;
    let mut config =
        cbindgen::Config::from_file(root.join("cbindgen.toml")).map_err(|e| format!("cbindgen.toml: {e}"))?;
    let macros = format!(
        "\n\n/** Major version of the header (Cargo.toml's). */\n#define RIGID_VERSION_MAJOR {major}\n\n\
         /** Minor version; the soname is `librigid.so.<major>.<minor>` while major is 0. */\n\
         #define RIGID_VERSION_MINOR {minor}\n\n/** Patch version. */\n#define RIGID_VERSION_PATCH {patch}"
    );
    config.after_includes = Some(config.after_includes.unwrap_or_default() + &macros);
    let bindings = cbindgen::Builder::new()
        .with_src(root.join("src/ffi/mod.rs"))
        .with_config(config)
        .generate()
        .map_err(|e| format!("cbindgen failed: {e}"))?;
    let mut generated = Vec::new();
    bindings.write(&mut generated);
    std::fs::write(out, &generated).map_err(|e| format!("{}: {e}", out.display()))
}

fn main() -> ExitCode {
    let args: Vec<PathBuf> = std::env::args_os().skip(1).map(PathBuf::from).collect();
    let [root, out] = args.as_slice() else {
        eprintln!("usage: rigid-header ROOT OUT");
        return ExitCode::from(2);
    };
    match run(root, out) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("rigid-header: {e}");
            ExitCode::FAILURE
        }
    }
}
