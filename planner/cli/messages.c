/* messages.c: messages that say what to type instead.
 *
 * - A misspelt command or option gets the nearest name ("did you mean
 *   'solve'?", tdcr_nearest_word: Damerau-Levenshtein distance <= 2; the
 *   same rule the YAML loaders use for unknown keys, model/suggest.c).
 * - An option before the command ("lockplan --format json solve x") gets
 *   the corrected command line: options follow the command.
 * - An input file refused for a top-level key is looked at once more: its
 *   top-level keys tell its kind (target: a goal, steps: a sequence, ...),
 *   and a file of another command's kind gets that command ("a goal file:
 *   run 'lockplan plan FILE'"). Only then, so a file refused for its size
 *   or deep inside is never parsed twice.
 * - What was written to stdout is checked before the exit: a help text or
 *   version that could not be written (a full disk, /dev/full) is exit 3,
 *   as every report is.
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "cli_internal.h"
#include "tdcr_yaml.h"

/* ---------------------------------------------------------------- shell words */

/* w as one shell word: as it is when it is made of safe characters, else
 * in single quotes (a ' inside as '\'') */
static void shell_word(FILE* f, const char* w) {
  if (*w &&
      strspn(w, "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_./:=,+-@%^") ==
          strlen(w)) {
    fputs(w, f);
    return;
  }
  fputc('\'', f);
  for (const char* s = w; *s; s++) {
    if (*s == '\'')
      fputs("'\\''", f);
    else
      fputc(*s, f);
  }
  fputc('\'', f);
}

void cli_print_moved_command(FILE* f, int argc, char** argv, int cmd_at) {
  fputs("  lockplan ", f);
  shell_word(f, argv[cmd_at]);
  for (int i = 1; i < argc; i++) {
    if (i == cmd_at) continue;
    fputc(' ', f);
    shell_word(f, argv[i]);
  }
  fputc('\n', f);
}

/* ---------------------------------------------------------------- options */

void cli_unknown_option(const cli_command* c, const char* typed) {
  const char* names[256];
  int n = 0;
  for (const cli_option* o = c->options; o->name && n < 254; o++) names[n++] = o->name;
  names[n++] = "--help";
  const char* near = tdcr_nearest_word(typed, names, n);
  if (near)
    fprintf(stderr, "lockplan %s: unknown option '%s'; did you mean '%s'?\n", c->name, typed, near);
  else
    fprintf(stderr, "lockplan %s: unknown option '%s'\n", c->name, typed);
}

/* ---------------------------------------------------------------- file kinds */

typedef struct file_kind {
  const char* key;      /* a top-level key only this kind has */
  int robot_mapping;    /* 1: the key robot: holding a mapping (a robot file) */
  const char* kind;     /* "a goal file" */
  const char* commands; /* the commands that read it, space-separated, with spaces around */
  const char* advice;   /* what to run; %s is the file */
} file_kind;

/* In order: the first that matches is the file's kind (a report's robot: is
 * a mapping too, so tool: comes first). */
static const file_kind kinds[] = {
    {"tool", 0, "a report written by lockplan", " ", "it is an output, not an input"},
    {"robot", 1, "a robot file", " ",
     "give it with --robot (lockplan solve SEQUENCE.yaml --robot %s) or name it in an input's "
     "robot: key"},
    {"readings", 0, "a measurements file", " calibrate draw ", "run 'lockplan calibrate %s'"},
    {"target", 0, "a goal file", " plan ", "run 'lockplan plan %s'"},
    {"designs", 0, "a study file", " study ", "run 'lockplan study %s'"},
    {"targets", 0, "a study file", " study ", "run 'lockplan study %s'"},
    {"grid", 0, "a sweep file", " sweep ", "run 'lockplan sweep %s'"},
    {"cases", 0, "a sweep file", " sweep ", "run 'lockplan sweep %s'"},
    {"steps", 0, "a sequence file", " solve evaluate path draw ", "run 'lockplan solve %s'"},
};

enum { N_KIND = sizeof kinds / sizeof kinds[0] };

/* 1 when err ("FILE:LINE:COL: message") is about a top-level key of path:
 * an unknown or missing one, or a message whose key path has no '.' or
 * '[' ("robot: expected a string, got a mapping") */
static int about_top_level(const char* path, const char* err) {
  size_t n = strlen(path);
  if (strncmp(err, path, n) != 0 || err[n] != ':') return 0;
  const char* s = err + n + 1;
  for (int field = 0; field < 2; field++) { /* LINE: and COL: */
    size_t d = strspn(s, "0123456789");
    if (d == 0 || s[d] != ':') return 0;
    s += d + 1;
  }
  if (*s == ' ') s++;
  if (strncmp(s, "unknown top-level key", 21) == 0 || strncmp(s, "missing top-level key", 21) == 0)
    return 1;
  size_t k = strspn(s, "abcdefghijklmnopqrstuvwxyz_");
  return k > 0 && s[k] == ':';
}

/* The kind of the file at path from its top-level keys, or NULL. */
static const file_kind* kind_of(const char* path, const char** key) {
  tdcr_ydoc* doc = NULL;
  if (tdcr_ydoc_load(path, &doc, NULL, 0) != TDCR_OK) return NULL;
  const tdcr_ynode* root = tdcr_ydoc_root(doc);
  const file_kind* found = NULL;
  for (int i = 0; i < N_KIND && !found && tdcr_ynode_kind(root) == TDCR_YMAPPING; i++) {
    const tdcr_ynode* v = tdcr_ynode_get(root, kinds[i].key);
    if (v && (!kinds[i].robot_mapping || tdcr_ynode_kind(v) == TDCR_YMAPPING)) found = &kinds[i];
  }
  tdcr_ydoc_destroy(doc);
  if (found) *key = found->key;
  return found;
}

void cli_load_error(const char* cmd, const char* path, const char* err) {
  if (err && err[0])
    fprintf(stderr, "%s\n", err);
  else
    fprintf(stderr, "%s: cannot load\n", path);
  if (!path || strcmp(path, "-") == 0 || !err || !about_top_level(path, err)) return;
  const char* key = NULL;
  const file_kind* k = kind_of(path, &key);
  char word[64];
  snprintf(word, sizeof word, " %s ", cmd);
  if (!k || strstr(k->commands, word)) return; /* a file of this command: the error stands */
  char advice[1024];
  snprintf(advice, sizeof advice, k->advice, path);
  fprintf(stderr, "%s: this is %s (top-level key '%s'), not an input of 'lockplan %s': %s\n", path,
          k->kind, key, cmd, advice);
}

/* ---------------------------------------------------------------- stdout */

int cli_stdout_finish(int rc) {
  errno = 0;
  int bad = fflush(stdout) != 0;
  int e = errno;
  bad |= ferror(stdout) != 0;
  if (!bad) return rc;
  /* a report's writer has already said so and returned CLI_EXIT_IO */
  if (rc != CLI_EXIT_IO)
    fprintf(stderr, "lockplan: standard output: write failed: %s\n",
            e ? strerror(e) : "write error");
  return CLI_EXIT_IO;
}
