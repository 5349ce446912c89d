/* Strict-C99 tests of rigid's C ABI contract: version macros, layout, NULL
 * arguments, bad input, outputs untouched on error, aliasing of outputs and
 * inputs. Built by CMake as C99 against the static and the shared library and
 * as C11 (the layout checks below become _Static_assert), and run by ctest,
 * under valgrind and with ASan/UBSan. Prints "N passed, N failed" and exits
 * non-zero on any failure. */
#include "rigid.h"

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#if defined(__STDC_VERSION__) && __STDC_VERSION__ >= 201112L
#define STATIC_ASSERT(cond, name) _Static_assert(cond, #name)
#else
#define STATIC_ASSERT(cond, name) typedef char static_assert_##name[(cond) ? 1 : -1]
#endif

STATIC_ASSERT(sizeof(rigid_point3d) == 24, point_size);
STATIC_ASSERT(sizeof(rigid_quaternion) == 32, quaternion_size);
STATIC_ASSERT(sizeof(rigid_pose3d) == 128, pose3d_size);
STATIC_ASSERT(sizeof(rigid_pose3d_quat) == 56, pose3d_quat_size);
STATIC_ASSERT(offsetof(rigid_pose3d, rot) == 24, pose3d_rot_offset);
STATIC_ASSERT(offsetof(rigid_pose3d, yaw) == 96, pose3d_yaw_offset);
STATIC_ASSERT(offsetof(rigid_pose3d, ypr_cached) == 120, pose3d_flag_offset);
STATIC_ASSERT(offsetof(rigid_pose3d_quat, qr) == 24, pose3d_quat_qr_offset);
STATIC_ASSERT(offsetof(rigid_quaternion, qz) == 24, quaternion_qz_offset);
STATIC_ASSERT(sizeof(rigid_status) == 4, status_size);
STATIC_ASSERT(RIGID_STATUS_OK == 0, ok_is_zero);
STATIC_ASSERT(sizeof(rigid_pinhole) == 32, pinhole_size);
STATIC_ASSERT(sizeof(rigid_pose3d_pdf_gaussian) == 416, pdf6_size);
STATIC_ASSERT(offsetof(rigid_pose3d_pdf_gaussian, cov) == 128, pdf6_cov_offset);
STATIC_ASSERT(sizeof(rigid_pose3d_pdf_gaussian_inf) == 416, pdf6_inf_size);
STATIC_ASSERT(sizeof(rigid_pose3d_quat_pdf_gaussian) == 448, pdf7_size);
STATIC_ASSERT(offsetof(rigid_pose3d_quat_pdf_gaussian, cov) == 56, pdf7_cov_offset);
STATIC_ASSERT(sizeof(rigid_pose3d_quat_pdf_gaussian_inf) == 448, pdf7_inf_size);
STATIC_ASSERT(sizeof(rigid_point3d_pdf_gaussian) == 96, point_pdf_size);
STATIC_ASSERT(sizeof(rigid_sut_parameters) == 24, sut_size);

static int passed = 0, failed = 0;

#define CHECK(cond)                                                   \
  do {                                                                \
    if (cond) {                                                       \
      passed++;                                                       \
    } else {                                                          \
      failed++;                                                       \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
    }                                                                 \
  } while (0)

#define SENTINEL 0x5A

static int untouched(const void *p, size_t n) {
  const unsigned char *c = (const unsigned char *)p;
  size_t i;
  for (i = 0; i < n; i++)
    if (c[i] != SENTINEL) return 0;
  return 1;
}

static double maxdiff(const double *a, const double *b, int n) {
  double m = 0;
  int i;
  for (i = 0; i < n; i++) {
    double d = fabs(a[i] - b[i]);
    if (d > m) m = d;
  }
  return m;
}

static rigid_pose3d make_pose(double x, double y, double z, double yaw, double pitch, double roll) {
  rigid_pose3d p;
  rigid_status s = rigid_pose3d_from_xyz_yaw_pitch_roll(x, y, z, yaw, pitch, roll, &p);
  CHECK(s == RIGID_STATUS_OK);
  return p;
}

static void test_version(void) {
  char expect[64];
  sprintf(expect, "%d.%d.%d", RIGID_VERSION_MAJOR, RIGID_VERSION_MINOR, RIGID_VERSION_PATCH);
  CHECK(strcmp(rigid_version(), expect) == 0);
}

static void test_status_str(void) {
  int c;
  for (c = 0; c <= RIGID_STATUS_BUFFER_TOO_SMALL; c++) {
    const char *m = rigid_status_str(c);
    CHECK(m != NULL && strlen(m) > 0 && strcmp(m, "unknown status") != 0);
  }
  CHECK(strcmp(rigid_status_str(0), "ok") == 0);
  CHECK(strcmp(rigid_status_str(-1), "unknown status") == 0);
  CHECK(strcmp(rigid_status_str(1000), "unknown status") == 0);
}

static void test_null_arguments(void) {
  rigid_pose3d p = make_pose(1, 2, 3, 0.1, 0.2, 0.3), out;
  rigid_pose3d_quat pq, outq;
  rigid_point3d pt = {1, 2, 3}, ptout;
  rigid_quaternion q = {1, 0, 0, 0}, qout;
  double m[16], a, b, c;
  CHECK(rigid_pose3d_quat_from_pose3d(&p, &pq) == RIGID_STATUS_OK);
  memset(&out, SENTINEL, sizeof out);
  memset(&outq, SENTINEL, sizeof outq);
  memset(&ptout, SENTINEL, sizeof ptout);
  memset(&qout, SENTINEL, sizeof qout);
  memset(m, SENTINEL, sizeof m);

  CHECK(rigid_pose3d_from_xyz_yaw_pitch_roll(0, 0, 0, 0, 0, 0, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_from_homogeneous_matrix(NULL, &out) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_from_rotation_and_translation(NULL, m, &out) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_from_pose3d_quat(NULL, &out) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_from_quaternion_and_translation(NULL, 0, 0, 0, &out) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_from_quaternion_and_translation(&q, 0, 0, 0, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_get_yaw_pitch_roll(&p, &a, NULL, &c) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_get_yaw_pitch_roll(NULL, &a, &b, &c) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_get_homogeneous_matrix(&p, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_get_homogeneous_matrix(NULL, m) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_get_inverse_homogeneous_matrix(NULL, m) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_get_as_quaternion(&p, NULL, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_compose_point(&p, NULL, &ptout, NULL, NULL, NULL, 0) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_compose_point(&p, &pt, NULL, m, NULL, NULL, 0) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_inverse_compose_point(NULL, &pt, &ptout, NULL, NULL, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_compose_from(&p, NULL, &out) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_inverse_compose_from(NULL, &p, &out) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_inverse(&p, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_rotate_vector(&p, NULL, &ptout) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_inverse_rotate_vector(NULL, &pt, &ptout) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_quat_from_pose3d(NULL, &outq) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_quat_from_homogeneous_matrix(NULL, &outq) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_quat_from_xyz_quaternion(0, 0, 0, NULL, &outq) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_quat_get_homogeneous_matrix(&pq, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_quat_compose_point(&pq, &pt, NULL, NULL, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_quat_inverse_compose_point(NULL, &pt, &ptout, NULL, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_quat_compose_from(&pq, NULL, &outq) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_quat_inverse_compose_from(NULL, &pq, &outq) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_quat_inverse(NULL, &outq) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_quaternion_normalize(NULL, &qout) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_quaternion_normalization_jacobian(&q, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_quaternion_cross_product(&q, NULL, &qout) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_quaternion_rotate_point(&q, &pt, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_quaternion_inverse_rotate_point(NULL, &pt, &ptout) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_quaternion_rotation_matrix(NULL, m) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_quaternion_from_rotation_matrix(NULL, &qout) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_quaternion_rpy_and_jacobian(&q, &a, &b, NULL, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_quaternion_conj(NULL, &qout) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_quaternion_ln(&q, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_quaternion_exp(NULL, &qout) == RIGID_STATUS_NULL_ARGUMENT);

  CHECK(untouched(&out, sizeof out));
  CHECK(untouched(&outq, sizeof outq));
  CHECK(untouched(&ptout, sizeof ptout));
  CHECK(untouched(&qout, sizeof qout));
  CHECK(untouched(m, sizeof m));
}

static void test_bad_input(void) {
  const double nan = strtod("nan", NULL), inf = strtod("inf", NULL);
  rigid_pose3d p = make_pose(1, 2, 3, 0.1, 0.2, 0.3), out, bad;
  rigid_pose3d_quat outq, badq = {1, 2, 3, 0, 0, 0, 0};
  rigid_point3d pt = {1, nan, 3}, ptout;
  rigid_quaternion zero = {0, 0, 0, 0}, qnan = {1, 0, inf, 0}, qout;
  double m[16], jac[18];
  double scaled[9] = {2, 0, 0, 0, 2, 0, 0, 0, 2};
  double reflect[9] = {1, 0, 0, 0, 1, 0, 0, 0, -1};
  double shear[9] = {1, 1e-6, 0, 0, 1, 0, 0, 0, 1};
  double ok_rot[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1}, t[3] = {1, 2, 3};
  double hm[16] = {1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1};
  double a, b, c, w[3] = {0.1, inf, 0};
  memset(&out, SENTINEL, sizeof out);
  memset(&outq, SENTINEL, sizeof outq);
  memset(&ptout, SENTINEL, sizeof ptout);
  memset(&qout, SENTINEL, sizeof qout);
  memset(m, SENTINEL, sizeof m);
  memset(jac, SENTINEL, sizeof jac);
  a = b = c = 0;

  CHECK(rigid_pose3d_from_xyz_yaw_pitch_roll(0, 0, 0, nan, 0, 0, &out) == RIGID_STATUS_NON_FINITE);
  CHECK(rigid_pose3d_from_xyz_yaw_pitch_roll(inf, 0, 0, 0, 0, 0, &out) == RIGID_STATUS_NON_FINITE);
  CHECK(rigid_pose3d_from_rotation_and_translation(scaled, t, &out) == RIGID_STATUS_NOT_A_ROTATION);
  CHECK(rigid_pose3d_from_rotation_and_translation(reflect, t, &out) == RIGID_STATUS_NOT_A_ROTATION);
  CHECK(rigid_pose3d_from_rotation_and_translation(shear, t, &out) == RIGID_STATUS_NOT_A_ROTATION);
  t[1] = nan;
  CHECK(rigid_pose3d_from_rotation_and_translation(ok_rot, t, &out) == RIGID_STATUS_NON_FINITE);
  hm[15] = 2;
  CHECK(rigid_pose3d_from_homogeneous_matrix(hm, &out) == RIGID_STATUS_INVALID_ARGUMENT);
  CHECK(rigid_pose3d_quat_from_homogeneous_matrix(hm, &outq) == RIGID_STATUS_INVALID_ARGUMENT);
  hm[15] = 1;
  hm[0] = 1.001;
  CHECK(rigid_pose3d_from_homogeneous_matrix(hm, &out) == RIGID_STATUS_NOT_A_ROTATION);
  CHECK(rigid_pose3d_quat_from_homogeneous_matrix(hm, &outq) == RIGID_STATUS_NOT_A_ROTATION);
  hm[0] = nan;
  CHECK(rigid_pose3d_from_homogeneous_matrix(hm, &out) == RIGID_STATUS_NON_FINITE);
  CHECK(rigid_pose3d_from_quaternion_and_translation(&zero, 0, 0, 0, &out) == RIGID_STATUS_ZERO_QUATERNION);
  CHECK(rigid_pose3d_from_quaternion_and_translation(&qnan, 0, 0, 0, &out) == RIGID_STATUS_NON_FINITE);
  CHECK(rigid_pose3d_from_pose3d_quat(&badq, &out) == RIGID_STATUS_ZERO_QUATERNION);
  CHECK(rigid_pose3d_compose_point(&p, &pt, &ptout, NULL, NULL, NULL, 0) == RIGID_STATUS_NON_FINITE);
  pt.y = 2;
  CHECK(rigid_pose3d_compose_point(&p, &pt, &ptout, NULL, jac, NULL, 2) == RIGID_STATUS_INVALID_ARGUMENT);
  bad = p;
  bad.ypr_cached = 7;
  CHECK(rigid_pose3d_compose_point(&bad, &pt, &ptout, NULL, jac, NULL, 0) == RIGID_STATUS_INVALID_ARGUMENT);
  CHECK(rigid_pose3d_get_yaw_pitch_roll(&bad, &a, &b, &c) == RIGID_STATUS_INVALID_ARGUMENT);
  bad = p;
  bad.rot[4] = nan;
  CHECK(rigid_pose3d_inverse(&bad, &out) == RIGID_STATUS_NON_FINITE);
  CHECK(rigid_pose3d_compose_from(&p, &bad, &out) == RIGID_STATUS_NON_FINITE);
  bad = p;
  bad.pitch = inf;
  CHECK(rigid_pose3d_get_as_quaternion(&bad, &qout, NULL) == RIGID_STATUS_NON_FINITE);
  CHECK(rigid_pose3d_quat_from_xyz_quaternion(0, 0, 0, &zero, &outq) == RIGID_STATUS_ZERO_QUATERNION);
  CHECK(rigid_pose3d_quat_compose_point(&badq, &pt, &ptout, NULL, jac) == RIGID_STATUS_ZERO_QUATERNION);
  CHECK(rigid_pose3d_quat_compose_from(&badq, &badq, &outq) == RIGID_STATUS_ZERO_QUATERNION);
  CHECK(rigid_pose3d_quat_inverse(&badq, &outq) == RIGID_STATUS_ZERO_QUATERNION);
  CHECK(rigid_quaternion_normalize(&zero, &qout) == RIGID_STATUS_ZERO_QUATERNION);
  CHECK(rigid_quaternion_normalization_jacobian(&zero, m) == RIGID_STATUS_ZERO_QUATERNION);
  CHECK(rigid_quaternion_rotation_matrix(&zero, m) == RIGID_STATUS_ZERO_QUATERNION);
  CHECK(rigid_quaternion_rpy_and_jacobian(&zero, &a, &b, &c, jac) == RIGID_STATUS_ZERO_QUATERNION);
  CHECK(rigid_quaternion_ln(&zero, w) == RIGID_STATUS_ZERO_QUATERNION);
  CHECK(rigid_quaternion_cross_product(&qnan, &zero, &qout) == RIGID_STATUS_NON_FINITE);
  CHECK(rigid_quaternion_from_rotation_matrix(reflect, &qout) == RIGID_STATUS_NOT_A_ROTATION);
  CHECK(rigid_quaternion_exp(w, &qout) == RIGID_STATUS_NON_FINITE);

  CHECK(untouched(&out, sizeof out));
  CHECK(untouched(&outq, sizeof outq));
  CHECK(untouched(&ptout, sizeof ptout));
  CHECK(untouched(&qout, sizeof qout));
  CHECK(untouched(m, sizeof m));
  CHECK(untouched(jac, sizeof jac));
  CHECK(a == 0 && b == 0 && c == 0);
}

static void test_extreme_quaternions(void) {
  /* Rotation of q/|q| whatever the scale, without overflow. */
  rigid_quaternion big = {1e300, 1e300, 0, 0}, tiny = {1e-300, 1e-300, 0, 0}, qout;
  rigid_point3d pt = {0, 1, 0}, g;
  CHECK(rigid_quaternion_rotate_point(&big, &pt, &g) == RIGID_STATUS_OK);
  CHECK(fabs(g.x) < 1e-15 && fabs(g.y) < 1e-15 && fabs(g.z - 1) < 1e-15);
  CHECK(rigid_quaternion_rotate_point(&tiny, &pt, &g) == RIGID_STATUS_OK);
  CHECK(fabs(g.z - 1) < 1e-15);
  CHECK(rigid_quaternion_normalize(&big, &qout) == RIGID_STATUS_OK);
  CHECK(fabs(qout.qr - sqrt(0.5)) < 2.3e-16 && fabs(qout.qx - sqrt(0.5)) < 2.3e-16);
}

static void test_aliasing(void) {
  rigid_pose3d a = make_pose(1, 2, 3, 0.1, -0.7, 2.5), b = make_pose(-4, 0.5, 9, -2.0, 0.4, 0.3);
  rigid_pose3d ref, tmp;
  rigid_pose3d_quat qa, qb, qref, qtmp;
  rigid_point3d pt = {0.3, -4, 7}, ref_pt, io;
  rigid_quaternion q = {3, -1, 2, 0.5}, r = {0.2, 0.1, -0.4, 0.9}, qres, qio;

  CHECK(rigid_pose3d_compose_from(&a, &b, &ref) == RIGID_STATUS_OK);
  tmp = a;
  CHECK(rigid_pose3d_compose_from(&tmp, &b, &tmp) == RIGID_STATUS_OK);
  CHECK(memcmp(&tmp, &ref, sizeof ref) == 0);
  tmp = b;
  CHECK(rigid_pose3d_compose_from(&a, &tmp, &tmp) == RIGID_STATUS_OK);
  CHECK(memcmp(&tmp, &ref, sizeof ref) == 0);
  tmp = a;
  CHECK(rigid_pose3d_compose_from(&tmp, &tmp, &tmp) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_compose_from(&a, &a, &ref) == RIGID_STATUS_OK);
  CHECK(memcmp(&tmp, &ref, sizeof ref) == 0);
  CHECK(rigid_pose3d_inverse_compose_from(&a, &b, &ref) == RIGID_STATUS_OK);
  tmp = b;
  CHECK(rigid_pose3d_inverse_compose_from(&a, &tmp, &tmp) == RIGID_STATUS_OK);
  CHECK(memcmp(&tmp, &ref, sizeof ref) == 0);
  CHECK(rigid_pose3d_inverse(&a, &ref) == RIGID_STATUS_OK);
  tmp = a;
  CHECK(rigid_pose3d_inverse(&tmp, &tmp) == RIGID_STATUS_OK);
  CHECK(memcmp(&tmp, &ref, sizeof ref) == 0);

  CHECK(rigid_pose3d_compose_point(&a, &pt, &ref_pt, NULL, NULL, NULL, 0) == RIGID_STATUS_OK);
  io = pt;
  CHECK(rigid_pose3d_compose_point(&a, &io, &io, NULL, NULL, NULL, 0) == RIGID_STATUS_OK);
  CHECK(memcmp(&io, &ref_pt, sizeof io) == 0);
  CHECK(rigid_pose3d_inverse_compose_point(&a, &pt, &ref_pt, NULL, NULL, NULL) == RIGID_STATUS_OK);
  io = pt;
  CHECK(rigid_pose3d_inverse_compose_point(&a, &io, &io, NULL, NULL, NULL) == RIGID_STATUS_OK);
  CHECK(memcmp(&io, &ref_pt, sizeof io) == 0);
  {
    /* A Jacobian output over the pose's own rotation storage. */
    rigid_pose3d p2 = a;
    double jref[9];
    CHECK(rigid_pose3d_compose_point(&a, &pt, &ref_pt, jref, NULL, NULL, 0) == RIGID_STATUS_OK);
    CHECK(rigid_pose3d_compose_point(&p2, &pt, &io, p2.rot, NULL, NULL, 0) == RIGID_STATUS_OK);
    CHECK(memcmp(p2.rot, jref, sizeof jref) == 0 && memcmp(&io, &ref_pt, sizeof io) == 0);
  }

  CHECK(rigid_pose3d_quat_from_pose3d(&a, &qa) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_from_pose3d(&b, &qb) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_compose_from(&qa, &qb, &qref) == RIGID_STATUS_OK);
  qtmp = qa;
  CHECK(rigid_pose3d_quat_compose_from(&qtmp, &qb, &qtmp) == RIGID_STATUS_OK);
  CHECK(memcmp(&qtmp, &qref, sizeof qref) == 0);
  CHECK(rigid_pose3d_quat_inverse_compose_from(&qa, &qb, &qref) == RIGID_STATUS_OK);
  qtmp = qb;
  CHECK(rigid_pose3d_quat_inverse_compose_from(&qa, &qtmp, &qtmp) == RIGID_STATUS_OK);
  CHECK(memcmp(&qtmp, &qref, sizeof qref) == 0);
  CHECK(rigid_pose3d_quat_inverse(&qa, &qref) == RIGID_STATUS_OK);
  qtmp = qa;
  CHECK(rigid_pose3d_quat_inverse(&qtmp, &qtmp) == RIGID_STATUS_OK);
  CHECK(memcmp(&qtmp, &qref, sizeof qref) == 0);
  CHECK(rigid_pose3d_quat_compose_point(&qa, &pt, &ref_pt, NULL, NULL) == RIGID_STATUS_OK);
  io = pt;
  CHECK(rigid_pose3d_quat_compose_point(&qa, &io, &io, NULL, NULL) == RIGID_STATUS_OK);
  CHECK(memcmp(&io, &ref_pt, sizeof io) == 0);

  CHECK(rigid_quaternion_cross_product(&q, &r, &qres) == RIGID_STATUS_OK);
  qio = q;
  CHECK(rigid_quaternion_cross_product(&qio, &r, &qio) == RIGID_STATUS_OK);
  CHECK(memcmp(&qio, &qres, sizeof qio) == 0);
  CHECK(rigid_quaternion_normalize(&q, &qres) == RIGID_STATUS_OK);
  qio = q;
  CHECK(rigid_quaternion_normalize(&qio, &qio) == RIGID_STATUS_OK);
  CHECK(memcmp(&qio, &qres, sizeof qio) == 0);
  CHECK(rigid_quaternion_conj(&q, &qres) == RIGID_STATUS_OK);
  qio = q;
  CHECK(rigid_quaternion_conj(&qio, &qio) == RIGID_STATUS_OK);
  CHECK(memcmp(&qio, &qres, sizeof qio) == 0);
}

static void test_values(void) {
  /* Optional Jacobians: NULL skips; requested ones are written. */
  rigid_pose3d p = make_pose(1, 2, 3, 0.5, -0.2, 0.1), inv, id;
  rigid_point3d l = {10, 11, 12}, g, back;
  double dpt[9], dpose[18], dse3[18], hm[16], hinv[16], prod[16];
  double yaw, pitch, roll;
  int i, j, k;
  CHECK(rigid_pose3d_compose_point(&p, &l, &g, dpt, dpose, dse3, 0) == RIGID_STATUS_OK);
  CHECK(maxdiff(dpt, p.rot, 9) == 0);
  CHECK(dpose[0] == 1 && dpose[7] == 1 && dpose[14] == 1);
  CHECK(dse3[3] == 0 && dse3[4] == g.z && dse3[5] == -g.y);
  CHECK(rigid_pose3d_inverse_compose_point(&p, &g, &back, NULL, NULL, NULL) == RIGID_STATUS_OK);
  CHECK(fabs(back.x - l.x) < 1e-13 && fabs(back.y - l.y) < 1e-13 && fabs(back.z - l.z) < 1e-13);
  CHECK(rigid_pose3d_get_yaw_pitch_roll(&p, &yaw, &pitch, &roll) == RIGID_STATUS_OK);
  CHECK(yaw == p.yaw && pitch == p.pitch && roll == p.roll && fabs(yaw - 0.5) < 1e-15);
  CHECK(rigid_pose3d_inverse(&p, &inv) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_compose_from(&p, &inv, &id) == RIGID_STATUS_OK);
  CHECK(fabs(id.x) < 1e-15 && fabs(id.rot[0] - 1) < 1e-15 && id.ypr_cached == 0);
  CHECK(rigid_pose3d_get_homogeneous_matrix(&p, hm) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_get_inverse_homogeneous_matrix(&p, hinv) == RIGID_STATUS_OK);
  for (i = 0; i < 4; i++)
    for (j = 0; j < 4; j++) {
      prod[4 * i + j] = 0;
      for (k = 0; k < 4; k++) prod[4 * i + j] += hm[4 * i + k] * hinv[4 * k + j];
    }
  for (i = 0; i < 16; i++) CHECK(fabs(prod[i] - (i % 5 == 0 ? 1 : 0)) < 1e-14);
  {
    rigid_pose3d fromm;
    CHECK(rigid_pose3d_from_homogeneous_matrix(hm, &fromm) == RIGID_STATUS_OK);
    CHECK(maxdiff(fromm.rot, p.rot, 9) == 0 && fromm.x == 1 && fromm.ypr_cached == 0);
  }
}


static void test_lie(void) {
  const double nan = strtod("nan", NULL);
  double w[3] = {0.3, -0.9, 0.5}, r[9], back[9], j[144], xi[6] = {1, -2, 0.5, 0.3, -0.9, 0.5}, v[6];
  double scaled[9] = {2, 0, 0, 0, 2, 0, 0, 0, 2}, pi_rot[9] = {-1, 0, 0, 0, -1, 0, 0, 0, 1};
  double buf[9];
  rigid_pose3d p, q;
  int i;
  CHECK(rigid_so3_exp(w, r) == RIGID_STATUS_OK);
  CHECK(rigid_so3_log(r, back) == RIGID_STATUS_OK);
  CHECK(maxdiff(back, w, 3) < 1e-15);
  memcpy(buf, r, sizeof r);
  CHECK(rigid_so3_log(buf, buf) == RIGID_STATUS_OK); /* output over its input */
  CHECK(maxdiff(buf, w, 3) < 1e-15);
  memset(back, SENTINEL, sizeof back);
  CHECK(rigid_so3_log(scaled, back) == RIGID_STATUS_NOT_A_ROTATION);
  CHECK(rigid_so3_log(NULL, back) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_so3_log(r, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  buf[0] = nan;
  CHECK(rigid_so3_exp(buf, back) == RIGID_STATUS_NON_FINITE);
  CHECK(rigid_so3_jacob_dlogv_dv(pi_rot, back) == RIGID_STATUS_INVALID_ARGUMENT); /* infinite at pi */
  CHECK(untouched(back, sizeof back));
  CHECK(rigid_so3_left_jacobian_inverse(pi_rot, j) == RIGID_STATUS_OK);
  CHECK(rigid_so3_hat(w, j) == RIGID_STATUS_OK && j[1] == -w[2] && j[5] == -w[0]);
  CHECK(rigid_so3_vee(j, back) == RIGID_STATUS_OK && maxdiff(back, w, 3) == 0);
  CHECK(rigid_so3_vee_rmrt(j, back) == RIGID_STATUS_OK && back[0] == 2 * w[0] && back[1] == 2 * w[1] &&
        back[2] == 2 * w[2]);
  {
    /* vee(R - R^T) overflows: DBL_MAX - (-DBL_MAX). */
    double big[9] = {0, -DBL_MAX, 0, DBL_MAX, 0, 0, 0, 0, 0};
    memset(back, SENTINEL, sizeof back);
    CHECK(rigid_so3_vee_rmrt(big, back) == RIGID_STATUS_NOT_REPRESENTABLE && untouched(back, sizeof back));
    CHECK(rigid_so3_vee(big, back) == RIGID_STATUS_OK && back[2] == DBL_MAX);
  }
  CHECK(rigid_so3_generators(j) == RIGID_STATUS_OK && j[5] == -1 && j[7] == 1 && j[9 + 2] == 1 && j[18 + 3] == 1);
  CHECK(rigid_se3_generators(j) == RIGID_STATUS_OK && j[3] == 1 && j[16 + 7] == 1 && j[48 + 9] == 1);

  CHECK(rigid_se3_exp(xi, &p) == RIGID_STATUS_OK && p.ypr_cached == 0);
  CHECK(rigid_se3_log(&p, v) == RIGID_STATUS_OK && maxdiff(v, xi, 6) < 1e-15);
  CHECK(rigid_se3_pseudo_exp(xi, &q) == RIGID_STATUS_OK && q.x == 1 && q.y == -2 && q.z == 0.5);
  CHECK(rigid_se3_pseudo_log(&q, v) == RIGID_STATUS_OK && maxdiff(v, xi, 6) < 1e-15);
  CHECK(rigid_se3_adjoint(&p, j) == RIGID_STATUS_OK);
  CHECK(rigid_se3_left_jacobian(xi, j) == RIGID_STATUS_OK);
  CHECK(rigid_se3_left_jacobian_inverse(xi, j) == RIGID_STATUS_OK);
  CHECK(rigid_se3_jacob_dexpe_de(j) == RIGID_STATUS_OK && j[6 * 9] == 1 && j[1 * 6 + 5] == 1);
  CHECK(rigid_se3_jacob_dexped_de(&p, j) == RIGID_STATUS_OK);
  CHECK(rigid_se3_jacob_ddexpe_de(&p, j) == RIGID_STATUS_OK);
  CHECK(rigid_se3_jacob_daexped_de(&p, &q, j) == RIGID_STATUS_OK);
  CHECK(rigid_se3_jacob_dab_da(&p, &q, j) == RIGID_STATUS_OK);
  CHECK(rigid_se3_jacob_dab_db(&p, &q, j) == RIGID_STATUS_OK);
  CHECK(rigid_se3_jacob_dinv_da(&p, j) == RIGID_STATUS_OK);
  CHECK(rigid_se3_jacob_dlogv_dv(&p, j) == RIGID_STATUS_OK);
  CHECK(rigid_se3_jacob_ddinvp1invp2_de1e2(&p, &q, &p, NULL, NULL) == RIGID_STATUS_OK);
  CHECK(rigid_se3_jacob_ddinvp1invp2_de1e2(&p, NULL, &p, j, j) == RIGID_STATUS_NULL_ARGUMENT);
  {
    rigid_point3d pt = {1, 2, 3};
    CHECK(rigid_se3_jacob_dap_da(&pt, j) == RIGID_STATUS_OK);
    CHECK(rigid_se3_jacob_dpa_da(&p, &pt, j) == RIGID_STATUS_OK);
    CHECK(rigid_se3_jacob_dexpedp_de(&p, &pt, j) == RIGID_STATUS_OK);
    CHECK(rigid_se3_jacob_dp_inv_expd_de(&p, &pt, j) == RIGID_STATUS_OK);
    CHECK(rigid_se3_jacob_daexpedp_de(&p, &q, &pt, j) == RIGID_STATUS_OK);
    CHECK(rigid_se3_jacob_dp_inv_aexpd_de(&p, &q, &pt, j) == RIGID_STATUS_OK);
    CHECK(rigid_se3_jacob_dp_inv_aexpd_de(&p, &q, &pt, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  }

  /* Section 7: vec(A^T) = T(2,3) vec(A); Kronecker; bad sizes and overlap. */
  {
    double a[6] = {1, 2, 3, 4, 5, 6}, at[6] = {1, 4, 2, 5, 3, 6}, va[6], vat[6], t[36], tv[6], k[36];
    CHECK(rigid_vec(a, 2, 3, va) == RIGID_STATUS_OK);
    CHECK(rigid_vec(at, 3, 2, vat) == RIGID_STATUS_OK);
    CHECK(rigid_transposition_permutation(2, 3, t) == RIGID_STATUS_OK);
    for (i = 0; i < 6; i++) {
      int c;
      tv[i] = 0;
      for (c = 0; c < 6; c++) tv[i] += t[6 * i + c] * va[c];
    }
    CHECK(maxdiff(tv, vat, 6) == 0);
    CHECK(rigid_kronecker(a, 2, 3, at, 3, 2, k) == RIGID_STATUS_OK && k[0] == 1 && k[35] == 36);
    CHECK(rigid_kronecker(a, 2, 3, at, 3, 2, a) == RIGID_STATUS_INVALID_ARGUMENT);
    CHECK(rigid_vec(a, 0, 3, va) == RIGID_STATUS_INVALID_ARGUMENT);
    CHECK(rigid_transposition_permutation((size_t)1 << 40, 2, t) == RIGID_STATUS_INVALID_ARGUMENT);
  }

  /* Manifold (Ceres shape): x [+] 0 = x, (x [+] d) [-] x = d, zero quaternion. */
  {
    double x[7] = {1, 2, 3, 0.5, -0.5, 0.5, 0.5}, d[6] = {0.1, -0.2, 0.3, 0.01, 0.02, -0.03}, y[7], m[6], z[6] = {0};
    double zero[7] = {1, 2, 3, 0, 0, 0, 0}, jp[42], jm[42];
    CHECK(rigid_pose3d_quat_manifold_plus(x, z, y) == RIGID_STATUS_OK && maxdiff(x, y, 7) == 0);
    CHECK(rigid_pose3d_quat_manifold_plus(x, d, y) == RIGID_STATUS_OK);
    CHECK(rigid_pose3d_quat_manifold_minus(y, x, m) == RIGID_STATUS_OK && maxdiff(m, d, 6) < 1e-15);
    CHECK(rigid_pose3d_quat_manifold_plus_jacobian(x, jp) == RIGID_STATUS_OK);
    CHECK(rigid_pose3d_quat_manifold_minus_jacobian(x, jm) == RIGID_STATUS_OK);
    CHECK(rigid_pose3d_quat_manifold_plus(zero, d, y) == RIGID_STATUS_ZERO_QUATERNION);
    memcpy(y, x, sizeof x);
    CHECK(rigid_pose3d_quat_manifold_plus(y, d, y) == RIGID_STATUS_OK); /* in place */
  }

  /* Pinhole: behind the camera is a status, outputs untouched. */
  {
    rigid_pinhole cam = {500, 500, 320, 240};
    rigid_point3d front = {0.1, -0.2, 2}, behind = {0.1, 0.2, -1}, on = {1, 1, 0};
    double px[2], dp[6], de[12], dk[8];
    CHECK(rigid_pinhole_project(&cam, &front, px, dp, dk) == RIGID_STATUS_OK);
    CHECK(fabs(px[0] - 345) < 1e-12 && fabs(px[1] - 190) < 1e-12);
    memset(px, SENTINEL, sizeof px);
    CHECK(rigid_pinhole_project(&cam, &behind, px, dp, dk) == RIGID_STATUS_BEHIND_CAMERA);
    CHECK(rigid_pinhole_project(&cam, &on, px, NULL, NULL) == RIGID_STATUS_BEHIND_CAMERA);
    CHECK(untouched(px, sizeof px));
    CHECK(rigid_pinhole_project_composed(&cam, &p, &front, px, dp, de, dk) != RIGID_STATUS_PANIC);
    CHECK(rigid_pinhole_project_inverse_composed(&cam, &p, &front, px, dp, de, dk) != RIGID_STATUS_PANIC);
    CHECK(rigid_pinhole_project(NULL, &front, px, NULL, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  }
}

static rigid_pose3d_pdf_gaussian make_pdf6(double x, double y, double z, double yaw, double pitch, double roll) {
  rigid_pose3d_pdf_gaussian g;
  int i;
  g.mean = make_pose(x, y, z, yaw, pitch, roll);
  for (i = 0; i < 36; i++) g.cov[i] = 0;
  for (i = 0; i < 6; i++) g.cov[7 * i] = i < 3 ? 0.01 : 1e-4;
  g.cov[1] = g.cov[6] = 0.002;
  return g;
}

static void test_gaussian(void) {
  rigid_pose3d_pdf_gaussian a = make_pdf6(1, 2, 3, 0.5, 0.2, -0.3), b = make_pdf6(4, -5, 6, 2.9, 0.7, 2.5);
  rigid_pose3d_pdf_gaussian out, bad, copy;
  rigid_pose3d_quat_pdf_gaussian q, qb, qout;
  rigid_pose3d_pdf_gaussian_inf ia, iout;
  rigid_pose3d_quat_pdf_gaussian_inf qia, qiout;
  rigid_point3d_pdf_gaussian l, lout;
  rigid_pose3d pose;
  rigid_pose3d_quat qpose;
  rigid_sut_parameters sut = {1e-3, 0, 2};
  double d, z[7] = {0.1, -0.2, 0.3, -0.4, 0.5, -0.6, 0.7}, j1[49], j2[49], joint[144];
  int i, k;

  /* Every export succeeds on good input. */
  CHECK(rigid_pose3d_pdf_gaussian_compose(&a, &b, &out) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_pdf_gaussian_compose_pose(&a, &b.mean, &out) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_pdf_gaussian_inverse_compose(&a, &b, &out) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_pdf_gaussian_inverse(&a, &out) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_pdf_gaussian_change_coordinates_reference(&a, &b.mean, &out) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_pdf_gaussian_mahalanobis_distance_to(&a, &b, &d) == RIGID_STATUS_OK && d > 0);
  CHECK(rigid_pose3d_pdf_gaussian_draw_single_sample(&a, z, &pose) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_pdf_jacobians_pose_composition(&a.mean, &b.mean, j1, j2) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_pdf_inverse_jacobian(&a.mean, j1) == RIGID_STATUS_OK);
  for (i = 0; i < 144; i++) joint[i] = 0;
  for (i = 0; i < 6; i++)
    for (k = 0; k < 6; k++) {
      joint[i * 12 + k] = a.cov[i * 6 + k];
      joint[(6 + i) * 12 + 6 + k] = b.cov[i * 6 + k];
    }
  CHECK(rigid_pose3d_pdf_gaussian_compose_correlated(&a.mean, &b.mean, joint, &copy) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_pdf_gaussian_compose(&a, &b, &out) == RIGID_STATUS_OK);
  CHECK(maxdiff(copy.cov, out.cov, 36) < 1e-15); /* no cross terms: the independent composition */
  CHECK(rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian(&a, RIGID_CONVERSION_LINEAR, NULL, &q) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian(&b, RIGID_CONVERSION_UNSCENTED, &sut, &qb) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_pdf_gaussian_from_pose3d_quat_pdf_gaussian(&q, RIGID_CONVERSION_LINEAR, NULL, &out) == RIGID_STATUS_OK);
  CHECK(maxdiff(out.cov, a.cov, 36) < 1e-15);
  CHECK(rigid_pose3d_quat_pdf_gaussian_compose(&q, &qb, &qout) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_pdf_gaussian_compose_pose(&q, &qb.mean, &qout) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_pdf_gaussian_inverse_compose(&q, &qb, &qout) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_pdf_gaussian_inverse(&q, &qout) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_pdf_gaussian_change_coordinates_reference(&q, &qb.mean, &qout) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_pdf_gaussian_inverse_composition_cross_correlation(&q, &qb, &qout) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_pdf_gaussian_draw_single_sample(&q, z, &qpose) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_pdf_jacobians_pose_composition(&q.mean, &qb.mean, j1, j2, NULL) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_pdf_inverse_jacobian(&q.mean, j1) == RIGID_STATUS_OK);
  /* A 7x7 from 6D by linearization has rank 6: the Mahalanobis distance needs an
   * inverse. The unscented one has full rank. */
  CHECK(rigid_pose3d_quat_pdf_gaussian_mahalanobis_distance_to(&q, &q, &d) == RIGID_STATUS_SINGULAR);
  CHECK(rigid_pose3d_quat_pdf_gaussian_mahalanobis_distance_to(&qb, &qb, &d) == RIGID_STATUS_OK && d == 0);
  CHECK(rigid_pose3d_pdf_gaussian_inf_from_pose3d_pdf_gaussian(&a, &ia) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_pdf_gaussian_inf_to_pose3d_pdf_gaussian(&ia, &out) == RIGID_STATUS_OK);
  CHECK(maxdiff(out.cov, a.cov, 36) < 1e-15);
  CHECK(rigid_pose3d_pdf_gaussian_inf_compose(&ia, &ia, &iout) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_pdf_gaussian_inf_inverse_compose(&ia, &ia, &iout) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_pdf_gaussian_inf_compose_pose(&ia, &b.mean, &iout) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_pdf_gaussian_inf_inverse(&ia, &iout) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_pdf_gaussian_inf_change_coordinates_reference(&ia, &b.mean, &iout) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_pdf_gaussian_inf_from_pose3d_quat_pdf_gaussian(&q, &qia) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_pdf_gaussian_inf_to_pose3d_quat_pdf_gaussian(&qia, &qout) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_pdf_gaussian_inf_compose(&qia, &qia, &qiout) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_pdf_gaussian_inf_inverse_compose(&qia, &qia, &qiout) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_pdf_gaussian_inf_compose_pose(&qia, &qb.mean, &qiout) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_pdf_gaussian_inf_inverse(&qia, &qiout) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_pdf_gaussian_inf_change_coordinates_reference(&qia, &qb.mean, &qiout) == RIGID_STATUS_OK);
  l.mean.x = 10; l.mean.y = 11; l.mean.z = 12;
  for (i = 0; i < 9; i++) l.cov[i] = i % 4 == 0 ? 0.04 : 0;
  CHECK(rigid_pose3d_pdf_gaussian_compose_point(&a, &l, &lout) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_pdf_gaussian_inverse_compose_point(&a, &l, &lout) == RIGID_STATUS_OK);

  /* NULL arguments. */
  CHECK(rigid_pose3d_pdf_gaussian_compose(NULL, &b, &out) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_pdf_gaussian_compose(&a, NULL, &out) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_pdf_gaussian_compose(&a, &b, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_pdf_gaussian_draw_single_sample(&a, NULL, &pose) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_pdf_gaussian_compose_correlated(&a.mean, &b.mean, NULL, &out) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_pdf_jacobians_pose_composition(&a.mean, &b.mean, NULL, j2) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_quat_pdf_jacobians_pose_composition(&q.mean, &qb.mean, j1, NULL, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_quat_pdf_gaussian_inverse(NULL, &qout) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_pdf_gaussian_inf_inverse(&ia, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_pdf_gaussian_mahalanobis_distance_to(&a, &b, NULL) == RIGID_STATUS_NULL_ARGUMENT);

  /* Bad covariances and selectors; outputs untouched. */
  memset(&out, SENTINEL, sizeof out);
  memset(&qout, SENTINEL, sizeof qout);
  memset(&iout, SENTINEL, sizeof iout);
  bad = a;
  bad.cov[1] += 1e-3; /* not symmetric */
  CHECK(rigid_pose3d_pdf_gaussian_compose(&bad, &b, &out) == RIGID_STATUS_NOT_SYMMETRIC_PSD);
  bad = a;
  bad.cov[0] = -0.01; /* negative variance */
  CHECK(rigid_pose3d_pdf_gaussian_inverse(&bad, &out) == RIGID_STATUS_NOT_SYMMETRIC_PSD);
  bad = a;
  bad.cov[1] = bad.cov[6] = 0.5; /* |corr| > 1: an eigenvalue < 0 */
  CHECK(rigid_pose3d_pdf_gaussian_inverse(&bad, &out) == RIGID_STATUS_NOT_SYMMETRIC_PSD);
  bad = a;
  bad.cov[14] = NAN;
  CHECK(rigid_pose3d_pdf_gaussian_compose_pose(&bad, &b.mean, &out) == RIGID_STATUS_NON_FINITE);
  bad = a;
  bad.mean.x = INFINITY;
  CHECK(rigid_pose3d_pdf_gaussian_compose(&a, &bad, &out) == RIGID_STATUS_NON_FINITE);
  bad = a;
  for (i = 0; i < 36; i++) bad.cov[i] = 0; /* zero covariance: valid, but no information form */
  CHECK(rigid_pose3d_pdf_gaussian_inverse(&bad, &copy) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_pdf_gaussian_inf_from_pose3d_pdf_gaussian(&bad, &iout) == RIGID_STATUS_SINGULAR);
  CHECK(rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian(&a, 2, NULL, &qout) == RIGID_STATUS_INVALID_ARGUMENT);
  sut.alpha = 0;
  CHECK(rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian(&a, RIGID_CONVERSION_UNSCENTED, &sut, &qout) ==
        RIGID_STATUS_INVALID_ARGUMENT);
  sut.alpha = 1e-3;
  sut.kappa = -6;
  CHECK(rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian(&a, RIGID_CONVERSION_UNSCENTED, &sut, &qout) ==
        RIGID_STATUS_INVALID_ARGUMENT);
  qb = q;
  qb.mean.qr = qb.mean.qx = qb.mean.qy = qb.mean.qz = 0;
  CHECK(rigid_pose3d_quat_pdf_gaussian_compose(&q, &qb, &qout) == RIGID_STATUS_ZERO_QUATERNION);
  for (i = 0; i < 144; i++) joint[i] = 0;
  joint[1] = joint[12] = 1; /* a covariance between two zero variances */
  CHECK(rigid_pose3d_pdf_gaussian_compose_correlated(&a.mean, &b.mean, joint, &out) == RIGID_STATUS_NOT_SYMMETRIC_PSD);
  CHECK(untouched(&out, sizeof out));
  CHECK(untouched(&qout, sizeof qout));
  CHECK(untouched(&iout, sizeof iout));

  /* Aliasing: out may be an input. */
  copy = a;
  CHECK(rigid_pose3d_pdf_gaussian_compose(&a, &b, &out) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_pdf_gaussian_compose(&copy, &b, &copy) == RIGID_STATUS_OK);
  CHECK(memcmp(&copy, &out, sizeof out) == 0);
  copy = b;
  CHECK(rigid_pose3d_pdf_gaussian_compose(&a, &copy, &copy) == RIGID_STATUS_OK);
  CHECK(memcmp(&copy, &out, sizeof out) == 0);
  qout = q;
  CHECK(rigid_pose3d_quat_pdf_gaussian_inverse(&qout, &qout) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_quat_pdf_gaussian_inverse(&q, &qb) == RIGID_STATUS_OK);
  CHECK(memcmp(&qout, &qb, sizeof qb) == 0);
  /* The Jacobian may be written over the pose's own cov. */
  copy = a;
  CHECK(rigid_pose3d_pdf_jacobians_pose_composition(&copy.mean, &b.mean, copy.cov, j2) == RIGID_STATUS_OK);
}

/* The identity initializers work in static initializers and equal the
 * functions' output byte for byte; the zero-initialized pose is rejected. */
static const rigid_pose3d STATIC_IDENTITY = RIGID_POSE3D_IDENTITY;
static const rigid_pose3d_quat STATIC_QUAT_IDENTITY = RIGID_POSE3D_QUAT_IDENTITY;
static const rigid_quaternion STATIC_Q_IDENTITY = RIGID_QUATERNION_IDENTITY;

static void test_identity_initializers(void) {
  rigid_pose3d p, zero;
  rigid_pose3d_quat pq;
  rigid_quaternion q;
  rigid_point3d l = {1, 2, 3}, g;
  memset(&zero, 0, sizeof zero);
  CHECK(rigid_pose3d_identity(&p) == RIGID_STATUS_OK && memcmp(&p, &STATIC_IDENTITY, sizeof p) == 0);
  CHECK(rigid_pose3d_quat_identity(&pq) == RIGID_STATUS_OK && memcmp(&pq, &STATIC_QUAT_IDENTITY, sizeof pq) == 0);
  CHECK(rigid_quaternion_identity(&q) == RIGID_STATUS_OK && memcmp(&q, &STATIC_Q_IDENTITY, sizeof q) == 0);
  CHECK(rigid_pose3d_compose_point(&STATIC_IDENTITY, &l, &g, NULL, NULL, NULL, 0) == RIGID_STATUS_OK);
  CHECK(g.x == 1 && g.y == 2 && g.z == 3);
  CHECK(rigid_pose3d_compose_point(&zero, &l, &g, NULL, NULL, NULL, 0) == RIGID_STATUS_NOT_A_ROTATION);
}

/* Text: the size query, a short buffer left untouched, the exact form read
 * back, MRPT's example (docs of CPose3D::asString). */
static void test_text(void) {
  rigid_pose3d p, back;
  rigid_pose3d_quat q = {0.02, 1.04, -0.8, 0.5, 0.5, -0.5, 0.5}, qb;
  char buf[RIGID_TEXT_CAPACITY], small[8];
  size_t n = 0, q_len = 0;
  const char *expect = "[1.000000 2.000000 3.000000 28.647890 5.729578 -11.459156]";
  CHECK(rigid_pose3d_from_xyz_yaw_pitch_roll(1, 2, 3, 0.5, 0.1, -0.2, &p) == RIGID_STATUS_OK);
  CHECK(rigid_pose3d_as_string(&p, RIGID_TEXT_MRPT, NULL, 0, &q_len) == RIGID_STATUS_OK && q_len == strlen(expect));
  CHECK(rigid_pose3d_as_string(&p, RIGID_TEXT_MRPT, buf, sizeof buf, &n) == RIGID_STATUS_OK && n == q_len);
  CHECK(strcmp(buf, expect) == 0);
  memset(small, SENTINEL, sizeof small);
  CHECK(rigid_pose3d_as_string(&p, RIGID_TEXT_MRPT, small, sizeof small, &n) == RIGID_STATUS_BUFFER_TOO_SMALL);
  CHECK(untouched(small, sizeof small));
  CHECK(rigid_pose3d_as_string(&p, 2, buf, sizeof buf, NULL) == RIGID_STATUS_INVALID_ARGUMENT);
  CHECK(rigid_pose3d_as_string(&p, RIGID_TEXT_MRPT, NULL, 0, NULL) == RIGID_STATUS_NULL_ARGUMENT);
  CHECK(rigid_pose3d_from_string(buf, strlen(buf), &back) == RIGID_STATUS_OK && back.x == 1 && back.z == 3);
  CHECK(rigid_pose3d_quat_as_string(&q, RIGID_TEXT_EXACT, buf, sizeof buf, NULL) == RIGID_STATUS_OK);
  CHECK(strcmp(buf, "[0.02 1.04 -0.80000000000000004 0.5 0.5 -0.5 0.5]") == 0);
  CHECK(rigid_pose3d_quat_from_string(buf, strlen(buf), &qb) == RIGID_STATUS_OK && memcmp(&q, &qb, sizeof q) == 0);
  memset(&back, SENTINEL, sizeof back);
  CHECK(rigid_pose3d_from_string("[1 2 oops]", 10, &back) == RIGID_STATUS_PARSE_ERROR);
  CHECK(untouched(&back, sizeof back));
  /* Only `len` bytes are read: a prefix of a longer text. */
  CHECK(rigid_pose3d_from_string("[1 2 3 4 5 6]xyz", 13, &back) == RIGID_STATUS_OK && back.y == 2);
}

int main(void) {
  test_version();
  test_text();
  test_identity_initializers();
  test_status_str();
  test_null_arguments();
  test_bad_input();
  test_extreme_quaternions();
  test_aliasing();
  test_values();
  test_lie();
  test_gaussian();
  printf("api_test: %d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}
