//! The text format of the BAL problems (Agarwal, Snavely, Seitz, Szeliski,
//! "Bundle Adjustment in the Large", ECCV 2010), for bundle adjustment by
//! the §10 solver: a strict reader with line-numbered errors, a writer,
//! and the problem of a file.
//!
//! The file: `cameras points observations`; one line per observation,
//! `camera point x y` (pixels from the image centre, y up); then 9 numbers
//! per camera, `ω t f k1 k2` (ω the angle-axis rotation, world to camera:
//! a world point X is `P = R(ω)·X + t` in the camera's frame, which looks
//! down −z; [`crate::camera::Bundler`]); then 3 numbers per point. The
//! numbers after the observations may be split over lines in any way (the
//! published files put one per line).
//!
//! Memory grows with the text only: a count in the header sizes nothing.
#![forbid(unsafe_code)]

use super::{Mat2, Problem, ProblemError, Variable, Vector};
use crate::camera::Vec2;
use crate::text::{decimal_u64, finite_decimal, write_g17};
use crate::{Pose3D, Vec3, so3};
use core::fmt::{self, Write};

/// A camera as the file holds it: world to camera, and its intrinsics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// ω of `P = R(ω)·X + t`.
    pub rotation: Vec3,
    pub translation: Vec3,
    /// f, k1, k2 ([`crate::camera::Bundler`]).
    pub intrinsics: [f64; 3],
}

impl Camera {
    /// The camera's pose in the world, X = (R(ω), t)⁻¹: the pose variable
    /// of the solver's factor ([`super::factor::BundlerProjection`]).
    pub fn pose(&self) -> Pose3D {
        let r = so3::exp(&self.rotation);
        Pose3D::from_rotation_translation(r.transpose(), -(r.transpose() * self.translation))
    }

    /// The camera at pose `x` (the inverse of [`Camera::pose`]).
    pub fn with_pose(&self, x: &Pose3D) -> Camera {
        let r = x.rot.transpose();
        Camera { rotation: so3::log(&r), translation: -(r * x.t), intrinsics: self.intrinsics }
    }
}

/// A pixel of a point seen by a camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Observation {
    pub camera: usize,
    pub point: usize,
    pub pixel: Vec2,
}

/// The contents of a file.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BalProblem {
    pub cameras: Vec<Camera>,
    pub points: Vec<Vec3>,
    pub observations: Vec<Observation>,
}

/// What is wrong at a line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum BalErrorKind {
    /// Header field `field` (0-based) is not a count (a decimal integer).
    BadCount {
        field: usize,
    },
    /// The counts' numbers of camera and point values overflow.
    TooLarge,
    /// An observation's field `field` is not an index.
    BadIndex {
        field: usize,
    },
    /// An observation names a camera or a point beyond the header's count.
    CameraOutOfRange(u64),
    PointOutOfRange(u64),
    /// Field `field` of an observation line, or the value there, is not a
    /// finite decimal number.
    BadNumber {
        field: usize,
    },
    /// An observation line with another number of fields than 4.
    FieldCount {
        found: usize,
    },
    /// The text ends before the values the header announces.
    Truncated {
        expected: usize,
        found: usize,
    },
    /// Text after the last value.
    TrailingData,
    /// A camera or a point in no observation (nothing would hold it).
    UnobservedCamera(usize),
    UnobservedPoint(usize),
}

/// A malformed file: the 1-based line and what is wrong there.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BalError {
    pub line: usize,
    pub kind: BalErrorKind,
}

impl fmt::Display for BalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}: ", self.line)?;
        match &self.kind {
            BalErrorKind::BadCount { field } => write!(f, "header field {} is not a count", field + 1),
            BalErrorKind::TooLarge => f.write_str("the counts are too large"),
            BalErrorKind::BadIndex { field } => write!(f, "field {} is not an index", field + 1),
            BalErrorKind::CameraOutOfRange(c) => write!(f, "camera {c} is beyond the header's count"),
            BalErrorKind::PointOutOfRange(p) => write!(f, "point {p} is beyond the header's count"),
            BalErrorKind::BadNumber { field } => write!(f, "field {} is not a finite number", field + 1),
            BalErrorKind::FieldCount { found } => write!(f, "{found} fields, expected 4"),
            BalErrorKind::Truncated { expected, found } => {
                write!(f, "the file ends after {found} of the {expected} camera and point values")
            }
            BalErrorKind::TrailingData => f.write_str("text after the last value"),
            BalErrorKind::UnobservedCamera(c) => write!(f, "camera {c} is in no observation"),
            BalErrorKind::UnobservedPoint(p) => write!(f, "point {p} is in no observation"),
        }
    }
}

fn index(field: &str, at: usize) -> Result<u64, BalErrorKind> {
    decimal_u64(field).ok_or(BalErrorKind::BadIndex { field: at })
}

fn number(field: &str, at: usize) -> Result<f64, BalErrorKind> {
    finite_decimal(field).ok_or(BalErrorKind::BadNumber { field: at })
}

/// Reads a BAL file. Blank lines are skipped; fields are separated by
/// spaces or tabs. Every camera and every point must be in an observation
/// (else the error names the first that is not, at the header's line).
pub fn read_bal(text: &str) -> Result<BalProblem, BalError> {
    let mut lines = text.lines().enumerate().map(|(n, l)| (n + 1, l)).filter(|(_, l)| !l.trim().is_empty());
    let err = |line, kind| BalError { line, kind };
    let (line, header) = lines.next().ok_or(err(1, BalErrorKind::BadCount { field: 0 }))?;
    let fields: Vec<&str> = header.split_ascii_whitespace().take(4).collect();
    if fields.len() != 3 {
        return Err(err(line, BalErrorKind::BadCount { field: fields.len().min(3) }));
    }
    let count = |k: usize| -> Result<u64, BalError> {
        index(fields[k], k).map_err(|_| err(line, BalErrorKind::BadCount { field: k }))
    };
    let (n_cameras, n_points, n_observations) = (count(0)?, count(1)?, count(2)?);
    let values = n_cameras
        .checked_mul(9)
        .and_then(|c| n_points.checked_mul(3).and_then(|p| c.checked_add(p)))
        .and_then(|v| usize::try_from(v).ok())
        .ok_or(err(line, BalErrorKind::TooLarge))?;
    let mut b = BalProblem::default();
    let mut last = line;
    for _ in 0..n_observations {
        let Some((line, text)) = lines.next() else {
            return Err(err(last, BalErrorKind::Truncated { expected: values, found: 0 }));
        };
        last = line;
        let at = |kind| err(line, kind);
        let mut f = [""; 4];
        let mut found = 0;
        for field in text.split_ascii_whitespace() {
            if let Some(slot) = f.get_mut(found) {
                *slot = field;
            }
            found += 1;
        }
        if found != 4 {
            return Err(at(BalErrorKind::FieldCount { found }));
        }
        let camera = index(f[0], 0).map_err(at)?;
        let point = index(f[1], 1).map_err(at)?;
        if camera >= n_cameras {
            return Err(at(BalErrorKind::CameraOutOfRange(camera)));
        }
        if point >= n_points {
            return Err(at(BalErrorKind::PointOutOfRange(point)));
        }
        let pixel = Vec2::new(number(f[2], 2).map_err(at)?, number(f[3], 3).map_err(at)?);
        // Both below counts that fit a usize (`values` does).
        b.observations.push(Observation { camera: camera as usize, point: point as usize, pixel });
    }
    // The camera and point values, one token at a time.
    let mut v = Values { lines, tokens: None, last, read: 0, expected: values };
    for _ in 0..n_cameras {
        let mut c = [0.0; 9];
        for slot in &mut c {
            *slot = v.next()?;
        }
        b.cameras.push(Camera {
            rotation: Vec3::new(c[0], c[1], c[2]),
            translation: Vec3::new(c[3], c[4], c[5]),
            intrinsics: [c[6], c[7], c[8]],
        });
    }
    for _ in 0..n_points {
        b.points.push(Vec3::new(v.next()?, v.next()?, v.next()?));
    }
    if let Some((line, _)) = v.token() {
        return Err(err(line, BalErrorKind::TrailingData));
    }
    let (mut cameras, mut points) = (vec![false; b.cameras.len()], vec![false; b.points.len()]);
    for o in &b.observations {
        cameras[o.camera] = true;
        points[o.point] = true;
    }
    if let Some(c) = cameras.iter().position(|&seen| !seen) {
        return Err(err(line, BalErrorKind::UnobservedCamera(c)));
    }
    if let Some(p) = points.iter().position(|&seen| !seen) {
        return Err(err(line, BalErrorKind::UnobservedPoint(p)));
    }
    Ok(b)
}

/// The whitespace-separated tokens of the lines after the observations.
struct Values<'a, I: Iterator<Item = (usize, &'a str)>> {
    lines: I,
    tokens: Option<(usize, core::str::SplitAsciiWhitespace<'a>)>,
    last: usize,
    read: usize,
    expected: usize,
}

impl<'a, I: Iterator<Item = (usize, &'a str)>> Values<'a, I> {
    /// The next token and its line.
    fn token(&mut self) -> Option<(usize, &'a str)> {
        loop {
            if let Some((line, it)) = self.tokens.as_mut()
                && let Some(t) = it.next()
            {
                return Some((*line, t));
            }
            let (line, text) = self.lines.next()?;
            self.last = line;
            self.tokens = Some((line, text.split_ascii_whitespace()));
        }
    }

    /// The next value.
    fn next(&mut self) -> Result<f64, BalError> {
        let Some((line, t)) = self.token() else {
            return Err(BalError {
                line: self.last,
                kind: BalErrorKind::Truncated { expected: self.expected, found: self.read },
            });
        };
        self.read += 1;
        number(t, 0).map_err(|_| BalError { line, kind: BalErrorKind::BadNumber { field: 0 } })
    }
}

/// Writes `b` in the BAL format, every number as `%.17g`, the values one
/// per line as the published files do; [`read_bal`] reads it back exactly.
pub fn write_bal(b: &BalProblem, w: &mut impl Write) -> fmt::Result {
    writeln!(w, "{} {} {}", b.cameras.len(), b.points.len(), b.observations.len())?;
    for o in &b.observations {
        write!(w, "{} {} ", o.camera, o.point)?;
        write_g17(w, o.pixel.x)?;
        w.write_char(' ')?;
        write_g17(w, o.pixel.y)?;
        w.write_char('\n')?;
    }
    fn line(w: &mut impl Write, v: f64) -> fmt::Result {
        write_g17(w, v)?;
        w.write_char('\n')
    }
    for c in &b.cameras {
        for v in c.rotation.iter().chain(c.translation.iter()).chain(c.intrinsics.iter()) {
            line(w, *v)?;
        }
    }
    for p in &b.points {
        for v in p.iter() {
            line(w, *v)?;
        }
    }
    Ok(())
}

/// Where the variables of [`problem`] are: the points first, then per
/// camera its pose and its intrinsics (one shared vector after the poses,
/// or one per camera). Points first keep each point's blocks of H in its
/// own columns, together, for the Schur complement to read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Variables {
    pub cameras: usize,
    pub points: usize,
    pub shared_intrinsics: bool,
}

impl Variables {
    pub fn pose(&self, camera: usize) -> usize {
        self.points + if self.shared_intrinsics { camera } else { 2 * camera }
    }

    pub fn intrinsics(&self, camera: usize) -> usize {
        self.points + if self.shared_intrinsics { self.cameras } else { 2 * camera + 1 }
    }

    pub fn point(&self, point: usize) -> usize {
        point
    }
}

/// The bundle adjustment of `b` ([`Variables`]): per camera its pose (the camera in the
/// world, [`Camera::pose`]) and its intrinsics `[f, k1, k2]` (or, with
/// `shared_intrinsics`, camera 0's for all), per point a point, per
/// observation a [`super::factor::BundlerProjection`] of information I, so
/// that the cost is BAL's ½Σ‖r‖². Camera 0's pose is fixed: the cost does
/// not change under a similarity of the whole scene, and fixing a pose
/// takes 6 of those 7 freedoms without changing the minimum (the scale
/// stays free; the damping holds it).
pub fn problem(b: &BalProblem, shared_intrinsics: bool) -> Result<(Problem, Variables), ProblemError> {
    let vars = Variables { cameras: b.cameras.len(), points: b.points.len(), shared_intrinsics };
    let mut p = Problem::new();
    let n_intrinsics = if shared_intrinsics { usize::from(!b.cameras.is_empty()) } else { b.cameras.len() };
    p.reserve(b.points.len() + b.cameras.len() + n_intrinsics, b.observations.len());
    for x in &b.points {
        p.add_point(x, false)?;
    }
    let intrinsics = |c: &Camera| Vector::new(&c.intrinsics).map(Variable::Vector).ok_or(ProblemError::InvalidOption);
    for (k, c) in b.cameras.iter().enumerate() {
        p.add_pose(&c.pose(), k == 0)?;
        if !shared_intrinsics {
            p.add_variable(&intrinsics(c)?, false)?;
        }
    }
    if shared_intrinsics && let Some(c) = b.cameras.first() {
        p.add_variable(&intrinsics(c)?, false)?;
    }
    for o in &b.observations {
        p.add_bundler_projection(
            vars.pose(o.camera),
            vars.point(o.point),
            vars.intrinsics(o.camera),
            &o.pixel,
            &Mat2::identity(),
        )?;
    }
    Ok((p, vars))
}

/// `b` with the cameras and points of `p` (a [`problem`] of it).
pub fn update(b: &mut BalProblem, p: &Problem, vars: &Variables) {
    for (k, c) in b.cameras.iter_mut().enumerate() {
        if let Some(Variable::Pose(x)) = p.variable(vars.pose(k)) {
            *c = c.with_pose(x);
        }
        if let Some(Variable::Vector(v)) = p.variable(vars.intrinsics(k)) {
            c.intrinsics.copy_from_slice(v.as_slice());
        }
    }
    for (k, x) in b.points.iter_mut().enumerate() {
        if let Some(Variable::Point(v)) = p.variable(vars.point(k)) {
            *x = *v;
        }
    }
}

/// The BAL file of a problem whose factors are all Bundler projections
/// ([`super::factor::BundlerProjection`]): the cameras are its pose
/// variables in order, each with the intrinsics of its observations, the
/// points its point variables in order, the observations its factors.
/// None when another factor kind or variable is there, when a camera's
/// observations use two intrinsics vectors, or when a camera has none.
pub fn from_problem(p: &Problem) -> Option<BalProblem> {
    use super::factor::BundlerProjection;
    let n = p.variable_count();
    if p.factors_of::<BundlerProjection>().count() != p.factor_count() {
        return None;
    }
    let (mut camera, mut point) = (vec![usize::MAX; n], vec![usize::MAX; n]);
    let mut b = BalProblem::default();
    let mut poses = Vec::new();
    for k in 0..n {
        match p.variable(k)? {
            Variable::Pose(x) => {
                camera[k] = poses.len();
                poses.push(*x);
            }
            Variable::Point(x) => {
                point[k] = b.points.len();
                b.points.push(*x);
            }
            Variable::Vector(_) => {}
        }
    }
    let mut intrinsics: Vec<Option<usize>> = vec![None; poses.len()];
    for (f, _) in p.factors_of::<BundlerProjection>() {
        let c = camera[f.pose];
        match intrinsics[c] {
            None => intrinsics[c] = Some(f.intrinsics),
            Some(k) if k != f.intrinsics => return None,
            Some(_) => {}
        }
        b.observations.push(Observation { camera: c, point: point[f.point], pixel: f.z });
    }
    // Every vector variable is some camera's intrinsics.
    let used = |k: usize| intrinsics.contains(&Some(k));
    if (0..n).any(|k| matches!(p.variable(k), Some(Variable::Vector(_))) && !used(k)) {
        return None;
    }
    for (x, k) in poses.iter().zip(&intrinsics) {
        let Some(Variable::Vector(v)) = p.variable((*k)?) else { return None };
        let none = Camera { rotation: Vec3::zeros(), translation: Vec3::zeros(), intrinsics: [0.0; 3] };
        let mut c = none.with_pose(x);
        c.intrinsics.copy_from_slice(v.as_slice());
        b.cameras.push(c);
    }
    Some(b)
}
