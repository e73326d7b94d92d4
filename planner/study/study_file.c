/* study_file.c: the results file of a study, written incrementally and
 * resumable.
 *
 * While a study runs, each completed plan's row is appended to PATH.part
 * and flushed, in completion order, so a crash or a kill loses at most the
 * row being written. --resume reads PATH.part (or a finished PATH), checks
 * the header, that every row was made with this study's fingerprint (the
 * version, the robot, every setting that changes a row: refused with what
 * changed otherwise) and belongs to this study (index, design, mechanisms,
 * target and objective agree), keeps the complete rows, drops a trailing
 * partial line and the rows of plans stopped by their time limit (which
 * depends on the machine's load: they run again; a solve cap is part of
 * the study and its rows are kept), says so (tdcr_study_file_note), writes
 * the kept rows
 * back to PATH.part and goes on appending. PATH.part is the resume file: a
 * failed write (a full disk) or a signal leaves it, on purpose. At the end
 * the rows are written in index order to PATH atomically (a temporary
 * file, fsync, rename) and PATH.part is removed: the final file is the one
 * an uninterrupted serial run writes, save the time_s column. Rows are
 * regenerated from the parsed results, which round-trip exactly (17
 * significant digits).
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "study_internal.h"

#define ROW_MAX 2048

struct tdcr_study_file {
  const tdcr_study* s;
  char* path;
  char* part;
  FILE* f; /* PATH.part, appending */
  long n, n_done;
  tdcr_study_result* res; /* (n) */
  unsigned char* done;    /* (n) */
  char note[1024];        /* what resuming dropped ("" if nothing) */
};

static char* with_suffix(const char* path, const char* suffix) {
  size_t a = strlen(path), b = strlen(suffix);
  char* p = malloc(a + b + 1);
  if (!p) return NULL;
  memcpy(p, path, a);
  memcpy(p + a, suffix, b + 1);
  return p;
}

void tdcr_study_file_close(tdcr_study_file* f) {
  if (!f) return;
  if (f->f) fclose(f->f);
  free(f->path);
  free(f->part);
  free(f->res);
  free(f->done);
  free(f);
}

int tdcr_study_file_done(const tdcr_study_file* f, long index) {
  return index >= 0 && index < f->n && f->done[index];
}

long tdcr_study_file_count(const tdcr_study_file* f) {
  return f->n_done;
}

const tdcr_study_result* tdcr_study_file_result(const tdcr_study_file* f, long index) {
  return tdcr_study_file_done(f, index) ? &f->res[index] : NULL;
}

/* 1 if a parsed row is plan r->index of s as the row names it */
static int belongs(const tdcr_study* s, const tdcr_study_result* r, const char* line) {
  int di, ti, oi;
  if (r->index < 0 || r->index >= tdcr_study_size(s)) return 0;
  tdcr_study_split(s, r->index, &di, &ti, &oi);
  if (di != r->design || ti != r->target) return 0;
  tdcr_study_result copy = *r;
  copy.objective = oi;
  char again[ROW_MAX];
  /* the row made again from what was parsed must be the row read */
  return tdcr_study_csv_row(s, &copy, again, sizeof again) > 0 && strcmp(again, line) == 0;
}

/* Read the rows of an existing file into f: every complete row must be a
 * plan of this study made with its fingerprint; a last line without its
 * newline (cut by a kill or a full disk) is dropped and said so in f->note. */
static tdcr_status read_rows(tdcr_study_file* f, const char* path, char* err, size_t err_sz) {
  FILE* in = fopen(path, "r");
  if (!in) {
    if (errno == ENOENT) return TDCR_OK;
    snprintf(err, err_sz, "%s: cannot read: %s", path, strerror(errno));
    return TDCR_EIO;
  }
  char line[ROW_MAX];
  tdcr_status st = TDCR_OK;
  int lineno = 1, n_again = 0;
  if (!fgets(line, sizeof line, in) || strcmp(line, tdcr_study_csv_header()) != 0) {
    snprintf(err, err_sz, "%s:1:1: not a study results file (the header differs)", path);
    st = TDCR_EPARSE;
  }
  while (!st && fgets(line, sizeof line, in)) {
    lineno++;
    size_t len = strlen(line);
    if (len == 0 || line[len - 1] != '\n') {
      int c = getc(in);
      if (c != EOF) { /* no newline within ROW_MAX: not a row */
        snprintf(err, err_sz, "%s:%d:1: the line is longer than a row (%d bytes)", path, lineno,
                 ROW_MAX - 1);
        st = TDCR_EPARSE;
        break;
      }
      /* the last line, cut: its plan runs again */
      snprintf(f->note, sizeof f->note,
               "%s:%d: the last line is incomplete (%zu bytes, no newline: a run was cut while "
               "writing it): dropped, its plan runs again",
               path, lineno, len);
      break;
    }
    char fp[512];
    if (f->s->fingerprint && study_csv_fingerprint(line, fp, sizeof fp) == 0 &&
        strcmp(fp, f->s->fingerprint) != 0) {
      char what[768];
      study_fingerprint_diff(fp, f->s->fingerprint, what, sizeof what);
      snprintf(err, err_sz,
               "%s:%d:1: the rows were made with other settings: %s; --resume would mix the "
               "two (run without --resume to start afresh, or use another -o)",
               path, lineno, what);
      st = TDCR_EINVAL;
      break;
    }
    tdcr_study_result r;
    if (tdcr_study_csv_parse(line, &r) || !belongs(f->s, &r, line)) {
      snprintf(err, err_sz, "%s:%d:1: the row is not a plan of this study", path, lineno);
      st = TDCR_EPARSE;
      break;
    }
    int di, ti, oi;
    tdcr_study_split(f->s, r.index, &di, &ti, &oi);
    r.objective = oi;
    /* a plan cut by its time limit (or a callback) ended where the machine's
       load put it, not where the study does: it runs again */
    if (r.stopped_by && strcmp(r.stopped_by, "max_solves") != 0) {
      n_again++;
      continue;
    }
    if (!f->done[r.index]) {
      f->res[r.index] = r;
      f->done[r.index] = 1;
      f->n_done++;
    }
  }
  fclose(in);
  if (!st && n_again) {
    size_t n = strlen(f->note);
    snprintf(f->note + n, sizeof f->note - n,
             "%s%s: %d row%s of plans cut short by the time limit or an interruption "
             "(where that falls depends on the machine's load, not on the study): %s again",
             n ? "; " : "", path, n_again, n_again == 1 ? "" : "s",
             n_again == 1 ? "its plan runs" : "their plans run");
  }
  return st;
}

const char* tdcr_study_file_note(const tdcr_study_file* f) {
  return f->note;
}

static tdcr_status write_row(FILE* out, const tdcr_study* s, const tdcr_study_result* r) {
  char row[ROW_MAX];
  if (tdcr_study_csv_row(s, r, row, sizeof row) < 0) return TDCR_EINVAL;
  return fputs(row, out) < 0 ? TDCR_EIO : TDCR_OK;
}

/* PATH.part afresh with the header and the rows held, opened to append. */
static tdcr_status start_part(tdcr_study_file* f, char* err, size_t err_sz) {
  FILE* out = fopen(f->part, "w");
  tdcr_status st = out ? TDCR_OK : TDCR_EIO;
  if (!st && fputs(tdcr_study_csv_header(), out) < 0) st = TDCR_EIO;
  for (long i = 0; !st && i < f->n; i++)
    if (f->done[i]) st = write_row(out, f->s, &f->res[i]);
  if (out && (fflush(out) || st)) {
    fclose(out);
    out = NULL;
    if (!st) st = TDCR_EIO;
  }
  if (st) {
    snprintf(err, err_sz, "%s: cannot write: %s", f->part, strerror(errno));
    return st;
  }
  f->f = out;
  return TDCR_OK;
}

tdcr_study_file* tdcr_study_file_open(const tdcr_study* s, const char* path, int resume,
                                      tdcr_status* status, char* err, size_t err_sz) {
  tdcr_status st = TDCR_ENOMEM;
  tdcr_study_file* f = calloc(1, sizeof *f);
  if (status) *status = st;
  if (!f) return NULL;
  f->s = s;
  f->n = tdcr_study_size(s);
  f->res = calloc((size_t)f->n, sizeof *f->res);
  f->done = calloc((size_t)f->n, 1);
  f->path = with_suffix(path, "");
  f->part = with_suffix(path, ".part");
  if (!f->res || !f->done || !f->path || !f->part) {
    snprintf(err, err_sz, "%s: out of memory", path);
    goto fail;
  }
  if (resume) {
    /* the partial file is the newer one when both exist */
    const char* from = access(f->part, F_OK) == 0 ? f->part : f->path;
    if ((st = read_rows(f, from, err, err_sz))) goto fail;
  }
  if ((st = start_part(f, err, err_sz))) goto fail;
  if (status) *status = TDCR_OK;
  return f;
fail:
  if (status) *status = st;
  tdcr_study_file_close(f);
  return NULL;
}

tdcr_status tdcr_study_file_add(tdcr_study_file* f, const tdcr_study_result* res, char* err,
                                size_t err_sz) {
  if (res->index < 0 || res->index >= f->n) return TDCR_EINVAL;
  if (f->done[res->index]) return TDCR_OK;
  tdcr_study_result* r = &f->res[res->index];
  *r = *res;
  /* keep what the row keeps, so a resumed run summarises the same numbers */
  char row[ROW_MAX];
  if (tdcr_study_csv_row(f->s, r, row, sizeof row) < 0 || tdcr_study_csv_parse(row, r)) {
    snprintf(err, err_sz, "%s: row %ld does not fit", f->part, res->index);
    return TDCR_EINVAL;
  }
  r->objective = res->objective;
  if (fputs(row, f->f) < 0 || fflush(f->f)) {
    snprintf(err, err_sz, "%s: cannot write: %s", f->part, strerror(errno));
    return TDCR_EIO;
  }
  f->done[res->index] = 1;
  f->n_done++;
  return TDCR_OK;
}

tdcr_status tdcr_study_file_finish(tdcr_study_file* f, char* err, size_t err_sz) {
  if (f->n_done != f->n) {
    snprintf(err, err_sz, "%s: %ld of %ld plans have no row yet", f->path, f->n - f->n_done, f->n);
    return TDCR_EINVAL;
  }
  char* tmp = with_suffix(f->path, ".tmp");
  if (!tmp) return TDCR_ENOMEM;
  FILE* out = fopen(tmp, "w");
  tdcr_status st = out ? TDCR_OK : TDCR_EIO;
  if (!st && fputs(tdcr_study_csv_header(), out) < 0) st = TDCR_EIO;
  for (long i = 0; !st && i < f->n; i++) st = write_row(out, f->s, &f->res[i]);
  if (out) {
    if (fflush(out) || fsync(fileno(out))) st = TDCR_EIO;
    if (fclose(out)) st = TDCR_EIO;
  }
  if (!st && rename(tmp, f->path)) st = TDCR_EIO;
  if (st) {
    snprintf(err, err_sz, "%s: cannot write: %s", f->path, strerror(errno));
    remove(tmp);
  } else {
    if (f->f) fclose(f->f);
    f->f = NULL;
    remove(f->part);
  }
  free(tmp);
  return st;
}
