//! Library version, equal to the header's `RIGID_VERSION_*` macros.

use std::ffi::c_char;

/// Major version of the header this library was built with.
pub const RIGID_VERSION_MAJOR: u32 = 0;
/// Minor version; the soname is `librigid.so.<major>.<minor>` while major is 0.
pub const RIGID_VERSION_MINOR: u32 = 1;
/// Patch version.
pub const RIGID_VERSION_PATCH: u32 = 0;

/// The library version as a static string "MAJOR.MINOR.PATCH", equal to the
/// header's `RIGID_VERSION_MAJOR`, `_MINOR` and `_PATCH`. Never NULL; do not free.
#[unsafe(no_mangle)]
pub extern "C" fn rigid_version() -> *const c_char {
    concat!(env!("CARGO_PKG_VERSION"), "\0").as_ptr().cast()
}

#[cfg(test)]
mod tests {
    #[test]
    fn macros_match_the_package_version() {
        let v = format!("{}.{}.{}", super::RIGID_VERSION_MAJOR, super::RIGID_VERSION_MINOR, super::RIGID_VERSION_PATCH);
        assert_eq!(v, env!("CARGO_PKG_VERSION"));
        // SAFETY: `rigid_version` returns a static NUL-terminated string.
        let s = unsafe { std::ffi::CStr::from_ptr(super::rigid_version()) };
        assert_eq!(s.to_str().unwrap(), v);
    }
}
