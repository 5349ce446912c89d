//! rigid against MRPT 2.5.8 in one criterion run, on the same inputs (a ring of
//! 256 from a fixed seed): each operation is timed through rigid's exported C
//! symbol and through a C shim over MRPT (`c_tests/mrpt/shim.cpp`, built by
//! CMake and dlopened from `$RIGID_MRPT_SHIM`), both as one foreign call per
//! iteration. Ends with the table `operation | MRPT ns | rigid ns | ratio`.
//! Run it with `bash scripts/bench.sh`.

use criterion::Criterion;
use rigid::ffi::batch::*;
use rigid::ffi::pose3d::*;
use rigid::ffi::pose3d_quat::*;
use rigid::ffi::se3::*;
use rigid::ffi::so3::*;
use rigid::ffi::*;
use std::ffi::{CString, c_void};
use std::hint::black_box;
use std::time::Duration;

const RING: usize = 256;
const BATCH: usize = 1_000_000;

type OpFn = unsafe extern "C" fn(*mut c_void, i32) -> f64;
type BatchFn = unsafe extern "C" fn(*mut c_void, *const f64, *mut f64, i64);

struct Shim {
    ctx: *mut c_void,
    lib: *mut c_void,
}

impl Shim {
    fn load(ypr6: &[f64], pts: &[f64]) -> Option<Shim> {
        let path = std::env::var("RIGID_MRPT_SHIM").ok()?;
        let c = CString::new(path).ok()?;
        let lib = unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW) };
        if lib.is_null() {
            return None;
        }
        let new: unsafe extern "C" fn(*const f64, *const f64, i32) -> *mut c_void =
            unsafe { std::mem::transmute(Self::sym(lib, "shim_new")?) };
        let ctx = unsafe { new(ypr6.as_ptr(), pts.as_ptr(), RING as i32) };
        Some(Shim { ctx, lib })
    }
    fn sym(lib: *mut c_void, name: &str) -> Option<*mut c_void> {
        let c = CString::new(name).ok()?;
        let p = unsafe { libc::dlsym(lib, c.as_ptr()) };
        (!p.is_null()).then_some(p)
    }
    fn op(&self, name: &str) -> OpFn {
        unsafe { std::mem::transmute(Self::sym(self.lib, name).expect(name)) }
    }
}

#[path = "../tests/common/mod.rs"]
mod common;
use common::Rng;

fn ok(s: rigid_status) {
    assert_eq!(s, rigid_status::RIGID_STATUS_OK);
}

/// The mean of a criterion benchmark from its estimates.json, in ns.
fn mean_ns(group: &str, function: &str) -> Option<f64> {
    let dir = std::env::var("CARGO_TARGET_DIR").unwrap_or_else(|_| format!("{}/target", env!("CARGO_MANIFEST_DIR")));
    let text = std::fs::read_to_string(format!("{dir}/criterion/{group}/{function}/new/estimates.json")).ok()?;
    let rest = &text[text.find("\"mean\"")?..];
    let rest = &rest[rest.find("\"point_estimate\":")? + 17..];
    rest[..rest.find([',', '}'])?].trim().parse().ok()
}

fn main() {
    let mut rng = Rng::new(20261214);
    let ypr6: Vec<f64> = (0..RING)
        .flat_map(|_| {
            [
                rng.uniform(-10.0, 10.0),
                rng.uniform(-10.0, 10.0),
                rng.uniform(-10.0, 10.0),
                rng.uniform(-3.0, 3.0),
                rng.uniform(-1.5, 1.5),
                rng.uniform(-3.0, 3.0),
            ]
        })
        .collect();
    let pts: Vec<f64> = (0..3 * RING).map(|_| rng.uniform(-10.0, 10.0)).collect();
    let Some(shim) = Shim::load(&ypr6, &pts) else {
        eprintln!("vs_mrpt: set RIGID_MRPT_SHIM to librigid_mrpt_shim.so (scripts/bench.sh does)");
        return;
    };
    let poses: Vec<rigid_pose3d> = (0..RING)
        .map(|i| {
            let v = &ypr6[6 * i..];
            let mut p = rigid_pose3d::default();
            ok(unsafe { rigid_pose3d_from_xyz_yaw_pitch_roll(v[0], v[1], v[2], v[3], v[4], v[5], &mut p) });
            p
        })
        .collect();
    let matrix_poses: Vec<rigid_pose3d> = poses.iter().map(|p| rigid_pose3d { ypr_cached: 0, ..*p }).collect();
    let quats: Vec<rigid_pose3d_quat> = poses
        .iter()
        .map(|p| {
            let mut q = rigid_pose3d_quat::default();
            ok(unsafe { rigid_pose3d_quat_from_pose3d(p, &mut q) });
            q
        })
        .collect();
    let points: Vec<rigid_point3d> =
        (0..RING).map(|i| rigid_point3d { x: pts[3 * i], y: pts[3 * i + 1], z: pts[3 * i + 2] }).collect();
    let xi: Vec<[f64; 6]> = poses
        .iter()
        .map(|p| {
            let mut v = [0.0; 6];
            ok(unsafe { rigid_se3_pseudo_log(p, v.as_mut_ptr()) });
            v
        })
        .collect();
    let n = |i: usize| (i + 1) % RING;
    let null = std::ptr::null_mut::<f64>();

    let mut c = Criterion::default()
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_millis(800))
        .sample_size(20)
        .configure_from_args();
    let mut rows: Vec<(String, &'static str)> = Vec::new();
    let mut pair = |c: &mut Criterion, name: &str, shim_fn: &str, mut rigid: Box<dyn FnMut(usize) -> f64 + '_>| {
        let group = format!("vs_mrpt_{}", name.replace(['/', ' ', '(', ')', '+', '<', '>', ':'], "_"));
        let f = shim.op(shim_fn);
        let mut g = c.benchmark_group(&group);
        let mut i = 0usize;
        g.bench_function("mrpt", |b| {
            b.iter(|| {
                i = (i + 1) % RING;
                black_box(unsafe { f(shim.ctx, black_box(i) as i32) })
            })
        });
        g.bench_function("rigid", |b| {
            b.iter(|| {
                i = (i + 1) % RING;
                black_box(rigid(black_box(i)))
            })
        });
        g.finish();
        rows.push((group, Box::leak(name.to_string().into_boxed_str())));
    };

    pair(
        &mut c,
        "compose_from (CPose3D a+b)",
        "shim_compose_from",
        Box::new(|i| {
            let mut o = rigid_pose3d::default();
            ok(unsafe { rigid_pose3d_compose_from(&poses[i], &poses[n(i)], &mut o) });
            o.x
        }),
    );
    pair(
        &mut c,
        "inverse_compose_from (CPose3D a-b)",
        "shim_inverse_compose_from",
        Box::new(|i| {
            let mut o = rigid_pose3d::default();
            ok(unsafe { rigid_pose3d_inverse_compose_from(&poses[i], &poses[n(i)], &mut o) });
            o.x
        }),
    );
    pair(
        &mut c,
        "inverse",
        "shim_inverse",
        Box::new(|i| {
            let mut o = rigid_pose3d::default();
            ok(unsafe { rigid_pose3d_inverse(&poses[i], &mut o) });
            o.x
        }),
    );
    pair(
        &mut c,
        "compose_point",
        "shim_compose_point",
        Box::new(|i| {
            let mut g = rigid_point3d::default();
            ok(unsafe { rigid_pose3d_compose_point(&poses[i], &points[i], &mut g, null, null, null, 0) });
            g.x
        }),
    );
    pair(
        &mut c,
        "compose_point + 3 Jacobians",
        "shim_compose_point_jacobians",
        Box::new(|i| {
            let mut g = rigid_point3d::default();
            let (mut a, mut b, mut e) = ([0.0; 9], [0.0; 18], [0.0; 18]);
            ok(unsafe {
                rigid_pose3d_compose_point(
                    &poses[i],
                    &points[i],
                    &mut g,
                    a.as_mut_ptr(),
                    b.as_mut_ptr(),
                    e.as_mut_ptr(),
                    0,
                )
            });
            g.x + b[3]
        }),
    );
    pair(
        &mut c,
        "inverse_compose_point",
        "shim_inverse_compose_point",
        Box::new(|i| {
            let mut g = rigid_point3d::default();
            ok(unsafe { rigid_pose3d_inverse_compose_point(&poses[i], &points[i], &mut g, null, null, null) });
            g.x
        }),
    );
    pair(
        &mut c,
        "quat compose_from",
        "shim_quat_compose_from",
        Box::new(|i| {
            let mut o = rigid_pose3d_quat::default();
            ok(unsafe { rigid_pose3d_quat_compose_from(&quats[i], &quats[n(i)], &mut o) });
            o.x
        }),
    );
    pair(
        &mut c,
        "quat compose_point",
        "shim_quat_compose_point",
        Box::new(|i| {
            let mut g = rigid_point3d::default();
            ok(unsafe { rigid_pose3d_quat_compose_point(&quats[i], &points[i], &mut g, null, null) });
            g.x
        }),
    );
    pair(
        &mut c,
        "quat inverse_compose_point",
        "shim_quat_inverse_compose_point",
        Box::new(|i| {
            let mut g = rigid_point3d::default();
            ok(unsafe { rigid_pose3d_quat_inverse_compose_point(&quats[i], &points[i], &mut g, null, null) });
            g.x
        }),
    );
    pair(
        &mut c,
        "pose3d -> pose3d_quat",
        "shim_pose_to_quat",
        Box::new(|i| {
            let mut q = rigid_pose3d_quat::default();
            ok(unsafe { rigid_pose3d_quat_from_pose3d(&poses[i], &mut q) });
            q.qr
        }),
    );
    pair(
        &mut c,
        "pose3d_quat -> pose3d",
        "shim_quat_to_pose",
        Box::new(|i| {
            let mut p = rigid_pose3d::default();
            ok(unsafe { rigid_pose3d_from_pose3d_quat(&quats[i], &mut p) });
            p.rot[0]
        }),
    );
    pair(
        &mut c,
        "from_xyz_yaw_pitch_roll (setFromValues)",
        "shim_from_ypr",
        Box::new(|i| {
            let mut p = rigid_pose3d::default();
            ok(unsafe {
                rigid_pose3d_from_xyz_yaw_pitch_roll(
                    points[i].x,
                    points[i].y,
                    points[i].z,
                    xi[i][3],
                    xi[i][4],
                    xi[i][5],
                    &mut p,
                )
            });
            p.rot[0]
        }),
    );
    pair(
        &mut c,
        "get_yaw_pitch_roll from R",
        "shim_get_ypr",
        Box::new(|i| {
            let (mut y, mut p, mut r) = (0.0, 0.0, 0.0);
            ok(unsafe { rigid_pose3d_get_yaw_pitch_roll(&matrix_poses[i], &mut y, &mut p, &mut r) });
            y
        }),
    );
    pair(
        &mut c,
        "so3_exp",
        "shim_so3_exp",
        Box::new(|i| {
            let mut r = [0.0; 9];
            ok(unsafe { rigid_so3_exp(xi[i][3..].as_ptr(), r.as_mut_ptr()) });
            r[0]
        }),
    );
    pair(
        &mut c,
        "so3_log",
        "shim_so3_log",
        Box::new(|i| {
            let mut w = [0.0; 3];
            ok(unsafe { rigid_so3_log(poses[i].rot.as_ptr(), w.as_mut_ptr()) });
            w[0]
        }),
    );
    pair(
        &mut c,
        "se3 exp (pseudo, as MRPT)",
        "shim_se3_exp",
        Box::new(|i| {
            let mut p = rigid_pose3d::default();
            ok(unsafe { rigid_se3_pseudo_exp(xi[i].as_ptr(), &mut p) });
            p.x
        }),
    );
    pair(
        &mut c,
        "se3 log (pseudo, as MRPT)",
        "shim_se3_log",
        Box::new(|i| {
            let mut v = [0.0; 6];
            ok(unsafe { rigid_se3_pseudo_log(&poses[i], v.as_mut_ptr()) });
            v[3]
        }),
    );

    // 10^6 points: MRPT's composePoint in a loop, rigid's batch call, and memcpy
    // of the same input and output bytes, all per point.
    let input: Vec<f64> = (0..3 * BATCH).map(|k| pts[k % (3 * RING)] + k as f64 * 1e-9).collect();
    let mut output = vec![0.0; 3 * BATCH];
    let batch: BatchFn =
        unsafe { std::mem::transmute(Shim::sym(shim.lib, "shim_compose_points").expect("shim_compose_points")) };
    let mut g = c.benchmark_group("vs_mrpt_batch_1e6");
    g.sample_size(10);
    g.bench_function("mrpt", |b| {
        b.iter(|| unsafe { batch(shim.ctx, input.as_ptr(), output.as_mut_ptr(), BATCH as i64) })
    });
    g.bench_function("rigid", |b| {
        b.iter(|| {
            let iv = rigid_points { x: input.as_ptr(), y: input[1..].as_ptr(), z: input[2..].as_ptr(), stride: 3 };
            let p = output.as_mut_ptr();
            let ov = rigid_points_mut { x: p, y: unsafe { p.add(1) }, z: unsafe { p.add(2) }, stride: 3 };
            ok(unsafe { rigid_pose3d_compose_points(&poses[0], BATCH, &iv, &ov, null, null) });
        })
    });
    g.bench_function("memcpy", |b| b.iter(|| output.copy_from_slice(black_box(&input))));
    g.finish();
    c.final_summary();

    println!("\n{:<46} | {:>9} | {:>9} | {:>6}", "operation", "MRPT ns", "rigid ns", "ratio");
    for (group, name) in &rows {
        if let (Some(m), Some(r)) = (mean_ns(group, "mrpt"), mean_ns(group, "rigid")) {
            println!("{name:<46} | {m:>9.2} | {r:>9.2} | {:>6.3}", r / m);
        }
    }
    let per = |f: &str| mean_ns("vs_mrpt_batch_1e6", f).map(|v| v / BATCH as f64);
    if let (Some(m), Some(r), Some(cpy)) = (per("mrpt"), per("rigid"), per("memcpy")) {
        println!("{:<46} | {m:>9.2} | {r:>9.2} | {:>6.3}", "1e6 points, per point (composePoint loop)", r / m);
        println!("{:<46} | {cpy:>9.2} | {r:>9.2} | {:>6.3}", "1e6 points, per point (memcpy in MRPT column)", r / cpy);
    }
}
