/* pscg_fom_harness.c: the C controller without Python.
 *
 *   pscg_fom_harness [--threads T] replay FILE [REPEATS]
 *       Replays the ticks of FILE (written by pushslider_cg.ccontroller.write_ticks) through
 *       one controller, prints one result line per tick, then replays them REPEATS times
 *       more (each from pscg_fom_init) and prints the tick time (median, p99, max).
 *   pscg_fom_harness [--threads T] line [DURATION]
 *       The paper's straight-line experiment entirely in C: the hybrid plant (pscg_hybrid,
 *       RK4, 10 sub-steps per tick) pushed at 0.05 m/s, perturbed by [0, 0.01 m, 15 deg, 0]
 *       when x reaches 0.075 m; prints one line per tick and a summary.
 *
 * --threads T: the controller's n_threads (default 1: serial; 2..PSCG_FOM_NFAM: the families
 * solved in parallel by a pool of T - 1 worker threads and the main thread).  The
 * controller is released with pscg_fom_free before exit (the workers joined).
 *
 * FILE format (text): "pscg_fom_ticks N NTICKS", then "settings h v_n_min v_n_max v_t_max
 * p_y_max epsilon c mu_p a", then one line per tick: x0 (4), Xs (4 (N+1), column-major),
 * Us (2 N, column-major).
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pscg_fom.h"
#include "pscg_fom_bench.h"

#define N PSCG_FOM_N
#define NXS (PSCG_NX * (N + 1))
#define NUS (PSCG_NU * N)

static pscg_fom ctrl; /* the controller's memory: static, as on a microcontroller */
static int n_threads = 1;

static void print_result(long k, const pscg_fom_result *r) {
  int f;
  printf("tick %ld family %d fallback %d u %.17g %.17g cost", k, r->family, r->fallback, r->u[0], r->u[1]);
  for (f = 0; f < PSCG_FOM_NFAM; ++f) printf(" %.17g", r->cost[f]);
  printf(" status");
  for (f = 0; f < PSCG_FOM_NFAM; ++f) printf(" %d", r->status[f]);
  printf(" iter");
  for (f = 0; f < PSCG_FOM_NFAM; ++f) printf(" %d", r->iterations[f]);
  printf(" polish");
  for (f = 0; f < PSCG_FOM_NFAM; ++f) printf(" %d", r->polish[f]);
  printf("\n");
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static int read_doubles(FILE *fp, double *v, int n) {
  int i;
  for (i = 0; i < n; ++i)
    if (fscanf(fp, "%lf", &v[i]) != 1) return 0;
  return 1;
}

static int replay(const char *path, int repeats) {
  FILE *fp = fopen(path, "r");
  pscg_fom_settings s;
  pscg_fom_result *res = NULL;
  double *x0s = NULL, *Xss = NULL, *Uss = NULL, *times = NULL;
  double st[9];
  int n_file, nticks, k, err, rc = 1;
  if (!fp) {
    fprintf(stderr, "cannot open %s\n", path);
    return 2;
  }
  if (fscanf(fp, " pscg_fom_ticks %d %d", &n_file, &nticks) != 2 || n_file != N || nticks < 0) {
    fprintf(stderr, "%s: expected 'pscg_fom_ticks %d NTICKS'\n", path, N);
    goto done;
  }
  if (fscanf(fp, " settings") != 0 || !read_doubles(fp, st, 9)) {
    fprintf(stderr, "%s: bad settings line\n", path);
    goto done;
  }
  pscg_fom_default_settings(&s); /* every field, then what the file sets */
  s.h = st[0];
  s.v_n_min = st[1];
  s.v_n_max = st[2];
  s.v_t_max = st[3];
  s.p_y_max = st[4];
  s.epsilon = st[5];
  s.slider[0] = st[6];
  s.slider[1] = st[7];
  s.slider[2] = st[8];
  s.n_threads = n_threads;
  x0s = (double *)malloc(sizeof(double) * PSCG_NX * (size_t)(nticks + 1));
  Xss = (double *)malloc(sizeof(double) * NXS * (size_t)(nticks + 1));
  Uss = (double *)malloc(sizeof(double) * NUS * (size_t)(nticks + 1));
  res = (pscg_fom_result *)malloc(sizeof(pscg_fom_result) * (size_t)(nticks + 1));
  times = (double *)malloc(sizeof(double) * (size_t)(nticks * repeats + 1));
  if (!x0s || !Xss || !Uss || !res || !times) goto done;
  for (k = 0; k < nticks; ++k) {
    if (!read_doubles(fp, x0s + PSCG_NX * k, PSCG_NX) || !read_doubles(fp, Xss + NXS * k, NXS) ||
        !read_doubles(fp, Uss + NUS * k, NUS)) {
      fprintf(stderr, "%s: tick %d is incomplete\n", path, k);
      goto done;
    }
  }
  err = pscg_fom_time_ticks(&ctrl, &s, nticks, x0s, Xss, Uss, 1, NULL, res);
  if (err != PSCG_FOM_OK) {
    fprintf(stderr, "pscg_fom error %d\n", err);
    goto done;
  }
  for (k = 0; k < nticks; ++k) print_result(k, &res[k]);
  printf("threads %d worker_solves %ld of %ld\n", n_threads, ctrl.worker_solves, (long)PSCG_FOM_NFAM * ctrl.ticks);
  if (repeats > 0 && nticks > 0) {
    err = pscg_fom_time_ticks(&ctrl, &s, nticks, x0s, Xss, Uss, repeats, times, NULL);
    if (err != PSCG_FOM_OK) {
      fprintf(stderr, "pscg_fom error %d\n", err);
      goto done;
    }
    qsort(times, (size_t)(nticks * repeats), sizeof(double), cmp_double);
    {
      int total = nticks * repeats;
      int i99 = (int)ceil(0.99 * total) - 1;
      printf("timing ticks %d repeats %d median_us %.3f p99_us %.3f max_us %.3f\n", nticks, repeats,
             1e6 * (total % 2 ? times[total / 2] : 0.5 * (times[total / 2 - 1] + times[total / 2])),
             1e6 * times[i99 < 0 ? 0 : i99], 1e6 * times[total - 1]);
    }
  }
  rc = 0;
done:
  fclose(fp);
  free(x0s);
  free(Xss);
  free(Uss);
  free(res);
  free(times);
  return rc;
}

/* ---------------------------------------------------------------- the C closed loop */
static void plant_xdot(const double *x, const double *u, const double *slider, double *xdot, double *mode) {
  const double *arg[PSCG_HYBRID_SZ_ARG];
  double *res[PSCG_HYBRID_SZ_RES];
  double w[PSCG_HYBRID_SZ_W + 1];
  arg[0] = x;
  arg[1] = u;
  arg[2] = slider;
  res[0] = xdot;
  res[1] = mode;
  pscg_hybrid(arg, res, NULL, w, 0);
}

/* RK4 over h in `sub` steps (plant.py Plant.step); returns 1 when |p_y| left the face. */
static int plant_step(double *x, const double *u, const double *slider, double b, double h, int sub) {
  double k1[4], k2[4], k3[4], k4[4], t[4], mode, dt = h / sub;
  int s, i;
  for (s = 0; s < sub; ++s) {
    plant_xdot(x, u, slider, k1, &mode);
    for (i = 0; i < 4; ++i) t[i] = x[i] + 0.5 * dt * k1[i];
    plant_xdot(t, u, slider, k2, &mode);
    for (i = 0; i < 4; ++i) t[i] = x[i] + 0.5 * dt * k2[i];
    plant_xdot(t, u, slider, k3, &mode);
    for (i = 0; i < 4; ++i) t[i] = x[i] + dt * k3[i];
    plant_xdot(t, u, slider, k4, &mode);
    for (i = 0; i < 4; ++i) x[i] = x[i] + dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    if (fabs(x[3]) > 0.5 * b) return 1;
  }
  return 0;
}

static int line(double duration) {
  const double v = 0.05, b = 0.09, perturb_at = 0.075;
  const double delta[4] = {0.0, 0.01, 15.0 * 3.14159265358979323846 / 180.0, 0.0};
  double x[4] = {0, 0, 0, 0}, Xs[NXS], Us[NUS], perturbed_at = -1;
  pscg_fom_settings s;
  pscg_fom_result r;
  int k, n, i, err, ticks, lost = 0;
  pscg_fom_default_settings(&s);
  s.n_threads = n_threads;
  if ((err = pscg_fom_init(&ctrl, &s)) != PSCG_FOM_OK) {
    fprintf(stderr, "pscg_fom_init: %d\n", err);
    return 1;
  }
  ticks = (int)floor(duration / s.h + 0.5);
  for (k = 0; k < ticks; ++k) {
    double t = k * s.h;
    if (perturbed_at < 0 && x[0] >= perturb_at) {
      for (i = 0; i < 4; ++i) x[i] += delta[i];
      perturbed_at = t;
      printf("event perturbation t %.17g\n", t);
    }
    for (n = 0; n <= N; ++n) { /* nominal: x* = [v t, 0, 0, 0], u* = [v, 0] */
      Xs[4 * n + 0] = v * (t + s.h * n);
      Xs[4 * n + 1] = Xs[4 * n + 2] = Xs[4 * n + 3] = 0.0;
      if (n < N) {
        Us[2 * n] = v;
        Us[2 * n + 1] = 0.0;
      }
    }
    if ((err = pscg_fom_tick(&ctrl, x, Xs, Us, &r)) != PSCG_FOM_OK) {
      fprintf(stderr, "pscg_fom_tick: %d\n", err);
      return 1;
    }
    printf("step %d t %.17g x %.17g %.17g %.17g %.17g u %.17g %.17g family %d\n", k, t, x[0], x[1], x[2], x[3], r.u[0],
           r.u[1], r.family);
    if (plant_step(x, r.u, s.slider, b, s.h, 10)) {
      lost = 1;
      ticks = k + 1;
      break;
    }
  }
  printf("final t %.17g x %.17g %.17g %.17g %.17g perturbed_at %.17g contact_lost %d fallbacks %ld threads %d "
         "worker_solves %ld\n",
         ticks * s.h, x[0], x[1], x[2], x[3], perturbed_at, lost, ctrl.fallbacks, n_threads, ctrl.worker_solves);
  return 0;
}

int main(int argc, char **argv) {
  int rc = 2;
  if (argc >= 3 && strcmp(argv[1], "--threads") == 0) {
    n_threads = atoi(argv[2]);
    argc -= 2;
    argv += 2;
  }
  if (argc >= 3 && strcmp(argv[1], "replay") == 0) rc = replay(argv[2], argc > 3 ? atoi(argv[3]) : 0);
  else if (argc >= 2 && strcmp(argv[1], "line") == 0) rc = line(argc > 2 ? atof(argv[2]) : 6.0);
  else fprintf(stderr, "usage: pscg_fom_harness [--threads T] replay FILE [REPEATS] | line [DURATION]\n");
  pscg_fom_free(&ctrl); /* joins the worker threads (PSCG_FOM_EOWNER when never initialised: harmless) */
  return rc;
}
