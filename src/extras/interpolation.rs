//! Interpolation of rotations and poses: SLERP (MRPT `mrpt::math::slerp`,
//! `slerp_ypr`), the SE(3) geodesic, and MRPT's `CPose3DInterpolator`
//! methods over a time-sorted path.
#![forbid(unsafe_code)]

use crate::pose3d::Pose3D;
use crate::quaternion::Quaternion;
use crate::se3;
use crate::ypr::wrap_to_pi;
use core::f64::consts::PI;

/// MRPT `slerp(q0, q1, t, q)`: the rotation a fraction `t` of the way from
/// `q0` to `q1` along the shorter arc (`q1` negated when `q0·q1 < 0`), of
/// the unit quaternions `q0/‖q0‖`, `q1/‖q1‖`. The angle h between them
/// from `sin h = ‖q0 − q1‖·‖q0 + q1‖/2` and `cos h = q0·q1`, each where it
/// is well-conditioned (accurate at every angle, where MRPT's `acos` is
/// not, and MRPT switches to an unnormalized linear blend below 0.001 rad);
/// the weights `sin((1−t)h)/sin h`, `sin(t h)/sin h`. Equal rotations give
/// `q0`. `None` for a zero quaternion.
#[inline(always)]
pub fn slerp(q0: &Quaternion, q1: &Quaternion, t: f64) -> Option<Quaternion> {
    let (a, b) = (unit_of(q0)?, unit_of(q1)?);
    let dot = a.r * b.r + a.x * b.x + a.y * b.y + a.z * b.z;
    // The shorter arc: b negated where a·b < 0 (not at −0), by an exact
    // ±1 product, a select rather than a branch on the data.
    let sign = if dot < 0.0 { -1.0 } else { 1.0 };
    let (b, c) = (b.scaled(sign), dot.abs());
    // ‖a − b‖ = 2 sin(h/2), ‖a + b‖ = 2 cos(h/2): sin h = ‖a − b‖·‖a + b‖/2
    // without cancellation, cos h = a·b; h by asin where sin h < cos h
    // (h < π/4, where acos would lose digits), else by acos.
    let d2 = Quaternion::new(a.r - b.r, a.x - b.x, a.y - b.y, a.z - b.z).norm_sqr();
    if d2 == 0.0 {
        return Some(a);
    }
    let s2 = Quaternion::new(a.r + b.r, a.x + b.x, a.y + b.y, a.z + b.z).norm_sqr();
    let sin_h = 0.5 * (d2 * s2).sqrt();
    // 1/sin h while h is computed: off the chain of dependent operations.
    let inv_sin_h = 1.0 / sin_h;
    let h = if sin_h < c { sin_h.asin() } else { c.min(1.0).acos() };
    let (st, ct) = crate::trig::sin_cos(t * h);
    // sin((1−t)h)/sin h = cos(th) − cos h·sin(th)/sin h.
    let wb = st * inv_sin_h;
    let wa = ct - c * wb;
    Some(Quaternion::new(wa * a.r + wb * b.r, wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z))
}

/// `q/‖q‖` (`None` for 0): `q` itself where ‖q‖² is within 2⁻⁵⁰ of 1 (the
/// result then moves by under ‖q‖² − 1 relative: an ulp), else normalized.
/// Taken as stored within the wider unit band of the rotation formulas, a
/// `q` of ‖q‖² = 1 + 10⁻⁹ moved the result by 10⁻⁹.
#[inline(always)]
fn unit_of(q: &Quaternion) -> Option<Quaternion> {
    if (1.0 - q.norm_sqr()).abs() < crate::tolerance::UNIT_TO_ROUNDING { Some(*q) } else { unit_cold(q) }
}

/// [`unit_of`] off its fast path: [`Quaternion::normalize`]'s scale
/// (Newton's within the unit band), keeping the sign.
#[cold]
#[inline(never)]
fn unit_cold(q: &Quaternion) -> Option<Quaternion> {
    match q.inv_norm() {
        Some(k) => Some(q.scaled(k)),
        None => q.unit(),
    }
}

/// MRPT `slerp(TPose3D p0, TPose3D p1, t, p)` on poses: the translation
/// `(1−t)·t0 + t·t1`, the rotation by [`slerp`] of the poses' quaternions,
/// R from that quaternion (its angles, MRPT's result, are derived from R
/// when read: accurate at gimbal lock, where MRPT's `rpy` snaps).
pub fn slerp_pose(p0: &Pose3D, p1: &Pose3D, t: f64) -> Pose3D {
    let q = slerp_rotation(p0, p1, t);
    // Between the two ends: a sum that rounds past ±DBL_MAX is ±DBL_MAX.
    let lerp = |a: f64, b: f64| {
        let v = (1.0 - t) * a + t * b;
        if v.is_infinite() { f64::MAX.copysign(v) } else { v }
    };
    let tr = crate::Vec3::new(lerp(p0.t.x, p1.t.x), lerp(p0.t.y, p1.t.y), lerp(p0.t.z, p1.t.z));
    from_quaternion(&q, tr)
}

/// MRPT `slerp_ypr`: the rotation of [`slerp_pose`], translation 0.
pub fn slerp_ypr(p0: &Pose3D, p1: &Pose3D, t: f64) -> Pose3D {
    from_quaternion(&slerp_rotation(p0, p1, t), crate::Vec3::zeros())
}

fn slerp_rotation(p0: &Pose3D, p1: &Pose3D, t: f64) -> Quaternion {
    let q0 = Quaternion::from_rotation_matrix(&p0.rot);
    let q1 = Quaternion::from_rotation_matrix(&p1.rot);
    // Unit quaternions of rotations: never zero.
    slerp(&q0, &q1, t).unwrap_or(q0)
}

/// The pose of the unit rotation `q` and translation `t`.
#[inline(always)]
fn from_quaternion(q: &Quaternion, t: crate::Vec3) -> Pose3D {
    Pose3D { rot: q.rotation_matrix(), t, ypr: None }
}

/// The SE(3) geodesic `a·exp(t·log(a⁻¹·b))` (tutorial eq. 9.25 / 10.6):
/// `t = 0` gives `a`, `t = 1` gives `b` (to rounding). The rotation moves
/// as [`slerp`]; the translation along the screw motion, not a straight
/// line. Beyond MRPT.
pub fn geodesic(a: &Pose3D, b: &Pose3D, t: f64) -> Pose3D {
    let rel = b.inverse_compose(a);
    a.compose(&se3::exp(&(se3::log(&rel) * t)))
}

/// MRPT `CPose3DInterpolator`'s `TInterpolatorMethod`, in its order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// `imSpline`: a cubic spline through 4 points for every coordinate.
    Spline,
    /// `imLinear2Neig`: linear between the two neighbours.
    Linear2Neig,
    /// `imLinear4Neig`: the least-squares line of the 4 nearest points.
    Linear4Neig,
    /// `imSSLLLL`: spline for x, y; least-squares line for z and the angles.
    Ssllll,
    /// `imSSLSLL`: spline for x, y, yaw; least-squares line for z, pitch, roll.
    Sslsll,
    /// `imLinearSlerp`: linear for x, y, z; [`slerp_ypr`] for the angles.
    LinearSlerp,
    /// `imSplineSlerp`: spline for x, y, z; [`slerp_ypr`] for the angles.
    SplineSlerp,
}

impl Method {
    /// Whether the method reads 4 points (else the two neighbours).
    pub fn needs_4_points(self) -> bool {
        !matches!(self, Method::Linear2Neig | Method::LinearSlerp | Method::SplineSlerp)
    }

    /// Whether the method reads p2 and p3 alone (imSplineSlerp reads p1 and
    /// p4 where the path has them).
    pub fn reads_neighbours_only(self) -> bool {
        matches!(self, Method::Linear2Neig | Method::LinearSlerp)
    }
}

/// MRPT `unwrap2PiSequence`: each angle wrapped to [−π, π), then moved by
/// one 2π towards the one before it when they are more than π apart.
#[inline(always)]
fn unwrap_2pi(mut v: [f64; 4]) -> [f64; 4] {
    v[0] = wrap_to_pi(v[0]);
    for i in 1..4 {
        v[i] = wrap_to_pi(v[i]);
        let d = v[i] - v[i - 1];
        // MRPT's `v −= 2π` when d > π, `v += 2π` when d < −π, without a
        // branch on the data: the other step adds an exact 0.
        let (down, up) = (f64::from(u8::from(d > PI)), f64::from(u8::from(d < -PI)));
        v[i] = (v[i] - down * (2.0 * PI)) + up * (2.0 * PI);
    }
    v
}

/// MRPT `interpolate2points(t, x0, y0, x1, y1, wrap2pi)`.
#[inline(always)]
fn linear(t: f64, x0: f64, y0: f64, x1: f64, y1: f64, wrap: bool) -> f64 {
    let r = y0 + (y1 - y0) * (t - x0) / (x1 - x0);
    if wrap { wrap_to_pi(r) } else { r }
}

/// MRPT `spline(t, x, y, wrap2pi)`: the natural cubic spline through the 4
/// points, on the segment that holds `t`. What depends on the abscissae and
/// `t` alone, the reciprocals of the spacings included, is computed once per
/// query ([`Spline::new`]); each of the six coordinates then costs
/// [`Spline::at`], MRPT's formula with its divisions by h as products.
struct Spline {
    inv_h: [f64; 3],
    a: (f64, f64, f64),
    /// The segment that holds `t`; h/6 and 1/(6h) of it; `t − x[i]`,
    /// `x[i+1] − t` and their cubes.
    i: usize,
    h6: f64,
    inv_6h: f64,
    d: (f64, f64),
    d3: (f64, f64),
}

impl Spline {
    #[inline(always)]
    fn new(t: f64, x: &[f64; 4]) -> Self {
        let h = [x[1] - x[0], x[2] - x[1], x[3] - x[2]];
        let k = 1.0 / (4.0 * h[0] * h[1] + 4.0 * h[0] * h[2] + 3.0 * h[1] * h[1] + 4.0 * h[1] * h[2]);
        let a = (2.0 * (h[1] + h[2]) * k, -h[1] * k, 2.0 * (h[0] + h[1]) * k);
        let i = if t < x[1] {
            0
        } else if t < x[2] {
            1
        } else {
            2
        };
        let d = (t - x[i], x[i + 1] - t);
        Spline {
            inv_h: [1.0 / h[0], 1.0 / h[1], 1.0 / h[2]],
            a,
            i,
            h6: h[i] / 6.0,
            inv_6h: 1.0 / (6.0 * h[i]),
            d,
            d3: (d.0 * d.0 * d.0, d.1 * d.1 * d.1),
        }
    }

    #[inline(always)]
    fn at(&self, y: &[f64; 4], wrap: bool) -> f64 {
        let (ih, (a11, a12, a22), i) = (&self.inv_h, self.a, self.i);
        let y = if wrap { unwrap_2pi(*y) } else { *y };
        let b1 = (y[2] - y[1]) * ih[1] - (y[1] - y[0]) * ih[0];
        let b2 = (y[3] - y[2]) * ih[2] - (y[2] - y[1]) * ih[1];
        let (z1, z2) = (6.0 * (a11 * b1 + a12 * b2), 6.0 * (a12 * b1 + a22 * b2));
        // z = [0, z1, z2, 0] at i, i + 1, without a store to index.
        let (zi, zj) = match i {
            0 => (0.0, z1),
            1 => (z1, z2),
            _ => (z2, 0.0),
        };
        let r = (zj * self.d3.0 + zi * self.d3.1) * self.inv_6h
            + (y[i + 1] * ih[i] - self.h6 * zj) * self.d.0
            + (y[i] * ih[i] - self.h6 * zi) * self.d.1;
        if wrap { wrap_to_pi(r) } else { r }
    }
}

/// MRPT `leastSquareLinearFit<…, 4>(t, x, y, wrap2pi)`: the least-squares
/// line through the 4 points, at `t` (abscissae from their minimum).
#[inline(always)]
fn line_fit(t: f64, x: &[f64; 4], y: &[f64; 4], wrap: bool) -> f64 {
    let x0 = x.iter().copied().fold(f64::INFINITY, f64::min);
    let (mut s1, mut s2, mut sy, mut sxy) = (0.0, 0.0, 0.0, 0.0);
    for i in 0..4 {
        let d = x[i] - x0;
        s1 += d;
        s2 += d * d;
        sy += y[i];
        sxy += d * y[i];
    }
    let det = 4.0 * s2 - s1 * s1;
    let b0 = (s2 * sy - s1 * sxy) / det;
    let b1 = (4.0 * sxy - s1 * sy) / det;
    let r = b0 + b1 * (t - x0);
    if wrap { wrap_to_pi(r) } else { r }
}

/// A stamped `[x y z yaw pitch roll]` (MRPT's path element, a `TPose3D`).
pub type Stamped = (f64, [f64; 6]);

/// A time-sorted path of stamped poses, read by index.
pub trait Path {
    fn len(&self) -> usize;
    fn at(&self, i: usize) -> Stamped;
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl Path for [Stamped] {
    fn len(&self) -> usize {
        <[Stamped]>::len(self)
    }
    fn at(&self, i: usize) -> Stamped {
        self[i]
    }
}

/// The first index whose time is not below `t` (the path must be sorted; any
/// order gives some index ≤ len). An interpolation search: a guess from
/// the first and last times, refined once from the time at the guess; then
/// a count of the records around it where the answer is within 2 of it,
/// else a galloping search from it and a binary search in the bracket
/// found. A path with near-uniform stamps costs a few reads near the answer
/// instead of log₂ n spread over the path.
pub fn locate(path: &(impl Path + ?Sized), t: f64) -> usize {
    let n = path.len();
    // `before(i)`: time(i) < t, false for a NaN time.
    let before = |i: usize| path.at(i).0 < t;
    if n == 0 || !before(0) {
        return 0;
    }
    if before(n - 1) {
        return n;
    }
    // Now time(0) < t ≤ time(n − 1): the answer is in 1..n. Two steps of
    // interpolation: the index t would have at the mean spacing from the
    // first time, rounded down to a multiple of 16 (so that the first read
    // is of one of n/16 records, which stay in the cache over many
    // queries), then from the time found there (saturating casts: NaN
    // gives 0).
    let (t0, t1) = (path.at(0).0, path.at(n - 1).0);
    let per_time = (n - 1) as f64 / (t1 - t0);
    let g = ((((t - t0) * per_time) as usize) & !15).clamp(1, n - 1);
    let tg = path.at(g).0;
    let g = if tg < t {
        g.saturating_add(((t - tg) * per_time) as usize)
    } else {
        g.saturating_sub(((tg - t) * per_time) as usize)
    }
    .clamp(1, n - 1);
    // Usually the answer is within 2 of g: with time(g − 2) < t and
    // t ≤ time(g + 2), it is g − 1 plus the count of g − 1, g, g + 1 before
    // t (a sum, not a branch per read).
    if g >= 2 && g + 2 < n && before(g - 2) {
        let last_before = before(g + 2);
        if !last_before {
            return g - 1 + usize::from(before(g - 1)) + usize::from(before(g)) + usize::from(before(g + 1));
        }
    }
    // Else find lo < hi with time(lo) < t ≤ time(hi), galloping from g.
    let (mut lo, mut hi);
    if before(g) {
        lo = g;
        let mut step = 1;
        loop {
            let next = lo.saturating_add(step).min(n - 1);
            if !before(next) {
                hi = next;
                break;
            }
            lo = next;
            step *= 2;
        }
    } else {
        hi = g;
        let mut step = 1;
        loop {
            let next = hi.saturating_sub(step);
            if before(next) || next == 0 {
                lo = next;
                break;
            }
            hi = next;
            step *= 2;
        }
    }
    // Binary search: the invariant holds for a sorted path; any order ends.
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        if before(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

/// The indices of the points `interpolate` reads at `t` (p1..p4, or the
/// exact match alone); empty when the result is not valid.
pub fn support(path: &(impl Path + ?Sized), i3: usize, t: f64, method: Method) -> core::ops::Range<usize> {
    if i3 < path.len() && path.at(i3).0 == t {
        return i3..i3 + 1;
    }
    if i3 == 0 || i3 == path.len() {
        return 0..0;
    }
    if method.needs_4_points() && (i3 + 1 == path.len() || i3 == 1) {
        return 0..0;
    }
    if method.reads_neighbours_only() {
        return i3 - 1..i3 + 1;
    }
    i3.saturating_sub(2)..(i3 + 2).min(path.len())
}

/// Why a path cannot be interpolated at `t`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Invalid {
    /// MRPT's `valid = false`: `t` before the first or after the last time,
    /// without the neighbours the method needs, or across a gap.
    NotValid,
}

/// MRPT `CPose3DInterpolator::interpolate(t, out, valid)` on `path`
/// (strictly increasing times): the exact pose at a stored time; else, with
/// the neighbours p2 < t < p3 (and p1, p4 for the 4-point methods), `method`
/// on them, unless a gap between the points it reads exceeds `max_dt`
/// (`max_dt` ≤ 0: no limit).
pub fn interpolate(path: &(impl Path + ?Sized), t: f64, method: Method, max_dt: f64) -> Result<Interpolated, Invalid> {
    interpolate_at(path, locate(path, t), t, method, max_dt)
}

/// [`interpolate`] with `i3 = locate(path, t)` already found.
#[inline(always)]
pub fn interpolate_at(
    path: &(impl Path + ?Sized),
    i3: usize,
    t: f64,
    method: Method,
    max_dt: f64,
) -> Result<Interpolated, Invalid> {
    if i3 < path.len() && path.at(i3).0 == t {
        return Ok(Interpolated::Angles(path.at(i3).1));
    }
    if i3 == 0 || i3 == path.len() {
        return Err(Invalid::NotValid);
    }
    let four = method.needs_4_points();
    if four && (i3 + 1 == path.len() || i3 == 1) {
        return Err(Invalid::NotValid);
    }
    // MRPT's placeholders for a missing p1 / p4: time 0, pose 0 (also
    // where the method reads the two neighbours alone).
    let zero: Stamped = (0.0, [0.0; 6]);
    let outer = !method.reads_neighbours_only();
    let p1 = if outer && i3 >= 2 { path.at(i3 - 2) } else { zero };
    let p2 = path.at(i3 - 1);
    let p3 = path.at(i3);
    let p4 = if outer && i3 + 1 < path.len() { path.at(i3 + 1) } else { zero };
    if max_dt > 0.0 {
        let gaps = if four { [p2.0 - p1.0, p3.0 - p2.0, p4.0 - p3.0] } else { [0.0, p3.0 - p2.0, 0.0] };
        if gaps.iter().any(|&g| g > max_dt) {
            return Err(Invalid::NotValid);
        }
    }
    // imSplineSlerp without a point beyond each neighbour: MRPT splines
    // through its placeholder (time 0, pose 0) or throws; here x, y, z are
    // linear on that segment (docs/deviations.md).
    let method =
        if method == Method::SplineSlerp && (i3 < 2 || i3 + 1 == path.len()) { Method::LinearSlerp } else { method };
    Ok(interpolate_points([&p1, &p2, &p3, &p4], t, method))
}

/// MRPT `CPoseInterpolatorBase<3>::impl_interpolation`: `method` at `t` on
/// the 4 points (the angles unwrapped first).
#[inline(always)]
fn interpolate_points(p: [&Stamped; 4], t: f64, method: Method) -> Interpolated {
    let ts = [p[0].0, p[1].0, p[2].0, p[3].0];
    let col = |k: usize| [p[0].1[k], p[1].1[k], p[2].1[k], p[3].1[k]];
    let (x, y, z) = (col(0), col(1), col(2));
    let (mut yaw, mut pitch, mut roll) = (col(3), col(4), col(5));
    // The slerp methods read the rotations only, which 2π steps keep;
    // imSpline unwraps each angle again in `Spline::at`.
    if !matches!(method, Method::LinearSlerp | Method::SplineSlerp | Method::Spline) {
        (yaw, pitch, roll) = (unwrap_2pi(yaw), unwrap_2pi(pitch), unwrap_2pi(roll));
    }
    let lin = |v: &[f64; 4], wrap| linear(t, ts[1], v[1], ts[2], v[2], wrap);
    let fit = |v: &[f64; 4], wrap| line_fit(t, &ts, v, wrap);
    // The spline and the SLERP are written out in their arms, not called
    // through closures: the compiler outlined those, and their arrays then
    // went through the stack.
    Interpolated::Angles(match method {
        Method::LinearSlerp | Method::SplineSlerp => {
            let ratio = (t - ts[1]) / (ts[2] - ts[1]);
            let (a, b) = Quaternion::from_ypr_pair([yaw[1], pitch[1], roll[1]], [yaw[2], pitch[2], roll[2]]);
            let q = slerp(&a, &b, ratio).unwrap_or(a);
            let xyz = if method == Method::LinearSlerp {
                [lin(&x, false), lin(&y, false), lin(&z, false)]
            } else {
                let s = Spline::new(t, &ts);
                [s.at(&x, false), s.at(&y, false), s.at(&z, false)]
            };
            return Interpolated::Slerped(xyz, q);
        }
        Method::Spline => {
            let s = Spline::new(t, &ts);
            [s.at(&x, false), s.at(&y, false), s.at(&z, false), s.at(&yaw, true), s.at(&pitch, true), s.at(&roll, true)]
        }
        Method::Linear2Neig => {
            [lin(&x, false), lin(&y, false), lin(&z, false), lin(&yaw, true), lin(&pitch, true), lin(&roll, true)]
        }
        Method::Linear4Neig => {
            [fit(&x, false), fit(&y, false), fit(&z, false), fit(&yaw, true), fit(&pitch, true), fit(&roll, true)]
        }
        Method::Ssllll => {
            let s = Spline::new(t, &ts);
            [s.at(&x, false), s.at(&y, false), fit(&z, false), fit(&yaw, true), fit(&pitch, true), fit(&roll, true)]
        }
        Method::Sslsll => {
            let s = Spline::new(t, &ts);
            [s.at(&x, false), s.at(&y, false), fit(&z, false), s.at(&yaw, true), fit(&pitch, true), fit(&roll, true)]
        }
    })
}

/// An interpolated pose: `[x y z yaw pitch roll]`, or x, y, z and the
/// rotation the slerp methods give (MRPT's angles are its `rpy`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Interpolated {
    Angles([f64; 6]),
    Slerped([f64; 3], Quaternion),
}

impl Interpolated {
    /// The pose, as MRPT's `CPose3D(TPose3D)` of the result.
    #[inline(always)]
    pub fn pose(&self) -> Pose3D {
        match *self {
            Interpolated::Angles([x, y, z, yaw, pitch, roll]) => Pose3D::from_xyz_ypr(x, y, z, yaw, pitch, roll),
            Interpolated::Slerped([x, y, z], q) => from_quaternion(&q, crate::Vec3::new(x, y, z)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::se3::Vec6;

    fn pose(v: [f64; 6]) -> Pose3D {
        Pose3D::from_xyz_ypr(v[0], v[1], v[2], v[3], v[4], v[5])
    }

    fn max_diff(a: &Pose3D, b: &Pose3D) -> f64 {
        (a.rot - b.rot).abs().max().max((a.t - b.t).abs().max())
    }

    #[test]
    fn geodesic_is_the_constant_twist_from_a_to_b() {
        let a = pose([1.0, -2.0, 0.5, 0.3, -1.2, 2.9]);
        let b = pose([-3.0, 0.7, 2.0, -2.5, 0.4, -0.1]);
        assert!(max_diff(&geodesic(&a, &b, 0.0), &a) < 1e-15);
        assert!(max_diff(&geodesic(&a, &b, 1.0), &b) < 1e-14);
        // log(a⁻¹·g(t)) = t·log(a⁻¹·b), and the rotation is SLERP's.
        let xi = se3::log(&b.inverse_compose(&a));
        let qa = a.as_quaternion(None);
        let qb = b.as_quaternion(None);
        for k in 1..10 {
            let t = k as f64 / 10.0;
            let g = geodesic(&a, &b, t);
            let d: Vec6 = se3::log(&g.inverse_compose(&a)) - xi * t;
            assert!(d.abs().max() < 1e-13, "{t}: {d}");
            let r = slerp(&qa, &qb, t).unwrap().rotation_matrix();
            assert!((r - g.rot).abs().max() < 1e-14, "{t}");
        }
    }

    #[test]
    fn slerp_ends_and_midpoint() {
        let a = Quaternion::from_ypr(0.3, -0.2, 1.0, None);
        let b = Quaternion::from_ypr(-2.0, 0.9, 0.1, None);
        let at = |t| slerp(&a, &b, t).unwrap();
        let close =
            |p: Quaternion, q: Quaternion| (p.r - q.r).abs().max((p.x - q.x).abs()).max((p.z - q.z).abs()) < 1e-15;
        assert!(close(at(0.0), a));
        let sign = if a.r * b.r + a.x * b.x + a.y * b.y + a.z * b.z < 0.0 { -1.0 } else { 1.0 };
        assert!(close(at(1.0), b.scaled(sign)));
        // The midpoint is halfway in angle: the rotation from a to it, twice, is from a to b.
        let m = at(0.5);
        let half = Quaternion::hamilton(&a.conj(), &m);
        let full = Quaternion::hamilton(&half, &half);
        let want = Quaternion::hamilton(&a.conj(), &b.scaled(sign));
        assert!(close(full, want));
        // Equal rotations (opposite signs) give q0.
        assert_eq!(slerp(&a, &a.scaled(-1.0), 0.4), Some(a));
        assert!(slerp(&Quaternion::new(0.0, 0.0, 0.0, 0.0), &a, 0.5).is_none());
    }

    #[test]
    fn interpolator_validity_as_mrpt() {
        let path: Vec<Stamped> = (0..5).map(|i| (i as f64, [i as f64, 0.0, 0.0, 0.0, 0.0, 0.0])).collect();
        let at = |t, m| interpolate(&path[..], t, m, 0.0);
        assert_eq!(at(2.0, Method::Spline), Ok(Interpolated::Angles(path[2].1)));
        assert_eq!(at(-0.5, Method::LinearSlerp), Err(Invalid::NotValid));
        assert_eq!(at(4.5, Method::LinearSlerp), Err(Invalid::NotValid));
        assert_eq!(at(0.5, Method::LinearSlerp).map(|p| p.pose().t.x), Ok(0.5));
        // The 4-point methods need a point beyond each neighbour.
        assert_eq!(at(0.5, Method::Spline), Err(Invalid::NotValid));
        assert_eq!(at(3.5, Method::Linear4Neig), Err(Invalid::NotValid));
        assert!((at(1.5, Method::Spline).unwrap().pose().t.x - 1.5).abs() < 1e-15);
        // A gap beyond max_dt.
        assert_eq!(interpolate(&path[..], 1.5, Method::LinearSlerp, 0.9), Err(Invalid::NotValid));
        assert!(interpolate(&path[..], 1.5, Method::LinearSlerp, 1.0).is_ok());
        // The search against a linear scan, times and stored times.
        for k in 0..=40 {
            let t = k as f64 / 8.0 - 0.5;
            assert_eq!(locate(&path[..], t), path.iter().position(|p| p.0 >= t).unwrap_or(path.len()), "{t}");
        }
    }

    #[test]
    fn locate_is_the_partition_point_on_any_spacing() {
        // Uniform, geometric (the interpolation guess far off) and clustered
        // stamps, each against the first index whose time is not below t.
        let mut s = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        // Uniform, jittered (the guess within the window of ±2), geometric
        // and clustered stamps.
        let spacings: [&dyn Fn(usize) -> f64; 4] =
            [&|i| i as f64, &|i| i as f64 + 0.4 * (i as f64 * 1.7).sin(), &|i| 1.05f64.powi(i as i32), &|i| {
                (i / 50) as f64 * 1e3 + (i % 50) as f64 * 1e-3
            }];
        for n in [1usize, 2, 3, 7, 100, 1000] {
            for f in spacings {
                let path: Vec<Stamped> = (0..n).map(|i| (f(i), [0.0; 6])).collect();
                let (lo, hi) = (path[0].0, path[n - 1].0);
                for _ in 0..500 {
                    let t = lo - 1.0 + (hi - lo + 2.0) * next();
                    assert_eq!(locate(&path[..], t), path.partition_point(|p| p.0 < t), "n {n} t {t}");
                }
                for p in &path {
                    assert_eq!(locate(&path[..], p.0), path.partition_point(|q| q.0 < p.0));
                }
            }
        }
        // Any order, NaN and infinite stamps: some index ≤ len, no panic.
        let wild: Vec<Stamped> =
            [3.0, f64::NAN, -1.0, f64::INFINITY, 2.0, f64::NEG_INFINITY, 0.5].iter().map(|&t| (t, [0.0; 6])).collect();
        for t in [-2.0, 0.0, 0.7, 2.5, 10.0] {
            assert!(locate(&wild[..], t) <= wild.len());
        }
    }
}
