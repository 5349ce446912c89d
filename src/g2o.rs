//! g2o's 3D pose-graph text format, for the §10 solver: `VERTEX_SE3:QUAT id
//! x y z qx qy qz qw`, `EDGE_SE3:QUAT i j x y z qx qy qz qw` followed by the 21
//! upper-triangular entries of the 6x6 information matrix (row by row), and
//! `FIX id`. A strict reader with line-numbered errors and a lossless writer.
//!
//! The information matrices are stored for rigid's residual
//! `r = log(Z⁻¹·Xᵢ⁻¹·Xⱼ)` in the (t, ω) order of [`crate::factors::between`].
//! g2o's error is `[t; q_v]`, the vector part of the error quaternion, which
//! is ω/2 to first order, so the reader scales the rotation rows and columns
//! by ½ (`Ω = S·Ω_g2o·S`, `S = diag(1, 1, 1, ½, ½, ½)`) and the writer undoes
//! it, exactly (powers of two). A graph's χ² in rigid and in g2o agree to
//! first order in the residuals.
//!
//! Memory grows with the text only: one vertex or edge per line, nothing
//! sized by a number read from the file.
#![forbid(unsafe_code)]

use crate::quaternion::Quaternion;
use crate::se3::Mat6;
use crate::text::{number_len, write_g17};
use crate::{Pose3D, Vec3};
use core::fmt::{self, Write};
use std::collections::HashMap;

/// A pose variable of the graph.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex {
    pub id: u64,
    pub pose: Pose3D,
}

/// A relative-pose measurement `Z ≈ Xᵢ⁻¹·Xⱼ` with its information matrix
/// (for rigid's residual; see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edge {
    pub from: u64,
    pub to: u64,
    pub measurement: Pose3D,
    pub information: Mat6,
}

/// The contents of a file: vertices and edges in file order, and the fixed ids.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PoseGraph {
    pub vertices: Vec<Vertex>,
    pub edges: Vec<Edge>,
    pub fixed: Vec<u64>,
}

/// What is wrong with a line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ReadErrorKind {
    /// A tag other than `VERTEX_SE3:QUAT`, `EDGE_SE3:QUAT` and `FIX`.
    UnknownTag(String),
    /// Too few or too many fields for the tag.
    FieldCount { expected: usize, found: usize },
    /// Field `field` (0-based, after the tag) is not an id (a decimal u64).
    BadId { field: usize },
    /// Field `field` is not a finite decimal number.
    BadNumber { field: usize },
    /// A quaternion of zero norm.
    ZeroQuaternion,
    /// An information matrix that is not positive semi-definite.
    NotPositiveSemiDefinite,
    /// A second vertex with an id already defined.
    DuplicateVertex(u64),
    /// An edge or `FIX` naming an id that no vertex defines.
    UnknownVertex(u64),
}

/// A malformed file: the 1-based line and what is wrong there.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ReadError {
    pub line: usize,
    pub kind: ReadErrorKind,
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}: ", self.line)?;
        match &self.kind {
            ReadErrorKind::UnknownTag(t) => write!(f, "unknown tag `{t}`"),
            ReadErrorKind::FieldCount { expected, found } => write!(f, "{found} fields, expected {expected}"),
            ReadErrorKind::BadId { field } => write!(f, "field {} is not an id", field + 1),
            ReadErrorKind::BadNumber { field } => write!(f, "field {} is not a finite number", field + 1),
            ReadErrorKind::ZeroQuaternion => f.write_str("the quaternion is zero"),
            ReadErrorKind::NotPositiveSemiDefinite => {
                f.write_str("the information matrix is not positive semi-definite")
            }
            ReadErrorKind::DuplicateVertex(id) => write!(f, "vertex {id} is defined twice"),
            ReadErrorKind::UnknownVertex(id) => write!(f, "no vertex {id}"),
        }
    }
}

const VERTEX: &str = "VERTEX_SE3:QUAT";
const EDGE: &str = "EDGE_SE3:QUAT";
const FIX: &str = "FIX";
/// The scale of the rotation rows and columns, g2o's q_v to rigid's ω.
const ROT_SCALE: f64 = 0.5;

fn number(field: &str, index: usize) -> Result<f64, ReadErrorKind> {
    let bad = ReadErrorKind::BadNumber { field: index };
    if number_len(field.as_bytes()) != field.len() {
        return Err(bad);
    }
    match field.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(bad),
    }
}

fn id(field: &str, index: usize) -> Result<u64, ReadErrorKind> {
    if field.is_empty() || !field.bytes().all(|b| b.is_ascii_digit()) {
        return Err(ReadErrorKind::BadId { field: index });
    }
    field.parse().map_err(|_| ReadErrorKind::BadId { field: index })
}

/// The pose of `x y z qx qy qz qw` (g2o's order, w last; any non-zero norm).
fn pose(v: &[f64; 7]) -> Result<Pose3D, ReadErrorKind> {
    let q = Quaternion::new(v[6], v[3], v[4], v[5]).normalize().ok_or(ReadErrorKind::ZeroQuaternion)?;
    Ok(Pose3D::from_rotation_translation(q.rotation_matrix(), Vec3::new(v[0], v[1], v[2])))
}

fn numbers<const N: usize>(fields: &[&str], first: usize) -> Result<[f64; N], ReadErrorKind> {
    let mut out = [0.0; N];
    for (k, slot) in out.iter_mut().enumerate() {
        *slot = number(fields[first + k], first + k)?;
    }
    Ok(out)
}

/// The information matrix of g2o's 21 upper-triangular entries, converted to
/// rigid's residual (`S·Ω·S`), checked positive semi-definite.
fn information(upper: &[f64; 21]) -> Result<Mat6, ReadErrorKind> {
    let mut m = Mat6::zeros();
    let mut k = 0;
    for r in 0..6 {
        for c in r..6 {
            let s = if r >= 3 { ROT_SCALE } else { 1.0 } * if c >= 3 { ROT_SCALE } else { 1.0 };
            m[(r, c)] = upper[k] * s;
            m[(c, r)] = upper[k] * s;
            k += 1;
        }
    }
    let eig = nalgebra::SymmetricEigen::new(m).eigenvalues;
    let (lo, hi) = (eig.min(), eig.abs().max());
    // False for a NaN eigenvalue (an overflow on the way).
    let psd = hi.is_finite() && lo >= -1e-12 * hi;
    if !psd {
        return Err(ReadErrorKind::NotPositiveSemiDefinite);
    }
    Ok(m)
}

/// Reads a g2o 3D pose graph. Blank lines and lines starting with `#` are
/// skipped; fields are separated by spaces or tabs. Every id an edge or
/// `FIX` names must be a vertex of the file (in any order).
pub fn read_g2o(text: &str) -> Result<PoseGraph, ReadError> {
    let mut g = PoseGraph::default();
    let mut index: HashMap<u64, usize> = HashMap::new();
    let mut refs: Vec<(usize, u64)> = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let at = |kind| ReadError { line: n + 1, kind };
        let fields: Vec<&str> = line.split_ascii_whitespace().collect();
        let Some((&tag, rest)) = fields.split_first() else { continue };
        if tag.starts_with('#') {
            continue;
        }
        let expect = |count: usize| {
            if rest.len() == count {
                Ok(())
            } else {
                Err(at(ReadErrorKind::FieldCount { expected: count, found: rest.len() }))
            }
        };
        match tag {
            VERTEX => {
                expect(8)?;
                let v = id(rest[0], 0).map_err(at)?;
                let p = pose(&numbers::<7>(rest, 1).map_err(at)?).map_err(at)?;
                if index.insert(v, g.vertices.len()).is_some() {
                    return Err(at(ReadErrorKind::DuplicateVertex(v)));
                }
                g.vertices.push(Vertex { id: v, pose: p });
            }
            EDGE => {
                expect(30)?;
                let (from, to) = (id(rest[0], 0).map_err(at)?, id(rest[1], 1).map_err(at)?);
                let z = pose(&numbers::<7>(rest, 2).map_err(at)?).map_err(at)?;
                let info = information(&numbers::<21>(rest, 9).map_err(at)?).map_err(at)?;
                refs.push((n + 1, from));
                refs.push((n + 1, to));
                g.edges.push(Edge { from, to, measurement: z, information: info });
            }
            FIX => {
                expect(1)?;
                let v = id(rest[0], 0).map_err(at)?;
                refs.push((n + 1, v));
                g.fixed.push(v);
            }
            other => return Err(at(ReadErrorKind::UnknownTag(other.chars().take(64).collect()))),
        }
    }
    if let Some(&(line, v)) = refs.iter().find(|(_, v)| !index.contains_key(v)) {
        return Err(ReadError { line, kind: ReadErrorKind::UnknownVertex(v) });
    }
    Ok(g)
}

fn write_pose(w: &mut impl Write, p: &Pose3D) -> fmt::Result {
    let q = Quaternion::from_rotation_matrix(&p.rot);
    for v in [p.t.x, p.t.y, p.t.z, q.x, q.y, q.z, q.r] {
        w.write_char(' ')?;
        write_g17(w, v)?;
    }
    Ok(())
}

/// Writes `g` in g2o's format, every number as `%.17g` (the information
/// converted back to g2o's error, exactly). The reader reads it back with
/// the same ids, the same information, and poses within a few ulp (through
/// the quaternion).
pub fn write_g2o(g: &PoseGraph, w: &mut impl Write) -> fmt::Result {
    for v in &g.vertices {
        write!(w, "{VERTEX} {}", v.id)?;
        write_pose(w, &v.pose)?;
        w.write_char('\n')?;
    }
    for e in &g.edges {
        write!(w, "{EDGE} {} {}", e.from, e.to)?;
        write_pose(w, &e.measurement)?;
        for r in 0..6 {
            for c in r..6 {
                let s = if r >= 3 { ROT_SCALE } else { 1.0 } * if c >= 3 { ROT_SCALE } else { 1.0 };
                w.write_char(' ')?;
                write_g17(w, e.information[(r, c)] / s)?;
            }
        }
        w.write_char('\n')?;
    }
    for v in &g.fixed {
        writeln!(w, "{FIX} {v}")?;
    }
    Ok(())
}
