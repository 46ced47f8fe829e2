/* pscg_fom_internal.h: the per-family tables emitted by controller_codegen.py
 * (pscg_fom_tables.c) and read by pscg_fom.c.  Not part of the controller's API. */
#ifndef PSCG_FOM_INTERNAL_H
#define PSCG_FOM_INTERNAL_H

#include "pscg_fom.h"

#if PSCG_FOM_HPIPM
/* The HPIPM engine: one family's stage-wise QP (pushslider_cg/embedded/hpipm_codegen.py).
 * Entry j of the stage data: sd[j] = (c0[j] + sum_k c[T j + k] buf[i[T j + k]]) * s[j], T
 * terms; stage k's field q (PSCG_FOM_SD_*) starts at sd + off[PSCG_FOM_SD_FIELDS k + q]. */
#define PSCG_FOM_SD_A 0
#define PSCG_FOM_SD_B 1
#define PSCG_FOM_SD_BV 2
#define PSCG_FOM_SD_C 3
#define PSCG_FOM_SD_D 4
#define PSCG_FOM_SD_UG 5
#define PSCG_FOM_SD_LBU 6
#define PSCG_FOM_SD_UBU 7
#define PSCG_FOM_SD_LBX 8
#define PSCG_FOM_SD_UBX 9
#define PSCG_FOM_SD_FIELDS 10

typedef struct {
  const char *name;     /* family name, e.g. "M1" */
  const char *schedule; /* run-length label of its mode schedule */
  int nsd;              /* stage-data entries */
  const int *nx, *nu, *nbx, *nbu, *ng; /* per stage 0..N */
  const int *off;       /* (N+1) x PSCG_FOM_SD_FIELDS */
  const double *c0, *c, *s;
  const int *i;
  const double *qdiag;  /* Q_k's diagonal, k = 1..N (4 each) */
  const double *rdiag;  /* R_k's diagonal, k = 0..N-1 (2 each) */
  /* The first step's half-planes (qp.py first_step_table) in SI: g = sign * (coefficients,
   * fs_g: 1-term gathers), h = hpad + sum hcoef * (bounds, fs_b: T-term gathers). */
  const double *fsg_c0, *fsg_c, *fsb_c0, *fsb_c;
  const int *fsg_i, *fsb_i;
  const double *fs_sign, *fs_hcoef, *fs_hpad;
} pscg_fom_family;

/* pscg_fom_hpipm.c: carve and create family f's HPIPM objects in fw->mem and set the data
 * that never changes (cost, bound indices, masks); 0, or -1 when mem is too small. */
int pscg_fom_hpipm_setup(pscg_fom_family_work *fw, const pscg_fom_family *F);
/* The stage data and the first step's numbers from the buffer. */
void pscg_fom_hpipm_gather(const double *buf, pscg_fom_family_work *fw, const pscg_fom_family *F);
/* Solve fw's QP: sets status, iterations and, on success only, solved = 1, cost and z. */
void pscg_fom_hpipm_solve(pscg_fom_family_work *fw, const pscg_fom_family *F);
#else
#include "osqp.h"

/* Entry j of a gather: c0[j] + sum_k c[T j + k] * buf[idx[T j + k]], T terms, summed in
 * the order of pushslider_cg/qp.py (_Affine.eval). */
typedef struct {
  const char *name;     /* family name, e.g. "M1" */
  const char *schedule; /* run-length label of its mode schedule, e.g. "up1-stick34" */
  int m;                /* constraint rows */
  int nnz_a;            /* nonzeros of A (CSC order of the OSQP workspace) */
  const double *a_c0, *a_c;
  const int *a_i;       /* 1 term per nonzero */
  const double *a_s;    /* A's unit scaling: Ax[j] = (gather j) * a_s[j] */
  const double *r;      /* the rows' unit scaling: l[j] = (gather j) * r[j], u alike */
  /* The first step's half-planes on u_bar_0 (qp.py first_step_halfplanes), in SI units:
   * row k: sign[k] * (Ax[gpos[2k]] u0 + Ax[gpos[2k+1]] u1) <= sum_c hcoef[2k+c] *
   * bound[hidx[2k+c]] + hpad[k], bound = [l, u]; index -1: none. */
  const int *fs_gpos;
  const double *fs_sign;
  const int *fs_hidx;
  const double *fs_hcoef, *fs_hpad;
  const double *l_c0, *l_c, *u_c0, *u_c;
  const int *l_i, *u_i; /* PSCG_FOM_TERMS terms per row */
  /* Polishing: the full KKT matrix [P + sigma I, A'; A, -sigma I] (n + m), permuted by a
   * fill-reducing order, upper triangle in CSC.  perm[p] = unpermuted index at position p
   * (0..n-1 variables, n + j row j), iperm its inverse.  src[e] >= 0: P nonzero src[e];
   * src[e] >= PSCG_FOM_SRC_A: A nonzero src[e] - PSCG_FOM_SRC_A; -1: diagonal only. */
  int nk, nnz_k;
  const int *k_p, *k_i, *k_src, *perm, *iperm;
  OSQPSolver *solver;   /* the family's generated workspace */
} pscg_fom_family;

#define PSCG_FOM_SRC_A 1000000
#endif

extern const pscg_fom_family pscg_fom_families[PSCG_FOM_NFAM];
/* The QPs are solved in characteristic units (pushslider_cg/qp.py QPUnits): the solution
 * is z = pscg_fom_col_unit .* z_hat and the cost pscg_fom_cost_unit * cost_hat (all ones
 * when OSQP's own scaling is used instead). */
extern const double pscg_fom_col_unit[PSCG_FOM_NZ];
extern const double pscg_fom_cost_unit;

#endif /* PSCG_FOM_INTERNAL_H */
