//! `rigid_status`, the result of every export that takes a pointer.

use std::ffi::c_char;

/// Result of a rigid call. `RIGID_STATUS_OK` is 0; the other codes are fixed
/// and never reused. On any status but OK the outputs are left untouched.
///
/// \ingroup status
#[repr(i32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum rigid_status {
    /// Success; every requested output was written.
    RIGID_STATUS_OK = 0,
    /// A required pointer argument was NULL.
    RIGID_STATUS_NULL_ARGUMENT = 1,
    /// An input contained NaN or an infinity.
    RIGID_STATUS_NON_FINITE = 2,
    /// A quaternion input was (0, 0, 0, 0), or an operation produced one.
    RIGID_STATUS_ZERO_QUATERNION = 3,
    /// A matrix input is not a proper rotation: `RᵀR − I` or `det R − 1` has an
    /// entry beyond 1e-9 in absolute value.
    RIGID_STATUS_NOT_A_ROTATION = 4,
    /// A covariance input is not symmetric positive semi-definite.
    RIGID_STATUS_NOT_SYMMETRIC_PSD = 5,
    /// An argument is out of its documented range (a flag not 0 or 1, a
    /// homogeneous matrix whose last row is not (0, 0, 0, 1), ...).
    RIGID_STATUS_INVALID_ARGUMENT = 6,
    /// A bug in rigid: a Rust panic was caught at the ABI boundary.
    RIGID_STATUS_PANIC = 7,
    /// A point to project is not in front of the camera (z ≤ 0).
    RIGID_STATUS_BEHIND_CAMERA = 8,
    /// A matrix that must be inverted (a covariance, an information matrix or a
    /// Jacobian) is singular.
    RIGID_STATUS_SINGULAR = 9,
    /// The result is not representable: finite inputs overflowed the double
    /// range in the result or on the way to it (a product beyond 1.8e308, a
    /// division by an underflowed value). Nothing is written: no export
    /// returns OK with a NaN or an infinite output.
    RIGID_STATUS_NOT_REPRESENTABLE = 10,
    /// A text is not in the form the reader documents.
    RIGID_STATUS_PARSE_ERROR = 11,
    /// The caller's buffer is shorter than the text and its NUL; nothing is
    /// written (query the length with size 0).
    RIGID_STATUS_BUFFER_TOO_SMALL = 12,
    /// A least-squares call names a variable the problem does not have.
    RIGID_STATUS_UNKNOWN_VARIABLE = 13,
    /// A least-squares problem leaves a direction free: a group of free
    /// variables with no fixed variable and no prior (the gauge), or a free
    /// variable without factors. Fix a variable or add a prior.
    RIGID_STATUS_UNCONSTRAINED = 14,
    /// The factorization of a least-squares problem's normal equations does
    /// not fit in memory; nothing was changed.
    RIGID_STATUS_OUT_OF_MEMORY = 15,
}

impl rigid_status {
    /// The static message of a status.
    pub fn message(self) -> &'static str {
        match self {
            rigid_status::RIGID_STATUS_OK => "ok\0",
            rigid_status::RIGID_STATUS_NULL_ARGUMENT => "a required pointer argument is NULL\0",
            rigid_status::RIGID_STATUS_NON_FINITE => "an input contains NaN or infinity\0",
            rigid_status::RIGID_STATUS_ZERO_QUATERNION => "zero quaternion\0",
            rigid_status::RIGID_STATUS_NOT_A_ROTATION => {
                "matrix is not a rotation (orthonormality or det beyond 1e-9)\0"
            }
            rigid_status::RIGID_STATUS_NOT_SYMMETRIC_PSD => "covariance is not symmetric positive semi-definite\0",
            rigid_status::RIGID_STATUS_INVALID_ARGUMENT => "argument out of its documented range\0",
            rigid_status::RIGID_STATUS_PANIC => "internal error: panic caught at the C ABI\0",
            rigid_status::RIGID_STATUS_BEHIND_CAMERA => "point is not in front of the camera (z <= 0)\0",
            rigid_status::RIGID_STATUS_SINGULAR => "a matrix that must be inverted is singular\0",
            rigid_status::RIGID_STATUS_NOT_REPRESENTABLE => "the result (or a step to it) is beyond the double range\0",
            rigid_status::RIGID_STATUS_PARSE_ERROR => "text is not in the documented form\0",
            rigid_status::RIGID_STATUS_BUFFER_TOO_SMALL => "buffer too small for the text and its NUL\0",
            rigid_status::RIGID_STATUS_UNKNOWN_VARIABLE => "no such variable in the problem\0",
            rigid_status::RIGID_STATUS_UNCONSTRAINED => {
                "a free variable is unconstrained (no fixed variable or prior in its group, or no factor)\0"
            }
            rigid_status::RIGID_STATUS_OUT_OF_MEMORY => "the problem's factorization does not fit in memory\0",
        }
    }

    /// The status with code `code`, if there is one.
    pub fn from_code(code: i32) -> Option<rigid_status> {
        use rigid_status::*;
        [
            RIGID_STATUS_OK,
            RIGID_STATUS_NULL_ARGUMENT,
            RIGID_STATUS_NON_FINITE,
            RIGID_STATUS_ZERO_QUATERNION,
            RIGID_STATUS_NOT_A_ROTATION,
            RIGID_STATUS_NOT_SYMMETRIC_PSD,
            RIGID_STATUS_INVALID_ARGUMENT,
            RIGID_STATUS_PANIC,
            RIGID_STATUS_BEHIND_CAMERA,
            RIGID_STATUS_SINGULAR,
            RIGID_STATUS_NOT_REPRESENTABLE,
            RIGID_STATUS_PARSE_ERROR,
            RIGID_STATUS_BUFFER_TOO_SMALL,
            RIGID_STATUS_UNKNOWN_VARIABLE,
            RIGID_STATUS_UNCONSTRAINED,
            RIGID_STATUS_OUT_OF_MEMORY,
        ]
        .into_iter()
        .find(|s| *s as i32 == code)
    }
}

/// A static, NUL-terminated English message for a status code; "unknown status"
/// for a code that is not a `rigid_status`. Never NULL; do not free.
///
/// \ingroup status
#[unsafe(no_mangle)]
pub extern "C" fn rigid_status_str(status: i32) -> *const c_char {
    let msg = rigid_status::from_code(status).map_or("unknown status\0", |s| s.message());
    msg.as_ptr().cast()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_are_fixed_and_messages_static() {
        for code in 0..16 {
            let s = rigid_status::from_code(code).unwrap();
            assert_eq!(s as i32, code);
            assert!(s.message().ends_with('\0') && s.message().len() > 1);
        }
        assert!(rigid_status::from_code(16).is_none());
        // SAFETY: `rigid_status_str` returns a static NUL-terminated string.
        let unknown = unsafe { std::ffi::CStr::from_ptr(rigid_status_str(-5)) };
        assert_eq!(unknown.to_str().unwrap(), "unknown status");
    }
}
