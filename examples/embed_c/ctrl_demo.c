/* ctrl_demo.c: your own program linked against the C Family-of-Modes controller.
 *
 * Build (docs/embedding.md, "Linking your program"):
 *   D=$(python -m pushslider_cg.build --path controller)
 *   cc -std=c99 -O2 -I"$D" ctrl_demo.c -L"$D" -lpscg_fom -Wl,-rpath,"$D" -pthread -lm
 * Run:    ./a.out [ticks]
 *
 * The paper's straight-line task: the nominal pushes along x at 0.05 m/s; the slider starts
 * off it by the paper's perturbation (y = 1 cm, theta = 15 deg).  Every h seconds the
 * controller (pscg_fom_tick) computes the input, and the plant, the model's hybrid dynamics
 * (pscg_hybrid, exported by the same library), integrates it with RK4 sub-steps.  Prints
 * the first tick (state, input, family) and the final state, 17 digits, one line each:
 *     first x0 x1 x2 x3 u0 u1 family
 *     hybrid xd0 xd1 xd2 xd3 mode        (pscg_hybrid at the first state and input)
 *     final x0 x1 x2 x3 ticks fallbacks
 * tests/test_packaging.py builds it outside the build folder, checks the first input
 * against the Python controller and the final state against the task's success rule.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "pscg_fom.h"

#define V_NOMINAL 0.05 /* m/s */
#define SUBSTEPS 10    /* RK4 sub-steps of the plant per control period */

static pscg_fom ctrl; /* caller-owned (about 475 kB): static, never allocated per tick */

static void xdot(const double *x, const double *u, const double *slider, double *out, double *mode) {
  const double *arg[PSCG_HYBRID_SZ_ARG];
  double *res[PSCG_HYBRID_SZ_RES];
  double w[PSCG_HYBRID_SZ_W]; /* at least 1 (pscg.h): valid C99 */
  arg[0] = x;
  arg[1] = u;
  arg[2] = slider;
  res[0] = out;
  res[1] = mode;
  if (pscg_hybrid(arg, res, NULL, w, 0) != 0) {
    fprintf(stderr, "pscg_hybrid failed\n");
    exit(1);
  }
}

/* One control period of the plant: RK4 on the hybrid dynamics, the input held. */
static void plant_step(double *x, const double *u, const double *slider, double h) {
  double k[4][PSCG_NX], xt[PSCG_NX], mode, dt = h / SUBSTEPS;
  int s, i, j;
  for (s = 0; s < SUBSTEPS; ++s) {
    for (j = 0; j < 4; ++j) {
      double c = j == 0 ? 0.0 : (j == 3 ? dt : 0.5 * dt);
      for (i = 0; i < PSCG_NX; ++i) xt[i] = x[i] + (j == 0 ? 0.0 : c * k[j - 1][i]);
      xdot(xt, u, slider, k[j], &mode);
    }
    for (i = 0; i < PSCG_NX; ++i) x[i] += dt / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
  }
}

int main(int argc, char **argv) {
  static double Xs[PSCG_NX * (PSCG_FOM_N + 1)], Us[PSCG_NU * PSCG_FOM_N];
  double x[PSCG_NX] = {0.0, 0.01, 15.0 * 3.14159265358979323846 / 180.0, 0.0}; /* m, m, rad, m */
  int ticks = argc > 1 ? atoi(argv[1]) : 200, t, n, rc;
  pscg_fom_settings s;
  pscg_fom_result r;

  pscg_fom_default_settings(&s); /* h = 0.03 s, the paper's bounds and slider */
  if ((rc = pscg_fom_init(&ctrl, &s)) != PSCG_FOM_OK) {
    fprintf(stderr, "pscg_fom_init: %d\n", rc);
    return 1;
  }
  for (t = 0; t < ticks; ++t) {
    for (n = 0; n <= PSCG_FOM_N; ++n) { /* the nominal from now on: x = v (t + n) h, at rest otherwise */
      Xs[PSCG_NX * n] = V_NOMINAL * (t + n) * s.h;
      Xs[PSCG_NX * n + 1] = Xs[PSCG_NX * n + 2] = Xs[PSCG_NX * n + 3] = 0.0;
      if (n < PSCG_FOM_N) {
        Us[PSCG_NU * n] = V_NOMINAL;
        Us[PSCG_NU * n + 1] = 0.0;
      }
    }
    if ((rc = pscg_fom_tick(&ctrl, x, Xs, Us, &r)) != PSCG_FOM_OK) {
      fprintf(stderr, "pscg_fom_tick: %d at tick %d\n", rc, t);
      return 1;
    }
    if (t == 0) {
      double xd[PSCG_NX], mode;
      xdot(x, r.u, s.slider, xd, &mode);
      printf("first %.17g %.17g %.17g %.17g %.17g %.17g %s\n", x[0], x[1], x[2], x[3], r.u[0], r.u[1],
             r.family >= 0 ? pscg_fom_family_name(r.family) : "fallback");
      printf("hybrid %.17g %.17g %.17g %.17g %.0f\n", xd[0], xd[1], xd[2], xd[3], mode);
    }
    plant_step(x, r.u, s.slider, s.h);
  }
  printf("final %.17g %.17g %.17g %.17g %d %ld\n", x[0], x[1], x[2], x[3], ticks, ctrl.fallbacks);
  pscg_fom_free(&ctrl);
  return 0;
}
