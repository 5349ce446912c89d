/* The least-squares handle (rigid_problem_*, rigid_solver_*), in strict C99:
 * a ring of poses with odometry and loop closures solved by LM and GN to
 * the chi² its noise predicts and near its ground truth; a camera pose from
 * 40 pixels (PnP on the same engine); points seen from poses; the marginal
 * against the covariance of the estimate's error over 200 noise draws; the
 * callback, the iteration records and the stop codes; g2o and TORO text
 * round trips with line-numbered errors; and every documented bad input,
 * each returning its status and leaving the problem as it was (counts,
 * cost and values compared before and after). Exit 1 on any failure. */
#include <rigid.h>

#include "abi_handles.h"

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

static int failures;
#define CHECK(c)                                                     \
  do {                                                               \
    if (!(c)) {                                                      \
      failures++;                                                    \
      fprintf(stderr, "%s:%d: CHECK(%s) failed\n", __FILE__, __LINE__, #c); \
    }                                                                \
  } while (0)
#define IS(call, status) is_((int)(call), (int)(status), #call, __LINE__)

/* The statuses each handle export returned here (bit s: status s), against
 * the lists of include/rigid.h (abi_handles.h, generated): every documented
 * status but OUT_OF_MEMORY (which no test can bring about) must be seen,
 * and nothing else. */
static unsigned observed[ABI_N_HANDLE_EXPORTS];

static void is_(int got, int want, const char *call, int line) {
  size_t k, n = strcspn(call, "(");
  for (k = 0; k < ABI_N_HANDLE_EXPORTS; k++)
    if (strlen(ABI_HANDLE_EXPORTS[k].name) == n && strncmp(call, ABI_HANDLE_EXPORTS[k].name, n) == 0 && got >= 0 &&
        got < 32)
      observed[k] |= 1u << got;
  if (got != want) {
    failures++;
    fprintf(stderr, "%s:%d: %s returned %s, expected %s\n", __FILE__, line, call, rigid_status_str(got),
            rigid_status_str(want));
  }
}

static void statuses_match_their_lists(void) {
  size_t k;
  int s;
  for (k = 0; k < ABI_N_HANDLE_EXPORTS; k++) {
    unsigned doc = ABI_HANDLE_EXPORTS[k].documented, obs = observed[k];
    unsigned must = doc & ~(1u << RIGID_STATUS_OUT_OF_MEMORY);
    if ((obs & ~doc) == 0 && (must & ~obs) == 0) continue;
    failures++;
    fprintf(stderr, "STATUSES %s:", ABI_HANDLE_EXPORTS[k].name);
    for (s = 0; s < 16; s++) {
      if ((obs & ~doc) >> s & 1) fprintf(stderr, " +%s(not listed)", ABI_STATUS_NAMES[s]);
      if ((must & ~obs) >> s & 1) fprintf(stderr, " -%s(never seen)", ABI_STATUS_NAMES[s]);
    }
    fprintf(stderr, "\n");
  }
}

static unsigned long long seed = 88172645463325252ull;
static double uniform(void) { /* xorshift64 */
  seed ^= seed << 13;
  seed ^= seed >> 7;
  seed ^= seed << 17;
  return (double)(seed >> 11) / 9007199254740992.0;
}
static double normal(void) {
  double u = uniform(), v = uniform();
  return sqrt(-2.0 * log(u + 1e-300)) * cos(6.283185307179586 * v);
}

static rigid_pose3d pose(double x, double y, double z, double yaw, double pitch, double roll) {
  rigid_pose3d p;
  if (rigid_pose3d_from_xyz_yaw_pitch_roll(x, y, z, yaw, pitch, roll, &p) != RIGID_STATUS_OK) failures++;
  return p;
}
static rigid_pose3d compose(const rigid_pose3d *a, const rigid_pose3d *b) {
  rigid_pose3d c;
  if (rigid_pose3d_compose_from(a, b, &c) != RIGID_STATUS_OK) failures++;
  return c;
}
static rigid_pose3d between(const rigid_pose3d *a, const rigid_pose3d *b) { /* a⁻¹·b */
  rigid_pose3d c;
  if (rigid_pose3d_inverse_compose_from(b, a, &c) != RIGID_STATUS_OK) failures++;
  return c;
}
/* The distance of a and b in se(3): |log(a⁻¹·b)|∞. */
static double distance(const rigid_pose3d *a, const rigid_pose3d *b) {
  rigid_pose3d d = between(a, b);
  double xi[6], m = 0;
  int k;
  if (rigid_se3_log(&d, xi) != RIGID_STATUS_OK) failures++;
  for (k = 0; k < 6; k++) m = fabs(xi[k]) > m ? fabs(xi[k]) : m;
  return m;
}
static rigid_pose3d noisy(const rigid_pose3d *z, double st, double sr) {
  double xi[6];
  rigid_pose3d e;
  int k;
  for (k = 0; k < 6; k++) xi[k] = normal() * (k < 3 ? st : sr);
  if (rigid_se3_exp(xi, &e) != RIGID_STATUS_OK) failures++;
  return compose(z, &e);
}

#define N 40
#define ST 0.05
#define SR 0.01
static rigid_pose3d truth[N];
static double info6[36];

/* A ring of N poses, odometry k→k+1 and closures k→k+8 every 4, measured
 * with noise; the initial estimate composes the odometry; pose 0 fixed. */
static rigid_problem *ring(size_t *edges) {
  rigid_problem *p = NULL;
  rigid_pose3d init[N], z[N];
  int k;
  size_t id;
  IS(rigid_problem_new(&p), RIGID_STATUS_OK);
  for (k = 0; k < N; k++) {
    double a = 6.283185307179586 * k / N;
    truth[k] = pose(8 * cos(a), 8 * sin(a), 0.1 * k, a + 1.57, 0.05 * sin(a), 0.02);
  }
  for (k = 0; k + 1 < N; k++) {
    rigid_pose3d t = between(&truth[k], &truth[k + 1]);
    z[k] = noisy(&t, ST, SR);
  }
  init[0] = truth[0];
  for (k = 1; k < N; k++) init[k] = compose(&init[k - 1], &z[k - 1]);
  for (k = 0; k < N; k++) {
    IS(rigid_problem_add_pose(p, &init[k], k == 0, &id), RIGID_STATUS_OK);
    CHECK(id == (size_t)k);
  }
  *edges = 0;
  for (k = 0; k + 1 < N; k++, ++*edges) IS(rigid_problem_add_between(p, k, k + 1, &z[k], info6), RIGID_STATUS_OK);
  for (k = 0; k + 8 < N; k += 4, ++*edges) {
    rigid_pose3d t = between(&truth[k], &truth[k + 8]);
    rigid_pose3d m = noisy(&t, ST, SR);
    IS(rigid_problem_add_between(p, k, k + 8, &m, info6), RIGID_STATUS_OK);
  }
  return p;
}

static int stop_after_two(const rigid_solver_iteration *it, void *user) {
  ++*(int *)user;
  return it->index >= 1;
}

/* What a failed call must leave: counts, cost and every value. */
typedef struct {
  size_t vars, factors;
  double cost;
  rigid_pose3d poses[N];
} snapshot;
static void snap(const rigid_problem *p, snapshot *s) {
  size_t k;
  memset(s, 0, sizeof *s);
  IS(rigid_problem_counts(p, &s->vars, &s->factors), RIGID_STATUS_OK);
  IS(rigid_problem_cost(p, NULL, &s->cost), RIGID_STATUS_OK);
  for (k = 0; k < s->vars && k < N; k++) IS(rigid_problem_pose(p, k, &s->poses[k]), RIGID_STATUS_OK);
}
static void unchanged(const rigid_problem *p, const snapshot *a, int line) {
  snapshot b;
  snap(p, &b);
  if (memcmp(a, &b, sizeof b) != 0) {
    failures++;
    fprintf(stderr, "line %d: a failed call changed the problem\n", line);
  }
}

static void solve_rings(void) {
  int m;
  for (m = 0; m < 6; m++) {
    static const int METHODS[3] = {RIGID_SOLVER_DOGLEG, RIGID_SOLVER_LM, RIGID_SOLVER_GN};
    size_t edges, k;
    rigid_problem *p = ring(&edges);
    rigid_solver_options o;
    rigid_solver_summary s;
    rigid_solver_iteration its[100];
    double chi2, dof, worst = 0;
    IS(rigid_solver_options_default(&o), RIGID_STATUS_OK);
    CHECK(o.size == sizeof o && o.method == RIGID_SOLVER_DOGLEG && o.initialization == RIGID_INITIALIZE_AUTO);
    o.method = METHODS[m % 3];
    o.initialization = m < 3 ? RIGID_INITIALIZE_CHORDAL : RIGID_INITIALIZE_NONE;
    IS(rigid_problem_optimize(p, &o, &s, its, 100, NULL, NULL), RIGID_STATUS_OK);
    chi2 = 2 * s.final_cost;
    dof = 6.0 * (double)edges - 6.0 * (N - 1);
    /* chi² of the optimum: dof ± 4σ (σ = √(2·dof)). */
    CHECK(fabs(chi2 - dof) < 4 * sqrt(2 * dof));
    CHECK(s.initial_cost > 10 * s.final_cost);
    CHECK(s.stop == RIGID_STOP_COST || s.stop == RIGID_STOP_GRADIENT || s.stop == RIGID_STOP_STEP);
    CHECK(s.iterations > 0 && s.iterations < 100 && its[s.iterations - 1].index == s.iterations - 1);
    CHECK(fabs(its[s.iterations - 1].cost - s.final_cost) <= 1e-12 * s.final_cost);
    CHECK(s.unknowns == 6 * (N - 1) && s.factor_entries > 0 && s.time_total >= s.time_factorize);
    CHECK(s.initialization == o.initialization && s.rank_deficient == 0 && s.start_fit == 0);
    CHECK(s.accepted > 0 && s.accepted <= s.iterations);
    /* One factorization per accepted step at most, more only where LM refused steps. */
    CHECK(s.factorizations > 0 && (o.method == RIGID_SOLVER_LM || s.factorizations <= (size_t)s.accepted));
    CHECK(s.start_cost >= s.final_cost && (m >= 3 ? s.start_cost == s.initial_cost : 1));
    for (k = 0; k < N; k++) {
      rigid_pose3d x;
      double d;
      IS(rigid_problem_pose(p, k, &x), RIGID_STATUS_OK);
      d = distance(&x, &truth[k]);
      worst = d > worst ? d : worst;
    }
    CHECK(worst < 0.5);
    {
      double c;
      IS(rigid_problem_cost(p, NULL, &c), RIGID_STATUS_OK);
      CHECK(c == s.final_cost);
    }
    rigid_problem_free(p);
  }
}

static void callback_and_stops(void) {
  size_t edges;
  rigid_problem *p = ring(&edges);
  rigid_solver_summary s;
  rigid_solver_iteration its[1];
  int calls = 0;
  IS(rigid_problem_optimize(p, NULL, &s, its, 1, stop_after_two, &calls), RIGID_STATUS_OK);
  CHECK(s.stop == RIGID_STOP_INTERRUPTED && s.iterations == 2 && calls == 2 && its[0].index == 0);
  /* Everything fixed: nothing to do, nothing moves. */
  {
    snapshot a;
    size_t k;
    for (k = 0; k < N; k++) IS(rigid_problem_set_fixed(p, k, 1), RIGID_STATUS_OK);
    snap(p, &a);
    IS(rigid_problem_optimize(p, NULL, &s, NULL, 0, NULL, NULL), RIGID_STATUS_OK);
    CHECK(s.stop == RIGID_STOP_NOTHING_TO_DO);
    unchanged(p, &a, __LINE__);
  }
  rigid_problem_free(p);
}

static void bad_inputs(void) {
  size_t edges, id = 99;
  rigid_problem *p = ring(&edges);
  rigid_pose3d z = pose(1, 0, 0, 0, 0, 0), bad = z;
  double nan_info[36], neg[36], asym[36], xyz[3] = {1, 2, 3}, cov[36];
  rigid_solver_options o;
  snapshot a;
  int k;
  memcpy(nan_info, info6, sizeof info6);
  memcpy(neg, info6, sizeof info6);
  memcpy(asym, info6, sizeof info6);
  nan_info[7] = NAN;
  neg[14] = -1;
  asym[1] = 5;
  snap(p, &a);
  IS(rigid_problem_add_between(p, 0, N + 5, &z, info6), RIGID_STATUS_UNKNOWN_VARIABLE);
  IS(rigid_problem_add_between(p, 3, 3, &z, info6), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_add_between(p, 0, 1, &z, nan_info), RIGID_STATUS_NON_FINITE);
  IS(rigid_problem_add_between(p, 0, 1, &z, neg), RIGID_STATUS_NOT_SYMMETRIC_PSD);
  IS(rigid_problem_add_between(p, 0, 1, &z, asym), RIGID_STATUS_NOT_SYMMETRIC_PSD);
  IS(rigid_problem_add_between(p, 0, 1, NULL, info6), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_add_between(p, 0, 1, &z, NULL), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_add_between(NULL, 0, 1, &z, info6), RIGID_STATUS_NULL_ARGUMENT);
  bad.x = NAN;
  IS(rigid_problem_add_between(p, 0, 1, &bad, info6), RIGID_STATUS_NON_FINITE);
  IS(rigid_problem_add_pose(p, &bad, 0, &id), RIGID_STATUS_NON_FINITE);
  memset(&bad, 0, sizeof bad);
  IS(rigid_problem_add_pose(p, &bad, 0, &id), RIGID_STATUS_NOT_A_ROTATION);
  IS(rigid_problem_add_pose(p, &z, 2, &id), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_add_prior(p, N, &z, info6), RIGID_STATUS_UNKNOWN_VARIABLE);
  IS(rigid_problem_set_fixed(p, N, 1), RIGID_STATUS_UNKNOWN_VARIABLE);
  IS(rigid_problem_set_fixed(p, 0, -1), RIGID_STATUS_INVALID_ARGUMENT);
  xyz[1] = INFINITY;
  IS(rigid_problem_add_point(p, xyz, 0, &id), RIGID_STATUS_NON_FINITE);
  IS(rigid_problem_point(p, 0, xyz), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_point(p, N, xyz), RIGID_STATUS_UNKNOWN_VARIABLE);
  IS(rigid_problem_pose(p, N, &bad), RIGID_STATUS_UNKNOWN_VARIABLE);
  IS(rigid_problem_set_pose(p, N, &z), RIGID_STATUS_UNKNOWN_VARIABLE);
  IS(rigid_problem_set_pose(p, 1, &bad), RIGID_STATUS_NOT_A_ROTATION);
  IS(rigid_problem_set_point(p, 1, xyz), RIGID_STATUS_NON_FINITE);
  xyz[1] = 0;
  IS(rigid_problem_set_point(p, 1, xyz), RIGID_STATUS_INVALID_ARGUMENT);
  xyz[1] = INFINITY;
  {
    double z3[3] = {0, 0, 1}, i3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    IS(rigid_problem_add_point_observation(p, 0, 1, z3, i3), RIGID_STATUS_INVALID_ARGUMENT);
  }
  CHECK(id == 99);
  IS(rigid_solver_options_default(&o), RIGID_STATUS_OK);
  o.method = 7;
  IS(rigid_problem_optimize(p, &o, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_solver_options_default(&o), RIGID_STATUS_OK);
  o.gradient_tolerance = -1;
  IS(rigid_problem_optimize(p, &o, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  o.gradient_tolerance = NAN;
  IS(rigid_problem_optimize(p, &o, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_NON_FINITE);
  IS(rigid_solver_options_default(&o), RIGID_STATUS_OK);
  o.robust = RIGID_ROBUST_HUBER;
  o.robust_width = -1; /* 0 is the factor's own width */
  IS(rigid_problem_optimize(p, &o, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_optimize(p, NULL, NULL, NULL, 3, NULL, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  {
    /* The cost checks the kernel as optimize does. */
    double c = 42;
    o.robust_width = -1;
    IS(rigid_problem_cost(p, &o, &c), RIGID_STATUS_INVALID_ARGUMENT);
    CHECK(c == 42);
  }
  /* The options' size: below the first version or above this header's is
   * refused; the first version's size takes the later fields' defaults. */
  IS(rigid_solver_options_default(&o), RIGID_STATUS_OK);
  o.size = sizeof o + 8;
  IS(rigid_problem_optimize(p, &o, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  o.size = offsetof(rigid_solver_options, initial_damping);
  IS(rigid_problem_optimize(p, &o, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  o.size = offsetof(rigid_solver_options, damping);
  o.damping = 99; /* beyond the caller's size: not read */
  o.initial_radius = -1;
  {
    double c;
    IS(rigid_problem_cost(p, &o, &c), RIGID_STATUS_OK);
  }
  o.size = sizeof o;
  IS(rigid_problem_optimize(p, &o, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  o.damping = RIGID_DAMPING_IDENTITY;
  IS(rigid_problem_optimize(p, &o, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_marginal(p, NULL, 0, cov), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_marginal(p, NULL, N, cov), RIGID_STATUS_UNKNOWN_VARIABLE);
  unchanged(p, &a, __LINE__);
  /* The gauge: no fixed pose and no prior. */
  IS(rigid_problem_set_fixed(p, 0, 0), RIGID_STATUS_OK);
  snap(p, &a);
  IS(rigid_problem_optimize(p, NULL, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_UNCONSTRAINED);
  IS(rigid_problem_marginal(p, NULL, 3, cov), RIGID_STATUS_UNCONSTRAINED);
  unchanged(p, &a, __LINE__);
  /* A prior fixes the gauge as well as a fixed pose. */
  IS(rigid_problem_add_prior(p, 0, &truth[0], info6), RIGID_STATUS_OK);
  IS(rigid_problem_optimize(p, NULL, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_OK);
  /* A lone free pose, without factors. */
  IS(rigid_problem_add_pose(p, &z, 0, &id), RIGID_STATUS_OK);
  IS(rigid_problem_optimize(p, NULL, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_UNCONSTRAINED);
  rigid_problem_free(p);
  rigid_problem_free(NULL);
  IS(rigid_problem_new(NULL), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_solver_options_default(NULL), RIGID_STATUS_NULL_ARGUMENT);
  for (k = 0; k < 16; k++) CHECK(strlen(rigid_status_str(k)) > 1);
}

/* PnP on the engine: one free camera pose, 40 fixed points, pixels with
 * 0.5 px noise; the pose from a 10 cm, 3° wrong start. */
static void pnp(void) {
  rigid_pinhole cam = {500, 500, 320, 240};
  rigid_pose3d cam_truth = pose(0.3, -0.2, 0.1, 0.2, -0.1, 0.05), start, est;
  rigid_problem *p = NULL;
  double info2[4] = {4, 0, 0, 4}, cov[36];
  size_t cam_id, k;
  IS(rigid_problem_new(&p), RIGID_STATUS_OK);
  start = pose(0.4, -0.15, 0.05, 0.25, -0.08, 0.05);
  IS(rigid_problem_add_pose(p, &start, 0, &cam_id), RIGID_STATUS_OK);
  for (k = 0; k < 40; k++) {
    rigid_point3d l = {uniform() * 4 - 2, uniform() * 3 - 1.5, 2 + uniform() * 6}, w;
    double xyz[3], uv[2];
    size_t pid;
    IS(rigid_pose3d_compose_point(&cam_truth, &l, &w, NULL, NULL, NULL, 0), RIGID_STATUS_OK);
    xyz[0] = w.x, xyz[1] = w.y, xyz[2] = w.z;
    IS(rigid_problem_add_point(p, xyz, 1, &pid), RIGID_STATUS_OK);
    uv[0] = cam.fx * l.x / l.z + cam.cx + 0.5 * normal();
    uv[1] = cam.fy * l.y / l.z + cam.cy + 0.5 * normal();
    IS(rigid_problem_add_projection(p, cam_id, pid, &cam, uv, info2), RIGID_STATUS_OK);
  }
  IS(rigid_problem_optimize(p, NULL, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_OK);
  IS(rigid_problem_pose(p, cam_id, &est), RIGID_STATUS_OK);
  CHECK(distance(&est, &cam_truth) < 0.02);
  IS(rigid_problem_marginal(p, NULL, cam_id, cov), RIGID_STATUS_OK);
  for (k = 0; k < 6; k++) CHECK(cov[k * 7] > 0 && cov[k * 7] < 1e-3 && cov[k * 6 + (k + 1) % 6] == cov[((k + 1) % 6) * 6 + k]);
  /* A point anchored in a fixed pose (relative bundle adjustment), seen
   * from its anchor and from the camera without noise: the two rays
   * meet at it again. */
  {
    rigid_problem *r = NULL;
    rigid_pose3d anchor = pose(0.1, 0.2, 0.0, 0.1, 0.0, 0.0);
    rigid_point3d q = {0.2, -0.1, 4.0}, w, l;
    double start_q[3] = {0.3, 0.0, 3.5}, uv_a[2], uv_c[2], got[3];
    size_t a_id, c_id, q_id;
    IS(rigid_problem_new(&r), RIGID_STATUS_OK);
    IS(rigid_problem_add_pose(r, &anchor, 1, &a_id), RIGID_STATUS_OK);
    IS(rigid_problem_add_pose(r, &cam_truth, 1, &c_id), RIGID_STATUS_OK);
    IS(rigid_problem_add_point(r, start_q, 0, &q_id), RIGID_STATUS_OK);
    IS(rigid_pose3d_compose_point(&anchor, &q, &w, NULL, NULL, NULL, 0), RIGID_STATUS_OK);
    IS(rigid_pose3d_inverse_compose_point(&cam_truth, &w, &l, NULL, NULL, NULL), RIGID_STATUS_OK);
    uv_a[0] = cam.fx * q.x / q.z + cam.cx, uv_a[1] = cam.fy * q.y / q.z + cam.cy;
    uv_c[0] = cam.fx * l.x / l.z + cam.cx, uv_c[1] = cam.fy * l.y / l.z + cam.cy;
    IS(rigid_problem_add_anchored_projection(r, a_id, a_id, q_id, &cam, uv_a, info2), RIGID_STATUS_OK);
    IS(rigid_problem_add_anchored_projection(r, a_id, c_id, q_id, &cam, uv_c, info2), RIGID_STATUS_OK);
    IS(rigid_problem_optimize(r, NULL, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_OK);
    IS(rigid_problem_point(r, q_id, got), RIGID_STATUS_OK);
    CHECK(fabs(got[0] - q.x) < 1e-6 && fabs(got[1] - q.y) < 1e-6 && fabs(got[2] - q.z) < 1e-6);
    rigid_problem_free(r);
  }
  /* A point behind the camera at the start. */
  {
    double xyz[3] = {0.4, -0.15, -5}, uv[2] = {320, 240};
    size_t pid;
    IS(rigid_problem_add_point(p, xyz, 1, &pid), RIGID_STATUS_OK);
    IS(rigid_problem_add_projection(p, cam_id, pid, &cam, uv, info2), RIGID_STATUS_OK);
    IS(rigid_problem_optimize(p, NULL, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_BEHIND_CAMERA);
  }
  rigid_problem_free(p);
}

/* Points observed from fixed poses (a landmark map), and a free pose that
 * sees them. */
static void points(void) {
  rigid_problem *p = NULL;
  rigid_pose3d a = pose(0, 0, 0, 0, 0, 0), b = pose(2, 0, 0, 0.3, 0, 0), x;
  double i3[9] = {100, 0, 0, 0, 100, 0, 0, 0, 100}, l[3];
  size_t pa, pb, k;
  IS(rigid_problem_new(&p), RIGID_STATUS_OK);
  IS(rigid_problem_add_pose(p, &a, 1, &pa), RIGID_STATUS_OK);
  x = pose(1.8, 0.2, 0.1, 0.2, 0.05, 0);
  IS(rigid_problem_add_pose(p, &x, 0, &pb), RIGID_STATUS_OK);
  for (k = 0; k < 10; k++) {
    rigid_point3d w = {uniform() * 10, uniform() * 10 - 5, uniform() * 3}, la, lb;
    double xyz[3] = {w.x + 0.3, w.y - 0.2, w.z}, za[3], zb[3];
    size_t id;
    IS(rigid_pose3d_inverse_compose_point(&a, &w, &la, NULL, NULL, NULL), RIGID_STATUS_OK);
    IS(rigid_pose3d_inverse_compose_point(&b, &w, &lb, NULL, NULL, NULL), RIGID_STATUS_OK);
    za[0] = la.x, za[1] = la.y, za[2] = la.z;
    zb[0] = lb.x, zb[1] = lb.y, zb[2] = lb.z;
    IS(rigid_problem_add_point(p, xyz, 0, &id), RIGID_STATUS_OK);
    IS(rigid_problem_add_point_observation(p, pa, id, za, i3), RIGID_STATUS_OK);
    IS(rigid_problem_add_point_observation(p, pb, id, zb, i3), RIGID_STATUS_OK);
    if (k == 0) {
      IS(rigid_problem_optimize(p, NULL, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_OK);
    }
  }
  IS(rigid_problem_optimize(p, NULL, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_OK);
  IS(rigid_problem_pose(p, pb, &x), RIGID_STATUS_OK);
  CHECK(distance(&x, &b) < 1e-8);
  IS(rigid_problem_point(p, 2, l), RIGID_STATUS_OK);
  l[0] += 1;
  IS(rigid_problem_set_point(p, 2, l), RIGID_STATUS_OK);
  IS(rigid_problem_point(p, 2, l + 0), RIGID_STATUS_OK);
  IS(rigid_problem_set_pose(p, pb, &b), RIGID_STATUS_OK);
  IS(rigid_problem_pose(p, pb, &x), RIGID_STATUS_OK);
  CHECK(distance(&x, &b) == 0);
  rigid_problem_free(p);
}

static void files(void) {
  static const char g2o[] =
      "VERTEX_SE3:QUAT 7 0 0 0 0 0 0 1\n"
      "VERTEX_SE3:QUAT 9 1 0 0 0 0 0 1\n"
      "EDGE_SE3:QUAT 7 9 1 0 0 0 0 0 1 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 4 0 0 4 0 4\n"
      "FIX 7\n";
  static const char bad[] = "VERTEX_SE3:QUAT 7 0 0 0 0 0 0 1\n# ok\nEDGE_SE3:QUAT 7 9 1\n";
  rigid_problem *p = NULL, *q = NULL;
  rigid_read_error e;
  char buf[4096], small[8];
  size_t len = 0, len2 = 0, nv, nf;
  uint64_t fid = 0;
  int fixed = 0, kind = -1, f;
  IS(rigid_problem_read(g2o, sizeof g2o - 1, RIGID_FORMAT_G2O, &p, &e), RIGID_STATUS_OK);
  IS(rigid_problem_counts(p, &nv, &nf), RIGID_STATUS_OK);
  CHECK(nv == 2 && nf == 1);
  IS(rigid_problem_variable(p, 1, &kind, &fixed, &fid), RIGID_STATUS_OK);
  CHECK(kind == RIGID_VARIABLE_POSE && fixed == 0 && fid == 9);
  IS(rigid_problem_variable(p, 0, NULL, &fixed, NULL), RIGID_STATUS_OK);
  CHECK(fixed == 1);
  IS(rigid_problem_variable(p, 2, NULL, NULL, NULL), RIGID_STATUS_UNKNOWN_VARIABLE);
  IS(rigid_problem_write(p, RIGID_FORMAT_G2O, NULL, 0, &len), RIGID_STATUS_OK);
  IS(rigid_problem_write(p, RIGID_FORMAT_G2O, small, sizeof small, &len2), RIGID_STATUS_BUFFER_TOO_SMALL);
  CHECK(len2 == 0);
  IS(rigid_problem_write(p, RIGID_FORMAT_G2O, buf, sizeof buf, &len2), RIGID_STATUS_OK);
  CHECK(len == len2 && strlen(buf) == len && strstr(buf, "FIX 7") && strstr(buf, "EDGE_SE3:QUAT 7 9"));
  /* g2o → TORO → problem: the same cost. */
  for (f = RIGID_FORMAT_TORO; f <= RIGID_FORMAT_TORO_ROTATION_FIRST; f++) {
    double c1, c2;
    IS(rigid_problem_write(p, f, buf, sizeof buf, &len), RIGID_STATUS_OK);
    CHECK(strncmp(buf, "VERTEX3 7 ", 10) == 0);
    IS(rigid_problem_read(buf, len, f, &q, &e), RIGID_STATUS_OK);
    IS(rigid_problem_cost(p, NULL, &c1), RIGID_STATUS_OK);
    IS(rigid_problem_cost(q, NULL, &c2), RIGID_STATUS_OK);
    CHECK(c1 == c2);
    rigid_problem_free(q);
    q = NULL;
  }
  /* A prior: written as g2o's EDGE_SE3_PRIOR and read back (the same factors,
   * the same cost, still held without the FIX line); TORO has none: refused. */
  {
    double info[36] = {0}, c1, c2;
    size_t v1, f1, bad_id = 0;
    int k;
    rigid_pose3d z;
    for (k = 0; k < 6; k++) info[7 * k] = 2.0 + k;
    IS(rigid_pose3d_from_xyz_yaw_pitch_roll(0.1, -0.2, 0.3, 0.05, 0.02, -0.01, &z), RIGID_STATUS_OK);
    IS(rigid_problem_set_fixed(p, 0, 0), RIGID_STATUS_OK);
    IS(rigid_problem_add_prior(p, 0, &z, info), RIGID_STATUS_OK);
    IS(rigid_problem_write(p, RIGID_FORMAT_G2O_LOG, buf, sizeof buf, &len), RIGID_STATUS_OK);
    CHECK(strstr(buf, "PARAMS_SE3OFFSET 0 0 0 0 0 0 0 1\n") == buf && strstr(buf, "EDGE_SE3_PRIOR 7 0 "));
    IS(rigid_problem_read(buf, len, RIGID_FORMAT_G2O_LOG, &q, &e), RIGID_STATUS_OK);
    IS(rigid_problem_counts(q, &v1, &f1), RIGID_STATUS_OK);
    CHECK(v1 == 2 && f1 == 2);
    IS(rigid_problem_unconstrained(q, &bad_id), RIGID_STATUS_OK);
    CHECK(bad_id == SIZE_MAX);
    IS(rigid_problem_cost(p, NULL, &c1), RIGID_STATUS_OK);
    IS(rigid_problem_cost(q, NULL, &c2), RIGID_STATUS_OK);
    CHECK(fabs(c1 - c2) <= 1e-12 * (1 + c1));
    rigid_problem_free(q);
    q = NULL;
    len = 77;
    IS(rigid_problem_write(p, RIGID_FORMAT_TORO, buf, sizeof buf, &len), RIGID_STATUS_INVALID_ARGUMENT);
    CHECK(len == 77);
  }
  rigid_problem_free(p);
  p = NULL;
  memset(&e, 0, sizeof e);
  IS(rigid_problem_read(bad, sizeof bad - 1, RIGID_FORMAT_G2O, &p, &e), RIGID_STATUS_PARSE_ERROR);
  CHECK(p == NULL && e.line == 3 && strstr(e.message, "fields"));
  IS(rigid_problem_read("\nEDGE3 0 0 0 0 0 0 0 0 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1", 64, RIGID_FORMAT_TORO, &p,
                        &e),
     RIGID_STATUS_PARSE_ERROR);
  CHECK(p == NULL && e.line == 2 && strstr(e.message, "itself"));
  IS(rigid_problem_read("\xff\n", 2, RIGID_FORMAT_G2O, &p, NULL), RIGID_STATUS_PARSE_ERROR);
  /* The line of the first byte that is not UTF-8, NULs before it or not. */
  IS(rigid_problem_read("# a\0b\n# c\n# \xff\n", 15, RIGID_FORMAT_G2O, &p, &e), RIGID_STATUS_PARSE_ERROR);
  CHECK(p == NULL && e.line == 3 && strstr(e.message, "UTF-8"));
  /* The information convention of g2o files: on the log, the rotation block
   * as written; g2o's own, a quarter of it. */
  {
    double c_log, c_g2o, huge[36];
    rigid_pose3d x = pose(0.1, 0, 0, 0.2, 0, 0);
    IS(rigid_problem_read(g2o, sizeof g2o - 1, RIGID_FORMAT_G2O_LOG, &p, &e), RIGID_STATUS_OK);
    IS(rigid_problem_read(g2o, sizeof g2o - 1, RIGID_FORMAT_G2O, &q, &e), RIGID_STATUS_OK);
    IS(rigid_problem_set_pose(p, 1, &x), RIGID_STATUS_OK);
    IS(rigid_problem_set_pose(q, 1, &x), RIGID_STATUS_OK);
    IS(rigid_problem_cost(p, NULL, &c_log), RIGID_STATUS_OK);
    IS(rigid_problem_cost(q, NULL, &c_g2o), RIGID_STATUS_OK);
    /* Translation error 0.9 (weight 1), rotation 0.2 (weight 4 or 1). */
    CHECK(fabs(c_log - 0.5 * (0.81 * 1.0 + 0.04 * 4)) < 1e-2 && fabs(c_g2o - 0.5 * (0.81 + 0.04)) < 1e-2);
    CHECK(c_log > c_g2o);
    IS(rigid_problem_write(p, RIGID_FORMAT_G2O_LOG, buf, sizeof buf, &len), RIGID_STATUS_OK);
    CHECK(strstr(buf, " 4 0 0 4 0 4\n") != NULL);
    rigid_problem_free(q);
    q = NULL;
    /* A rotation entry above DBL_MAX/4 is written on the log, and is beyond
     * the double range in g2o's convention: NOT_REPRESENTABLE, also for the
     * size query. */
    memset(huge, 0, sizeof huge);
    for (f = 0; f < 6; f++) huge[7 * f] = 1;
    huge[21] = 0.5 * DBL_MAX;
    IS(rigid_problem_add_between(p, 0, 1, &x, huge), RIGID_STATUS_OK);
    IS(rigid_problem_write(p, RIGID_FORMAT_G2O_LOG, NULL, 0, &len), RIGID_STATUS_OK);
    len2 = 7;
    IS(rigid_problem_write(p, RIGID_FORMAT_G2O, NULL, 0, &len2), RIGID_STATUS_NOT_REPRESENTABLE);
    IS(rigid_problem_write(p, RIGID_FORMAT_G2O, buf, sizeof buf, &len2), RIGID_STATUS_NOT_REPRESENTABLE);
    CHECK(len2 == 7);
    rigid_problem_free(p);
    p = NULL;
  }
  IS(rigid_problem_read(g2o, sizeof g2o - 1, 9, &p, &e), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_read(NULL, 0, RIGID_FORMAT_G2O, &p, &e), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_read(g2o, 0, RIGID_FORMAT_G2O, NULL, &e), RIGID_STATUS_NULL_ARGUMENT);
  CHECK(p == NULL);
  /* An empty text is an empty problem. */
  IS(rigid_problem_read(g2o, 0, RIGID_FORMAT_G2O, &p, &e), RIGID_STATUS_OK);
  IS(rigid_problem_counts(p, &nv, NULL), RIGID_STATUS_OK);
  CHECK(nv == 0);
  rigid_problem_free(p);
}

/* The open engine's exports: vector variables and their prior, a point on
 * a plane, a kernel per factor, the marginals of many variables from one
 * factorization, and where the gauge is free. */
static void open_engine(void) {
  size_t edges, v = 99, q = 99, bad = 0, ids[3];
  rigid_problem *p = ring(&edges);
  double x3[3] = {1, 2, 3}, got[6], info3[9] = {4, 0, 0, 0, 4, 0, 0, 0, 4}, one = 1e8, n_up[3] = {0, 0, 1};
  double cov1[36], cov2[36 + 9 + 36];
  rigid_solver_summary s;
  snapshot a;
  int k, kind = -1;
  IS(rigid_problem_unconstrained(p, &bad), RIGID_STATUS_OK);
  CHECK(bad == SIZE_MAX);
  /* A vector of 3 and its prior: the solve moves it onto the prior. */
  IS(rigid_problem_add_vector(p, x3, 3, 0, &v), RIGID_STATUS_OK);
  IS(rigid_problem_variable(p, v, &kind, NULL, NULL), RIGID_STATUS_OK);
  CHECK(kind == RIGID_VARIABLE_VECTOR);
  IS(rigid_problem_unconstrained(p, &bad), RIGID_STATUS_OK);
  CHECK(bad == v);
  IS(rigid_problem_optimize(p, NULL, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_UNCONSTRAINED);
  {
    double z[3] = {-1, 0.5, 7};
    IS(rigid_problem_add_vector_prior(p, v, z, 3, info3), RIGID_STATUS_OK);
    IS(rigid_problem_optimize(p, NULL, &s, NULL, 0, NULL, NULL), RIGID_STATUS_OK);
    IS(rigid_problem_vector(p, v, got, 3), RIGID_STATUS_OK);
    CHECK(fabs(got[0] + 1) < 1e-12 && fabs(got[1] - 0.5) < 1e-12 && fabs(got[2] - 7) < 1e-12);
  }
  /* A point held on the plane z = 2 of pose 0's frame, and seen from pose 1. */
  IS(rigid_problem_add_point(p, x3, 0, &q), RIGID_STATUS_OK);
  IS(rigid_problem_add_point_on_plane(p, 0, q, n_up, 2.0, &one), RIGID_STATUS_OK);
  IS(rigid_problem_add_point_observation(p, 1, q, x3, info3), RIGID_STATUS_OK);
  IS(rigid_problem_optimize(p, NULL, &s, NULL, 0, NULL, NULL), RIGID_STATUS_OK);
  CHECK(s.stop == RIGID_STOP_COST || s.stop == RIGID_STOP_GRADIENT || s.stop == RIGID_STOP_STEP);
  {
    rigid_pose3d x0;
    rigid_point3d pt, l;
    IS(rigid_problem_point(p, q, got), RIGID_STATUS_OK);
    IS(rigid_problem_pose(p, 0, &x0), RIGID_STATUS_OK);
    pt.x = got[0], pt.y = got[1], pt.z = got[2];
    IS(rigid_pose3d_inverse_compose_point(&x0, &pt, &l, NULL, NULL, NULL), RIGID_STATUS_OK);
    CHECK(fabs(l.z - 2.0) < 1e-3);
  }
  /* The marginals of a pose, the point and the vector from one call equal
   * the single calls. */
  ids[0] = 3, ids[1] = q, ids[2] = v;
  IS(rigid_problem_marginals(p, NULL, ids, 3, cov2, 36 + 9 + 9), RIGID_STATUS_OK);
  IS(rigid_problem_marginal(p, NULL, 3, cov1), RIGID_STATUS_OK);
  for (k = 0; k < 36; k++) CHECK(fabs(cov1[k] - cov2[k]) <= 1e-12 * fabs(cov1[k]) + 1e-300);
  IS(rigid_problem_marginal(p, NULL, v, cov1), RIGID_STATUS_OK);
  for (k = 0; k < 9; k++) CHECK(fabs(cov1[k] - cov2[45 + k]) <= 1e-12 * fabs(cov1[k]) + 1e-300);
  CHECK(fabs(cov1[0] - 0.25) < 1e-9); /* the prior's information 4 alone */
  /* Bad inputs leave the problem as it was. */
  snap(p, &a);
  cov2[0] = 42;
  IS(rigid_problem_marginals(p, NULL, ids, 3, cov2, 36 + 9 + 8), RIGID_STATUS_BUFFER_TOO_SMALL);
  CHECK(cov2[0] == 42);
  ids[1] = 0; /* fixed */
  IS(rigid_problem_marginals(p, NULL, ids, 3, cov2, 100), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_marginals(p, NULL, NULL, 3, cov2, 100), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_marginals(p, NULL, ids, (size_t)-1, cov2, 100), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_add_vector(p, x3, 0, 0, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_add_vector(p, x3, 7, 0, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_add_vector(p, NULL, 3, 0, NULL), RIGID_STATUS_NULL_ARGUMENT);
  x3[1] = NAN;
  IS(rigid_problem_add_vector(p, x3, 3, 0, NULL), RIGID_STATUS_NON_FINITE);
  IS(rigid_problem_set_vector(p, v, x3, 3), RIGID_STATUS_NON_FINITE);
  x3[1] = 0;
  IS(rigid_problem_set_vector(p, v, x3, 2), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_set_vector(p, 0, x3, 3), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_vector(p, v, got, 4), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_vector(p, q, got, 3), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_vector(p, 9999, got, 3), RIGID_STATUS_UNKNOWN_VARIABLE);
  IS(rigid_problem_add_vector_prior(p, v, x3, 2, info3), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_add_vector_prior(p, q, x3, 3, info3), RIGID_STATUS_INVALID_ARGUMENT);
  info3[1] = 1;
  IS(rigid_problem_add_vector_prior(p, v, x3, 3, info3), RIGID_STATUS_NOT_SYMMETRIC_PSD);
  info3[1] = 0;
  n_up[2] = 2;
  IS(rigid_problem_add_point_on_plane(p, 0, q, n_up, 2.0, &one), RIGID_STATUS_INVALID_ARGUMENT);
  n_up[2] = 1;
  IS(rigid_problem_add_point_on_plane(p, q, 0, n_up, 2.0, &one), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_add_point_on_plane(p, 0, q, n_up, NAN, &one), RIGID_STATUS_NON_FINITE);
  one = -1;
  IS(rigid_problem_add_point_on_plane(p, 0, q, n_up, 2.0, &one), RIGID_STATUS_NOT_SYMMETRIC_PSD);
  IS(rigid_problem_set_robust(p, 99999, RIGID_ROBUST_CAUCHY, 0), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_set_robust(p, 0, 7, 0), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_set_robust(p, 0, RIGID_ROBUST_HUBER, -1), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_set_robust(p, 0, RIGID_ROBUST_HUBER, NAN), RIGID_STATUS_NON_FINITE);
  IS(rigid_problem_unconstrained(p, NULL), RIGID_STATUS_NULL_ARGUMENT);
  unchanged(p, &a, __LINE__);
  /* A kernel on the loop closures (the factors after the N - 1 odometry
   * edges) changes the cost they add, not the odometry's. */
  {
    double before, after;
    size_t f;
    IS(rigid_problem_cost(p, NULL, &before), RIGID_STATUS_OK);
    for (f = N - 1; f < edges; f++) IS(rigid_problem_set_robust(p, f, RIGID_ROBUST_CAUCHY, 0.1), RIGID_STATUS_OK);
    IS(rigid_problem_cost(p, NULL, &after), RIGID_STATUS_OK);
    CHECK(after < before);
    for (f = N - 1; f < edges; f++) IS(rigid_problem_set_robust(p, f, -1, 0), RIGID_STATUS_OK);
    IS(rigid_problem_cost(p, NULL, &after), RIGID_STATUS_OK);
    CHECK(after == before);
  }
  rigid_problem_free(p);
}

/* A small problem: poses 0 (fixed), 1 and 2 joined in a chain, point 3
 * seen from pose 1 (z = 4 in front of it, in its camera too), vector 4 (3
 * entries) with its prior. */
static rigid_problem *small(void);

/* ½Σ‖u − z‖² of a BAL text by the format's definition, written here
 * independently of the library: P = R(ω)X + t (Rodrigues), p = −P/P_z,
 * u = f(1 + k1|p|² + k2|p|⁴)p. */
static double bal_cost(const char *text) {
  int nc, np, no, k, i;
  int cam[16], pt[16];
  double obs[16][2], c[4][9], x[8][3], sum = 0;
  const char *s = text;
  int used;
  sscanf(s, "%d %d %d%n", &nc, &np, &no, &used), s += used;
  for (k = 0; k < no; k++) sscanf(s, "%d %d %lf %lf%n", &cam[k], &pt[k], &obs[k][0], &obs[k][1], &used), s += used;
  for (k = 0; k < nc; k++)
    for (i = 0; i < 9; i++) sscanf(s, "%lf%n", &c[k][i], &used), s += used;
  for (k = 0; k < np; k++)
    for (i = 0; i < 3; i++) sscanf(s, "%lf%n", &x[k][i], &used), s += used;
  for (k = 0; k < no; k++) {
    const double *w = c[cam[k]], *X = x[pt[k]];
    double th = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]), a[3], P[3], d, q0, q1, r2, g;
    for (i = 0; i < 3; i++) a[i] = w[i] / th;
    d = a[0] * X[0] + a[1] * X[1] + a[2] * X[2];
    /* X cosθ + (a × X) sinθ + a (a·X)(1 − cosθ) + t */
    P[0] = X[0] * cos(th) + (a[1] * X[2] - a[2] * X[1]) * sin(th) + a[0] * d * (1 - cos(th)) + w[3];
    P[1] = X[1] * cos(th) + (a[2] * X[0] - a[0] * X[2]) * sin(th) + a[1] * d * (1 - cos(th)) + w[4];
    P[2] = X[2] * cos(th) + (a[0] * X[1] - a[1] * X[0]) * sin(th) + a[2] * d * (1 - cos(th)) + w[5];
    q0 = -P[0] / P[2], q1 = -P[1] / P[2], r2 = q0 * q0 + q1 * q1;
    g = w[6] * (1 + w[7] * r2 + w[8] * r2 * r2);
    sum += 0.5 * ((g * q0 - obs[k][0]) * (g * q0 - obs[k][0]) + (g * q1 - obs[k][1]) * (g * q1 - obs[k][1]));
  }
  return sum;
}

/* A BAL file: read (cameras' poses and intrinsics, points, one factor per
 * observation, camera 0 fixed), its cost the format's, written back and
 * read again with the same cost, solved; malformed files refused at their
 * line; the factor's own statuses. */
static void bundle(void) {
  static const char bal[] =
      "2 3 6\n"
      "0 0 -10.5 3.25\n0 1 20 -4.5\n0 2 3 30\n1 0 -30 5\n1 1 4 -6\n1 2 -12 25\n"
      "0.01\n0.02\n0.03\n0.1\n-0.2\n-10\n500\n0.05\n-0.01\n"
      "0.2\n-0.3\n0.05\n1.5\n0.1\n-9\n480\n-0.02\n0.001\n"
      "-0.1\n0.05\n0.2\n0.2\n-0.1\n-0.3\n0.05\n0.3\n0.1\n";
  rigid_problem *p = NULL, *q = NULL;
  rigid_read_error e;
  rigid_solver_options o;
  rigid_solver_summary s;
  char buf[8192];
  size_t len = 0, nv = 0, nf = 0;
  int kind = -1, fixed = -1;
  double c1 = 0, c2 = 0, uv[2] = {1, 2}, nan_uv[2] = {NAN, 0}, i2[4] = {1, 0, 0, 1}, neg_i2[4] = {-1, 0, 0, 1};
  double k3[3] = {500, 0, 0}, xyz[3] = {0, 0, -5};
  rigid_pose3d x = pose(0, 0, 0, 0, 0, 0);
  IS(rigid_problem_read(bal, sizeof bal - 1, RIGID_FORMAT_BAL, &p, &e), RIGID_STATUS_OK);
  IS(rigid_problem_counts(p, &nv, &nf), RIGID_STATUS_OK);
  CHECK(nv == 2 * 2 + 3 && nf == 6);
  /* The points first, then camera 0's pose (fixed) and intrinsics. */
  IS(rigid_problem_variable(p, 0, &kind, &fixed, NULL), RIGID_STATUS_OK);
  CHECK(kind == RIGID_VARIABLE_POINT && fixed == 0);
  IS(rigid_problem_variable(p, 3, &kind, &fixed, NULL), RIGID_STATUS_OK);
  CHECK(kind == RIGID_VARIABLE_POSE && fixed == 1);
  IS(rigid_problem_variable(p, 4, &kind, &fixed, NULL), RIGID_STATUS_OK);
  CHECK(kind == RIGID_VARIABLE_VECTOR && fixed == 0);
  IS(rigid_problem_cost(p, NULL, &c1), RIGID_STATUS_OK);
  CHECK(fabs(c1 - bal_cost(bal)) <= 1e-12 * c1);
  IS(rigid_problem_write(p, RIGID_FORMAT_BAL, buf, sizeof buf, &len), RIGID_STATUS_OK);
  CHECK(strncmp(buf, "2 3 6\n0 0 ", 10) == 0 && fabs(bal_cost(buf) - c1) <= 1e-12 * c1);
  IS(rigid_problem_read(buf, len, RIGID_FORMAT_BAL, &q, &e), RIGID_STATUS_OK);
  IS(rigid_problem_cost(q, NULL, &c2), RIGID_STATUS_OK);
  CHECK(fabs(c1 - c2) <= 1e-12 * c1);
  IS(rigid_solver_options_default(&o), RIGID_STATUS_OK);
  o.method = RIGID_SOLVER_LM;
  o.elimination = RIGID_ELIMINATE_POINTS;
  IS(rigid_problem_optimize(q, &o, &s, NULL, 0, NULL, NULL), RIGID_STATUS_OK);
  IS(rigid_problem_cost(q, NULL, &c2), RIGID_STATUS_OK);
  CHECK(c2 < 1e-3 * c1 && s.final_cost == c2);
  IS(rigid_problem_write(q, RIGID_FORMAT_BAL, buf, sizeof buf, &len), RIGID_STATUS_OK);
  CHECK(fabs(bal_cost(buf) - c2) <= 1e-9 * c1);
  o.elimination = 7;
  IS(rigid_problem_optimize(q, &o, &s, NULL, 0, NULL, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  /* Threads: 1 to 64; the version before them (its size ends at
   * `elimination`, padded) takes the default, 1. */
  o.elimination = RIGID_ELIMINATE_POINTS;
  o.threads = 0;
  IS(rigid_problem_optimize(q, &o, &s, NULL, 0, NULL, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  o.threads = 65;
  IS(rigid_problem_optimize(q, &o, &s, NULL, 0, NULL, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  o.size = offsetof(rigid_solver_options, threads);
  IS(rigid_problem_optimize(q, &o, &s, NULL, 0, NULL, NULL), RIGID_STATUS_OK);
  o.size = sizeof o;
  o.threads = 2;
  IS(rigid_problem_optimize(q, &o, &s, NULL, 0, NULL, NULL), RIGID_STATUS_OK);
  IS(rigid_problem_cost(q, NULL, &c1), RIGID_STATUS_OK);
  CHECK(fabs(c1 - c2) <= 1e-9 * c2);
  /* The reduced system by conjugate gradients; a code of no solver. */
  o.threads = 1;
  o.reduced_solver = RIGID_REDUCED_CG;
  IS(rigid_problem_optimize(q, &o, &s, NULL, 0, NULL, NULL), RIGID_STATUS_OK);
  IS(rigid_problem_cost(q, NULL, &c1), RIGID_STATUS_OK);
  CHECK(c1 <= c2 * (1 + 1e-9));
  o.reduced_solver = 7;
  IS(rigid_problem_optimize(q, &o, &s, NULL, 0, NULL, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  rigid_problem_free(q);
  q = NULL;
  /* Malformed: the line of the fault. */
  IS(rigid_problem_read("2 3 1\n0 5 1 1\n", 14, RIGID_FORMAT_BAL, &q, &e), RIGID_STATUS_PARSE_ERROR);
  CHECK(q == NULL && e.line == 2 && strstr(e.message, "point 5"));
  IS(rigid_problem_read("1 1 1\n0 0 1 1\n1\n", 16, RIGID_FORMAT_BAL, &q, &e), RIGID_STATUS_PARSE_ERROR);
  CHECK(q == NULL && e.line == 3 && strstr(e.message, "ends after 1 of the 12"));
  /* The factor on its own: every status it lists. */
  {
    size_t pose_id = 0, point_id = 0, k_id = 0;
    IS(rigid_problem_new(&q), RIGID_STATUS_OK);
    IS(rigid_problem_add_pose(q, &x, 1, &pose_id), RIGID_STATUS_OK);
    IS(rigid_problem_add_point(q, xyz, 0, &point_id), RIGID_STATUS_OK);
    IS(rigid_problem_add_vector(q, k3, 3, 1, &k_id), RIGID_STATUS_OK);
    IS(rigid_problem_add_bundler_projection(q, pose_id, point_id, k_id, uv, i2), RIGID_STATUS_OK);
    IS(rigid_problem_add_bundler_projection(NULL, pose_id, point_id, k_id, uv, i2), RIGID_STATUS_NULL_ARGUMENT);
    IS(rigid_problem_add_bundler_projection(q, pose_id, point_id, k_id, NULL, i2), RIGID_STATUS_NULL_ARGUMENT);
    IS(rigid_problem_add_bundler_projection(q, pose_id, point_id, k_id, nan_uv, i2), RIGID_STATUS_NON_FINITE);
    IS(rigid_problem_add_bundler_projection(q, pose_id, point_id, k_id, uv, neg_i2), RIGID_STATUS_NOT_SYMMETRIC_PSD);
    IS(rigid_problem_add_bundler_projection(q, pose_id, point_id, pose_id, uv, i2), RIGID_STATUS_INVALID_ARGUMENT);
    IS(rigid_problem_add_bundler_projection(q, pose_id, point_id, 99, uv, i2), RIGID_STATUS_UNKNOWN_VARIABLE);
    IS(rigid_problem_counts(q, &nv, &nf), RIGID_STATUS_OK);
    CHECK(nf == 1);
    /* A problem of other factors is not a BAL file. */
    rigid_problem_free(q);
    q = small();
    IS(rigid_problem_write(q, RIGID_FORMAT_BAL, buf, sizeof buf, &len), RIGID_STATUS_INVALID_ARGUMENT);
    rigid_problem_free(q);
  }
  rigid_problem_free(p);
}

static rigid_problem *small(void) {
  rigid_problem *p = NULL;
  rigid_pose3d a = pose(0, 0, 0, 0, 0, 0), b = pose(1, 0, 0, 0.1, 0, 0), c = pose(2, 0.2, 0, 0.2, 0, 0);
  rigid_pose3d z = between(&a, &b);
  double xyz[3] = {1, 0, 4}, z3[3] = {0, 0, 4}, v[3] = {1, 2, 3}, i3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  IS(rigid_problem_new(&p), RIGID_STATUS_OK);
  IS(rigid_problem_add_pose(p, &a, 1, NULL), RIGID_STATUS_OK);
  IS(rigid_problem_add_pose(p, &b, 0, NULL), RIGID_STATUS_OK);
  IS(rigid_problem_add_pose(p, &c, 0, NULL), RIGID_STATUS_OK);
  IS(rigid_problem_add_point(p, xyz, 0, NULL), RIGID_STATUS_OK);
  IS(rigid_problem_add_vector(p, v, 3, 0, NULL), RIGID_STATUS_OK);
  IS(rigid_problem_add_between(p, 0, 1, &z, info6), RIGID_STATUS_OK);
  z = between(&b, &c);
  IS(rigid_problem_add_between(p, 1, 2, &z, info6), RIGID_STATUS_OK);
  IS(rigid_problem_add_point_observation(p, 1, 3, z3, i3), RIGID_STATUS_OK);
  IS(rigid_problem_add_vector_prior(p, 4, v, 3, i3), RIGID_STATUS_OK);
  return p;
}

/* Every status each handle export lists, brought about once: NULL for each
 * pointer, unknown ids, wrong kinds, NaN, non-rotations, bad information,
 * and the problem states (a free gauge, a point behind its camera, a
 * singular system) the solving calls report. */
static void every_listed_status(void) {
  rigid_problem *p = small(), *q = NULL;
  rigid_pose3d x = pose(0.5, 0, 0, 0, 0, 0), bad = x, nan_pose = x;
  rigid_pinhole cam = {500, 500, 320, 240};
  rigid_solver_options o;
  double v3[3] = {1, 2, 3}, nan3[3] = {1, NAN, 3}, i3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, nan_i3[9], neg_i3[9];
  double i2[4] = {1, 0, 0, 1}, neg_i2[4] = {-1, 0, 0, 1}, uv[2] = {320, 240}, nan_uv[2] = {NAN, 0}, nan_info6[36];
  double i1 = 1, out[81], cov[36], n_up[3] = {0, 0, 1};
  size_t n = 0, ids[2] = {1, 9};
  uint64_t fid;
  int32_t kind;
  memcpy(nan_i3, i3, sizeof i3);
  memcpy(neg_i3, i3, sizeof i3);
  memcpy(nan_info6, info6, sizeof info6);
  nan_i3[4] = NAN, neg_i3[4] = -1, nan_info6[0] = NAN;
  memset(&bad, 0, sizeof bad); /* a zeroed record: not a rotation */
  nan_pose.x = NAN;
  IS(rigid_solver_options_default(&o), RIGID_STATUS_OK);
  /* Variables. */
  IS(rigid_problem_add_pose(NULL, &x, 0, NULL), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_add_point(NULL, v3, 0, NULL), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_add_point(p, NULL, 0, NULL), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_add_point(p, v3, 5, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_set_fixed(NULL, 1, 1), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_vector(NULL, 4, out, 3), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_vector(p, 4, NULL, 3), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_set_vector(p, 4, v3, 3), RIGID_STATUS_OK);
  IS(rigid_problem_set_vector(NULL, 4, v3, 3), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_set_vector(p, 4, NULL, 3), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_set_vector(p, 99, v3, 3), RIGID_STATUS_UNKNOWN_VARIABLE);
  IS(rigid_problem_counts(NULL, &n, NULL), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_variable(NULL, 0, &kind, NULL, &fid), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_pose(NULL, 1, &x), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_pose(p, 1, NULL), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_pose(p, 3, &x), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_set_pose(NULL, 1, &x), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_set_pose(p, 1, &nan_pose), RIGID_STATUS_NON_FINITE);
  IS(rigid_problem_set_pose(p, 3, &x), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_set_point(NULL, 3, v3), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_set_point(p, 99, v3), RIGID_STATUS_UNKNOWN_VARIABLE);
  IS(rigid_problem_point(NULL, 3, out), RIGID_STATUS_NULL_ARGUMENT);
  /* Factors. */
  IS(rigid_problem_add_between(p, 1, 2, &bad, info6), RIGID_STATUS_NOT_A_ROTATION);
  IS(rigid_problem_add_prior(NULL, 1, &x, info6), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_add_prior(p, 1, &nan_pose, info6), RIGID_STATUS_NON_FINITE);
  IS(rigid_problem_add_prior(p, 1, &bad, info6), RIGID_STATUS_NOT_A_ROTATION);
  IS(rigid_problem_add_prior(p, 1, &x, nan_info6), RIGID_STATUS_NON_FINITE);
  {
    double neg6[36];
    memcpy(neg6, info6, sizeof neg6);
    neg6[7] = -1;
    IS(rigid_problem_add_prior(p, 1, &x, neg6), RIGID_STATUS_NOT_SYMMETRIC_PSD);
  }
  IS(rigid_problem_add_prior(p, 3, &x, info6), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_add_point_observation(NULL, 1, 3, v3, i3), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_add_point_observation(p, 1, 3, nan3, i3), RIGID_STATUS_NON_FINITE);
  IS(rigid_problem_add_point_observation(p, 1, 3, v3, neg_i3), RIGID_STATUS_NOT_SYMMETRIC_PSD);
  IS(rigid_problem_add_point_observation(p, 1, 99, v3, i3), RIGID_STATUS_UNKNOWN_VARIABLE);
  IS(rigid_problem_add_vector_prior(NULL, 4, v3, 3, i3), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_add_vector_prior(p, 4, nan3, 3, i3), RIGID_STATUS_NON_FINITE);
  IS(rigid_problem_add_vector_prior(p, 99, v3, 3, i3), RIGID_STATUS_UNKNOWN_VARIABLE);
  IS(rigid_problem_add_point_on_plane(NULL, 1, 3, n_up, 1, &i1), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_add_point_on_plane(p, 1, 99, n_up, 1, &i1), RIGID_STATUS_UNKNOWN_VARIABLE);
  IS(rigid_problem_set_robust(NULL, 0, RIGID_ROBUST_HUBER, 1), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_add_projection(NULL, 1, 3, &cam, uv, i2), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_add_projection(p, 1, 3, &cam, nan_uv, i2), RIGID_STATUS_NON_FINITE);
  IS(rigid_problem_add_projection(p, 1, 3, &cam, uv, neg_i2), RIGID_STATUS_NOT_SYMMETRIC_PSD);
  IS(rigid_problem_add_projection(p, 3, 1, &cam, uv, i2), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_problem_add_projection(p, 1, 99, &cam, uv, i2), RIGID_STATUS_UNKNOWN_VARIABLE);
  {
    /* The anchored projection: every status, the problem unchanged. */
    size_t before, after;
    IS(rigid_problem_counts(p, NULL, &before), RIGID_STATUS_OK);
    IS(rigid_problem_add_anchored_projection(NULL, 0, 1, 3, &cam, uv, i2), RIGID_STATUS_NULL_ARGUMENT);
    IS(rigid_problem_add_anchored_projection(p, 0, 1, 3, NULL, uv, i2), RIGID_STATUS_NULL_ARGUMENT);
    IS(rigid_problem_add_anchored_projection(p, 0, 1, 3, &cam, nan_uv, i2), RIGID_STATUS_NON_FINITE);
    IS(rigid_problem_add_anchored_projection(p, 0, 1, 3, &cam, uv, neg_i2), RIGID_STATUS_NOT_SYMMETRIC_PSD);
    IS(rigid_problem_add_anchored_projection(p, 3, 1, 3, &cam, uv, i2), RIGID_STATUS_INVALID_ARGUMENT);
    IS(rigid_problem_add_anchored_projection(p, 3, 3, 3, &cam, uv, i2), RIGID_STATUS_INVALID_ARGUMENT);
    IS(rigid_problem_add_anchored_projection(p, 0, 1, 2, &cam, uv, i2), RIGID_STATUS_INVALID_ARGUMENT);
    IS(rigid_problem_add_anchored_projection(p, 99, 1, 3, &cam, uv, i2), RIGID_STATUS_UNKNOWN_VARIABLE);
    IS(rigid_problem_add_anchored_projection(p, 0, 1, 99, &cam, uv, i2), RIGID_STATUS_UNKNOWN_VARIABLE);
    IS(rigid_problem_counts(p, NULL, &after), RIGID_STATUS_OK);
    CHECK(after == before);
  }
  (void)nan_i3;
  /* Costs and solves. */
  IS(rigid_problem_cost(NULL, NULL, out), RIGID_STATUS_NULL_ARGUMENT);
  o.cost_tolerance = NAN;
  IS(rigid_problem_cost(p, &o, out), RIGID_STATUS_NON_FINITE);
  IS(rigid_problem_marginal(p, &o, 1, cov), RIGID_STATUS_NON_FINITE);
  IS(rigid_problem_marginals(p, &o, ids, 1, out, 81), RIGID_STATUS_NON_FINITE);
  IS(rigid_solver_options_default(&o), RIGID_STATUS_OK);
  IS(rigid_problem_optimize(NULL, NULL, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_marginal(NULL, NULL, 1, cov), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_marginals(p, NULL, ids, 2, out, 81), RIGID_STATUS_UNKNOWN_VARIABLE);
  IS(rigid_problem_write(NULL, RIGID_FORMAT_G2O, (char *)out, sizeof out, NULL), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_problem_write(p, 99, (char *)out, sizeof out, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  /* A cost beyond the double range. */
  {
    rigid_pose3d far = pose(1e200, 0, 0, 0, 0, 0);
    IS(rigid_problem_read("", 0, RIGID_FORMAT_G2O_LOG, &q, NULL), RIGID_STATUS_OK);
    IS(rigid_problem_add_pose(q, &x, 1, NULL), RIGID_STATUS_OK);
    IS(rigid_problem_add_pose(q, &far, 0, NULL), RIGID_STATUS_OK);
    IS(rigid_problem_add_between(q, 0, 1, &x, info6), RIGID_STATUS_OK);
    IS(rigid_problem_cost(q, NULL, out), RIGID_STATUS_NOT_REPRESENTABLE);
    rigid_problem_free(q);
    q = NULL;
  }
  /* A point behind its camera. */
  {
    double behind[3] = {0, 0, -5};
    size_t b;
    IS(rigid_problem_add_point(p, behind, 1, &b), RIGID_STATUS_OK);
    IS(rigid_problem_add_projection(p, 1, b, &cam, uv, i2), RIGID_STATUS_OK);
    IS(rigid_problem_cost(p, NULL, out), RIGID_STATUS_BEHIND_CAMERA);
    IS(rigid_problem_marginal(p, NULL, 1, cov), RIGID_STATUS_BEHIND_CAMERA);
    IS(rigid_problem_marginals(p, NULL, ids, 1, out, 81), RIGID_STATUS_BEHIND_CAMERA);
  }
  rigid_problem_free(p);
  /* A free gauge, and a singular system. */
  p = small();
  IS(rigid_problem_set_fixed(p, 0, 0), RIGID_STATUS_OK);
  IS(rigid_problem_marginals(p, NULL, ids, 1, out, 81), RIGID_STATUS_UNCONSTRAINED);
  rigid_problem_free(p);
  {
    double zero6[36] = {0};
    IS(rigid_problem_new(&p), RIGID_STATUS_OK);
    IS(rigid_problem_add_pose(p, &x, 1, NULL), RIGID_STATUS_OK);
    IS(rigid_problem_add_pose(p, &x, 0, NULL), RIGID_STATUS_OK);
    IS(rigid_problem_add_between(p, 0, 1, &x, zero6), RIGID_STATUS_OK);
    IS(rigid_problem_marginal(p, NULL, 1, cov), RIGID_STATUS_SINGULAR);
    IS(rigid_problem_marginals(p, NULL, ids, 1, out, 81), RIGID_STATUS_SINGULAR);
    rigid_problem_free(p);
  }
  /* The single-pose calls. */
  {
    double pix[20], world[30], loc[30], huge_uv[20];
    rigid_pose3d cam_pose = pose(0, 0, -6, 0, 0, 0), est;
    int k;
    for (k = 0; k < 10; k++) {
      rigid_point3d w = {uniform() * 2 - 1, uniform() * 2 - 1, 0.5 * uniform()}, l;
      IS(rigid_pose3d_inverse_compose_point(&cam_pose, &w, &l, NULL, NULL, NULL), RIGID_STATUS_OK);
      world[3 * k] = w.x, world[3 * k + 1] = w.y, world[3 * k + 2] = w.z;
      loc[3 * k] = l.x, loc[3 * k + 1] = l.y, loc[3 * k + 2] = l.z;
      pix[2 * k] = cam.fx * l.x / l.z + cam.cx, pix[2 * k + 1] = cam.fy * l.y / l.z + cam.cy;
      huge_uv[2 * k] = 1e300, huge_uv[2 * k + 1] = -1e300;
    }
    IS(rigid_solver_pnp(pix, world, 10, &cam, 0.5, &bad, &est, NULL, NULL), RIGID_STATUS_NOT_A_ROTATION);
    {
      rigid_pose3d flipped = pose(0, 0, 6, 0, 0, 0); /* every point behind it */
      IS(rigid_solver_pnp(pix, world, 10, &cam, 0.5, &flipped, &est, NULL, NULL), RIGID_STATUS_BEHIND_CAMERA);
    }
    {
      double flat[30];
      memcpy(flat, world, sizeof flat);
      for (k = 0; k < 10; k++) flat[3 * k + 2] = 0; /* coplanar: a degenerate DLT */
      IS(rigid_solver_pnp(pix, flat, 10, &cam, 0.5, NULL, &est, NULL, NULL), RIGID_STATUS_SINGULAR);
    }
    /* A covariance beyond the double range: σ = 1e152 px for points 1e6 m
     * away (the translation's variance is σ²·z²/(n·f²)), and σ = 1e152 m for
     * points 1 mm across (the rotation's is σ²/(n·|l|²)). */
    {
      double far[30], tiny[30];
      rigid_pose3d origin = pose(0, 0, 0, 0, 0, 0);
      for (k = 0; k < 10; k++) {
        far[3 * k] = 1e6 * (pix[2 * k] - cam.cx) / cam.fx, far[3 * k + 1] = 1e6 * (pix[2 * k + 1] - cam.cy) / cam.fy;
        far[3 * k + 2] = 1e6;
        tiny[3 * k] = 1e-3 * loc[3 * k], tiny[3 * k + 1] = 1e-3 * loc[3 * k + 1], tiny[3 * k + 2] = 1e-3 * (loc[3 * k + 2] - 6);
      }
      IS(rigid_solver_pnp(pix, far, 10, &cam, 1e152, &origin, &est, cov, NULL), RIGID_STATUS_NOT_REPRESENTABLE);
      IS(rigid_solver_register(tiny, tiny, 10, 1e152, &est, cov, NULL), RIGID_STATUS_NOT_REPRESENTABLE);
    }
    IS(rigid_solver_register(NULL, world, 10, 0.01, &est, NULL, NULL), RIGID_STATUS_NULL_ARGUMENT);
    (void)huge_uv;
  }
}

/* The marginal of a pose against the spread of its estimate over 200
 * noise draws of the same ring (within 25 % on each variance). */
#ifndef DRAWS
#define DRAWS 400
#endif
/* The information helpers: diag(1/σ²) and C⁻¹, their statuses, outputs untouched on error. */
static void information_helpers(void) {
  const double sig[6] = {0.5, 0.5, 0.5, 2.0, 2.0, 2.0}, cov[4] = {4, 1, 1, 1};
  double out[36], inv[4], keep = -7;
  int r, c;
  IS(rigid_information_from_sigmas(sig, 6, out), RIGID_STATUS_OK);
  for (r = 0; r < 6; r++)
    for (c = 0; c < 6; c++) CHECK(out[6 * r + c] == (r != c ? 0.0 : r < 3 ? 4.0 : 0.25));
  IS(rigid_information_from_covariance(cov, 2, inv), RIGID_STATUS_OK);
  CHECK(fabs(inv[0] * 4 + inv[1] * 1 - 1) < 1e-15 && fabs(inv[0] * 1 + inv[1] * 1) < 1e-15);
  CHECK(inv[1] == inv[2]);
  out[0] = keep;
  IS(rigid_information_from_sigmas(sig, 0, out), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_information_from_sigmas(sig, 7, out), RIGID_STATUS_INVALID_ARGUMENT);
  {
    const double bad[2] = {1.0, -1.0}, tiny[1] = {1e-200}, nan_[1] = {NAN};
    IS(rigid_information_from_sigmas(bad, 2, out), RIGID_STATUS_INVALID_ARGUMENT);
    IS(rigid_information_from_sigmas(tiny, 1, out), RIGID_STATUS_NOT_REPRESENTABLE);
    IS(rigid_information_from_sigmas(nan_, 1, out), RIGID_STATUS_NON_FINITE);
  }
  {
    const double neg[4] = {-1, 0, 0, 1}, zero[4] = {0, 0, 0, 0};
    IS(rigid_information_from_covariance(neg, 2, out), RIGID_STATUS_NOT_SYMMETRIC_PSD);
    IS(rigid_information_from_covariance(zero, 2, out), RIGID_STATUS_SINGULAR);
  }
  CHECK(out[0] == keep);
  IS(rigid_information_from_sigmas(NULL, 6, out), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_information_from_covariance(cov, 2, NULL), RIGID_STATUS_NULL_ARGUMENT);
}

static void marginal(void) {
  double cov[36], sum[6] = {0}, c;
  int draw, k;
  size_t edges;
  for (draw = 0; draw <= DRAWS; draw++) {
    rigid_problem *p = ring(&edges);
    rigid_pose3d x;
    double xi[6];
    IS(rigid_problem_optimize(p, NULL, NULL, NULL, 0, NULL, NULL), RIGID_STATUS_OK);
    if (draw == 0) IS(rigid_problem_marginal(p, NULL, N / 2, cov), RIGID_STATUS_OK);
    IS(rigid_problem_pose(p, N / 2, &x), RIGID_STATUS_OK);
    /* The default right increment: x = truth·e^ε. */
    {
      rigid_pose3d inv, e;
      IS(rigid_pose3d_inverse(&truth[N / 2], &inv), RIGID_STATUS_OK);
      e = compose(&inv, &x);
      IS(rigid_se3_log(&e, xi), RIGID_STATUS_OK);
    }
    if (draw > 0)
      for (k = 0; k < 6; k++) sum[k] += xi[k] * xi[k];
    rigid_problem_free(p);
  }
  for (k = 0; k < 6; k++) {
    c = sum[k] / DRAWS / cov[k * 7];
    if (!(c > 0.75 && c < 1.33)) {
      failures++;
      fprintf(stderr, "marginal %d: Monte Carlo / marginal = %g\n", k, c);
    }
  }
}

/* rigid_solver_pnp (DLT start and a given start) and
 * rigid_solver_register (Horn start) on 100 noisy matches, and their bad
 * inputs. */
static void single_pose(void) {
  rigid_pinhole cam = {520, 510, 320, 240};
  rigid_pose3d x = pose(1, -2, 0.5, 0.4, -0.3, 0.2), est, start, untouched;
  double uv[200], world[300], local[300], cov[36];
  rigid_solver_summary s;
  int k;
  for (k = 0; k < 100; k++) {
    rigid_point3d l = {uniform() * 4 - 2, uniform() * 3 - 1.5, 2 + uniform() * 8}, w;
    IS(rigid_pose3d_compose_point(&x, &l, &w, NULL, NULL, NULL, 0), RIGID_STATUS_OK);
    world[3 * k] = w.x, world[3 * k + 1] = w.y, world[3 * k + 2] = w.z;
    local[3 * k] = l.x + 0.01 * normal(), local[3 * k + 1] = l.y + 0.01 * normal(), local[3 * k + 2] = l.z + 0.01 * normal();
    uv[2 * k] = cam.fx * l.x / l.z + cam.cx + 0.5 * normal();
    uv[2 * k + 1] = cam.fy * l.y / l.z + cam.cy + 0.5 * normal();
  }
  IS(rigid_solver_pnp(uv, world, 100, &cam, 0.5, NULL, &est, cov, &s), RIGID_STATUS_OK);
  CHECK(distance(&est, &x) < 0.02 && s.iterations > 0 && cov[0] > 0 && cov[0] < 1e-3);
  start = pose(1.1, -1.9, 0.45, 0.45, -0.25, 0.2);
  IS(rigid_solver_pnp(uv, world, 100, &cam, 0.5, &start, &est, NULL, NULL), RIGID_STATUS_OK);
  CHECK(distance(&est, &x) < 0.02);
  IS(rigid_solver_register(local, world, 100, 0.01, &est, cov, NULL), RIGID_STATUS_OK);
  CHECK(distance(&est, &x) < 0.01 && cov[35] > 0);
  untouched = est;
  IS(rigid_solver_pnp(uv, world, 5, &cam, 0.5, NULL, &est, NULL, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_solver_pnp(uv, world, 100, &cam, 0, NULL, &est, NULL, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_solver_pnp(uv, world, 100, &cam, 0.5, NULL, NULL, NULL, NULL), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_solver_pnp(NULL, world, 100, &cam, 0.5, NULL, &est, NULL, NULL), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_solver_pnp(uv, world, 100, NULL, 0.5, NULL, &est, NULL, NULL), RIGID_STATUS_NULL_ARGUMENT);
  IS(rigid_solver_register(local, world, 2, 0.01, &est, NULL, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_solver_register(local, world, (size_t)-1, 0.01, &est, NULL, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  /* n whose pixels fit in the address space and whose points do not: refused before any copy. */
  IS(rigid_solver_pnp(uv, world, SIZE_MAX / 40, &cam, 0.5, NULL, &est, NULL, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_solver_pnp(uv, world, (size_t)-1, &cam, 0.5, NULL, &est, NULL, NULL), RIGID_STATUS_INVALID_ARGUMENT);
  IS(rigid_solver_register(local, world, 100, NAN, &est, NULL, NULL), RIGID_STATUS_NON_FINITE);
  world[7] = INFINITY;
  IS(rigid_solver_register(local, world, 100, 0.01, &est, NULL, NULL), RIGID_STATUS_NON_FINITE);
  IS(rigid_solver_pnp(uv, world, 100, &cam, 0.5, NULL, &est, NULL, NULL), RIGID_STATUS_NON_FINITE);
  /* Collinear points: SINGULAR. */
  for (k = 0; k < 100; k++) {
    world[3 * k] = k, world[3 * k + 1] = 2.0 * k, world[3 * k + 2] = 1;
    local[3 * k] = k, local[3 * k + 1] = 2.0 * k, local[3 * k + 2] = 1;
  }
  IS(rigid_solver_register(local, world, 100, 0.01, &est, NULL, NULL), RIGID_STATUS_SINGULAR);
  CHECK(memcmp(&est, &untouched, sizeof est) == 0);
}

int main(void) {
  int k;
  for (k = 0; k < 36; k++) info6[k] = k % 7 ? 0 : (k < 21 ? 1 / (ST * ST) : 1 / (SR * SR));
  solve_rings();
  callback_and_stops();
  bad_inputs();
  pnp();
  points();
  files();
  open_engine();
  bundle();
  marginal();
  information_helpers();
  single_pose();
  every_listed_status();
  statuses_match_their_lists();
  if (failures) {
    fprintf(stderr, "problem_test: %d failures\n", failures);
    return 1;
  }
  printf("problem_test: ok\n");
  return 0;
}
