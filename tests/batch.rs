//! Batch exports against N single calls, bit for bit: AoS (stride 3), padded
//! (stride 4), SoA (stride 1), in place, unaligned buffers, N = 1 and N = 0,
//! plus bad strides and overlapping outputs.

mod common;
use common::*;
use rigid::ffi::batch::*;
use rigid::ffi::camera::{rigid_pinhole, rigid_pinhole_project};
use rigid::ffi::pose3d::*;
use rigid::ffi::pose3d_quat::*;
use rigid::ffi::se3::{rigid_se3_exp, rigid_se3_log};
use rigid::ffi::status::rigid_status::{self, *};
use rigid::ffi::{rigid_point3d, rigid_pose3d, rigid_pose3d_quat};

fn pose(rng: &mut Rng) -> rigid_pose3d {
    rigid_pose3d::from_core(&rng.pose())
}

/// n points as AoS with `stride` doubles per point, starting `offset` bytes
/// into a byte buffer (offset 1 makes every double unaligned).
struct Buf {
    bytes: Vec<u8>,
    offset: usize,
    stride: usize,
}

impl Buf {
    fn new(n: usize, stride: usize, offset: usize) -> Self {
        Buf { bytes: vec![0u8; 8 * stride * n.max(1) + 16], offset, stride }
    }
    fn ptr(&mut self, coord: usize) -> *mut f64 {
        // SAFETY: the offset stays inside the test's buffer, sized for the points it holds.
        unsafe { self.bytes.as_mut_ptr().add(self.offset + 8 * coord).cast::<f64>() }
    }
    fn set(&mut self, k: usize, p: [f64; 3]) {
        for (c, v) in p.into_iter().enumerate() {
            // SAFETY: the offset stays inside the test's buffer, sized for the points it holds.
            unsafe { self.ptr(c).add(k * self.stride).write_unaligned(v) };
        }
    }
    fn get(&mut self, k: usize) -> [f64; 3] {
        // SAFETY: the offset stays inside the test's buffer, sized for the points it holds.
        std::array::from_fn(|c| unsafe { self.ptr(c).add(k * self.stride).read_unaligned() })
    }
    fn view(&mut self) -> rigid_points {
        rigid_points { x: self.ptr(0), y: self.ptr(1), z: self.ptr(2), stride: self.stride }
    }
    fn view_mut(&mut self) -> rigid_points_mut {
        rigid_points_mut { x: self.ptr(0), y: self.ptr(1), z: self.ptr(2), stride: self.stride }
    }
}

fn single(p: &rigid_pose3d, l: [f64; 3], inverse: bool) -> ([f64; 3], [f64; 9], [f64; 18]) {
    let (mut g, mut a, mut b) = (rigid_point3d::default(), [0.0; 9], [0.0; 18]);
    let l = rigid_point3d { x: l[0], y: l[1], z: l[2] };
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
    let s = unsafe {
        if inverse {
            rigid_pose3d_inverse_compose_point(p, &l, &mut g, a.as_mut_ptr(), b.as_mut_ptr(), std::ptr::null_mut())
        } else {
            rigid_pose3d_compose_point(p, &l, &mut g, a.as_mut_ptr(), b.as_mut_ptr(), std::ptr::null_mut(), 0)
        }
    };
    assert_eq!(s, RIGID_STATUS_OK);
    ([g.x, g.y, g.z], a, b)
}

#[test]
fn pose3d_points_equal_single_calls_bit_for_bit() {
    let mut rng = Rng::new(600);
    for &(n, stride, offset) in &[(1usize, 3usize, 0usize), (257, 3, 0), (300, 4, 0), (301, 3, 1), (64, 4, 3)] {
        for inverse in [false, true] {
            let p = pose(&mut rng);
            let mut input = Buf::new(n, stride, offset);
            for k in 0..n {
                let v = rng.vec3(10.0);
                input.set(k, [v.x, v.y, v.z]);
            }
            let mut out = Buf::new(n, stride, offset);
            let (mut ja, mut jb) = (vec![0.0; 9 * n], vec![0.0; 18 * n]);
            let f = if inverse { rigid_pose3d_inverse_compose_points } else { rigid_pose3d_compose_points };
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            let s = unsafe { f(&p, n, &input.view(), &out.view_mut(), ja.as_mut_ptr(), jb.as_mut_ptr()) };
            assert_eq!(s, RIGID_STATUS_OK);
            for k in 0..n {
                let (g, a, b) = single(&p, input.get(k), inverse);
                assert_eq!(out.get(k).map(f64::to_bits), g.map(f64::to_bits), "n={n} stride={stride} k={k}");
                assert_eq!(ja[9 * k..9 * k + 9], a);
                assert_eq!(jb[18 * k..18 * k + 18], b);
            }
            // In place, without Jacobians.
            let mut io = Buf::new(n, stride, offset);
            for k in 0..n {
                let v = input.get(k);
                io.set(k, v);
            }
            let view = io.view();
            let view_mut = io.view_mut();
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            let s = unsafe { f(&p, n, &view, &view_mut, std::ptr::null_mut(), std::ptr::null_mut()) };
            assert_eq!(s, RIGID_STATUS_OK);
            for k in 0..n {
                assert_eq!(io.get(k), out.get(k));
            }
        }
    }
}

#[test]
fn soa_views_and_quaternion_poses() {
    let mut rng = Rng::new(601);
    let n = 500;
    let (xs, ys, zs): (Vec<f64>, Vec<f64>, Vec<f64>) = (0..n)
        .map(|_| {
            let v = rng.vec3(10.0);
            (v.x, (v.y, v.z))
        })
        .map(|(a, (b, c))| (a, b, c))
        .fold((vec![], vec![], vec![]), |(mut a, mut b, mut c), (x, y, z)| {
            a.push(x);
            b.push(y);
            c.push(z);
            (a, b, c)
        });
    let input = rigid_points { x: xs.as_ptr(), y: ys.as_ptr(), z: zs.as_ptr(), stride: 1 };
    let (mut ox, mut oy, mut oz) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let out = rigid_points_mut { x: ox.as_mut_ptr(), y: oy.as_mut_ptr(), z: oz.as_mut_ptr(), stride: 1 };
    let q = rigid_pose3d_quat::from_core(&rigid::Pose3DQuat { t: rng.vec3(5.0), q: rng.quaternion() });
    for inverse in [false, true] {
        let mut jb = vec![0.0; 21 * n];
        let f = if inverse { rigid_pose3d_quat_inverse_compose_points } else { rigid_pose3d_quat_compose_points };
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        assert_eq!(unsafe { f(&q, n, &input, &out, std::ptr::null_mut(), jb.as_mut_ptr()) }, RIGID_STATUS_OK);
        for k in 0..n {
            let l = rigid_point3d { x: xs[k], y: ys[k], z: zs[k] };
            let (mut g, mut b) = (rigid_point3d::default(), [0.0; 21]);
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            let s = unsafe {
                if inverse {
                    rigid_pose3d_quat_inverse_compose_point(&q, &l, &mut g, std::ptr::null_mut(), b.as_mut_ptr())
                } else {
                    rigid_pose3d_quat_compose_point(&q, &l, &mut g, std::ptr::null_mut(), b.as_mut_ptr())
                }
            };
            assert_eq!(s, RIGID_STATUS_OK);
            assert_eq!([ox[k], oy[k], oz[k]].map(f64::to_bits), [g.x, g.y, g.z].map(f64::to_bits));
            assert_eq!(jb[21 * k..21 * k + 21], b);
        }
    }
}

#[test]
fn bad_strides_overlap_and_empty_batches() {
    let mut rng = Rng::new(602);
    let p = pose(&mut rng);
    let mut a = vec![1.0; 40];
    let mut b = vec![0.0; 40];
    let bp = b.as_mut_ptr();
    let view = |v: &mut Vec<f64>, s: usize| rigid_points {
        x: v.as_ptr(),
        // SAFETY: the offset stays inside the test's buffer, sized for the points it holds.
        y: unsafe { v.as_ptr().add(1) },
        // SAFETY: the offset stays inside the test's buffer, sized for the points it holds.
        z: unsafe { v.as_ptr().add(2) },
        stride: s,
    };
    let view_mut =
        // SAFETY: the offset stays inside the test's buffer, sized for the points it holds.
        |p: *mut f64, s: usize| rigid_points_mut { x: p, y: unsafe { p.add(1) }, z: unsafe { p.add(2) }, stride: s };
    let null = std::ptr::null_mut();
    let call = |i: &rigid_points, o: &rigid_points_mut, n: usize, j: *mut f64| -> rigid_status {
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        unsafe { rigid_pose3d_compose_points(&p, n, i, o, j, null) }
    };
    // N = 0: OK, nothing touched, NULL views allowed.
    assert_eq!(
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        unsafe { rigid_pose3d_compose_points(&p, 0, std::ptr::null(), std::ptr::null(), null, null) },
        RIGID_STATUS_OK
    );
    // Stride 0, or outputs that share elements (stride 2 interleaves x with z).
    assert_eq!(call(&view(&mut a, 0), &view_mut(bp, 3), 10, null), RIGID_STATUS_INVALID_ARGUMENT);
    assert_eq!(call(&view(&mut a, 3), &view_mut(bp, 0), 10, null), RIGID_STATUS_INVALID_ARGUMENT);
    assert_eq!(call(&view(&mut a, 3), &view_mut(bp, 2), 10, null), RIGID_STATUS_INVALID_ARGUMENT);
    // Output shifted over the input (not exactly in place).
    let ap = a.as_mut_ptr();
    // SAFETY: the offset stays inside the test's buffer, sized for the points it holds.
    assert_eq!(call(&view(&mut a, 3), &view_mut(unsafe { ap.add(3) }, 3), 10, null), RIGID_STATUS_INVALID_ARGUMENT);
    // A Jacobian array over the output points.
    assert_eq!(call(&view(&mut a, 3), &view_mut(bp, 3), 4, bp), RIGID_STATUS_INVALID_ARGUMENT);
    assert!(b.iter().all(|v| *v == 0.0), "nothing written on error");
    // Overflowing N·stride.
    assert_eq!(call(&view(&mut a, usize::MAX / 4), &view_mut(bp, 3), 10, null), RIGID_STATUS_INVALID_ARGUMENT);
    // A bad pose is reported before any point is written.
    let mut bad = p;
    bad.rot[0] = f64::NAN;
    assert_eq!(
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        unsafe { rigid_pose3d_compose_points(&bad, 10, &view(&mut a, 3), &view_mut(bp, 3), null, null) },
        RIGID_STATUS_NON_FINITE
    );
    assert!(b.iter().all(|v| *v == 0.0));
}

#[test]
fn pairwise_compositions_exp_log_and_projections() {
    let mut rng = Rng::new(603);
    let n = 200;
    let a: Vec<rigid_pose3d> = (0..n).map(|_| pose(&mut rng)).collect();
    let b: Vec<rigid_pose3d> = (0..n).map(|_| pose(&mut rng)).collect();
    let mut out = vec![rigid_pose3d::default(); n];
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
    assert_eq!(unsafe { rigid_pose3d_compose_from_n(a.as_ptr(), b.as_ptr(), out.as_mut_ptr(), n) }, RIGID_STATUS_OK);
    let mut inplace = a.clone();
    let ip = inplace.as_mut_ptr();
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
    assert_eq!(unsafe { rigid_pose3d_compose_from_n(ip, b.as_ptr(), ip, n) }, RIGID_STATUS_OK);
    for k in 0..n {
        let mut s = rigid_pose3d::default();
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        assert_eq!(unsafe { rigid_pose3d_compose_from(&a[k], &b[k], &mut s) }, RIGID_STATUS_OK);
        assert_eq!(out[k], s);
        assert_eq!(inplace[k], s);
    }
    assert_eq!(
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        unsafe { rigid_pose3d_compose_from_n(a.as_ptr(), b.as_ptr(), a.as_ptr().cast_mut().wrapping_add(1), n - 1) },
        RIGID_STATUS_INVALID_ARGUMENT
    );
    let qa: Vec<rigid_pose3d_quat> = (0..n)
        .map(|_| rigid_pose3d_quat::from_core(&rigid::Pose3DQuat { t: rng.vec3(5.0), q: rng.quaternion() }))
        .collect();
    let mut qo = vec![rigid_pose3d_quat::default(); n];
    assert_eq!(
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        unsafe { rigid_pose3d_quat_compose_from_n(qa.as_ptr(), qa.as_ptr(), qo.as_mut_ptr(), n) },
        RIGID_STATUS_OK
    );
    for k in 0..n {
        let mut s = rigid_pose3d_quat::default();
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        assert_eq!(unsafe { rigid_pose3d_quat_compose_from(&qa[k], &qa[k], &mut s) }, RIGID_STATUS_OK);
        assert_eq!(qo[k], s);
    }
    // exp/log of N tangent vectors.
    let xi: Vec<f64> = (0..6 * n).map(|_| rng.uniform(-2.0, 2.0)).collect();
    let mut poses = vec![rigid_pose3d::default(); n];
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
    assert_eq!(unsafe { rigid_se3_exp_n(xi.as_ptr(), poses.as_mut_ptr(), n) }, RIGID_STATUS_OK);
    let mut logs = vec![0.0; 6 * n];
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
    assert_eq!(unsafe { rigid_se3_log_n(poses.as_ptr(), logs.as_mut_ptr(), n) }, RIGID_STATUS_OK);
    for k in 0..n {
        let mut s = rigid_pose3d::default();
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        assert_eq!(unsafe { rigid_se3_exp(xi[6 * k..].as_ptr(), &mut s) }, RIGID_STATUS_OK);
        assert_eq!(poses[k], s);
        let mut l = [0.0; 6];
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        assert_eq!(unsafe { rigid_se3_log(&s, l.as_mut_ptr()) }, RIGID_STATUS_OK);
        assert_eq!(logs[6 * k..6 * k + 6], l);
    }
    // N pinhole projections; points behind the camera are counted and not
    // written (the caller's marker stays).
    let cam = rigid_pinhole { fx: 500.0, fy: 510.0, cx: 320.0, cy: 240.0 };
    let mut pts = Buf::new(n, 4, 0);
    for k in 0..n {
        let v = rng.vec3(5.0);
        pts.set(k, [v.x, v.y, v.z]);
    }
    let (mut px, mut jac, mut behind) = (vec![-7.5; 2 * n], vec![-7.5; 6 * n], 0usize);
    assert_eq!(
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        unsafe { rigid_pinhole_project_n(&cam, n, &pts.view(), px.as_mut_ptr(), jac.as_mut_ptr(), &mut behind) },
        RIGID_STATUS_OK
    );
    let mut count = 0;
    for k in 0..n {
        let v = pts.get(k);
        let p = rigid_point3d { x: v[0], y: v[1], z: v[2] };
        let (mut s, mut j) = ([0.0; 2], [0.0; 6]);
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        match unsafe { rigid_pinhole_project(&cam, &p, s.as_mut_ptr(), j.as_mut_ptr(), std::ptr::null_mut()) } {
            RIGID_STATUS_OK => {
                assert_eq!(px[2 * k..2 * k + 2], s);
                assert_eq!(jac[6 * k..6 * k + 6], j);
            }
            RIGID_STATUS_BEHIND_CAMERA => {
                count += 1;
                assert_eq!(px[2 * k..2 * k + 2], [-7.5; 2]);
                assert_eq!(jac[6 * k..6 * k + 6], [-7.5; 6]);
            }
            other => panic!("{other:?}"),
        }
    }
    assert_eq!(behind, count);
    assert!(count > 0);
    // As every point batch, a point not finite or of 1e150 or more passes
    // through as computed (PCL's missing point, all NaN, is not behind);
    // the others are projected as before.
    let mut odd = Buf::new(4, 4, 0);
    for (k, v) in [[f64::NAN; 3], [1e300, 0.0, 1e-10], [0.5, -0.5, 2.0], [1e200, 0.0, -1.0]].iter().enumerate() {
        odd.set(k, *v);
    }
    let (mut px, mut behind) = (vec![-7.5; 8], 0usize);
    assert_eq!(
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        unsafe { rigid_pinhole_project_n(&cam, 4, &odd.view(), px.as_mut_ptr(), std::ptr::null_mut(), &mut behind) },
        RIGID_STATUS_OK
    );
    assert!(px[0].is_nan() && px[1].is_nan(), "{px:?}");
    assert_eq!((px[2], px[3]), (f64::INFINITY, 240.0));
    assert_eq!((px[4], px[5]), (320.0 + 500.0 * 0.25, 240.0 - 510.0 * 0.25));
    assert_eq!((px[6], px[7], behind), (-7.5, -7.5, 1));
    // A plain point whose projection overflows is still refused, nothing written.
    odd.set(2, [1e100, 0.0, 1e-300]);
    let mut px2 = vec![-7.5; 8];
    assert_eq!(
        // SAFETY: as above.
        unsafe { rigid_pinhole_project_n(&cam, 4, &odd.view(), px2.as_mut_ptr(), std::ptr::null_mut(), &mut behind) },
        RIGID_STATUS_NOT_REPRESENTABLE
    );
    assert_eq!(px2, vec![-7.5; 8]);
}

/// Without Jacobians, packed AoS (`double[N][3]` on aligned memory) runs a
/// slice loop of its own: disjoint and in place, both pose types and
/// directions, against single calls bit for bit; unaligned and padded layouts
/// (the strided loop) alongside.
#[test]
fn packed_aos_without_jacobians_equals_single_calls() {
    let mut rng = Rng::new(603);
    let null = std::ptr::null_mut();
    for &(n, stride, offset) in &[(1usize, 3usize, 0usize), (1000, 3, 0), (999, 3, 8), (333, 3, 1), (200, 4, 0)] {
        let p = pose(&mut rng);
        let q = rigid_pose3d_quat::from_core(&rigid::Pose3DQuat { t: rng.vec3(5.0), q: rng.quaternion() });
        let mut input = Buf::new(n, stride, offset);
        if offset % 8 == 0 {
            assert!(input.ptr(0).is_aligned(), "the packed case needs an aligned buffer");
        }
        for k in 0..n {
            let v = rng.vec3(10.0);
            input.set(k, [v.x, v.y, v.z]);
        }
        for (quat, inverse) in [(false, false), (false, true), (true, false), (true, true)] {
            let expect = |l: [f64; 3]| -> [u64; 3] {
                let (l, mut g) = (rigid_point3d { x: l[0], y: l[1], z: l[2] }, rigid_point3d::default());
                // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                let s = unsafe {
                    match (quat, inverse) {
                        (false, false) => rigid_pose3d_compose_point(&p, &l, &mut g, null, null, null, 0),
                        (false, true) => rigid_pose3d_inverse_compose_point(&p, &l, &mut g, null, null, null),
                        (true, false) => rigid_pose3d_quat_compose_point(&q, &l, &mut g, null, null),
                        (true, true) => rigid_pose3d_quat_inverse_compose_point(&q, &l, &mut g, null, null),
                    }
                };
                assert_eq!(s, RIGID_STATUS_OK);
                [g.x, g.y, g.z].map(f64::to_bits)
            };
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            let run = |i: &rigid_points, o: &rigid_points_mut| unsafe {
                match (quat, inverse) {
                    (false, false) => rigid_pose3d_compose_points(&p, n, i, o, null, null),
                    (false, true) => rigid_pose3d_inverse_compose_points(&p, n, i, o, null, null),
                    (true, false) => rigid_pose3d_quat_compose_points(&q, n, i, o, null, null),
                    (true, true) => rigid_pose3d_quat_inverse_compose_points(&q, n, i, o, null, null),
                }
            };
            let mut out = Buf::new(n, stride, offset);
            assert_eq!(run(&input.view(), &out.view_mut()), RIGID_STATUS_OK);
            let mut io = Buf::new(n, stride, offset);
            for k in 0..n {
                let v = input.get(k);
                io.set(k, v);
            }
            let (view, view_mut) = (io.view(), io.view_mut());
            assert_eq!(run(&view, &view_mut), RIGID_STATUS_OK);
            for k in 0..n {
                let e = expect(input.get(k));
                assert_eq!(
                    out.get(k).map(f64::to_bits),
                    e,
                    "n={n} stride={stride} offset={offset} quat={quat} inverse={inverse} k={k}"
                );
                assert_eq!(io.get(k).map(f64::to_bits), e, "in place, k={k}");
            }
        }
    }
}

/// A way to spoil a pose record, and the status it must give.
type Corruption = (fn(&mut rigid_pose3d), rigid_status);

/// The pairwise batches test every input before writing: one bad pose among
/// 100 (each kind of bad value, at each end and in the middle) gives the single
/// call's status with the output untouched; a pose valid only after the single
/// call's adjustment (a quaternion scaled by 2¹⁰⁰⁰) or with ignored garbage
/// (NaN angles with `ypr_cached` = 0) gives the single calls' results.
#[test]
fn pairwise_batches_validate_before_writing() {
    let mut rng = Rng::new(604);
    let n = 100;
    let a: Vec<rigid_pose3d> = (0..n).map(|_| pose(&mut rng)).collect();
    let b: Vec<rigid_pose3d> = (0..n).map(|_| pose(&mut rng)).collect();
    let sentinel = rigid_pose3d { x: 7.0, ..Default::default() };
    for k in [0, 37, n - 1] {
        let corrupt: [Corruption; 4] = [
            (|p| p.rot[4] = f64::NAN, RIGID_STATUS_NON_FINITE),
            (|p| p.z = f64::INFINITY, RIGID_STATUS_NON_FINITE),
            (
                |p| {
                    p.ypr_cached = 1;
                    p.pitch = f64::NAN
                },
                RIGID_STATUS_NON_FINITE,
            ),
            (|p| p.ypr_cached = 2, RIGID_STATUS_INVALID_ARGUMENT),
        ];
        for (f, status) in corrupt {
            for side in 0..2 {
                let (mut x, mut y) = (a.clone(), b.clone());
                f(if side == 0 { &mut x[k] } else { &mut y[k] });
                let mut out = vec![sentinel; n];
                assert_eq!(
                    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                    unsafe { rigid_pose3d_compose_from_n(x.as_ptr(), y.as_ptr(), out.as_mut_ptr(), n) },
                    status,
                    "k={k}"
                );
                assert!(out.iter().all(|o| *o == sentinel), "written before the bad pose {k}");
            }
        }
    }
    // Ignored garbage: NaN angles that are not cached.
    let mut x = a.clone();
    x[5].ypr_cached = 0;
    x[5].yaw = f64::NAN;
    let mut out = vec![sentinel; n];
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
    assert_eq!(unsafe { rigid_pose3d_compose_from_n(x.as_ptr(), b.as_ptr(), out.as_mut_ptr(), n) }, RIGID_STATUS_OK);
    for k in 0..n {
        let mut s = rigid_pose3d::default();
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        assert_eq!(unsafe { rigid_pose3d_compose_from(&x[k], &b[k], &mut s) }, RIGID_STATUS_OK);
        assert_eq!(out[k], s);
    }
    // Quaternion poses: a zero quaternion fails; one scaled by 2¹⁰⁰⁰ is rescaled as in the single call.
    let qa: Vec<rigid_pose3d_quat> = (0..n)
        .map(|_| rigid_pose3d_quat::from_core(&rigid::Pose3DQuat { t: rng.vec3(5.0), q: rng.quaternion() }))
        .collect();
    let sq = rigid_pose3d_quat { x: 7.0, ..Default::default() };
    let mut bad = qa.clone();
    (bad[50].qr, bad[50].qx, bad[50].qy, bad[50].qz) = (0.0, 0.0, 0.0, 0.0);
    let mut qo = vec![sq; n];
    assert_eq!(
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        unsafe { rigid_pose3d_quat_compose_from_n(qa.as_ptr(), bad.as_ptr(), qo.as_mut_ptr(), n) },
        RIGID_STATUS_ZERO_QUATERNION
    );
    assert!(qo.iter().all(|o| *o == sq));
    let mut big = qa.clone();
    let s = 2f64.powi(1000);
    (big[3].qr, big[3].qx, big[3].qy, big[3].qz) = (big[3].qr * s, big[3].qx * s, big[3].qy * s, big[3].qz * s);
    assert_eq!(
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        unsafe { rigid_pose3d_quat_compose_from_n(big.as_ptr(), qa.as_ptr(), qo.as_mut_ptr(), n) },
        RIGID_STATUS_OK
    );
    for k in 0..n {
        let mut r = rigid_pose3d_quat::default();
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        assert_eq!(unsafe { rigid_pose3d_quat_compose_from(&big[k], &qa[k], &mut r) }, RIGID_STATUS_OK);
        assert_eq!(qo[k], r, "k={k}");
    }
}

/// Packed stride-4 points in a buffer that ends at the last point's z (its
/// padding is past the end): every point equals the single call bit for bit
/// and every padding double is left as it was, disjoint and in place.
#[test]
fn packed_stride4_keeps_padding_and_stops_at_the_last_z() {
    let mut rng = Rng::new(605);
    let null = std::ptr::null_mut();
    for n in [1usize, 2, 5, 1001] {
        let p = pose(&mut rng);
        let len = 4 * (n - 1) + 3;
        let pad = |k: usize| -1000.0 - k as f64;
        let mut input = vec![0.0; len];
        for k in 0..n {
            let v = rng.vec3(10.0);
            input[4 * k..4 * k + 3].copy_from_slice(&[v.x, v.y, v.z]);
            if k + 1 < n {
                input[4 * k + 3] = pad(k);
            }
        }
        for inverse in [false, true] {
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            let run = |i: &rigid_points, o: &rigid_points_mut| unsafe {
                if inverse {
                    rigid_pose3d_inverse_compose_points(&p, n, i, o, null, null)
                } else {
                    rigid_pose3d_compose_points(&p, n, i, o, null, null)
                }
            };
            let mut out = vec![0.0; len];
            for k in 0..n - 1 {
                out[4 * k + 3] = pad(k) * 2.0;
            }
            let mut io = input.clone();
            let iv = rigid_points { x: input.as_ptr(), y: input[1..].as_ptr(), z: input[2..].as_ptr(), stride: 4 };
            let ov =
                rigid_points_mut { x: out.as_mut_ptr(), y: out[1..].as_mut_ptr(), z: out[2..].as_mut_ptr(), stride: 4 };
            assert_eq!(run(&iv, &ov), RIGID_STATUS_OK, "n={n}");
            let (x, y, z) = (io.as_mut_ptr(), io[1..].as_mut_ptr(), io[2..].as_mut_ptr());
            let (v, vm) = (rigid_points { x, y, z, stride: 4 }, rigid_points_mut { x, y, z, stride: 4 });
            assert_eq!(run(&v, &vm), RIGID_STATUS_OK, "n={n} in place");
            for k in 0..n {
                let (g, _, _) = single(&p, [input[4 * k], input[4 * k + 1], input[4 * k + 2]], inverse);
                let bits = |s: &[f64]| [s[0], s[1], s[2]].map(f64::to_bits);
                assert_eq!(bits(&out[4 * k..]), g.map(f64::to_bits), "n={n} k={k}");
                assert_eq!(bits(&io[4 * k..]), g.map(f64::to_bits), "n={n} k={k} in place");
                if k + 1 < n {
                    assert_eq!(out[4 * k + 3], pad(k) * 2.0, "padding written, k={k}");
                    assert_eq!(io[4 * k + 3], pad(k), "padding written in place, k={k}");
                }
            }
        }
    }
}

/// The core's packed loops, against its single-point calls bit for bit.
#[test]
fn packed_loops_equal_single_points() {
    use rigid::batch::{Packed, PackedAos};
    let mut rng = Rng::new(606);
    let n = 1003;
    let pose = rng.pose();
    let qpose = rigid::Pose3DQuat { t: rng.vec3(5.0), q: rng.quaternion() };
    let mut input = vec![0.0; 4 * n];
    for v in input.iter_mut() {
        *v = rng.uniform(-10.0, 10.0);
    }
    for stride in [3usize, 4] {
        let len = stride * (n - 1) + 3;
        let src = &input[..len];
        for (quat, inverse) in [(false, false), (false, true), (true, false), (true, true)] {
            let single = |l: rigid::Vec3| -> rigid::Vec3 {
                match (quat, inverse) {
                    (false, false) => pose.compose_point(&l, None, None, None, false),
                    (false, true) => pose.inverse_compose_point(&l, None, None, None),
                    (true, false) => qpose.compose_point(&l, None, None).unwrap(),
                    (true, true) => qpose.inverse_compose_point(&l, None, None).unwrap(),
                }
            };
            let mut out = src.to_vec();
            let pts = if stride == 3 {
                PackedAos::Stride3(Packed { input: Some(src), out: &mut out })
            } else {
                PackedAos::Stride4(Packed { input: Some(src), out: &mut out })
            };
            if quat {
                rigid::batch::pose3d_quat_points_packed(&qpose, inverse, pts)
            } else {
                rigid::batch::pose3d_points_packed(&pose, inverse, pts)
            }
            for k in 0..n {
                let l = rigid::Vec3::new(src[stride * k], src[stride * k + 1], src[stride * k + 2]);
                let g = single(l);
                let got = [out[stride * k], out[stride * k + 1], out[stride * k + 2]];
                assert_eq!(
                    got.map(f64::to_bits),
                    [g.x, g.y, g.z].map(f64::to_bits),
                    "stride={stride} quat={quat} inverse={inverse} k={k}"
                );
                if stride == 4 && k + 1 < n {
                    assert_eq!(out[4 * k + 3].to_bits(), src[4 * k + 3].to_bits(), "padding written");
                }
            }
        }
    }
}

/// A large packed AoS cloud (≥ 2¹⁶ points, disjoint output) at each output
/// alignment mod 32 and an odd count: bit for bit the single-point core call, signed zeros,
/// NaN, ±∞ and overflowing points included; the doubles around the output
/// untouched.
#[test]
fn large_packed_cloud_equals_single_calls() {
    let mut rng = Rng::new(607);
    let null = std::ptr::null_mut();
    let n = (1 << 16) + 3;
    let core = rng.pose();
    let p = rigid_pose3d::from_core(&core);
    let mut input = vec![0.0; 3 * n];
    for v in input.iter_mut() {
        *v = rng.uniform(-10.0, 10.0);
    }
    let specials =
        [[0.0, -0.0, 0.0], [-0.0, -0.0, -0.0], [f64::NAN, 1.0, 2.0], [1.0, f64::INFINITY, 0.0], [1e308, 1e308, -1e308]];
    for (k, s) in specials.iter().enumerate() {
        for at in [k, 100 + k, n / 2 + k, n - 1 - k] {
            input[3 * at..3 * at + 3].copy_from_slice(s);
        }
    }
    let expect: Vec<u64> = input
        .chunks_exact(3)
        .flat_map(|l| {
            // The core call (the export would refuse the NaN points, which the
            // batch passes through).
            let g = core.compose_point(&rigid::Vec3::new(l[0], l[1], l[2]), None, None, None, false);
            [g.x, g.y, g.z].map(f64::to_bits)
        })
        .collect();
    let mut buf = vec![7.0f64; 3 * n + 16];
    for misalign in 0..4 {
        buf.fill(7.0);
        let base = buf.as_ptr() as usize;
        let start = (0..8).find(|s| (base + 8 * (s + 2)) % 32 == 8 * misalign).unwrap() + 2;
        let out = &mut buf[start..start + 3 * n];
        let iv = rigid_points { x: input.as_ptr(), y: input[1..].as_ptr(), z: input[2..].as_ptr(), stride: 3 };
        let ov =
            rigid_points_mut { x: out.as_mut_ptr(), y: out[1..].as_mut_ptr(), z: out[2..].as_mut_ptr(), stride: 3 };
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        assert_eq!(unsafe { rigid_pose3d_compose_points(&p, n, &iv, &ov, null, null) }, RIGID_STATUS_OK);
        let got: Vec<u64> = out.iter().map(|v| v.to_bits()).collect();
        if let Some(k) = (0..3 * n).find(|&k| got[k] != expect[k]) {
            panic!("misalign {misalign}: double {k} (point {}) differs", k / 3);
        }
        assert!(buf[..start].iter().chain(&buf[start + 3 * n..]).all(|v| *v == 7.0), "written outside the output");
    }
}
