/* embed_threads.c: the generated functions evaluated from several threads at once.
 *
 * Build:  make embed_threads        Run:  ./embed_threads [threads] [rounds]
 *
 * Each thread owns its work arrays and outputs and evaluates pscg_linearize_n35 and
 * pscg_hybrid on its own sequence of horizons, all threads together, `rounds` times;
 * every result must be bit-for-bit identical to the one computed first by the main
 * thread alone.  The generated code writes no global, so this holds by construction;
 * the program (and `valgrind --tool=helgrind ./embed_threads`) checks it.
 * Exit status 0 when every comparison matched.
 */
#define _POSIX_C_SOURCE 200112L
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pscg.h"

#define N PSCG_DEFAULT_HORIZON
#define NCASE 8
#define MAX_THREADS 16
#define NA (PSCG_NX * PSCG_NX * PSCG_NMODES * N)
#define NB (PSCG_NX * PSCG_NU * PSCG_NMODES * N)
#define NF (PSCG_NX * PSCG_NMODES * N)
#define NE (PSCG_NCONE * PSCG_NX * N)
#define ND (PSCG_NCONE * PSCG_NU * N)
#define NG (PSCG_NCONE * N)
#define NOUT (NA + NB + NF + NE + ND + NG + PSCG_NX + 1)

static const double SLIDER[PSCG_NSLIDER] = {0.03443380724088957, 0.3, 0.09};
static const double EPS = 0.005;

/* Read-only after main() filled it, before any thread starts. */
static double reference[NCASE][NOUT];

typedef struct {
  int id, rounds, mismatches, errors;
  /* Everything the generated code touches belongs to this thread. */
  double X[PSCG_NX * N], U[PSCG_NU * N];
  double w[PSCG_LINEARIZE_N35_SZ_W];
  double out[NOUT];
} job;

static void nominal(int c, double *X, double *U) {
  int n;
  for (n = 0; n < N; ++n) {
    X[PSCG_NX * n + 0] = 0.0015 * n;
    X[PSCG_NX * n + 1] = 0.002 * c * (1.0 - n / (double)N);
    X[PSCG_NX * n + 2] = 0.05 * (c - 3) * (1.0 - n / (double)N);
    X[PSCG_NX * n + 3] = 0.002 * (c - 4) + 0.0001 * n;
    U[PSCG_NU * n + 0] = 0.05 - 0.002 * c;
    U[PSCG_NU * n + 1] = 0.003 * ((n + c) % 7) - 0.009;
  }
}

/* Evaluate case c into out (length NOUT); 0 on success. */
static int evaluate(int c, double *X, double *U, double *w, double *out) {
  const double *arg[PSCG_LINEARIZE_N35_SZ_ARG];
  double *res[PSCG_LINEARIZE_N35_SZ_RES];
  const double *harg[PSCG_HYBRID_SZ_ARG];
  double *hres[PSCG_HYBRID_SZ_RES];
  double hw[PSCG_HYBRID_SZ_W];
  nominal(c, X, U);
  arg[0] = X;
  arg[1] = U;
  arg[2] = SLIDER;
  arg[3] = &EPS;
  res[0] = out;
  res[1] = res[0] + NA;
  res[2] = res[1] + NB;
  res[3] = res[2] + NF;
  res[4] = res[3] + NE;
  res[5] = res[4] + ND;
  if (pscg_linearize_n35(arg, res, NULL, w, 0)) return 1;
  harg[0] = X + PSCG_NX * (N - 1);
  harg[1] = U + PSCG_NU * (N - 1);
  harg[2] = SLIDER;
  hres[0] = res[5] + NG;
  hres[1] = hres[0] + PSCG_NX;
  return pscg_hybrid(harg, hres, NULL, hw, 0);
}

static void *worker(void *p) {
  job *j = (job *)p;
  int r, c;
  for (r = 0; r < j->rounds; ++r) {
    for (c = 0; c < NCASE; ++c) {
      int cc = (c + j->id) % NCASE; /* threads walk the cases in different orders */
      if (evaluate(cc, j->X, j->U, j->w, j->out)) {
        j->errors++;
        continue;
      }
      if (memcmp(j->out, reference[cc], sizeof j->out) != 0) j->mismatches++;
    }
  }
  return NULL;
}

int main(int argc, char **argv) {
  int nthreads = argc > 1 ? atoi(argv[1]) : 4;
  int rounds = argc > 2 ? atoi(argv[2]) : 50;
  pthread_t tid[MAX_THREADS];
  job *jobs;
  int t, c, bad = 0;
  if (nthreads < 2 || nthreads > MAX_THREADS || rounds < 1) {
    fprintf(stderr, "usage: %s [threads 2..%d] [rounds >= 1]\n", argv[0], MAX_THREADS);
    return 2;
  }
  jobs = (job *)calloc((size_t)nthreads, sizeof(job));
  if (!jobs) return 2;
  for (c = 0; c < NCASE; ++c) {
    if (evaluate(c, jobs[0].X, jobs[0].U, jobs[0].w, reference[c])) {
      fprintf(stderr, "embed_threads: evaluation failed (case %d)\n", c);
      free(jobs);
      return 1;
    }
  }
  for (t = 0; t < nthreads; ++t) {
    jobs[t].id = t;
    jobs[t].rounds = rounds;
    if (pthread_create(&tid[t], NULL, worker, &jobs[t]) != 0) {
      fprintf(stderr, "embed_threads: pthread_create failed\n");
      nthreads = t;
      bad = 1;
      break;
    }
  }
  for (t = 0; t < nthreads; ++t) pthread_join(tid[t], NULL);
  for (t = 0; t < nthreads; ++t) {
    printf("thread %d: %d evaluations, %d mismatches, %d errors\n", t, rounds * NCASE, jobs[t].mismatches,
           jobs[t].errors);
    bad |= jobs[t].mismatches || jobs[t].errors;
  }
  printf("%s\n", bad ? "FAILED: concurrent results differ" : "OK: concurrent results are identical");
  free(jobs);
  return bad;
}
