//! `trig::sin_cos` against sin and cos at 60 digits (`scripts/trig_reference.py`,
//! mpmath): pose angles, half angles, tiny and huge inputs, the doubles
//! nearest k·π/2 for k < 2²⁰ and both sides of every quadrant boundary; and
//! `trig::atan2` against atan2 (`--atan2`). Error in ulps of the exact value,
//! with the fraction the reference keeps.

mod common;
use common::Rng;
use rigid::trig::{atan2, sin_cos};

fn ulps(got: f64, rounded: f64, rest: f64) -> f64 {
    if rounded == 0.0 {
        return if got == 0.0 { 0.0 } else { f64::INFINITY };
    }
    // got − exact = (got − rounded) − rest, exact for got within a few ulps.
    let ulp = f64::from_bits(rounded.abs().to_bits() + 1) - rounded.abs();
    ((got - rounded) - rest).abs() / ulp
}

/// Also libm's `f64::sin_cos` on the same inputs, for the table that
/// `RIGID_TRIG_TABLE=path` writes (scripts/accuracy.sh puts it in
/// docs/accuracy.md).
#[test]
fn within_one_ulp_of_mpmath() {
    let text = include_str!("data/trig_reference.txt");
    let mut worst = [0.0f64; 4];
    let mut n = 0;
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let v: Vec<f64> = line.split(' ').map(|f| f.parse().unwrap()).collect();
        let (s, c) = sin_cos(v[0]);
        let (es, ec) = (ulps(s, v[1], v[2]), ulps(c, v[3], v[4]));
        assert!(es < 1.0 && ec < 1.0, "x = {:e}: sin {s:e} ({es} ulp), cos {c:e} ({ec} ulp)", v[0]);
        let (ls, lc) = v[0].sin_cos();
        for (w, e) in worst.iter_mut().zip([es, ec, ulps(ls, v[1], v[2]), ulps(lc, v[3], v[4])]) {
            *w = w.max(e);
        }
        n += 1;
    }
    assert!(n > 13_000, "{n} reference lines");
    let rows = format!(
        "| sin | {n} | {:.3} | {:.3} |\n| cos | {n} | {:.3} | {:.3} |\n",
        worst[0], worst[2], worst[1], worst[3]
    );
    print!("{rows}");
    if let Ok(path) = std::env::var("RIGID_TRIG_TABLE") {
        std::fs::write(path, rows).unwrap();
    }
}

#[test]
fn within_one_ulp_of_libm_on_a_million_pose_angles() {
    let mut rng = Rng::new(0x9E37_79B9_7F4A_7C15);
    for _ in 0..1_000_000 {
        let x = rng.uniform(-2.0, 2.0) * core::f64::consts::PI;
        let (s, c) = sin_cos(x);
        let (ls, lc) = x.sin_cos();
        for (a, b) in [(s, ls), (c, lc)] {
            let ulp = f64::from_bits(b.abs().to_bits() + 1) - b.abs();
            assert!((a - b).abs() <= ulp, "x = {x:e}: {a:e} against libm {b:e}");
        }
    }
}

/// Within 2 ulp of atan2 at 60 digits over the circle at every scale, at
/// |y| = |x| and near the axes and ±π; libm's worst on the same lines beside
/// it, for the table that `RIGID_ATAN2_TABLE=path` writes (scripts/accuracy.sh).
#[test]
fn atan2_within_two_ulp_of_mpmath() {
    let text = include_str!("data/atan2_reference.txt");
    let (mut worst, mut libm, mut n) = (0.0f64, 0.0f64, 0);
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let v: Vec<f64> = line.split(' ').map(|f| f.parse().unwrap()).collect();
        let e = ulps(atan2(v[0], v[1]), v[2], v[3]);
        assert!(e <= 2.0, "atan2({:e}, {:e}) = {:e}: {e} ulp", v[0], v[1], atan2(v[0], v[1]));
        worst = worst.max(e);
        libm = libm.max(ulps(v[0].atan2(v[1]), v[2], v[3]));
        n += 1;
    }
    assert!(n > 14_000, "{n} reference lines");
    let row = format!("| atan2 | {n} | {worst:.3} | {libm:.3} |\n");
    print!("{row}");
    if let Ok(path) = std::env::var("RIGID_ATAN2_TABLE") {
        std::fs::write(path, row).unwrap();
    }
}

/// Zeros of either sign, infinities and NaN give libm's value bit for bit;
/// a million pose angles' (sin, cos) at scales 1e-200 to 1e200 within 2 ulp
/// of libm.
#[test]
fn atan2_is_libm_s_at_the_edges() {
    let edges = [0.0, -0.0, 1.0, -1.0, 5e-324, -5e-324, f64::MAX, f64::INFINITY, f64::NEG_INFINITY, f64::NAN];
    for y in edges {
        for x in edges {
            let (a, b) = (atan2(y, x), y.atan2(x));
            let special = |v: f64| v == 0.0 || !v.is_finite();
            let ok = if special(y) || special(x) {
                a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
            } else {
                (a - b).abs() <= 2.0 * (f64::from_bits(b.abs().to_bits() + 1) - b.abs())
            };
            assert!(ok, "atan2({y:e}, {x:e}) = {a:e}, libm {b:e}");
        }
    }
    let mut rng = Rng::new(0x2545_F491_4F6C_DD1D);
    for _ in 0..1_000_000 {
        let t = rng.uniform(-1.0, 1.0) * core::f64::consts::PI;
        let k = 10f64.powf(rng.uniform(-200.0, 200.0));
        let (y, x) = (k * t.sin(), k * t.cos());
        let (a, b) = (atan2(y, x), y.atan2(x));
        let ulp = f64::from_bits(b.abs().to_bits() + 1) - b.abs();
        assert!((a - b).abs() <= 2.0 * ulp, "atan2({y:e}, {x:e}) = {a:e} against libm {b:e}");
    }
}
