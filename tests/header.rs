//! The checked-in `include/rigid.h` must equal what the pinned cbindgen
//! generates from the sources now.

use std::path::Path;

#[test]
fn header_is_fresh() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut config = cbindgen::Config::from_file(root.join("cbindgen.toml")).expect("cbindgen.toml");
    // The version macros, from Cargo.toml (the version's one source).
    let version = format!(
        "\n\n/** Major version of the header (Cargo.toml's). */\n#define RIGID_VERSION_MAJOR {}\n\n\
         /** Minor version; the soname is `librigid.so.<major>.<minor>` while major is 0. */\n\
         #define RIGID_VERSION_MINOR {}\n\n/** Patch version. */\n#define RIGID_VERSION_PATCH {}",
        env!("CARGO_PKG_VERSION_MAJOR"),
        env!("CARGO_PKG_VERSION_MINOR"),
        env!("CARGO_PKG_VERSION_PATCH")
    );
    config.after_includes = Some(config.after_includes.unwrap_or_default() + &version);
    let mut generated = Vec::new();
    cbindgen::Builder::new()
        .with_src(root.join("src/ffi/mod.rs"))
        .with_config(config)
        .generate()
        .expect("cbindgen failed")
        .write(&mut generated);
    let path = root.join("include/rigid.h");
    if std::env::var_os("RIGID_BLESS_HEADER").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &generated).unwrap();
    }
    let current = std::fs::read(&path).unwrap_or_default();
    assert!(
        current == generated,
        "include/rigid.h is stale; regenerate it with: RIGID_BLESS_HEADER=1 cargo test --test header"
    );
}
