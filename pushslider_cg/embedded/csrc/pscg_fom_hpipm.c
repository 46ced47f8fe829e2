/* pscg_fom_hpipm.c: one family's QP solved by HPIPM (the HPIPM engine of pscg_fom.c).
 *
 * The family's QP (pushslider_cg/mpc/qp.py QPTemplate, in its characteristic units) is
 * HPIPM's stage-wise OCP QP as pushslider_cg/embedded/hpipm_codegen.py lays it out: stage 0
 * has no state (x_bar_0 is in b_0), stages 1..N-1 four states and two inputs, stage N four
 * states; the dynamics, the cone rows (C_k, D_k, ug_k; lg_k masked), the input box (idxbu =
 * [0, 1]) and the contact bound (idxbx = [3]).  Per tick:
 *   gather:  every number of the stage data from the buffer (the generated affine gathers);
 *   solve:   the data written into HPIPM's qp stage by stage (the cost, the bound indices and
 *            the masks were set at init and never change), partial condensing to
 *            PSCG_FOM_HPIPM_BLOCKS stages (d_part_cond_qp_cond), the IPM
 *            (d_ocp_qp_ipm_solve), the solution expanded back to N stages; with
 *            PSCG_FOM_HPIPM_WARM_START the IPM starts from the family's last solution
 *            (HPIPM's primal warm start: fewer iterations, measured), except after a
 *            failed solve, whose point is no guide: the next solve is cold;
 *   check:   only HPIPM's SUCCESS is a candidate, and SPEED_ABS decides SUCCESS on the
 *            complementarity alone, so the point is checked against the primal residuals
 *            of the uncondensed QP (as pushslider_cg/embedded/hpipm_qp.py does): a
 *            violation beyond PSCG_FOM_HPIPM_TOL_RES (1 + max |z_hat|) fails the family.
 * Everything lives in the family's pscg_fom_family_work (HPIPM's objects in its `mem`):
 * no allocation, no global, so families may be solved on different threads at once.
 */
#include <math.h>
#include <string.h>

#include "pscg_fom_internal.h"
#include "hpipm_common.h"
#include "hpipm_d_ocp_qp.h"
#include "hpipm_d_ocp_qp_dim.h"
#include "hpipm_d_ocp_qp_ipm.h"
#include "hpipm_d_ocp_qp_sol.h"
#include "hpipm_d_part_cond.h"

#define N PSCG_FOM_N
#define NX PSCG_NX
#define NU PSCG_NU
#define T PSCG_FOM_TERMS
#define ALIGN 64 /* hpipm_codegen.ALIGN: the carving rule the generated size was computed with */

/* The next ALIGN-aligned block of `size` bytes from *p, or NULL beyond end. */
static void *carve(char **p, const char *end, size_t size) {
  size_t a = ((size_t)*p + ALIGN - 1) / ALIGN * ALIGN;
  char *q = (char *)a;
  size = (size + ALIGN - 1) / ALIGN * ALIGN;
  if (q > end || (size_t)(end - q) < size) return NULL;
  *p = q + size;
  return q;
}

int pscg_fom_hpipm_setup(pscg_fom_family_work *fw, const pscg_fom_family *F) {
  char *p = (char *)fw->mem, *end = (char *)fw->mem + sizeof fw->mem;
  struct d_ocp_qp_dim *dim, *solve_dim;
  struct d_ocp_qp *qp;
  struct d_ocp_qp_ipm_arg *arg;
  void *m;
  int ns[N + 1], k, i;
  int iter_max = PSCG_FOM_HPIPM_ITER_MAX, warm = PSCG_FOM_HPIPM_WARM_START;
  double tol_comp = PSCG_FOM_HPIPM_TOL_COMP;
  double Q[NX * NX], R[NU * NU], zero[NX * NU + NX + NU], mask0[NX];
  int idxbu[NU] = {0, 1}, idxbx[1] = {3}, diag = 1;

  for (k = 0; k <= N; ++k) ns[k] = 0;
  if (!(dim = carve(&p, end, d_ocp_qp_dim_strsize())) || !(m = carve(&p, end, d_ocp_qp_dim_memsize(N)))) return -1;
  d_ocp_qp_dim_create(N, dim, m);
  /* HPIPM takes int * for read-only arrays: the generated tables are const, copies are not needed
   * (HPIPM copies the dims into its own memory) */
  d_ocp_qp_dim_set_all((int *)F->nx, (int *)F->nu, (int *)F->nbx, (int *)F->nbu, (int *)F->ng, ns, dim);
  if (!(qp = carve(&p, end, d_ocp_qp_strsize())) || !(m = carve(&p, end, d_ocp_qp_memsize(dim)))) return -1;
  d_ocp_qp_create(dim, qp, m);
  if (!(fw->sol = carve(&p, end, d_ocp_qp_sol_strsize())) || !(m = carve(&p, end, d_ocp_qp_sol_memsize(dim))))
    return -1;
  d_ocp_qp_sol_create(dim, fw->sol, m);
  fw->dim = dim;
  fw->qp = qp;
  solve_dim = dim;
#if PSCG_FOM_HPIPM_BLOCKS > 0
  {
    const int N2 = PSCG_FOM_HPIPM_BLOCKS;
    struct d_ocp_qp_dim *dim2;
    struct d_part_cond_qp_arg *pa;
    struct d_part_cond_qp_ws *pw;
    if (!(fw->block = carve(&p, end, sizeof(int) * (N2 + 1)))) return -1;
    d_part_cond_qp_compute_block_size(N, N2, fw->block);
    if (!(dim2 = carve(&p, end, d_ocp_qp_dim_strsize())) || !(m = carve(&p, end, d_ocp_qp_dim_memsize(N2))))
      return -1;
    d_ocp_qp_dim_create(N2, dim2, m);
    d_part_cond_qp_compute_dim(dim, fw->block, dim2);
    if (!(fw->qp2 = carve(&p, end, d_ocp_qp_strsize())) || !(m = carve(&p, end, d_ocp_qp_memsize(dim2)))) return -1;
    d_ocp_qp_create(dim2, fw->qp2, m);
    if (!(fw->sol2 = carve(&p, end, d_ocp_qp_sol_strsize())) || !(m = carve(&p, end, d_ocp_qp_sol_memsize(dim2))))
      return -1;
    d_ocp_qp_sol_create(dim2, fw->sol2, m);
    if (!(pa = carve(&p, end, sizeof *pa)) || !(m = carve(&p, end, d_part_cond_qp_arg_memsize(N2)))) return -1;
    d_part_cond_qp_arg_create(N2, pa, m);
    d_part_cond_qp_arg_set_default(pa);
    if (!(pw = carve(&p, end, sizeof *pw)) ||
        !(m = carve(&p, end, d_part_cond_qp_ws_memsize(dim, fw->block, dim2, pa))))
      return -1;
    d_part_cond_qp_ws_create(dim, fw->block, dim2, pa, pw, m);
    /* only the primal solution is read (u, x): the expansion skips the multipliers */
    d_part_cond_qp_arg_set_comp_dual_sol_eq(0, pa);
    d_part_cond_qp_arg_set_comp_dual_sol_ineq(0, pa);
    fw->dim2 = dim2;
    fw->pc_arg = pa;
    fw->pc_ws = pw;
    solve_dim = dim2;
  }
#endif
  if (!(arg = carve(&p, end, d_ocp_qp_ipm_arg_strsize())) ||
      !(m = carve(&p, end, d_ocp_qp_ipm_arg_memsize(solve_dim))))
    return -1;
  d_ocp_qp_ipm_arg_create(solve_dim, arg, m);
  d_ocp_qp_ipm_arg_set_default((enum hpipm_mode)PSCG_FOM_HPIPM_MODE, arg);
  d_ocp_qp_ipm_arg_set_iter_max(&iter_max, arg); /* before the workspace: it sizes the statistics */
  d_ocp_qp_ipm_arg_set_tol_comp(&tol_comp, arg);
  d_ocp_qp_ipm_arg_set_warm_start(&warm, arg);
  if (!(fw->ws = carve(&p, end, d_ocp_qp_ipm_ws_strsize())) ||
      !(m = carve(&p, end, d_ocp_qp_ipm_ws_memsize(solve_dim, arg))))
    return -1;
  d_ocp_qp_ipm_ws_create(solve_dim, arg, fw->ws, m);
  fw->arg = arg;

  /* the data that never changes: the cost (S, q, r stay at create's zeros; Q, R diagonal, which
   * the condensing exploits), the bound indices, the cone rows' lower sides switched off */
  memset(zero, 0, sizeof zero);
  memset(mask0, 0, sizeof mask0);
  for (k = 0; k <= N; ++k) {
    d_ocp_qp_set_diag_H_flag(k, &diag, qp);
    if (F->nx[k]) {
      memset(Q, 0, sizeof Q);
      for (i = 0; i < NX; ++i) Q[i * NX + i] = F->qdiag[NX * (k - 1) + i];
      d_ocp_qp_set_Q(k, Q, qp);
    }
    if (F->nu[k]) {
      memset(R, 0, sizeof R);
      for (i = 0; i < NU; ++i) R[i * NU + i] = F->rdiag[NU * k + i];
      d_ocp_qp_set_R(k, R, qp);
      d_ocp_qp_set_idxbu(k, idxbu, qp);
    }
    if (F->nbx[k]) d_ocp_qp_set_idxbx(k, idxbx, qp);
    if (F->ng[k]) {
      d_ocp_qp_set_lg(k, zero, qp);
      d_ocp_qp_set_lg_mask(k, mask0, qp);
    }
  }
  return 0;
}

void pscg_fom_hpipm_gather(const double *b, pscg_fom_family_work *fw, const pscg_fom_family *F) {
  int j;
  for (j = 0; j < F->nsd; ++j) {
    const double *c = F->c + T * j;
    const int *i = F->i + T * j;
#if PSCG_FOM_TERMS == 3
    fw->sd[j] = ((c[0] * b[i[0]] + c[2] * b[i[2]]) + c[1] * b[i[1]] + F->c0[j]) * F->s[j];
#else
    double v = F->c0[j];
    int k;
    for (k = 0; k < T; ++k) v += c[k] * b[i[k]];
    fw->sd[j] = v * F->s[j];
#endif
  }
  for (j = 0; j < 2 * PSCG_FOM_FS_ROWS; ++j) {
    const double *c = F->fsb_c + T * j;
    const int *i = F->fsb_i + T * j;
    double v = F->fsb_c0[j];
    int k;
    fw->fs_g[j] = F->fsg_c[j] * b[F->fsg_i[j]] + F->fsg_c0[j];
    for (k = 0; k < T; ++k) v += c[k] * b[i[k]];
    fw->fs_b[j] = v;
  }
}

/* The largest violation of the dynamics and the constraints by zhat (scaled units), over
 * the stage data as gathered (the QP HPIPM was given, before condensing). */
static double violation(const pscg_fom_family_work *fw, const pscg_fom_family *F) {
  const double *z = fw->zhat;
  double worst = 0.0;
  int k, r, i;
  for (k = 0; k <= N; ++k) {
    const int *o = F->off + PSCG_FOM_SD_FIELDS * k;
    const int nx = F->nx[k], nu = F->nu[k], ng = F->ng[k];
    const double *x = k ? z + NX * (k - 1) : NULL, *u = nu ? z + NX * N + NU * k : NULL;
    if (k < N) { /* x_{k+1} - A_k x_k - B_k u_k - b_k, column-major A_k, B_k */
      const double *A = fw->sd + o[PSCG_FOM_SD_A], *B = fw->sd + o[PSCG_FOM_SD_B], *bv = fw->sd + o[PSCG_FOM_SD_BV];
      const double *xn = z + NX * k;
      for (r = 0; r < NX; ++r) {
        double v = xn[r] - bv[r];
        for (i = 0; i < nx; ++i) v -= A[r + NX * i] * x[i];
        for (i = 0; i < nu; ++i) v -= B[r + NX * i] * u[i];
        if (!(fabs(v) <= worst)) worst = fabs(v); /* nan: propagates as a failure */
      }
      for (i = 0; i < nu; ++i) {
        double lo = fw->sd[o[PSCG_FOM_SD_LBU] + i] - u[i], up = u[i] - fw->sd[o[PSCG_FOM_SD_UBU] + i];
        if (!(lo <= worst)) worst = lo;
        if (!(up <= worst)) worst = up;
      }
      for (r = 0; r < ng; ++r) { /* C_k x_k + D_k u_k <= ug_k, column-major ng x n */
        const double *Cm = fw->sd + o[PSCG_FOM_SD_C], *Dm = fw->sd + o[PSCG_FOM_SD_D];
        double v = -fw->sd[o[PSCG_FOM_SD_UG] + r];
        for (i = 0; i < nx; ++i) v += Cm[r + ng * i] * x[i];
        for (i = 0; i < nu; ++i) v += Dm[r + ng * i] * u[i];
        if (!(v <= worst)) worst = v;
      }
    }
    if (F->nbx[k]) {
      double lo = fw->sd[o[PSCG_FOM_SD_LBX]] - x[3], up = x[3] - fw->sd[o[PSCG_FOM_SD_UBX]];
      if (!(lo <= worst)) worst = lo;
      if (!(up <= worst)) worst = up;
    }
  }
  return worst;
}

/* The IPM's start for the next solve: warm (PSCG_FOM_HPIPM_WARM_START) unless this one failed. */
static void next_start(pscg_fom_family_work *fw, int failed) {
#if PSCG_FOM_HPIPM_WARM_START
  int warm = failed ? 0 : PSCG_FOM_HPIPM_WARM_START;
  d_ocp_qp_ipm_arg_set_warm_start(&warm, fw->arg);
#else
  (void)fw;
  (void)failed;
#endif
}

static const int status_code[5] = {1, PSCG_FOM_STATUS_HPIPM_MAX_ITER, PSCG_FOM_STATUS_HPIPM_MIN_STEP,
                                   PSCG_FOM_STATUS_HPIPM_NAN_SOL, PSCG_FOM_STATUS_HPIPM_INCONS_EQ};

void pscg_fom_hpipm_solve(pscg_fom_family_work *fw, const pscg_fom_family *F) {
  struct d_ocp_qp *qp = fw->qp;
  double *sd = fw->sd, J = 0.0, zmax = 0.0;
  int k, j, status = -1, iter = 0;
  for (k = 0; k <= N; ++k) {
    const int *o = F->off + PSCG_FOM_SD_FIELDS * k;
    if (k < N) {
      if (F->nx[k]) d_ocp_qp_set_A(k, sd + o[PSCG_FOM_SD_A], qp);
      d_ocp_qp_set_B(k, sd + o[PSCG_FOM_SD_B], qp);
      d_ocp_qp_set_b(k, sd + o[PSCG_FOM_SD_BV], qp);
      d_ocp_qp_set_lbu(k, sd + o[PSCG_FOM_SD_LBU], qp);
      d_ocp_qp_set_ubu(k, sd + o[PSCG_FOM_SD_UBU], qp);
    }
    if (F->ng[k]) {
      if (F->nx[k]) d_ocp_qp_set_C(k, sd + o[PSCG_FOM_SD_C], qp);
      d_ocp_qp_set_D(k, sd + o[PSCG_FOM_SD_D], qp);
      d_ocp_qp_set_ug(k, sd + o[PSCG_FOM_SD_UG], qp);
    }
    if (F->nbx[k]) {
      d_ocp_qp_set_lbx(k, sd + o[PSCG_FOM_SD_LBX], qp);
      d_ocp_qp_set_ubx(k, sd + o[PSCG_FOM_SD_UBX], qp);
    }
  }
#if PSCG_FOM_HPIPM_BLOCKS > 0
  d_part_cond_qp_cond(qp, fw->qp2, fw->pc_arg, fw->pc_ws);
  d_ocp_qp_ipm_solve(fw->qp2, fw->sol2, fw->arg, fw->ws);
#else
  d_ocp_qp_ipm_solve(qp, fw->sol, fw->arg, fw->ws);
#endif
  d_ocp_qp_ipm_get_status(fw->ws, &status);
  d_ocp_qp_ipm_get_iter(fw->ws, &iter);
  fw->iterations = iter;
  fw->status = status >= 0 && status < 5 ? status_code[status] : PSCG_FOM_STATUS_HPIPM_NAN_SOL;
  next_start(fw, 1); /* until the point passes every check below */
  if (status != SUCCESS) return;
#if PSCG_FOM_HPIPM_BLOCKS > 0
  d_part_cond_qp_expand_sol(qp, fw->sol2, fw->sol, fw->pc_arg, fw->pc_ws);
#endif
  for (k = 1; k <= N; ++k) d_ocp_qp_sol_get_x(k, fw->sol, fw->zhat + NX * (k - 1));
  for (k = 0; k < N; ++k) d_ocp_qp_sol_get_u(k, fw->sol, fw->zhat + NX * N + NU * k);
  for (j = 0; j < PSCG_FOM_NZ; ++j) {
    double a = fabs(fw->zhat[j]);
    if (!(a <= zmax)) zmax = a; /* nan: below */
  }
  if (!isfinite(zmax)) {
    fw->status = PSCG_FOM_STATUS_HPIPM_NAN_SOL;
    return;
  }
  if (!(violation(fw, F) <= PSCG_FOM_HPIPM_TOL_RES * (1.0 + zmax))) {
    fw->status = PSCG_FOM_STATUS_HPIPM_RESIDUAL;
    return;
  }
  for (k = 0; k < N; ++k) { /* J_hat = 1/2 z_hat' P_hat z_hat, P_hat diagonal (the generated Q_k, R_k) */
    for (j = 0; j < NX; ++j) J += F->qdiag[NX * k + j] * fw->zhat[NX * k + j] * fw->zhat[NX * k + j];
    for (j = 0; j < NU; ++j) J += F->rdiag[NU * k + j] * fw->zhat[NX * N + NU * k + j] * fw->zhat[NX * N + NU * k + j];
  }
  next_start(fw, 0);
  fw->cost = 0.5 * J * pscg_fom_cost_unit;
  for (j = 0; j < PSCG_FOM_NZ; ++j) fw->z[j] = fw->zhat[j] * pscg_fom_col_unit[j];
  fw->solved = 1;
}
