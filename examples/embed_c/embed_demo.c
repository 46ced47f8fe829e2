/* embed_demo.c: the generated pusher-slider functions called from a plain C program.
 *
 * Build:  make            (or: cc -std=c99 -I../../generated embed_demo.c ../../generated/pscg_model.c -lm)
 * Run:    ./embed_demo
 *
 * Evaluates the mode dynamics, the hybrid plant, the one-step linearisation and the
 * 35-step horizon linearisation at a few states and prints every input and output with
 * 17 significant digits, one line per array (column-major), in the form
 *     <in|out> <name> <rows>x<cols> v0 v1 ...
 * under a header line "== <function> #<case>".  tests/test_embed.py parses this output and
 * compares it with the Python runtime to 1e-12.
 *
 * Everything the generated code needs is passed in: inputs, outputs and the work arrays
 * (sizes from pscg.h).  Nothing is allocated here either: all arrays are automatic.
 */
#include <stdio.h>

#include "pscg.h"

/* Slider (Table 1 of Hogan & Rodriguez 2016): c = m_max / f_max for a uniform 9 x 9 cm
 * footprint, mu_p = 0.3, a = 0.09 m. */
static const double SLIDER[PSCG_NSLIDER] = {0.03443380724088957, 0.3, 0.09};
static const double EPS = 0.005; /* margin of the strict sliding inequalities, m/s */

#define NCASES 4
/* States [x m, y m, theta rad, p_y m] and inputs [v_n m/s, v_t m/s]: straight push,
 * a pushed corner with tangential motion, the paper's perturbation, sliding back. */
static const double XS[NCASES][PSCG_NX] = {
    {0.0, 0.0, 0.0, 0.0},
    {0.1, -0.02, 0.3, 0.015},
    {0.075, 0.01, 0.2617993877991494, 0.0},
    {0.2, 0.05, -0.4, -0.02},
};
static const double US[NCASES][PSCG_NU] = {
    {0.05, 0.0},
    {0.04, 0.03},
    {0.05, -0.01},
    {0.02, -0.06},
};

static void print_array(const char *kind, const char *name, int rows, int cols, const double *v) {
  int i;
  printf("%s %s %dx%d", kind, name, rows, cols);
  for (i = 0; i < rows * cols; ++i) printf(" %.17g", v[i]);
  printf("\n");
}

static int dynamics(int k) {
  const double *arg[PSCG_DYNAMICS_SZ_ARG];
  double *res[PSCG_DYNAMICS_SZ_RES];
  double w[PSCG_DYNAMICS_SZ_W]; /* pscg.h gives every size as at least 1 (valid C99) */
  double F[PSCG_NX * PSCG_NMODES], gamma[2];
  arg[0] = XS[k];
  arg[1] = US[k];
  arg[2] = SLIDER;
  res[0] = F;
  res[1] = gamma;
  if (pscg_dynamics(arg, res, NULL, w, 0)) return 1;
  printf("== pscg_dynamics #%d\n", k);
  print_array("in", "x", PSCG_NX, 1, XS[k]);
  print_array("in", "u", PSCG_NU, 1, US[k]);
  print_array("in", "slider", PSCG_NSLIDER, 1, SLIDER);
  print_array("out", "F", PSCG_NX, PSCG_NMODES, F);
  print_array("out", "gamma", 2, 1, gamma);
  return 0;
}

static int hybrid(int k) {
  const double *arg[PSCG_HYBRID_SZ_ARG];
  double *res[PSCG_HYBRID_SZ_RES];
  double w[PSCG_HYBRID_SZ_W];
  double xdot[PSCG_NX], mode;
  arg[0] = XS[k];
  arg[1] = US[k];
  arg[2] = SLIDER;
  res[0] = xdot;
  res[1] = &mode;
  if (pscg_hybrid(arg, res, NULL, w, 0)) return 1;
  printf("== pscg_hybrid #%d\n", k);
  print_array("in", "x", PSCG_NX, 1, XS[k]);
  print_array("in", "u", PSCG_NU, 1, US[k]);
  print_array("in", "slider", PSCG_NSLIDER, 1, SLIDER);
  print_array("out", "xdot", PSCG_NX, 1, xdot);
  print_array("out", "mode", 1, 1, &mode);
  return 0;
}

static int linearize(int k) {
  const double *arg[PSCG_LINEARIZE_SZ_ARG];
  double *res[PSCG_LINEARIZE_SZ_RES];
  double w[PSCG_LINEARIZE_SZ_W];
  double A[PSCG_NX * PSCG_NX * PSCG_NMODES], B[PSCG_NX * PSCG_NU * PSCG_NMODES];
  double F[PSCG_NX * PSCG_NMODES], E[PSCG_NCONE * PSCG_NX], D[PSCG_NCONE * PSCG_NU], G[PSCG_NCONE];
  arg[0] = XS[k];
  arg[1] = US[k];
  arg[2] = SLIDER;
  arg[3] = &EPS;
  res[0] = A;
  res[1] = B;
  res[2] = F;
  res[3] = E;
  res[4] = D;
  res[5] = G;
  if (pscg_linearize(arg, res, NULL, w, 0)) return 1;
  printf("== pscg_linearize #%d\n", k);
  print_array("in", "x", PSCG_NX, 1, XS[k]);
  print_array("in", "u", PSCG_NU, 1, US[k]);
  print_array("in", "slider", PSCG_NSLIDER, 1, SLIDER);
  print_array("in", "eps", 1, 1, &EPS);
  print_array("out", "A", PSCG_NX, PSCG_NX * PSCG_NMODES, A);
  print_array("out", "B", PSCG_NX, PSCG_NU * PSCG_NMODES, B);
  print_array("out", "F", PSCG_NX, PSCG_NMODES, F);
  print_array("out", "E", PSCG_NCONE, PSCG_NX, E);
  print_array("out", "D", PSCG_NCONE, PSCG_NU, D);
  print_array("out", "G", PSCG_NCONE, 1, G);
  return 0;
}

/* The horizon linearisation along a perturbed straight-line nominal: step n of every
 * output is the column block n (e.g. A columns 12n .. 12n+11). */
#define N PSCG_DEFAULT_HORIZON
static int linearize_horizon(void) {
  static const double h = 0.03, v = 0.05;
  const double *arg[PSCG_LINEARIZE_N35_SZ_ARG];
  double *res[PSCG_LINEARIZE_N35_SZ_RES];
  double w[PSCG_LINEARIZE_N35_SZ_W];
  double X[PSCG_NX * N], U[PSCG_NU * N];
  double A[PSCG_NX * PSCG_NX * PSCG_NMODES * N], B[PSCG_NX * PSCG_NU * PSCG_NMODES * N];
  double F[PSCG_NX * PSCG_NMODES * N], E[PSCG_NCONE * PSCG_NX * N], D[PSCG_NCONE * PSCG_NU * N];
  double G[PSCG_NCONE * N];
  int n;
  for (n = 0; n < N; ++n) {
    X[PSCG_NX * n + 0] = v * h * n;
    X[PSCG_NX * n + 1] = 0.01 * (1.0 - n / (double)N);
    X[PSCG_NX * n + 2] = 0.2 * (1.0 - n / (double)N);
    X[PSCG_NX * n + 3] = 0.001 * n;
    U[PSCG_NU * n + 0] = v;
    U[PSCG_NU * n + 1] = 0.002 * (n % 5) - 0.004;
  }
  arg[0] = X;
  arg[1] = U;
  arg[2] = SLIDER;
  arg[3] = &EPS;
  res[0] = A;
  res[1] = B;
  res[2] = F;
  res[3] = E;
  res[4] = D;
  res[5] = G;
  if (pscg_linearize_n35(arg, res, NULL, w, 0)) return 1;
  printf("== pscg_linearize_n35 #0\n");
  print_array("in", "x", PSCG_NX, N, X);
  print_array("in", "u", PSCG_NU, N, U);
  print_array("in", "slider", PSCG_NSLIDER, 1, SLIDER);
  print_array("in", "eps", 1, 1, &EPS);
  print_array("out", "A", PSCG_NX, PSCG_NX * PSCG_NMODES * N, A);
  print_array("out", "B", PSCG_NX, PSCG_NU * PSCG_NMODES * N, B);
  print_array("out", "F", PSCG_NX, PSCG_NMODES * N, F);
  print_array("out", "E", PSCG_NCONE, PSCG_NX * N, E);
  print_array("out", "D", PSCG_NCONE, PSCG_NU * N, D);
  print_array("out", "G", PSCG_NCONE, N, G);
  return 0;
}

int main(void) {
  int k;
  for (k = 0; k < NCASES; ++k) {
    if (dynamics(k) || hybrid(k) || linearize(k)) {
      fprintf(stderr, "embed_demo: a generated function returned an error (case %d)\n", k);
      return 1;
    }
  }
  if (linearize_horizon()) {
    fprintf(stderr, "embed_demo: pscg_linearize_n35 returned an error\n");
    return 1;
  }
  return 0;
}
