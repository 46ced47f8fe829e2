/* pscg_fom_bench.h: timing of pscg_fom_tick over a sequence of ticks. */
#ifndef PSCG_FOM_BENCH_H
#define PSCG_FOM_BENCH_H

#include "pscg_fom.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Replay nticks ticks `repeats` times, each replay from pscg_fom_init(c, s) (warm starts
 * as in a fresh run; s->n_threads as at init, the pool kept between replays; OSQP keeps
 * the rounding of its rescaled data across init, so replays after the first agree with
 * it to rounding, not bit for bit).  Tick k reads x0s + 4 k, Xss + 4 (N+1) k,
 * Uss + 2 N k.  tick_s (optional, repeats x nticks) receives each tick's wall time in s (CLOCK_MONOTONIC);
 * results (optional, nticks) the results of the first replay.  Returns PSCG_FOM_OK or
 * the first error code. */
PSCG_FOM_API int pscg_fom_time_ticks(pscg_fom *c, const pscg_fom_settings *s, int nticks, const double *x0s,
                                     const double *Xss, const double *Uss, int repeats, double *tick_s,
                                     pscg_fom_result *results);

#ifdef __cplusplus
}
#endif

#endif /* PSCG_FOM_BENCH_H */
