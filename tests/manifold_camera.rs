//! ⊞/⊟ (Ceres `Manifold` shape) and the pinhole projections, against central
//! finite differences and their defining identities.

mod common;
use common::*;
use rigid::camera::Pinhole;
use rigid::manifold;
use rigid::se3::Vec6;
use rigid::{Pose3D, Pose3DQuat, Vec3, se3};

fn x_of(p: &Pose3DQuat) -> [f64; 7] {
    [p.t.x, p.t.y, p.t.z, p.q.r, p.q.x, p.q.y, p.q.z]
}

fn points() -> Vec<[f64; 7]> {
    let mut rng = Rng::new(500);
    let mut v: Vec<[f64; 7]> =
        edge_quaternions().iter().map(|q| x_of(&Pose3DQuat { t: Vec3::new(1.0, -2.0, 0.5), q: *q })).collect();
    v.extend((0..1000).map(|_| x_of(&Pose3DQuat { t: rng.vec3(10.0), q: rng.quaternion() })));
    v
}

#[test]
fn plus_minus_jacobians_and_identities() {
    let mut rng = Rng::new(501);
    for x in points() {
        let jp = manifold::plus_jacobian(&x);
        let f = |d: &[f64]| manifold::plus(&x, &std::array::from_fn(|i| d[i])).unwrap().to_vec();
        assert_jacobian("PlusJacobian", &jp, &f, &[0.0; 6], 1e-6);
        assert_eq!(manifold::plus(&x, &[0.0; 6]).unwrap(), x);
        let jm = manifold::minus_jacobian(&x).unwrap();
        let g = |y: &[f64]| manifold::minus(&std::array::from_fn(|i| y[i]), &x).unwrap().to_vec();
        assert_jacobian("MinusJacobian", &jm, &g, &x, 1e-6);
        // Ceres' requirements: Minus(Plus(x, δ), x) = δ, and for unit q, J_minus·J_plus = I.
        let delta: [f64; 6] = std::array::from_fn(|_| rng.uniform(-0.5, 0.5));
        let y = manifold::plus(&x, &delta).unwrap();
        let back = manifold::minus(&y, &x).unwrap();
        for i in 0..6 {
            assert!((back[i] - delta[i]).abs() < 1e-12, "{back:?} vs {delta:?}");
        }
        let qn = (x[3] * x[3] + x[4] * x[4] + x[5] * x[5] + x[6] * x[6]).sqrt();
        let unit: [f64; 7] = std::array::from_fn(|i| if i < 3 { x[i] } else { x[i] / qn });
        let prod = manifold::minus_jacobian(&unit).unwrap() * manifold::plus_jacobian(&unit);
        assert!((prod - nalgebra::SMatrix::<f64, 6, 6>::identity()).abs().max() < 1e-14);
    }
}

#[test]
fn pinhole_projections_and_jacobians() {
    let mut rng = Rng::new(502);
    let cam = Pinhole { fx: 520.0, fy: 515.0, cx: 320.5, cy: 240.25 };
    for k in 0..2000 {
        let a = if k == 0 { Pose3D::identity() } else { rng.pose() };
        let p = rng.vec3(10.0);
        let e = |x: &[f64]| se3::exp(&Vec6::from_column_slice(x));
        // Finite differences need the point well in front of the camera (z ≥ 0.5).
        let front = |z: f64| z >= 0.5;
        if let Some(pr) = cam.project_composed(&a, &p).filter(|_| front(a.compose_point(&p, None, None, None, false).z))
        {
            let f = |v: &[f64]| {
                cam.project(&a.compose_point(&Vec3::from_column_slice(v), None, None, None, false))
                    .unwrap()
                    .as_slice()
                    .to_vec()
            };
            assert_jacobian("A.6", &pr.d_point, &f, &vec_of(&p), 1e-6);
            let g = |x: &[f64]| {
                cam.project(&e(x).compose(&a).compose_point(&p, None, None, None, false)).unwrap().as_slice().to_vec()
            };
            assert_jacobian("A.8", &pr.d_se3, &g, &[0.0; 6], 1e-6);
            let c = a.compose_point(&p, None, None, None, false);
            let h =
                |k: &[f64]| Pinhole { fx: k[0], fy: k[1], cx: k[2], cy: k[3] }.project(&c).unwrap().as_slice().to_vec();
            assert_jacobian("intrinsics", &pr.d_intrinsics, &h, &[cam.fx, cam.fy, cam.cx, cam.cy], 1e-6);
        } else {
            assert!(a.compose_point(&p, None, None, None, false).z < 0.5);
        }
        assert_eq!(cam.project_composed(&a, &p).is_some(), a.compose_point(&p, None, None, None, false).z > 0.0);
        if let Some(pr) =
            cam.project_inverse_composed(&a, &p).filter(|_| front(a.inverse_compose_point(&p, None, None, None).z))
        {
            let f = |v: &[f64]| {
                cam.project(&a.inverse_compose_point(&Vec3::from_column_slice(v), None, None, None))
                    .unwrap()
                    .as_slice()
                    .to_vec()
            };
            assert_jacobian("A.11", &pr.d_point, &f, &vec_of(&p), 1e-6);
            let g = |x: &[f64]| {
                cam.project(&e(x).compose(&a).inverse_compose_point(&p, None, None, None)).unwrap().as_slice().to_vec()
            };
            assert_jacobian("A.13", &pr.d_se3, &g, &[0.0; 6], 1e-6);
        }
    }
    assert!(cam.project(&Vec3::new(1.0, 1.0, 0.0)).is_none());
    assert!(cam.project(&Vec3::new(1.0, 1.0, -1.0)).is_none());
    assert!(cam.jacobian(&Vec3::new(1.0, 1.0, 0.0)).is_none());
}
