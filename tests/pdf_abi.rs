//! The Gaussian exports never panic and never write on error: 8,000 calls
//! each on inputs built from random bit patterns (NaN, ±∞, subnormals, 1e±300,
//! asymmetric and indefinite matrices, zero quaternions) mixed with valid ones.

mod common;
use common::Rng;
use rigid::ffi::pdf_types::*;
use rigid::ffi::pose3d_pdf::*;
use rigid::ffi::pose3d_quat_pdf::*;
use rigid::ffi::rigid_status::{self, *};
use rigid::ffi::{rigid_point3d, rigid_pose3d, rigid_pose3d_quat};

/// A double: mostly ordinary, sometimes extreme or a raw bit pattern.
fn value(rng: &mut Rng) -> f64 {
    match rng.next_u64() % 10 {
        0 => f64::from_bits(rng.next_u64()),
        1 => [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 0.0, -0.0, 5e-324, 1e300, -1e300, 1e-300]
            [(rng.next_u64() % 9) as usize],
        _ => rng.uniform(-2.0, 2.0),
    }
}

fn pose(rng: &mut Rng) -> rigid_pose3d {
    let mut p = rigid_pose3d::default();
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
    let ok = unsafe {
        rigid::ffi::pose3d::rigid_pose3d_from_xyz_yaw_pitch_roll(
            rng.uniform(-9.0, 9.0),
            rng.uniform(-9.0, 9.0),
            rng.uniform(-9.0, 9.0),
            rng.uniform(-3.0, 3.0),
            rng.uniform(-1.5, 1.5),
            rng.uniform(-3.0, 3.0),
            &mut p,
        )
    };
    assert_eq!(ok, RIGID_STATUS_OK);
    if rng.next_u64().is_multiple_of(4) {
        // Corrupt one field of the pose.
        let k = (rng.next_u64() % 16) as usize;
        let v = value(rng);
        // SAFETY: the record is #[repr(C)] and starts with the doubles indexed here (layout asserted in ffi/types.rs).
        let f: &mut [f64; 15] = unsafe { &mut *(&mut p as *mut rigid_pose3d as *mut [f64; 15]) };
        if k < 15 { f[k] = v } else { p.ypr_cached = (rng.next_u64() % 3) as u32 }
    }
    p
}

/// A covariance: a valid SPD one (diagonal plus a little correlation), then
/// corrupted with probability ½ (a random entry, an asymmetry, a negative variance).
fn matrix<const N: usize>(rng: &mut Rng, out: &mut [f64]) {
    for i in 0..N {
        for j in 0..N {
            out[i * N + j] = if i == j { rng.uniform(1e-4, 1.0) } else { 0.0 };
        }
    }
    out[1] = 1e-5;
    out[N] = 1e-5;
    match rng.next_u64() % 6 {
        0 => out[(rng.next_u64() as usize) % (N * N)] = value(rng),
        1 => out[1] += 0.5,
        2 => out[0] = -1.0,
        _ => {}
    }
}

fn pdf6(rng: &mut Rng) -> rigid_pose3d_pdf_gaussian {
    let mut g = rigid_pose3d_pdf_gaussian { mean: pose(rng), cov: [0.0; 36] };
    matrix::<6>(rng, &mut g.cov);
    g
}

fn pdf7(rng: &mut Rng) -> rigid_pose3d_quat_pdf_gaussian {
    let mut q = rigid_pose3d_quat::default();
    let p = pose(rng);
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
    if unsafe { rigid::ffi::pose3d_quat::rigid_pose3d_quat_from_pose3d(&p, &mut q) } != RIGID_STATUS_OK {
        q = rigid_pose3d_quat { x: 1.0, y: 2.0, z: 3.0, qr: 1.0, qx: 0.0, qy: 0.0, qz: 0.0 };
    }
    if rng.next_u64().is_multiple_of(8) {
        q.qr = 0.0;
        q.qx = 0.0;
        q.qy = 0.0;
        q.qz = 0.0;
    }
    let mut g = rigid_pose3d_quat_pdf_gaussian { mean: q, cov: [0.0; 49] };
    matrix::<7>(rng, &mut g.cov);
    g
}

/// Runs `f` on an output filled with a sentinel: it must not panic, and on a
/// status other than OK the output must be untouched.
fn call<T: Copy>(name: &str, f: impl FnOnce(*mut T) -> rigid_status) -> rigid_status {
    let mut out = std::mem::MaybeUninit::<T>::uninit();
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
    unsafe { std::ptr::write_bytes(out.as_mut_ptr().cast::<u8>(), 0x5A, std::mem::size_of::<T>()) };
    let s = f(out.as_mut_ptr());
    assert_ne!(s, RIGID_STATUS_PANIC, "{name} panicked");
    if s != RIGID_STATUS_OK {
        // SAFETY: the offset stays inside the test's buffer, sized for the points it holds.
        let bytes = unsafe { std::slice::from_raw_parts(out.as_ptr().cast::<u8>(), std::mem::size_of::<T>()) };
        assert!(bytes.iter().all(|b| *b == 0x5A), "{name} wrote its output on {s:?}");
    }
    s
}

#[test]
fn gaussian_exports_survive_garbage() {
    let mut rng = Rng::new(330);
    let mut ok = 0;
    for _ in 0..3_000 {
        let (a, b) = (pdf6(&mut rng), pdf6(&mut rng));
        let (qa, qb) = (pdf7(&mut rng), pdf7(&mut rng));
        let p = pose(&mut rng);
        let z: Vec<f64> = (0..7).map(|_| value(&mut rng)).collect();
        let mut joint = [0.0; 144];
        matrix::<12>(&mut rng, &mut joint);
        let l = rigid_point3d_pdf_gaussian {
            mean: rigid_point3d { x: value(&mut rng), y: 1.0, z: 2.0 },
            cov: [0.01, 0.0, 0.0, 0.0, 0.01, 0.0, 0.0, 0.0, 0.01],
        };
        let method = (rng.next_u64() % 3) as i32;
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        unsafe {
            ok += (call::<rigid_pose3d_pdf_gaussian>("compose", |o| rigid_pose3d_pdf_gaussian_compose(&a, &b, o))
                == RIGID_STATUS_OK) as u32;
            call::<rigid_pose3d_pdf_gaussian>("compose_pose", |o| rigid_pose3d_pdf_gaussian_compose_pose(&a, &p, o));
            call::<rigid_pose3d_pdf_gaussian>("inverse_compose", |o| {
                rigid_pose3d_pdf_gaussian_inverse_compose(&a, &b, o)
            });
            call::<rigid_pose3d_pdf_gaussian>("inverse", |o| rigid_pose3d_pdf_gaussian_inverse(&a, o));
            call::<rigid_pose3d_pdf_gaussian>("ccr", |o| {
                rigid_pose3d_pdf_gaussian_change_coordinates_reference(&a, &p, o)
            });
            call::<rigid_pose3d_pdf_gaussian>("correlated", |o| {
                rigid_pose3d_pdf_gaussian_compose_correlated(&a.mean, &b.mean, joint.as_ptr(), o)
            });
            call::<f64>("mahalanobis", |o| rigid_pose3d_pdf_gaussian_mahalanobis_distance_to(&a, &b, o));
            call::<rigid_pose3d>("sample", |o| rigid_pose3d_pdf_gaussian_draw_single_sample(&a, z.as_ptr(), o));
            call::<rigid_pose3d_pdf_gaussian>("from 7D", |o| {
                rigid_pose3d_pdf_gaussian_from_pose3d_quat_pdf_gaussian(&qa, method, std::ptr::null(), o)
            });
            call::<[f64; 36]>("jacobians", |o| {
                rigid_pose3d_pdf_jacobians_pose_composition(&a.mean, &b.mean, o.cast(), [0.0f64; 36].as_mut_ptr())
            });
            call::<rigid_point3d_pdf_gaussian>("compose_point", |o| rigid_pose3d_pdf_gaussian_compose_point(&a, &l, o));
            call::<rigid_point3d_pdf_gaussian>("inverse_compose_point", |o| {
                rigid_pose3d_pdf_gaussian_inverse_compose_point(&a, &l, o)
            });
            call::<rigid_pose3d_quat_pdf_gaussian>("7D compose", |o| {
                rigid_pose3d_quat_pdf_gaussian_compose(&qa, &qb, o)
            });
            call::<rigid_pose3d_quat_pdf_gaussian>("7D compose_pose", |o| {
                rigid_pose3d_quat_pdf_gaussian_compose_pose(&qa, &qb.mean, o)
            });
            call::<rigid_pose3d_quat_pdf_gaussian>("7D inverse_compose", |o| {
                rigid_pose3d_quat_pdf_gaussian_inverse_compose(&qa, &qb, o)
            });
            call::<rigid_pose3d_quat_pdf_gaussian>("7D inverse", |o| rigid_pose3d_quat_pdf_gaussian_inverse(&qa, o));
            call::<rigid_pose3d_quat_pdf_gaussian>("7D ccr", |o| {
                rigid_pose3d_quat_pdf_gaussian_change_coordinates_reference(&qa, &qb.mean, o)
            });
            call::<rigid_pose3d_quat_pdf_gaussian>("7D xcorr", |o| {
                rigid_pose3d_quat_pdf_gaussian_inverse_composition_cross_correlation(&qa, &qb, o)
            });
            call::<f64>("7D mahalanobis", |o| rigid_pose3d_quat_pdf_gaussian_mahalanobis_distance_to(&qa, &qb, o));
            call::<rigid_pose3d_quat>("7D sample", |o| {
                rigid_pose3d_quat_pdf_gaussian_draw_single_sample(&qa, z.as_ptr(), o)
            });
            call::<rigid_pose3d_quat_pdf_gaussian>("from 6D", |o| {
                rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian(&a, method, std::ptr::null(), o)
            });
            call::<[f64; 49]>("7D inverse jacobian", |o| rigid_pose3d_quat_pdf_inverse_jacobian(&qa.mean, o.cast()));
            let mut ia = std::mem::MaybeUninit::<rigid_pose3d_pdf_gaussian_inf>::uninit();
            if rigid_pose3d_pdf_gaussian_inf_from_pose3d_pdf_gaussian(&a, ia.as_mut_ptr()) == RIGID_STATUS_OK {
                let ia = ia.assume_init();
                call::<rigid_pose3d_pdf_gaussian_inf>("inf compose", |o| {
                    rigid_pose3d_pdf_gaussian_inf_compose(&ia, &ia, o)
                });
                call::<rigid_pose3d_pdf_gaussian_inf>("inf compose_pose", |o| {
                    rigid_pose3d_pdf_gaussian_inf_compose_pose(&ia, &p, o)
                });
                call::<rigid_pose3d_pdf_gaussian_inf>("inf inverse", |o| rigid_pose3d_pdf_gaussian_inf_inverse(&ia, o));
                call::<rigid_pose3d_pdf_gaussian>("inf to", |o| {
                    rigid_pose3d_pdf_gaussian_inf_to_pose3d_pdf_gaussian(&ia, o)
                });
            }
            let mut qi = std::mem::MaybeUninit::<rigid_pose3d_quat_pdf_gaussian_inf>::uninit();
            if rigid_pose3d_quat_pdf_gaussian_inf_from_pose3d_quat_pdf_gaussian(&qa, qi.as_mut_ptr()) == RIGID_STATUS_OK
            {
                let qi = qi.assume_init();
                call::<rigid_pose3d_quat_pdf_gaussian_inf>("7D inf compose", |o| {
                    rigid_pose3d_quat_pdf_gaussian_inf_compose(&qi, &qi, o)
                });
                call::<rigid_pose3d_quat_pdf_gaussian_inf>("7D inf inverse", |o| {
                    rigid_pose3d_quat_pdf_gaussian_inf_inverse(&qi, o)
                });
                call::<rigid_pose3d_quat_pdf_gaussian>("7D inf to", |o| {
                    rigid_pose3d_quat_pdf_gaussian_inf_to_pose3d_quat_pdf_gaussian(&qi, o)
                });
            }
        }
    }
    // The mix exercises both outcomes.
    assert!(ok > 300 && ok < 2_700, "{ok} successes of 3,000");
}

#[test]
fn a_composition_beyond_the_double_range_is_not_representable() {
    // Found by scripts/fuzz.sh: x ⊕ u overflows (x_t + R_x·u_t beyond
    // f64::MAX) where its Jacobians do not. Asked for, it is
    // NOT_REPRESENTABLE and nothing is written; not asked for, the
    // Jacobians are.
    let x = rigid_pose3d_quat { x: 1.7e308, y: 0.0, z: 0.0, qr: 1.0, qx: 0.0, qy: 0.0, qz: 0.0 };
    let u = rigid_pose3d_quat { x: 1.5e307, y: 0.0, z: 0.0, qr: 1.0, qx: 0.0, qy: 0.0, qz: 0.0 };
    let (mut dx, mut du) = ([7.0f64; 49], [7.0f64; 49]);
    let mut c = rigid_pose3d_quat { x: 7.0, y: 7.0, z: 7.0, qr: 7.0, qx: 7.0, qy: 7.0, qz: 7.0 };
    let before = c;
    // SAFETY: every pointer is to a live local of the documented size.
    let s =
        unsafe { rigid_pose3d_quat_pdf_jacobians_pose_composition(&x, &u, dx.as_mut_ptr(), du.as_mut_ptr(), &mut c) };
    assert_eq!(s, RIGID_STATUS_NOT_REPRESENTABLE);
    assert_eq!((c, dx, du), (before, [7.0; 49], [7.0; 49]));
    // SAFETY: as above; the composed pose is not asked for.
    let s = unsafe {
        rigid_pose3d_quat_pdf_jacobians_pose_composition(&x, &u, dx.as_mut_ptr(), du.as_mut_ptr(), std::ptr::null_mut())
    };
    assert_eq!(s, RIGID_STATUS_OK);
    assert!(dx.iter().chain(&du).all(|v| v.is_finite()));
}
