//! `rigid-header ROOT OUT`: writes to OUT the header that the pinned cbindgen
//! generates from `ROOT/src/ffi/mod.rs` with `ROOT/cbindgen.toml`, plus the
//! version macros from `ROOT/Cargo.toml` (the version's one source).
//! tests/header.rs runs it and compares OUT with `include/rigid.h`.

use std::path::PathBuf;
use std::process::ExitCode;

/// `version = "MAJOR.MINOR.PATCH"` of the `[package]` table's first lines.
fn version(manifest: &str) -> Option<[String; 3]> {
    let line = manifest.lines().find(|l| l.starts_with("version = \""))?;
    let v = line.strip_prefix("version = \"")?.strip_suffix('"')?;
    let mut parts = v.split('.').map(str::to_owned);
    let out = [parts.next()?, parts.next()?, parts.next()?];
    parts.next().is_none().then_some(out)
}

fn main() -> ExitCode {
    let args: Vec<PathBuf> = std::env::args_os().skip(1).map(PathBuf::from).collect();
    let [root, out] = args.as_slice() else {
        eprintln!("usage: rigid-header ROOT OUT");
        return ExitCode::from(2);
    };
    let manifest = match std::fs::read_to_string(root.join("Cargo.toml")) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("rigid-header: {}: {e}", root.join("Cargo.toml").display());
            return ExitCode::FAILURE;
        }
    };
    let Some([major, minor, patch]) = version(&manifest) else {
        eprintln!("rigid-header: no `version = \"X.Y.Z\"` line in Cargo.toml");
        return ExitCode::FAILURE;
    };
    let mut config = match cbindgen::Config::from_file(root.join("cbindgen.toml")) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("rigid-header: cbindgen.toml: {e}");
            return ExitCode::FAILURE;
        }
    };
    let macros = format!(
        "\n\n/** Major version of the header (Cargo.toml's). */\n#define RIGID_VERSION_MAJOR {major}\n\n\
         /** Minor version; the soname is `librigid.so.<major>.<minor>` while major is 0. */\n\
         #define RIGID_VERSION_MINOR {minor}\n\n/** Patch version. */\n#define RIGID_VERSION_PATCH {patch}"
    );
    config.after_includes = Some(config.after_includes.unwrap_or_default() + &macros);
    let bindings = match cbindgen::Builder::new().with_src(root.join("src/ffi/mod.rs")).with_config(config).generate() {
        Ok(b) => b,
        Err(e) => {
            eprintln!("rigid-header: cbindgen failed: {e}");
            return ExitCode::FAILURE;
        }
    };
    let mut generated = Vec::new();
    bindings.write(&mut generated);
    if let Err(e) = std::fs::write(out, &generated) {
        eprintln!("rigid-header: {}: {e}", out.display());
        return ExitCode::FAILURE;
    }
    ExitCode::SUCCESS
}
