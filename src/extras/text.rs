//! Text forms of the poses (MRPT `asString` / `fromString`): MRPT's `%f`
//! form, a lossless `%.17g` form, and a strict reader of both.
//! Locale-independent; nothing allocates (output into a caller's buffer).
#![forbid(unsafe_code)]

use crate::Vec3;
use crate::pose3d::Pose3D;
use crate::pose3d_quat::Pose3DQuat;
use crate::quaternion::Quaternion;
use core::f64::consts::PI;
use core::fmt::{self, Write};

/// The two text forms.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TextFormat {
    /// MRPT's `asString`: `"[%f %f ...]"`, 6 decimals, angles in degrees.
    Mrpt,
    /// Every number as C's `%.17g`: reads back to the same double.
    Exact,
}

/// MRPT `RAD2DEG`: `x·180/π`, rounded as MRPT rounds it.
#[inline]
pub fn rad2deg(x: f64) -> f64 {
    x * 180.0 / PI
}

/// MRPT `DEG2RAD`: `x·π/180`, rounded as MRPT rounds it.
#[inline]
pub fn deg2rad(x: f64) -> f64 {
    x * PI / 180.0
}

/// The degrees within 4 ulp of `rad2deg(a)` that [`deg2rad`] maps nearest
/// to `a` (exactly, for most `a`; a double of degrees does not name every
/// double of radians).
pub fn degrees_exact(a: f64) -> f64 {
    let mut best = rad2deg(a);
    let mut err = (deg2rad(best) - a).abs();
    let (mut up, mut down) = (best, best);
    for _ in 0..4 {
        if err == 0.0 {
            break;
        }
        (up, down) = (up.next_up(), down.next_down());
        for c in [up, down] {
            let e = (deg2rad(c) - a).abs();
            if e < err {
                (best, err) = (c, e);
            }
        }
    }
    best
}

/// A `fmt::Write` into a byte buffer that fails, instead of truncating, when
/// the buffer is full.
pub struct ByteWriter<'a> {
    buf: &'a mut [u8],
    len: usize,
}

impl<'a> ByteWriter<'a> {
    pub fn new(buf: &'a mut [u8]) -> Self {
        ByteWriter { buf, len: 0 }
    }

    /// The bytes written so far.
    pub fn written(&self) -> &[u8] {
        &self.buf[..self.len]
    }
}

impl Write for ByteWriter<'_> {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        let end = self.len.checked_add(s.len()).ok_or(fmt::Error)?;
        self.buf.get_mut(self.len..end).ok_or(fmt::Error)?.copy_from_slice(s.as_bytes());
        self.len = end;
        Ok(())
    }
}

/// Writes `v` as C's `printf("%.17g", v)` (finite `v`).
pub fn write_g17(w: &mut impl Write, v: f64) -> fmt::Result {
    // 17 significant digits, correctly rounded: "d.dddddddddddddddde<exp>".
    let mut tmp = [0u8; 32];
    let mut t = ByteWriter::new(&mut tmp);
    write!(t, "{:.16e}", v)?;
    let s = core::str::from_utf8(t.written()).map_err(|_| fmt::Error)?;
    let (mantissa, exp) = s.split_once('e').ok_or(fmt::Error)?;
    let exp: i32 = exp.parse().map_err(|_| fmt::Error)?;
    let (sign, mantissa) = mantissa.strip_prefix('-').map_or(("", mantissa), |m| ("-", m));
    let mut digits = [0u8; 17];
    for (n, b) in mantissa.bytes().filter(u8::is_ascii_digit).enumerate() {
        *digits.get_mut(n).ok_or(fmt::Error)? = b;
    }
    // %g drops trailing zeros of the fraction (and then the point).
    let mut last = digits.len();
    while last > 1 && digits[last - 1] == b'0' {
        last -= 1;
    }
    w.write_str(sign)?;
    if !(-4..17).contains(&exp) {
        w.write_str(ascii(&digits[..1])?)?;
        if last > 1 {
            w.write_char('.')?;
            w.write_str(ascii(&digits[1..last])?)?;
        }
        write!(w, "e{}{:02}", if exp < 0 { '-' } else { '+' }, exp.unsigned_abs())
    } else if exp >= 0 {
        let int_end = exp as usize + 1;
        w.write_str(ascii(&digits[..int_end])?)?;
        if last > int_end {
            w.write_char('.')?;
            w.write_str(ascii(&digits[int_end..last])?)?;
        }
        Ok(())
    } else {
        w.write_str("0.")?;
        for _ in 0..(-exp - 1) {
            w.write_char('0')?;
        }
        w.write_str(ascii(&digits[..last])?)
    }
}

/// The digits `d` as text.
fn ascii(d: &[u8]) -> Result<&str, fmt::Error> {
    core::str::from_utf8(d).map_err(|_| fmt::Error)
}

/// Writes `"[v0 v1 ...]"` in `format`.
pub fn write_row(w: &mut impl Write, values: &[f64], format: TextFormat) -> fmt::Result {
    w.write_char('[')?;
    for (i, &v) in values.iter().enumerate() {
        if i > 0 {
            w.write_char(' ')?;
        }
        match format {
            TextFormat::Mrpt => write!(w, "{:.6}", v)?,
            TextFormat::Exact => write_g17(w, v)?,
        }
    }
    w.write_char(']')
}

/// The numbers of a pose's text: `[x y z yaw pitch roll]`, angles in degrees
/// (MRPT `CPose3D::asString`; the angles of [`Pose3D::yaw_pitch_roll`]). In
/// the exact form each angle is [`degrees_exact`].
pub fn pose3d_row(p: &Pose3D, format: TextFormat) -> [f64; 6] {
    let [y, pi, r] = p.yaw_pitch_roll();
    let deg = match format {
        TextFormat::Mrpt => rad2deg,
        TextFormat::Exact => degrees_exact,
    };
    [p.t.x, p.t.y, p.t.z, deg(y), deg(pi), deg(r)]
}

/// The numbers of a quaternion pose's text: `[x y z qr qx qy qz]` as stored
/// (MRPT `CPose3DQuat::asString`).
pub fn pose3d_quat_row(p: &Pose3DQuat) -> [f64; 7] {
    [p.t.x, p.t.y, p.t.z, p.q.r, p.q.x, p.q.y, p.q.z]
}

/// Why a text was not read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParseError {
    /// Not `[` N numbers `]`.
    Malformed,
    /// A number beyond the double range, or degrees whose radians are.
    OutOfRange,
    /// A quaternion of zeros.
    ZeroQuaternion,
}

fn is_space(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\r' | b'\n')
}

/// The whole of `field` as a finite decimal number (what [`number_len`]
/// accepts, all of it), or None: the number fields of the solver's files.
pub(crate) fn finite_decimal(field: &str) -> Option<f64> {
    if number_len(field.as_bytes()) != field.len() {
        return None;
    }
    field.parse::<f64>().ok().filter(|v| v.is_finite())
}

/// The whole of `field` as decimal digits that fit a u64, or None: the id
/// and count fields of the solver's files.
pub(crate) fn decimal_u64(field: &str) -> Option<u64> {
    if field.is_empty() || !field.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    field.parse().ok()
}

/// The length of the decimal number at the start of `s` (`[+-]`, digits with
/// an optional point, an optional exponent), or 0 if there is none: what
/// `strtod` reads, without `inf`, `nan` and hexadecimal.
pub(crate) fn number_len(s: &[u8]) -> usize {
    let digits = |from: usize| s[from..].iter().take_while(|b| b.is_ascii_digit()).count();
    let mut i = usize::from(matches!(s.first(), Some(b'+' | b'-')));
    let int = digits(i);
    i += int;
    let mut frac = 0;
    if s.get(i) == Some(&b'.') {
        frac = digits(i + 1);
        i += 1 + frac;
    }
    if int + frac == 0 {
        return 0;
    }
    if matches!(s.get(i), Some(b'e' | b'E')) {
        let j = i + 1 + usize::from(matches!(s.get(i + 1), Some(b'+' | b'-')));
        let e = digits(j);
        if e > 0 {
            i = j + e;
        }
    }
    i
}

/// Reads `[v0 v1 ... v(N-1)]`: optional spaces (` \t\r\n`) around, numbers
/// separated by spaces or by one comma (MRPT separates by spaces only). A
/// number is what C's `strtod` reads as decimal (no `inf`, `nan`, hex),
/// correctly rounded, and must be finite; anything else is malformed (MRPT
/// ignores what follows the numbers of a row: `"[1 2 3 4 5 6x]"`).
pub fn parse_row<const N: usize>(s: &[u8]) -> Result<[f64; N], ParseError> {
    let start = s.iter().position(|&b| !is_space(b)).ok_or(ParseError::Malformed)?;
    let end = s.iter().rposition(|&b| !is_space(b)).ok_or(ParseError::Malformed)?;
    let body = match (s[start], s[end]) {
        (b'[', b']') if end > start => &s[start + 1..end],
        _ => return Err(ParseError::Malformed),
    };
    let mut out = [0.0; N];
    let mut i = 0;
    for (k, slot) in out.iter_mut().enumerate() {
        let before = i;
        while i < body.len() && is_space(body[i]) {
            i += 1;
        }
        if k > 0 {
            if body.get(i) == Some(&b',') {
                i += 1;
                while i < body.len() && is_space(body[i]) {
                    i += 1;
                }
            } else if i == before {
                return Err(ParseError::Malformed);
            }
        }
        let n = number_len(&body[i..]);
        if n == 0 {
            return Err(ParseError::Malformed);
        }
        let text = core::str::from_utf8(&body[i..i + n]).map_err(|_| ParseError::Malformed)?;
        let v: f64 = text.parse().map_err(|_| ParseError::Malformed)?;
        if !v.is_finite() {
            return Err(ParseError::OutOfRange);
        }
        *slot = v;
        i += n;
    }
    if body[i..].iter().all(|&b| is_space(b)) { Ok(out) } else { Err(ParseError::Malformed) }
}

/// MRPT `CPose3D::fromString`: `[x y z yaw pitch roll]`, angles in degrees,
/// converted by [`deg2rad`] and then as `CPose3D(x, y, z, yaw, pitch, roll)`.
pub fn pose3d_from_text(s: &[u8]) -> Result<Pose3D, ParseError> {
    let [x, y, z, yaw, pitch, roll] = parse_row::<6>(s)?;
    let (yaw, pitch, roll) = (deg2rad(yaw), deg2rad(pitch), deg2rad(roll));
    if !(yaw.is_finite() && pitch.is_finite() && roll.is_finite()) {
        return Err(ParseError::OutOfRange);
    }
    Ok(Pose3D::from_xyz_ypr(x, y, z, yaw, pitch, roll))
}

/// MRPT `CPose3DQuat::fromString`: `[x y z qr qx qy qz]`, stored as given
/// (not normalized, as MRPT); a zero quaternion is an error.
pub fn pose3d_quat_from_text(s: &[u8]) -> Result<Pose3DQuat, ParseError> {
    let [x, y, z, qr, qx, qy, qz] = parse_row::<7>(s)?;
    let q = Quaternion { r: qr, x: qx, y: qy, z: qz };
    if [qr, qx, qy, qz].iter().all(|&c| c == 0.0) {
        return Err(ParseError::ZeroQuaternion);
    }
    Ok(Pose3DQuat { t: Vec3::new(x, y, z), q })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn g17(v: f64) -> String {
        let mut s = String::new();
        write_g17(&mut s, v).unwrap();
        s
    }

    #[test]
    fn g17_matches_c_printf_forms() {
        // Expected values: C's printf("%.17g") as documented by ISO C 7.21.6.1.
        assert_eq!(g17(0.0), "0");
        assert_eq!(g17(-0.0), "-0");
        assert_eq!(g17(1.0), "1");
        assert_eq!(g17(0.1), "0.10000000000000001");
        assert_eq!(g17(1e-5), "1.0000000000000001e-05");
        assert_eq!(g17(1e-4), "0.0001");
        assert_eq!(g17(1e16), "10000000000000000");
        assert_eq!(g17(1e17), "1e+17");
        assert_eq!(g17(-1.5e300), "-1.5000000000000001e+300");
        assert_eq!(g17(-2.5e300), "-2.5000000000000001e+300");
        assert_eq!(g17(5e-324), "4.9406564584124654e-324");
    }

    #[test]
    fn rows_parse_strictly() {
        assert_eq!(parse_row::<3>(b" [1 2 3]\n"), Ok([1.0, 2.0, 3.0]));
        assert_eq!(parse_row::<3>(b"[1, -2.5e1 ,+.5]"), Ok([1.0, -25.0, 0.5]));
        assert_eq!(parse_row::<3>(b"[1 2. 3e]"), Err(ParseError::Malformed));
        for bad in [&b"[1 2]"[..], b"[1 2 3 4]", b"1 2 3", b"[1 2 3x]", b"[1 2 3", b"[1,,2 3]", b"[nan 1 2]", b"[]"] {
            assert_eq!(parse_row::<3>(bad), Err(ParseError::Malformed), "{:?}", core::str::from_utf8(bad));
        }
        assert_eq!(parse_row::<3>(b"[1 2 1e400]"), Err(ParseError::OutOfRange));
        assert_eq!(parse_row::<3>(b"[1 2 1e-320]"), Ok([1.0, 2.0, 1e-320]));
    }

    #[test]
    fn exact_degrees_read_back() {
        let mut exact = 0;
        let n = 20000;
        for k in 0..n {
            let a = -PI + 2.0 * PI * (k as f64 + 0.5) / n as f64;
            let back = deg2rad(degrees_exact(a));
            exact += usize::from(back == a);
            // 2 ulp: the granularity of MRPT's DEG2RAD (x·π, then /180).
            assert!((back - a).abs() <= 2.0 * f64::EPSILON * a.abs().max(1e-300), "{a}");
        }
        // Most angles come back exactly (77% here, reported by mrpt_text).
        assert!(exact * 2 > n, "{exact} of {n}");
    }
}
