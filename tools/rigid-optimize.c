/* rigid-optimize: optimizes a g2o or TORO 3D pose graph, or a BAL bundle
 * adjustment problem, over rigid's C ABI (tutorial §10) and prints the cost
 * before and after, the iterations and where the time went, with a progress
 * line per iteration. `--help` lists
 * the options; docs/solver.md says what each does.
 *
 * Exit status: 0 when a convergence rule stopped the solve; 3 when it
 * stopped without converging (max iterations, unless
 * --accept-max-iterations; a Gauss–Newton step that raised the cost; a
 * singular system); 1 on a bad file or a failed call; 2 on bad usage. */
#define _POSIX_C_SOURCE 200809L
#include <rigid.h>

#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char USAGE[] =
    "usage: rigid-optimize IN [-o OUT] [options]\n"
    "\n"
    "Optimizes the 3D pose graph IN (g2o VERTEX_SE3:QUAT/EDGE_SE3:QUAT/FIX, or TORO\n"
    "VERTEX3/EDGE3) over the relative-pose residuals log(Z^-1 Xi^-1 Xj), or the\n"
    "bundle adjustment problem IN (BAL: Bundler cameras, points, pixels) over its\n"
    "reprojection errors, and writes the result to OUT.\n"
    "\n"
    "  -o, --output OUT          write the optimized graph to OUT\n"
    "  -f, --format F            g2o | toro | toro-rotation-first | bal (default: from\n"
    "                            IN's extension, .g2o is g2o, .bal is bal, else toro)\n"
    "      --output-format F     the format of OUT (default: IN's)\n"
    "  -I, --information C       what a g2o file's rotation information is for:\n"
    "                              log  the rotation's log, as GTSAM, Ceres's\n"
    "                                   pose_graph_3d and SE-Sync read the public\n"
    "                                   benchmarks (default)\n"
    "                              g2o  g2o's own error [t; q_v], q_v ~ w/2 (files\n"
    "                                   written by g2o): read as S*Info*S,\n"
    "                                   S = diag(1,1,1,1/2,1/2,1/2)\n"
    "  -s, --solver M            dogleg (Powell's, default) | lm (Levenberg-Marquardt)\n"
    "                            | gn (Gauss-Newton)\n"
    "      --damping D           lm's: marquardt (lambda*diag(H), default) | identity\n"
    "      --eliminate E         auto (the points by the Schur complement when they are\n"
    "                            half the unknowns or more, default) | none | points\n"
    "      --reduced R           the reduced system of the Schur complement by\n"
    "                            cholesky (its factor, default) | cg (conjugate\n"
    "                            gradients, for systems too large to factor)\n"
    "  -j, --threads N           linearize and assemble the Schur complement on N\n"
    "                            threads, 1 to 64 (default 1)\n"
    "      --init I              auto (chordal unless the file's poses already fit:\n"
    "                            chi2 within its 99% quantile; default) | chordal\n"
    "                            (rotations by the chordal relaxation, then\n"
    "                            translations) | none (the file's poses)\n"
    "      --increment S         right (x <- x*exp(e), default) | left\n"
    "      --robust K            none (default) | huber | cauchy\n"
    "      --robust-width W      the kernel's width on the Mahalanobis norm (default 0:\n"
    "                            sqrt of chi2's 95% quantile for the residual's rows)\n"
    "  -n, --max-iterations N    at most N iterations (100)\n"
    "      --gradient-tolerance T  stop when |g|inf <= T (1e-10)\n"
    "      --cost-tolerance T    stop when a step lowers the cost by <= T*cost (2e-7)\n"
    "      --step-tolerance T    stop when |step| <= T*(|x| + T) (1e-12)\n"
    "      --accept-max-iterations  exit 0 when the iterations run out\n"
    "  -q, --quiet               no line per iteration\n"
    "  -h, --help                this text\n"
    "  -V, --version             rigid's version\n"
    "\n"
    "For a pose graph the costs printed are chi2 = sum r'Info r (2x the cost); for\n"
    "BAL the cost 1/2 sum |r|^2 in pixels^2, as BAL and Ceres report it.\n"
    "\n"
    "Exit status: 0 converged, 3 stopped without converging, 1 bad file or\n"
    "failed call, 2 bad usage.\n";

static int usage(const char *why, const char *what) {
  fprintf(stderr, "rigid-optimize: %s%s%s\nusage: rigid-optimize IN [-o OUT] [options]; see --help\n", why,
          what ? ": " : "", what ? what : "");
  return 2;
}

static int fail(const char *what, rigid_status s) {
  fprintf(stderr, "rigid-optimize: %s: %s\n", what, rigid_status_str(s));
  return 1;
}

/* A finite double >= 0, all of `text` (every number option's range). */
static int parse_nonnegative(const char *text, double *out) {
  char *end = NULL;
  errno = 0;
  *out = strtod(text, &end);
  return end != text && *end == '\0' && errno == 0 && *out - *out == 0.0 && *out >= 0;
}

/* An int in [0, INT_MAX], all of `text`. */
static int parse_count(const char *text, int *out) {
  char *end = NULL;
  long v;
  errno = 0;
  v = strtol(text, &end, 10);
  if (end == text || *end != '\0' || errno != 0 || v < 0 || v > INT_MAX) return 0;
  *out = (int)v;
  return 1;
}

/* The index of `value` in the NULL-terminated `names`, or -1. */
static int pick(const char *value, const char *const *names) {
  int k;
  for (k = 0; names[k]; k++)
    if (!strcmp(value, names[k])) return k;
  return -1;
}

/* The RIGID_FORMAT_* of a --format name, g2o's with its information convention. */
static int format_code(const char *fmt, const char *info) {
  if (!strcmp(fmt, "g2o")) return strcmp(info, "g2o") ? RIGID_FORMAT_G2O_LOG : RIGID_FORMAT_G2O;
  if (!strcmp(fmt, "bal")) return RIGID_FORMAT_BAL;
  return strcmp(fmt, "toro") ? RIGID_FORMAT_TORO_ROTATION_FIRST : RIGID_FORMAT_TORO;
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

/* The printed multiple of the cost F: 2 (chi2) for a pose graph, 1 for BAL. */
static double g_scale = 2.0;

static int progress(const rigid_solver_iteration *it, void *user) {
  if (user)
    printf("%5d  %18.12g  %10.3e  %10.3e  %9.2e  %-8s  %8.3f\n", it->index + 1, g_scale * it->cost,
           it->gradient_norm, it->step_norm, it->damping, it->accepted ? "yes" : "no", it->seconds);
  return 0;
}

static const char *const STOPS[] = {"gradient tolerance",
                                    "step tolerance",
                                    "cost tolerance",
                                    "max iterations: not converged",
                                    "nothing to do",
                                    "singular normal equations: not converged",
                                    "interrupted",
                                    "a Gauss-Newton step raised the cost: not converged"};

enum { OPT_OUTFMT = 256, OPT_DAMPING, OPT_ELIMINATE, OPT_INIT, OPT_INCREMENT, OPT_ROBUST, OPT_WIDTH, OPT_GTOL, OPT_CTOL, OPT_STOL, OPT_ACCEPT, OPT_REDUCED };

int main(int argc, char **argv) {
  static const struct option LONG[] = {{"output", required_argument, NULL, 'o'},
                                       {"format", required_argument, NULL, 'f'},
                                       {"output-format", required_argument, NULL, OPT_OUTFMT},
                                       {"information", required_argument, NULL, 'I'},
                                       {"solver", required_argument, NULL, 's'},
                                       {"damping", required_argument, NULL, OPT_DAMPING},
                                       {"eliminate", required_argument, NULL, OPT_ELIMINATE},
                                       {"threads", required_argument, NULL, 'j'},
                                       {"reduced", required_argument, NULL, OPT_REDUCED},
                                       {"init", required_argument, NULL, OPT_INIT},
                                       {"increment", required_argument, NULL, OPT_INCREMENT},
                                       {"robust", required_argument, NULL, OPT_ROBUST},
                                       {"robust-width", required_argument, NULL, OPT_WIDTH},
                                       {"max-iterations", required_argument, NULL, 'n'},
                                       {"gradient-tolerance", required_argument, NULL, OPT_GTOL},
                                       {"cost-tolerance", required_argument, NULL, OPT_CTOL},
                                       {"step-tolerance", required_argument, NULL, OPT_STOL},
                                       {"accept-max-iterations", no_argument, NULL, OPT_ACCEPT},
                                       {"quiet", no_argument, NULL, 'q'},
                                       {"help", no_argument, NULL, 'h'},
                                       {"version", no_argument, NULL, 'V'},
                                       {NULL, 0, NULL, 0}};
  static const char *const FORMATS[] = {"g2o", "toro", "toro-rotation-first", "bal", NULL};
  static const char *const ELIMINATIONS[] = {"auto", "none", "points", NULL};
  static const char *const REDUCEDS[] = {"cholesky", "cg", NULL};
  static const char *const INFOS[] = {"log", "g2o", NULL};
  static const char *const SOLVERS[] = {"lm", "gn", "dogleg", NULL};
  static const char *const DAMPINGS[] = {"marquardt", "identity", NULL};
  static const char *const INITS[] = {"none", "chordal", "auto", NULL};
  static const char *const INCREMENTS[] = {"left", "right", NULL};
  static const char *const ROBUSTS[] = {"none", "huber", "cauchy", NULL};
  const char *in = NULL, *out = NULL, *fmt = NULL, *out_fmt = NULL, *info = "log";
  int quiet = 0, accept_max = 0, format, out_format, c, v, converged, any_fixed = 0;
  rigid_solver_options opt;
  rigid_solver_summary sum;
  rigid_read_error err;
  rigid_problem *p = NULL;
  rigid_status s;
  size_t len = 0, nvars = 0, nfactors = 0, k;
  char *text;
  double f0;

  if (rigid_solver_options_default(&opt) != RIGID_STATUS_OK) return 1;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":o:f:I:s:n:j:qhV", LONG, NULL)) != -1) {
    switch (c) {
      case 'o': out = optarg; break;
      case 'f':
        if (pick(optarg, FORMATS) < 0) return usage("--format is g2o, toro, toro-rotation-first or bal", optarg);
        fmt = optarg;
        break;
      case OPT_OUTFMT:
        if (pick(optarg, FORMATS) < 0)
          return usage("--output-format is g2o, toro, toro-rotation-first or bal", optarg);
        out_fmt = optarg;
        break;
      case 'I':
        if (pick(optarg, INFOS) < 0) return usage("--information is log or g2o", optarg);
        info = optarg;
        break;
      case 's':
        if ((v = pick(optarg, SOLVERS)) < 0) return usage("--solver is lm, gn or dogleg", optarg);
        opt.method = v == 0 ? RIGID_SOLVER_LM : v == 1 ? RIGID_SOLVER_GN : RIGID_SOLVER_DOGLEG;
        break;
      case OPT_DAMPING:
        if ((v = pick(optarg, DAMPINGS)) < 0) return usage("--damping is marquardt or identity", optarg);
        opt.damping = v ? RIGID_DAMPING_IDENTITY : RIGID_DAMPING_MARQUARDT;
        break;
      case OPT_ELIMINATE:
        if ((v = pick(optarg, ELIMINATIONS)) < 0) return usage("--eliminate is auto, none or points", optarg);
        opt.elimination = v == 0 ? RIGID_ELIMINATE_AUTO : v == 1 ? RIGID_ELIMINATE_NONE : RIGID_ELIMINATE_POINTS;
        break;
      case OPT_INIT:
        if ((v = pick(optarg, INITS)) < 0) return usage("--init is auto, chordal or none", optarg);
        opt.initialization = v == 2 ? RIGID_INITIALIZE_AUTO : v ? RIGID_INITIALIZE_CHORDAL : RIGID_INITIALIZE_NONE;
        break;
      case OPT_INCREMENT:
        if ((v = pick(optarg, INCREMENTS)) < 0) return usage("--increment is right or left", optarg);
        opt.increment = v ? RIGID_INCREMENT_RIGHT : RIGID_INCREMENT_LEFT;
        break;
      case OPT_ROBUST:
        if ((v = pick(optarg, ROBUSTS)) < 0) return usage("--robust is none, huber or cauchy", optarg);
        opt.robust = v == 0 ? RIGID_ROBUST_NONE : v == 1 ? RIGID_ROBUST_HUBER : RIGID_ROBUST_CAUCHY;
        break;
      case OPT_WIDTH:
        if (!parse_nonnegative(optarg, &opt.robust_width)) return usage("--robust-width is a number >= 0", optarg);
        break;
      case OPT_REDUCED:
        if ((v = pick(optarg, REDUCEDS)) < 0) return usage("--reduced is cholesky or cg", optarg);
        opt.reduced_solver = v == 0 ? RIGID_REDUCED_CHOLESKY : RIGID_REDUCED_CG;
        break;
      case 'j':
        if (!parse_count(optarg, &v) || v < 1 || v > 64) return usage("--threads is 1 to 64", optarg);
        opt.threads = (size_t)v;
        break;
      case 'n':
        if (!parse_count(optarg, &opt.max_iterations)) return usage("--max-iterations is a count", optarg);
        break;
      case OPT_GTOL:
        if (!parse_nonnegative(optarg, &opt.gradient_tolerance)) return usage("--gradient-tolerance is a number >= 0", optarg);
        break;
      case OPT_CTOL:
        if (!parse_nonnegative(optarg, &opt.cost_tolerance)) return usage("--cost-tolerance is a number >= 0", optarg);
        break;
      case OPT_STOL:
        if (!parse_nonnegative(optarg, &opt.step_tolerance)) return usage("--step-tolerance is a number >= 0", optarg);
        break;
      case OPT_ACCEPT: accept_max = 1; break;
      case 'q': quiet = 1; break;
      case 'h': fputs(USAGE, stdout); return 0;
      case 'V': printf("rigid-optimize %s\n", rigid_version()); return 0;
      case ':': return usage("an option without its value", argv[optind - 1]);
      default: return usage("unknown option", argv[optind - 1]);
    }
  }
  for (; optind < argc; optind++) {
    if (in) return usage("more than one input file", argv[optind]);
    in = argv[optind];
  }
  if (!in) return usage("no input file", NULL);
  if (!fmt) {
    size_t n = strlen(in);
    fmt = n >= 4 && !strcmp(in + n - 4, ".g2o") ? "g2o" : n >= 4 && !strcmp(in + n - 4, ".bal") ? "bal" : "toro";
  }
  format = format_code(fmt, info);
  out_format = format_code(out_fmt ? out_fmt : fmt, info);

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
  for (k = 0; k < nvars && !any_fixed; k++)
    if (rigid_problem_variable(p, k, NULL, &any_fixed, NULL) != RIGID_STATUS_OK) return 1;
  if (format == RIGID_FORMAT_BAL) {
    size_t cameras = 0;
    int kind = 0;
    for (k = 0; k < nvars; k++) {
      if (rigid_problem_variable(p, k, &kind, NULL, NULL) != RIGID_STATUS_OK) return 1;
      cameras += kind == RIGID_VARIABLE_POSE;
    }
    g_scale = 1.0;
    printf("%s: %lu cameras, %lu points, %lu observations (bal; camera 0 fixed)\n", in, (unsigned long)cameras,
           (unsigned long)(nvars - 2 * cameras), (unsigned long)nfactors);
  } else
    printf("%s: %lu poses, %lu edges (%s", in, (unsigned long)nvars, (unsigned long)nfactors, fmt);
  if (format == RIGID_FORMAT_G2O_LOG) printf(", information on the rotation's log");
  if (format == RIGID_FORMAT_G2O) printf(", information on g2o's [t; q_v]");
  if (format != RIGID_FORMAT_BAL) printf(")\n");
  if (!any_fixed && nvars > 0) {
    uint64_t id = 0;
    if (rigid_problem_variable(p, 0, NULL, NULL, &id) != RIGID_STATUS_OK ||
        rigid_problem_set_fixed(p, 0, 1) != RIGID_STATUS_OK)
      return 1;
    printf("the file fixes no vertex: vertex %llu fixed\n", (unsigned long long)id);
  }
  s = rigid_problem_cost(p, &opt, &f0);
  if (s != RIGID_STATUS_OK) return fail("cost", s);
  /* With a kernel the objective is the robust cost 2F = sum rho(r'Info r), not a chi². */
  const char *name = opt.robust != RIGID_ROBUST_NONE ? "robust cost" : g_scale == 1.0 ? "cost" : "chi2";
  printf("initial %s %.12g\n", name, g_scale * f0);
  if (!quiet)
    printf("%5s  %18s  %10s  %10s  %9s  %-8s  %8s\n", "iter", name, "|g|inf", "|step|", "lambda", "accepted",
           "time (s)");
  s = rigid_problem_optimize(p, &opt, &sum, NULL, 0, progress, quiet ? NULL : (void *)p);
  if (s == RIGID_STATUS_UNCONSTRAINED) {
    size_t bad = 0;
    uint64_t id = 0;
    if (rigid_problem_unconstrained(p, &bad) == RIGID_STATUS_OK &&
        rigid_problem_variable(p, bad, NULL, NULL, &id) == RIGID_STATUS_OK)
      fprintf(stderr, "rigid-optimize: vertex %llu is not held: its part of the graph has no FIX vertex\n",
              (unsigned long long)id);
  }
  if (s != RIGID_STATUS_OK) {
    rigid_problem_free(p);
    return fail("optimize", s);
  }
  if (sum.initialization == RIGID_INITIALIZE_CHORDAL)
    printf("chordal initialization: %s %.12g, %.3f s\n", name, g_scale * sum.start_cost, sum.time_initialize);
  else if (sum.start_fit)
    printf("no chordal initialization: the file's poses fit (chi2 within its 99%% quantile)\n");
  else if (opt.initialization != RIGID_INITIALIZE_NONE && format != RIGID_FORMAT_BAL)
    printf("no chordal initialization: the relaxation is singular; started from the file's poses\n");
  printf("final %s %.12g after %d iterations, %d accepted (%s), %.3f s%s\n", name, g_scale * sum.final_cost,
         sum.iterations, sum.accepted, sum.stop >= 0 && sum.stop < 8 ? STOPS[sum.stop] : "?", sum.time_total,
         format == RIGID_FORMAT_G2O_LOG ? "; information on the rotation's log"
         : format == RIGID_FORMAT_G2O   ? "; information on g2o's [t; q_v]"
                                        : "");
  if (sum.rank_deficient && format == RIGID_FORMAT_BAL)
    printf("note: the normal equations are singular along the scene's scale, which no pixel informs (damped)\n");
  else if (sum.rank_deficient)
    printf("warning: the normal equations are singular (directions no edge informs stay where they started)\n");
  printf("time: initialize %.3f s, symbolic %.3f s, linearize %.3f s, factorize %.3f s, evaluate %.3f s; "
         "%lu unknowns, %lu factorizations, %lu entries in the Cholesky factor\n",
         sum.time_initialize, sum.time_symbolic, sum.time_linearize, sum.time_factorize, sum.time_evaluate,
         (unsigned long)sum.unknowns, (unsigned long)sum.factorizations, (unsigned long)sum.factor_entries);
  if (out) {
    size_t need = 0;
    char *buf;
    FILE *f;
    s = rigid_problem_write(p, out_format, NULL, 0, &need);
    if (s != RIGID_STATUS_OK) return fail("write", s);
    buf = malloc(need + 1);
    if (!buf) return 1;
    s = rigid_problem_write(p, out_format, buf, need + 1, NULL);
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
  converged = sum.stop == RIGID_STOP_GRADIENT || sum.stop == RIGID_STOP_STEP || sum.stop == RIGID_STOP_COST ||
              sum.stop == RIGID_STOP_NOTHING_TO_DO || sum.stop == RIGID_STOP_INTERRUPTED ||
              (accept_max && sum.stop == RIGID_STOP_MAX_ITERATIONS);
  return converged ? 0 : 3;
}
