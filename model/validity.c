/* validity.c: where the model stops being valid (CONVENTIONS.md; the user's
 * page is docs/validity.md).
 *
 * The models are linear-elastic with inextensible rods in rigid disks. An
 * equilibrium is flagged when
 *   - a backbone bends beyond its material's elastic limit: the largest
 *     strain of a rod of radius r bent to curvature kappa is r |kappa| (the
 *     outer fibre). The central backbone has kappa_j = |(kappa_x,
 *     kappa_y)| of subsegment j; passive backbone k, at pitch radius r_bb
 *     and angle psi_k, has kappa_jk = kappa_j / (1 - r_bb (kappa_x cos psi_k
 *     + kappa_y sin psi_k)) (eq. 12, as the elastic moment uses it);
 *   - a disk centre is below the base plane: z < 0 in the base frame
 *     (disks 1..n; disk 0 is the base);
 *   - two disks overlap. Each disk is a circular plate of radius
 *     disk_radius centred on the backbone, normal to it (its frame's z).
 *     Adjacent disks overlap when their centres are closer than
 *     disk_thickness. Any two disks (adjacent ones too) overlap when their
 *     mid-plane discs intersect: the two planes meet in a line, each disc
 *     cuts it in a chord (none when the line passes farther than the radius
 *     from its centre), and the discs intersect when the chords overlap;
 *     parallel planes intersect only when they are closer than the
 *     thickness, and then when the centres are closer than two radii. For a
 *     circular arc of curvature kappa the planes of all its disks meet in
 *     the arc's axis, at 1/kappa from the backbone, so this flags a bend
 *     tighter than the disk radius. Pairs whose centres are farther apart
 *     than two radii cannot touch and are skipped.
 * Figures are kept for the messages (tdcr_validity_warning); the library
 * never prints.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tdcr_model.h"

/* the z axis of disk i's frame in the base frame (rot holds rows) */
static void disk_normal(const tdcr_data* d, int i, double n[3]) {
  const double* R = d->rot + 9 * i;
  n[0] = R[2];
  n[1] = R[5];
  n[2] = R[8];
}

static double dot3(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(double c[3], const double a[3], const double b[3]) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/* 1 if the mid-plane discs (radius R, thickness t) of disks i and j intersect */
static int discs_intersect(const tdcr_data* d, int i, int j, double R, double t) {
  const double *ci = d->pos + 3 * i, *cj = d->pos + 3 * j;
  double ni[3], nj[3], w[3] = {cj[0] - ci[0], cj[1] - ci[1], cj[2] - ci[2]}, u[3];
  disk_normal(d, i, ni);
  disk_normal(d, j, nj);
  cross3(u, ni, nj);
  double uu = dot3(u, u);
  if (uu < 1e-24) { /* parallel planes */
    double h = dot3(ni, w);
    return fabs(h) < fmax(t, 1e-12) && dot3(w, w) - h * h < 4.0 * R * R;
  }
  /* the line of both planes, from disk i's centre: p0 + s e */
  double c = dot3(ni, nj), h2 = dot3(nj, w), den = uu; /* 1 - c^2 for unit normals */
  double p0[3], e[3], inv = 1.0 / sqrt(uu);
  for (int k = 0; k < 3; k++) {
    p0[k] = (-h2 * c * ni[k] + h2 * nj[k]) / den; /* relative to ci */
    e[k] = u[k] * inv;
  }
  /* chord of disc i: centre 0, and of disc j: centre w */
  double a[3], b[3], x[3];
  for (int k = 0; k < 3; k++) a[k] = -p0[k];
  for (int k = 0; k < 3; k++) b[k] = w[k] - p0[k];
  cross3(x, a, e);
  double di2 = dot3(x, x);
  cross3(x, b, e);
  double dj2 = dot3(x, x);
  if (di2 >= R * R || dj2 >= R * R) return 0;
  double si = dot3(a, e), sj = dot3(b, e);
  return fabs(si - sj) < sqrt(R * R - di2) + sqrt(R * R - dj2);
}

tdcr_status tdcr_validity_check(const tdcr_robot* r, const tdcr_data* d, tdcr_validity* v) {
  memset(v, 0, sizeof *v);
  v->strain_limit = r->strain_limit;
  v->strain_rod = -1;
  int n = r->n_disk;
  double cb[TDCR_MAX_BACKBONES], sb[TDCR_MAX_BACKBONES];
  for (int k = 0; k < r->n_backbone; k++) {
    cb[k] = cos(r->backbone_angle[k]);
    sb[k] = sin(r->backbone_angle[k]);
  }
  for (int j = 1; j <= n; j++) {
    const double* q = d->q + 3 * (j - 1);
    if (!isfinite(q[0]) || !isfinite(q[1]) || !isfinite(q[2])) return TDCR_ENUMERIC;
    double kappa = hypot(q[0], q[1]);
    double e = r->r_central * kappa;
    if (e > v->strain_central) {
      v->strain_central = e;
      v->central_at = j;
    }
    if (e > v->strain_max) {
      v->strain_max = e;
      v->strain_rod = -1;
      v->strain_at = j;
    }
    for (int k = 0; k < r->n_backbone; k++) {
      double den = 1.0 - r->pitch_backbone * (q[0] * cb[k] + q[1] * sb[k]);
      /* den <= 0: the rod would pass through the centre of curvature */
      double eb = den > 0.0 ? r->r_backbone * kappa / den : HUGE_VAL;
      if (eb > v->strain_passive[k] || !v->passive_at[k]) {
        v->strain_passive[k] = eb;
        v->passive_at[k] = j;
      }
      if (eb > v->strain_max) {
        v->strain_max = eb;
        v->strain_rod = k;
        v->strain_at = j;
      }
    }
  }
  if (v->central_at == 0) v->central_at = 1;
  if (v->strain_at == 0) v->strain_at = 1;
  v->over_strain = v->strain_limit > 0.0 && v->strain_max > v->strain_limit;

  /* below the base plane; a hair of rounding is not "below" */
  double eps = 1e-12 * r->length;
  v->lowest = 1;
  v->z_min = HUGE_VAL;
  for (int i = 1; i <= n; i++) {
    double z = d->pos[3 * i + 2];
    if (!isfinite(z)) return TDCR_ENUMERIC;
    if (z < v->z_min) {
      v->z_min = z;
      v->lowest = i;
    }
    v->n_below += z < -eps;
  }

  /* overlapping disks */
  double R = r->disk_radius, t = r->disk_thickness;
  for (int i = 0; i < n; i++)
    for (int j = i + 1; j <= n; j++) {
      const double *ci = d->pos + 3 * i, *cj = d->pos + 3 * j;
      double w[3] = {cj[0] - ci[0], cj[1] - ci[1], cj[2] - ci[2]}, dist = sqrt(dot3(w, w));
      int hit = j == i + 1 && dist < t;
      if (!hit && dist < 2.0 * R) hit = discs_intersect(d, i, j, R, t);
      if (hit && v->n_overlap++ == 0) {
        v->overlap_i = i;
        v->overlap_j = j;
        v->overlap_distance = dist;
      }
    }
  v->valid = !v->over_strain && v->n_below == 0 && v->n_overlap == 0;
  return TDCR_OK;
}

int tdcr_validity_warning(const tdcr_robot* r, const tdcr_validity* v, int k, char* buf,
                          size_t sz) {
  int n = 0;
  if (buf && sz) buf[0] = '\0';
  if (v->over_strain && n++ == k && buf) {
    char rod[48];
    if (v->strain_rod < 0)
      snprintf(rod, sizeof rod, "the central backbone");
    else
      snprintf(rod, sizeof rod, "passive backbone %d", v->strain_rod + 1);
    snprintf(buf, sz,
             "bending strain %.3g %% of %s at subsegment %d exceeds the elastic limit %.3g %% "
             "(material %s): the linear-elastic model does not hold",
             100.0 * v->strain_max, rod, v->strain_at, 100.0 * v->strain_limit, r->material);
  }
  if (v->n_below && n++ == k && buf)
    snprintf(buf, sz,
             "%d disk%s below the base plane: disk %d at z = %.4g mm (the robot curls into its "
             "base)",
             v->n_below, v->n_below == 1 ? " is" : "s are", v->lowest, 1e3 * v->z_min);
  if (v->n_overlap && n++ == k && buf)
    snprintf(buf, sz,
             "%d disk pair%s: disks %d and %d, centres %.4g mm apart (disk radius %.4g mm, "
             "thickness %.4g mm)",
             v->n_overlap, v->n_overlap == 1 ? " overlaps" : "s overlap", v->overlap_i,
             v->overlap_j, 1e3 * v->overlap_distance, 1e3 * r->disk_radius,
             1e3 * r->disk_thickness);
  return n;
}
