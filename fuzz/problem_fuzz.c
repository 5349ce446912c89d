/* libFuzzer target over the least-squares handle (scripts/fuzz.sh builds and
 * runs it beside abi_fuzz.c): the input's first byte picks a file format,
 * the rest is the file. Each input is read; a malformed one must be
 * PARSE_ERROR with no handle and a NUL-terminated message, a read one must
 * hold no more variables than the text has bytes (memory grows with the
 * text). A read problem is then solved for at most 3 iterations (the first
 * variable fixed when the file fixes none), which may only return OK,
 * NON_FINITE (an initial cost beyond the double range), UNCONSTRAINED or,
 * for BAL, BEHIND_CAMERA (a point behind a camera at the start), with
 * finite poses after OK; then written and read back to the same counts.
 * Any other outcome aborts, which libFuzzer reports. */
#include <rigid.h>

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  rigid_problem *p = NULL, *q = NULL;
  rigid_read_error e;
  rigid_solver_options o;
  rigid_solver_summary sum;
  rigid_status s;
  size_t nv = 0, nf = 0, nv2 = 0, nf2 = 0, len = 0, k;
  int format, fixed = 0;
  char *buf;
  if (size < 1) return 0;
  format = data[0] % 5; /* the five RIGID_FORMAT_* codes */
  s = rigid_problem_read((const char *)data + 1, size - 1, format, &p, &e);
  if (s == RIGID_STATUS_PARSE_ERROR) {
    if (p != NULL || memchr(e.message, 0, sizeof e.message) == NULL) abort();
    return 0;
  }
  if (s != RIGID_STATUS_OK) abort();
  if (rigid_problem_counts(p, &nv, &nf) != RIGID_STATUS_OK || nv > size || nf > size) abort();
  for (k = 0; k < nv && !fixed; k++)
    if (rigid_problem_variable(p, k, NULL, &fixed, NULL) != RIGID_STATUS_OK) abort();
  if (!fixed && nv > 0 && rigid_problem_set_fixed(p, 0, 1) != RIGID_STATUS_OK) abort();
  if (rigid_solver_options_default(&o) != RIGID_STATUS_OK) abort();
  o.max_iterations = 3;
  s = rigid_problem_optimize(p, &o, &sum, NULL, 0, NULL, NULL);
  if (s != RIGID_STATUS_OK && s != RIGID_STATUS_NON_FINITE && s != RIGID_STATUS_UNCONSTRAINED &&
      !(s == RIGID_STATUS_BEHIND_CAMERA && format == RIGID_FORMAT_BAL))
    abort();
  if (s == RIGID_STATUS_OK) {
    for (k = 0; k < nv; k++) {
      rigid_pose3d x;
      int i, kind = -1;
      if (rigid_problem_variable(p, k, &kind, NULL, NULL) != RIGID_STATUS_OK) abort();
      if (kind != RIGID_VARIABLE_POSE) continue;
      if (rigid_problem_pose(p, k, &x) != RIGID_STATUS_OK) abort();
      for (i = 0; i < 9; i++)
        if (!(x.rot[i] == x.rot[i] && x.rot[i] - x.rot[i] == 0)) abort();
      if (!(x.x - x.x == 0 && x.y - x.y == 0 && x.z - x.z == 0)) abort();
    }
  }
  if (rigid_problem_write(p, format, NULL, 0, &len) != RIGID_STATUS_OK) abort();
  buf = malloc(len + 1);
  if (!buf) abort();
  if (rigid_problem_write(p, format, buf, len + 1, NULL) != RIGID_STATUS_OK) abort();
  /* TORO has no FIX and may not read an edge from a vertex to itself: the
   * same counts come back from every file the writer wrote. */
  if (rigid_problem_read(buf, len, format, &q, &e) != RIGID_STATUS_OK) abort();
  if (rigid_problem_counts(q, &nv2, &nf2) != RIGID_STATUS_OK || nv2 != nv || nf2 != nf) abort();
  free(buf);
  rigid_problem_free(q);
  rigid_problem_free(p);
  return 0;
}
