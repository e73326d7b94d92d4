/* study_csv.c: one CSV row per plan of a study, and back.
 *
 * Columns (header in tdcr_study_csv_header): plan index, design index and
 * its mechanisms (disks separated by spaces), target index and name,
 * objective, status (ok or the error's short name), reached (0/1), worst
 * term error / tolerance, worst disk error (m), cmi6 (rad^3/N^6), cmi3
 * (m^3/N^3), for range the measure of the min_cmi and max_cmi plans (SI)
 * and their ratio, structure, steps, model solves, what stopped the search
 * early, the reason of a failure or stop, and last the wall time (s).
 * Numbers are printed with 17 significant digits, so a row read back (on
 * --resume) gives the same doubles and the same summary; a missing number
 * is an empty field. Text fields are quoted ("" inside), newlines become
 * spaces. Before the time comes the study's fingerprint (tdcr_study.fingerprint:
 * what determines a row), the same in every row of one study, which --resume
 * compares. The time is the last column, so a comparison of two runs drops
 * it with one cut.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study_internal.h"

#define N_COL 21

static const char HEADER[] =
    "index,design,locks,target,target_name,objective,status,reached,worst,disk_error_m,"
    "cmi6_rad3_per_N6,cmi3_m3_per_N3,range_low_si,range_high_si,range,structure,steps,solves,"
    "stopped_by,reason,fingerprint,time_s\n";

static const char* const STATUS[] = {"ok",     "einval",  "enomem",   "eio",
                                     "eparse", "enoconv", "enumeric", "enoplan"};
static const char* const STOPS[] = {"time_limit", "max_solves", "callback"};

const char* tdcr_study_csv_header(void) {
  return HEADER;
}

typedef struct out {
  char* buf;
  size_t sz, n;
  int bad;
} out;

static void put(out* o, const char* fmt, const char* s) {
  if (o->bad) return;
  int k = snprintf(o->buf + o->n, o->sz - o->n, fmt, s);
  if (k < 0 || (size_t)k >= o->sz - o->n)
    o->bad = 1;
  else
    o->n += (size_t)k;
}

static void num(out* o, double x) {
  char b[40] = "";
  if (isfinite(x)) snprintf(b, sizeof b, "%.17g", x);
  put(o, "%s,", b);
}

static void integer(out* o, long x) {
  char b[32];
  snprintf(b, sizeof b, "%ld", x);
  put(o, "%s,", b);
}

static void text(out* o, const char* s) {
  put(o, "%s", "\"");
  for (; *s && !o->bad; s++) {
    char c[3] = {*s, 0, 0};
    if (*s == '"') c[1] = '"';
    if (*s == '\n' || *s == '\r') c[0] = ' ';
    put(o, "%s", c);
  }
  put(o, "%s", "\",");
}

int tdcr_study_csv_row(const tdcr_study* s, const tdcr_study_result* r, char* buf, size_t sz) {
  out o = {buf, sz, 0, 0};
  char locks[4 * TDCR_MAX_LOCKS + 1] = "";
  tdcr_study_design design;
  const tdcr_study_design* de = &design;
  tdcr_study_design_at(s, r->design, &design);
  for (int i = 0, n = 0; i < de->n_lock; i++)
    n += snprintf(locks + n, sizeof locks - (size_t)n, "%s%d", i ? " " : "", de->lock[i]);
  /* made by the plan already (NULL only when its sampling failed) */
  const tdcr_study_target* tt = tdcr_study_target_at(s, r->target, NULL, 0);
  char tname[64];
  if (tt)
    snprintf(tname, sizeof tname, "%s", tt->name);
  else
    snprintf(tname, sizeof tname, "sample-%d", r->target - s->n_goal);
  integer(&o, r->index);
  integer(&o, r->design);
  put(&o, "%s,", locks);
  integer(&o, r->target);
  text(&o, tname);
  put(&o, "%s,", tdcr_study_objective_name(s->objective[r->objective]));
  put(&o, "%s,", (unsigned)r->status < 8 ? STATUS[r->status] : "einval");
  integer(&o, r->reached);
  num(&o, r->worst);
  num(&o, r->disk_error);
  num(&o, r->cmi6);
  num(&o, r->cmi3);
  num(&o, r->cmi_low);
  num(&o, r->cmi_high);
  num(&o, r->range);
  text(&o, r->structure);
  integer(&o, r->steps);
  integer(&o, r->solves);
  put(&o, "%s,", r->stopped_by ? r->stopped_by : "");
  text(&o, r->reason);
  text(&o, s->fingerprint ? s->fingerprint : "");
  char t[40];
  snprintf(t, sizeof t, "%.3f\n", r->time_s);
  put(&o, "%s", t);
  if (o.bad) {
    if (sz) buf[0] = '\0';
    return -1;
  }
  return (int)o.n;
}

/* ------------------------------------------------------------ parsing */

/* Split a line into fields (quoted ones unescaped in place). Returns the
 * count, or -1 on an unterminated quote. */
static int split(char* line, char** f, int max) {
  int n = 0;
  char* p = line;
  for (;;) {
    if (n == max) return -1;
    if (*p == '"') {
      char *w = ++p, *start = p;
      for (;;) {
        if (!*p) return -1;
        if (*p == '"' && p[1] == '"') {
          *w++ = '"';
          p += 2;
        } else if (*p == '"') {
          p++;
          break;
        } else {
          *w++ = *p++;
        }
      }
      *w = '\0';
      f[n++] = start;
      if (*p == ',') {
        p++;
        continue;
      }
      return *p ? -1 : n;
    }
    f[n++] = p;
    char* c = strchr(p, ',');
    if (!c) return n;
    *c = '\0';
    p = c + 1;
  }
}

static double pnum(const char* s) {
  return *s ? strtod(s, NULL) : (double)NAN;
}

int tdcr_study_csv_parse(const char* line, tdcr_study_result* r) {
  char buf[2048];
  size_t len = strlen(line);
  if (len >= sizeof buf) return -1;
  memcpy(buf, line, len + 1);
  if (len && buf[len - 1] == '\n') buf[--len] = '\0';
  char* f[N_COL + 2];
  if (split(buf, f, N_COL + 1) != N_COL + 1 || !*f[0] || !*f[N_COL]) return -1;
  memset(r, 0, sizeof *r);
  r->index = strtol(f[0], NULL, 10);
  r->design = atoi(f[1]);
  r->target = atoi(f[3]);
  r->status = TDCR_EINVAL;
  for (int i = 0; i < 8; i++)
    if (strcmp(f[6], STATUS[i]) == 0) r->status = (tdcr_status)i;
  r->reached = atoi(f[7]);
  r->worst = pnum(f[8]);
  r->disk_error = pnum(f[9]);
  r->cmi6 = pnum(f[10]);
  r->cmi3 = pnum(f[11]);
  r->cmi_low = pnum(f[12]);
  r->cmi_high = pnum(f[13]);
  r->range = pnum(f[14]);
  snprintf(r->structure, sizeof r->structure, "%s", f[15]);
  r->steps = atoi(f[16]);
  r->solves = strtol(f[17], NULL, 10);
  for (int i = 0; i < 3; i++)
    if (strcmp(f[18], STOPS[i]) == 0) r->stopped_by = STOPS[i];
  snprintf(r->reason, sizeof r->reason, "%s", f[19]);
  r->time_s = strtod(f[21], NULL);
  (void)f[2];
  (void)f[4];
  (void)f[5];
  return 0;
}

int study_csv_fingerprint(const char* line, char* fp, size_t sz) {
  char buf[2048];
  size_t len = strlen(line);
  if (len >= sizeof buf) return -1;
  memcpy(buf, line, len + 1);
  if (len && buf[len - 1] == '\n') buf[--len] = '\0';
  char* f[N_COL + 2];
  if (split(buf, f, N_COL + 1) != N_COL + 1) return -1;
  snprintf(fp, sz, "%s", f[20]);
  return 0;
}
