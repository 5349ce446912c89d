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
/// the unit quaternions `q0/‖q0‖`, `q1/‖q1‖`. The half angle is
/// `2·atan2(‖q0 − q1‖, ‖q0 + q1‖)` (accurate at every angle, where MRPT's
/// `acos` is not, and MRPT switches to an unnormalized linear blend below
/// 0.001 rad); the weights `sin((1−t)h)/sin h`, `sin(t h)/sin h`. Equal
/// rotations give `q0`. `None` for a zero quaternion.
pub fn slerp(q0: &Quaternion, q1: &Quaternion, t: f64) -> Option<Quaternion> {
    let a = q0.unit()?;
    let mut b = q1.unit()?;
    let dot = a.r * b.r + a.x * b.x + a.y * b.y + a.z * b.z;
    if dot < 0.0 {
        b = b.scaled(-1.0);
    }
    let diff = Quaternion::new(a.r - b.r, a.x - b.x, a.y - b.y, a.z - b.z).norm();
    let sum = Quaternion::new(a.r + b.r, a.x + b.x, a.y + b.y, a.z + b.z).norm();
    let h = 2.0 * diff.atan2(sum);
    if h == 0.0 {
        return Some(a);
    }
    let s = h.sin();
    let (wa, wb) = (((1.0 - t) * h).sin() / s, (t * h).sin() / s);
    Some(Quaternion::new(wa * a.r + wb * b.r, wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z))
}

/// MRPT `slerp(TPose3D p0, TPose3D p1, t, p)` on `[x y z yaw pitch roll]`:
/// the translation `(1−t)·t0 + t·t1`, the rotation by [`slerp`] of the
/// poses' quaternions (eq. 2.3–2.6), its angles by [`Quaternion::rpy`].
pub fn slerp_pose(p0: &[f64; 6], p1: &[f64; 6], t: f64) -> [f64; 6] {
    let [yaw, pitch, roll] = slerp_ypr(p0, p1, t);
    // Between the two ends: a sum that rounds past ±DBL_MAX is ±DBL_MAX.
    let lerp = |i: usize| {
        let v = (1.0 - t) * p0[i] + t * p1[i];
        if v.is_infinite() { f64::MAX.copysign(v) } else { v }
    };
    [lerp(0), lerp(1), lerp(2), yaw, pitch, roll]
}

/// MRPT `slerp_ypr`: the angles of [`slerp_pose`] (MRPT sets x, y, z to 0).
pub fn slerp_ypr(p0: &[f64; 6], p1: &[f64; 6], t: f64) -> [f64; 3] {
    let q0 = Quaternion::from_ypr(p0[3], p0[4], p0[5], None);
    let q1 = Quaternion::from_ypr(p1[3], p1[4], p1[5], None);
    // Unit quaternions from angles: never zero.
    slerp(&q0, &q1, t).unwrap_or(q0).rpy()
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
}

/// MRPT `unwrap2PiSequence`: each angle wrapped to [−π, π), then moved by
/// one 2π towards the one before it when they are more than π apart.
fn unwrap_2pi(v: &mut [f64; 4]) {
    for i in 0..4 {
        v[i] = wrap_to_pi(v[i]);
        if i > 0 {
            let d = v[i] - v[i - 1];
            if d > PI {
                v[i] -= 2.0 * PI;
            }
            if d < -PI {
                v[i] += 2.0 * PI;
            }
        }
    }
}

/// MRPT `interpolate2points(t, x0, y0, x1, y1, wrap2pi)`.
fn linear(t: f64, x0: f64, y0: f64, x1: f64, y1: f64, wrap: bool) -> f64 {
    let r = y0 + (y1 - y0) * (t - x0) / (x1 - x0);
    if wrap { wrap_to_pi(r) } else { r }
}

/// MRPT `spline(t, x, y, wrap2pi)`: the natural cubic spline through the 4
/// points, on the segment that holds `t`.
fn spline(t: f64, x: &[f64; 4], y: &[f64; 4], wrap: bool) -> f64 {
    let h = [x[1] - x[0], x[2] - x[1], x[3] - x[2]];
    let k = 1.0 / (4.0 * h[0] * h[1] + 4.0 * h[0] * h[2] + 3.0 * h[1] * h[1] + 4.0 * h[1] * h[2]);
    let (a11, a12, a22) = (2.0 * (h[1] + h[2]) * k, -h[1] * k, 2.0 * (h[0] + h[1]) * k);
    let mut y = *y;
    if wrap {
        for v in y.iter_mut() {
            *v = wrap_to_pi(*v);
        }
        for i in 1..4 {
            let d = y[i] - y[i - 1];
            if d > PI {
                y[i] -= 2.0 * PI;
            } else if d < -PI {
                y[i] += 2.0 * PI;
            }
        }
    }
    let b1 = (y[2] - y[1]) / h[1] - (y[1] - y[0]) / h[0];
    let b2 = (y[3] - y[2]) / h[2] - (y[2] - y[1]) / h[1];
    let z = [0.0, 6.0 * (a11 * b1 + a12 * b2), 6.0 * (a12 * b1 + a22 * b2), 0.0];
    let seg = |i: usize| {
        (z[i + 1] * (t - x[i]).powi(3) + z[i] * (x[i + 1] - t).powi(3)) / (6.0 * h[i])
            + (y[i + 1] / h[i] - h[i] / 6.0 * z[i + 1]) * (t - x[i])
            + (y[i] / h[i] - h[i] / 6.0 * z[i]) * (x[i + 1] - t)
    };
    let r = if t < x[1] {
        seg(0)
    } else if t < x[2] {
        seg(1)
    } else {
        seg(2)
    };
    if wrap { wrap_to_pi(r) } else { r }
}

/// MRPT `leastSquareLinearFit<…, 4>(t, x, y, wrap2pi)`: the least-squares
/// line through the 4 points, at `t` (abscissae from their minimum).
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

/// The first index whose time is not below `t` (binary search).
fn lower_bound(path: &(impl Path + ?Sized), t: f64) -> usize {
    let (mut lo, mut hi) = (0, path.len());
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        if path.at(mid).0 < t {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    lo
}

/// The indices of the points `interpolate` reads at `t` (p1..p4, or the
/// exact match alone); empty when the result is not valid.
pub fn support(path: &(impl Path + ?Sized), t: f64, method: Method) -> core::ops::Range<usize> {
    let i3 = lower_bound(path, t);
    if i3 < path.len() && path.at(i3).0 == t {
        return i3..i3 + 1;
    }
    if i3 == 0 || i3 == path.len() {
        return 0..0;
    }
    if method.needs_4_points() && (i3 + 1 == path.len() || i3 == 1) {
        return 0..0;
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
pub fn interpolate(path: &(impl Path + ?Sized), t: f64, method: Method, max_dt: f64) -> Result<[f64; 6], Invalid> {
    let i3 = lower_bound(path, t);
    if i3 < path.len() && path.at(i3).0 == t {
        return Ok(path.at(i3).1);
    }
    if i3 == 0 || i3 == path.len() {
        return Err(Invalid::NotValid);
    }
    let four = method.needs_4_points();
    if four && (i3 + 1 == path.len() || i3 == 1) {
        return Err(Invalid::NotValid);
    }
    // MRPT's placeholders for a missing p1 / p4: time 0, pose 0.
    let zero: Stamped = (0.0, [0.0; 6]);
    let p1 = if i3 >= 2 { path.at(i3 - 2) } else { zero };
    let p2 = path.at(i3 - 1);
    let p3 = path.at(i3);
    let p4 = if i3 + 1 < path.len() { path.at(i3 + 1) } else { zero };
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
fn interpolate_points(p: [&Stamped; 4], t: f64, method: Method) -> [f64; 6] {
    let ts = [p[0].0, p[1].0, p[2].0, p[3].0];
    let col = |k: usize| [p[0].1[k], p[1].1[k], p[2].1[k], p[3].1[k]];
    let (x, y, z) = (col(0), col(1), col(2));
    let (mut yaw, mut pitch, mut roll) = (col(3), col(4), col(5));
    unwrap_2pi(&mut yaw);
    unwrap_2pi(&mut pitch);
    unwrap_2pi(&mut roll);
    let lin = |v: &[f64; 4], wrap| linear(t, ts[1], v[1], ts[2], v[2], wrap);
    let spl = |v: &[f64; 4], wrap| spline(t, &ts, v, wrap);
    let fit = |v: &[f64; 4], wrap| line_fit(t, &ts, v, wrap);
    let slerp_angles = || {
        let ratio = (t - ts[1]) / (ts[2] - ts[1]);
        let a = [0.0, 0.0, 0.0, yaw[1], pitch[1], roll[1]];
        let b = [0.0, 0.0, 0.0, yaw[2], pitch[2], roll[2]];
        slerp_ypr(&a, &b, ratio)
    };
    match method {
        Method::Spline => {
            [spl(&x, false), spl(&y, false), spl(&z, false), spl(&yaw, true), spl(&pitch, true), spl(&roll, true)]
        }
        Method::Linear2Neig => {
            [lin(&x, false), lin(&y, false), lin(&z, false), lin(&yaw, true), lin(&pitch, true), lin(&roll, true)]
        }
        Method::Linear4Neig => {
            [fit(&x, false), fit(&y, false), fit(&z, false), fit(&yaw, true), fit(&pitch, true), fit(&roll, true)]
        }
        Method::Ssllll => {
            [spl(&x, false), spl(&y, false), fit(&z, false), fit(&yaw, true), fit(&pitch, true), fit(&roll, true)]
        }
        Method::Sslsll => {
            [spl(&x, false), spl(&y, false), fit(&z, false), spl(&yaw, true), fit(&pitch, true), fit(&roll, true)]
        }
        Method::LinearSlerp => {
            let [a, b, c] = slerp_angles();
            [lin(&x, false), lin(&y, false), lin(&z, false), a, b, c]
        }
        Method::SplineSlerp => {
            let [a, b, c] = slerp_angles();
            [spl(&x, false), spl(&y, false), spl(&z, false), a, b, c]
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
        assert_eq!(at(2.0, Method::Spline), Ok(path[2].1));
        assert_eq!(at(-0.5, Method::LinearSlerp), Err(Invalid::NotValid));
        assert_eq!(at(4.5, Method::LinearSlerp), Err(Invalid::NotValid));
        assert_eq!(at(0.5, Method::LinearSlerp).map(|p| p[0]), Ok(0.5));
        // The 4-point methods need a point beyond each neighbour.
        assert_eq!(at(0.5, Method::Spline), Err(Invalid::NotValid));
        assert_eq!(at(3.5, Method::Linear4Neig), Err(Invalid::NotValid));
        assert!((at(1.5, Method::Spline).unwrap()[0] - 1.5).abs() < 1e-15);
        // A gap beyond max_dt.
        assert_eq!(interpolate(&path[..], 1.5, Method::LinearSlerp, 0.9), Err(Invalid::NotValid));
        assert!(interpolate(&path[..], 1.5, Method::LinearSlerp, 1.0).is_ok());
    }
}
