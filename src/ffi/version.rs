//! Library version. Its one source is Cargo.toml: the header's
//! `RIGID_VERSION_*` macros are written from it by tests/header.rs, CMake
//! reads it for the soname, the package version and rigid.pc.

use std::ffi::c_char;

/// The library version as a static string "MAJOR.MINOR.PATCH", equal to the
/// header's `RIGID_VERSION_MAJOR`, `_MINOR` and `_PATCH`. Never NULL; do not free.
///
/// \ingroup status
#[unsafe(no_mangle)]
pub extern "C" fn rigid_version() -> *const c_char {
    concat!(env!("CARGO_PKG_VERSION"), "\0").as_ptr().cast()
}

#[cfg(test)]
mod tests {
    #[test]
    fn version_is_the_package_version() {
        // SAFETY: `rigid_version` returns a static NUL-terminated string.
        let s = unsafe { std::ffi::CStr::from_ptr(super::rigid_version()) };
        assert_eq!(s.to_str().unwrap(), env!("CARGO_PKG_VERSION"));
    }
}
