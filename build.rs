//! Gives the shared library the soname `librigid.so.<major>.<minor>` (docs/abi.md, "Linking").
fn main() {
    let major = std::env::var("CARGO_PKG_VERSION_MAJOR").unwrap();
    let minor = std::env::var("CARGO_PKG_VERSION_MINOR").unwrap();
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,librigid.so.{major}.{minor}");
    }
    println!("cargo:rerun-if-changed=build.rs");
}
