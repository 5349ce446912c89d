/* The ABI contract of every export, and its documented statuses, proven by
 * driving each export with each class of bad input (abi_harness.h checks the
 * contract on every call):
 *   valid inputs; each pointer NULL; each input double, one at a time, set to
 *   each special double (NaN, ±inf, 0, huge, tiny, subnormal, ...); the
 *   structural classes (a zero pose, a zero or rescaled quaternion, bad YPR
 *   cache flags, the reserved field, zero, rank-one, tiny, negative and
 *   asymmetric covariances); flags and counts out of range; strided-view
 *   layouts (stride 0, SoA, padded, in place, overlapping, interleaved);
 *   every output aliased to every input; and all-special random inputs.
 * The set of statuses each export returned must equal the set its comment in
 * include/rigid.h lists ("Statuses: ..."). Exit 1 on any failure. */
#include "abi_harness.h"

#include <stdlib.h>

static unsigned observed[ABI_N_EXPORTS];
static int failed[ABI_N_EXPORTS];
static long calls, failures;

static void run(const abi_case *c, const char *what) {
  char why[160];
  int s = abi_run(c, why, sizeof why);
  calls++;
  if (s >= 0 && s < 32) observed[c->fn] |= 1u << s;
  if (why[0] && (failures++, failed[c->fn]++ < 3))
    fprintf(stderr, "FAIL %s (%s): %s\n", ABI_EXPORTS[c->fn].name, what, why);
}

/* Saves and restores the buffers around the mutations of one class. */
static double saved[ABI_MAX_PARAMS][ABI_BUF];
static abi_case base;

static void reset(abi_case *c) {
  memcpy(abi_buf, saved, sizeof abi_buf);
  *c = base;
}

static void fill(int fn, uint64_t seed) {
  uint64_t s = seed;
  abi_fill_all(fn, &s, &base);
  memcpy(saved, abi_buf, sizeof abi_buf);
}

static const unsigned long long BAD_COUNTS[] = {0, 1ull << 25, (1ull << 33) + 1, (1ull << 60) + 1, 1ull << 62,
                                                (1ull << 63) + 5, ~0ull};
static const long long BAD_FLAGS[] = {-1, 2, 3, -2147483647 - 1, 2147483647};

static void scale_quaternion(double *q, double f) {
  int i;
  for (i = 0; i < 4; i++) q[i] *= f;
}

/* The doubles of parameter k that hold a quaternion, or -1. */
static int quaternion_at(const abi_export *e, int k) {
  switch (e->params[k].kind) {
  case ABI_QUATERNION: return 0;
  case ABI_POSE3D_QUAT: case ABI_PDF7: case ABI_PDF7_INF: return 3;
  case ABI_DOUBLES: return abi_name_is(e->params[k].name, "x") || abi_name_is(e->params[k].name, "y") ? 3 : -1;
  default: return -1;
  }
}

/* The covariance of parameter k: its offset and size, or size 0. */
static int covariance_at(const abi_export *e, int k, int *n) {
  switch (e->params[k].kind) {
  case ABI_PDF6: case ABI_PDF6_INF: *n = 6; return 16;
  case ABI_PDF7: case ABI_PDF7_INF: *n = 7; return 7;
  case ABI_PDF3: *n = 3; return 3;
  case ABI_DOUBLES: *n = abi_name_is(e->params[k].name, "joint_cov") ? 12 : 0; return 0;
  default: *n = 0; return 0;
  }
}

static void structural(int fn) {
  const abi_export *e = &ABI_EXPORTS[fn];
  abi_case c;
  int k, i, j;
  for (k = 0; k < e->nparams; k++) {
    enum abi_kind kind = e->params[k].kind;
    double *b = abi_buf[k];
    int q = quaternion_at(e, k), n, off = covariance_at(e, k, &n);
    if (kind == ABI_POSE3D || kind == ABI_PDF6 || kind == ABI_PDF6_INF) {
      uint32_t *flag = (uint32_t *)(b + 15);
      static const uint32_t flags[][2] = {{0, 0}, {2, 0}, {0xFFFFFFFFu, 0}, {1, 1}, {0, 7}};
      for (i = 0; i < 5; i++) {
        reset(&c);
        flag[0] = flags[i][0], flag[1] = flags[i][1];
        run(&c, "ypr cache flags");
        reset(&c);
        flag[0] = 0, b[12] = NAN, b[13] = INFINITY;
        run(&c, "uncached NaN angles");
      }
      reset(&c);
      memset(b, 0, 16 * sizeof(double));
      run(&c, "zero pose");
    }
    if (q >= 0) {
      static const double scales[] = {0.0, 1e-320, 1e-200, 1e-155, 1e155, 1e200, 1e308, -1.0};
      for (i = 0; i < 8; i++) {
        reset(&c);
        scale_quaternion(b + q, scales[i]);
        run(&c, "scaled quaternion");
      }
      reset(&c);
      b[q] = DBL_MAX, b[q + 1] = b[q + 2] = b[q + 3] = 0;
      run(&c, "DBL_MAX quaternion");
    }
    if ((kind == ABI_DOUBLES && abi_name_is(e->params[k].name, "rot")) || kind == ABI_POSE3D) {
      /* A rotation by π about x (the singular point of ∂log/∂R). */
      static const double half_turn[9] = {1, 0, 0, 0, -1, 0, 0, 0, -1};
      reset(&c);
      memcpy(kind == ABI_POSE3D ? b + 3 : b, half_turn, sizeof half_turn);
      if (kind == ABI_POSE3D) ((uint32_t *)(b + 15))[0] = 0;
      run(&c, "half turn");
    }
    if (n > 0) {
      static const char *what[] = {"zero cov",       "rank-one cov", "tiny cov",   "negative cov",
                                   "asymmetric cov", "huge cov",     "DBL_MAX cov"};
      int v;
      for (v = 0; v < 7; v++) {
        reset(&c);
        for (i = 0; i < n; i++)
          for (j = 0; j < n; j++) {
            double *m = &b[off + i * n + j];
            switch (v) {
            case 0: *m = 0; break;
            case 1: *m = 1; break;
            case 2: *m = 1e-310 * (1 + (i == j)); break;
            case 3: *m = i == j ? -1 : 0; break;
            case 4: *m += i < j ? 0.5 : 0; break;
            case 5: *m *= 1e300; break;
            case 6: *m = i == j ? DBL_MAX : 0; break;
            }
          }
        run(&c, what[v]);
      }
    }
    if (kind == ABI_FLAG)
      for (i = 0; i < 5; i++) {
        reset(&c);
        c.u[k] = (unsigned long long)BAD_FLAGS[i];
        run(&c, "bad flag");
      }
    if (kind == ABI_TEXT_IN) {
      /* Malformed, beyond the double range (a number, or degrees whose
       * radians are), a zero quaternion, an embedded NUL, the empty text. */
      static const char *const texts[] = {"[1 2 3 4 5 oops]", "[1 2 3 4 5 6 7 8]", "[1 2 3 1e400 0 0 0]",
                                          "[0 0 0 1e308 0 0]", "[1 2 3 0 0 0 0]", "[1 2 3 4 5\0 6]", "",
                                          "1 2 3 4 5 6", "[1 2 3 nan 0 0 0]", "[1,,2 3 4 5 6]"};
      static const size_t lens[] = {16, 17, 19, 17, 15, 14, 0, 11, 17, 14};
      for (i = 0; i < 10; i++) {
        reset(&c);
        memcpy(abi_buf[k], texts[i], lens[i] + 1);
        c.u[k + 1] = lens[i];
        run(&c, "text");
      }
      for (i = 0; i < 3; i++) { /* cut short */
        reset(&c);
        c.u[k + 1] = c.u[k + 1] * (unsigned long long)i / 3;
        run(&c, "text cut short");
      }
    }
    if (kind == ABI_STAMPED)
      for (j = 0; j < 7; j++) { /* x alternating ±DBL_MAX along the path, each method */
        struct rigid_stamped_pose *sp = (struct rigid_stamped_pose *)abi_buf[k];
        reset(&c);
        int f;
        for (i = 0; i < 140; i++) sp[i].x = i % 2 ? DBL_MAX : -DBL_MAX;
        for (f = 0; f < e->nparams; f++)
          if (e->params[f].kind == ABI_FLAG) c.u[f] = (unsigned long long)j;
        run(&c, "path at the double range");
      }
    if (kind == ABI_POINT && strstr(e->name, "spherical")) { /* the point at the pose's origin */
      reset(&c);
      memcpy(b, abi_buf[0], 3 * sizeof(double));
      run(&c, "point at the pose's origin");
    }
    if (kind == ABI_ACC_INOUT) { /* sums at the top of the range, a huge weight */
      int f;
      reset(&c);
      for (i = 0; i < 13; i++) b[i] = DBL_MAX;
      for (f = 0; f < e->nparams; f++)
        if (e->params[f].kind == ABI_DOUBLE) c.d[f] = DBL_MAX;
      run(&c, "sums that overflow");
    }
    if (kind == ABI_TEXT_SIZE)
      for (i = 0; i < 4; i++) { /* the query, one byte, one byte short */
        static const unsigned long long sizes[] = {0, 1, 2, 40};
        reset(&c);
        c.u[k] = sizes[i];
        run(&c, "text buffer size");
      }
    if (kind == ABI_COUNT)
      for (i = 0; i < 7; i++) {
        reset(&c);
        c.u[k] = abi_count(e, k, BAD_COUNTS[i]);
        run(&c, "bad count");
      }
    if (kind == ABI_VIEW_IN || kind == ABI_VIEW_OUT) {
      /* stride 0, SoA, padded, NULL x, misplaced overlapping, interleaved. */
      static const size_t layouts[][4] = {{0, 1, 2, 0}, {0, 8, 16, 1}, {0, 1, 2, 4}, {0, 1, 2, 3}, {3, 4, 5, 3}};
      for (i = 0; i < 5; i++) {
        reset(&c);
        c.vx[k] = layouts[i][0], c.vy[k] = layouts[i][1], c.vz[k] = layouts[i][2], c.vstride[k] = layouts[i][3];
        c.vnull[k] = i == 3;
        run(&c, "view layout");
      }
    }
    if (kind == ABI_VIEW_OUT)
      for (j = 0; j < e->nparams; j++)
        if (e->params[j].kind == ABI_VIEW_IN) {
          /* In place; overlapping by one double; interleaved without a shared
           * element (input stride 8 at 0..2, output stride 16 at 3..5). */
          static const size_t in_place[][8] = {
              {0, 1, 2, 3, 0, 1, 2, 3}, {0, 1, 2, 3, 1, 2, 3, 3}, {0, 1, 2, 8, 3, 4, 5, 16}, {0, 1, 2, 3, 2, 3, 4, 3}};
          for (i = 0; i < 4; i++) {
            reset(&c);
            c.mode[k] = ABI_ALIAS + j;
            c.vx[j] = in_place[i][0], c.vy[j] = in_place[i][1], c.vz[j] = in_place[i][2], c.vstride[j] = in_place[i][3];
            c.vx[k] = in_place[i][4], c.vy[k] = in_place[i][5], c.vz[k] = in_place[i][6], c.vstride[k] = in_place[i][7];
            run(&c, "view aliasing");
          }
        }
  }
}

int main(void) {
  int fn, k, pos, sp, t, j, bad = 0;
  for (fn = 0; fn < ABI_N_EXPORTS; fn++) {
    const abi_export *e = &ABI_EXPORTS[fn];
    abi_case c;
    for (t = 0; t < 40; t++) {
      fill(fn, 1000 * (uint64_t)fn + t);
      reset(&c);
      run(&c, "valid");
      for (k = 0; k < e->nparams; k++)
        if (abi_kind_is_pointer(e->params[k].kind)) {
          reset(&c);
          c.mode[k] = ABI_NULL;
          run(&c, "NULL");
        }
      if (t < 2) structural(fn);
      for (k = 0; k < e->nparams; k++) {
        int len = abi_input_len(e, k);
        for (pos = 0; pos < len && t < 3; pos++)
          for (sp = 0; sp < ABI_N_SPECIALS; sp++) {
            char what[64];
            reset(&c);
            abi_buf[k][pos] = abi_special(sp);
            snprintf(what, sizeof what, "%s[%d] = %g", e->params[k].name, pos, abi_special(sp));
            run(&c, what);
          }
        /* Pairs of huge values: opposite signs (differences overflow) and
         * equal (sums and products overflow). */
        for (pos = 0; pos < len && pos < 16 && t < 1; pos++)
          for (j = 0; j < len && j < 16; j++)
            for (sp = 0; sp < 2; sp++) {
              if (j == pos) continue;
              reset(&c);
              abi_buf[k][pos] = sp ? 1e200 : DBL_MAX;
              abi_buf[k][j] = sp ? 1e200 : -DBL_MAX;
              run(&c, "huge pair");
            }
        /* Huge values in two parameters at once (a mean and a draw, say). */
        for (j = k + 1; j < e->nparams && t < 1; j++)
          if (abi_kind_is_input(e->params[j].kind) && abi_input_len(e, k) > 0)
            for (pos = 0; pos < 8 && pos < len; pos++)
              for (sp = 0; sp < 8 && sp < abi_input_len(e, j); sp++) {
                reset(&c);
                abi_buf[k][pos] = DBL_MAX;
                abi_buf[j][sp] = DBL_MAX;
                run(&c, "huge in two inputs");
              }
        if (e->params[k].kind == ABI_DOUBLE && t < 3)
          for (sp = 0; sp < ABI_N_SPECIALS; sp++) {
            reset(&c);
            c.d[k] = abi_special(sp);
            run(&c, "special value");
          }
        if (e->params[k].kind == ABI_OUT || e->params[k].kind == ABI_TEXT_OUT || e->params[k].kind == ABI_INT_OUT)
          for (j = 0; j < e->nparams; j++)
            if (abi_kind_is_input(e->params[j].kind) && e->params[j].kind != ABI_VIEW_IN) {
              reset(&c);
              c.mode[k] = ABI_ALIAS + j;
              run(&c, "output aliases an input");
            }
      }
      /* Every input double special at random. */
      {
        uint64_t s = 77 * (uint64_t)fn + t;
        reset(&c);
        for (k = 0; k < e->nparams; k++) {
          if (abi_kind_is_input(e->params[k].kind))
            for (pos = 0; pos < abi_input_len(e, k); pos++)
              if (abi_next(&s) % 3 == 0) abi_buf[k][pos] = abi_special((int)(abi_next(&s) % ABI_N_SPECIALS));
          if (e->params[k].kind == ABI_DOUBLE && abi_next(&s) % 2) c.d[k] = abi_special((int)(abi_next(&s) % ABI_N_SPECIALS));
        }
        run(&c, "random specials");
      }
    }
  }
  for (fn = 0; fn < ABI_N_EXPORTS; fn++) {
    const abi_export *e = &ABI_EXPORTS[fn];
    unsigned doc = e->documented, obs = observed[fn], s;
    if (!e->returns_status || doc == obs) continue;
    bad++;
    fprintf(stderr, "STATUSES %s:", e->name);
    for (s = 0; s < 13; s++) {
      if ((obs & ~doc) >> s & 1) fprintf(stderr, " +%s", ABI_STATUS_NAMES[s]);
      if ((doc & ~obs) >> s & 1) fprintf(stderr, " -%s(never seen)", ABI_STATUS_NAMES[s]);
    }
    fprintf(stderr, "\n");
  }
  printf("abi_contract: %d exports, %ld calls, %ld contract failures, %d status-list mismatches\n", ABI_N_EXPORTS,
         calls, failures, bad);
  return failures || bad ? 1 : 0;
}
