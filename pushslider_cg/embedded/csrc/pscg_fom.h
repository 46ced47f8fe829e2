/* pscg_fom.h: the Family-of-Modes MPC tick of Hogan & Rodriguez (2016) in C.
 *
 * One call of pscg_fom_tick() does what pushslider_cg.fom.FOMController.control() does:
 * it linearises the model along the nominal (the generated pscg_linearize_n35), fills the
 * fixed-pattern QP of every family by affine gathers (tables emitted by
 * pushslider_cg/controller_codegen.py), updates and solves each family's OSQP workspace
 * (OSQP code generation, embedded mode 2: matrix updates), polishes each solution the way
 * OSQP's desktop solver does, and returns the family of lowest cost with u_0.  When no
 * family solves it falls back like fom.py: the previous plan's next input when within
 * bounds, else the slowest allowed push straight on.
 *
 * Memory: everything lives in the pscg_fom struct the caller provides (static, stack or
 * heap; its size is sizeof(pscg_fom)); nothing is allocated, here or in OSQP (with
 * n_threads >= 2 the C library allocates the worker threads' stacks, once, at init).
 *
 * Settings: pscg_fom_settings (h, the input and contact bounds, epsilon, the slider) may
 * change at run time (pscg_fom_init / pscg_fom_set_settings).  Fixed when the controller
 * was generated (pscg_fom_config.h): the horizon N, the families, the cost weights Q,
 * Q_N, R and the OSQP settings.
 *
 * Threads and instances: OSQP's generated workspaces are global objects, one per family,
 * so a program (one copy of this code) holds ONE controller: pscg_fom_init() claims the
 * workspaces for its struct and pscg_fom_tick() refuses any other.  Do not tick from two
 * threads at once.  (The model functions of pscg.h have no such restriction.)
 *
 * Parallel solves: with settings.n_threads = T >= 2, pscg_fom_init() starts T - 1 worker
 * threads (POSIX threads, a pool held by this copy of the code, like the workspaces) and
 * every tick solves the families concurrently: the calling thread linearises and gathers,
 * then it and the workers take the families one by one (update + osqp_solve + polish of
 * that family, each family with its own workspace and scratch), and the calling thread
 * picks the winner when all are done.  Results are bit-identical to n_threads = 1 (the
 * default: no thread, exactly the serial tick).  No thread is created and nothing is
 * allocated per tick; pscg_fom_free() joins the workers (call it when done, e.g. before
 * exit; the pool persists across pscg_fom_init() calls with the same n_threads).
 *
 * The HPIPM engine (a controller generated with qp_solver = "hpipm": PSCG_FOM_HPIPM is 1 in
 * pscg_fom_config.h): the same tick, API and results' meaning, but each family's QP is
 * HPIPM's stage-wise OCP QP (pscg_fom_hpipm.c), its stage data gathered straight from the
 * buffer, partially condensed to PSCG_FOM_HPIPM_BLOCKS stages and solved by HPIPM's
 * interior-point method (no polish: iterations[f] counts IPM iterations, polish[f] is
 * PSCG_FOM_POLISH_NOT_PERFORMED).  Only a SUCCESS whose point passes the residual check is
 * a solution; any other outcome marks the family failed (PSCG_FOM_STATUS_HPIPM_*).  HPIPM's
 * memory lives in the pscg_fom struct too (carved at init); the library links HPIPM's
 * (libpscg_hpipm.so, found through its run path).
 *
 * Units: positions m, angles rad, velocities m/s, h s.
 */
#ifndef PSCG_FOM_H
#define PSCG_FOM_H

#include "pscg.h"
#include "pscg_fom_config.h"

#ifdef __cplusplus
extern "C" {
#endif

#ifndef PSCG_FOM_API
#if defined(PSCG_FOM_SHARED) && defined(__GNUC__)
#define PSCG_FOM_API __attribute__((visibility("default")))
#else
#define PSCG_FOM_API
#endif
#endif

/* Return codes (0 = the tick produced an input, possibly by fallback). */
#define PSCG_FOM_OK 0
#define PSCG_FOM_EARG (-1)      /* a NULL pointer */
#define PSCG_FOM_EINPUT (-2)    /* x0 / nominal not finite */
#define PSCG_FOM_ESETTINGS (-3) /* invalid settings (see pscg_fom_settings) */
#define PSCG_FOM_EMODEL (-4)    /* the linearisation returned an error */
#define PSCG_FOM_EOSQP (-5)     /* OSQP could not reset a workspace (init) */
#define PSCG_FOM_EOWNER (-6)    /* another pscg_fom struct owns the OSQP workspaces */
#define PSCG_FOM_ETHREAD (-7)   /* the worker threads could not be started (init) */
#define PSCG_FOM_EHPIPM (-8)    /* HPIPM's objects need more memory than generated in (init) */

/* pscg_fom_result.fallback */
#define PSCG_FOM_FALLBACK_NONE 0
#define PSCG_FOM_FALLBACK_PREVIOUS_PLAN 1 /* next input of the last plan */
#define PSCG_FOM_FALLBACK_V_N_MIN 2       /* [v_n_min, 0] */

/* pscg_fom_result.status[f]: OSQP's status values (1 solved, 3 primal infeasible, ...) or */
#define PSCG_FOM_STATUS_BOUNDS_REJECTED (-1)        /* osqp_update_data_vec refused l, u */
#define PSCG_FOM_STATUS_MATRIX_REJECTED (-2)        /* osqp_update_data_mat refused A */
#define PSCG_FOM_STATUS_FIRST_STEP_INFEASIBLE (-3)  /* u_bar_0 cannot meet its constraints: not solved */
/* With the HPIPM engine (PSCG_FOM_HPIPM): 1 solved (HPIPM's SUCCESS, the point checked), else */
#define PSCG_FOM_STATUS_HPIPM_MAX_ITER (-11)   /* iteration limit reached: not a solution */
#define PSCG_FOM_STATUS_HPIPM_MIN_STEP (-12)   /* minimum step length reached */
#define PSCG_FOM_STATUS_HPIPM_NAN_SOL (-13)    /* NaN in the solution */
#define PSCG_FOM_STATUS_HPIPM_INCONS_EQ (-14)  /* inconsistent equality constraints */
#define PSCG_FOM_STATUS_HPIPM_RESIDUAL (-15)   /* SUCCESS by complementarity, but the point violates
                                                * the QP's constraints (SPEED_ABS): not a solution */

/* pscg_fom_result.polish[f] */
#define PSCG_FOM_POLISH_FAILED (-1)      /* the ADMM solution is kept (as OSQP does) */
#define PSCG_FOM_POLISH_NOT_PERFORMED 0  /* not solved, no active set, polishing off, or its cost
                                         * beyond PSCG_FOM_POLISH_MARGIN of the best (when >= 0) */
#define PSCG_FOM_POLISH_SUCCESS 1

typedef struct {
  double h;        /* s: time step of the nominal and of the prediction, > 0 */
  double v_n_min;  /* m/s: 0 <= v_n_min <= v_n_max */
  double v_n_max;  /* m/s, > 0 */
  double v_t_max;  /* m/s: |v_t| <= v_t_max, > 0 */
  double p_y_max;  /* m: |p_y| <= p_y_max over the horizon, > 0 (keep it <= b / 2) */
  double epsilon;  /* m/s: margin of the strict sliding inequalities, >= 0 */
  double slider[PSCG_NSLIDER]; /* [c m, mu_p, a m], all > 0 */
  int n_threads;   /* threads solving the families, 1..PSCG_FOM_NFAM (1: serial, no thread
                    * started); read by pscg_fom_init only: pscg_fom_set_settings refuses
                    * another value */
  double push_error[9]; /* the model's error per push D (3 x 3, column-major: rows along, across,
                         * turn in the slider's frame, columns per v_n, v_t, v_n p_y), added to
                         * every mode's x_dot as R(theta) D [v_n, v_t, v_n p_y] (offset-free MPC,
                         * the generated pscg_push_error); all zeros: the model alone */
} pscg_fom_settings;

typedef struct {
  double u[PSCG_NU];                      /* the input to apply, [v_n, v_t] m/s */
  int family;                             /* winning family 0..PSCG_FOM_NFAM-1, -1 on fallback */
  int fallback;                           /* PSCG_FOM_FALLBACK_* */
  double cost[PSCG_FOM_NFAM];             /* QP optimum 1/2 z'Pz of each family; NaN when it failed */
  int status[PSCG_FOM_NFAM];              /* OSQP status value (1 = solved; < 0: see PSCG_FOM_STATUS_*) */
  int iterations[PSCG_FOM_NFAM];          /* ADMM iterations */
  int polish[PSCG_FOM_NFAM];              /* PSCG_FOM_POLISH_* */
} pscg_fom_result;

#if PSCG_FOM_HPIPM
/* One family's QP as HPIPM's stage data, its result and HPIPM's objects (dim, qp, sol, the
 * partial condensing's, the IPM's arg and workspace), carved from `mem` at init (their
 * sizes are HPIPM's *_memsize, checked at init against the size generated in): written
 * only by the thread solving that family during a tick.  Treat the members as private. */
typedef struct {
  double sd[PSCG_FOM_SD_MAX];                    /* the stage data gathered (A_k, B_k, b_k, ...) */
  double fs_g[2 * PSCG_FOM_FS_ROWS], fs_b[2 * PSCG_FOM_FS_ROWS]; /* the first step's numbers, SI */
  double zhat[PSCG_FOM_NZ];                      /* the solution in characteristic units */
  double z[PSCG_FOM_NZ];                         /* the solution */
  double cost;
  int solved, status, iterations, polish;
  int thread;                                    /* who solved it: 0 the caller, 1.. a worker */
  void *dim, *qp, *sol, *dim2, *qp2, *sol2, *pc_arg, *pc_ws, *arg, *ws; /* in mem */
  int *block;                                    /* stages per condensed block, in mem */
  double mem[PSCG_FOM_HPIPM_MEM / sizeof(double) + 1];
} pscg_fom_family_work;
#else
/* One family's QP data, result and polish scratch: written only by the thread solving
 * that family during a tick.  Treat the members as private. */
typedef struct {
  double Ax[PSCG_FOM_NNZA_MAX], l[PSCG_FOM_M_MAX], u[PSCG_FOM_M_MAX]; /* the gathers */
  double z[PSCG_FOM_NZ];                         /* the solution */
  double cost;
  int solved, status, iterations, polish;
  int thread;                                    /* who solved it: 0 the caller, 1.. a worker */
  /* polishing: the reduced KKT system and its LDL' factors */
  int active[PSCG_FOM_M_MAX], red[PSCG_FOM_M_MAX], newpos[PSCG_FOM_KKT_MAX], rpos[PSCG_FOM_KKT_MAX];
  PSCG_FOM_INT Kp[PSCG_FOM_KKT_MAX + 1], Ki[PSCG_FOM_KKTNZ_MAX];
  double Kx[PSCG_FOM_KKTNZ_MAX];
  PSCG_FOM_INT Lp[PSCG_FOM_KKT_MAX + 1], Li[PSCG_FOM_LNZ_MAX];
  double Lx[PSCG_FOM_LNZ_MAX], D[PSCG_FOM_KKT_MAX], Dinv[PSCG_FOM_KKT_MAX];
  PSCG_FOM_INT etree[PSCG_FOM_KKT_MAX], Lnz[PSCG_FOM_KKT_MAX], iwork[3 * PSCG_FOM_KKT_MAX];
  PSCG_FOM_BOOL bwork[PSCG_FOM_KKT_MAX];
  double fwork[PSCG_FOM_KKT_MAX], rhs[PSCG_FOM_KKT_MAX], sol[PSCG_FOM_KKT_MAX], dsol[PSCG_FOM_KKT_MAX];
  double perm_tmp[PSCG_FOM_KKT_MAX];
  double xs[PSCG_FOM_NZ], zs[PSCG_FOM_M_MAX], ys[PSCG_FOM_M_MAX], vn[PSCG_FOM_NZ], vm[PSCG_FOM_M_MAX];
} pscg_fom_family_work;
#endif

/* The controller's memory.  Treat the members as private. */
typedef struct {
  pscg_fom_settings settings;
  double buf[PSCG_FOM_BUF_N];                    /* the data buffer of the gathers */
  double X[PSCG_NX * PSCG_FOM_N], U[PSCG_NU * PSCG_FOM_N];
  double w[PSCG_FOM_LIN_SZ_W];                   /* work array of the linearisation */
  double plan[PSCG_NU * PSCG_FOM_N];             /* absolute inputs of the last plan */
  int have_plan, plan_step;
  long ticks, fallbacks, family_failures[PSCG_FOM_NFAM];
  long worker_solves;                            /* family solves done by worker threads */
  pscg_fom_family_work fam[PSCG_FOM_NFAM];       /* per family: one thread writes each */
} pscg_fom;

/* The project's run-time defaults (Python's MPCSettings() and SliderParams()), the same in
 * every build: h, the bounds, p_y_max, epsilon, the slider; set your own before init. */
PSCG_FOM_API void pscg_fom_default_settings(pscg_fom_settings *s);

/* Validate s (NULL: the defaults), reset the OSQP workspaces (cold start, initial rho)
 * and claim them for c; with s->n_threads >= 2, start the worker threads (or keep the
 * running ones when their number is right).  Returns PSCG_FOM_OK or an error code; c is
 * unusable on error. */
PSCG_FOM_API int pscg_fom_init(pscg_fom *c, const pscg_fom_settings *s);

/* Release c: join the worker threads (if any) and give up the OSQP workspaces.  Call it
 * once when done with the controller (also when n_threads = 1: harmless); afterwards c
 * ticks no more (PSCG_FOM_EOWNER) until pscg_fom_init.  Returns PSCG_FOM_OK, or
 * PSCG_FOM_EOWNER (nothing done) when c does not own the workspaces.  Not concurrently
 * with pscg_fom_tick. */
PSCG_FOM_API int pscg_fom_free(pscg_fom *c);

/* Change the run-time settings; they apply from the next tick. */
PSCG_FOM_API int pscg_fom_set_settings(pscg_fom *c, const pscg_fom_settings *s);

/* One tick.  x0: measured state [x, y, theta, p_y] (4); Xs: nominal states, column-major
 * 4 x (N+1) (Xs[4 n + i] = component i at step n); Us: nominal inputs, column-major
 * 2 x N.  Fills *r; returns PSCG_FOM_OK (an input was produced, see r->fallback) or an
 * error code (r untouched, nothing else changed). */
PSCG_FOM_API int pscg_fom_tick(pscg_fom *c, const double *x0, const double *Xs, const double *Us,
                               pscg_fom_result *r);

/* The last plan's absolute inputs, column-major 2 x N (valid after a solved tick);
 * returns 0, or -1 when there is no plan yet. */
PSCG_FOM_API int pscg_fom_plan(const pscg_fom *c, double *u_plan);

/* Family names ("M1", ...) and their schedules as run-length labels ("up1-stick34"). */
PSCG_FOM_API const char *pscg_fom_family_name(int f);
PSCG_FOM_API const char *pscg_fom_family_schedule(int f);

/* sizeof(pscg_fom) and the generation-time dimensions, for bindings (e.g. ctypes). */
PSCG_FOM_API unsigned long pscg_fom_sizeof(void);
PSCG_FOM_API int pscg_fom_dims(int *N, int *nfam, int *nz);

#ifdef __cplusplus
}
#endif

#endif /* PSCG_FOM_H */
