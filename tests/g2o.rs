//! The g2o and TORO readers and the g2o writer (`rigid::g2o`): the values of
//! a small file, the information in both g2o conventions (scaled to rigid's
//! residual, or read on the log unscaled), an entry beyond the double range,
//! a lossless round trip of 500 fixed-seed poses and edges, TORO's two
//! information orders and its files without vertices, pose priors
//! (`EDGE_SE3_PRIOR` through an identity `PARAMS_SE3OFFSET`) written, read
//! back and refused by TORO, an error with its
//! line for each malformed g2o and TORO case, and no panic on 20,000 mutated
//! or random g2o inputs and 10,000 mutated TORO ones.

mod common;
use common::*;
use rigid::g2o::Information::{self, QuaternionVector as QV};
use rigid::g2o::{self, Edge, PoseGraph, Prior, ReadErrorKind, Vertex};
use rigid::se3::{self, Mat6, Vec6};

const SMALL: &str = "\
# a comment, then a blank line

VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1
VERTEX_SE3:QUAT 1 1 2 3 0 0 0.70710678118654752 0.70710678118654752
EDGE_SE3:QUAT 0 1 1 2 3 0 0 0.70710678118654752 0.70710678118654752 \
1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 4 0 0 4 0 4
FIX 0
";

#[test]
fn reads_a_small_file() {
    let g = g2o::read_g2o(SMALL, QV).unwrap();
    assert_eq!(g.vertices.len(), 2);
    assert_eq!(g.fixed, vec![0]);
    let v = &g.vertices[1];
    assert_eq!((v.id, v.pose.t.x, v.pose.t.y, v.pose.t.z), (1, 1.0, 2.0, 3.0));
    // A quarter turn about z.
    assert!((v.pose.rot[(0, 1)] + 1.0).abs() < 1e-15 && (v.pose.rot[(1, 0)] - 1.0).abs() < 1e-15);
    let e = &g.edges[0];
    assert_eq!((e.from, e.to), (0, 1));
    // g2o's rotation error is q_v ≈ ω/2: the rotation block is scaled by ¼.
    let want = Mat6::from_diagonal(&Vec6::new(1.0, 1.0, 1.0, 1.0, 1.0, 1.0));
    assert_eq!(e.information, want);
}

#[test]
fn log_information_is_read_unscaled() {
    let g = g2o::read_g2o(SMALL, Information::Log).unwrap();
    let want = Mat6::from_diagonal(&Vec6::new(1.0, 1.0, 1.0, 4.0, 4.0, 4.0));
    assert_eq!(g.edges[0].information, want);
    let mut text = String::new();
    g2o::write_g2o(&g, Information::Log, &mut text).unwrap();
    assert_eq!(g2o::read_g2o(&text, Information::Log).unwrap().edges[0].information, want);
    // The same file in g2o's convention weighs the rotation by ¼.
    let q = g2o::read_g2o(&text, QV).unwrap();
    assert_eq!(q.edges[0].information, Mat6::identity());
}

#[test]
fn an_entry_beyond_the_range_of_the_file_is_an_error() {
    let mut g = g2o::read_g2o(SMALL, Information::Log).unwrap();
    g.edges[0].information[(4, 4)] = f64::MAX / 2.0;
    let mut text = String::new();
    // In the log convention the entry is written as it is.
    g2o::write_g2o(&g, Information::Log, &mut text).unwrap();
    // g2o's convention needs 4x the entry: beyond the double range.
    text.clear();
    assert!(g2o::write_g2o(&g, QV, &mut text).is_err());
    g.edges[0].information[(4, 4)] = f64::MAX / 4.0;
    text.clear();
    g2o::write_g2o(&g, QV, &mut text).unwrap();
    assert_eq!(g2o::read_g2o(&text, QV).unwrap().edges[0].information[(4, 4)], f64::MAX / 4.0);
}

#[test]
fn round_trip_is_lossless() {
    let mut rng = Rng::new(1700);
    let mut g = PoseGraph::default();
    for id in 0..500u64 {
        g.vertices.push(Vertex { id: id * 7 + 3, pose: rng.pose() });
    }
    for k in 0..500u64 {
        let a = rng.pose();
        let mut info = Mat6::zeros();
        for _ in 0..8 {
            let v = Vec6::new(rng.normal(), rng.normal(), rng.normal(), rng.normal(), rng.normal(), rng.normal());
            info += v * v.transpose();
        }
        g.edges.push(Edge { from: (k % 500) * 7 + 3, to: ((k + 1) % 500) * 7 + 3, measurement: a, information: info });
    }
    g.fixed.push(3);
    let mut text = String::new();
    g2o::write_g2o(&g, QV, &mut text).unwrap();
    let back = g2o::read_g2o(&text, QV).unwrap();
    assert_eq!(back.fixed, g.fixed);
    for (a, b) in g.vertices.iter().zip(&back.vertices) {
        assert_eq!(a.id, b.id);
        let err = (a.pose.rot - b.pose.rot).abs().max();
        assert!(err <= 8.0 * f64::EPSILON && (a.pose.t - b.pose.t).abs().max() == 0.0, "{err:e}");
    }
    for (a, b) in g.edges.iter().zip(&back.edges) {
        assert_eq!((a.from, a.to), (b.from, b.to));
        let d = se3::log(&a.measurement.inverse_compose(&b.measurement));
        assert!(d.abs().max() <= 8.0 * f64::EPSILON, "{:e}", d.abs().max());
        assert_eq!(a.information, b.information, "the ½ scaling is exact");
    }
}

fn error_of(text: &str) -> (usize, ReadErrorKind) {
    let e = g2o::read_g2o(text, QV).unwrap_err();
    (e.line, e.kind)
}

#[test]
fn malformed_lines_are_errors_with_their_line() {
    let v0 = "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\n";
    let info = " 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1";
    assert_eq!(error_of(&format!("{v0}VERTEX_SE3 1 0 0 0\n")), (2, ReadErrorKind::UnknownTag("VERTEX_SE3".into())));
    assert_eq!(error_of("VERTEX_SE3:QUAT 0 0 0 0 0 0 1\n"), (1, ReadErrorKind::FieldCount { expected: 8, found: 7 }));
    assert_eq!(error_of("VERTEX_SE3:QUAT -1 0 0 0 0 0 0 1\n"), (1, ReadErrorKind::BadId { field: 0 }));
    assert_eq!(
        error_of("VERTEX_SE3:QUAT 99999999999999999999 0 0 0 0 0 0 1\n"),
        (1, ReadErrorKind::BadId { field: 0 })
    );
    assert_eq!(error_of("VERTEX_SE3:QUAT 0 0 nan 0 0 0 0 1\n"), (1, ReadErrorKind::BadNumber { field: 2 }));
    assert_eq!(error_of("VERTEX_SE3:QUAT 0 0 1e999 0 0 0 0 1\n"), (1, ReadErrorKind::BadNumber { field: 2 }));
    assert_eq!(error_of("VERTEX_SE3:QUAT 0 0 0x1 0 0 0 0 1\n"), (1, ReadErrorKind::BadNumber { field: 2 }));
    assert_eq!(error_of("VERTEX_SE3:QUAT 0 0 0 0 0 0 0 0\n"), (1, ReadErrorKind::ZeroQuaternion));
    assert_eq!(error_of(&format!("{v0}{v0}")), (2, ReadErrorKind::DuplicateVertex(0)));
    assert_eq!(
        error_of(&format!("{v0}\nEDGE_SE3:QUAT 0 5 0 0 0 0 0 0 1{info}\n")),
        (3, ReadErrorKind::UnknownVertex(5))
    );
    assert_eq!(error_of(&format!("{v0}FIX 2\n")), (2, ReadErrorKind::UnknownVertex(2)));
    let neg = " -1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1";
    assert_eq!(
        error_of(&format!("{v0}EDGE_SE3:QUAT 0 1 0 0 0 0 0 0 1{neg}\n")),
        (2, ReadErrorKind::NotPositiveSemiDefinite)
    );
    assert_eq!(
        error_of(&format!("{v0}EDGE_SE3:QUAT 0 0 0 0 0 0 0 0 1{info} 7\n")),
        (2, ReadErrorKind::FieldCount { expected: 30, found: 31 })
    );
    assert_eq!(error_of(&format!("{v0}\n\nEDGE_SE3:QUAT 0 0 0 0 0 0 0 0 1{info}\n")), (4, ReadErrorKind::SelfLoop(0)));
    // A line of a million short fields: counted, not kept.
    let long = format!("{v0}EDGE_SE3:QUAT{}\n", " 1".repeat(1_000_000));
    assert_eq!(error_of(&long), (2, ReadErrorKind::FieldCount { expected: 30, found: 1_000_000 }));
    // Edges may come before their vertices; a semi-definite information is accepted.
    let semi = " 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 0 0 0 0 0 0";
    let v1 = "VERTEX_SE3:QUAT 1 0 0 0 0 0 0 1\n";
    assert!(g2o::read_g2o(&format!("EDGE_SE3:QUAT 0 1 0 0 0 0 0 0 1{semi}\n{v0}{v1}"), QV).is_ok());
    let e = g2o::read_g2o("FIX x\n", QV).unwrap_err();
    assert_eq!(e.to_string(), "line 1: field 1 is not an id");
}

#[test]
fn hostile_inputs_never_panic() {
    let mut rng = Rng::new(1701);
    let base = SMALL.as_bytes().to_vec();
    let alphabet = b" \t\n#-+.e0123456789:_EDGEVRTXSQUAFI";
    for k in 0..20_000u32 {
        let mut bytes = if k.is_multiple_of(2) { base.clone() } else { Vec::new() };
        let coin = |r: &mut Rng, n: u64| r.next_u64().is_multiple_of(n);
        let edits = 1 + (rng.next_u64() % 8) as usize;
        for _ in 0..edits {
            let b = alphabet[(rng.next_u64() % alphabet.len() as u64) as usize];
            if bytes.is_empty() || coin(&mut rng, 3) {
                bytes.push(b);
            } else {
                let i = (rng.next_u64() % bytes.len() as u64) as usize;
                if coin(&mut rng, 2) {
                    bytes[i] = b
                } else {
                    bytes.remove(i);
                }
            }
        }
        if let Ok(text) = std::str::from_utf8(&bytes)
            && let Ok(g) = g2o::read_g2o(text, QV)
        {
            // Whatever reads is a valid graph: finite poses.
            for v in &g.vertices {
                assert!(v.pose.rot.iter().chain(v.pose.t.iter()).all(|x| x.is_finite()));
            }
        }
    }
}

/// An information matrix with distinct entries everywhere (SPD).
fn distinct_information() -> Mat6 {
    let mut m = Mat6::identity() * 40.0;
    for r in 0..6 {
        for c in 0..6 {
            if r != c {
                m[(r, c)] = 0.1 * (r * 6 + c + c * 6 + r) as f64;
            }
        }
    }
    m
}

#[test]
fn toro_reads_both_information_orders() {
    // The 21 entries 1..21, row by row: entry (a, b) of the file's order.
    let upper: Vec<String> = (1..=21)
        .map(|k| format!("{}", 100 * (k == 1 || k == 7 || k == 12 || k == 16 || k == 19 || k == 21) as i32 + k))
        .collect();
    let text = format!(
        "VERTEX3 0 0 0 0 0 0 0\nVERTEX3 1 1 2 3 0.1 0.2 0.3\nEDGE3 0 1 1 2 3 0.1 0.2 0.3 {}\n",
        upper.join(" ")
    );
    let file = |a: usize, b: usize| -> f64 {
        let (a, b) = (a.min(b), a.max(b));
        upper[a * 6 - a * (a + 1) / 2 + b].parse().unwrap()
    };
    let t = g2o::read_toro(&text, g2o::InfoOrder::TranslationFirst).unwrap();
    let r = g2o::read_toro(&text, g2o::InfoOrder::RotationFirst).unwrap();
    for a in 0..6 {
        for b in 0..6 {
            assert_eq!(t.edges[0].information[(a, b)], file(a, b), "MRPT's order is rigid's");
            // GTSAM's: the file's first three are rotation (rigid's 3..6).
            assert_eq!(r.edges[0].information[(a, b)], file((a + 3) % 6, (b + 3) % 6));
        }
    }
    // x y z roll pitch yaw.
    let want = rigid::Pose3D::from_xyz_ypr(1.0, 2.0, 3.0, 0.3, 0.2, 0.1);
    assert!(se3::log(&t.vertices[1].pose.inverse_compose(&want)).amax() < 1e-15);
    assert!(t.fixed.is_empty());
    for order in [g2o::InfoOrder::TranslationFirst, g2o::InfoOrder::RotationFirst] {
        let mut g = t.clone();
        g.edges[0].information = distinct_information();
        let mut out = String::new();
        g2o::write_toro(&g, order, &mut out).unwrap();
        let back = g2o::read_toro(&out, order).unwrap();
        assert_eq!(back.edges[0].information, g.edges[0].information, "{order:?}");
        assert!(se3::log(&back.vertices[1].pose.inverse_compose(&g.vertices[1].pose)).amax() < 1e-15);
        let other = if order == g2o::InfoOrder::TranslationFirst {
            g2o::InfoOrder::RotationFirst
        } else {
            g2o::InfoOrder::TranslationFirst
        };
        assert_ne!(g2o::read_toro(&out, other).unwrap().edges[0].information, g.edges[0].information);
    }
}

#[test]
fn files_without_vertices_compose_the_odometry() {
    let mut rng = Rng::new(1702);
    let truth: Vec<rigid::Pose3D> = (0..30).map(|_| rng.pose()).collect();
    let mut g = PoseGraph::default();
    for k in 0..29u64 {
        let (a, b) = (k as usize, k as usize + 1);
        g.edges.push(Edge {
            from: k + 10,
            to: k + 11,
            measurement: truth[b].inverse_compose(&truth[a]),
            information: Mat6::identity(),
        });
    }
    // A loop closure written backwards, which the tree must not follow twice.
    g.edges.push(Edge {
        from: 39,
        to: 10,
        measurement: truth[0].inverse_compose(&truth[29]),
        information: Mat6::identity(),
    });
    for (write, read) in [
        (
            &(|g: &PoseGraph, s: &mut String| g2o::write_g2o(g, QV, s))
                as &dyn Fn(&PoseGraph, &mut String) -> std::fmt::Result,
            &(|s: &str| g2o::read_g2o(s, QV)) as &dyn Fn(&str) -> Result<PoseGraph, g2o::ReadError>,
        ),
        (&|g: &PoseGraph, s: &mut String| g2o::write_toro(g, g2o::InfoOrder::TranslationFirst, s), &|s: &str| {
            g2o::read_toro(s, g2o::InfoOrder::TranslationFirst)
        }),
    ] {
        let mut text = String::new();
        write(&g, &mut text).unwrap();
        let back = read(&text).unwrap();
        assert_eq!(back.vertices.len(), 30);
        for (k, v) in back.vertices.iter().enumerate() {
            assert_eq!(v.id, k as u64 + 10);
            // Relative to the first, the composed poses are the truth's.
            let want = truth[k].inverse_compose(&truth[0]);
            assert!(se3::log(&v.pose.inverse_compose(&want)).amax() < 1e-9, "{k}");
        }
    }
}

#[test]
fn malformed_toro_lines_are_errors_with_their_line() {
    let order = g2o::InfoOrder::TranslationFirst;
    let err = |t: &str| {
        let e = g2o::read_toro(t, order).unwrap_err();
        (e.line, e.kind)
    };
    let info = " 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1";
    assert_eq!(err("VERTEX3 0 0 0 0 0 0\n"), (1, ReadErrorKind::FieldCount { expected: 7, found: 6 }));
    assert_eq!(err("VERTEX3 0 0 0 0 0 0 inf\n"), (1, ReadErrorKind::BadNumber { field: 6 }));
    assert_eq!(err("VERTEX3 0 0 0 0 0 0 0\nFIX 0\n"), (2, ReadErrorKind::UnknownTag("FIX".into())));
    assert_eq!(
        err(&format!("VERTEX3 0 0 0 0 0 0 0\nEDGE3 0 4 0 0 0 0 0 0{info}\n")),
        (2, ReadErrorKind::UnknownVertex(4))
    );
    let neg = " 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 -1 0 0 1 0 1";
    assert_eq!(err(&format!("EDGE3 0 1 0 0 0 0 0 0{neg}\n")), (1, ReadErrorKind::NotPositiveSemiDefinite));
    assert_eq!(err("EDGE_SE3:QUAT 0 1\n"), (1, ReadErrorKind::UnknownTag("EDGE_SE3:QUAT".into())));
    // Hostile bytes: no panic, finite poses.
    let mut rng = Rng::new(1703);
    let base = format!("VERTEX3 0 0 0 0 0 0 0\nEDGE3 0 1 1 2 3 0.1 0.2 0.3{info}\n").into_bytes();
    for _ in 0..10_000 {
        let mut bytes = base.clone();
        for _ in 0..1 + rng.next_u64() % 6 {
            let i = (rng.next_u64() % bytes.len() as u64) as usize;
            bytes[i] = b" \n-.e019EGDVX3"[(rng.next_u64() % 14) as usize];
        }
        if let Ok(g) = g2o::read_toro(std::str::from_utf8(&bytes).unwrap(), order) {
            assert!(g.vertices.iter().all(|v| v.pose.rot.iter().chain(v.pose.t.iter()).all(|x| x.is_finite())));
        }
    }
}

/// Priors are written as g2o's `EDGE_SE3_PRIOR` through one identity offset
/// and read back as they were, in both information conventions; TORO, which
/// has no priors, refuses the graph rather than drop them.
#[test]
fn priors_round_trip_and_toro_refuses_them() {
    let mut rng = Rng::new(1701);
    let mut g = PoseGraph::default();
    for id in 0..20u64 {
        g.vertices.push(Vertex { id, pose: rng.pose() });
    }
    for k in 0..19u64 {
        g.edges.push(Edge { from: k, to: k + 1, measurement: rng.pose(), information: Mat6::identity() * 4.0 });
    }
    for id in [0u64, 7, 19] {
        let v = Vec6::new(rng.normal(), rng.normal(), rng.normal(), rng.normal(), rng.normal(), rng.normal());
        let info = Mat6::identity() + v * v.transpose();
        g.priors.push(Prior { id, measurement: rng.pose(), information: info });
    }
    for conv in [QV, Information::Log] {
        let mut text = String::new();
        g2o::write_g2o(&g, conv, &mut text).unwrap();
        assert_eq!(text.matches("EDGE_SE3_PRIOR").count(), 3);
        assert!(text.starts_with("PARAMS_SE3OFFSET 0 0 0 0 0 0 0 1\n"));
        let back = g2o::read_g2o(&text, conv).unwrap();
        assert_eq!(back.priors.len(), 3);
        for (a, b) in g.priors.iter().zip(&back.priors) {
            assert_eq!(a.id, b.id);
            let d = se3::log(&a.measurement.inverse_compose(&b.measurement));
            assert!(d.abs().max() <= 8.0 * f64::EPSILON, "{:e}", d.abs().max());
            assert_eq!(a.information, b.information, "the ½ scaling is exact");
        }
    }
    let mut toro = String::new();
    assert!(g2o::write_toro(&g, g2o::InfoOrder::default(), &mut toro).is_err());
    assert!(toro.is_empty(), "nothing written");
    let info = " 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1";
    let v0 = "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\n";
    let offset = "PARAMS_SE3OFFSET 3 0 0 0 0 0 0 1\n";
    assert_eq!(
        error_of(&format!("{v0}EDGE_SE3_PRIOR 0 3 0 0 0 0 0 0 1{info}\n")),
        (2, ReadErrorKind::UnknownParameter(3))
    );
    assert_eq!(
        error_of(&format!("{v0}PARAMS_SE3OFFSET 3 1 0 0 0 0 0 1\nEDGE_SE3_PRIOR 0 3 0 0 0 0 0 0 1{info}\n")),
        (3, ReadErrorKind::OffsetNotIdentity(3))
    );
    assert_eq!(
        error_of(&format!("{v0}{offset}EDGE_SE3_PRIOR 4 3 0 0 0 0 0 0 1{info}\n")),
        (3, ReadErrorKind::UnknownVertex(4))
    );
    assert_eq!(
        error_of(&format!("{v0}{offset}EDGE_SE3_PRIOR 0 3 0 0 0 0 0 0 1\n")).1,
        ReadErrorKind::FieldCount { expected: 30, found: 9 }
    );
    assert!(g2o::read_toro(offset, g2o::InfoOrder::default()).is_err(), "not a TORO tag");
}
