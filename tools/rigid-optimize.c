/* rigid-optimize: optimizes a g2o or TORO 3D pose graph over rigid's C ABI
 * (tutorial §10) and prints the initial and final chi², the iterations and
 * where the time went, with a progress line per iteration.
 *
 *   rigid-optimize IN [-o OUT] [--format g2o|toro|toro-rotation-first]
 *                  [--solver lm|gn] [--robust none|huber|cauchy]
 *                  [--robust-width W] [--increment left|right]
 *                  [--max-iterations N] [--quiet]
 *
 * The format defaults from IN's extension (.g2o: g2o; otherwise TORO). A
 * graph that fixes no vertex gets its first vertex fixed (the gauge), as
 * g2o does. Exit status: 0 on success, 1 on bad input, 2 on bad usage. */
#include <rigid.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int usage(const char *why) {
  fprintf(stderr,
          "rigid-optimize: %s\n"
          "usage: rigid-optimize IN [-o OUT] [--format g2o|toro|toro-rotation-first]\n"
          "                      [--solver lm|gn] [--robust none|huber|cauchy] [--robust-width W]\n"
          "                      [--increment left|right] [--max-iterations N] [--quiet]\n",
          why);
  return 2;
}

static int fail(const char *what, rigid_status s) {
  fprintf(stderr, "rigid-optimize: %s: %s\n", what, rigid_status_str(s));
  return 1;
}

static char *slurp(const char *path, size_t *len) {
  FILE *f = fopen(path, "rb");
  char *buf = NULL;
  size_t cap = 0, n = 0, got;
  if (!f) return NULL;
  do {
    if (n == cap) {
      char *bigger;
      cap = cap ? 2 * cap : 1 << 16;
      bigger = realloc(buf, cap);
      if (!bigger) {
        free(buf);
        fclose(f);
        return NULL;
      }
      buf = bigger;
    }
    got = fread(buf + n, 1, cap - n, f);
    n += got;
  } while (got > 0);
  fclose(f);
  *len = n;
  return buf;
}

static int progress(const rigid_solver_iteration *it, void *user) {
  if (user)
    printf("%5d  %16.10g  %10.3e  %10.3e  %9.2e  %-8s  %8.3f\n", it->index + 1, 2.0 * it->cost,
           it->gradient_norm, it->step_norm, it->damping, it->accepted ? "yes" : "no", it->seconds);
  return 0;
}

static const char *STOPS[] = {"gradient tolerance", "step tolerance", "cost tolerance",
                              "max iterations",     "nothing to do",  "singular normal equations",
                              "interrupted"};

int main(int argc, char **argv) {
  const char *in = NULL, *out = NULL, *fmt = NULL;
  int quiet = 0, format, k;
  rigid_solver_options opt;
  rigid_solver_summary sum;
  rigid_read_error err;
  rigid_problem *p = NULL;
  rigid_status s;
  size_t len = 0, nvars = 0, nfactors = 0, v;
  char *text;
  int any_fixed = 0;
  double f0;

  if (rigid_solver_options_default(&opt) != RIGID_STATUS_OK) return 1;
  for (k = 1; k < argc; k++) {
    const char *a = argv[k], *val = k + 1 < argc ? argv[k + 1] : NULL;
    if (!strcmp(a, "--quiet")) {
      quiet = 1;
      continue;
    }
    if (a[0] != '-') {
      if (in) return usage("more than one input file");
      in = a;
      continue;
    }
    if (!val) return usage("an option without its value");
    k++;
    if (!strcmp(a, "-o")) out = val;
    else if (!strcmp(a, "--format")) fmt = val;
    else if (!strcmp(a, "--solver")) {
      if (!strcmp(val, "lm")) opt.method = RIGID_SOLVER_LM;
      else if (!strcmp(val, "gn")) opt.method = RIGID_SOLVER_GN;
      else return usage("--solver is lm or gn");
    } else if (!strcmp(a, "--robust")) {
      if (!strcmp(val, "none")) opt.robust = RIGID_ROBUST_NONE;
      else if (!strcmp(val, "huber")) opt.robust = RIGID_ROBUST_HUBER;
      else if (!strcmp(val, "cauchy")) opt.robust = RIGID_ROBUST_CAUCHY;
      else return usage("--robust is none, huber or cauchy");
    } else if (!strcmp(a, "--robust-width")) opt.robust_width = atof(val);
    else if (!strcmp(a, "--increment")) {
      if (!strcmp(val, "left")) opt.increment = RIGID_INCREMENT_LEFT;
      else if (!strcmp(val, "right")) opt.increment = RIGID_INCREMENT_RIGHT;
      else return usage("--increment is left or right");
    } else if (!strcmp(a, "--max-iterations")) opt.max_iterations = atoi(val);
    else return usage("unknown option");
  }
  if (!in) return usage("no input file");
  if (!fmt) {
    size_t n = strlen(in);
    fmt = n >= 4 && !strcmp(in + n - 4, ".g2o") ? "g2o" : "toro";
  }
  if (!strcmp(fmt, "g2o")) format = RIGID_FORMAT_G2O;
  else if (!strcmp(fmt, "toro")) format = RIGID_FORMAT_TORO;
  else if (!strcmp(fmt, "toro-rotation-first")) format = RIGID_FORMAT_TORO_ROTATION_FIRST;
  else return usage("--format is g2o, toro or toro-rotation-first");

  text = slurp(in, &len);
  if (!text) {
    perror(in);
    return 1;
  }
  s = rigid_problem_read(text, len, format, &p, &err);
  free(text);
  if (s == RIGID_STATUS_PARSE_ERROR) {
    fprintf(stderr, "%s:%lu: %s\n", in, (unsigned long)err.line, err.message);
    return 1;
  }
  if (s != RIGID_STATUS_OK) return fail("read", s);
  if (rigid_problem_counts(p, &nvars, &nfactors) != RIGID_STATUS_OK) return 1;
  for (v = 0; v < nvars && !any_fixed; v++)
    if (rigid_problem_variable(p, v, NULL, &any_fixed, NULL) != RIGID_STATUS_OK) return 1;
  printf("%s: %lu poses, %lu edges (%s)\n", in, (unsigned long)nvars, (unsigned long)nfactors, fmt);
  if (!any_fixed && nvars > 0) {
    uint64_t id = 0;
    if (rigid_problem_variable(p, 0, NULL, NULL, &id) != RIGID_STATUS_OK ||
        rigid_problem_set_fixed(p, 0, 1) != RIGID_STATUS_OK)
      return 1;
    printf("the file fixes no vertex: vertex %llu fixed\n", (unsigned long long)id);
  }
  s = rigid_problem_cost(p, &opt, &f0);
  if (s != RIGID_STATUS_OK) return fail("cost", s);
  printf("initial chi2 %.10g\n", 2.0 * f0);
  if (!quiet)
    printf("%5s  %16s  %10s  %10s  %9s  %-8s  %8s\n", "iter", "chi2", "|g|inf", "|step|", "lambda",
           "accepted", "time (s)");
  s = rigid_problem_optimize(p, &opt, &sum, NULL, 0, progress, quiet ? NULL : (void *)p);
  if (s != RIGID_STATUS_OK) {
    rigid_problem_free(p);
    return fail("optimize", s);
  }
  printf("final chi2 %.10g after %d iterations (%s), %.3f s\n", 2.0 * sum.final_cost, sum.iterations,
         sum.stop >= 0 && sum.stop < 7 ? STOPS[sum.stop] : "?", sum.time_total);
  printf("time: symbolic %.3f s, linearize %.3f s, factorize %.3f s, evaluate %.3f s; %lu unknowns, "
         "%lu entries in the Cholesky factor\n",
         sum.time_symbolic, sum.time_linearize, sum.time_factorize, sum.time_evaluate,
         (unsigned long)sum.unknowns, (unsigned long)sum.factor_entries);
  if (out) {
    size_t need = 0;
    char *buf;
    FILE *f;
    s = rigid_problem_write(p, format, NULL, 0, &need);
    if (s != RIGID_STATUS_OK) return fail("write", s);
    buf = malloc(need + 1);
    if (!buf) return 1;
    s = rigid_problem_write(p, format, buf, need + 1, NULL);
    if (s != RIGID_STATUS_OK) return fail("write", s);
    f = fopen(out, "wb");
    if (!f || fwrite(buf, 1, need, f) != need || fclose(f) != 0) {
      perror(out);
      return 1;
    }
    free(buf);
    printf("wrote %s\n", out);
  }
  rigid_problem_free(p);
  return sum.stop == RIGID_STOP_SINGULAR ? 1 : 0;
}
