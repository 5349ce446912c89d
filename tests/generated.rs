//! The generated kernels are what their generators write: each script is run
//! into a temporary file and compared with the checked-in source.

use std::path::Path;
use std::process::Command;

fn fresh(script: &str, checked_in: &str) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let out = std::env::temp_dir().join(format!(
        "rigid-{}-{}",
        std::process::id(),
        Path::new(checked_in).file_name().unwrap().to_str().unwrap()
    ));
    let status = Command::new("python3").arg(root.join(script)).arg(&out).status().expect("python3 runs the generator");
    assert!(status.success(), "{script} failed");
    let generated = std::fs::read_to_string(&out).unwrap();
    let _ = std::fs::remove_file(&out);
    let current = std::fs::read_to_string(root.join(checked_in)).unwrap();
    assert!(generated == current, "{checked_in} is stale: run `python3 {script}`");
}

#[test]
fn ldlt_kernels_are_fresh() {
    fresh("scripts/gen_ldlt.py", "src/extras/gaussian/ldlt_unrolled.rs");
}

#[test]
fn composition_covariance_kernels_are_fresh() {
    fresh("scripts/gen_compose_cov.py", "src/extras/gaussian/compose_unrolled.rs");
}
