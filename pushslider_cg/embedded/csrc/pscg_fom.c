/* pscg_fom.c: the Family-of-Modes MPC tick (see pscg_fom.h).
 *
 * Mirrors pushslider_cg/fom.py + qp.py + solvers/osqp_backend.py step by step:
 *   1. HorizonData.fill: the horizon linearisation at x0 (step 0) and the nominal (steps
 *      1..N-1), written into the data buffer, and the nominal's offsets;
 *   2. QPTemplate.update: A's nonzeros and l, u as affine gathers of the buffer, then
 *      ScaledSolver.update: times the fixed unit-scaling factors (qp.py QPUnits);
 *   3. OSQPSolver.update + solve: osqp_update_data_vec(l, u), osqp_update_data_mat(A),
 *      osqp_solve, then the solution polishing of OSQP's desktop build (polish.c), which
 *      OSQP's embedded code leaves out: same active-set guess, same reduced KKT system
 *      [P + delta I, Ared'; Ared, -delta I], same iterative refinement, same acceptance
 *      test, same write-back into the iterates (it changes the next warm start);
 *      and ScaledSolver.solve: the solution and cost back in SI units;
 *   4. FOMController.control: the solved family of lowest cost, the plan clipped to the
 *      input bounds, or the fallback.
 *
 * Step 3 runs per family on the family's own workspace and pscg_fom_family_work (gathers,
 * result, polish scratch); with n_threads >= 2 the families are solved by the calling
 * thread and a pool of worker threads (section 5), started at init, woken per tick.
 *
 * With the HPIPM engine (PSCG_FOM_HPIPM, generated with qp_solver = "hpipm") steps 2 and 3
 * are pscg_fom_hpipm.c's instead: the gathers write HPIPM's stage arrays (A_k, B_k, b_k, C_k,
 * D_k, ug_k and the box bounds) and the first step's numbers, and each family is solved by
 * HPIPM's interior point after the same first-step check; steps 1 and 4, the threads and
 * the fallback are shared, so both engines answer alike.
 *
 * The settings h, bounds and p_y_max are not baked into the tables: the linearisation
 * blocks A, B, F are multiplied by h in the buffer (the tables carry -1 / +1 where
 * qp.py has -h / +h; the products are bit-identical), and the bounds sit in a settings
 * block at the end of the buffer.
 */
#define _POSIX_C_SOURCE 200112L /* pthreads under -std=c99 */
#include <math.h>
#include <pthread.h>
#include <string.h>

#include "pscg_fom_internal.h"
#if !PSCG_FOM_HPIPM
/* OSQP private headers: the workspace layout (scaled data, iterates, scaling) for the
 * polish, and QDLDL for its factorisation.  Same OSQP version as the workspaces. */
#include "algebra_impl.h"
#include "qdldl.h"
#include "types.h"

/* The struct in pscg_fom.h spells OSQP's integer types without including OSQP. */
typedef char pscg_fom_check_int[(sizeof(QDLDL_int) == sizeof(PSCG_FOM_INT)) ? 1 : -1];
typedef char pscg_fom_check_bool[(sizeof(QDLDL_bool) == sizeof(PSCG_FOM_BOOL)) ? 1 : -1];
typedef char pscg_fom_check_float[(sizeof(OSQPFloat) == sizeof(double)) ? 1 : -1];
#endif

#define N PSCG_FOM_N
#define NZ PSCG_FOM_NZ
#define NX PSCG_NX
#define NU PSCG_NU
#define T PSCG_FOM_TERMS

/* The one struct that may use the (global) OSQP workspaces.  Written by init and free only. */
static const pscg_fom *pscg_fom_owner = NULL;

void pscg_fom_default_settings(pscg_fom_settings *s) {
  static const double slider[PSCG_NSLIDER] = PSCG_FOM_DEFAULT_SLIDER;
  int i;
  if (!s) return;
  s->h = PSCG_FOM_DEFAULT_H;
  s->v_n_min = PSCG_FOM_DEFAULT_V_N_MIN;
  s->v_n_max = PSCG_FOM_DEFAULT_V_N_MAX;
  s->v_t_max = PSCG_FOM_DEFAULT_V_T_MAX;
  s->p_y_max = PSCG_FOM_DEFAULT_P_Y_MAX;
  s->epsilon = PSCG_FOM_DEFAULT_EPSILON;
  for (i = 0; i < PSCG_NSLIDER; ++i) s->slider[i] = slider[i];
  s->n_threads = 1;
  for (i = 0; i < 9; ++i) s->push_error[i] = 0.0;
}


static int settings_ok(const pscg_fom_settings *s) {
  int i;
  if (!isfinite(s->h) || !(s->h > 0)) return 0;
  if (!isfinite(s->v_n_min) || !isfinite(s->v_n_max) || !(s->v_n_min >= 0) || !(s->v_n_max > 0) ||
      s->v_n_min > s->v_n_max)
    return 0;
  if (!isfinite(s->v_t_max) || !(s->v_t_max > 0)) return 0;
  if (!isfinite(s->p_y_max) || !(s->p_y_max > 0)) return 0;
  if (!isfinite(s->epsilon) || !(s->epsilon >= 0)) return 0;
  for (i = 0; i < PSCG_NSLIDER; ++i)
    if (!isfinite(s->slider[i]) || !(s->slider[i] > 0)) return 0;
  if (s->n_threads < 1 || s->n_threads > PSCG_FOM_NFAM) return 0;
  for (i = 0; i < 9; ++i)
    if (!isfinite(s->push_error[i])) return 0;
  return 1;
}

int pscg_fom_set_settings(pscg_fom *c, const pscg_fom_settings *s) {
  if (!c || !s) return PSCG_FOM_EARG;
  if (!settings_ok(s) || s->n_threads != c->settings.n_threads) return PSCG_FOM_ESETTINGS;
  c->settings = *s;
  return PSCG_FOM_OK;
}

/* ---------------------------------------------------------------- 1. the data buffer */
/* theta moved by k 2 pi to the branch nearest ref, unchanged when already within pi of it: a
 * sensor's yaw in (-pi, pi] against an unwrapped nominal.  The arithmetic of
 * dynamics/angles.py nearest_branch, bit for bit. */
static double pscg_nearest_branch(double theta, double ref) {
  const double two_pi = 6.283185307179586476925286766559;
  const double k = floor((theta - ref) / two_pi + 0.5);
  return k == 0.0 ? theta : theta - k * two_pi;
}

/* The model's error per push (settings.push_error) added to every mode's f, A and B at each
 * step's linearisation point (qp.py HorizonData._add_disturbance; the generated pscg_push_error). */
static int add_push_error(pscg_fom *c) {
  const double *D = c->settings.push_error;
  double *b = c->buf;
  const double *arg[PSCG_PUSH_ERROR_SZ_ARG];
  double *res[PSCG_PUSH_ERROR_SZ_RES];
  double g[PSCG_NX], gA[PSCG_NX * PSCG_NX], gB[PSCG_NX * PSCG_NU], w[PSCG_PUSH_ERROR_SZ_W];
  int n, j, k, r, any = 0;
  for (k = 0; k < 9; ++k) any |= D[k] != 0.0;
  if (!any) return PSCG_FOM_OK;
  for (n = 0; n < N; ++n) {
    arg[0] = c->X + NX * n;
    arg[1] = c->U + NU * n;
    arg[2] = D;
    res[0] = g;
    res[1] = gA; /* column-major 4 x 4: d g[r] / d x[k] at r + 4 k */
    res[2] = gB; /* 4 x 2 */
    if (pscg_push_error(arg, res, NULL, w, 0) != 0) return PSCG_FOM_EMODEL;
    for (j = 0; j < PSCG_NMODES; ++j)
      for (r = 0; r < NX; ++r) {
        b[PSCG_FOM_OFF_F + (PSCG_NMODES * n + j) * NX + r] += g[r];
        for (k = 0; k < NX; ++k) b[PSCG_FOM_OFF_A + (NX * PSCG_NMODES * n + NX * j + k) * NX + r] += gA[k * NX + r];
        for (k = 0; k < NU; ++k) b[PSCG_FOM_OFF_B + (NU * PSCG_NMODES * n + NU * j + k) * NX + r] += gB[k * NX + r];
      }
  }
  return PSCG_FOM_OK;
}

static int fill(pscg_fom *c, const double *x0, const double *Xs, const double *Us) {
  const pscg_fom_settings *s = &c->settings;
  double *b = c->buf;
  const double *arg[PSCG_FOM_LIN_SZ_ARG];
  double *res[PSCG_FOM_LIN_SZ_RES];
  int n, i;
  double dp;
  for (i = 0; i < NX; ++i) c->X[i] = x0[i];
  c->X[2] = pscg_nearest_branch(x0[2], Xs[2]); /* the heading on the circle, near the nominal's */
  for (i = NX; i < NX * N; ++i) c->X[i] = Xs[i];
  /* steps n >= 1 at the measured contact point carried along the nominal (qp.py fill: at a
   * nominal at rest the Jacobian in p_y vanishes, and a push at an off-centre contact would
   * look straight from step 1 on) */
  dp = x0[3] - Xs[3];
  for (n = 1; n < N; ++n) c->X[NX * n + 3] += dp;
  for (i = 0; i < NU * N; ++i) c->U[i] = Us[i];
#if PSCG_FOM_LIN_BATCH
  arg[0] = c->X;
  arg[1] = c->U;
  arg[2] = s->slider;
  arg[3] = &s->epsilon;
  res[0] = b + PSCG_FOM_OFF_A;
  res[1] = b + PSCG_FOM_OFF_B;
  res[2] = b + PSCG_FOM_OFF_F;
  res[3] = b + PSCG_FOM_OFF_E;
  res[4] = b + PSCG_FOM_OFF_D;
  res[5] = b + PSCG_FOM_OFF_G;
  if (PSCG_FOM_LINEARIZE(arg, res, NULL, c->w, 0) != 0) return PSCG_FOM_EMODEL;
  (void)n;
#else
  for (n = 0; n < N; ++n) { /* the per-step function, column block n of each output */
    arg[0] = c->X + NX * n;
    arg[1] = c->U + NU * n;
    arg[2] = s->slider;
    arg[3] = &s->epsilon;
    res[0] = b + PSCG_FOM_OFF_A + NX * NX * PSCG_NMODES * n;
    res[1] = b + PSCG_FOM_OFF_B + NX * NU * PSCG_NMODES * n;
    res[2] = b + PSCG_FOM_OFF_F + NX * PSCG_NMODES * n;
    res[3] = b + PSCG_FOM_OFF_E + PSCG_NCONE * NX * n;
    res[4] = b + PSCG_FOM_OFF_D + PSCG_NCONE * NU * n;
    res[5] = b + PSCG_FOM_OFF_G + PSCG_NCONE * n;
    if (PSCG_FOM_LINEARIZE(arg, res, NULL, c->w, 0) != 0) return PSCG_FOM_EMODEL;
  }
#endif
  if (add_push_error(c) != PSCG_FOM_OK) return PSCG_FOM_EMODEL;
  if (dp != 0.0) /* back to deviations from the nominal: f(x_lin) - A dp e_p, G + E dp e_p */
    for (n = 1; n < N; ++n) {
      int j, r;
      for (j = 0; j < PSCG_NMODES; ++j)
        for (r = 0; r < NX; ++r)
          b[PSCG_FOM_OFF_F + (PSCG_NMODES * n + j) * NX + r] -=
              b[PSCG_FOM_OFF_A + (NX * PSCG_NMODES * n + NX * j + 3) * NX + r] * dp;
      for (r = 0; r < PSCG_NCONE; ++r)
        b[PSCG_FOM_OFF_G + PSCG_NCONE * n + r] += b[PSCG_FOM_OFF_E + (NX * n + 3) * PSCG_NCONE + r] * dp;
    }
  for (i = PSCG_FOM_OFF_A; i < PSCG_FOM_OFF_E; ++i) b[i] *= s->h; /* A, B, F blocks times h */
  for (i = 0; i < NX; ++i) b[PSCG_FOM_OFF_XBAR0 + i] = c->X[i] - Xs[i];
  for (n = 0; n < N; ++n)
    for (i = 0; i < NX; ++i) b[PSCG_FOM_OFF_DXS + NX * n + i] = Xs[NX * (n + 1) + i] - Xs[NX * n + i];
  for (i = 0; i < NU * N; ++i) b[PSCG_FOM_OFF_US + i] = Us[i];
  for (n = 0; n < N; ++n) b[PSCG_FOM_OFF_PYS + n] = Xs[NX * (n + 1) + 3];
  b[PSCG_FOM_OFF_ZERO] = 0.0;
  b[PSCG_FOM_OFF_SET + 0] = s->v_n_min; /* lower input bounds */
  b[PSCG_FOM_OFF_SET + 1] = -s->v_t_max;
  b[PSCG_FOM_OFF_SET + 2] = s->v_n_max; /* upper input bounds */
  b[PSCG_FOM_OFF_SET + 3] = s->v_t_max;
  b[PSCG_FOM_OFF_SET + 4] = -s->p_y_max;
  b[PSCG_FOM_OFF_SET + 5] = s->p_y_max;
  return PSCG_FOM_OK;
}

/* ---------------------------------------------------------------- 2. the gathers */
#if PSCG_FOM_HPIPM
static void gather(pscg_fom *c, int f) { pscg_fom_hpipm_gather(c->buf, &c->fam[f], &pscg_fom_families[f]); }
#else
static double clip_inf(double v) {
  return v < -PSCG_FOM_INFTY ? -PSCG_FOM_INFTY : (v > PSCG_FOM_INFTY ? PSCG_FOM_INFTY : v);
}

static void gather(pscg_fom *c, int f) {
  const pscg_fom_family *F = &pscg_fom_families[f];
  pscg_fom_family_work *fw = &c->fam[f];
  const double *b = c->buf;
  int j, k;
  for (j = 0; j < F->nnz_a; ++j) fw->Ax[j] = (F->a_c[j] * b[F->a_i[j]] + F->a_c0[j]) * F->a_s[j];
  for (j = 0; j < F->m; ++j) {
    const double *lc = F->l_c + T * j, *uc = F->u_c + T * j;
    const int *li = F->l_i + T * j, *ui = F->u_i + T * j;
    double lo, up;
#if PSCG_FOM_TERMS == 3
    /* the order numpy's einsum sums three products in (even, then odd terms): the bounds
     * come out bit-identical to qp.py's */
    lo = (lc[0] * b[li[0]] + lc[2] * b[li[2]]) + lc[1] * b[li[1]];
    up = (uc[0] * b[ui[0]] + uc[2] * b[ui[2]]) + uc[1] * b[ui[1]];
    (void)k;
#else
    lo = up = 0.0;
    for (k = 0; k < T; ++k) {
      lo += lc[k] * b[li[k]];
      up += uc[k] * b[ui[k]];
    }
#endif
    fw->l[j] = clip_inf((lo + F->l_c0[j]) * F->r[j]);
    fw->u[j] = clip_inf((up + F->u_c0[j]) * F->r[j]);
  }
}
#endif

#if !PSCG_FOM_HPIPM
/* ---------------------------------------------------------------- 3b. the polish */
/* y = M x for an OSQP CSC matrix (upper triangle when sym) */
static void csc_mv(const OSQPCscMatrix *M, int sym, const double *x, double *y, int ny) {
  int j, p;
  for (j = 0; j < ny; ++j) y[j] = 0.0;
  for (j = 0; j < M->n; ++j)
    for (p = M->p[j]; p < M->p[j + 1]; ++p) {
      int i = M->i[p];
      y[i] += M->x[p] * x[j];
      if (sym && i != j) y[j] += M->x[p] * x[i];
    }
}

/* y = M' x */
static void csc_mtv(const OSQPCscMatrix *M, const double *x, double *y) {
  int j, p;
  for (j = 0; j < M->n; ++j) {
    double s = 0.0;
    for (p = M->p[j]; p < M->p[j + 1]; ++p) s += M->x[p] * x[M->i[p]];
    y[j] = s;
  }
}

/* Solve the factorised reduced system in place (b in unpermuted reduced order). */
static void kkt_solve(pscg_fom_family_work *c, int nk, double *b) {
  int i;
  for (i = 0; i < nk; ++i) c->perm_tmp[c->rpos[i]] = b[i];
  QDLDL_solve(nk, c->Lp, c->Li, c->Lx, c->Dinv, c->perm_tmp);
  for (i = 0; i < nk; ++i) b[i] = c->perm_tmp[c->rpos[i]];
}

/* OSQP's polish() on the scaled problem of solver s, in the scratch c of its family.  On
 * success the polished (x, z, y) replace the iterates, info->obj_val / prim_res /
 * dual_res and the solution, as in OSQP.  Returns PSCG_FOM_POLISH_*. */
static int polish(pscg_fom_family_work *c, const pscg_fom_family *F, OSQPSolver *s) {
  OSQPWorkspace *w = s->work;
  OSQPInfo *info = s->info;
  const OSQPSettings *st = s->settings;
  const OSQPCscMatrix *P = w->data->P->csc, *A = w->data->A->csc;
  const double *q = w->data->q->values, *l = w->data->l->values, *u = w->data->u->values;
  const double *z = w->z->values, *y = w->y->values;
  const double sigma = st->sigma; /* OSQP regularises the polish KKT with sigma (= delta) */
  const int n = NZ, m = F->m, nfull = F->nk;
  int j, p, e, nk, mred = 0, nnz = 0, it;
  double prim_res, dual_res, obj, quad = 0.0, lin = 0.0;
  int scale_back = st->scaling && !st->scaled_termination;

  /* active set guess (polish.c form_Ared): -1 lower or equality, +1 upper, 0 free */
  for (j = 0; j < m; ++j) {
    if ((z[j] - l[j] < -y[j]) || (l[j] == u[j])) c->active[j] = -1;
    else if (u[j] - z[j] < y[j]) c->active[j] = 1;
    else c->active[j] = 0;
    c->red[j] = c->active[j] ? mred++ : -1;
  }
  if (mred == 0) return PSCG_FOM_POLISH_NOT_PERFORMED;
  nk = n + mred;

  /* the reduced KKT: the principal submatrix of the permuted full KKT on the kept indices */
  for (p = 0, j = 0; p < nfull; ++p) {
    int k = F->perm[p];
    c->newpos[p] = (k < n || c->red[k - n] >= 0) ? j++ : -1;
  }
  for (p = 0; p < nfull; ++p) {
    int col = c->newpos[p];
    if (col < 0) continue;
    c->Kp[col] = nnz;
    for (e = F->k_p[p]; e < F->k_p[p + 1]; ++e) {
      int r = c->newpos[F->k_i[e]], src = F->k_src[e];
      double v;
      if (r < 0) continue;
      v = src < 0 ? 0.0 : (src < PSCG_FOM_SRC_A ? P->x[src] : A->x[src - PSCG_FOM_SRC_A]);
      if (F->k_i[e] == p) v += F->perm[p] < n ? sigma : -sigma;
      c->Ki[nnz] = r;
      c->Kx[nnz] = v;
      nnz++;
    }
  }
  c->Kp[nk] = nnz;
  for (j = 0; j < n; ++j) c->rpos[j] = c->newpos[F->iperm[j]];
  for (j = 0; j < m; ++j)
    if (c->red[j] >= 0) c->rpos[n + c->red[j]] = c->newpos[F->iperm[n + j]];

  {
    QDLDL_int sum = QDLDL_etree(nk, c->Kp, c->Ki, c->iwork, c->Lnz, c->etree);
    if (sum < 0 || sum > PSCG_FOM_LNZ_MAX) return PSCG_FOM_POLISH_FAILED;
    if (QDLDL_factor(nk, c->Kp, c->Ki, c->Kx, c->Lp, c->Li, c->Lx, c->D, c->Dinv, c->Lnz, c->etree, c->bwork,
                     c->iwork, c->fwork) < 0)
      return PSCG_FOM_POLISH_FAILED;
  }

  /* rhs_red = [-q; l or u of the active rows]; solve, then refine against the unregularised K */
  for (j = 0; j < n; ++j) c->rhs[j] = -q[j];
  for (j = 0; j < m; ++j)
    if (c->red[j] >= 0) c->rhs[n + c->red[j]] = c->active[j] < 0 ? l[j] : u[j];
  for (j = 0; j < nk; ++j) c->sol[j] = c->rhs[j];
  kkt_solve(c, nk, c->sol);
  for (it = 0; it < st->polish_refine_iter; ++it) {
    /* dsol = rhs - K sol, K = [P, Ared'; Ared, 0] */
    csc_mv(P, 1, c->sol, c->vn, n);
    for (j = 0; j < m; ++j) c->vm[j] = c->red[j] >= 0 ? c->sol[n + c->red[j]] : 0.0;
    for (j = 0; j < n; ++j) c->dsol[j] = c->rhs[j] - c->vn[j];
    for (j = 0; j < n; ++j)
      for (p = A->p[j]; p < A->p[j + 1]; ++p) c->dsol[j] -= A->x[p] * c->vm[A->i[p]];
    csc_mv(A, 0, c->sol, c->vm, m);
    for (j = 0; j < m; ++j)
      if (c->red[j] >= 0) c->dsol[n + c->red[j]] = c->rhs[n + c->red[j]] - c->vm[j];
    kkt_solve(c, nk, c->dsol);
    for (j = 0; j < nk; ++j) c->sol[j] += c->dsol[j];
  }

  /* polished (x, z, y); then y <- y + z, z <- proj[l, u](y), y <- y - z */
  for (j = 0; j < n; ++j) c->xs[j] = c->sol[j];
  csc_mv(A, 0, c->xs, c->zs, m);
  for (j = 0; j < m; ++j) {
    double yy = (c->red[j] >= 0 ? c->sol[n + c->red[j]] : 0.0) + c->zs[j];
    c->zs[j] = yy < l[j] ? l[j] : (yy > u[j] ? u[j] : yy);
    c->ys[j] = yy - c->zs[j];
  }

  /* residuals and objective at the polished point (auxil.c update_info, polishing = 1) */
  csc_mv(A, 0, c->xs, c->vm, m);
  prim_res = 0.0;
  for (j = 0; j < m; ++j) {
    double r = c->vm[j] - c->zs[j];
    if (scale_back) r *= w->scaling->Einv->values[j];
    if (fabs(r) > prim_res) prim_res = fabs(r);
  }
  csc_mv(P, 1, c->xs, c->vn, n);
  for (j = 0; j < n; ++j) {
    quad += c->vn[j] * c->xs[j];
    lin += q[j] * c->xs[j];
  }
  csc_mtv(A, c->ys, c->dsol);
  dual_res = 0.0;
  for (j = 0; j < n; ++j) {
    double r = q[j] + c->vn[j] + c->dsol[j];
    if (scale_back) r *= w->scaling->Dinv->values[j];
    if (fabs(r) > dual_res) dual_res = fabs(r);
  }
  if (scale_back) dual_res *= w->scaling->cinv;
  obj = 0.5 * quad + lin;
  if (st->scaling) obj *= w->scaling->cinv;

  if (!((prim_res < info->prim_res && dual_res < info->dual_res) ||
        (prim_res < info->prim_res && info->dual_res < 1e-10) ||
        (dual_res < info->dual_res && info->prim_res < 1e-10)))
    return PSCG_FOM_POLISH_FAILED;

  info->obj_val = obj;
  info->prim_res = prim_res;
  info->dual_res = dual_res;
  memcpy(w->x->values, c->xs, sizeof(double) * (size_t)n);
  memcpy(w->z->values, c->zs, sizeof(double) * (size_t)m);
  memcpy(w->y->values, c->ys, sizeof(double) * (size_t)m);
  /* store_solution: unscale x = D x_s, y = cinv E y_s */
  for (j = 0; j < n; ++j) s->solution->x[j] = st->scaling ? w->scaling->D->values[j] * c->xs[j] : c->xs[j];
  for (j = 0; j < m; ++j)
    s->solution->y[j] = st->scaling ? w->scaling->cinv * w->scaling->E->values[j] * c->ys[j] : c->ys[j];
  return PSCG_FOM_POLISH_SUCCESS;
}

#endif

/* ---------------------------------------------------------------- 3a. the first step */
/* qp.py FirstStepCheck / polygons_nonempty for family f: can the constraints on u_bar_0
 * alone hold?  Row k: g[2k] v0 + g[2k+1] v1 <= h[k], in SI units (so that the tolerance
 * means the same as in Python: m/s along the unit normal of each half-plane).  The polygon
 * is bounded (the input box); it is non-empty iff the intersection of some pair of its
 * edges lies in every half-plane. */
static int polygon_nonempty(const double *g, const double *hk) {
  double L[PSCG_FOM_FS_ROWS][3];
  int k, i, j;
  for (k = 0; k < PSCG_FOM_FS_ROWS; ++k) {
    double norm = sqrt(g[2 * k] * g[2 * k] + g[2 * k + 1] * g[2 * k + 1]);
    if (!(norm > 0)) norm = 1.0;
    L[k][0] = g[2 * k] / norm;
    L[k][1] = g[2 * k + 1] / norm;
    L[k][2] = -hk[k] / norm;
  }
  for (i = 0; i < PSCG_FOM_FS_ROWS; ++i)
    for (j = i + 1; j < PSCG_FOM_FS_ROWS; ++j) {
      const double *a = L[i], *b = L[j];
      double det = a[0] * b[1] - a[1] * b[0], inv, x, y;
      if (det == 0.0) continue; /* parallel edges: no vertex */
      inv = 1.0 / det;
      x = (a[1] * b[2] - a[2] * b[1]) * inv;
      y = (a[2] * b[0] - a[0] * b[2]) * inv;
      for (k = 0; k < PSCG_FOM_FS_ROWS; ++k)
        if (!(L[k][0] * x + L[k][1] * y + L[k][2] <= PSCG_FOM_FS_TOL)) break; /* nan: outside */
      if (k == PSCG_FOM_FS_ROWS) return 1;
    }
  return 0;
}

#if PSCG_FOM_HPIPM
/* The half-planes from the first step's own gathers (pscg_fom_hpipm_gather: SI values). */
static int first_step_feasible(const pscg_fom_family *F, const pscg_fom_family_work *fw) {
  double g[2 * PSCG_FOM_FS_ROWS], h[PSCG_FOM_FS_ROWS];
  int k, c;
  for (k = 0; k < PSCG_FOM_FS_ROWS; ++k) {
    h[k] = F->fs_hpad[k];
    for (c = 0; c < 2; ++c) {
      g[2 * k + c] = F->fs_sign[k] * fw->fs_g[2 * k + c];
      h[k] += F->fs_hcoef[2 * k + c] * fw->fs_b[2 * k + c];
    }
  }
  return polygon_nonempty(g, h);
}
#else
/* The half-planes from the OSQP gathers, taken back to SI units (divided by their unit
 * scaling). */
static int first_step_feasible(const pscg_fom_family *F, const pscg_fom_family_work *fw) {
  double g[2 * PSCG_FOM_FS_ROWS], h[PSCG_FOM_FS_ROWS];
  int k, c;
  for (k = 0; k < PSCG_FOM_FS_ROWS; ++k) {
    h[k] = F->fs_hpad[k];
    for (c = 0; c < 2; ++c) {
      int p = F->fs_gpos[2 * k + c], b = F->fs_hidx[2 * k + c];
      g[2 * k + c] = p < 0 ? 0.0 : F->fs_sign[k] * (fw->Ax[p] / F->a_s[p]);
      if (b >= 0) h[k] += F->fs_hcoef[2 * k + c] * (b < F->m ? fw->l[b] / F->r[b] : fw->u[b - F->m] / F->r[b - F->m]);
    }
  }
  return polygon_nonempty(g, h);
}
#endif

/* ---------------------------------------------------------------- 3. one family */
/* Family f's result reset; 0 when its first step is infeasible (then it is infeasible as a
 * whole and not solved: fom.py), 1 when the engine should solve it.  Both engines start so. */
static int start_family(pscg_fom_family_work *fw, const pscg_fom_family *F) {
  fw->solved = 0;
  fw->cost = NAN;
  fw->iterations = 0;
  fw->polish = PSCG_FOM_POLISH_NOT_PERFORMED;
  if (!first_step_feasible(F, fw)) {
    fw->status = PSCG_FOM_STATUS_FIRST_STEP_INFEASIBLE;
    return 0;
  }
  return 1;
}

#if PSCG_FOM_HPIPM
/* First step, then HPIPM (pscg_fom_hpipm.c); writes only c->fam[f] (families may run in
 * different threads at once). */
static void solve_family(pscg_fom *c, int f) {
  const pscg_fom_family *F = &pscg_fom_families[f];
  pscg_fom_family_work *fw = &c->fam[f];
  if (start_family(fw, F)) pscg_fom_hpipm_solve(fw, F);
}
#else
/* The solver's (possibly polished) solution and cost in SI units (ScaledSolver.solve). */
static void take_solution(pscg_fom_family_work *fw, const OSQPSolver *s) {
  int j;
  fw->cost = s->info->obj_val * pscg_fom_cost_unit;
  for (j = 0; j < NZ; ++j) fw->z[j] = s->solution->x[j] * pscg_fom_col_unit[j];
}


/* Update, solve and polish family f from its gathers; writes only c->fam[f] and the
 * family's workspace (so families may run in different threads at once). */
static void solve_family(pscg_fom *c, int f) {
  const pscg_fom_family *F = &pscg_fom_families[f];
  pscg_fom_family_work *fw = &c->fam[f];
  OSQPSolver *s = F->solver;
  if (!start_family(fw, F)) return;
  if (osqp_update_data_vec(s, NULL, fw->l, fw->u) != 0) {
    fw->status = PSCG_FOM_STATUS_BOUNDS_REJECTED;
    return;
  }
  if (osqp_update_data_mat(s, NULL, NULL, 0, fw->Ax, NULL, F->nnz_a) != 0) {
    fw->status = PSCG_FOM_STATUS_MATRIX_REJECTED;
    return;
  }
  osqp_solve(s);
  fw->status = (int)s->info->status_val;
  fw->iterations = (int)s->info->iter;
  if (s->info->status_val != OSQP_SOLVED) return;
  if (PSCG_FOM_POLISHING && PSCG_FOM_POLISH_MARGIN < 0) fw->polish = polish(fw, F, s);
  take_solution(fw, s);
  fw->solved = 1;
}

/* With PSCG_FOM_POLISH_MARGIN >= 0 (a generation-time choice; the Python runtime polishes
 * every family): after the ADMM solves, polish only the solved families whose cost is
 * within the margin of the least one (cost <= J_min (1 + margin)).  The others cannot win
 * unless their ADMM cost is off by more than about margin J_min / 2, and polishing is a
 * third of a family's solve at eps 1e-4.  Serial, in family order, after every solve:
 * the results do not depend on the thread count. */
static void polish_near_best(pscg_fom *c) {
  double level = INFINITY;
  int f;
  for (f = 0; f < PSCG_FOM_NFAM; ++f)
    if (c->fam[f].solved && c->fam[f].cost < level) level = c->fam[f].cost;
  level *= 1.0 + PSCG_FOM_POLISH_MARGIN;
  for (f = 0; f < PSCG_FOM_NFAM; ++f) {
    pscg_fom_family_work *fw = &c->fam[f];
    if (!fw->solved || !(fw->cost <= level)) continue;
    fw->polish = polish(fw, &pscg_fom_families[f], pscg_fom_families[f].solver);
    take_solution(fw, pscg_fom_families[f].solver);
  }
}
#endif

/* ---------------------------------------------------------------- 5. the worker pool */
/* One pool per copy of this code (as the OSQP workspaces): n_threads - 1 workers, started
 * by pscg_fom_init, joined by pscg_fom_free.  A tick publishes its controller and bumps
 * `gen` under the mutex; the calling thread and the woken workers then take families
 * (`next`) one at a time until none is left; the calling thread waits until `finished`
 * counts them all.  Every shared member below is read and written under `mu` only (the
 * mutex orders the gathers before the solves and the solves before the choice); the
 * members after the comment belong to the controlling thread. */
typedef struct {
  pthread_mutex_t mu;
  pthread_cond_t go;   /* workers: a new tick (or quit) */
  pthread_cond_t done; /* the calling thread: every family finished */
  unsigned long gen;   /* ticks published */
  int quit, next, finished;
  pscg_fom *job;       /* the controller of the tick in progress */
  /* controlling thread only */
  int active, nworkers;
  pthread_t th[PSCG_FOM_NFAM > 1 ? PSCG_FOM_NFAM - 1 : 1];
  int id[PSCG_FOM_NFAM > 1 ? PSCG_FOM_NFAM - 1 : 1]; /* the workers' numbers, 1.. */
} pscg_fom_pool;

static pscg_fom_pool pool; /* zero: not started */

/* With pool.mu held: solve families while any is left (unlocked during each solve);
 * thread: 0 the calling thread, 1.. a worker. */
static void take_families(int thread) {
  while (pool.next < PSCG_FOM_NFAM) {
    int f = pool.next++;
    pscg_fom *c = pool.job;
    pthread_mutex_unlock(&pool.mu);
    c->fam[f].thread = thread;
    solve_family(c, f);
    pthread_mutex_lock(&pool.mu);
    if (++pool.finished == PSCG_FOM_NFAM) pthread_cond_signal(&pool.done);
  }
}

static void *worker(void *arg) {
  unsigned long seen = 0; /* gen is 0 when the pool starts */
  const int thread = *(const int *)arg;
  pthread_mutex_lock(&pool.mu);
  for (;;) {
    while (!pool.quit && pool.gen == seen) pthread_cond_wait(&pool.go, &pool.mu);
    if (pool.quit) break;
    seen = pool.gen;
    take_families(thread);
  }
  pthread_mutex_unlock(&pool.mu);
  return NULL;
}

static void pool_stop(void) {
  int i;
  if (!pool.active) return;
  pthread_mutex_lock(&pool.mu);
  pool.quit = 1;
  pthread_cond_broadcast(&pool.go);
  pthread_mutex_unlock(&pool.mu);
  for (i = 0; i < pool.nworkers; ++i) pthread_join(pool.th[i], NULL);
  pthread_cond_destroy(&pool.done);
  pthread_cond_destroy(&pool.go);
  pthread_mutex_destroy(&pool.mu);
  pool.active = 0;
  pool.nworkers = 0;
}

static int pool_start(int nworkers) {
  int i;
  if (pthread_mutex_init(&pool.mu, NULL) != 0) return -1;
  if (pthread_cond_init(&pool.go, NULL) != 0) {
    pthread_mutex_destroy(&pool.mu);
    return -1;
  }
  if (pthread_cond_init(&pool.done, NULL) != 0) {
    pthread_cond_destroy(&pool.go);
    pthread_mutex_destroy(&pool.mu);
    return -1;
  }
  pool.gen = 0;
  pool.quit = 0;
  pool.next = pool.finished = PSCG_FOM_NFAM;
  pool.job = NULL;
  pool.nworkers = 0;
  pool.active = 1;
  for (i = 0; i < nworkers; ++i) {
    pool.id[i] = i + 1;
    if (pthread_create(&pool.th[i], NULL, worker, &pool.id[i]) != 0) {
      pool_stop();
      return -1;
    }
    pool.nworkers++;
  }
  return 0;
}

/* Solve every family: in this thread, or with the pool's workers. */
static void solve_all(pscg_fom *c) {
  int f;
  if (!pool.active || pool.nworkers == 0) {
    for (f = 0; f < PSCG_FOM_NFAM; ++f) {
      c->fam[f].thread = 0;
      solve_family(c, f);
    }
    return;
  }
  pthread_mutex_lock(&pool.mu);
  pool.job = c;
  pool.next = 0;
  pool.finished = 0;
  pool.gen++;
  pthread_cond_broadcast(&pool.go);
  take_families(0);
  while (pool.finished < PSCG_FOM_NFAM) pthread_cond_wait(&pool.done, &pool.mu);
  pool.job = NULL;
  pthread_mutex_unlock(&pool.mu);
}

int pscg_fom_init(pscg_fom *c, const pscg_fom_settings *s) {
  pscg_fom_settings d;
  int f, nworkers;
  if (!c) return PSCG_FOM_EARG;
  if (!s) {
    pscg_fom_default_settings(&d);
    s = &d;
  }
  if (!settings_ok(s)) return PSCG_FOM_ESETTINGS;
  nworkers = s->n_threads - 1;
  if (pool.active && pool.nworkers != nworkers) pool_stop(); /* idle: no tick runs */
  memset(c, 0, sizeof *c);
  c->settings = *s;
#if PSCG_FOM_HPIPM
  /* HPIPM's objects in each family's memory (created afresh: no state survives init) */
  for (f = 0; f < PSCG_FOM_NFAM; ++f)
    if (pscg_fom_hpipm_setup(&c->fam[f], &pscg_fom_families[f]) != 0) return PSCG_FOM_EHPIPM;
#else
  /* As after osqp_setup: iterates at zero, rho at its initial value (re-factorises). */
  for (f = 0; f < PSCG_FOM_NFAM; ++f) {
    OSQPSolver *sv = pscg_fom_families[f].solver;
    osqp_cold_start(sv);
    if (osqp_update_rho(sv, PSCG_FOM_OSQP_RHO) != 0) return PSCG_FOM_EOSQP;
  }
#endif
  if (nworkers > 0 && !pool.active && pool_start(nworkers) != 0) {
    pscg_fom_owner = NULL; /* the workspaces were reset: no struct may tick them */
    return PSCG_FOM_ETHREAD;
  }
  pscg_fom_owner = c;
  return PSCG_FOM_OK;
}

int pscg_fom_free(pscg_fom *c) {
  if (!c) return PSCG_FOM_EARG;
  if (c != pscg_fom_owner) return PSCG_FOM_EOWNER;
  pool_stop();
  pscg_fom_owner = NULL;
  return PSCG_FOM_OK;
}

/* ---------------------------------------------------------------- 4. the tick */
static int all_finite(const double *v, int n) {
  int i;
  for (i = 0; i < n; ++i)
    if (!isfinite(v[i])) return 0;
  return 1;
}

int pscg_fom_tick(pscg_fom *c, const double *x0, const double *Xs, const double *Us, pscg_fom_result *r) {
  const pscg_fom_settings *s;
  double lo[NU], hi[NU];
  int f, n, k, best = -1, err;
  if (!c || !x0 || !Xs || !Us || !r) return PSCG_FOM_EARG;
  if (c != pscg_fom_owner) return PSCG_FOM_EOWNER;
  if (!all_finite(x0, NX) || !all_finite(Xs, NX * (N + 1)) || !all_finite(Us, NU * N)) return PSCG_FOM_EINPUT;
  s = &c->settings;
  if ((err = fill(c, x0, Xs, Us)) != PSCG_FOM_OK) return err;
  lo[0] = s->v_n_min;
  lo[1] = -s->v_t_max;
  hi[0] = s->v_n_max;
  hi[1] = s->v_t_max;
  c->ticks++;
  for (f = 0; f < PSCG_FOM_NFAM; ++f) gather(c, f);
  solve_all(c);
#if !PSCG_FOM_HPIPM
  if (PSCG_FOM_POLISHING && PSCG_FOM_POLISH_MARGIN >= 0) polish_near_best(c);
#endif
  for (f = 0; f < PSCG_FOM_NFAM; ++f) { /* in family order, whichever thread solved it */
    const pscg_fom_family_work *fw = &c->fam[f];
    r->cost[f] = fw->cost;
    r->status[f] = fw->status;
    r->iterations[f] = fw->iterations;
    r->polish[f] = fw->polish;
    if (fw->thread) c->worker_solves++;
    if (!fw->solved) {
      c->family_failures[f]++;
      continue;
    }
    if (best < 0 || r->cost[f] < r->cost[best]) best = f; /* first of equal costs, as min() */
  }
  if (best >= 0) {
    for (n = 0; n < N; ++n)
      for (k = 0; k < NU; ++k) {
        double v = Us[NU * n + k] + c->fam[best].z[NX * N + NU * n + k];
        c->plan[NU * n + k] = v < lo[k] ? lo[k] : (v > hi[k] ? hi[k] : v);
      }
    c->have_plan = 1;
    c->plan_step = 0;
    r->u[0] = c->plan[0];
    r->u[1] = c->plan[1];
    r->family = best;
    r->fallback = PSCG_FOM_FALLBACK_NONE;
    return PSCG_FOM_OK;
  }
  /* no family solved: the previous plan's next input if within bounds, else v_n_min straight */
  c->fallbacks++;
  c->plan_step++;
  r->family = -1;
  if (c->have_plan && c->plan_step < N) {
    const double *v = c->plan + NU * c->plan_step;
    if (v[0] >= lo[0] - 1e-12 && v[0] <= hi[0] + 1e-12 && v[1] >= lo[1] - 1e-12 && v[1] <= hi[1] + 1e-12) {
      r->u[0] = v[0];
      r->u[1] = v[1];
      r->fallback = PSCG_FOM_FALLBACK_PREVIOUS_PLAN;
      return PSCG_FOM_OK;
    }
  }
  r->u[0] = s->v_n_min;
  r->u[1] = 0.0;
  r->fallback = PSCG_FOM_FALLBACK_V_N_MIN;
  return PSCG_FOM_OK;
}

int pscg_fom_plan(const pscg_fom *c, double *u_plan) {
  int i;
  if (!c || !u_plan || !c->have_plan) return -1;
  for (i = 0; i < NU * N; ++i) u_plan[i] = c->plan[i];
  return 0;
}

const char *pscg_fom_family_name(int f) {
  return f >= 0 && f < PSCG_FOM_NFAM ? pscg_fom_families[f].name : NULL;
}

const char *pscg_fom_family_schedule(int f) {
  return f >= 0 && f < PSCG_FOM_NFAM ? pscg_fom_families[f].schedule : NULL;
}

unsigned long pscg_fom_sizeof(void) { return (unsigned long)sizeof(pscg_fom); }

int pscg_fom_dims(int *n, int *nfam, int *nz) {
  if (n) *n = N;
  if (nfam) *nfam = PSCG_FOM_NFAM;
  if (nz) *nz = NZ;
  return 0;
}
