//! `trig::sin_cos` against sin and cos at 60 digits (`scripts/trig_reference.py`,
//! mpmath): pose angles, half angles, tiny and huge inputs, the doubles
//! nearest k·π/2 for k < 2²⁰ and both sides of every quadrant boundary.
//! Error in ulps of the exact value, with the fraction the reference keeps.

mod common;
use common::Rng;
use rigid::trig::sin_cos;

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
