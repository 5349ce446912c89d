//! The checked-in `include/rigid.h` must equal what the pinned cbindgen
//! generates from the sources now (tools/header, a crate of its own: see
//! its Cargo.toml for why).

use std::path::Path;
use std::process::Command;

#[test]
fn header_is_fresh() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    // Its own target directory: this test runs while cargo may hold rigid's.
    let target = root.join("target/header");
    let out = target.join("rigid.h");
    let status = Command::new(env!("CARGO"))
        .args(["run", "--quiet", "--locked", "--manifest-path"])
        .arg(root.join("tools/header/Cargo.toml"))
        .arg("--target-dir")
        .arg(&target)
        .arg("--")
        .arg(root)
        .arg(&out)
        .status()
        .expect("cargo runs");
    assert!(status.success(), "tools/header failed: {status}");
    let generated = std::fs::read(&out).expect("the generated header");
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
