//! Compiles the strict-C99 API tests in `c_tests/` with the `cc` crate's
//! compiler, links them against the static library and runs them; also checks
//! that the header compiles warning-free as C99, C11 and C++17.

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// `target/debug` (this test binary lives in `target/debug/deps`).
fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    exe.parent().unwrap().parent().unwrap().to_path_buf()
}

/// `librigid.a`, built by `cargo build --lib` once per run: `cargo test` itself
/// does not reliably leave the staticlib in `target/debug`.
fn static_lib() -> PathBuf {
    static BUILT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    BUILT
        .get_or_init(|| {
            let target_dir = profile_dir().parent().unwrap().to_path_buf();
            let mut cmd = Command::new(env!("CARGO"));
            cmd.current_dir(root()).args(["build", "--lib", "--locked", "--target-dir"]).arg(&target_dir);
            run(cmd);
            target_dir.join("debug/librigid.a")
        })
        .clone()
}

/// The host triple, from `rustc -vV` (the `cc` crate needs it outside a build script).
fn host_triple() -> String {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let out = Command::new(rustc).arg("-vV").output().expect("rustc -vV");
    let text = String::from_utf8(out.stdout).unwrap();
    text.lines().find_map(|l| l.strip_prefix("host: ")).expect("no host line").trim().to_string()
}

fn compiler(cpp: bool) -> cc::Tool {
    let target = host_triple();
    let target = target.as_str();
    cc::Build::new()
        .cpp(cpp)
        .target(target)
        .host(target)
        .opt_level(1)
        .cargo_metadata(false)
        .cargo_warnings(false)
        .try_get_compiler()
        .expect("no C compiler")
}

fn run(mut cmd: Command) -> String {
    let out = cmd.output().expect("could not start");
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "{cmd:?} failed:\n{text}");
    text
}

fn build_and_run(std: &str) {
    let dir = profile_dir().join("c_tests");
    std::fs::create_dir_all(&dir).unwrap();
    let exe = dir.join(format!("api_test_{std}"));
    let mut cmd = compiler(false).to_command();
    cmd.args([&format!("-std={std}"), "-Wall", "-Wextra", "-pedantic", "-Werror"])
        .arg("-I")
        .arg(root().join("include"))
        .arg(root().join("c_tests/api_test.c"))
        .arg(static_lib())
        .args(["-lpthread", "-ldl", "-lm", "-o"])
        .arg(&exe);
    run(cmd);
    let text = run(Command::new(&exe));
    println!("{text}");
    assert!(text.contains(" 0 failed"), "{text}");
}

#[test]
fn c99_api_tests() {
    build_and_run("c99");
}

#[test]
fn c11_api_tests_with_static_asserts() {
    build_and_run("c11");
}

#[test]
fn header_compiles_as_cpp17() {
    let dir = profile_dir().join("c_tests");
    std::fs::create_dir_all(&dir).unwrap();
    let src = dir.join("header_cpp17.cpp");
    std::fs::write(&src, "#include \"rigid.h\"\nint main() { rigid_pose3d p; return rigid_pose3d_from_xyz_yaw_pitch_roll(0,0,0,0,0,0,&p) == RIGID_STATUS_OK ? 0 : 1; }\n").unwrap();
    let mut cmd = compiler(true).to_command();
    cmd.args(["-std=c++17", "-Wall", "-Wextra", "-pedantic", "-Werror", "-fsyntax-only", "-I"])
        .arg(root().join("include"))
        .arg(&src);
    run(cmd);
}
