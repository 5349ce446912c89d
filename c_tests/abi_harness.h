/* The ABI contract checker shared by the contract test (abi_contract.c) and
 * the fuzz target (fuzz/abi_fuzz.c): fills every argument of an export from
 * the table generated out of include/rigid.h (abi_table.h), calls it, and
 * checks the contract of every export:
 *   - the status is a documented code and never RIGID_STATUS_PANIC;
 *   - on any status but OK, no byte of any argument buffer changed;
 *   - on OK, every double that changed is finite (the point batches, which
 *     pass non-finite points through by design, are held to it only when
 *     their input points are finite and below 1e150), and no input that no
 *     output aliases changed.
 * C99. */
#ifndef RIGID_ABI_HARNESS_H
#define RIGID_ABI_HARNESS_H

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "abi_table.h"

/* Doubles behind each pointer argument: more than any export reads or writes
 * with the counts the harness passes (at most 5x5 blocks, 3 points). */
#define ABI_BUF 1024
#define ABI_MAX_PARAMS 8

/* Pointer modes of a parameter. */
#define ABI_OWN 0
#define ABI_NULL 1
#define ABI_ALIAS 2 /* ABI_ALIAS + j: the buffer of parameter j */

typedef struct abi_case {
  int fn;
  int mode[ABI_MAX_PARAMS];
  /* Views: the first double of x, y, z in the buffer, and the stride. */
  size_t vx[ABI_MAX_PARAMS], vy[ABI_MAX_PARAMS], vz[ABI_MAX_PARAMS], vstride[ABI_MAX_PARAMS];
  int vnull[ABI_MAX_PARAMS]; /* 1: the view's x pointer is NULL */
  unsigned long long u[ABI_MAX_PARAMS];
  double d[ABI_MAX_PARAMS];
} abi_case;

static double abi_buf[ABI_MAX_PARAMS][ABI_BUF];
static double abi_before[ABI_MAX_PARAMS][ABI_BUF];
static struct rigid_points abi_vin[ABI_MAX_PARAMS];
static struct rigid_points_mut abi_vout[ABI_MAX_PARAMS];

/* splitmix64 */
static uint64_t abi_next(uint64_t *s) {
  uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

static double abi_uniform(uint64_t *s, double lo, double hi) {
  return lo + (hi - lo) * ((double)(abi_next(s) >> 11) * (1.0 / 9007199254740992.0));
}

/* The special doubles every input is tried with. */
static double abi_special(int i) {
  static const double v[] = {0.0, -0.0, 1.0, -1.0, 0.5, 3.0, 1e-8, 1e-310, 5e-324, -5e-324, 2.2250738585072014e-308,
                             1e150, 1e155, -1e155, 1e200, 1e300, -1e300, DBL_MAX, -DBL_MAX, 3.141592653589793,
                             1.5707963267948966, 6.283185307179586, 0.0, 0.0, 0.0};
  int n = (int)(sizeof v / sizeof v[0]);
  i %= n + 3;
  if (i == n) return NAN;
  if (i == n + 1) return INFINITY;
  if (i == n + 2) return -INFINITY;
  return v[i];
}
#define ABI_N_SPECIALS 28

static int abi_kind_is_scalar(enum abi_kind k) {
  return k == ABI_DOUBLE || k == ABI_FLAG || k == ABI_COUNT || k == ABI_TEXT_LEN || k == ABI_TEXT_SIZE;
}
static int abi_kind_is_output(enum abi_kind k) {
  return k == ABI_OUT || k == ABI_VIEW_OUT || k == ABI_TEXT_OUT || k == ABI_INT_OUT || k == ABI_ACC_INOUT;
}
static int abi_kind_is_input(enum abi_kind k) { return !abi_kind_is_output(k) && !abi_kind_is_scalar(k); }
static int abi_kind_is_pointer(enum abi_kind k) { return !abi_kind_is_scalar(k); }
static int abi_name_is(const char *a, const char *b) { return strcmp(a, b) == 0; }

/* The doubles of an input the harness varies one at a time. */
static int abi_input_len(const abi_export *e, int k) {
  const abi_param *p = &e->params[k];
  switch (p->kind) {
  case ABI_POSE3D: return 15;
  case ABI_POSE3D_QUAT: return 7;
  case ABI_QUATERNION: return 4;
  case ABI_POINT: return 3;
  case ABI_PDF6: case ABI_PDF6_INF: return 16 + 36;
  case ABI_PDF7: case ABI_PDF7_INF: return 7 + 49;
  case ABI_PDF3: return 3 + 9;
  case ABI_PINHOLE: return 4;
  case ABI_SUT: return 3;
  case ABI_VIEW_IN: return 9;
  case ABI_STAMPED: return 28; /* 4 stamped poses */
  case ABI_ACC_IN: case ABI_ACC_INOUT: return 13;
  case ABI_DOUBLES: return abi_name_is(p->name, "joint_cov") ? 144 : 16;
  default: return 0;
  }
}

static void abi_random_rotation(uint64_t *s, double *rot) {
  struct rigid_pose3d p;
  if (rigid_pose3d_from_xyz_yaw_pitch_roll(0, 0, 0, abi_uniform(s, -3, 3), abi_uniform(s, -1.5, 1.5),
                                           abi_uniform(s, -3, 3), &p) == RIGID_STATUS_OK)
    memcpy(rot, p.rot, sizeof p.rot);
}

static void abi_unit_quaternion(uint64_t *s, double *q) {
  double n = 0;
  int i;
  for (i = 0; i < 4; i++) {
    q[i] = abi_uniform(s, -1, 1);
    n += q[i] * q[i];
  }
  n = sqrt(n);
  for (i = 0; i < 4; i++) q[i] /= n;
}

/* A symmetric positive definite n×n matrix, row-major: A·Aᵀ/n + 0.01·I. */
static void abi_spd(uint64_t *s, double *m, int n) {
  double a[144];
  int i, j, k;
  for (i = 0; i < n * n; i++) a[i] = abi_uniform(s, -0.3, 0.3);
  for (i = 0; i < n; i++)
    for (j = 0; j < n; j++) {
      double v = i == j ? 0.01 : 0.0;
      for (k = 0; k < n; k++) v += a[i * n + k] * a[j * n + k] / n;
      m[i * n + j] = v;
    }
}

static void abi_pose3d(uint64_t *s, double *b) {
  struct rigid_pose3d p;
  if (rigid_pose3d_from_xyz_yaw_pitch_roll(abi_uniform(s, -5, 5), abi_uniform(s, -5, 5), abi_uniform(s, -5, 5),
                                           abi_uniform(s, -3, 3), abi_uniform(s, -1.5, 1.5), abi_uniform(s, -3, 3),
                                           &p) == RIGID_STATUS_OK)
    memcpy(b, &p, sizeof p);
}

static void abi_pose3d_quat(uint64_t *s, double *b) {
  int i;
  for (i = 0; i < 3; i++) b[i] = abi_uniform(s, -5, 5);
  abi_unit_quaternion(s, b + 3);
}

/* A valid text for the reader e: a pose "[x y z yaw pitch roll]" (degrees)
 * or a quaternion pose "[x y z qr qx qy qz]", at the start of buffer b. */
static void abi_text(const abi_export *e, uint64_t *s, char *b) {
  if (strstr(e->name, "quat"))
    snprintf(b, ABI_BUF, "[%.17g %.17g %.17g %.17g %.17g %.17g %.17g]", abi_uniform(s, -5, 5), abi_uniform(s, -5, 5),
             abi_uniform(s, -5, 5), abi_uniform(s, -1, 1), abi_uniform(s, -1, 1), abi_uniform(s, -1, 1),
             abi_uniform(s, -1, 1));
  else
    snprintf(b, ABI_BUF, " [%.17g, %.17g, %.17g, %.9g %.9g %.9g]\n", abi_uniform(s, -5, 5), abi_uniform(s, -5, 5),
             abi_uniform(s, -5, 5), abi_uniform(s, -180, 180), abi_uniform(s, -90, 90), abi_uniform(s, -180, 180));
}

/* Whether parameter k of e counts the elements of its arrays (a batch's n):
 * the harness passes it 0..3, or a count whose bytes cannot be one
 * allocation (never a large valid one, which its buffers do not hold). */
static int abi_is_batch_count(const abi_export *e, int k) {
  if (e->params[k].kind != ABI_COUNT) return 0;
  if (strstr(e->name, "interpolate")) return abi_name_is(e->params[k].name, "n") || abi_name_is(e->params[k].name, "m");
  return abi_name_is(e->params[k].name, "n") &&
         (strstr(e->name, "_n") || strstr(e->name, "_points") || strstr(e->name, "_many_"));
}

/* A count for parameter k: v itself, or 3 where v is a valid count of a
 * batch that the buffers do not hold. */
static unsigned long long abi_capacity(const abi_export *e, int k) {
  /* A path of stamped poses: the 140 its buffer holds. */
  return strstr(e->name, "interpolate") && abi_name_is(e->params[k].name, "n") ? 140 : 3;
}

static unsigned long long abi_count(const abi_export *e, int k, unsigned long long v) {
  unsigned long long cap = abi_capacity(e, k);
  return abi_is_batch_count(e, k) && v > cap && v < (1ull << 60) ? cap : v;
}

/* Fills parameter k of export e with a valid value (or, for an output, a
 * pattern) from the generator state s. */
static void abi_fill_valid(const abi_export *e, int k, uint64_t *s, abi_case *c) {
  const abi_param *p = &e->params[k];
  double *b = abi_buf[k];
  int i;
  for (i = 0; i < ABI_BUF; i++) b[i] = i < 160 ? abi_uniform(s, -1, 1) : 0.25;
  switch (p->kind) {
  case ABI_POSE3D: abi_pose3d(s, b); break;
  case ABI_POSE3D_QUAT: abi_pose3d_quat(s, b); break;
  case ABI_QUATERNION: abi_unit_quaternion(s, b); break;
  case ABI_POINT: b[2] = abi_uniform(s, 0.5, 3); break;
  case ABI_PDF6: case ABI_PDF6_INF: abi_pose3d(s, b); abi_spd(s, b + 16, 6); break;
  case ABI_PDF7: case ABI_PDF7_INF: abi_pose3d_quat(s, b); abi_spd(s, b + 7, 7); break;
  case ABI_PDF3: b[2] = abi_uniform(s, 0.5, 3); abi_spd(s, b + 3, 3); break;
  case ABI_PINHOLE:
    b[0] = abi_uniform(s, 300, 600), b[1] = abi_uniform(s, 300, 600);
    b[2] = abi_uniform(s, 200, 400), b[3] = abi_uniform(s, 200, 400);
    break;
  case ABI_SUT: b[0] = abi_uniform(s, 1e-3, 1), b[1] = 0, b[2] = 2; break;
  case ABI_VIEW_IN: case ABI_VIEW_OUT:
    for (i = 2; i < 16; i += 3) b[i] = abi_uniform(s, 0.5, 3);
    c->vx[k] = 0, c->vy[k] = 1, c->vz[k] = 2, c->vstride[k] = 3, c->vnull[k] = 0;
    break;
  case ABI_DOUBLES:
    if (abi_name_is(p->name, "rot")) abi_random_rotation(s, b);
    else if (abi_name_is(p->name, "joint_cov")) abi_spd(s, b, 12);
    else if (abi_name_is(p->name, "x") || abi_name_is(p->name, "y")) abi_pose3d_quat(s, b);
    else if (abi_name_is(p->name, "v") && strstr(e->name, "12_vector"))
      abi_random_rotation(s, b); /* by rows: its transpose, by columns, is a rotation too */
    else if (abi_name_is(p->name, "times"))
      for (i = 0; i < 160; i++) b[i] = abi_uniform(s, 0, 5);
    else if (abi_name_is(p->name, "m") && strstr(e->name, "homogeneous")) {
      struct rigid_pose3d q;
      abi_pose3d(s, (double *)&q);
      for (i = 0; i < 3; i++) {
        memcpy(b + 4 * i, q.rot + 3 * i, 3 * sizeof(double));
        b[4 * i + 3] = (&q.x)[i];
      }
      b[12] = b[13] = b[14] = 0, b[15] = 1;
    }
    break;
  case ABI_OUT: case ABI_TEXT_OUT: case ABI_INT_OUT:
    memset(b, 0xA5, sizeof abi_buf[k]);
    break;
  case ABI_TEXT_IN: abi_text(e, s, (char *)b); break;
  case ABI_ACC_IN: case ABI_ACC_INOUT: /* the sums of 1 to 3 random poses */
    b[0] = 0;
    for (i = 1; i < 13; i++) b[i] = 0;
    {
      int m = 1 + (int)(abi_next(s) % 3), j, r;
      for (j = 0; j < m; j++) {
        double w = abi_uniform(s, 0.5, 2), rot[9];
        abi_random_rotation(s, rot);
        b[0] += w;
        for (r = 0; r < 3; r++) b[1 + r] += w * abi_uniform(s, -5, 5);
        for (r = 0; r < 9; r++) b[4 + r] += w * rot[r];
      }
    }
    break;
  case ABI_STAMPED: /* a path: times increasing from 0 in steps of 0.5 to 1.5 */
    for (i = 0; i < 140; i++) {
      struct rigid_stamped_pose *sp = (struct rigid_stamped_pose *)b + i;
      sp->t = (i ? sp[-1].t : abi_uniform(s, -1, 1)) + abi_uniform(s, 0.5, 1.5);
      sp->x = abi_uniform(s, -5, 5), sp->y = abi_uniform(s, -5, 5), sp->z = abi_uniform(s, -5, 5);
      sp->yaw = abi_uniform(s, -3, 3), sp->pitch = abi_uniform(s, -1.5, 1.5), sp->roll = abi_uniform(s, -3, 3);
    }
    break;
  case ABI_TEXT_LEN: c->u[k] = strlen((const char *)abi_buf[k - 1]); break;
  case ABI_TEXT_SIZE: c->u[k] = sizeof abi_buf[k - 1]; break;
  case ABI_DOUBLE:
    /* A query time inside the path; a fraction in [0, 1]; else in [-3, 3]. */
    c->d[k] = strstr(e->name, "interpolate") && abi_name_is(p->name, "t") ? abi_uniform(s, 0, 4)
              : abi_name_is(p->name, "t")                                  ? abi_uniform(s, 0, 1)
              : abi_name_is(p->name, "max_dt")                             ? (abi_next(s) % 2 ? 0 : 1.2)
                                                                           : abi_uniform(s, -3, 3);
    break;
  case ABI_FLAG:
    c->u[k] = abi_name_is(p->name, "status")   ? abi_next(s) % 12
              : abi_name_is(p->name, "method") ? abi_next(s) % (strstr(e->name, "interpolate") ? 7 : 2)
                                               : abi_next(s) % 2;
    break;
  case ABI_COUNT: c->u[k] = abi_is_batch_count(e, k) ? 1 + abi_next(s) % abi_capacity(e, k) : 1 + abi_next(s) % 4; break;
  }
  c->mode[k] = ABI_OWN;
}

static void abi_fill_all(int fn, uint64_t *s, abi_case *c) {
  const abi_export *e = &ABI_EXPORTS[fn];
  int k;
  memset(c, 0, sizeof *c);
  c->fn = fn;
  for (k = 0; k < e->nparams; k++) abi_fill_valid(e, k, s, c);
}

/* Whether export e passes non-finite points through (the point batches). */
static int abi_passes_points(const abi_export *e) {
  return strstr(e->name, "_compose_points") != NULL || strcmp(e->name, "rigid_pinhole_project_n") == 0;
}

/* Runs case c on the filled buffers. Returns the status (-1 for a
 * non-status export); `why` gets the broken rule, or "" if none. */
static int abi_run(const abi_case *c, char *why, size_t whylen) {
  const abi_export *e = &ABI_EXPORTS[c->fn];
  void *ptr[ABI_MAX_PARAMS];
  int k, i, status, aliased[ABI_MAX_PARAMS] = {0}, points_plain = 1;
  /* Doubles of buffer k that a non-double output aliased into it may have
   * overwritten: index 0 for an int32_t, all of them for a text. */
  int not_doubles[ABI_MAX_PARAMS] = {0};
  why[0] = 0;
  for (k = 0; k < e->nparams; k++) {
    enum abi_kind kind = e->params[k].kind;
    int src = c->mode[k] >= ABI_ALIAS ? c->mode[k] - ABI_ALIAS : k;
    ptr[k] = NULL;
    if (!abi_kind_is_pointer(kind) || c->mode[k] == ABI_NULL) continue;
    if (src != k) aliased[src] = 1;
    if (src != k && kind == ABI_INT_OUT && not_doubles[src] == 0) not_doubles[src] = 1;
    if (src != k && kind == ABI_TEXT_OUT) not_doubles[src] = ABI_BUF;
    if (kind == ABI_VIEW_IN || kind == ABI_VIEW_OUT) {
      double *base = abi_buf[src];
      size_t sx = c->vx[k], sy = c->vy[k], sz = c->vz[k], st = c->vstride[k];
      if (kind == ABI_VIEW_IN) {
        abi_vin[k].x = c->vnull[k] ? NULL : base + sx, abi_vin[k].y = base + sy, abi_vin[k].z = base + sz;
        abi_vin[k].stride = st;
        ptr[k] = &abi_vin[k];
      } else {
        abi_vout[k].x = c->vnull[k] ? NULL : base + sx, abi_vout[k].y = base + sy, abi_vout[k].z = base + sz;
        abi_vout[k].stride = st;
        ptr[k] = &abi_vout[k];
      }
    } else {
      ptr[k] = abi_buf[src];
    }
  }
  memcpy(abi_before, abi_buf, (size_t)e->nparams * sizeof abi_buf[0]);
  status = abi_call(c->fn, ptr, c->u, c->d);
  if (!e->returns_status) return -1;
  if (status < 0 || status > RIGID_STATUS_BUFFER_TOO_SMALL || status == RIGID_STATUS_PANIC) {
    snprintf(why, whylen, "returned status %d", status);
    return status;
  }
  if (status != RIGID_STATUS_OK) {
    if (memcmp(abi_before, abi_buf, (size_t)e->nparams * sizeof abi_buf[0]) != 0)
      snprintf(why, whylen, "wrote an output on status %d", status);
    return status;
  }
  if (abi_passes_points(e))
    for (k = 0; k < e->nparams; k++)
      if (e->params[k].kind == ABI_VIEW_IN) {
        int src = c->mode[k] >= ABI_ALIAS ? c->mode[k] - ABI_ALIAS : k;
        for (i = 0; i < ABI_BUF; i++)
          if (!(fabs(abi_before[src][i]) < 1e150)) points_plain = 0;
      }
  for (k = 0; k < e->nparams; k++) {
    int is_output = abi_kind_is_output(e->params[k].kind);
    if (memcmp(abi_before[k], abi_buf[k], sizeof abi_buf[k]) == 0) continue;
    if (e->params[k].kind == ABI_TEXT_OUT || e->params[k].kind == ABI_INT_OUT) continue; /* not doubles */
    if (!is_output && !aliased[k] && abi_kind_is_input(e->params[k].kind)) {
      snprintf(why, whylen, "changed input %s", e->params[k].name);
      return status;
    }
    for (i = not_doubles[k]; i < ABI_BUF; i++)
      if (memcmp(&abi_before[k][i], &abi_buf[k][i], sizeof(double)) != 0 && !isfinite(abi_buf[k][i]) && points_plain) {
        snprintf(why, whylen, "returned OK with a non-finite %s[%d]", e->params[k].name, i);
        return status;
      }
  }
  return status;
}

#endif
