/* calib_robot_text.c: the calibrated robot file, written as the original
 * text with only the fitted values changed.
 *
 * The original is parsed with the project's YAML tree, which keeps every
 * node's line:column; each fitted value (a plain scalar) is replaced in
 * place, so comments, key order and layout stay as they were. A fitted key
 * the file lacks is added to its mapping: as a new line after the
 * mapping's last line (block style, indented like its keys) or before the
 * closing brace (flow style). A file whose value is quoted or otherwise
 * not written as the tree's text is refused rather than guessed at. When E
 * is fitted and the file gives shear_modulus (not poisson_ratio), G is
 * rewritten with the same ratio, as tdcr_robot_set_material keeps it.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "calibrate_internal.h"

#define MAX_EDITS 16
#define G0 9.80665

typedef struct edit {
  size_t at, len; /* replace text[at, at+len) */
  char with[160];
} edit;

typedef struct editor {
  const char* text;
  size_t n_text;
  size_t line_start[8192];
  int n_line;
  int n_edit;
  edit e[MAX_EDITS];
} editor;

static size_t offset_of(const editor* ed, const tdcr_ynode* n) {
  int line = tdcr_ynode_line(n), col = tdcr_ynode_col(n);
  if (line < 1 || line > ed->n_line) return ed->n_text;
  return ed->line_start[line - 1] + (size_t)(col - 1);
}

/* replace scalar n by with */
static tdcr_status replace(editor* ed, const tdcr_ynode* n, const char* with, char* err,
                           size_t err_sz) {
  const char* t = tdcr_ynode_text(n);
  size_t at = offset_of(ed, n), len = t ? strlen(t) : 0;
  if (!t || tdcr_ynode_quoted(n) || at + len > ed->n_text || memcmp(ed->text + at, t, len) != 0)
    return tdcr_ynode_error(n, TDCR_EINVAL, err, err_sz,
                            "%s: cannot rewrite this value in place (write it as a plain number)",
                            tdcr_ynode_path(n));
  if (ed->n_edit == MAX_EDITS) return tdcr_errf(TDCR_EINVAL, err, err_sz, "too many edits");
  edit* e = &ed->e[ed->n_edit++];
  e->at = at;
  e->len = len;
  snprintf(e->with, sizeof e->with, "%s", with);
  return TDCR_OK;
}

/* the last scalar under n (in file order) and its depth below n */
static const tdcr_ynode* last_scalar(const tdcr_ynode* n, int* depth) {
  if (tdcr_ynode_kind(n) == TDCR_YSCALAR) return n;
  int k = tdcr_ynode_size(n);
  if (k == 0) return NULL;
  (*depth)++;
  const tdcr_ynode* last = tdcr_ynode_item(n, k - 1);
  if (tdcr_ynode_kind(last) != TDCR_YSCALAR) return last_scalar(last, depth);
  (*depth)--;
  return last;
}

/* add "key: value" to mapping map */
static tdcr_status insert(editor* ed, const tdcr_ynode* map, const char* key, const char* value,
                          char* err, size_t err_sz) {
  int depth = 0;
  const tdcr_ynode* s = last_scalar(map, &depth);
  if (!s || ed->n_edit == MAX_EDITS)
    return tdcr_ynode_error(map, TDCR_EINVAL, err, err_sz, "%s: cannot add '%s'",
                            tdcr_ynode_path(map), key);
  edit* e = &ed->e[ed->n_edit++];
  size_t at = offset_of(ed, map);
  e->len = 0;
  if (at < ed->n_text && ed->text[at] == '{') { /* flow: before the map's closing brace */
    size_t p = offset_of(ed, s) + strlen(tdcr_ynode_text(s));
    for (int closers = 0; p < ed->n_text; p++)
      if ((ed->text[p] == '}' || ed->text[p] == ']') && closers++ == depth) break;
    e->at = p;
    snprintf(e->with, sizeof e->with, ", %s: %s", key, value);
    return TDCR_OK;
  }
  int line = tdcr_ynode_line(s); /* block: a new line after the map's last one */
  e->at = line < ed->n_line ? ed->line_start[line] : ed->n_text;
  int indent = tdcr_ynode_col(map) - 1;
  snprintf(e->with, sizeof e->with, "%s%*s%s: %s\n",
           e->at == ed->n_text && ed->n_text && ed->text[ed->n_text - 1] != '\n' ? "\n" : "",
           indent, "", key, value);
  return TDCR_OK;
}

/* map.key := value (replace or add) */
static tdcr_status set_key(editor* ed, const tdcr_ynode* map, const char* key, const char* value,
                           char* err, size_t err_sz) {
  const tdcr_ynode* v = tdcr_ynode_get(map, key);
  return v ? replace(ed, v, value, err, err_sz) : insert(ed, map, key, value, err, err_sz);
}

static tdcr_status set_rotation(editor* ed, const tdcr_ynode* m, const double* rot, char* err,
                                size_t err_sz) {
  char a[3][40], list[140];
  for (int k = 0; k < 3; k++) snprintf(a[k], sizeof a[k], "%.6f", rot[k] * 180.0 / TDCR_PI);
  const tdcr_ynode* v = tdcr_ynode_get(m, "base_rotation_deg");
  if (v && tdcr_ynode_kind(v) == TDCR_YSEQUENCE && tdcr_ynode_size(v) == 3) {
    for (int k = 0; k < 3; k++) {
      tdcr_status s = replace(ed, tdcr_ynode_item(v, k), a[k], err, err_sz);
      if (s) return s;
    }
    return TDCR_OK;
  }
  snprintf(list, sizeof list, "[%s, %s, %s]", a[0], a[1], a[2]);
  return set_key(ed, m, "base_rotation_deg", list, err, err_sz);
}

static tdcr_status plan_edits(editor* ed, const tdcr_ynode* m, const tdcr_calib_result* res,
                              int params, char* err, size_t err_sz) {
  char buf[64];
  tdcr_status s = TDCR_OK;
  const tdcr_ynode* t = tdcr_ynode_get(m, "tendons");
  if (params & TDCR_CAL_YOUNGS) {
    snprintf(buf, sizeof buf, "%.9g", res->youngs);
    if ((s = set_key(ed, m, "youngs_modulus", buf, err, err_sz))) return s;
    const tdcr_ynode* G = tdcr_ynode_get(m, "shear_modulus");
    double G0v = 0.0;
    if (G && !tdcr_ynode_double(G, NULL, &G0v, NULL, 0) && res->param[0].start > 0.0) {
      snprintf(buf, sizeof buf, "%.9g", G0v * res->youngs / res->param[0].start);
      if ((s = replace(ed, G, buf, err, err_sz))) return s;
    }
  }
  if ((params & (TDCR_CAL_FRICTION | TDCR_CAL_PRETENSION)) && !t)
    return tdcr_ynode_error(m, TDCR_EINVAL, err, err_sz, "robot: no tendons mapping");
  if (params & TDCR_CAL_FRICTION) {
    snprintf(buf, sizeof buf, "%.9g", res->friction);
    if ((s = set_key(ed, t, "friction", buf, err, err_sz))) return s;
  }
  if (params & TDCR_CAL_PRETENSION) {
    const tdcr_ynode* pg = tdcr_ynode_get(t, "pretension_g");
    snprintf(buf, sizeof buf, "%.9g", pg ? res->pretension * 1000.0 / G0 : res->pretension);
    if ((s = pg ? replace(ed, pg, buf, err, err_sz)
                : set_key(ed, t, "pretension", buf, err, err_sz)))
      return s;
  }
  if (params & TDCR_CAL_ROTATION) s = set_rotation(ed, m, res->rotation, err, err_sz);
  return s;
}

static int by_offset(const void* a, const void* b) {
  const edit *x = a, *y = b;
  return (x->at > y->at) - (x->at < y->at);
}

static char* apply(editor* ed) {
  size_t size = ed->n_text + 1;
  for (int i = 0; i < ed->n_edit; i++) size += strlen(ed->e[i].with);
  char* out = malloc(size);
  if (!out) return NULL;
  qsort(ed->e, (size_t)ed->n_edit, sizeof ed->e[0], by_offset);
  size_t from = 0, n = 0;
  for (int i = 0; i < ed->n_edit; i++) {
    memcpy(out + n, ed->text + from, ed->e[i].at - from);
    n += ed->e[i].at - from;
    size_t w = strlen(ed->e[i].with);
    memcpy(out + n, ed->e[i].with, w);
    n += w;
    from = ed->e[i].at + ed->e[i].len;
  }
  memcpy(out + n, ed->text + from, ed->n_text - from);
  out[n + ed->n_text - from] = '\0';
  return out;
}

char* tdcr_robot_text_update(const char* text, const char* name, const tdcr_calib_result* res,
                             int params, char* err, size_t err_sz) {
  tdcr_ydoc* doc = NULL;
  char* out = NULL;
  editor* ed = calloc(1, sizeof *ed);
  if (!ed) return tdcr_errf(TDCR_EINVAL, err, err_sz, "%s: out of memory", name), NULL;
  ed->text = text;
  ed->n_text = strlen(text);
  ed->line_start[ed->n_line++] = 0;
  for (size_t i = 0; i < ed->n_text && ed->n_line < 8192; i++)
    if (text[i] == '\n') ed->line_start[ed->n_line++] = i + 1;
  if (tdcr_ydoc_load_string(text, name, &doc, err, err_sz)) goto done;
  const tdcr_ynode* m = tdcr_ynode_get(tdcr_ydoc_root(doc), "robot");
  if (!m || tdcr_ynode_kind(m) != TDCR_YMAPPING) {
    tdcr_errf(TDCR_EINVAL, err, err_sz, "%s: no robot mapping", name);
    goto done;
  }
  if (plan_edits(ed, m, res, params, err, err_sz)) goto done;
  if (!(out = apply(ed))) tdcr_errf(TDCR_EINVAL, err, err_sz, "%s: out of memory", name);
done:
  tdcr_ydoc_destroy(doc);
  free(ed);
  return out;
}
