//! SO(3) and SE(3) exp, log, V, V⁻¹, J_l, J_l⁻¹ and the SO(3) log's ∂/∂vec(R)
//! (eq. 10.11) against references computed at
//! 80 digits by `scripts/lie_reference.py` (power series, independent of the
//! closed forms), at θ = 0, 10⁻¹²…10⁻¹, the bulk, π − 10⁻ᵏ (k = 1..12), π and
//! both series switch points. Prints the accuracy table (`--nocapture`).
//!
//! Error measure: max |rigid − ref| / max |ref| over the entries (for log:
//! ‖Δω‖/‖ω‖); bound 1e-15, and 2e-15 absolute for θ > 3 (near π); for the
//! SO(3) log's derivative in vec(R) (eq. 10.11), 1e-15/(π − θ)².

#[allow(dead_code)]
#[allow(clippy::approx_constant, reason = "mpmath values of the test angles, not the constants")]
mod data {
    include!("data/lie_reference.rs");
}
mod common;
use common::Rng;
use data::{SE3, SO3};
use rigid::se3::{self, Vec6};
use rigid::{Mat3, Pose3D, Vec3, so3};
use std::collections::BTreeMap;

fn rel(a: &[f64], r: &[f64]) -> f64 {
    let scale = r.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(f64::MIN_POSITIVE);
    a.iter().zip(r).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / scale
}

fn regime(theta: f64) -> &'static str {
    if theta == 0.0 {
        "θ = 0"
    } else if theta <= 0.1 {
        "1e-12 ≤ θ ≤ 0.1"
    } else if theta <= 3.0 {
        "bulk"
    } else if theta < std::f64::consts::PI {
        "π − 10⁻ᵏ"
    } else {
        "π"
    }
}

fn bound(theta: f64) -> f64 {
    if theta > 3.0 { 2e-15 } else { 1e-15 }
}

fn mat(a: &[f64]) -> Mat3 {
    Mat3::from_row_slice(a)
}

fn row_major<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> Vec<f64> {
    (0..R).flat_map(|r| (0..C).map(move |c| m[(r, c)])).collect()
}

#[derive(Default)]
struct Table(BTreeMap<(String, &'static str), f64>);

impl Table {
    fn add(&mut self, name: &str, theta: f64, err: f64) {
        self.add_within(name, theta, err, bound(theta));
    }
    fn add_within(&mut self, name: &str, theta: f64, err: f64, bound: f64) {
        let e = self.0.entry((name.to_string(), regime(theta))).or_insert(0.0);
        *e = e.max(err);
        assert!(err <= bound, "{name} at θ = {theta:e}: error {err:e}");
    }
    /// Prints the table; with `RIGID_LIE_TABLE=path` also writes it there as
    /// Markdown rows (scripts/accuracy.sh puts them in docs/accuracy.md).
    fn print(&self) {
        let regimes = ["θ = 0", "1e-12 ≤ θ ≤ 0.1", "bulk", "π − 10⁻ᵏ", "π"];
        println!("\n{:<18} {}", "function", regimes.map(|r| format!("{r:>18}")).join(""));
        let names: Vec<&String> =
            self.0.keys().map(|(n, _)| n).collect::<std::collections::BTreeSet<_>>().into_iter().collect();
        let mut markdown = format!("| function | {} |\n|---|{}\n", regimes.join(" | "), "---:|".repeat(regimes.len()));
        for n in names {
            let cells: Vec<String> = regimes
                .iter()
                .map(|r| self.0.get(&(n.clone(), *r)).map_or("-".into(), |e| format!("{e:.1e}")))
                .collect();
            println!("{n:<18} {}", cells.iter().map(|c| format!("{c:>18}")).collect::<String>());
            markdown += &format!("| {n} | {} |\n", cells.join(" | "));
        }
        if let Some(path) = std::env::var_os("RIGID_LIE_TABLE") {
            std::fs::write(path, markdown).expect("RIGID_LIE_TABLE");
        }
    }
}

#[test]
fn so3_and_se3_accuracy_table() {
    let mut t = Table::default();
    for c in SO3 {
        let w = Vec3::from(c.w);
        let th = w.norm();
        t.add("SO3 exp", th, rel(&row_major(&so3::exp(&w)), &c.exp));
        t.add("SO3 V = J_l", th, rel(&row_major(&so3::left_jacobian(&w)), &c.jl));
        t.add("SO3 V⁻¹ = J_l⁻¹", th, rel(&row_major(&so3::left_jacobian_inverse(&w)), &c.jl_inv));
        // J_r(ω) = J_l(−ω) = J_l(ω)ᵀ.
        t.add("SO3 J_r", th, rel(&row_major(&so3::right_jacobian(&w).transpose()), &c.jl));
        t.add("SO3 J_r⁻¹", th, rel(&row_major(&so3::right_jacobian_inverse(&w).transpose()), &c.jl_inv));
        // log of the exactly rounded exp(ω) returns ω; at exactly π either sign.
        let l = so3::log(&mat(&c.exp));
        let e = if th == 0.0 {
            l.norm()
        } else if th > 3.0 {
            (l - w).norm().min(if th == std::f64::consts::PI { (l + w).norm() } else { f64::INFINITY })
        } else {
            (l - w).norm() / th
        };
        t.add("SO3 log", th, e);
        // The formal derivative in R's 9 entries, at an R off SO(3) by its
        // rounding: conditioned as (π − θ)⁻², so the bound grows as that; the
        // C ABI refuses the band of SINGULAR_BAND below π (the last rows).
        let pi = std::f64::consts::PI;
        if let Some(d) = c.dlogv.filter(|_| pi - th > rigid::tolerance::SINGULAR_BAND * pi) {
            let err = rel(&row_major(&so3::jacob_dlogv_dv(&mat(&c.exp))), &d);
            t.add_within("SO3 ∂log/∂vec(R)", th, err, (1e-15 / ((pi - th) * (pi - th))).max(1e-15));
        }
    }
    for c in SE3 {
        let xi = Vec6::from(c.xi);
        let th = Vec3::new(c.xi[3], c.xi[4], c.xi[5]).norm();
        let p = se3::exp(&xi);
        let mut e = row_major(&p.rot);
        e.extend([p.t.x, p.t.y, p.t.z]);
        t.add("SE3 exp", th, rel(&e, &c.exp));
        t.add("SE3 J_l", th, rel(&row_major(&se3::left_jacobian(&xi)), &c.jl));
        t.add("SE3 J_l⁻¹", th, rel(&row_major(&se3::left_jacobian_inverse(&xi)), &c.jl_inv));
        let r = Pose3D::from_rotation_translation(mat(&c.exp[..9]), Vec3::new(c.exp[9], c.exp[10], c.exp[11]));
        let l = se3::log(&r);
        let err = if th == std::f64::consts::PI {
            // Either sign of ω; the translation follows it.
            let flip = Vec6::from([c.xi[0], c.xi[1], c.xi[2], -c.xi[3], -c.xi[4], -c.xi[5]]);
            let back = se3::exp(&l);
            (l - xi)
                .amax()
                .min((l - flip).amax())
                .min(rel(&row_major(&back.homogeneous_matrix()), &row_major(&r.homogeneous_matrix())))
        } else {
            (l - xi).norm() / xi.norm().max(1.0)
        };
        t.add("SE3 log", th, err);
    }
    t.print();
}

#[test]
fn log_of_exp_is_identity_on_random_rotation_vectors() {
    let mut rng = Rng::new(0x1234_5678);
    let mut u = || rng.uniform(0.0, 1.0);
    for _ in 0..10_000 {
        let axis = Vec3::new(u() - 0.5, u() - 0.5, u() - 0.5).normalize();
        let th = std::f64::consts::PI * u();
        let w = axis * th;
        let l = so3::log(&so3::exp(&w));
        assert!((l - w).norm() <= 2e-15 * th.max(1.0), "θ = {th}: {:e}", (l - w).norm());
        let xi = Vec6::new(u() * 4.0 - 2.0, u() * 4.0 - 2.0, u() * 4.0 - 2.0, w.x, w.y, w.z);
        let back = se3::log(&se3::exp(&xi));
        assert!((back - xi).norm() <= 4e-15 * xi.norm(), "{:e}", (back - xi).norm());
    }
}
