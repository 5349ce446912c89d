//! Exports with an x86-64 SIMD kernel (`src/simd/`) against their portable
//! path, run explicitly, which other CPUs run: the same status and the same
//! output bits on random poses, the edge angles, signed zeros, non-orthogonal
//! and huge entries (overflow to ±∞ from finite inputs), NaN/±∞ in every
//! double, bad YPR caches, NULLs and aliasing; on error the output is
//! untouched. On a CPU without AVX2 the exports run the portable path too, so
//! these tests would compare it with itself: `the_kernels_run_here` fails
//! there unless `RIGID_NO_SIMD_OK=1` says that is known.

mod common;
use common::{Rng, edge_ypr};
use rigid::ffi::pose3d::*;
use rigid::ffi::rigid_pose3d;
use rigid::ffi::rigid_status::*;

/// Without AVX2 every other test here compares the portable path with itself.
#[test]
fn the_kernels_run_here() {
    if !rigid::simd::available() {
        eprintln!("WARNING: this CPU has no AVX2: tests/kernels.rs compares the portable path with itself");
        assert!(
            std::env::var_os("RIGID_NO_SIMD_OK").is_some(),
            "no AVX2 on this CPU: the SIMD kernels are not tested (set RIGID_NO_SIMD_OK=1 to accept)"
        );
    }
}

const SENTINEL: f64 = 12345.0;

fn from_ypr(t: [f64; 3], a: [f64; 3]) -> rigid_pose3d {
    let mut p = rigid_pose3d::default();
    assert_eq!(
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        unsafe { rigid_pose3d_from_xyz_yaw_pitch_roll(t[0], t[1], t[2], a[0], a[1], a[2], &mut p) },
        RIGID_STATUS_OK
    );
    p
}

/// Random, edge and hand-made poses, each as built (angles cached) and with
/// the cache off.
fn poses(rng: &mut Rng) -> Vec<rigid_pose3d> {
    let mut v = Vec::new();
    for _ in 0..2000 {
        let t = rng.vec3(10.0);
        v.push(from_ypr([t.x, t.y, t.z], rng.ypr()));
    }
    for a in edge_ypr() {
        v.push(from_ypr([0.0, -0.0, 1.0], a));
    }
    let mut signed = from_ypr([-0.0, -0.0, -0.0], [0.0, 0.0, 0.0]);
    signed.rot = [1.0, -0.0, -0.0, -0.0, 1.0, -0.0, -0.0, -0.0, 1.0];
    v.push(signed);
    let mut mixed = signed;
    mixed.rot = [1.0, -0.0, 0.0, 0.0, 1.0, -0.0, -0.0, 0.0, 1.0];
    v.push(mixed);
    let mut sheared = from_ypr([1.0, 2.0, 3.0], [0.3, 0.2, 0.1]);
    sheared.rot = [1.0, 0.5, -0.0, 1e-300, 2.0, 3.0, -4.0, 1e300, -1e300];
    sheared.ypr_cached = 0;
    v.push(sheared);
    let mut huge = from_ypr([1e308, -1e308, 1e308], [1.0, -1.0, 2.0]);
    huge.rot = huge.rot.map(|r| r * 1e300);
    huge.ypr_cached = 0;
    v.push(huge);
    let uncached: Vec<_> = v.iter().map(|p| rigid_pose3d { ypr_cached: 0, ..*p }).collect();
    v.extend(uncached);
    v
}

/// One double of the pose data (x, y, z, rot, angles) set to NaN, ∞ or −∞, and
/// the bad caches: a flag of 2, NaN angles with the flag 0 (ignored) and 1.
fn corrupted(p: &rigid_pose3d) -> Vec<rigid_pose3d> {
    let mut v = Vec::new();
    for k in 0..15 {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut c = *p;
            // SAFETY: the record is #[repr(C)] and starts with the doubles indexed here (layout asserted in ffi/types.rs).
            unsafe { (&mut c as *mut rigid_pose3d as *mut f64).add(k).write(bad) };
            v.push(c);
        }
    }
    v.push(rigid_pose3d { ypr_cached: 2, ..*p });
    v.push(rigid_pose3d { ypr_cached: 0, pitch: f64::NAN, ..*p });
    v.push(rigid_pose3d { ypr_cached: 1, roll: f64::NAN, ..*p });
    v
}

type Binary =
    unsafe extern "C" fn(*const rigid_pose3d, *const rigid_pose3d, *mut rigid_pose3d) -> rigid::ffi::rigid_status;
type Portable = unsafe fn(*const rigid_pose3d, *const rigid_pose3d, *mut rigid_pose3d) -> rigid::ffi::rigid_status;

fn bits(p: &rigid_pose3d) -> [u64; 16] {
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
    unsafe { std::mem::transmute_copy(p) }
}

fn same_binary(f: Binary, g: Portable, a: &rigid_pose3d, b: &rigid_pose3d, what: &str) {
    let fill = rigid_pose3d { x: SENTINEL, rot: [SENTINEL; 9], ..Default::default() };
    let (mut x, mut y) = (fill, fill);
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
    let (s, t) = unsafe { (f(a, b, &mut x), g(a, b, &mut y)) };
    assert_eq!(s, t, "{what}: status");
    assert_eq!(bits(&x), bits(&y), "{what}: output");
    if s != RIGID_STATUS_OK {
        assert_eq!(bits(&x), bits(&fill), "{what}: written on error");
    }
    // In place on either side.
    let (mut a1, mut a2, mut b1, mut b2) = (*a, *a, *b, *b);
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
    let (s1, t1) = unsafe { (f(&a1, b, &mut a1), g(&a2, b, &mut a2)) };
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
    let (s2, t2) = unsafe { (f(a, &b1, &mut b1), g(a, &b2, &mut b2)) };
    assert_eq!((s1, bits(&a1)), (t1, bits(&a2)), "{what}: out = a");
    assert_eq!((s2, bits(&b1)), (t2, bits(&b2)), "{what}: out = b");
}

#[test]
fn pose3d_compose_from_kernel_equals_portable_path() {
    let mut rng = Rng::new(700);
    let v = poses(&mut rng);
    let f: Binary = rigid_pose3d_compose_from;
    let g: Portable = compose_from_portable;
    for (i, a) in v.iter().enumerate() {
        let b = &v[(i * 7 + 3) % v.len()];
        same_binary(f, g, a, b, &format!("pair {i}"));
        if i % 97 == 0 {
            for c in corrupted(a) {
                same_binary(f, g, &c, b, &format!("pair {i}, a corrupted"));
                same_binary(f, g, b, &c, &format!("pair {i}, b corrupted"));
                same_binary(f, g, &c, &c, &format!("pair {i}, both corrupted"));
            }
        }
    }
    // The hand-made poses (signed zeros, shear, huge) and the edges with each other.
    let special = &v[2000..v.len() / 2];
    for (i, a) in special.iter().enumerate() {
        for (j, b) in special.iter().enumerate() {
            same_binary(f, g, a, b, &format!("special {i} {j}"));
        }
    }
    let p = v[0];
    let mut out = p;
    let null = std::ptr::null::<rigid_pose3d>();
    for (a, b, o) in [(null, &p as *const _, &mut out as *mut _), (&p, null, &mut out), (&p, &p, std::ptr::null_mut())]
    {
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        assert_eq!(unsafe { (f(a, b, o), g(a, b, o)) }, (RIGID_STATUS_NULL_ARGUMENT, RIGID_STATUS_NULL_ARGUMENT));
    }
    // Precedence: a bad cache of `a` before a NULL `b` or bad values of `b`.
    let bad_flag = rigid_pose3d { ypr_cached: 7, ..p };
    let nan_rot = rigid_pose3d { rot: [f64::NAN; 9], ..p };
    for (a, b) in [(&bad_flag as *const _, null), (&nan_rot, &bad_flag), (&bad_flag, &nan_rot)] {
        let (mut x, mut y) = (p, p);
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        assert_eq!(unsafe { f(a, b, &mut x) }, unsafe { g(a, b, &mut y) });
    }
}

/// `rigid_pose3d_compose_from_n` (AVX2 validation pass and kernel) against its
/// portable path: 301 random pairs (odd: the last record is the validation
/// pass's tail), the same with one bad record of each kind
/// at the start, in the middle and at the end of either side, in place on
/// either side, and n = 1, 2, 3 (the validation pass takes records in twos).
#[test]
fn pose3d_compose_from_n_kernel_equals_portable_path() {
    use rigid::ffi::batch::{compose_from_n_portable, rigid_pose3d_compose_from_n};
    let mut rng = Rng::new(701);
    let all = poses(&mut rng);
    let n = 301;
    // The hand-made records (signed zeros, shear, huge entries; cached and
    // not) at the end of each half of `all`, then a spread of the rest.
    let half = all.len() / 2;
    let special: Vec<_> = (1..=4).flat_map(|k| [all[half - k], all[all.len() - k]]).collect();
    let pick = |k: usize, step: usize, shift: usize| {
        special.get(k).copied().unwrap_or_else(|| all[(k * step + shift) % all.len()])
    };
    let a: Vec<_> = (0..n).map(|k| pick(k, 13, 0)).collect();
    let b: Vec<_> = (0..n).map(|k| pick((k + 3) % n, 29, 5)).collect();
    let fill = rigid_pose3d { x: SENTINEL, ..Default::default() };
    let run = |x: &[rigid_pose3d], y: &[rigid_pose3d], m: usize, what: &str| {
        let (mut o1, mut o2) = (vec![fill; m], vec![fill; m]);
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        let s1 = unsafe { rigid_pose3d_compose_from_n(x.as_ptr(), y.as_ptr(), o1.as_mut_ptr(), m) };
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        let s2 = unsafe { compose_from_n_portable(x.as_ptr(), y.as_ptr(), o2.as_mut_ptr(), m) };
        assert_eq!(s1, s2, "{what}: status");
        for k in 0..m {
            assert_eq!(bits(&o1[k]), bits(&o2[k]), "{what}: pair {k}");
        }
        for (side, mut z1) in [(0, x.to_vec()), (1, y.to_vec())] {
            let mut z2 = z1.clone();
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            let (s1, s2) = unsafe {
                if side == 0 {
                    (
                        rigid_pose3d_compose_from_n(z1.as_ptr(), y.as_ptr(), z1.as_mut_ptr(), m),
                        compose_from_n_portable(z2.as_ptr(), y.as_ptr(), z2.as_mut_ptr(), m),
                    )
                } else {
                    (
                        rigid_pose3d_compose_from_n(x.as_ptr(), z1.as_ptr(), z1.as_mut_ptr(), m),
                        compose_from_n_portable(x.as_ptr(), z2.as_ptr(), z2.as_mut_ptr(), m),
                    )
                }
            };
            assert_eq!(s1, s2, "{what}: in place {side}");
            assert!(z1.iter().zip(&z2).all(|(u, v)| bits(u) == bits(v)), "{what}: in place {side}");
        }
        s1
    };
    // The huge and sheared records overflow against some partners: both paths
    // reject the whole batch before writing. Without them, every pair is OK.
    assert_eq!(run(&a, &b, n, "overflowing"), RIGID_STATUS_NOT_REPRESENTABLE);
    let tame = |r: &rigid_pose3d| r.rot.iter().chain(&[r.x, r.y, r.z]).all(|v| v.abs() < 1e150);
    let (a, b): (Vec<_>, Vec<_>) = a.iter().zip(&b).filter(|(x, y)| tame(x) && tame(y)).map(|(x, y)| (*x, *y)).unzip();
    let n = a.len();
    assert!(n > 250);
    assert_eq!(run(&a, &b, n, "clean"), RIGID_STATUS_OK);
    for m in 1..4 {
        run(&a, &b, m, &format!("n = {m}"));
    }
    let mut failures = 0;
    for pos in [0, 1, n / 2, n - 2, n - 1] {
        for c in corrupted(&a[pos]) {
            for side in 0..2 {
                let (mut x, mut y) = (a.clone(), b.clone());
                if side == 0 {
                    x[pos] = c
                } else {
                    y[pos] = c
                }
                failures +=
                    (run(&x, &y, n, &format!("bad record at {pos} on side {side}")) != RIGID_STATUS_OK) as usize;
            }
        }
    }
    assert!(failures > 200, "the corruptions must mostly fail: {failures}");
}

/// Quaternion poses: unit and raw quaternions (norms 0.5–2, both signs of qr),
/// the unit band's edges, norms near the 1e±300 range ends and beyond (the
/// portable path rescales those), zero, signed zeros, quarter and half turns,
/// huge translations.
fn quat_poses(rng: &mut Rng) -> Vec<rigid::ffi::rigid_pose3d_quat> {
    use rigid::ffi::rigid_pose3d_quat as Q;
    let mut v = Vec::new();
    for k in 0..2000 {
        let t = rng.vec3(10.0);
        let q = if k % 2 == 0 { rng.quaternion().normalize().unwrap() } else { rng.quaternion() };
        v.push(Q { x: t.x, y: t.y, z: t.z, qr: q.r, qx: q.x, qy: q.y, qz: q.z });
    }
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let edges = [
        [1.0, 0.0, 0.0, 0.0],
        [-1.0, -0.0, 0.0, -0.0],
        [0.0, 1.0, 0.0, 0.0],
        [h, 0.0, 0.0, h],
        [0.0, -0.0, -h, h],
        [1.0 + 3.7e-9, 0.0, 0.0, 0.0],
        [1.0 + 1.9e-9, 0.0, 0.0, 0.0],
        [1e-150, 1e-151, 0.0, 0.0],
        [1.1e-150, 0.0, 0.0, 0.0],
        [1e150, 0.0, -1e149, 0.0],
        [0.9e150, 0.0, 0.0, 0.0],
        [1e-200, 1e-200, 0.0, 0.0],
        [1e-152, 0.0, 3e-153, 0.0],
        [1e-158, 2e-159, 0.0, -1e-159],
        [1e200, 0.0, 1e200, 0.0],
        [0.0, 0.0, 0.0, 0.0],
    ];
    for q in edges {
        for t in [[0.0, -0.0, 0.0], [1.0, 2.0, 3.0], [1e308, -1e308, 1e308]] {
            v.push(Q { x: t[0], y: t[1], z: t[2], qr: q[0], qx: q[1], qy: q[2], qz: q[3] });
        }
    }
    v
}

fn quat_bits(p: &rigid::ffi::rigid_pose3d_quat) -> [u64; 7] {
    [p.x, p.y, p.z, p.qr, p.qx, p.qy, p.qz].map(f64::to_bits)
}

#[test]
fn pose3d_quat_compose_from_kernel_equals_portable_path() {
    use rigid::ffi::pose3d_quat::{quat_compose_from_portable, rigid_pose3d_quat_compose_from};
    use rigid::ffi::rigid_pose3d_quat as Q;
    let mut rng = Rng::new(702);
    let v = quat_poses(&mut rng);
    let fill = Q { x: SENTINEL, qr: SENTINEL, ..Default::default() };
    let same = |a: &Q, b: &Q, what: &str| {
        let (mut x, mut y) = (fill, fill);
        let (s, t) =
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            unsafe { (rigid_pose3d_quat_compose_from(a, b, &mut x), quat_compose_from_portable(a, b, &mut y)) };
        assert_eq!(s, t, "{what}: status");
        assert_eq!(quat_bits(&x), quat_bits(&y), "{what}: output");
        if s != RIGID_STATUS_OK {
            assert_eq!(quat_bits(&x), quat_bits(&fill), "{what}: written on error");
        }
        let (mut a1, mut a2, mut b1, mut b2) = (*a, *a, *b, *b);
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        let r = unsafe {
            [
                rigid_pose3d_quat_compose_from(&a1, b, &mut a1),
                quat_compose_from_portable(&a2, b, &mut a2),
                rigid_pose3d_quat_compose_from(a, &b1, &mut b1),
                quat_compose_from_portable(a, &b2, &mut b2),
            ]
        };
        assert_eq!((r[0], quat_bits(&a1)), (r[1], quat_bits(&a2)), "{what}: out = a");
        assert_eq!((r[2], quat_bits(&b1)), (r[3], quat_bits(&b2)), "{what}: out = b");
    };
    for (i, a) in v.iter().enumerate() {
        same(a, &v[(i * 7 + 3) % v.len()], &format!("pair {i}"));
    }
    let special = &v[2000..];
    for (i, a) in special.iter().enumerate() {
        for (j, b) in special.iter().enumerate() {
            same(a, b, &format!("special {i} {j}"));
        }
    }
    for (i, a) in v.iter().enumerate().step_by(97) {
        for k in 0..7 {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut c = *a;
                // SAFETY: the record is #[repr(C)] and starts with the doubles indexed here (layout asserted in ffi/types.rs).
                unsafe { (&mut c as *mut Q as *mut f64).add(k).write(bad) };
                same(&c, &v[i + 1], &format!("pair {i}, a[{k}] = {bad}"));
                same(&v[i + 1], &c, &format!("pair {i}, b[{k}] = {bad}"));
            }
        }
    }
    let null = std::ptr::null::<Q>();
    let mut out = fill;
    for (a, b, o) in
        [(null, &v[0] as *const Q, &mut out as *mut Q), (&v[0], null, &mut out), (&v[0], &v[1], std::ptr::null_mut())]
    {
        assert_eq!(
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            unsafe { (rigid_pose3d_quat_compose_from(a, b, o), quat_compose_from_portable(a, b, o)) },
            (RIGID_STATUS_NULL_ARGUMENT, RIGID_STATUS_NULL_ARGUMENT)
        );
    }
}

#[test]
fn pose3d_quat_point_kernels_equal_portable_path() {
    use rigid::ffi::pose3d_quat::{
        quat_point_portable, rigid_pose3d_quat_compose_point, rigid_pose3d_quat_inverse_compose_point,
    };
    use rigid::ffi::{rigid_point3d as P, rigid_pose3d_quat as Q};
    let mut rng = Rng::new(703);
    let v = quat_poses(&mut rng);
    let mut points: Vec<P> = (0..500)
        .map(|_| {
            let l = rng.vec3(20.0);
            P { x: l.x, y: l.y, z: l.z }
        })
        .collect();
    for w in [
        [0.0, -0.0, 0.0],
        [1e308, 1e308, -1e308],
        [-0.0, -0.0, -0.0],
        [f64::NAN, 0.0, 1.0],
        [0.0, f64::INFINITY, 1.0],
        [1.0, 2.0, f64::NEG_INFINITY],
    ] {
        points.push(P { x: w[0], y: w[1], z: w[2] });
    }
    let fill = P { x: SENTINEL, y: SENTINEL, z: SENTINEL };
    let bits = |p: &P| [p.x, p.y, p.z].map(f64::to_bits);
    let null = std::ptr::null_mut();
    for inverse in [false, true] {
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        let kernel = |p: *const Q, l: *const P, o: *mut P| unsafe {
            if inverse {
                rigid_pose3d_quat_inverse_compose_point(p, l, o, null, null)
            } else {
                rigid_pose3d_quat_compose_point(p, l, o, null, null)
            }
        };
        let same = |p: &Q, l: &P, what: &str| {
            let (mut x, mut y) = (fill, fill);
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            let (s, t) = (kernel(p, l, &mut x), unsafe { quat_point_portable(p, l, &mut y, inverse) });
            assert_eq!(s, t, "{what}: status");
            assert_eq!(bits(&x), bits(&y), "{what}: output");
            if s != RIGID_STATUS_OK {
                assert_eq!(bits(&x), bits(&fill), "{what}: written on error");
            }
            let (mut l1, mut l2) = (*l, *l);
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            let (s1, s2) = (kernel(p, &l1, &mut l1), unsafe { quat_point_portable(p, &l2, &mut l2, inverse) });
            assert_eq!((s1, bits(&l1)), (s2, bits(&l2)), "{what}: in place");
        };
        for (i, p) in v.iter().enumerate() {
            same(p, &points[i % points.len()], &format!("inverse={inverse} pose {i}"));
        }
        for (i, p) in v[2000..].iter().enumerate() {
            for (j, l) in points[495..].iter().enumerate() {
                same(p, l, &format!("inverse={inverse} special {i} point {j}"));
            }
        }
        for (i, p) in v.iter().enumerate().step_by(101) {
            for k in 0..7 {
                for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    let mut c = *p;
                    // SAFETY: the record is #[repr(C)] and starts with the doubles indexed here (layout asserted in ffi/types.rs).
                    unsafe { (&mut c as *mut Q as *mut f64).add(k).write(bad) };
                    same(&c, &points[i % 400], &format!("inverse={inverse} pose {i}, [{k}] = {bad}"));
                }
            }
        }
        let mut o = fill;
        for (p, l, out) in [
            (std::ptr::null(), &points[0] as *const P, &mut o as *mut P),
            (&v[0], std::ptr::null(), &mut o),
            (&v[0], &points[0], std::ptr::null_mut()),
        ] {
            assert_eq!(
                // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                (kernel(p, l, out), unsafe { quat_point_portable(p, l, out, inverse) }),
                (RIGID_STATUS_NULL_ARGUMENT, RIGID_STATUS_NULL_ARGUMENT)
            );
        }
    }
}

#[test]
fn quaternion_cross_product_kernel_equals_portable_path() {
    use rigid::ffi::quaternion::*;
    use rigid::ffi::rigid_quaternion as R;
    let mut rng = Rng::new(704);
    let quats: Vec<R> = quat_poses(&mut rng).iter().map(|p| R { qr: p.qr, qx: p.qx, qy: p.qy, qz: p.qz }).collect();
    let qbits = |q: &R| [q.qr, q.qx, q.qy, q.qz].map(f64::to_bits);
    let qfill = R { qr: SENTINEL, ..Default::default() };
    let mut corrupted = Vec::new();
    for q in quats.iter().step_by(211) {
        for k in 0..4 {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut c = [q.qr, q.qx, q.qy, q.qz];
                c[k] = bad;
                corrupted.push(R { qr: c[0], qx: c[1], qy: c[2], qz: c[3] });
            }
        }
    }
    let all: Vec<R> = quats.iter().chain(&corrupted).copied().collect();
    for (i, a) in all.iter().enumerate() {
        let b = &all[(i * 7 + 3) % all.len()];
        for (x, y) in [(a, b), (b, a)] {
            let (mut o1, mut o2) = (qfill, qfill);
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            let s = unsafe { (rigid_quaternion_cross_product(x, y, &mut o1), cross_product_portable(x, y, &mut o2)) };
            assert_eq!((s.0, qbits(&o1)), (s.1, qbits(&o2)), "cross product {i}");
            if s.0 != RIGID_STATUS_OK {
                assert_eq!(qbits(&o1), qbits(&qfill), "cross product {i}: written on error");
            }
        }
        let (mut a1, mut a2) = (*a, *a);
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        let s = unsafe { (rigid_quaternion_cross_product(&a1, b, &mut a1), cross_product_portable(&a2, b, &mut a2)) };
        assert_eq!((s.0, qbits(&a1)), (s.1, qbits(&a2)), "cross product {i} in place");
    }
    let null = std::ptr::null_mut::<R>();
    let mut o = qfill;
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
    unsafe {
        assert_eq!(
            rigid_quaternion_cross_product(null, &quats[0], &mut o),
            cross_product_portable(null, &quats[0], &mut o)
        );
        assert_eq!(rigid_quaternion_cross_product(&quats[0], &quats[1], null), RIGID_STATUS_NULL_ARGUMENT);
    }
}
