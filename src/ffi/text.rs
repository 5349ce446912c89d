//! Text forms of `rigid_pose3d` and `rigid_pose3d_quat` (MRPT `asString`,
//! `fromString`). The writers take a caller's buffer and its size, as
//! `snprintf`; the readers take a text and its length (no NUL needed).

use super::guard::{FfiResult, guard, input, output, pass, read, required, write, write_if};
use super::status::rigid_status;
use super::status::rigid_status::*;
use super::types::*;
use crate::text::{ByteWriter, ParseError, TextFormat, pose3d_from_text, pose3d_quat_from_text, pose3d_row, write_row};
use std::ffi::c_char;

/// `format` of the text writers: MRPT's `asString`, `"[%f %f ...]"` (6
/// decimals; a `rigid_pose3d`'s angles in degrees), byte for byte.
///
/// \ingroup text
pub const RIGID_TEXT_MRPT: i32 = 0;
/// `format` of the text writers: every number as C's `%.17g`, so that the
/// readers return the same doubles (docs/conventions.md says where a pose's
/// angles cannot: a double of degrees does not name every double of radians).
///
/// \ingroup text
pub const RIGID_TEXT_EXACT: i32 = 1;
/// Bytes, with the terminating NUL, that hold any text the writers produce.
///
/// \ingroup text
pub const RIGID_TEXT_CAPACITY: usize = 2560;

fn text_format(format: i32) -> FfiResult<TextFormat> {
    match format {
        RIGID_TEXT_MRPT => Ok(TextFormat::Mrpt),
        RIGID_TEXT_EXACT => Ok(TextFormat::Exact),
        _ => Err(RIGID_STATUS_INVALID_ARGUMENT),
    }
}

/// Writes `values` as a row into `buf` (`size` bytes, with a NUL) and its
/// length into `out_len` (optional when `size` > 0).
unsafe fn write_text(
    values: &[f64],
    format: TextFormat,
    buf: *mut c_char,
    size: usize,
    out_len: *mut usize,
) -> FfiResult<()> {
    if !values.iter().all(|v| v.is_finite()) {
        return Err(RIGID_STATUS_NOT_REPRESENTABLE);
    }
    let mut tmp = [0u8; RIGID_TEXT_CAPACITY];
    let mut w = ByteWriter::new(&mut tmp[..RIGID_TEXT_CAPACITY - 1]);
    write_row(&mut w, values, format).map_err(|_| RIGID_STATUS_PANIC)?;
    pass!(text_out(w.written(), buf, size, out_len))
}

/// Copies `text` and a NUL into `buf` (`size` bytes) and its length into
/// `out_len` (optional when `size` > 0), as `snprintf`: `size` 0 queries the
/// length; BUFFER_TOO_SMALL (nothing written) when `size` ≤ the length.
pub(crate) unsafe fn text_out(text: &[u8], buf: *mut c_char, size: usize, out_len: *mut usize) -> FfiResult<()> {
    let n = text.len();
    if size == 0 {
        required(out_len)?;
    } else {
        required(buf)?;
        if size <= n {
            return Err(RIGID_STATUS_BUFFER_TOO_SMALL);
        }
        // SAFETY: `buf` is not NULL (checked) and valid for writes of `size` > n bytes (ffi contract 1, 3); the inputs were read before (2).
        unsafe {
            std::ptr::copy_nonoverlapping(text.as_ptr(), buf.cast::<u8>(), n);
            buf.add(n).write(0);
        }
    }
    // SAFETY: `out_len` is NULL (skipped) or valid for writes (ffi contract 1).
    unsafe { write_if(out_len, n) };
    Ok(())
}

/// The `len` bytes at `text`.
pub(crate) unsafe fn text_in<'a>(text: *const c_char, len: usize) -> FfiResult<&'a [u8]> {
    if text.is_null() {
        return Err(RIGID_STATUS_NULL_ARGUMENT);
    }
    // SAFETY: `text` is not NULL (checked) and valid for reads of `len` bytes (ffi contract 1, 3); nothing writes it during the call (2).
    Ok(unsafe { std::slice::from_raw_parts(text.cast::<u8>(), len) })
}

fn parse_status(e: ParseError) -> rigid_status {
    match e {
        ParseError::Malformed => RIGID_STATUS_PARSE_ERROR,
        ParseError::OutOfRange => RIGID_STATUS_NOT_REPRESENTABLE,
        ParseError::ZeroQuaternion => RIGID_STATUS_ZERO_QUATERNION,
    }
}

/// The text of `p`, `"[x y z yaw pitch roll]"`, angles in degrees (MRPT
/// `CPose3D::asString`), into `buf`: `size` bytes, NUL included; `out_len`
/// (optional) gets the length without the NUL. `size` 0 writes only
/// `*out_len` (required then; `buf` may be NULL): the size query, as
/// `snprintf(NULL, 0, …)`. `RIGID_TEXT_CAPACITY` bytes always suffice.
/// `format`: `RIGID_TEXT_MRPT` or `RIGID_TEXT_EXACT`. Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT (format,
/// record), BUFFER_TOO_SMALL (`size` ≤ the length), NOT_REPRESENTABLE (a
/// cached angle beyond 1e306 rad, whose degrees overflow).
///
/// \ingroup text
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_as_string(
    p: *const rigid_pose3d,
    format: i32,
    buf: *mut c_char,
    size: usize,
    out_len: *mut usize,
) -> rigid_status {
    guard(|| {
        let p = input!(read(p)?).to_core()?;
        let format = text_format(format)?;
        pass!(write_text(&pose3d_row(&p, format), format, buf, size, out_len))
    })
}

/// The text of `p`, `"[x y z qr qx qy qz]"`, the quaternion as stored (MRPT
/// `CPose3DQuat::asString`), into `buf`, as `rigid_pose3d_as_string`.
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION, INVALID_ARGUMENT
/// (format), BUFFER_TOO_SMALL.
///
/// \ingroup text
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_as_string(
    p: *const rigid_pose3d_quat,
    format: i32,
    buf: *mut c_char,
    size: usize,
    out_len: *mut usize,
) -> rigid_status {
    guard(|| {
        let r = input!(read(p)?);
        r.to_core()?;
        let format = text_format(format)?;
        let values = [r.x, r.y, r.z, r.qr, r.qx, r.qy, r.qz];
        pass!(write_text(&values, format, buf, size, out_len))
    })
}

/// The pose of the `len` bytes at `text`, `"[x y z yaw pitch roll]"`,
/// angles in degrees (MRPT `CPose3D::fromString`: radians `d·π/180`, then as
/// `rigid_pose3d_from_xyz_yaw_pitch_roll`). Spaces (` \t\r\n`) around and
/// between the numbers; a comma may separate them too (MRPT takes spaces
/// only); a number is a decimal as C's `strtod` reads it (no `inf`, `nan`,
/// hexadecimal); nothing else may follow it (MRPT ignores the rest of a
/// row: docs/deviations.md). Statuses: OK, NULL_ARGUMENT, PARSE_ERROR,
/// NOT_REPRESENTABLE (a number, or its radians, beyond the double range).
///
/// \ingroup text
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_from_string(
    text: *const c_char,
    len: usize,
    out: *mut rigid_pose3d,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let p = pose3d_from_text(input!(text_in(text, len)?)).map_err(parse_status)?;
        let r = rigid_pose3d::checked_from_core(&p)?;
        output!(write(out, r));
        Ok(())
    })
}

/// The quaternion pose of the `len` bytes at `text`, `"[x y z qr qx qy
/// qz]"`, the quaternion stored as given (MRPT `CPose3DQuat::fromString`;
/// not normalized). The grammar of `rigid_pose3d_from_string`. Statuses:
/// OK, NULL_ARGUMENT, PARSE_ERROR, ZERO_QUATERNION, NOT_REPRESENTABLE.
///
/// \ingroup text
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_from_string(
    text: *const c_char,
    len: usize,
    out: *mut rigid_pose3d_quat,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let p = pose3d_quat_from_text(input!(text_in(text, len)?)).map_err(parse_status)?;
        output!(write(out, rigid_pose3d_quat::from_core(&p)));
        Ok(())
    })
}
