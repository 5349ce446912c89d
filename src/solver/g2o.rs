//! The 3D pose-graph text formats of g2o and TORO, for the §10 solver. A
//! strict reader with line-numbered errors and a lossless writer for each.
//!
//! g2o: `VERTEX_SE3:QUAT id x y z qx qy qz qw`, `EDGE_SE3:QUAT i j x y z qx
//! qy qz qw` followed by the 21 upper-triangular entries of the 6x6
//! information matrix (row by row), `FIX id`, and pose priors as g2o writes
//! them: `EDGE_SE3_PRIOR id param x y z qx qy qz qw` and 21 entries, `param`
//! a `PARAMS_SE3OFFSET param x y z qx qy qz qw` line before it whose offset
//! is the identity (a prior on `X·offset` with another offset is refused).
//!
//! TORO: `VERTEX3 id x y z roll pitch yaw` and `EDGE3 i j x y z roll pitch
//! yaw` followed by 21 upper-triangular entries. The order of those entries
//! is read two ways: over (x, y, z, roll, pitch, yaw), translation first, as
//! MRPT reads them ([`InfoOrder::TranslationFirst`], the default here), or
//! over (roll, pitch, yaw, x, y, z), rotation first, as GTSAM reads them
//! ([`InfoOrder::RotationFirst`]). Roll, pitch and yaw increments are ω's x,
//! y and z to first order, so the matrix is used as rigid's (t, ω)
//! information unscaled. TORO has no `FIX`: nothing is fixed.
//!
//! A file without vertex lines gets its initial estimate by composing the
//! edges' measurements along a breadth-first spanning tree from the least
//! id (the odometry, for a file whose edges k → k+1 come first), each
//! further component from its own least id at the identity.
//!
//! The information matrices are stored for rigid's residual
//! `r = log(Z⁻¹·Xᵢ⁻¹·Xⱼ)` in the (t, ω) order of [`crate::factors::between`].
//! What a g2o file's rotation block is for is not in the file, and the
//! field reads it two ways ([`Information`]): on the rotation's log ω, as
//! GTSAM's `readG2o`, Ceres's `pose_graph_3d` and SE-Sync read the public
//! benchmark files, used as is; or on g2o's own error `[t; q_v]`, the
//! vector part of the error quaternion, which is ω/2 to first order, so the
//! rotation rows and columns are scaled by ½ (`Ω = S·Ω_g2o·S`,
//! `S = diag(1, 1, 1, ½, ½, ½)`) and the writer undoes it, exactly (powers of
//! two): then a graph's χ² in rigid and in g2o agree to first order.
//!
//! Memory grows with the text only: one vertex or edge per line, nothing
//! sized by a number read from the file.
#![forbid(unsafe_code)]

use crate::quaternion::Quaternion;
use crate::se3::Mat6;
use crate::text::{decimal_u64, finite_decimal, write_g17};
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

/// A pose prior `Z ≈ X` with its information matrix (for rigid's residual
/// `log(Z⁻¹·X)`; converted as the edges' are).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Prior {
    pub id: u64,
    pub measurement: Pose3D,
    pub information: Mat6,
}

/// The contents of a file: vertices, edges and priors in file order, and the fixed ids.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PoseGraph {
    pub vertices: Vec<Vertex>,
    pub edges: Vec<Edge>,
    pub fixed: Vec<u64>,
    pub priors: Vec<Prior>,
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
    /// An edge from a vertex to itself.
    SelfLoop(u64),
    /// A prior naming a `PARAMS_SE3OFFSET` id no earlier line defines.
    UnknownParameter(u64),
    /// A prior through an offset that is not the identity.
    OffsetNotIdentity(u64),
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
            ReadErrorKind::SelfLoop(id) => write!(f, "an edge joins vertex {id} to itself"),
            ReadErrorKind::UnknownParameter(id) => write!(f, "no PARAMS_SE3OFFSET {id} before this prior"),
            ReadErrorKind::OffsetNotIdentity(id) => {
                write!(f, "the prior's offset {id} is not the identity (only identity offsets are read)")
            }
        }
    }
}

const VERTEX: &str = "VERTEX_SE3:QUAT";
const EDGE: &str = "EDGE_SE3:QUAT";
const FIX: &str = "FIX";
const PRIOR: &str = "EDGE_SE3_PRIOR";
const OFFSET: &str = "PARAMS_SE3OFFSET";
/// The most fields after the tag of any line (g2o's edge).
const MAX_FIELDS: usize = 30;
/// What the rotation block of a g2o file's information is for (see the
/// module documentation).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Information {
    /// On the rotation's log ω: GTSAM's, Ceres's and SE-Sync's reading of
    /// the public benchmark files. Used unscaled.
    #[default]
    Log,
    /// On g2o's error `[t; q_v]`, q_v ≈ ω/2: files that g2o itself wrote.
    /// Read as `S·Ω·S`, `S = diag(1, 1, 1, ½, ½, ½)`.
    QuaternionVector,
}

impl Information {
    /// The factor of entry (r, c) from the file's matrix to rigid's.
    fn scale(self, r: usize, c: usize) -> f64 {
        let s = |k: usize| if k >= 3 && self == Information::QuaternionVector { 0.5 } else { 1.0 };
        s(r) * s(c)
    }
}

fn number(field: &str, index: usize) -> Result<f64, ReadErrorKind> {
    finite_decimal(field).ok_or(ReadErrorKind::BadNumber { field: index })
}

fn id(field: &str, index: usize) -> Result<u64, ReadErrorKind> {
    decimal_u64(field).ok_or(ReadErrorKind::BadId { field: index })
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
/// rigid's residual as `info` says, checked positive semi-definite.
fn information(upper: &[f64; 21], info: Information) -> Result<Mat6, ReadErrorKind> {
    let mut m = Mat6::zeros();
    let mut k = 0;
    for r in 0..6 {
        for c in r..6 {
            let s = info.scale(r, c);
            m[(r, c)] = upper[k] * s;
            m[(c, r)] = upper[k] * s;
            k += 1;
        }
    }
    check_psd(m)
}

fn check_psd(m: Mat6) -> Result<Mat6, ReadErrorKind> {
    crate::gaussian::check_information(&m).map(|()| m).map_err(|_| ReadErrorKind::NotPositiveSemiDefinite)
}

/// Which TORO reading of the 21 information entries (see the module
/// documentation).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum InfoOrder {
    /// Over (x, y, z, roll, pitch, yaw): MRPT's reading.
    #[default]
    TranslationFirst,
    /// Over (roll, pitch, yaw, x, y, z): GTSAM's reading.
    RotationFirst,
}

const TORO_VERTEX: &str = "VERTEX3";
const TORO_EDGE: &str = "EDGE3";

/// The file formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    G2o(Information),
    Toro(InfoOrder),
}

/// The index in TORO's 21 entries of rigid's (r, c), r ≤ c, in `order`.
fn toro_entry(order: InfoOrder, r: usize, c: usize) -> usize {
    let map = |k: usize| match order {
        InfoOrder::TranslationFirst => k,
        InfoOrder::RotationFirst => (k + 3) % 6,
    };
    let (a, b) = (map(r).min(map(c)), map(r).max(map(c)));
    a * 6 - a * (a + 1) / 2 + b
}

/// The pose of `x y z roll pitch yaw`.
fn toro_pose(v: &[f64; 6]) -> Pose3D {
    Pose3D::from_xyz_ypr(v[0], v[1], v[2], v[5], v[4], v[3])
}

fn read(text: &str, format: Format) -> Result<PoseGraph, ReadError> {
    let (vertex_tag, edge_tag) = match format {
        Format::G2o(_) => (VERTEX, EDGE),
        Format::Toro(_) => (TORO_VERTEX, TORO_EDGE),
    };
    let (pose_len, edge_len) = match format {
        Format::G2o(_) => (7, 30),
        Format::Toro(_) => (6, 29),
    };
    let parse_pose = |rest: &[&str], first: usize| -> Result<Pose3D, ReadErrorKind> {
        match format {
            Format::G2o(_) => pose(&numbers::<7>(rest, first)?),
            Format::Toro(_) => Ok(toro_pose(&numbers::<6>(rest, first)?)),
        }
    };
    let mut g = PoseGraph::default();
    let mut index: HashMap<u64, usize> = HashMap::new();
    let mut refs: Vec<(usize, u64)> = Vec::new();
    // PARAMS_SE3OFFSET id → whether its offset is the identity.
    let mut offsets: HashMap<u64, bool> = HashMap::new();
    for (n, line) in text.lines().enumerate() {
        let at = |kind| ReadError { line: n + 1, kind };
        // At most MAX_FIELDS fields are kept; the rest are only counted.
        let mut split = line.split_ascii_whitespace();
        let Some(tag) = split.next() else { continue };
        if tag.starts_with('#') {
            continue;
        }
        let mut kept = [""; MAX_FIELDS];
        let mut count = 0;
        for field in split {
            if let Some(slot) = kept.get_mut(count) {
                *slot = field;
            }
            count += 1;
        }
        let rest = &kept[..count.min(MAX_FIELDS)];
        let expect = |expected: usize| {
            if count == expected { Ok(()) } else { Err(at(ReadErrorKind::FieldCount { expected, found: count })) }
        };
        if tag == vertex_tag {
            expect(pose_len + 1)?;
            let v = id(rest[0], 0).map_err(at)?;
            let p = parse_pose(rest, 1).map_err(at)?;
            if index.insert(v, g.vertices.len()).is_some() {
                return Err(at(ReadErrorKind::DuplicateVertex(v)));
            }
            g.vertices.push(Vertex { id: v, pose: p });
        } else if tag == edge_tag {
            expect(edge_len)?;
            let (from, to) = (id(rest[0], 0).map_err(at)?, id(rest[1], 1).map_err(at)?);
            if from == to {
                return Err(at(ReadErrorKind::SelfLoop(from)));
            }
            let z = parse_pose(rest, 2).map_err(at)?;
            let upper = numbers::<21>(rest, 2 + pose_len).map_err(at)?;
            let info = match format {
                Format::G2o(info) => information(&upper, info),
                Format::Toro(order) => {
                    let mut m = Mat6::zeros();
                    for r in 0..6 {
                        for c in 0..6 {
                            m[(r, c)] = upper[toro_entry(order, r.min(c), r.max(c))];
                        }
                    }
                    check_psd(m)
                }
            }
            .map_err(at)?;
            refs.push((n + 1, from));
            refs.push((n + 1, to));
            g.edges.push(Edge { from, to, measurement: z, information: info });
        } else if tag == OFFSET && matches!(format, Format::G2o(_)) {
            expect(8)?;
            let k = id(rest[0], 0).map_err(at)?;
            let v = numbers::<7>(rest, 1).map_err(at)?;
            pose(&v).map_err(at)?;
            offsets.insert(k, v == [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
        } else if tag == PRIOR
            && let Format::G2o(info) = format
        {
            expect(30)?;
            let (v, k) = (id(rest[0], 0).map_err(at)?, id(rest[1], 1).map_err(at)?);
            match offsets.get(&k) {
                None => return Err(at(ReadErrorKind::UnknownParameter(k))),
                Some(false) => return Err(at(ReadErrorKind::OffsetNotIdentity(k))),
                Some(true) => {}
            }
            let z = pose(&numbers::<7>(rest, 2).map_err(at)?).map_err(at)?;
            let information = information(&numbers::<21>(rest, 9).map_err(at)?, info).map_err(at)?;
            refs.push((n + 1, v));
            g.priors.push(Prior { id: v, measurement: z, information });
        } else if tag == FIX && matches!(format, Format::G2o(_)) {
            expect(1)?;
            let v = id(rest[0], 0).map_err(at)?;
            refs.push((n + 1, v));
            g.fixed.push(v);
        } else {
            return Err(at(ReadErrorKind::UnknownTag(tag.chars().take(64).collect())));
        }
    }
    if g.vertices.is_empty() {
        g.vertices = compose_odometry(&g.edges);
        index = g.vertices.iter().enumerate().map(|(k, v)| (v.id, k)).collect();
    }
    if let Some(&(line, v)) = refs.iter().find(|(_, v)| !index.contains_key(v)) {
        return Err(ReadError { line, kind: ReadErrorKind::UnknownVertex(v) });
    }
    Ok(g)
}

/// The vertices of the ids the edges name, in increasing id order, posed by
/// composing the measurements along a breadth-first spanning tree from the
/// least id of each connected component (at the identity).
pub fn compose_odometry(edges: &[Edge]) -> Vec<Vertex> {
    let mut ids: Vec<u64> = edges.iter().flat_map(|e| [e.from, e.to]).collect();
    ids.sort_unstable();
    ids.dedup();
    let index: HashMap<u64, usize> = ids.iter().enumerate().map(|(k, &id)| (id, k)).collect();
    let mut adjacent: Vec<Vec<usize>> = vec![Vec::new(); ids.len()];
    for (k, e) in edges.iter().enumerate() {
        adjacent[index[&e.from]].push(k);
        adjacent[index[&e.to]].push(k);
    }
    let mut pose: Vec<Option<Pose3D>> = vec![None; ids.len()];
    let mut queue = std::collections::VecDeque::new();
    for root in 0..ids.len() {
        if pose[root].is_some() {
            continue;
        }
        pose[root] = Some(Pose3D::identity());
        queue.push_back(root);
        while let Some(a) = queue.pop_front() {
            let pa = pose[a].unwrap_or_else(Pose3D::identity);
            for &k in &adjacent[a] {
                let e = &edges[k];
                let (from, to) = (index[&e.from], index[&e.to]);
                let (b, pb) = if from == a {
                    (to, pa.compose(&e.measurement))
                } else {
                    (from, pa.compose(&e.measurement.inverse()))
                };
                if pose[b].is_none() {
                    pose[b] = Some(pb);
                    queue.push_back(b);
                }
            }
        }
    }
    ids.iter().zip(pose).map(|(&id, p)| Vertex { id, pose: p.unwrap_or_else(Pose3D::identity) }).collect()
}

/// Reads a g2o 3D pose graph, its information for rigid's residual as
/// `info` says. Blank lines and lines starting with `#` are skipped; fields
/// are separated by spaces or tabs. Every id an edge or `FIX` names must be
/// a vertex of the file (in any order), unless the file has no vertex lines
/// ([`compose_odometry`]).
pub fn read_g2o(text: &str, info: Information) -> Result<PoseGraph, ReadError> {
    read(text, Format::G2o(info))
}

/// Reads a TORO 3D pose graph (`VERTEX3`, `EDGE3`), the information entries
/// in `order`; otherwise as [`read_g2o`].
pub fn read_toro(text: &str, order: InfoOrder) -> Result<PoseGraph, ReadError> {
    read(text, Format::Toro(order))
}

/// The 21 upper-triangular entries of `m` in the file's convention, and the line's end.
fn write_upper(w: &mut impl Write, m: &Mat6, info: Information) -> fmt::Result {
    for r in 0..6 {
        for c in r..6 {
            let v = m[(r, c)] / info.scale(r, c);
            if !v.is_finite() {
                return Err(fmt::Error);
            }
            w.write_char(' ')?;
            write_g17(w, v)?;
        }
    }
    w.write_char('\n')
}

fn write_pose(w: &mut impl Write, p: &Pose3D) -> fmt::Result {
    let q = Quaternion::from_rotation_matrix(&p.rot);
    for v in [p.t.x, p.t.y, p.t.z, q.x, q.y, q.z, q.r] {
        w.write_char(' ')?;
        write_g17(w, v)?;
    }
    Ok(())
}

/// Writes `g` in g2o's format, every number as `%.17g`, the information
/// converted back as `info` says, exactly; the priors as `EDGE_SE3_PRIOR`
/// through one identity `PARAMS_SE3OFFSET 0`. [`read_g2o`] with the same `info`
/// reads it back with the same ids, the same information, and poses within
/// a few ulp (through the quaternion). An error, with part of the text
/// written, when an information entry is beyond the double range in the
/// file's convention (above `f64::MAX / 4` in a rotation row for
/// [`Information::QuaternionVector`]).
pub fn write_g2o(g: &PoseGraph, info: Information, w: &mut impl Write) -> fmt::Result {
    if !g.priors.is_empty() {
        writeln!(w, "{OFFSET} 0 0 0 0 0 0 0 1")?;
    }
    for v in &g.vertices {
        write!(w, "{VERTEX} {}", v.id)?;
        write_pose(w, &v.pose)?;
        w.write_char('\n')?;
    }
    for e in &g.edges {
        write!(w, "{EDGE} {} {}", e.from, e.to)?;
        write_pose(w, &e.measurement)?;
        write_upper(w, &e.information, info)?;
    }
    for p in &g.priors {
        write!(w, "{PRIOR} {} 0", p.id)?;
        write_pose(w, &p.measurement)?;
        write_upper(w, &p.information, info)?;
    }
    for v in &g.fixed {
        writeln!(w, "{FIX} {v}")?;
    }
    Ok(())
}

fn write_toro_pose(w: &mut impl Write, p: &Pose3D) -> fmt::Result {
    let [yaw, pitch, roll] = p.yaw_pitch_roll();
    for v in [p.t.x, p.t.y, p.t.z, roll, pitch, yaw] {
        w.write_char(' ')?;
        write_g17(w, v)?;
    }
    Ok(())
}

/// Writes `g` in TORO's format, the information entries in `order`, every
/// number as `%.17g` (`FIX` lines are not part of the format and are left
/// out; nor are priors, so a graph with priors is refused: an error, with
/// nothing written). Poses go through yaw, pitch and roll, so they read back within a
/// few ulp away from pitch = ±90°.
pub fn write_toro(g: &PoseGraph, order: InfoOrder, w: &mut impl Write) -> fmt::Result {
    if !g.priors.is_empty() {
        return Err(fmt::Error);
    }
    for v in &g.vertices {
        write!(w, "{TORO_VERTEX} {}", v.id)?;
        write_toro_pose(w, &v.pose)?;
        w.write_char('\n')?;
    }
    for e in &g.edges {
        write!(w, "{TORO_EDGE} {} {}", e.from, e.to)?;
        write_toro_pose(w, &e.measurement)?;
        let mut upper = [0.0; 21];
        for r in 0..6 {
            for c in r..6 {
                upper[toro_entry(order, r, c)] = e.information[(r, c)];
            }
        }
        for v in upper {
            w.write_char(' ')?;
            write_g17(w, v)?;
        }
        w.write_char('\n')?;
    }
    Ok(())
}
