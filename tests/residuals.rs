//! One battery for every factor kind of `rigid::solver::factor` through the
//! `Residual` trait: the Jacobian blocks of `linearize` against central
//! differences of `residual` under each variable's increment (left and
//! right for poses, + for points and vectors), on 300 fixed-seed
//! configurations each; `residual` equal to `linearize`'s residual; and a
//! factor kind written outside the crate (a range measurement) that the
//! engine solves with nothing else added.

mod common;
use common::*;
use rigid::camera::{Pinhole, Vec2};
use rigid::factors::Increment;
use rigid::se3::{self, Mat6, Vec6};
use rigid::solver::factor::{
    AnchoredProjection, Between, BundlerProjection, Kinds, Linear, POSE_POINT, PointObservation, PointOnPlane, Prior,
    Projection, Variables, VectorPrior, local, pad, pad_vec, point, pose,
};
use rigid::solver::{Options, Problem, Residual, Variable, Vector};
use rigid::{Pose3D, Vec3};

const H: f64 = 1e-6;

/// `x` with variable `k` moved by `h` along unknown `j` of its increment.
fn bumped(x: &[Variable], k: usize, j: usize, h: f64, inc: Increment) -> Vec<Variable> {
    let mut y = x.to_vec();
    y[k] = match x[k] {
        Variable::Pose(p) => {
            let mut e = Vec6::zeros();
            e[j] = h;
            Variable::Pose(match inc {
                Increment::Left => se3::exp(&e).compose(&p),
                Increment::Right => p.compose(&se3::exp(&e)),
            })
        }
        Variable::Point(mut p) => {
            p[j] += h;
            Variable::Point(p)
        }
        Variable::Vector(v) => {
            let mut e = v.as_slice().to_vec();
            e[j] += h;
            Variable::Vector(Vector::new(&e).unwrap())
        }
    };
    y
}

/// Checks `f` at `x`: the residual of `linearize` equals `residual`, and
/// each Jacobian block matches central differences within `tol` (relative
/// to the block's size).
fn check(f: &dyn Residual, x: &[Variable], tol: f64) {
    check_with_step(f, x, H, tol)
}

/// [`check`] with central differences of step `h`.
fn check_with_step(f: &dyn Residual, x: &[Variable], h: f64, tol: f64) {
    for inc in [Increment::Left, Increment::Right] {
        let Some((r, j)): Option<Linear> = f.linearize(x, inc) else { continue };
        assert_eq!(Some(r), f.residual(x), "{f:?}");
        // `linearize_into` a buffer of NaN: the same rows and columns.
        let mut dirty: Linear = (Vec6::repeat(f64::NAN), [Mat6::repeat(f64::NAN); 3]);
        assert!(f.linearize_into(x, inc, &mut dirty), "{f:?}");
        assert_eq!(dirty.0.rows(0, f.dim()), r.rows(0, f.dim()), "{f:?}");
        for (s, v) in f.variables().into_iter().enumerate() {
            if let Some(v) = v {
                let (m, d) = (f.dim(), x[v].dim());
                assert_eq!(dirty.1[s].view((0, 0), (m, d)), j[s].view((0, 0), (m, d)), "{f:?} block {s}");
            }
        }
        for (s, v) in f.variables().into_iter().enumerate() {
            let Some(v) = v else {
                assert_eq!(j[s], Mat6::zeros(), "{f:?}: no second variable");
                continue;
            };
            let mut numeric = Mat6::zeros();
            for c in 0..x[v].dim() {
                let plus = f.residual(&bumped(x, v, c, h, inc)).unwrap();
                let minus = f.residual(&bumped(x, v, c, -h, inc)).unwrap();
                numeric.set_column(c, &((plus - minus) / (2.0 * h)));
            }
            let err = (numeric - j[s]).abs().max();
            let scale = 1.0f64.max(j[s].abs().max());
            assert!(err <= tol * scale, "{f:?} {inc:?} block {s}: {err:e} (scale {scale:e})\n{}\n{}", j[s], numeric);
            // Rows beyond the residual's and columns beyond the variable's are zero.
            for rr in 0..6 {
                for cc in 0..6 {
                    if rr >= f.dim() || cc >= x[v].dim() {
                        assert_eq!(j[s][(rr, cc)], 0.0, "{f:?}: padding");
                    }
                }
            }
        }
    }
}

#[test]
fn every_factor_kind_has_its_exact_jacobians() {
    let mut rng = Rng::new(2600);
    let camera = Pinhole { fx: 500.0, fy: 480.0, cx: 320.0, cy: 240.0 };
    for _ in 0..300 {
        let (a, b) = (rng.pose(), rng.pose());
        // A point 1–10 m in front of `a` (for the camera), and a vector.
        let local = Vec3::new(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(1.0, 10.0));
        let p = a.rot * local + a.t;
        let dim = 1 + (rng.next_u64() % 6) as usize;
        let values: Vec<f64> = (0..dim).map(|_| rng.normal()).collect();
        let intrinsics = [rng.uniform(300.0, 900.0), rng.uniform(-0.3, 0.3), rng.uniform(-0.05, 0.05)];
        let x = vec![
            Variable::Pose(a),
            Variable::Pose(b),
            Variable::Point(p),
            Variable::Vector(Vector::new(&values).unwrap()),
            Variable::Vector(Vector::new(&intrinsics).unwrap()),
            // In front of a Bundler camera at a (looking down −z).
            Variable::Point(a.rot * Vec3::new(local.x, local.y, -local.z) + a.t),
            // Point 2 in b's frame (anchored in b, in front of a), and a
            // point in front of a in a's own frame.
            Variable::Point(b.inverse_compose_point(&p, None, None, None)),
            Variable::Point(local),
        ];
        let z = b.inverse_compose(&a).compose(&se3::exp(&(Vec6::from_fn(|_, _| rng.normal()) * 0.3)));
        check(&Between { from: 0, to: 1, z }, &x, 1e-6);
        check(&Prior { pose: 1, z }, &x, 1e-6);
        check(&PointObservation { pose: 0, point: 2, z: rng.vec3(1.0) }, &x, 1e-6);
        let uv = Vec2::new(rng.uniform(0.0, 640.0), rng.uniform(0.0, 480.0));
        check(&Projection { pose: 0, point: 2, camera, z: uv }, &x, 1e-5);
        let normal = rng.vec3(1.0).normalize();
        check(&PointOnPlane { pose: 0, point: 2, normal, offset: rng.normal() }, &x, 1e-6);
        let zv = Vec6::from_fn(|_, _| rng.normal());
        check(&VectorPrior { vector: 3, z: zv, dim }, &x, 1e-7);
        let uv = Vec2::new(rng.uniform(-300.0, 300.0), rng.uniform(-200.0, 200.0));
        check(&BundlerProjection { pose: 0, point: 5, intrinsics: 4, z: uv }, &x, 1e-5);
        let uv = Vec2::new(rng.uniform(0.0, 640.0), rng.uniform(0.0, 480.0));
        check(&AnchoredProjection { anchor: 1, pose: 0, point: 6, camera, z: uv }, &x, 1e-5);
        check(&AnchoredProjection { anchor: 0, pose: 0, point: 7, camera, z: uv }, &x, 1e-5);
    }
}

/// The Bundler camera (BAL's model) where its Jacobians are hardest: on
/// and near the optical axis, at depths 1e-3 and 1e6, without and with
/// radial distortion; steps scaled to the depth.
#[test]
fn bundler_projection_jacobians_at_the_extremes() {
    let mut rng = Rng::new(2602);
    for _ in 0..200 {
        let a = rng.pose();
        for depth in [1e-3, 1.0, 1e6] {
            for offset in [0.0, 1e-9, 0.3] {
                for k in [[500.0, 0.0, 0.0], [500.0, -0.2, 0.03]] {
                    let local = Vec3::new(offset * depth * rng.normal(), offset * depth * rng.normal(), -depth);
                    let x = vec![
                        Variable::Pose(a),
                        Variable::Point(a.rot * local + a.t),
                        Variable::Vector(Vector::new(&k).unwrap()),
                    ];
                    let f = BundlerProjection { pose: 0, point: 1, intrinsics: 2, z: Vec2::new(1.0, -2.0) };
                    check_with_step(&f, &x, 1e-6 * depth.min(1.0), 2e-5);
                }
            }
        }
    }
}

/// A factor kind written outside the crate: the distance from a pose to a
/// point, `r = ‖p ⊖ X‖ − d` (1 row).
#[derive(Clone, Debug, PartialEq)]
struct Range {
    pose: usize,
    point: usize,
    d: f64,
}

impl Residual for Range {
    fn dim(&self) -> usize {
        1
    }
    fn variables(&self) -> Variables {
        [Some(self.pose), Some(self.point), None]
    }
    fn kinds(&self) -> Kinds {
        POSE_POINT
    }
    fn residual(&self, x: &[Variable]) -> Option<Vec6> {
        Some(pad_vec(&nalgebra::Vector1::new(local(x, self.pose, self.point).norm() - self.d)))
    }
    fn linearize(&self, x: &[Variable], increment: Increment) -> Option<Linear> {
        let (l, jx, jp) =
            rigid::factors::point_observation(pose(x, self.pose), point(x, self.point), &Vec3::zeros(), increment);
        let u = (l / l.norm()).transpose();
        Some((self.residual(x)?, [pad(&(u * jx)), pad(&(u * jp)), Mat6::zeros()]))
    }
}

#[test]
fn a_factor_kind_from_outside_the_crate_is_solved() {
    let mut rng = Rng::new(2601);
    let truth = Vec3::new(2.0, -1.0, 0.5);
    let mut p = Problem::new();
    let anchors: Vec<Pose3D> = (0..5).map(|_| rng.pose()).collect();
    for a in &anchors {
        p.add_pose(a, true).unwrap();
    }
    let q = p.add_point(&(truth + Vec3::new(0.5, 0.4, -0.3)), false).unwrap();
    let mut info = Mat6::zeros();
    info[(0, 0)] = 1e4;
    let mut xs: Vec<Variable> = anchors.iter().map(|a| Variable::Pose(*a)).collect();
    xs.push(*p.variable(q).unwrap());
    for (k, a) in anchors.iter().enumerate() {
        let f = Range { pose: k, point: q, d: (truth - a.t).norm() };
        check(&f, &xs, 1e-6);
        p.add_factor(f, &info).unwrap();
    }
    let s = p.optimize(&Options::default()).unwrap();
    assert!(s.stop.converged() && s.final_cost < 1e-16, "{s:?}");
    let Some(Variable::Point(found)) = p.variable(q).copied() else { panic!("a point") };
    assert!((found - truth).norm() < 1e-9, "{found}");
    // Its checks are the engine's: a wrong kind, an unknown variable, an
    // information beyond the residual's rows.
    assert!(p.add_factor(Range { pose: q, point: 0, d: 1.0 }, &info).is_err());
    assert!(p.add_factor(Range { pose: 0, point: 99, d: 1.0 }, &info).is_err());
    assert!(p.add_factor(Range { pose: 0, point: q, d: 1.0 }, &Mat6::identity()).is_err());
    assert_eq!(p.factor_count(), 5);
}
