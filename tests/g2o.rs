//! The g2o reader and writer (`rigid::g2o`): the values of a small file, the
//! information scaling to rigid's residual, a lossless round trip of 500
//! fixed-seed poses and edges, an error with its line for each malformed
//! case, and no panic on 20,000 mutated or random inputs.

mod common;
use common::*;
use rigid::g2o::{self, Edge, PoseGraph, ReadErrorKind, Vertex};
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
    let g = g2o::read_g2o(SMALL).unwrap();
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
    g2o::write_g2o(&g, &mut text).unwrap();
    let back = g2o::read_g2o(&text).unwrap();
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
    let e = g2o::read_g2o(text).unwrap_err();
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
        error_of(&format!("{v0}EDGE_SE3:QUAT 0 0 0 0 0 0 0 0 1{neg}\n")),
        (2, ReadErrorKind::NotPositiveSemiDefinite)
    );
    assert_eq!(
        error_of(&format!("{v0}EDGE_SE3:QUAT 0 0 0 0 0 0 0 0 1{info} 7\n")),
        (2, ReadErrorKind::FieldCount { expected: 30, found: 31 })
    );
    // Edges may come before their vertices; a semi-definite information is accepted.
    let semi = " 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 0 0 0 0 0 0";
    assert!(g2o::read_g2o(&format!("EDGE_SE3:QUAT 0 0 0 0 0 0 0 0 1{semi}\n{v0}")).is_ok());
    let e = g2o::read_g2o("FIX x\n").unwrap_err();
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
            && let Ok(g) = g2o::read_g2o(text)
        {
            // Whatever reads is a valid graph: finite poses.
            for v in &g.vertices {
                assert!(v.pose.rot.iter().chain(v.pose.t.iter()).all(|x| x.is_finite()));
            }
        }
    }
}
