//! Shared harness: a fixed-seed generator, central finite differences, the
//! edge-case list and error measures. Every test file includes it.
#![allow(dead_code)]

use rigid::{Mat3, Pose3D, Quaternion, Vec3};
use std::f64::consts::{FRAC_PI_2, PI};

/// SplitMix64: deterministic, seedable, no dependency.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E3779B97F4A7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
    /// Standard normal (Box–Muller).
    pub fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.uniform(0.0, 1.0);
        let u2 = self.uniform(0.0, 1.0);
        (-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos()
    }
    pub fn vec3(&mut self, s: f64) -> Vec3 {
        Vec3::new(self.uniform(-s, s), self.uniform(-s, s), self.uniform(-s, s))
    }
    pub fn ypr(&mut self) -> [f64; 3] {
        [self.uniform(-PI, PI), self.uniform(-FRAC_PI_2, FRAC_PI_2), self.uniform(-PI, PI)]
    }
    pub fn pose(&mut self) -> Pose3D {
        let t = self.vec3(10.0);
        let [y, p, r] = self.ypr();
        Pose3D::from_xyz_ypr(t.x, t.y, t.z, y, p, r)
    }
    /// Random quaternion of random norm in [0.5, 2) and either sign of qr.
    pub fn quaternion(&mut self) -> Quaternion {
        loop {
            let a =
                [self.uniform(-1.0, 1.0), self.uniform(-1.0, 1.0), self.uniform(-1.0, 1.0), self.uniform(-1.0, 1.0)];
            let n = a.iter().map(|v| v * v).sum::<f64>().sqrt();
            if n > 0.1 && n < 1.0 {
                let s = self.uniform(0.5, 2.0) / n;
                return Quaternion::from_array(a.map(|v| v * s));
            }
        }
    }
}

/// The edge list of angles (yaw, pitch, roll): identity, 180° turns, pitch =
/// ±(π/2 − 10⁻ᵏ) for k = 1..12 and exactly ±π/2 (with nonzero yaw and roll).
pub fn edge_ypr() -> Vec<[f64; 3]> {
    let mut v = vec![
        [0.0, 0.0, 0.0],
        [PI, 0.0, 0.0],
        [-PI, 0.0, 0.0],
        [0.0, 0.0, PI],
        [PI, 0.0, PI],
        [0.0, PI, 0.0],
        [PI / 2.0, 0.0, PI],
        [1e-12, -1e-12, 1e-12],
        [0.3, FRAC_PI_2, -0.2],
        [0.3, -FRAC_PI_2, -0.2],
        [0.0, FRAC_PI_2, 0.0],
        [0.0, -FRAC_PI_2, 0.0],
    ];
    for k in 1..=12 {
        let d = 10f64.powi(-k);
        v.push([0.3, FRAC_PI_2 - d, -0.2]);
        v.push([-2.5, -(FRAC_PI_2 - d), 1.9]);
    }
    v
}

/// The rotation angles where the SO(3)/SE(3) formulas change regime: 0, tiny,
/// both sides of the series switches at 1e-4 and 1e-2 (and of 1), the bulk,
/// and up to 10⁻³ below π (the log is differentiable there).
pub fn edge_thetas() -> Vec<f64> {
    vec![
        0.0,
        1e-12,
        1e-8,
        1e-4 * (1.0 - 1e-9),
        1e-4,
        1e-2 * (1.0 - 1e-9),
        1e-2,
        1e-2 * (1.0 + 1e-9),
        0.5,
        1.0 - 1e-9,
        1.0,
        2.0,
        PI - 1e-2,
        PI - 1e-3,
    ]
}

/// Edge quaternions: identity, 180° turns about axes and diagonals, exact lock,
/// negative scalar, unnormalized.
pub fn edge_quaternions() -> Vec<Quaternion> {
    let h = std::f64::consts::FRAC_1_SQRT_2;
    vec![
        Quaternion::new(1.0, 0.0, 0.0, 0.0),
        Quaternion::new(-1.0, 0.0, 0.0, 0.0),
        Quaternion::new(0.0, 1.0, 0.0, 0.0),
        Quaternion::new(0.0, 0.0, 1.0, 0.0),
        Quaternion::new(0.0, 0.0, 0.0, 1.0),
        Quaternion::new(0.0, h, h, 0.0),
        Quaternion::new(h, 0.0, h, 0.0),
        Quaternion::new(h, 0.0, -h, 0.0),
        Quaternion::new(-0.5, 0.5, -0.5, 0.5),
        Quaternion::new(3.0, -1.0, 2.0, 0.5),
        Quaternion::new(-0.01, 0.02, 0.03, -0.04),
        Quaternion::new(1e-7, 1.0, 0.0, 0.0),
    ]
}

/// Central-difference Jacobian of f: Rⁿ → Rᵐ at x (step h·max(1,|xᵢ|)).
pub fn numeric_jacobian(f: &dyn Fn(&[f64]) -> Vec<f64>, x: &[f64], h: f64) -> Vec<Vec<f64>> {
    let m = f(x).len();
    let mut j = vec![vec![0.0; x.len()]; m];
    for c in 0..x.len() {
        let step = h * x[c].abs().max(1.0);
        let mut xp = x.to_vec();
        let mut xm = x.to_vec();
        xp[c] += step;
        xm[c] -= step;
        let (fp, fm) = (f(&xp), f(&xm));
        for r in 0..m {
            j[r][c] = (fp[r] - fm[r]) / (2.0 * step);
        }
    }
    j
}

/// Asserts |J − J_fd| ≤ tol·max(1, max|J|) entry-wise, naming the case.
pub fn assert_jacobian<M>(name: &str, analytic: &M, f: &dyn Fn(&[f64]) -> Vec<f64>, x: &[f64], tol: f64)
where
    M: std::ops::Index<(usize, usize), Output = f64>,
{
    let fd = numeric_jacobian(f, x, 1e-6);
    let scale = fd.iter().flatten().fold(1.0f64, |m, v| m.max(v.abs()));
    for (r, row) in fd.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            let a = analytic[(r, c)];
            assert!(
                (a - v).abs() <= tol * scale,
                "{name}: J[{r}][{c}] = {a:e}, finite differences {v:e}, at x = {x:?}"
            );
        }
    }
}

/// Geodesic angle (rad) between two rotations.
pub fn rotation_distance(a: &Mat3, b: &Mat3) -> f64 {
    let d = a.transpose() * b;
    let v = Vec3::new(d[(2, 1)] - d[(1, 2)], d[(0, 2)] - d[(2, 0)], d[(1, 0)] - d[(0, 1)]);
    let s = 0.5 * v.norm();
    let c = 0.5 * (d.trace() - 1.0);
    s.atan2(c)
}

pub fn vec_of(v: &Vec3) -> Vec<f64> {
    vec![v.x, v.y, v.z]
}

/// SO(3) exponential of a rotation vector (for perturbing poses).
pub fn so3_exp(w: &Vec3) -> Mat3 {
    Quaternion::exp(w).rotation_matrix()
}

/// Angle difference wrapped to (−π, π].
pub fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b) % (2.0 * PI);
    if d > PI {
        d - 2.0 * PI
    } else if d <= -PI {
        d + 2.0 * PI
    } else {
        d
    }
}
