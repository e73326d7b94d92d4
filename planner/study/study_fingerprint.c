/* study_fingerprint.c: what determines a study's rows, written into every
 * row so that --resume never mixes rows made under different settings
 * (docs/studies-resume.md).
 *
 * The fingerprint is one line of space-separated parts "key=value":
 *   lockplan=VERSION          the program's version (tdcr_version())
 *   robot=HASH                the robot file's content
 *   designs=HASH              the designs: block
 *   targets=HASH              the targets: block and the content of every goal
 *                             file it names
 *   objectives=A+B measure=M  as parsed
 *   limits.steps=N limits.tension_max=X
 *   search.seed=N search.time_limit_s=X search.beam_width=N search.refine=N
 *   search.max_solves=N       the parsed values (defaults included)
 * HASH is 16 hex digits of a 64-bit hash of the parsed YAML tree, canonical:
 * comments, layout, quoting style of keys and the order of a mapping's keys
 * do not count, and a number counts by its value (2e4 and 20000 are the
 * same), so only a change of content changes it. The summary: block, name:
 * and description: are left out: they change no row. Nor is --limit: a
 * plan's row does not depend on how many plans run.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study_internal.h"
#include "tdcr_version.h"

/* ------------------------------------------------------------ tree hash */

static uint64_t hash_bytes(uint64_t h, const char* s) {
  /* FNV-1a, then one splitmix64 round per string */
  for (; *s; s++) h = (h ^ (unsigned char)*s) * 0x100000001B3ull;
  return study_mix(h ^ 0xFFull);
}

/* A scalar by its value when it is an unquoted finite number. */
static uint64_t hash_scalar(const tdcr_ynode* n) {
  const char* t = tdcr_ynode_text(n);
  if (!t) t = "";
  if (!tdcr_ynode_quoted(n) && *t) {
    char* end = NULL;
    double x = strtod(t, &end);
    if (end && *end == '\0' && isfinite(x)) {
      char b[40];
      snprintf(b, sizeof b, "%.17g", x == 0.0 ? 0.0 : x);
      return hash_bytes(0x6E756D626572ull, b);
    }
  }
  if (!tdcr_ynode_quoted(n) && tdcr_ynode_is_null(n)) return hash_bytes(0x6E756C6Cull, "~");
  return hash_bytes(0x74657874ull, t);
}

uint64_t study_tree_hash(const tdcr_ynode* n) {
  if (!n) return 0x6162736E74ull; /* absent */
  switch (tdcr_ynode_kind(n)) {
    case TDCR_YSEQUENCE: {
      uint64_t h = study_mix(0x5345510000ull + (uint64_t)tdcr_ynode_size(n));
      for (int i = 0; i < tdcr_ynode_size(n); i++)
        h = study_mix(h ^ study_tree_hash(tdcr_ynode_item(n, i)));
      return h;
    }
    case TDCR_YMAPPING: {
      /* order-independent: a sum of the pairs' hashes */
      uint64_t sum = 0;
      for (int i = 0; i < tdcr_ynode_size(n); i++) {
        uint64_t k = hash_bytes(0x4B4559ull, tdcr_ynode_text(tdcr_ynode_key(n, i)));
        sum += study_mix(k ^ (study_tree_hash(tdcr_ynode_item(n, i)) * 0x9E3779B97F4A7C15ull));
      }
      return study_mix(0x4D4150ull ^ sum ^ ((uint64_t)tdcr_ynode_size(n) << 40));
    }
    default:
      return hash_scalar(n);
  }
}

/* The tree hash of a file's content. */
static tdcr_status file_hash(const char* path, uint64_t* h, char* err, size_t err_sz) {
  tdcr_ydoc* doc = NULL;
  tdcr_status st = tdcr_ydoc_load(path, &doc, err, err_sz);
  if (!st) *h = study_tree_hash(tdcr_ydoc_root(doc));
  tdcr_ydoc_destroy(doc);
  return st;
}

/* ------------------------------------------------------------ the line */

typedef struct line {
  char* buf;
  size_t sz, n;
} line;

static void add(line* l, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
static void add(line* l, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  if (l->n < l->sz) {
    int k = vsnprintf(l->buf + l->n, l->sz - l->n, fmt, ap);
    l->n = k < 0 ? l->sz : l->n + (size_t)k;
  }
  va_end(ap);
}

tdcr_status study_fingerprint(const tdcr_ydoc* doc, tdcr_study* s, char* err, size_t err_sz) {
  const tdcr_ynode* root = tdcr_ydoc_root(doc);
  tdcr_status st;
  uint64_t robot = 0;
  if (s->robot->path && (st = file_hash(s->robot->path, &robot, err, err_sz))) return st;
  uint64_t targets = study_tree_hash(tdcr_ynode_get(root, "targets"));
  const tdcr_ynode* goals = tdcr_ynode_get(tdcr_ynode_get(root, "targets"), "goals");
  for (int i = 0; goals && i < tdcr_ynode_size(goals); i++) {
    const char* text = tdcr_ynode_text(tdcr_ynode_item(goals, i));
    char* path = text ? tdcr_path_resolve(tdcr_ydoc_name(doc), text) : NULL;
    uint64_t g = 0;
    st = path ? file_hash(path, &g, err, err_sz) : TDCR_ENOMEM;
    free(path);
    if (st) return st;
    targets = study_mix(targets ^ g);
  }
  char buf[1024];
  line l = {buf, sizeof buf, 0};
  add(&l, "lockplan=%s robot=%016llx designs=%016llx targets=%016llx objectives=", tdcr_version(),
      (unsigned long long)robot,
      (unsigned long long)study_tree_hash(tdcr_ynode_get(root, "designs")),
      (unsigned long long)targets);
  for (int i = 0; i < s->n_objective; i++)
    add(&l, "%s%s", i ? "+" : "", tdcr_study_objective_name(s->objective[i]));
  add(&l, " measure=%s limits.steps=%d limits.tension_max=%.17g search.seed=%lu",
      s->measure == TDCR_MEASURE_CMI6 ? "cmi6" : "cmi3", s->max_steps, s->tension_max, s->seed);
  add(&l, " search.time_limit_s=%.17g search.beam_width=%d search.refine=%d search.max_solves=%d",
      s->time_limit_s, s->beam_width, s->refine, s->max_solves);
  if (l.n >= l.sz) return tdcr_errf(TDCR_EINVAL, err, err_sz, "%s: fingerprint too long", s->path);
  free(s->fingerprint);
  if (!(s->fingerprint = tdcr_strdup(buf)))
    return tdcr_errf(TDCR_ENOMEM, err, err_sz, "%s: no memory", s->path);
  return TDCR_OK;
}

/* ------------------------------------------------------------ what changed */

/* The value of part key in a fingerprint line into out ("" if absent). */
static void part(const char* fp, const char* key, char* out, size_t sz) {
  size_t k = strlen(key);
  out[0] = '\0';
  for (const char* p = fp; p && *p;) {
    if (strncmp(p, key, k) == 0 && p[k] == '=') {
      size_t n = strcspn(p + k + 1, " ");
      snprintf(out, sz, "%.*s", (int)n, p + k + 1);
      return;
    }
    p = strchr(p, ' ');
    if (p) p++;
  }
}

static const struct {
  const char* key;
  const char* what;
} PARTS[] = {{"lockplan", "the program's version"},
             {"robot", "the robot (its file's content)"},
             {"designs", "the study's designs: block"},
             {"targets", "the study's targets (targets: or a goal file's content)"},
             {"objectives", "objectives"},
             {"measure", "measure"},
             {"limits.steps", "limits.steps"},
             {"limits.tension_max", "limits.tension_max"},
             {"search.seed", "search.seed"},
             {"search.time_limit_s", "search.time_limit_s"},
             {"search.beam_width", "search.beam_width"},
             {"search.refine", "search.refine"},
             {"search.max_solves", "search.max_solves"}};

void study_fingerprint_diff(const char* file_fp, const char* now_fp, char* out, size_t sz) {
  line l = {out, sz, 0};
  out[0] = '\0';
  int n = 0;
  for (size_t i = 0; i < sizeof PARTS / sizeof PARTS[0]; i++) {
    char a[128], b[128];
    part(file_fp, PARTS[i].key, a, sizeof a);
    part(now_fp, PARTS[i].key, b, sizeof b);
    if (strcmp(a, b) == 0) continue;
    int hashed = i >= 1 && i <= 3;
    if (hashed || !a[0])
      add(&l, "%s%s changed", n ? ", " : "", PARTS[i].what);
    else
      add(&l, "%s%s changed (%s in the file, %s now)", n ? ", " : "", PARTS[i].what, a, b);
    n++;
  }
  if (n == 0) add(&l, "the settings the rows were made with differ (fingerprint '%s')", file_fp);
}
