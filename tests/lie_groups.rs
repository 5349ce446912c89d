//! One Lie-group battery (after Sophus's `LieGroupTests`) run over SO(3),
//! SE(3), the YPR pose (`CPose3D`) and the quaternion pose (`CPose3DQuat`):
//! the group axioms and the action on points, exp/log round trips, the adjoint
//! identity, and every Jacobian of each group against central finite
//! differences, all on one table of cases: θ = 0, tiny, both sides of each
//! series switch, the bulk, π − 10⁻ᵏ and π, pitch at and near the lock, and
//! 1,000 fixed-seed random elements.

mod common;
use common::*;
use nalgebra::DMatrix;
use rigid::se3::{self, Vec6};
use rigid::{Mat3, Mat3x6, Mat3x7, Pose3D, Pose3DQuat, Quaternion, Vec3, so3};
use std::f64::consts::PI;

/// Finite-difference tolerance of every Jacobian (relative to max(1, max|J|)).
const TOL: f64 = 1e-6;
/// Random elements per group.
const RANDOM: usize = 1000;

/// The rotation of a case: a rotation vector, or yaw, pitch, roll (the lock).
#[derive(Clone, Copy, Debug)]
enum Rot {
    Vector(Vec3),
    Ypr([f64; 3]),
    /// A quaternion as stored (any norm and sign).
    Quat(Quaternion),
}

impl Rot {
    fn matrix(&self) -> Mat3 {
        match *self {
            Rot::Vector(w) => so3::exp(&w),
            Rot::Ypr(a) => rigid::ypr::rotation_from_ypr(a[0], a[1], a[2]),
            Rot::Quat(q) => q.rotation_matrix(),
        }
    }
}

/// One row of the case table. `smooth`: the logarithm is differentiable in a
/// finite-difference neighbourhood (θ ≤ π − 10⁻³), which the log-based
/// Jacobians need; θ nearer π still runs everything else.
#[derive(Clone, Copy, Debug)]
struct Case {
    rot: Rot,
    t: Vec3,
    /// Scale of the quaternion pose's stored q (unnormalized, negative qr).
    q_scale: f64,
    smooth: bool,
}

/// The case table shared by every group.
fn cases() -> Vec<Case> {
    let mut rng = Rng::new(4000);
    let axis = Vec3::new(0.3, -0.8, 0.52).normalize();
    let scales = [1.0, -1.0, 0.5, 2.0, -3.7];
    let mut v = Vec::new();
    let push = |rot, t, smooth, v: &mut Vec<Case>| {
        let q_scale = scales[v.len() % scales.len()];
        v.push(Case { rot, t, q_scale, smooth })
    };
    for th in edge_thetas() {
        push(Rot::Vector(axis * th), rng.vec3(3.0), true, &mut v);
    }
    for th in [PI - 1e-6, PI - 1e-9, PI] {
        for a in [axis, Vec3::x(), Vec3::y(), Vec3::z()] {
            push(Rot::Vector(a * th), rng.vec3(3.0), false, &mut v);
        }
    }
    for rot in edge_ypr().into_iter().map(Rot::Ypr).chain(edge_quaternions().into_iter().map(Rot::Quat)) {
        let smooth = so3::log(&rot.matrix()).norm() <= PI - 1e-3;
        push(rot, rng.vec3(3.0), smooth, &mut v);
    }
    for _ in 0..RANDOM {
        let w = rng.vec3(1.0).normalize() * rng.uniform(0.0, PI - 1e-3);
        push(Rot::Vector(w), rng.vec3(10.0), true, &mut v);
    }
    v
}

/// A function Rⁿ → Rᵐ to differentiate.
type Function = Box<dyn Fn(&[f64]) -> Vec<f64>>;

/// A Jacobian to check: its analytic value, the function it differentiates
/// and the point.
struct Jacobian {
    name: &'static str,
    analytic: DMatrix<f64>,
    f: Function,
    x: Vec<f64>,
}

fn dm<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> DMatrix<f64> {
    DMatrix::from_column_slice(R, C, m.as_slice())
}

fn v3(x: &[f64]) -> Vec3 {
    Vec3::new(x[0], x[1], x[2])
}

fn v6(x: &[f64]) -> Vec6 {
    Vec6::from_column_slice(x)
}

fn s6(v: &Vec6) -> Vec<f64> {
    v.iter().copied().collect()
}

/// What the battery needs of a group.
trait Group: Copy + std::fmt::Debug + 'static {
    const NAME: &'static str;
    fn from_case(c: &Case) -> Self;
    fn identity() -> Self;
    fn compose(&self, b: &Self) -> Self;
    fn inverse(&self) -> Self;
    /// The action on a point (a rotation of SO(3); `a ⊕ p` of a pose).
    fn act(&self, p: &Vec3) -> Vec3;
    fn inverse_act(&self, p: &Vec3) -> Vec3;
    /// `(R, t)` of the element, for comparisons.
    fn rt(&self) -> (Mat3, Vec3);
    /// The tangent vector and `exp` of the groups that have them.
    fn log(&self) -> Option<Vec<f64>> {
        None
    }
    fn exp(_v: &[f64]) -> Self {
        unreachable!("{} has no exponential", Self::NAME)
    }
    /// `Ad` such that `a · exp(η) · a⁻¹ = exp(Ad η)`.
    fn adjoint(&self) -> Option<DMatrix<f64>> {
        None
    }
    /// Every Jacobian the group exports, at this element and point `p`;
    /// `smooth` as in [`Case`].
    fn jacobians(&self, p: &Vec3, smooth: bool) -> Vec<Jacobian>;
}

#[derive(Clone, Copy, Debug)]
struct So3 {
    w: Vec3,
    r: Mat3,
}

impl Group for So3 {
    const NAME: &'static str = "SO(3)";
    fn from_case(c: &Case) -> Self {
        let w = match c.rot {
            Rot::Vector(w) => w,
            other => so3::log(&other.matrix()),
        };
        So3 { w, r: so3::exp(&w) }
    }
    fn identity() -> Self {
        So3 { w: Vec3::zeros(), r: Mat3::identity() }
    }
    fn compose(&self, b: &Self) -> Self {
        let r = self.r * b.r;
        So3 { w: so3::log(&r), r }
    }
    fn inverse(&self) -> Self {
        So3 { w: -self.w, r: self.r.transpose() }
    }
    fn act(&self, p: &Vec3) -> Vec3 {
        self.r * p
    }
    fn inverse_act(&self, p: &Vec3) -> Vec3 {
        self.r.transpose() * p
    }
    fn rt(&self) -> (Mat3, Vec3) {
        (self.r, Vec3::zeros())
    }
    fn log(&self) -> Option<Vec<f64>> {
        Some(vec_of(&so3::log(&self.r)))
    }
    fn exp(v: &[f64]) -> Self {
        So3 { w: v3(v), r: so3::exp(&v3(v)) }
    }
    fn adjoint(&self) -> Option<DMatrix<f64>> {
        Some(dm(&self.r))
    }
    fn jacobians(&self, _p: &Vec3, smooth: bool) -> Vec<Jacobian> {
        let (w, r) = (self.w, self.r);
        let mut v = vec![Jacobian {
            name: "d vec(exp)/dω",
            analytic: dm(&so3::jacob_dexp_dw(&w)),
            f: Box::new(|x| so3::exp(&v3(x)).iter().copied().collect()),
            x: vec_of(&w),
        }];
        if smooth {
            let rt = r.transpose();
            v.extend([
                Jacobian {
                    name: "J_l",
                    analytic: dm(&so3::left_jacobian(&w)),
                    f: Box::new(move |d| vec_of(&so3::log(&(so3::exp(&(w + v3(d))) * rt)))),
                    x: vec![0.0; 3],
                },
                Jacobian {
                    name: "J_r",
                    analytic: dm(&so3::right_jacobian(&w)),
                    f: Box::new(move |d| vec_of(&so3::log(&(rt * so3::exp(&(w + v3(d))))))),
                    x: vec![0.0; 3],
                },
                Jacobian {
                    name: "J_l⁻¹",
                    analytic: dm(&so3::left_jacobian_inverse(&w)),
                    f: Box::new(move |d| vec_of(&so3::log(&(so3::exp(&v3(d)) * r)))),
                    x: vec![0.0; 3],
                },
                Jacobian {
                    name: "J_r⁻¹",
                    analytic: dm(&so3::right_jacobian_inverse(&w)),
                    f: Box::new(move |d| vec_of(&so3::log(&(r * so3::exp(&v3(d)))))),
                    x: vec![0.0; 3],
                },
            ]);
        }
        v
    }
}

/// SE(3) through `rigid::se3`: the element `exp(ξ)`, ξ = (t, ω) in rigid's order.
#[derive(Clone, Copy, Debug)]
struct Se3 {
    xi: Vec6,
    p: Pose3D,
}

impl Group for Se3 {
    const NAME: &'static str = "SE(3)";
    fn from_case(c: &Case) -> Self {
        let w = So3::from_case(c).w;
        Se3::exp(&[c.t.x, c.t.y, c.t.z, w.x, w.y, w.z])
    }
    fn identity() -> Self {
        Se3 { xi: Vec6::zeros(), p: Pose3D::identity() }
    }
    fn compose(&self, b: &Self) -> Self {
        let p = self.p.compose(&b.p);
        Se3 { xi: se3::log(&p), p }
    }
    fn inverse(&self) -> Self {
        Se3 { xi: -self.xi, p: self.p.inverse() }
    }
    fn act(&self, l: &Vec3) -> Vec3 {
        self.p.compose_point(l, None, None, None, false)
    }
    fn inverse_act(&self, g: &Vec3) -> Vec3 {
        self.p.inverse_compose_point(g, None, None, None)
    }
    fn rt(&self) -> (Mat3, Vec3) {
        (self.p.rot, self.p.t)
    }
    fn log(&self) -> Option<Vec<f64>> {
        Some(s6(&se3::log(&self.p)))
    }
    fn exp(v: &[f64]) -> Self {
        Se3 { xi: v6(v), p: se3::exp(&v6(v)) }
    }
    fn adjoint(&self) -> Option<DMatrix<f64>> {
        Some(dm(&se3::adjoint(&self.p)))
    }
    fn jacobians(&self, _p: &Vec3, smooth: bool) -> Vec<Jacobian> {
        if !smooth {
            return Vec::new();
        }
        let (xi, t) = (self.xi, self.p);
        let ti = t.inverse();
        vec![
            Jacobian {
                name: "J_l",
                analytic: dm(&se3::left_jacobian(&xi)),
                f: Box::new(move |d| s6(&se3::log(&se3::exp(&(xi + v6(d))).compose(&ti)))),
                x: vec![0.0; 6],
            },
            Jacobian {
                name: "J_r",
                analytic: dm(&se3::right_jacobian(&xi)),
                f: Box::new(move |d| s6(&se3::log(&ti.compose(&se3::exp(&(xi + v6(d))))))),
                x: vec![0.0; 6],
            },
            Jacobian {
                name: "J_l⁻¹",
                analytic: dm(&se3::left_jacobian_inverse(&xi)),
                f: Box::new(move |d| s6(&se3::log(&se3::exp(&v6(d)).compose(&t)))),
                x: vec![0.0; 6],
            },
            Jacobian {
                name: "J_r⁻¹",
                analytic: dm(&se3::right_jacobian_inverse(&xi)),
                f: Box::new(move |d| s6(&se3::log(&t.compose(&se3::exp(&v6(d)))))),
                x: vec![0.0; 6],
            },
            // J_l⁻¹(ξ)·Ad(A), by blocks: ∂ log(A·e^δ·A⁻¹·T)/∂δ, for a
            // second pose A (the relative-pose Jacobians' form).
            Jacobian {
                name: "J_l⁻¹·Ad",
                analytic: dm(&se3::left_jacobian_inverse_adjoints(&xi, [&other(&t)])[0]),
                f: Box::new(move |d| {
                    let a = other(&t);
                    s6(&se3::log(&a.compose(&se3::exp(&v6(d))).compose(&a.inverse()).compose(&t)))
                }),
                x: vec![0.0; 6],
            },
        ]
    }
}

/// A pose other than `t` derived from it: rotated about another axis and
/// moved away from it.
fn other(t: &Pose3D) -> Pose3D {
    Pose3D::from_xyz_ypr(1.0, -2.0, 0.5, 0.7, -0.3, 1.1)
        .compose(&t.inverse())
        .compose(&Pose3D::from_xyz_ypr(3.0, 0.2, -1.0, -0.4, 0.2, 0.3))
}

/// The YPR pose (MRPT `CPose3D`), its Jacobians with respect to the point,
/// to `(x, y, z, yaw, pitch, roll)` and to an se(3) increment.
#[derive(Clone, Copy, Debug)]
struct YprPose(Pose3D);

fn ypr_vector(p: &Pose3D) -> Vec<f64> {
    let a = p.yaw_pitch_roll();
    vec![p.t.x, p.t.y, p.t.z, a[0], a[1], a[2]]
}

fn ypr_pose(x: &[f64]) -> Pose3D {
    Pose3D::from_xyz_ypr(x[0], x[1], x[2], x[3], x[4], x[5])
}

impl Group for YprPose {
    const NAME: &'static str = "CPose3D";
    fn from_case(c: &Case) -> Self {
        YprPose(match c.rot {
            Rot::Ypr(a) => Pose3D::from_xyz_ypr(c.t.x, c.t.y, c.t.z, a[0], a[1], a[2]),
            other => Pose3D::from_rotation_translation(other.matrix(), c.t),
        })
    }
    fn identity() -> Self {
        YprPose(Pose3D::identity())
    }
    fn compose(&self, b: &Self) -> Self {
        YprPose(self.0.compose(&b.0))
    }
    fn inverse(&self) -> Self {
        YprPose(self.0.inverse())
    }
    fn act(&self, l: &Vec3) -> Vec3 {
        self.0.compose_point(l, None, None, None, false)
    }
    fn inverse_act(&self, g: &Vec3) -> Vec3 {
        self.0.inverse_compose_point(g, None, None, None)
    }
    fn rt(&self) -> (Mat3, Vec3) {
        (self.0.rot, self.0.t)
    }
    fn jacobians(&self, l: &Vec3, _smooth: bool) -> Vec<Jacobian> {
        let (p, l) = (self.0, *l);
        let (mut jp, mut jx, mut je) = (Mat3::zeros(), Mat3x6::zeros(), Mat3x6::zeros());
        let g = p.compose_point(&l, Some(&mut jp), Some(&mut jx), Some(&mut je), false);
        let mut v = vec![
            Jacobian {
                name: "composePoint df_dpoint",
                analytic: dm(&jp),
                f: Box::new(move |x| vec_of(&p.compose_point(&v3(x), None, None, None, false))),
                x: vec_of(&l),
            },
            Jacobian {
                name: "composePoint df_dpose",
                analytic: dm(&jx),
                f: Box::new(move |x| vec_of(&ypr_pose(x).compose_point(&l, None, None, None, false))),
                x: ypr_vector(&p),
            },
            Jacobian {
                name: "composePoint df_dse3 (left)",
                analytic: dm(&je),
                f: Box::new(move |e| vec_of(&(so3_exp(&Vec3::new(e[3], e[4], e[5])) * g + v3(e)))),
                x: vec![0.0; 6],
            },
        ];
        p.inverse_compose_point(&g, Some(&mut jp), Some(&mut jx), Some(&mut je));
        v.extend([
            Jacobian {
                name: "inverseComposePoint df_dpoint",
                analytic: dm(&jp),
                f: Box::new(move |x| vec_of(&p.inverse_compose_point(&v3(x), None, None, None))),
                x: vec_of(&g),
            },
            Jacobian {
                name: "inverseComposePoint df_dpose",
                analytic: dm(&jx),
                f: Box::new(move |x| vec_of(&ypr_pose(x).inverse_compose_point(&g, None, None, None))),
                x: ypr_vector(&p),
            },
            // MRPT's convention: the right increment (p ⊕ e^ε)⁻¹ ⊕ g.
            Jacobian {
                name: "inverseComposePoint df_dse3 (right)",
                analytic: dm(&je),
                f: Box::new(move |e| {
                    let inc = Pose3D::from_rotation_translation(so3_exp(&Vec3::new(e[3], e[4], e[5])), v3(e));
                    vec_of(&p.compose(&inc).inverse_compose_point(&g, None, None, None))
                }),
                x: vec![0.0; 6],
            },
        ]);
        v
    }
}

/// The quaternion pose (MRPT `CPose3DQuat`), stored with an unnormalized or
/// negative-scalar q; its point Jacobians with respect to `(x, y, z, qr, qx,
/// qy, qz)` include the normalization.
#[derive(Clone, Copy, Debug)]
struct QuatPose(Pose3DQuat);

fn quat_pose(x: &[f64]) -> Pose3DQuat {
    Pose3DQuat { t: v3(x), q: Quaternion::new(x[3], x[4], x[5], x[6]) }
}

impl Group for QuatPose {
    const NAME: &'static str = "CPose3DQuat";
    fn from_case(c: &Case) -> Self {
        let q = match c.rot {
            Rot::Vector(w) => Quaternion::exp(&w),
            Rot::Ypr(a) => Quaternion::from_ypr(a[0], a[1], a[2], None),
            Rot::Quat(q) => return QuatPose(Pose3DQuat { t: c.t, q }),
        };
        QuatPose(Pose3DQuat { t: c.t, q: Quaternion::from_array(q.to_array().map(|v| v * c.q_scale)) })
    }
    fn identity() -> Self {
        QuatPose(Pose3DQuat::identity())
    }
    fn compose(&self, b: &Self) -> Self {
        QuatPose(self.0.compose(&b.0).expect("non-zero quaternions"))
    }
    fn inverse(&self) -> Self {
        QuatPose(self.0.inverse())
    }
    fn act(&self, l: &Vec3) -> Vec3 {
        self.0.compose_point(l, None, None).expect("non-zero quaternion")
    }
    fn inverse_act(&self, g: &Vec3) -> Vec3 {
        self.0.inverse_compose_point(g, None, None).expect("non-zero quaternion")
    }
    fn rt(&self) -> (Mat3, Vec3) {
        (self.0.q.rotation_matrix(), self.0.t)
    }
    fn jacobians(&self, a: &Vec3, _smooth: bool) -> Vec<Jacobian> {
        let (p, a) = (self.0, *a);
        let q = p.q;
        let x = vec![p.t.x, p.t.y, p.t.z, q.r, q.x, q.y, q.z];
        let (mut jp, mut jx) = (Mat3::zeros(), Mat3x7::zeros());
        p.compose_point(&a, Some(&mut jp), Some(&mut jx)).unwrap();
        let mut v = vec![
            Jacobian {
                name: "composePoint df_dpoint",
                analytic: dm(&jp),
                f: Box::new(move |v| vec_of(&p.compose_point(&v3(v), None, None).unwrap())),
                x: vec_of(&a),
            },
            Jacobian {
                name: "composePoint df_dpose",
                analytic: dm(&jx),
                f: Box::new(move |v| vec_of(&quat_pose(v).compose_point(&a, None, None).unwrap())),
                x: x.clone(),
            },
        ];
        p.inverse_compose_point(&a, Some(&mut jp), Some(&mut jx)).unwrap();
        v.extend([
            Jacobian {
                name: "inverseComposePoint df_dpoint",
                analytic: dm(&jp),
                f: Box::new(move |v| vec_of(&p.inverse_compose_point(&v3(v), None, None).unwrap())),
                x: vec_of(&a),
            },
            Jacobian {
                name: "inverseComposePoint df_dpose",
                analytic: dm(&jx),
                f: Box::new(move |v| vec_of(&quat_pose(v).inverse_compose_point(&a, None, None).unwrap())),
                x,
            },
        ]);
        v
    }
}

/// `a` and `b` equal within 1e-14 (rotation entries) and 1e-14·`scale`
/// (translation), `scale` the largest translation of the operands (at least 1).
fn assert_same<G: Group>(what: &str, k: usize, a: &G, b: &G, scale: f64) {
    let ((ra, ta), (rb, tb)) = (a.rt(), b.rt());
    assert!(
        (ra - rb).abs().max() < 1e-14 && (ta - tb).abs().max() < 1e-14 * scale,
        "{} case {k}: {what}: {a:?} vs {b:?}",
        G::NAME
    );
}

/// What one run of the battery checked, per group.
#[derive(Debug, Default)]
struct Counts {
    cases: usize,
    jacobians: usize,
}

fn battery<G: Group>() -> Counts {
    let table = cases();
    let elements: Vec<G> = table.iter().map(G::from_case).collect();
    let mut rng = Rng::new(4001);
    let mut counts = Counts { cases: table.len(), ..Default::default() };
    let id = G::identity();
    for (k, (c, a)) in table.iter().zip(&elements).enumerate() {
        let (b, d) = (&elements[(k + 1) % elements.len()], &elements[(k + 7) % elements.len()]);
        // Group axioms.
        let s = [a, b, d].iter().fold(1.0f64, |m, g| m.max(g.rt().1.abs().max()));
        assert_same("(a b) d = a (b d)", k, &a.compose(b).compose(d), &a.compose(&b.compose(d)), s);
        assert_same("a a⁻¹ = 1", k, &a.compose(&a.inverse()), &id, s);
        assert_same("a⁻¹ a = 1", k, &a.inverse().compose(a), &id, s);
        assert_same("a 1 = a", k, &a.compose(&id), a, s);
        assert_same("1 a = a", k, &id.compose(a), a, s);
        assert_same("(a b)⁻¹ = b⁻¹ a⁻¹", k, &a.compose(b).inverse(), &b.inverse().compose(&a.inverse()), s);
        // The action on points.
        let l = rng.vec3(10.0);
        let close = |u: Vec3, v: Vec3| (u - v).abs().max() < 1e-13 * l.abs().max().max(1.0);
        assert!(close(a.compose(b).act(&l), a.act(&b.act(&l))), "{} case {k}: (a b) l = a (b l)", G::NAME);
        assert!(close(a.inverse_act(&a.act(&l)), l), "{} case {k}: a⁻¹ (a l) = l", G::NAME);
        assert!(close(a.inverse().act(&l), a.inverse_act(&l)), "{} case {k}: a⁻¹ l", G::NAME);
        // exp / log and the adjoint.
        if let Some(v) = a.log() {
            assert_same("exp(log a) = a", k, &G::exp(&v), a, s);
            if c.smooth {
                let back = G::exp(&v).log().unwrap();
                let err = v.iter().zip(&back).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
                assert!(err < 1e-13, "{} case {k}: log(exp v) = v: {v:?} vs {back:?}", G::NAME);
            }
        }
        if let Some(ad) = a.adjoint() {
            let eta: Vec<f64> = (0..ad.ncols()).map(|_| rng.uniform(-0.5, 0.5)).collect();
            let lhs = a.compose(&G::exp(&eta)).compose(&a.inverse());
            let ad_eta: Vec<f64> = (&ad * DMatrix::from_column_slice(eta.len(), 1, &eta)).iter().copied().collect();
            let rhs = G::exp(&ad_eta);
            let ((rl, tl), (rr, tr)) = (lhs.rt(), rhs.rt());
            assert!(
                (rl - rr).abs().max() < 1e-12 && (tl - tr).abs().max() < 1e-12 * tl.abs().max().max(1.0),
                "{} case {k}: a exp(η) a⁻¹ = exp(Ad η)",
                G::NAME
            );
        }
        // Every Jacobian against central finite differences.
        for j in a.jacobians(&l, c.smooth) {
            let name = format!("{} case {k} ({c:?}): {}", G::NAME, j.name);
            assert_jacobian(&name, &j.analytic, &*j.f, &j.x, TOL);
            counts.jacobians += 1;
        }
    }
    println!("{}: {} cases, {} Jacobian checks", G::NAME, counts.cases, counts.jacobians);
    counts
}

#[test]
fn so3_battery() {
    let n = battery::<So3>();
    assert!(n.jacobians >= 5 * RANDOM);
}

#[test]
fn se3_battery() {
    let n = battery::<Se3>();
    assert!(n.jacobians >= 4 * RANDOM);
    for k in 0..100 {
        let xi = Vec6::from_fn(|r, _| ((k * 6 + r) as f64).sin());
        assert_eq!(se3::vee(&se3::hat(&xi)), xi);
    }
}

#[test]
fn ypr_pose_battery() {
    let n = battery::<YprPose>();
    assert!(n.jacobians >= 6 * RANDOM);
}

#[test]
fn quaternion_pose_battery() {
    let n = battery::<QuatPose>();
    assert!(n.jacobians >= 4 * RANDOM);
}
