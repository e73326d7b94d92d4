/* cli_help.c: `lockplan CMD --help` and the usage lines after bad
 * arguments, printed from the command's table (cli_command), so that the
 * options --help lists are the ones the parser accepts (cli_args.c).
 *
 * Layout of --help: the usage line(s) (every option of the table, wrapped at
 * 79 columns), the description, "options:" with one row per option (its
 * text from the command's help_column on, continuation lines indented to
 * it; a label too long for the column puts the text on the next line),
 * aliases as rows of their own, -h, the value syntax, the notes, and the
 * exit codes. */
#include <stdio.h>
#include <string.h>

#include "cli_internal.h"

enum { WIDTH = 79 };

const cli_exit cli_exit_codes[] = {
    {0, "success (every step converged)"},
    {1, "a step (or a sweep run) did not converge (its report is still written)"},
    {2, "bad arguments or bad input file"},
    {3, "output could not be written"},
    {4, "plan: the goal was not reached (the closest plan is still written)"},
    {130, "interrupted by SIGINT"},
    {143, "interrupted by SIGTERM"},
    {129, "interrupted by SIGHUP"},
    {141, "the reader of a pipe closed early (SIGPIPE; exit 3 when SIGPIPE is ignored)"},
    {0, NULL}};

const char cli_exit_note[] =
    "After a signal no output file is left half written and no temporary file remains\n"
    "(but lockplan study's RESULTS.csv.part, its resume file, kept on purpose).\n"
    "Pipes: when the reader of a pipe closes early (lockplan solve X.yaml | head), the\n"
    "next write to it ends lockplan silently with exit status 141 (128 + SIGPIPE), as\n"
    "the signals above: what went through the pipe stops there, an output file already\n"
    "complete stays, none is left half written and no temporary file remains. When\n"
    "SIGPIPE is ignored (trap '' PIPE in the shell that starts it), that write fails with\n"
    "EPIPE instead: 'write failed: Broken pipe' on stderr and exit status 3, as for a\n"
    "full disk.";

/* ---------------------------------------------------------------- @key@ */

static const char* common_value(const char* key, char* buf, size_t n) {
  if (strcmp(key, "max_steps") == 0) {
    snprintf(buf, n, "%d", CLI_DEFAULT_MAX_STEPS);
    return buf;
  }
  if (strcmp(key, "max_obstacles") == 0) {
    snprintf(buf, n, "%d", TDCR_DEFAULT_MAX_OBSTACLES);
    return buf;
  }
  if (strcmp(key, "max_waypoints") == 0) {
    snprintf(buf, n, "%d", TDCR_DEFAULT_MAX_WAYPOINTS);
    return buf;
  }
  if (strcmp(key, "max_readings") == 0) {
    snprintf(buf, n, "%d", TDCR_DEFAULT_MAX_READINGS);
    return buf;
  }
  if (strcmp(key, "max_input_mb") == 0) {
    snprintf(buf, n, "%g", TDCR_DEFAULT_MAX_INPUT_MB);
    return buf;
  }
  return NULL;
}

char* cli_help_expand(const cli_command* c, const char* text, char* buf, size_t n) {
  size_t out = 0;
  buf[0] = '\0';
  for (const char* s = text; *s && out + 1 < n;) {
    const char* end = *s == '@' ? strchr(s + 1, '@') : NULL;
    char key[64], val[512];
    const char* v = NULL;
    if (end && end - s - 1 > 0 && (size_t)(end - s - 1) < sizeof key) {
      snprintf(key, sizeof key, "%.*s", (int)(end - s - 1), s + 1);
      v = common_value(key, val, sizeof val);
      if (!v && c->help_value) v = c->help_value(key, val, sizeof val);
    }
    if (v) {
      out += (size_t)snprintf(buf + out, n - out, "%s", v);
      if (out >= n) out = n - 1;
      s = end + 1;
    } else {
      buf[out++] = *s++;
      buf[out] = '\0';
    }
  }
  return buf;
}

/* ---------------------------------------------------------------- usage */

/* "-o FILE", "--seed N", "--quiet" */
static void option_word(const cli_option* table, const cli_option* o, char* buf, size_t n) {
  const cli_option* k = cli_option_canonical(table, o);
  if (o->letter)
    snprintf(buf, n, "-%c%s%s", o->letter, k->arg ? " " : "", k->arg ? k->arg : "");
  else
    snprintf(buf, n, "%s%s%s", o->name, k->arg ? " " : "", k->arg ? k->arg : "");
}

/* Greedy filling at WIDTH columns: *col is the current column. */
static void put_word(FILE* f, const char* w, int* col, int indent) {
  int len = (int)strlen(w);
  if (*col > indent && *col + 1 + len > WIDTH) {
    fprintf(f, "\n%*s", indent, "");
    *col = indent;
  } else if (*col > indent) {
    fputc(' ', f);
    (*col)++;
  }
  fputs(w, f);
  *col += len;
}

static void usage_lines(FILE* f, const cli_command* c) {
  int col = fprintf(f, "usage: lockplan %s ", c->name);
  int indent = col;
  if (c->input) put_word(f, c->input, &col, indent);
  char w[256], b[260];
  for (int pass = 0; pass < 2; pass++) {
    for (const cli_option* o = c->options; o->name; o++) {
      if (o->alias_of || o->required != (pass == 0)) continue;
      option_word(c->options, o, w, sizeof w);
      snprintf(b, sizeof b, o->required ? "%s" : "[%s]", w);
      put_word(f, b, &col, indent);
    }
  }
  fputc('\n', f);
}

void cli_usage(FILE* f, const cli_command* c) {
  usage_lines(f, c);
  fprintf(f, "Run 'lockplan %s --help' for details.\n", c->name);
}

/* ---------------------------------------------------------------- --help */

/* text filled from column col to WIDTH, broken at spaces ('~' is a space
 * that does not break) */
static void put_filled(FILE* f, const char* text, int col) {
  int at = col;
  for (const char* s = text; *s;) {
    size_t len = strcspn(s, " ");
    if (at > col && at + 1 + (int)len > WIDTH) {
      fprintf(f, "\n%*s", col, "");
      at = col;
    } else if (at > col) {
      fputc(' ', f);
      at++;
    }
    for (size_t i = 0; i < len; i++) fputc(s[i] == '~' ? ' ' : s[i], f);
    at += (int)len;
    s += len;
    while (*s == ' ') s++;
  }
  fputc('\n', f);
}

static void option_row(FILE* f, const cli_command* c, const cli_option* o) {
  const cli_option* k = cli_option_canonical(c->options, o);
  char label[256], text[4096], alias[128], letter[8] = "";
  if (o->letter) snprintf(letter, sizeof letter, "-%c, ", o->letter);
  int n = snprintf(label, sizeof label, "  %s%s%s%s", letter, o->name, k->arg ? " " : "",
                   k->arg ? k->arg : "");
  if (n + 1 > c->help_column) {
    fprintf(f, "%s\n%*s", label, c->help_column, "");
  } else {
    fprintf(f, "%-*s", c->help_column, label);
  }
  if (o->alias_of) {
    snprintf(alias, sizeof alias, "the same as %s", o->alias_of);
    put_filled(f, alias, c->help_column);
  } else {
    put_filled(f, cli_help_expand(c, o->help, text, sizeof text), c->help_column);
  }
}

static void exit_codes(FILE* f, const cli_exit* e) {
  int col = fprintf(f, "exit codes: ");
  char w[16];
  for (int i = 0; e[i].text; i++) {
    /* word by word, the code kept with the first word of its text */
    snprintf(w, sizeof w, "%d", e[i].code);
    const char* s = e[i].text;
    int first = 1;
    while (*s) {
      size_t len = strcspn(s, " ");
      int l = len < 200 ? (int)len : 200;
      char word[256];
      snprintf(word, sizeof word, "%s%s%.*s%s", first ? w : "", first ? " " : "", l, s,
               s[len] ? "" : (e[i + 1].text ? "," : "."));
      put_word(f, word, &col, 12);
      first = 0;
      s += len;
      while (*s == ' ') s++;
    }
  }
  fputc('\n', f);
}

void cli_help(FILE* f, const cli_command* c) {
  char text[8192];
  usage_lines(f, c);
  fprintf(f, "\n%s\n\noptions:\n", cli_help_expand(c, c->description, text, sizeof text));
  for (const cli_option* o = c->options; o->name; o++) option_row(f, c, o);
  fprintf(f, "%-*s%s\n", c->help_column, "  -h, --help", "show this help");
  fputs(
      "\nValues: --name VALUE or --name=VALUE, and -o VALUE or -oVALUE for an option\n"
      "with a letter; -- ends the options.\n\n",
      f);
  if (c->notes) fprintf(f, "%s\n\n", cli_help_expand(c, c->notes, text, sizeof text));
  exit_codes(f, c->exits);
}
