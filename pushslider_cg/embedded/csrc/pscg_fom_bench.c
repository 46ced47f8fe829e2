/* pscg_fom_bench.c: timing of pscg_fom_tick (POSIX clock_gettime; not needed to run the
 * controller, only to measure it).  Used by the harness and by pushslider_cg.ccontroller. */
#define _POSIX_C_SOURCE 199309L
#include <time.h>

#include "pscg_fom_bench.h"

static double now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int pscg_fom_time_ticks(pscg_fom *c, const pscg_fom_settings *s, int nticks, const double *x0s, const double *Xss,
                        const double *Uss, int repeats, double *tick_s, pscg_fom_result *results) {
  pscg_fom_result r;
  int rep, k, err;
  if (!c || nticks < 0 || repeats < 1 || !x0s || !Xss || !Uss) return PSCG_FOM_EARG;
  for (rep = 0; rep < repeats; ++rep) {
    if ((err = pscg_fom_init(c, s)) != PSCG_FOM_OK) return err;
    for (k = 0; k < nticks; ++k) {
      double t0 = now_s();
      err = pscg_fom_tick(c, x0s + PSCG_NX * k, Xss + PSCG_NX * (PSCG_FOM_N + 1) * k, Uss + PSCG_NU * PSCG_FOM_N * k, &r);
      if (tick_s) tick_s[rep * nticks + k] = now_s() - t0;
      if (err != PSCG_FOM_OK) return err;
      if (results && rep == 0) results[k] = r;
    }
  }
  return PSCG_FOM_OK;
}
