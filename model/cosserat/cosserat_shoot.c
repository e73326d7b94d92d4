/* cosserat_shoot.c: the shooting residual and its forward-sensitivity
 * Jacobian.
 *
 * Unknowns z: the wrench the rod carries just beyond the base disk (force,
 * moment, base frame) and three multipliers per locked portion. The rod is
 * integrated disk by disk (cosserat_rod.c maps each subsegment from its base
 * frame, with the derivatives of its end state); at disk j the wrench drops
 * by the disk's load,
 *   w_{j+1} = R_j^T (w_j^- - D_j),
 * D_j = disk and mechanism weight, point loads and, with tendons through the
 * disks, the tendons' forces (cosserat_disk.c). A tendon's force at a disk
 * it passes through depends on where the next hole is, which depends on
 * w_{j+1}: each disk is an implicit 6-equation problem, solved by Newton on
 * the next subsegment's map, and differentiated by the implicit function
 * theorem (so the Jacobian stays exact). Capstan friction carries each
 * tendon's tension and its derivative from disk to disk.
 *
 * Residual: the tip balance w_n^- - D_n = 0 (force times the robot's length
 * and moment, N*m, tip frame), then each portion's held values (bending-
 * angle vector and twist, scaled to N*m as the PCC model's rows).
 */
#include <math.h>
#include <string.h>

#include "cosserat_internal.h"
#include "tdcr_math.h"

static double disk_mass(const tdcr_robot* r, int i) {
  return r->disk_mass[i] + (tdcr_robot_has_lock(r, i) ? r->lock_mass : 0.0);
}

void cos_seg_setup(const tdcr_robot* r, const tdcr_cosserat_data* d, int j, cos_seg* sg) {
  const cos_work* wk = d->work;
  memset(sg, 0, sizeof *sg);
  sg->l = r->seg_length;
  sg->n_step = d->opts.steps_per_subsegment;
  sg->ext = d->opts.shear_extension;
  double ro = r->r_central, ri = r->r_central_in;
  double Ac = 3.14159265358979323846 * (ro * ro - ri * ri);
  double Jc = 0.5 * 3.14159265358979323846 * (ro * ro * ro * ro - ri * ri * ri * ri);
  sg->EI_c = r->EI_c;
  sg->EI_b = d->opts.passive_backbones ? r->EI_b : 0.0;
  sg->GJ = d->opts.passive_backbones ? r->GJ : r->shear * Jc;
  sg->Kse[0] = sg->Kse[1] = r->shear * Ac;
  sg->Kse[2] = r->youngs * Ac;
  sg->n_bb = r->n_backbone;
  sg->rb = r->pitch_backbone;
  double cm = 0.0, sm = 0.0;
  for (int b = 0; b < sg->n_bb; b++) {
    sg->cb[b] = cos(r->backbone_angle[b]);
    sg->sb[b] = sin(r->backbone_angle[b]);
    cm += sg->cb[b] / sg->n_bb;
    sm += sg->sb[b] / sg->n_bb;
  }
  double G[4] = {0, 0, 0, 0};
  for (int b = 0; b < sg->n_bb; b++) {
    double g0 = sg->cb[b] - cm, g1 = sg->sb[b] - sm;
    G[0] += g0 * sg->cb[b];
    G[1] += g0 * sg->sb[b];
    G[2] += g1 * sg->cb[b];
    G[3] += g1 * sg->sb[b];
  }
  double det = G[0] * G[3] - G[1] * G[2];
  for (int b = 0; b < sg->n_bb; b++) {
    double g0 = sg->cb[b] - cm, g1 = sg->sb[b] - sm;
    /* c = -G^-1 sum_b g_b l_b / r_bb (the PCC model's bending-angle vector) */
    sg->a[b][0] = -(G[3] * g0 - G[1] * g1) / (det * sg->rb);
    sg->a[b][1] = -(-G[2] * g0 + G[0] * g1) / (det * sg->rb);
  }
  sg->locked = wk->portion_of[j] >= 0;
  if (d->opts.tendons == TDCR_COSSERAT_CONTINUOUS)
    for (int k = 0; k < r->n_tendon; k++) {
      if (r->tendon_end[k] < j || d->tension[k] == 0.0) continue;
      cos_cable* c = sg->cable + sg->n_cable++;
      c->r[0] = r->pitch_tendon * cos(r->tendon_angle[k]);
      c->r[1] = r->pitch_tendon * sin(r->tendon_angle[k]);
      c->tau = d->tension[k];
    }
  if (sg->locked)
    for (int b = 0; b < sg->n_bb; b++) {
      cos_cable* c = sg->cable + sg->n_cable++;
      c->r[0] = sg->rb * sg->cb[b];
      c->r[1] = sg->rb * sg->sb[b];
      c->dtau[0] = sg->a[b][0];
      c->dtau[1] = sg->a[b][1];
    }
}

/* ------------------------------------------------------------ helpers */

static void mv(double r[3], const double A[9], const double x[3]) {
  for (int i = 0; i < 3; i++) r[i] = A[3 * i] * x[0] + A[3 * i + 1] * x[1] + A[3 * i + 2] * x[2];
}
static void mtv(double r[3], const double A[9], const double x[3]) {
  for (int i = 0; i < 3; i++) r[i] = A[i] * x[0] + A[3 + i] * x[1] + A[6 + i] * x[2];
}
static void mm(double C[9], const double A[9], const double B[9]) {
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      C[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
}
static void crs(double r[3], const double a[3], const double b[3]) {
  double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2],
         z = a[0] * b[1] - a[1] * b[0];
  r[0] = x;
  r[1] = y;
  r[2] = z;
}

typedef struct shoot_ctx {
  const tdcr_robot* r;
  tdcr_cosserat_data* d;
  const double* z;
  int nz, nt, jac;
  double hr[TDCR_MAX_TENDONS][3]; /* hole offsets in the disk frame */
} shoot_ctx;

static const double* lam_of(const shoot_ctx* s, int j, double zero[3]) {
  const cos_work* wk = s->d->work;
  int p = wk->portion_of[j];
  return p >= 0 ? s->z + 6 + 3 * p : zero;
}

/* the map of subsegment j at start wrench y; with its Jacobian's columns
 * when the shooting's Jacobian or a disk balance needs them */
static int seg_map(const shoot_ctx* s, int j, const double y[6], int need) {
  cos_work* wk = s->d->work;
  cos_seg sg;
  double zero[3] = {0, 0, 0};
  cos_seg_setup(s->r, s->d, j, &sg);
  int ncol = s->jac ? (sg.locked ? 9 : 6) : (need ? 6 : 0);
  return cos_seg_map(&sg, y, lam_of(s, j, zero), ncol, wk->map + j);
}

/* Tendon loads on disk j (world, moment about its centre) for the next
 * subsegment's map already in wk->map[j+1] when some tendon passes. With
 * dL (nullable): dL[k] the 6 x 10 derivatives w.r.t. (a, b, n, T_in) of
 * tendon k, and dTo[k] (1 x 10). */
static void tendon_loads(const shoot_ctx* s, int j, double D[6], double* To, double (*dL)[60],
                         double (*dTo)[10], double hn[][3], double fk[][3]) {
  const tdcr_robot* r = s->r;
  cos_work* wk = s->d->work;
  const double* P = s->d->pos + 3 * j;
  const double* R = s->d->rot + 9 * j;
  const double* Pp = s->d->pos + 3 * (j - 1);
  const double* Rp = s->d->rot + 9 * (j - 1);
  double nrm[3] = {R[2], R[5], R[8]};
  memset(D, 0, 6 * sizeof(double));
  for (int k = 0; k < s->nt; k++) {
    double Tin = wk->T[j * s->nt + k];
    To[k] = 0.0;
    if (r->tendon_end[k] < j || Tin == 0.0) continue;
    int pass = j < r->tendon_end[k];
    double h[3], hp[3], arm[3], a[3], b[3] = {0, 0, 1}, f[3], dF[30], mo[3];
    mv(arm, R, s->hr[k]);
    mv(hp, Rp, s->hr[k]);
    for (int i = 0; i < 3; i++) {
      h[i] = P[i] + arm[i];
      a[i] = h[i] - (Pp[i] + hp[i]);
    }
    if (pass) {
      const double* o = wk->map[j + 1].o;
      double loc[3], w[3];
      mv(loc, o + 3, s->hr[k]);
      for (int i = 0; i < 3; i++) loc[i] += o[i];
      mv(w, R, loc);
      for (int i = 0; i < 3; i++) {
        hn[k][i] = P[i] + w[i];
        b[i] = hn[k][i] - h[i];
      }
    }
    double mu = r->friction * wk->fric_signed[k];
    cos_tendon_force(a, b, nrm, Tin, mu, pass, f, To + k, dL ? dF : NULL, dL ? dTo[k] : NULL);
    crs(mo, arm, f);
    memcpy(fk[k], f, sizeof f);
    for (int i = 0; i < 3; i++) {
      D[i] += f[i];
      D[3 + i] += mo[i];
    }
    if (dL) {
      /* moment rows: arm x df (arm's own derivative is added by the caller) */
      memset(dL[k], 0, sizeof dL[k]);
      for (int c = 0; c < 10; c++) {
        double dfc[3] = {dF[c], dF[10 + c], dF[20 + c]}, dm[3];
        crs(dm, arm, dfc);
        for (int i = 0; i < 3; i++) {
          dL[k][i * 10 + c] = dfc[i];
          dL[k][(3 + i) * 10 + c] = dm[i];
        }
      }
    }
  }
}

/* ------------------------------------------------------------ the pass */

int cos_shoot(const tdcr_robot* r, tdcr_cosserat_data* d, const double* z, double* f, double* J) {
  cos_work* wk = d->work;
  int n = r->n_disk, nt = r->n_tendon, np = d->n_portion, nz = 6 + 3 * np;
  int discrete = d->opts.tendons == TDCR_COSSERAT_DISCRETE;
  shoot_ctx s = {r, d, z, nz, nt, J != NULL, {{0}}};
  double zero[3] = {0, 0, 0};
  wk->n_eval++;
  for (int i = 0; i < nz; i++)
    if (!isfinite(z[i])) return -1;
  for (int k = 0; k < nt; k++) {
    s.hr[k][0] = r->pitch_tendon * cos(r->tendon_angle[k]);
    s.hr[k][1] = r->pitch_tendon * sin(r->tendon_angle[k]);
    s.hr[k][2] = 0.0;
  }
  static const double eye[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  memset(d->pos, 0, 3 * sizeof(double));
  memcpy(d->rot, eye, sizeof eye);
  memset(wk->dP, 0, 3 * (size_t)nz * sizeof(double));
  memset(wk->dR, 0, 9 * (size_t)nz * sizeof(double));
  memset(wk->c, 0, 3 * (size_t)(np > 0 ? np : 1) * sizeof(double));
  memset(wk->dc, 0, 3 * (size_t)nz * (np > 0 ? np : 1) * sizeof(double));
  memset(wk->ready, 0, (n + 2) * sizeof(int));
  for (int k = 0; k < nt; k++) {
    wk->T[nt + k] = d->tension[k];
    for (int c = 0; c < nz; c++) wk->dT[(nt + k) * nz + c] = 0.0;
  }
  double y[6];
  memcpy(y, z, sizeof y);
  memset(wk->dy, 0, 6 * (size_t)nz * sizeof(double));
  for (int i = 0; i < 6; i++) wk->dy[i * nz + i] = 1.0;
  memcpy(wk->y + 6, y, sizeof y);

  for (int j = 1; j <= n; j++) {
    if (!wk->ready[j] && seg_map(&s, j, y, 0)) return -1;
    const cos_map* mp = wk->map + j;
    int pj = wk->portion_of[j];
    const double* o = mp->o;
    double* P = d->pos + 3 * j;
    double* R = d->rot + 9 * j;
    const double* Pp = d->pos + 3 * (j - 1);
    const double* Rp = d->rot + 9 * (j - 1);
    double t[3];
    mv(t, Rp, o);
    for (int i = 0; i < 3; i++) P[i] = Pp[i] + t[i];
    mm(R, Rp, o + 3);
    double wb[6];
    mtv(wb, o + 3, o + 12);
    mtv(wb + 3, o + 3, o + 15);
    if (pj >= 0)
      for (int i = 0; i < 3; i++) wk->c[3 * pj + i] += o[18 + i];
    memcpy(wk->cseg + 3 * j, o + 18, 3 * sizeof(double));
    /* derivatives of this subsegment's outputs, pose and arriving wrench */
    double dwbuf[6 * COS_MAX_Z];
    if (J) {
      for (int c = 0; c < nz; c++) {
        double* dm_ = wk->dmo + c * COS_NOUT;
        for (int i = 0; i < COS_NOUT; i++) {
          double sum = 0.0;
          for (int a = 0; a < 6; a++) sum += mp->J[i * COS_NIN + a] * wk->dy[a * nz + c];
          if (pj >= 0)
            for (int a = 0; a < 3; a++)
              if (6 + 3 * pj + a == c) sum += mp->J[i * COS_NIN + 6 + a];
          dm_[i] = sum;
        }
        const double* dPp = wk->dP + 3 * ((j - 1) * (size_t)nz + c);
        const double* dRp = wk->dR + 9 * ((j - 1) * (size_t)nz + c);
        double* dPj = wk->dP + 3 * (j * (size_t)nz + c);
        double* dRj = wk->dR + 9 * (j * (size_t)nz + c);
        double t1[3], t2[3], M1[9], M2[9];
        mv(t1, dRp, o);
        mv(t2, Rp, dm_);
        for (int i = 0; i < 3; i++) dPj[i] = dPp[i] + t1[i] + t2[i];
        mm(M1, dRp, o + 3);
        mm(M2, Rp, dm_ + 3);
        for (int i = 0; i < 9; i++) dRj[i] = M1[i] + M2[i];
        double a1[3], a2[3], b1[3], b2[3];
        mtv(a1, dm_ + 3, o + 12);
        mtv(a2, o + 3, dm_ + 12);
        mtv(b1, dm_ + 3, o + 15);
        mtv(b2, o + 3, dm_ + 15);
        for (int i = 0; i < 3; i++) {
          dwbuf[i * nz + c] = a1[i] + a2[i];
          dwbuf[(3 + i) * nz + c] = b1[i] + b2[i];
        }
        if (pj >= 0)
          for (int i = 0; i < 3; i++) wk->dc[(pj * (size_t)nz + c) * 3 + i] += dm_[18 + i];
      }
    }
    /* fixed loads on disk j (world) */
    double Dfix[6] = {0, 0, 0, 0, 0, 0};
    double mass = disk_mass(r, j);
    for (int i = 0; i < 3; i++) Dfix[i] = mass * d->gravity[i];
    for (int l = 0; l < d->n_load; l++)
      if (d->load[l].disk == j)
        for (int i = 0; i < 3; i++) {
          Dfix[i] += d->load[l].force[i];
          Dfix[3 + i] += d->load[l].moment[i];
        }
    int any_t = 0, any_pass = 0;
    if (discrete)
      for (int k = 0; k < nt; k++)
        if (r->tendon_end[k] >= j && wk->T[j * nt + k] != 0.0) {
          any_t = 1;
          if (j < r->tendon_end[k]) any_pass = 1;
        }
    double D[6], Dt[6], To[TDCR_MAX_TENDONS], hn[TDCR_MAX_TENDONS][3], fk[TDCR_MAX_TENDONS][3];
    double dL[TDCR_MAX_TENDONS][60], dTo[TDCR_MAX_TENDONS][10];
    double ynext[6], Phy[36];
    int piv[6];
    int jn = j + 1;
    if (any_pass && j < n) {
      /* implicit disk: find the next start wrench */
      double yg[6];
      if (wk->y_valid) {
        memcpy(yg, wk->y + 6 * jn, sizeof yg);
      } else {
        double tt[6];
        for (int i = 0; i < 6; i++) tt[i] = Dfix[i];
        double a1[3], a2[3];
        mtv(a1, R, tt);
        mtv(a2, R, tt + 3);
        for (int i = 0; i < 3; i++) {
          yg[i] = wb[i] - a1[i];
          yg[3 + i] = wb[3 + i] - a2[i];
        }
      }
      int ok = 0, last = 0;
      for (int it = 0; it < 40; it++) {
        if (seg_map(&s, jn, yg, 1)) return -1;
        tendon_loads(&s, j, Dt, To, dL, dTo, hn, fk);
        double Dw[6], Db[6], ph[6];
        for (int i = 0; i < 6; i++) Dw[i] = Dfix[i] + Dt[i];
        mtv(Db, R, Dw);
        mtv(Db + 3, R, Dw + 3);
        for (int i = 0; i < 6; i++) ph[i] = yg[i] - wb[i] + Db[i];
        /* Phi_y = I + R^T dD/db dhn/dy, dhn_k/dy = R (dgp + dgR r_k) */
        const cos_map* mn = wk->map + jn;
        memset(Phy, 0, sizeof Phy);
        for (int i = 0; i < 6; i++) Phy[7 * i] = 1.0;
        for (int k = 0; k < nt; k++) {
          if (r->tendon_end[k] <= j || wk->T[j * nt + k] == 0.0) continue;
          for (int a = 0; a < 6; a++) {
            double lh[3], wh[3], dDw[6], dDb[6];
            for (int i = 0; i < 3; i++)
              lh[i] = mn->J[i * COS_NIN + a] + mn->J[(3 + 3 * i) * COS_NIN + a] * s.hr[k][0] +
                      mn->J[(3 + 3 * i + 1) * COS_NIN + a] * s.hr[k][1] +
                      mn->J[(3 + 3 * i + 2) * COS_NIN + a] * s.hr[k][2];
            mv(wh, R, lh);
            for (int i = 0; i < 6; i++)
              dDw[i] =
                  dL[k][i * 10 + 3] * wh[0] + dL[k][i * 10 + 4] * wh[1] + dL[k][i * 10 + 5] * wh[2];
            mtv(dDb, R, dDw);
            mtv(dDb + 3, R, dDw + 3);
            for (int i = 0; i < 6; i++) Phy[6 * i + a] += dDb[i];
          }
        }
        if (tdcr_lu_factor(Phy, 6, piv)) return -1;
        double dx[6], big = 0.0, sz = 0.0;
        memcpy(dx, ph, sizeof dx);
        tdcr_lu_solve(Phy, 6, piv, dx);
        for (int i = 0; i < 6; i++) {
          big = fmax(big, fabs(dx[i]));
          sz = fmax(sz, fabs(yg[i]));
        }
        if (!isfinite(big)) return -1;
        if (last) { /* one step past 1e-9: quadratic convergence leaves round-off */
          ok = 1;
          break;
        }
        for (int i = 0; i < 6; i++) yg[i] -= dx[i];
        if (big <= 1e-9 * (1.0 + sz)) last = 1;
      }
      if (!ok) return -1;
      wk->ready[jn] = 1;
      memcpy(ynext, yg, sizeof ynext);
      for (int i = 0; i < 6; i++) D[i] = Dfix[i] + Dt[i];
    } else {
      if (any_t) {
        tendon_loads(&s, j, Dt, To, dL, dTo, hn, fk);
      } else {
        memset(Dt, 0, sizeof Dt);
        for (int k = 0; k < nt; k++) To[k] = 0.0;
      }
      for (int i = 0; i < 6; i++) D[i] = Dfix[i] + Dt[i];
      double Db[6];
      mtv(Db, R, D);
      mtv(Db + 3, R, D + 3);
      for (int i = 0; i < 6; i++) ynext[i] = wb[i] - Db[i];
      memset(Phy, 0, sizeof Phy);
      for (int i = 0; i < 6; i++) Phy[7 * i] = 1.0;
      tdcr_lu_factor(Phy, 6, piv);
    }
    for (int k = 0; k < nt; k++) wk->T[jn * nt + k] = To[k];

    /* derivatives of the next start wrench (or of the tip balance) and of the
       tensions beyond: dPhi = -dwb + dR^T D + R^T dD|_y, dy = -Phi_y^-1 dPhi */
    if (J) {
      const cos_map* mn = (any_pass && j < n) ? wk->map + jn : NULL;
      int pn = (j < n) ? wk->portion_of[jn] : -1;
      for (int c = 0; c < nz; c++) {
        const double* dPj = wk->dP + 3 * (j * (size_t)nz + c);
        const double* dRj = wk->dR + 9 * (j * (size_t)nz + c);
        const double* dPp = wk->dP + 3 * ((j - 1) * (size_t)nz + c);
        const double* dRp = wk->dR + 9 * ((j - 1) * (size_t)nz + c);
        double dD[6] = {0, 0, 0, 0, 0, 0}, dn[3] = {dRj[2], dRj[5], dRj[8]};
        double dTk[TDCR_MAX_TENDONS];
        for (int k = 0; k < nt; k++) {
          dTk[k] = 0.0;
          double Tin = wk->T[j * nt + k];
          if (r->tendon_end[k] < j || Tin == 0.0 || !discrete) continue;
          int pass = j < r->tendon_end[k];
          double da[3], db[3] = {0, 0, 0}, dh[3], dhp[3], darm[3], t1[3];
          mv(darm, dRj, s.hr[k]);
          mv(t1, dRp, s.hr[k]);
          for (int i = 0; i < 3; i++) {
            dh[i] = dPj[i] + darm[i];
            dhp[i] = dPp[i] + t1[i];
            da[i] = dh[i] - dhp[i];
          }
          if (pass) {
            /* dhn at fixed y: the frame of disk j moves, and the next map's
               multipliers are unknowns too */
            double loc[3], w1[3], dloc[3] = {0, 0, 0}, w2[3];
            mv(loc, mn->o + 3, s.hr[k]);
            for (int i = 0; i < 3; i++) loc[i] += mn->o[i];
            mv(w1, dRj, loc);
            if (pn >= 0)
              for (int a = 0; a < 3; a++) {
                if (6 + 3 * pn + a != c) continue;
                for (int i = 0; i < 3; i++)
                  dloc[i] += mn->J[i * COS_NIN + 6 + a] +
                             mn->J[(3 + 3 * i) * COS_NIN + 6 + a] * s.hr[k][0] +
                             mn->J[(3 + 3 * i + 1) * COS_NIN + 6 + a] * s.hr[k][1] +
                             mn->J[(3 + 3 * i + 2) * COS_NIN + 6 + a] * s.hr[k][2];
              }
            mv(w2, R, dloc);
            for (int i = 0; i < 3; i++) db[i] = dPj[i] + w1[i] + w2[i] - dh[i];
          }
          double dT = wk->dT[(j * nt + k) * nz + c];
          double in[10] = {da[0], da[1], da[2], db[0], db[1], db[2], dn[0], dn[1], dn[2], dT};
          for (int i = 0; i < 6; i++) {
            double sum = 0.0;
            for (int a = 0; a < 10; a++) sum += dL[k][i * 10 + a] * in[a];
            dD[i] += sum;
          }
          /* the arm's own motion: d(arm) x f */
          double tm[3];
          crs(tm, darm, fk[k]);
          for (int i = 0; i < 3; i++) dD[3 + i] += tm[i];
          double sT = 0.0;
          for (int a = 0; a < 10; a++) sT += dTo[k][a] * in[a];
          dTk[k] = pass ? sT : 0.0;
        }
        double rhs[6], a1[3], a2[3], b1[3], b2[3];
        mtv(a1, dRj, D);
        mtv(a2, dRj, D + 3);
        mtv(b1, R, dD);
        mtv(b2, R, dD + 3);
        for (int i = 0; i < 3; i++) {
          rhs[i] = -dwbuf[i * nz + c] + a1[i] + b1[i];
          rhs[3 + i] = -dwbuf[(3 + i) * nz + c] + a2[i] + b2[i];
        }
        tdcr_lu_solve(Phy, 6, piv, rhs);
        for (int i = 0; i < 6; i++) wk->dy2[i * nz + c] = -rhs[i];
        /* tensions beyond disk j: add the part through the next hole's
           dependence on y */
        if (mn)
          for (int k = 0; k < nt; k++) {
            if (r->tendon_end[k] <= j || wk->T[j * nt + k] == 0.0) continue;
            double sum = 0.0;
            for (int a = 0; a < 6; a++) {
              double lh[3], wh[3];
              for (int i = 0; i < 3; i++)
                lh[i] = mn->J[i * COS_NIN + a] + mn->J[(3 + 3 * i) * COS_NIN + a] * s.hr[k][0] +
                        mn->J[(3 + 3 * i + 1) * COS_NIN + a] * s.hr[k][1] +
                        mn->J[(3 + 3 * i + 2) * COS_NIN + a] * s.hr[k][2];
              mv(wh, R, lh);
              sum +=
                  (dTo[k][3] * wh[0] + dTo[k][4] * wh[1] + dTo[k][5] * wh[2]) * wk->dy2[a * nz + c];
            }
            dTk[k] += sum;
          }
        for (int k = 0; k < nt; k++) wk->dT[(jn * nt + k) * nz + c] = dTk[k];
      }
      double* tmp = wk->dy;
      wk->dy = wk->dy2;
      wk->dy2 = tmp;
    }
    if (j == n) {
      double L = r->length;
      for (int i = 0; i < 3; i++) {
        f[i] = -ynext[i] * L;
        f[3 + i] = -ynext[3 + i];
      }
      if (J)
        for (int c = 0; c < nz; c++)
          for (int i = 0; i < 6; i++) J[i * nz + c] = -wk->dy[i * nz + c] * (i < 3 ? L : 1.0);
    } else {
      memcpy(y, ynext, sizeof y);
      memcpy(wk->y + 6 * jn, y, sizeof y);
    }
  }
  wk->y_valid = 1;
  for (int p = 0; p < np; p++) {
    double sb, st;
    cos_portion_scale(r, d->portion + p, &sb, &st);
    for (int i = 0; i < 3; i++) {
      double sc = i < 2 ? sb : st;
      f[6 + 3 * p + i] = (wk->c[3 * p + i] - d->portion[p].target[i]) * sc;
      if (J)
        for (int c = 0; c < nz; c++)
          J[(6 + 3 * p + i) * nz + c] = wk->dc[(p * (size_t)nz + c) * 3 + i] * sc;
    }
  }
  for (int i = 0; i < nz; i++)
    if (!isfinite(f[i])) return -1;
  (void)zero;
  return 0;
}
