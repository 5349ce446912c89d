//! Gaussian poses and points: every Jacobian against central finite
//! differences, every linearized propagation against Monte Carlo (200,000
//! samples, small covariances, within 2 % of the sample covariance), the
//! unscented conversion against the linear one on a strongly nonlinear case,
//! the covariance checks and the information forms.

mod common;
use common::*;
use nalgebra::{SMatrix, SVector};
use rigid::gaussian::{
    Conversion, CovarianceError, Mat6, Mat7, Mat12, Point3DGaussian, Pose3DGaussian, Pose3DGaussianInf,
    Pose3DQuatGaussian, SutParameters, check_covariance, checked_covariance_entropy, covariance_entropy,
    eigenvalue_ratio_above, pose3d, pose3d_quat, pose3d_to_quat, quat_to_pose3d,
};
use rigid::{Pose3D, Pose3DQuat, Quaternion, Vec3};

/// Samples per Monte Carlo covariance: a sample covariance entry has a standard
/// error of at most √(2/n) = 0.45 % of √(Sᵢᵢ Sⱼⱼ), so the 2 % bound of
/// `assert_close_to_mc` is over 4σ away.
const SAMPLES: usize = 100_000;

fn vec6(p: &Pose3D) -> [f64; 6] {
    let a = p.yaw_pitch_roll();
    [p.t.x, p.t.y, p.t.z, a[0], a[1], a[2]]
}

fn pose6(v: &[f64]) -> Pose3D {
    Pose3D::from_xyz_ypr(v[0], v[1], v[2], v[3], v[4], v[5])
}

fn vec7(p: &Pose3DQuat) -> [f64; 7] {
    [p.t.x, p.t.y, p.t.z, p.q.r, p.q.x, p.q.y, p.q.z]
}

fn pose7(v: &[f64]) -> Pose3DQuat {
    Pose3DQuat { t: Vec3::new(v[0], v[1], v[2]), q: Quaternion::new(v[3], v[4], v[5], v[6]) }
}

/// 6-vector differences with the angles wrapped (for finite differences across ±π).
fn wrap6(mut v: Vec<f64>, reference: &[f64; 6]) -> Vec<f64> {
    for k in 3..6 {
        v[k] = reference[k] + angle_diff(v[k], reference[k]);
    }
    v
}

/// A random SPD covariance with standard deviations `s` (per block) and random
/// correlations.
fn random_cov<const N: usize>(rng: &mut Rng, s: &[f64; N]) -> SMatrix<f64, N, N> {
    let mut a = SMatrix::<f64, N, N>::zeros();
    for v in a.iter_mut() {
        *v = rng.uniform(-1.0, 1.0);
    }
    let c = a * a.transpose() + SMatrix::<f64, N, N>::identity() * 0.5;
    let d = SMatrix::<f64, N, N>::from_diagonal(&SVector::<f64, N>::from_fn(|i, _| s[i] / c[(i, i)].sqrt()));
    d * c * d
}

fn random_pose_away_from_lock(rng: &mut Rng) -> Pose3D {
    loop {
        let p = rng.pose();
        if p.yaw_pitch_roll()[1].abs() < 1.3 {
            return p;
        }
    }
}

/// Sample covariance of `n`-vectors produced by `draw`, angles (indices in
/// `angles`) taken relative to `center` and wrapped (sums in plain arrays:
/// the unoptimized test build spends its time in nalgebra's indexing).
fn sample_cov<const N: usize>(
    draw: &mut dyn FnMut() -> [f64; N],
    center: &[f64; N],
    angles: &[usize],
) -> (SVector<f64, N>, SMatrix<f64, N, N>) {
    let mut sum = [0.0; N];
    let mut sq = [[0.0; N]; N];
    for _ in 0..SAMPLES {
        let mut v = draw();
        for k in 0..N {
            v[k] -= center[k];
            if angles.contains(&k) {
                v[k] = angle_diff(v[k], 0.0);
            }
            sum[k] += v[k];
        }
        for (row, vi) in sq.iter_mut().zip(v) {
            for (s, vj) in row.iter_mut().zip(v) {
                *s += vi * vj;
            }
        }
    }
    let n = SAMPLES as f64;
    let mean = SVector::<f64, N>::from(sum) / n;
    let cov = (SMatrix::<f64, N, N>::from_fn(|i, j| sq[i][j]) - mean * mean.transpose() * n) / (n - 1.0);
    (mean + SVector::<f64, N>::from(*center), cov)
}

/// Draws of `g`, its covariance factored once (`sample_with`, MRPT
/// `drawManySamples`); `sample` itself is checked by
/// `samples_have_the_mean_and_covariance`.
fn sampler(g: &Pose3DGaussian) -> impl Fn(&mut Rng) -> Pose3D + '_ {
    let l = rigid::gaussian::cholesky_psd(&g.cov);
    move |rng| g.sample_with(&l, &normals(rng))
}

/// |S − C| ≤ 2 % of √(Sᵢᵢ Sⱼⱼ) entry-wise.
fn assert_close_to_mc<const N: usize>(name: &str, linear: &SMatrix<f64, N, N>, mc: &SMatrix<f64, N, N>) {
    for i in 0..N {
        for j in 0..N {
            let scale = (mc[(i, i)] * mc[(j, j)]).sqrt();
            assert!(
                (linear[(i, j)] - mc[(i, j)]).abs() <= 0.02 * scale,
                "{name}: C[{i}][{j}] linear {:e} vs Monte Carlo {:e} (scale {scale:e})",
                linear[(i, j)],
                mc[(i, j)]
            );
        }
    }
}

fn normals<const N: usize>(rng: &mut Rng) -> [f64; N] {
    std::array::from_fn(|_| rng.normal())
}

const S6: [f64; 6] = [0.05, 0.08, 0.03, 0.02, 0.015, 0.025];

// ---------------------------------------------------------------- Jacobians

#[test]
fn pose3d_composition_jacobians_match_finite_differences() {
    let mut rng = Rng::new(301);
    let mut cases: Vec<(Pose3D, Pose3D)> =
        (0..1000).map(|_| (random_pose_away_from_lock(&mut rng), random_pose_away_from_lock(&mut rng))).collect();
    // MRPT's CompositionJacobian pairs (degrees).
    let d = std::f64::consts::PI / 180.0;
    for (a, b) in [
        ([0.0, 0.0, 0.0, 2.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
        ([1.0, 2.0, 3.0, 2.0, 0.0, 0.0], [-8.0, 45.0, 10.0, 0.0, 0.0, 0.0]),
        ([1.0, 2.0, 3.0, 20.0, 80.0, 70.0], [-8.0, 45.0, 10.0, 50.0, -10.0, 30.0]),
        ([1.0, 2.0, 3.0, 20.0, -80.0, 70.0], [-8.0, 45.0, 10.0, 50.0, -10.0, 30.0]),
        ([1.0, 2.0, 3.0, 20.0, 80.0, -70.0], [-8.0, 45.0, 10.0, -50.0, 10.0, -30.0]),
    ] {
        cases.push((
            pose6(&[a[0], a[1], a[2], a[3] * d, a[4] * d, a[5] * d]),
            pose6(&[b[0], b[1], b[2], b[3] * d, b[4] * d, b[5] * d]),
        ));
    }
    // Cached angles with |pitch| > π/2 (MRPT keeps them unfolded) and matrix-built
    // poses (angles derived from R).
    for _ in 0..200 {
        let mut a = vec6(&random_pose_away_from_lock(&mut rng));
        a[4] = rng.uniform(1.65, 3.0) * if rng.uniform(0.0, 1.0) < 0.5 { 1.0 } else { -1.0 };
        let b = random_pose_away_from_lock(&mut rng);
        cases.push((pose6(&a), Pose3D::from_rotation_translation(b.rot, b.t)));
    }
    for (x, u) in &cases {
        let (jx, ju) = pose3d::composition_jacobians(x, u);
        let (jx, ju) = (jx.to_matrix::<6>(), ju.to_matrix::<6>());
        let c = vec6(&x.compose(u));
        let (vx, vu) = (vec6(x), vec6(u));
        let fx = |v: &[f64]| wrap6(vec6(&pose6(v).compose(u)).to_vec(), &c);
        let fu = |v: &[f64]| wrap6(vec6(&x.compose(&pose6(v))).to_vec(), &c);
        // Near the composed lock the angles are ill-conditioned: skip there.
        if c[4].abs() > 1.45 {
            continue;
        }
        assert_jacobian("df_dx", &jx, &fx, &vx, 2e-6);
        assert_jacobian("df_du", &ju, &fu, &vu, 2e-6);
    }
}

/// Composed pitch in the lock zone (|sin p| ≥ 0.99), where the angle rows take
/// the quaternion route: up to 0.57° from the lock (FD loses its digits closer).
#[test]
fn pose3d_composition_jacobians_in_the_lock_zone_match_finite_differences() {
    let mut rng = Rng::new(305);
    let mut checked = 0;
    for k in 0..400 {
        let theta = std::f64::consts::FRAC_PI_2 - [0.1, 0.03, 0.01][k % 3] * if k % 2 == 0 { 1.0 } else { -1.0 };
        let theta = if k % 4 < 2 { theta } else { -theta };
        let p1 = rng.uniform(-0.6, 0.6);
        let x = pose6(&[1.0, 2.0, 3.0, rng.uniform(-3.0, 3.0), p1, 0.0]);
        let u = pose6(&[-4.0, 5.0, 6.0, 0.0, theta - p1, 0.0]);
        let c = vec6(&x.compose(&u));
        assert!((c[4].sin().abs()) >= rigid::tolerance::YPR_DIRECT_BELOW);
        let (jx, ju) = pose3d::composition_jacobians(&x, &u);
        let fx = |v: &[f64]| wrap6(vec6(&pose6(v).compose(&u)).to_vec(), &c);
        let fu = |v: &[f64]| wrap6(vec6(&x.compose(&pose6(v))).to_vec(), &c);
        assert_jacobian("df_dx (lock zone)", &jx.to_matrix::<6>(), &fx, &vec6(&x), 1e-6);
        assert_jacobian("df_du (lock zone)", &ju.to_matrix::<6>(), &fu, &vec6(&u), 1e-6);
        // A pose whose inverse is in the lock zone: R₁₃ = sin θ·cos(roll).
        let p = pose6(&[1.0, 2.0, 3.0, 0.0, theta, rng.uniform(-0.05, 0.05)]);
        let ci = vec6(&p.inverse());
        assert!(ci[4].sin().abs() >= rigid::tolerance::YPR_DIRECT_BELOW);
        let fi = |v: &[f64]| wrap6(vec6(&pose6(v).inverse()).to_vec(), &ci);
        assert_jacobian("inverse (lock zone)", &pose3d::inverse_jacobian(&p).to_matrix::<6>(), &fi, &vec6(&p), 1e-6);
        checked += 1;
    }
    assert_eq!(checked, 400);
}

#[test]
fn pose3d_inverse_jacobian_matches_finite_differences() {
    let mut rng = Rng::new(302);
    for _ in 0..1000 {
        let p = random_pose_away_from_lock(&mut rng);
        let c = vec6(&p.inverse());
        if c[4].abs() > 1.45 {
            continue;
        }
        let f = |v: &[f64]| wrap6(vec6(&pose6(v).inverse()).to_vec(), &c);
        assert_jacobian("inverse", &pose3d::inverse_jacobian(&p).to_matrix::<6>(), &f, &vec6(&p), 2e-6);
    }
}

fn random_pose7(rng: &mut Rng) -> Pose3DQuat {
    Pose3DQuat::from_pose3d(&rng.pose())
}

#[test]
fn pose3d_quat_composition_jacobians_match_finite_differences() {
    let mut rng = Rng::new(303);
    let mut flipped = 0;
    for _ in 0..2000 {
        let (x, u) = (random_pose7(&mut rng), random_pose7(&mut rng));
        let raw = Quaternion::hamilton(&x.q, &u.q);
        if raw.r.abs() < 1e-3 {
            continue; // the sign flip to qr ≥ 0 is a discontinuity
        }
        flipped += usize::from(raw.r < 0.0);
        let (jx, ju, out) = pose3d_quat::composition_jacobians(&x, &u).unwrap();
        let (jx, ju) = (jx.to_matrix::<7>(), ju.to_matrix::<7>());
        assert_eq!(vec7(&out), vec7(&x.compose(&u).unwrap()));
        let fx = |v: &[f64]| vec7(&pose7(v).compose(&u).unwrap()).to_vec();
        let fu = |v: &[f64]| vec7(&x.compose(&pose7(v)).unwrap()).to_vec();
        assert_jacobian("df_dx (7D)", &jx, &fx, &vec7(&x), 1e-7);
        assert_jacobian("df_du (7D)", &ju, &fu, &vec7(&u), 1e-7);
    }
    assert!(flipped > 500, "the qr < 0 flip must be exercised ({flipped})");
}

#[test]
fn pose3d_quat_inverse_jacobian_matches_finite_differences() {
    let mut rng = Rng::new(304);
    for _ in 0..1000 {
        let p = Pose3DQuat { t: rng.vec3(10.0), q: rng.quaternion() };
        // MRPT's inverseJacobian is the Jacobian of (−R(q/‖q‖)ᵀt, (q/‖q‖)*).
        let f = |v: &[f64]| {
            let q = Quaternion::new(v[3], v[4], v[5], v[6]).unit().unwrap();
            let inv = Pose3DQuat { t: Vec3::new(v[0], v[1], v[2]), q }.inverse();
            vec7(&inv).to_vec()
        };
        assert_jacobian(
            "inverse (7D)",
            &pose3d_quat::inverse_jacobian(&p).unwrap().to_matrix::<7>(),
            &f,
            &vec7(&p),
            1e-7,
        );
    }
}

// ---------------------------------------------------------------- Monte Carlo

#[test]
fn pose3d_compositions_match_monte_carlo() {
    let mut rng = Rng::new(310);
    let x = Pose3DGaussian { mean: pose6(&[1.0, 2.0, 3.0, 0.5, 0.2, -0.3]), cov: random_cov(&mut rng, &S6) };
    let u = Pose3DGaussian { mean: pose6(&[4.0, -5.0, 6.0, -0.35, 0.7, 0.09]), cov: random_cov(&mut rng, &S6) };
    let (sx, su) = (sampler(&x), sampler(&u));
    let r = x.compose(&u);
    let c = vec6(&r.mean);
    let (_, mc) = sample_cov(&mut || vec6(&sx(&mut rng).compose(&su(&mut rng))), &c, &[3, 4, 5]);
    assert_close_to_mc("x ⊕ u", &r.cov, &mc);

    let r = x.compose_pose(&u.mean);
    let (_, mc) = sample_cov(&mut || vec6(&sx(&mut rng).compose(&u.mean)), &vec6(&r.mean), &[3, 4, 5]);
    assert_close_to_mc("x ⊕ fixed u", &r.cov, &mc);

    let r = x.change_coordinates_reference(&u.mean);
    let (_, mc) = sample_cov(&mut || vec6(&u.mean.compose(&sx(&mut rng))), &vec6(&r.mean), &[3, 4, 5]);
    assert_close_to_mc("base ⊕ x", &r.cov, &mc);

    let r = x.inverse();
    let (_, mc) = sample_cov(&mut || vec6(&sx(&mut rng).inverse()), &vec6(&r.mean), &[3, 4, 5]);
    assert_close_to_mc("x⁻¹", &r.cov, &mc);

    let r = x.inverse_compose(&u);
    let (_, mc) = sample_cov(&mut || vec6(&sx(&mut rng).inverse_compose(&su(&mut rng))), &vec6(&r.mean), &[3, 4, 5]);
    assert_close_to_mc("x ⊖ u", &r.cov, &mc);
}

/// A pair whose quaternion product has qr < 0 (MRPT flips it to qr ≥ 0 and
/// gets the sign of its Jacobian's angle rows wrong): rigid's covariance is the
/// Monte Carlo one.
#[test]
fn pose3d_composition_with_a_flipped_quaternion_product_matches_monte_carlo() {
    let mut rng = Rng::new(317);
    let x = Pose3DGaussian { mean: pose6(&[1.0, 2.0, 3.0, 2.5, 0.2, 2.0]), cov: random_cov(&mut rng, &S6) };
    let u = Pose3DGaussian { mean: pose6(&[4.0, -5.0, 6.0, 2.9, 0.7, 2.5]), cov: random_cov(&mut rng, &S6) };
    let q = |p: &Pose3D| p.as_quaternion(None);
    assert!(Quaternion::hamilton(&q(&x.mean), &q(&u.mean)).r < 0.0);
    let (sx, su) = (sampler(&x), sampler(&u));
    let r = x.compose(&u);
    let (_, mc) = sample_cov(&mut || vec6(&sx(&mut rng).compose(&su(&mut rng))), &vec6(&r.mean), &[3, 4, 5]);
    assert_close_to_mc("x ⊕ u, flipped product", &r.cov, &mc);
    let r = x.compose_pose(&u.mean);
    let (_, mc) = sample_cov(&mut || vec6(&sx(&mut rng).compose(&u.mean)), &vec6(&r.mean), &[3, 4, 5]);
    assert_close_to_mc("x ⊕ fixed u, flipped product", &r.cov, &mc);
}

#[test]
fn correlated_composition_matches_monte_carlo() {
    let mut rng = Rng::new(311);
    let mut s12 = [0.0; 12];
    s12[..6].copy_from_slice(&S6);
    s12[6..].copy_from_slice(&S6);
    let joint: Mat12 = random_cov(&mut rng, &s12);
    let (xm, um) = (pose6(&[1.0, 2.0, 3.0, 0.5, 0.2, -0.3]), pose6(&[4.0, -5.0, 6.0, -0.35, 0.7, 0.09]));
    let r = Pose3DGaussian::compose_correlated(&xm, &um, &joint);
    let l = rigid::gaussian::cholesky_psd(&joint);
    let (vx, vu) = (vec6(&xm), vec6(&um));
    let (_, mc) = sample_cov(
        &mut || {
            let d = l * SVector::<f64, 12>::from(normals::<12>(&mut rng));
            let x: Vec<f64> = (0..6).map(|k| vx[k] + d[k]).collect();
            let u: Vec<f64> = (0..6).map(|k| vu[k] + d[6 + k]).collect();
            vec6(&pose6(&x).compose(&pose6(&u)))
        },
        &vec6(&r.mean),
        &[3, 4, 5],
    );
    assert_close_to_mc("correlated x ⊕ u", &r.cov, &mc);
    // With no cross terms it is the independent composition.
    let mut block = joint;
    block.fixed_view_mut::<6, 6>(0, 6).fill(0.0);
    block.fixed_view_mut::<6, 6>(6, 0).fill(0.0);
    let ind = Pose3DGaussian { mean: xm, cov: block.fixed_view::<6, 6>(0, 0).into() }
        .compose(&Pose3DGaussian { mean: um, cov: block.fixed_view::<6, 6>(6, 6).into() });
    assert!((Pose3DGaussian::compose_correlated(&xm, &um, &block).cov - ind.cov).amax() < 1e-15);
}

#[test]
fn pose3d_quat_compositions_match_monte_carlo() {
    let mut rng = Rng::new(312);
    let g6 = |rng: &mut Rng, v: &[f64]| Pose3DGaussian { mean: pose6(v), cov: random_cov(rng, &S6) };
    let x = pose3d_to_quat(&g6(&mut rng, &[1.0, 2.0, 3.0, 2.5, 0.2, 2.0]), Conversion::Linear);
    let u = pose3d_to_quat(&g6(&mut rng, &[4.0, -5.0, 6.0, 2.9, 0.7, 2.5]), Conversion::Linear);
    // Samples of a rank-6 7D Gaussian: through the 6D parameterization, so the
    // quaternions stay unit (the linearized 7D covariance lives on that tangent).
    let (lx, lu) = (rigid::gaussian::cholesky_psd(&x.cov), rigid::gaussian::cholesky_psd(&u.cov));
    let draw7 = |g: &Pose3DQuatGaussian, l: &Mat7, rng: &mut Rng| -> Pose3DQuat {
        let v = g.sample_with(l, &normals(rng));
        Pose3DQuat { t: v.t, q: v.q.normalize().unwrap() }
    };
    let sign = |p: Pose3DQuat, reference: &[f64; 7]| -> [f64; 7] {
        let v = vec7(&p);
        let dot: f64 = (3..7).map(|k| v[k] * reference[k]).sum();
        if dot < 0.0 { [v[0], v[1], v[2], -v[3], -v[4], -v[5], -v[6]] } else { v }
    };
    // The product's qr < 0 is flipped: the case MRPT's Jacobian gets wrong.
    assert!(Quaternion::hamilton(&x.mean.q, &u.mean.q).r < 0.0);
    let r = x.compose(&u).unwrap();
    let c = vec7(&r.mean);
    let (_, mc) =
        sample_cov(&mut || sign(draw7(&x, &lx, &mut rng).compose(&draw7(&u, &lu, &mut rng)).unwrap(), &c), &c, &[]);
    assert_close_to_mc("x ⊕ u (7D)", &r.cov, &mc);

    let r = x.inverse().unwrap();
    let c = vec7(&r.mean);
    let (_, mc) = sample_cov(&mut || sign(draw7(&x, &lx, &mut rng).inverse(), &c), &c, &[]);
    assert_close_to_mc("x⁻¹ (7D)", &r.cov, &mc);

    let r = x.change_coordinates_reference(&u.mean).unwrap();
    let c = vec7(&r.mean);
    let (_, mc) = sample_cov(&mut || sign(u.mean.compose(&draw7(&x, &lx, &mut rng)).unwrap(), &c), &c, &[]);
    assert_close_to_mc("base ⊕ x (7D)", &r.cov, &mc);
}

#[test]
fn conversions_match_monte_carlo() {
    let mut rng = Rng::new(313);
    let g = Pose3DGaussian { mean: pose6(&[1.0, 2.0, 3.0, 0.5, 0.2, -0.3]), cov: random_cov(&mut rng, &S6) };
    let sg = sampler(&g);
    for method in [Conversion::Linear, Conversion::Unscented(SutParameters::default())] {
        let q = pose3d_to_quat(&g, method);
        let c = vec7(&q.mean);
        let (_, mc) = sample_cov(
            &mut || {
                let p = sg(&mut rng);
                vec7(&Pose3DQuat { t: p.t, q: p.as_quaternion(None) })
            },
            &c,
            &[],
        );
        assert_close_to_mc("6D → 7D", &q.cov, &mc);
        // And back: 7D → 6D of the converted Gaussian recovers the 6D one.
        let back = quat_to_pose3d(&q, method).unwrap();
        let tol = if method == Conversion::Linear { 1e-9 } else { 1e-4 };
        assert!((back.cov - g.cov).amax() < tol * g.cov.amax(), "{method:?}: {:e}", (back.cov - g.cov).amax());
        for k in 0..6 {
            assert!((vec6(&back.mean)[k] - vec6(&g.mean)[k]).abs() < tol);
        }
    }
}

/// The unscented conversion captures the curvature the linear one misses: with
/// 0.5 rad of angular uncertainty, E[q] shrinks toward 0 and the sample
/// covariance of q bends; the SUT mean and covariance are at least as close to
/// Monte Carlo as the linear ones.
#[test]
fn unscented_is_at_least_as_close_as_linear_when_strongly_nonlinear() {
    let mut rng = Rng::new(314);
    let s = [0.1, 0.1, 0.1, 0.5, 0.4, 0.5];
    let g = Pose3DGaussian { mean: pose6(&[1.0, 2.0, 3.0, 0.5, 0.2, -0.3]), cov: random_cov(&mut rng, &s) };
    let lin = pose3d_to_quat(&g, Conversion::Linear);
    let sut = pose3d_to_quat(&g, Conversion::Unscented(SutParameters { alpha: 1.0, kappa: 0.0, beta: 2.0 }));
    let sut_mrpt = pose3d_to_quat(&g, Conversion::Unscented(SutParameters::default()));
    let l = rigid::gaussian::cholesky_psd(&g.cov);
    let v0 = vec6(&g.mean);
    let (mm, mc) = sample_cov(
        &mut || {
            let d = l * SVector::<f64, 6>::from(normals::<6>(&mut rng));
            let a: Vec<f64> = (0..6).map(|k| v0[k] + d[k]).collect();
            let q = Quaternion::from_ypr(a[3], a[4], a[5], None);
            [a[0], a[1], a[2], q.r, q.x, q.y, q.z]
        },
        &vec7(&lin.mean),
        &[],
    );
    let mean_err = |p: &Pose3DQuatGaussian| (SVector::<f64, 7>::from(vec7(&p.mean)) - mm).norm();
    let cov_err = |p: &Pose3DQuatGaussian| (p.cov - mc).norm();
    println!(
        "mean error: linear {:.3e}, SUT(α=1) {:.3e}, SUT(MRPT α=1e-3) {:.3e}; cov error: {:.3e}, {:.3e}, {:.3e}",
        mean_err(&lin),
        mean_err(&sut),
        mean_err(&sut_mrpt),
        cov_err(&lin),
        cov_err(&sut),
        cov_err(&sut_mrpt)
    );
    assert!(mean_err(&sut) < 0.5 * mean_err(&lin));
    assert!(cov_err(&sut) < cov_err(&lin));
    assert!(mean_err(&sut_mrpt) <= mean_err(&lin));
}

#[test]
fn point_propagation_matches_monte_carlo() {
    let mut rng = Rng::new(315);
    let p = Pose3DGaussian { mean: pose6(&[1.0, 2.0, 3.0, 0.5, 0.2, -0.3]), cov: random_cov(&mut rng, &S6) };
    let l = Point3DGaussian { mean: Vec3::new(10.0, 11.0, 12.0), cov: random_cov(&mut rng, &[0.1, 0.2, 0.05]) };
    let ll = rigid::gaussian::cholesky_psd(&l.cov);
    let draw_point = |rng: &mut Rng| l.mean + ll * Vec3::from(normals::<3>(rng));
    let sp = sampler(&p);
    let g = Point3DGaussian::compose_from(&p, &l);
    let c = [g.mean.x, g.mean.y, g.mean.z];
    let (_, mc) = sample_cov(
        &mut || {
            let v = sp(&mut rng).compose_point(&draw_point(&mut rng), None, None, None, false);
            [v.x, v.y, v.z]
        },
        &c,
        &[],
    );
    assert_close_to_mc("p ⊕ l", &g.cov, &mc);
    let back = Point3DGaussian::inverse_compose_from(&l, &p);
    let c = [back.mean.x, back.mean.y, back.mean.z];
    let (_, mc) = sample_cov(
        &mut || {
            let v = sp(&mut rng).inverse_compose_point(&draw_point(&mut rng), None, None, None);
            [v.x, v.y, v.z]
        },
        &c,
        &[],
    );
    assert_close_to_mc("g ⊖ p", &back.cov, &mc);
}

/// MRPT's RelativeDisplacement test: `pose_to = pose_from ⊕ d` with the
/// correlation that composition creates; the cross-correlated `⊖` recovers cov(d).
#[test]
fn cross_correlated_inverse_composition_recovers_the_displacement() {
    let mut rng = Rng::new(316);
    for _ in 0..200 {
        let from = pose3d_to_quat(
            &Pose3DGaussian { mean: random_pose_away_from_lock(&mut rng), cov: random_cov(&mut rng, &S6) },
            Conversion::Linear,
        );
        let d = pose3d_to_quat(
            &Pose3DGaussian { mean: random_pose_away_from_lock(&mut rng), cov: random_cov(&mut rng, &S6) },
            Conversion::Linear,
        );
        let from =
            Pose3DQuatGaussian { mean: Pose3DQuat { t: from.mean.t, q: from.mean.q.normalize().unwrap() }, ..from };
        let d = Pose3DQuatGaussian { mean: Pose3DQuat { t: d.mean.t, q: d.mean.q.normalize().unwrap() }, ..d };
        let to = from.compose(&d).unwrap();
        let got = from.inverse_composition_cross_correlation(&to).unwrap();
        assert!((got.cov - d.cov).amax() < 1e-9, "{:e}", (got.cov - d.cov).amax());
        assert!((SVector::<f64, 7>::from(vec7(&got.mean)) - SVector::<f64, 7>::from(vec7(&d.mean))).amax() < 1e-12);
        // The independent ⊖ does not.
        assert!((to.inverse_compose(&from).unwrap().cov - d.cov).amax() > 1e-6);
    }
}

// ---------------------------------------------------------------- checks, information forms

fn c_ok(rng: &mut Rng) -> Mat6 {
    random_cov(rng, &S6)
}

#[test]
fn covariance_checks() {
    let mut rng = Rng::new(320);
    let c: Mat6 = random_cov(&mut rng, &S6);
    assert_eq!(check_covariance(&c), Ok(()));
    assert_eq!(check_covariance(&Mat6::zeros()), Ok(()));
    // Rank-deficient (6D → 7D) passes.
    let q = pose3d_to_quat(&Pose3DGaussian { mean: rng.pose(), cov: c }, Conversion::Linear);
    assert_eq!(check_covariance(&q.cov), Ok(()));
    let mut asym = c;
    asym[(0, 1)] += 1e-6;
    assert_eq!(check_covariance(&asym), Err(CovarianceError::NotSymmetricPsd));
    // A symmetric matrix with one eigenvalue −1e-6·max: refused; −1e-12·max: accepted.
    let e = c.symmetric_eigen();
    for (lambda, ok) in [(-1e-6, false), (-1e-12, true)] {
        let mut vals = e.eigenvalues;
        let k = vals.imin();
        vals[k] = lambda * c.amax();
        let m = e.eigenvectors * Mat6::from_diagonal(&vals) * e.eigenvectors.transpose();
        assert_eq!(check_covariance(&m.symmetric_part()).is_ok(), ok, "λ = {lambda}");
    }
    // Random spectra, 6x6 and 7x7, decided like the eigenvalue criterion away
    // from its ±tol band: λ_min = ±10·tol·λ_max.
    for k in 0..2000 {
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        let a: Mat6 = random_cov(&mut rng, &S6);
        let e = a.symmetric_eigen();
        let mut vals = e.eigenvalues.map(|v| v.abs() + 1e-30);
        let top = vals.max();
        let kmin = vals.imin();
        vals[kmin] = sign * 10.0 * rigid::tolerance::COVARIANCE_TOLERANCE * top * (1.0 + rng.uniform(0.0, 1.0));
        let m = (e.eigenvectors * Mat6::from_diagonal(&vals) * e.eigenvectors.transpose()).symmetric_part();
        // The diagonal's max bounds λ_max from below, so the band is narrower than ±10 tol.
        assert_eq!(check_covariance(&m).is_ok(), sign > 0.0, "6x6 case {k}: λ = {:e}", vals[kmin]);
        // The interleaved pair decides each matrix the same, in either slot.
        assert_eq!(rigid::gaussian::check_covariance_pair(&m, &a).is_ok(), sign > 0.0);
        assert_eq!(rigid::gaussian::check_covariance_pair(&a, &m).is_ok(), sign > 0.0);
        let g = pose3d_to_quat(&Pose3DGaussian { mean: rng.pose(), cov: m.map(|v| v) }, Conversion::Linear);
        if sign > 0.0 {
            assert!(check_covariance(&g.cov).is_ok(), "7x7 rank 6 from a PSD 6x6");
        }
    }
    // NaN and ±∞ anywhere fail (the C ABI then reports NON_FINITE).
    for (r, c) in [(0, 0), (2, 2), (0, 1), (1, 0), (5, 3)] {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut m = c_ok(&mut rng);
            m[(r, c)] = bad;
            if r != c {
                m[(c, r)] = bad;
            }
            assert!(check_covariance(&m).is_err(), "{bad} at ({r},{c})");
        }
    }
    let mut neg_diag = Mat6::zeros();
    neg_diag[(2, 2)] = -1e-30;
    assert!(check_covariance(&neg_diag).is_err());
}

#[test]
fn information_forms_are_the_inverse_of_the_covariance_results() {
    let mut rng = Rng::new(321);
    for _ in 0..500 {
        let g = Pose3DGaussian { mean: random_pose_away_from_lock(&mut rng), cov: random_cov(&mut rng, &S6) };
        let h = Pose3DGaussian { mean: random_pose_away_from_lock(&mut rng), cov: random_cov(&mut rng, &S6) };
        let gi = Pose3DGaussianInf::from_gaussian(&g).unwrap();
        let hi = Pose3DGaussianInf::from_gaussian(&h).unwrap();
        let rel = |a: &Mat6, b: &Mat6| (a - b).amax() / b.amax();
        let inv = |m: &Mat6| m.try_inverse().unwrap();
        assert!(rel(&gi.compose_pose(&h.mean).unwrap().info, &inv(&g.compose_pose(&h.mean).cov)) < 1e-8);
        assert!(rel(&gi.inverse().unwrap().info, &inv(&g.inverse().cov)) < 1e-8);
        assert!(
            rel(
                &gi.change_coordinates_reference(&h.mean).unwrap().info,
                &inv(&g.change_coordinates_reference(&h.mean).cov)
            ) < 1e-8
        );
        assert!(rel(&gi.compose(&hi).unwrap().info, &inv(&g.compose(&h).cov)) < 1e-8);
        assert!(rel(&gi.inverse_compose(&hi).unwrap().info, &inv(&g.inverse_compose(&h).cov)) < 1e-8);
        assert!(rel(&gi.to_gaussian().unwrap().cov, &g.cov) < 1e-12);
    }
    let singular = Pose3DGaussian { mean: Pose3D::identity(), cov: Mat6::zeros() };
    assert_eq!(Pose3DGaussianInf::from_gaussian(&singular), Err(CovarianceError::Singular));
}

#[test]
fn mahalanobis_distance() {
    let mut rng = Rng::new(322);
    for _ in 0..500 {
        let a = Pose3DGaussian { mean: random_pose_away_from_lock(&mut rng), cov: random_cov(&mut rng, &S6) };
        let b = Pose3DGaussian { mean: random_pose_away_from_lock(&mut rng), cov: random_cov(&mut rng, &S6) };
        let d = SVector::<f64, 6>::from(vec6(&b.mean)) - SVector::<f64, 6>::from(vec6(&a.mean));
        let want = (d.transpose() * (a.cov + b.cov).try_inverse().unwrap() * d)[0].sqrt();
        let got = a.mahalanobis_distance_to(&b).unwrap();
        assert!((got - want).abs() <= 1e-12 * want);
    }
    // Zero variance in a dimension: ignored where the means agree, +∞ where not.
    let mut c = Mat6::identity();
    c[(2, 2)] = 0.0;
    let a = Pose3DGaussian { mean: pose6(&[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]), cov: c };
    let b = Pose3DGaussian { mean: pose6(&[3.0, 4.0, 1.0, 0.0, 0.0, 0.0]), cov: Mat6::zeros() };
    assert!((a.mahalanobis_distance_to(&b).unwrap() - 5.0).abs() < 1e-15);
    let b = Pose3DGaussian { mean: pose6(&[3.0, 4.0, 1.5, 0.0, 0.0, 0.0]), cov: Mat6::zeros() };
    assert_eq!(a.mahalanobis_distance_to(&b), Ok(f64::INFINITY));
    // 7D converted from 6D: rank 6, so the distance needs an inverse that does not exist.
    let q = pose3d_to_quat(&Pose3DGaussian { mean: a.mean, cov: Mat6::identity() * 0.01 }, Conversion::Linear);
    assert_eq!(q.mahalanobis_distance_to(&q), Err(CovarianceError::Singular));
}

#[test]
fn samples_have_the_mean_and_covariance() {
    let mut rng = Rng::new(323);
    let g = Pose3DGaussian { mean: pose6(&[1.0, 2.0, 3.0, 3.1, 0.2, -3.1]), cov: random_cov(&mut rng, &S6) };
    let (m, c) = sample_cov(&mut || vec6(&g.sample(&normals(&mut rng))), &vec6(&g.mean), &[3, 4, 5]);
    assert_close_to_mc("samples", &g.cov, &c);
    for k in 0..6 {
        assert!(angle_diff(m[k], vec6(&g.mean)[k]).abs() < 0.01 * S6[k]);
    }
    let z = [0.0; 6];
    assert_eq!(vec6(&g.sample(&z)), vec6(&pose6(&vec6(&g.mean))));
}

/// The 7D information form: pseudo-inverses, so the rank-6 covariances every
/// 7D operation produces have an information matrix (MRPT inverts them and
/// returns NaN at identity rotation).
#[test]
fn quaternion_information_form_uses_the_pseudo_inverse() {
    use rigid::gaussian::Pose3DQuatGaussianInf;
    let mut rng = Rng::new(324);
    for k in 0..300 {
        let mean = if k == 0 { Pose3D::identity() } else { random_pose_away_from_lock(&mut rng) };
        let g = pose3d_to_quat(&Pose3DGaussian { mean, cov: random_cov(&mut rng, &S6) }, Conversion::Linear);
        let h = pose3d_to_quat(
            &Pose3DGaussian { mean: random_pose_away_from_lock(&mut rng), cov: random_cov(&mut rng, &S6) },
            Conversion::Linear,
        );
        let (gi, hi) = (Pose3DQuatGaussianInf::from_gaussian(&g), Pose3DQuatGaussianInf::from_gaussian(&h));
        assert!(gi.info.iter().all(|v| v.is_finite()));
        // Moore–Penrose: C Λ C = C and Λ C Λ = Λ.
        let rel = |a: &SMatrix<f64, 7, 7>, b: &SMatrix<f64, 7, 7>| (a - b).amax() / b.amax();
        assert!(rel(&(g.cov * gi.info * g.cov), &g.cov) < 1e-7);
        assert!(rel(&(gi.info * g.cov * gi.info), &gi.info) < 1e-7);
        assert!(rel(&gi.to_gaussian().cov, &g.cov) < 1e-6);
        let c = gi.compose(&hi).unwrap().to_gaussian();
        assert!(rel(&c.cov, &g.compose(&h).unwrap().cov) < 1e-6);
        let i = gi.inverse().unwrap().to_gaussian();
        assert!(rel(&i.cov, &g.inverse().unwrap().cov) < 1e-6);
    }
}

/// The unscented conversion near yaw = ±π: sigma points straddle the wrap; the
/// mean yaw stays at ±π (not 0) and the variance is the input's, as linear.
#[test]
fn unscented_conversion_is_wrap_safe() {
    let mut rng = Rng::new(325);
    let sut = Conversion::Unscented(SutParameters { alpha: 1.0, kappa: 0.0, beta: 2.0 });
    for yaw in [std::f64::consts::PI - 1e-3, -std::f64::consts::PI + 1e-3] {
        let g = Pose3DGaussian { mean: pose6(&[1.0, 2.0, 3.0, yaw, 0.2, 3.1]), cov: random_cov(&mut rng, &S6) };
        let q = pose3d_to_quat(&g, Conversion::Linear);
        let back = quat_to_pose3d(&q, sut).unwrap();
        let lin = quat_to_pose3d(&q, Conversion::Linear).unwrap();
        let (a, b) = (vec6(&back.mean), vec6(&g.mean));
        for k in 3..6 {
            assert!(angle_diff(a[k], b[k]).abs() < 1e-3, "angle {k}: {} vs {}", a[k], b[k]);
        }
        assert!((back.cov - lin.cov).amax() < 0.05 * lin.cov.amax(), "{:e}", (back.cov - lin.cov).amax());
    }
}

/// The entropy with its check from one factorization equals the check
/// followed by the pivoted-LU entropy: the same verdict on every matrix, the
/// same value within 1e-13 where both accept (well conditioned, rank
/// deficient, barely asymmetric, scaled to the ends of the range).
fn entropy_cases<const N: usize>(rng: &mut Rng) -> usize {
    let mut compared = 0;
    for k in 0..3000 {
        let mut a = SMatrix::<f64, N, N>::zeros();
        for v in a.iter_mut() {
            *v = rng.normal();
        }
        let rank = if k % 5 == 0 { N - 1 - k % 3 } else { N };
        for j in rank..N {
            a.column_mut(j).fill(0.0);
        }
        let scale = [1.0, 1e-40, 1e40, 1e-120, 1e120][k % 5];
        let mut c = a * a.transpose() * scale;
        match k % 7 {
            1 => c[(0, 1)] += 1e-12 * c[(0, 0)].abs(), // asymmetric within the tolerance
            2 => c[(1, 1)] -= 0.5 * c[(1, 1)].abs() + 1.0 * scale, // not PSD (most often)
            3 => c[(2, 3.min(N - 1))] = f64::NAN,
            4 => c += SMatrix::<f64, N, N>::identity() * (1e-10 * scale), // barely definite
            _ => {}
        }
        let two = check_covariance(&c).map(|_| covariance_entropy(&c));
        let one = checked_covariance_entropy(&c);
        match (one, two) {
            (Ok(x), Ok(y)) => {
                assert!((x - y).abs() <= 1e-13 * (1.0 + y.abs()), "case {k}: {x} vs {y}");
                compared += 1;
            }
            (Err(x), Err(y)) => assert_eq!(x, y, "case {k}"),
            (x, y) => panic!("case {k}: {x:?} vs {y:?}"),
        }
    }
    compared
}

#[test]
fn entropy_from_one_factorization_equals_the_two_steps() {
    let mut rng = Rng::new(41);
    assert!(entropy_cases::<6>(&mut rng) > 2000);
    assert!(entropy_cases::<7>(&mut rng) > 2000);
}

/// The trace bound that spares the 7D density its eigenvalues never claims a
/// ratio the eigenvalues deny; it holds for the well-conditioned matrices
/// (so the density takes it), and the density's verdict is the eigenvalues'.
#[test]
fn eigenvalue_ratio_bound_is_sound() {
    let mut rng = Rng::new(43);
    let (mut claimed, mut total) = (0, 0);
    for k in 0..4000 {
        // Q·diag(λ)·Qᵀ with λ spread over 10^[0, −spread]; a few rank-deficient.
        let mut a = SMatrix::<f64, 7, 7>::zeros();
        for v in a.iter_mut() {
            *v = rng.normal();
        }
        let q = a.qr().q();
        let spread = [0.0, 2.0, 5.0, 8.0, 9.0, 10.0, 14.0][k % 7];
        let lam = SVector::<f64, 7>::from_fn(|i, _| {
            if k % 11 == 0 && i == 6 { 0.0 } else { 10f64.powf(-spread * rng.uniform(0.0, 1.0)) }
        });
        let c = q * SMatrix::<f64, 7, 7>::from_diagonal(&lam) * q.transpose();
        let s = c.symmetric_part();
        let e = nalgebra::SymmetricEigen::new(s).eigenvalues;
        let (lo, hi) = e.iter().fold((f64::INFINITY, 0.0f64), |(a, b), v| (a.min(*v), b.max(*v)));
        let r = 2e-9;
        if eigenvalue_ratio_above(&s, r) {
            assert!(lo > r * hi, "case {k}: claimed {lo} > {r}·{hi}");
            claimed += 1;
        }
        if spread <= 5.0 && k % 11 != 0 {
            total += 1;
        }
        // The density: SINGULAR exactly where the eigenvalues say so.
        let g = Pose3DQuatGaussian { mean: Pose3DQuat::identity(), cov: c };
        let x = Pose3DQuat { t: Vec3::new(0.01, -0.02, 0.03), q: Quaternion::new(1.0, 0.0, 0.0, 0.0) };
        let singular = lo <= 1e-9 * hi;
        match g.evaluate_pdf(&x, true) {
            Err(CovarianceError::Singular) => {
                assert!(singular || lo < 1e-12 * hi, "case {k}: singular at ratio {}", lo / hi)
            }
            Ok(v) => assert!(!singular && v.is_finite(), "case {k}"),
            Err(e) => panic!("case {k}: {e:?}"),
        }
    }
    assert!(claimed >= total, "the bound held on {claimed} of the {total} well-conditioned matrices");
}
