/* cli_args.c: the one argv scanner every subcommand uses, driven by the
 * subcommand's option table (cli_command.options).
 *
 * Accepts "--opt VALUE", "--opt=VALUE", "-o VALUE", "-oVALUE" (options with
 * a letter), flags, "-h"/"--help" and "--" (which ends the options); exactly
 * one positional argument (the input file; "-" is one). An option is known
 * only when the table lists it, so what the parser accepts, what --help
 * lists, the man page and the completion are the same set. --max-steps,
 * the limit of every subcommand that reads a sequence, is set here
 * (limits.c). What an option means is the subcommand's: its set_option and
 * flag get the name as typed (an alias or the letter form) and the value. */
#include <stdio.h>
#include <string.h>

#include "cli_internal.h"

static const cli_option* find_name(const cli_option* t, const char* name, size_t len) {
  for (; t->name; t++)
    if (strlen(t->name) == len && strncmp(t->name, name, len) == 0) return t;
  return NULL;
}

static const cli_option* find_letter(const cli_option* t, char letter) {
  for (; t->name; t++)
    if (t->letter && t->letter == letter) return t;
  return NULL;
}

const cli_option* cli_option_canonical(const cli_option* table, const cli_option* o) {
  if (!o->alias_of) return o;
  const cli_option* c = find_name(table, o->alias_of, strlen(o->alias_of));
  return c ? c : o;
}

/* One option o, typed as `typed`, with its value (NULL for a flag). */
static int apply(const cli_command* c, const cli_option* o, const char* typed, const char* value,
                 void* a) {
  const cli_option* k = cli_option_canonical(c->options, o);
  if (!k->arg) {
    if (c->flag && c->flag(a, typed)) return 0;
    fprintf(stderr, "lockplan %s: unknown option '%s'\n", c->name, typed);
    return -1;
  }
  if (!value) {
    fprintf(stderr, "lockplan %s: option '%s' needs a value\n", c->name, typed);
    return -1;
  }
  if (strcmp(k->name, "--max-steps") == 0) return cli_limit_set_steps(c->name, value);
  int lim = cli_limit_option(c->name, k->name, value);
  if (lim != 1) return lim;
  return c->set_option(a, typed, value);
}

/* argv[*i], a long option; may consume argv[*i + 1] as its value */
static int long_option(const cli_command* c, int argc, char** argv, int* i, void* a) {
  const char* arg = argv[*i];
  const char* eq = strchr(arg, '=');
  size_t len = eq ? (size_t)(eq - arg) : strlen(arg);
  const cli_option* o = find_name(c->options, arg, len);
  char name[64];
  snprintf(name, sizeof name, "%.*s", (int)len, arg);
  if (!o) {
    cli_unknown_option(c, name);
    return -1;
  }
  if (!cli_option_canonical(c->options, o)->arg) {
    if (!eq) return apply(c, o, name, NULL, a);
    fprintf(stderr, "lockplan %s: option '%s' takes no value\n", c->name, name);
    return -1;
  }
  const char* value = eq ? eq + 1 : *i + 1 < argc ? argv[++*i] : NULL;
  return apply(c, o, name, value, a);
}

/* argv[*i], "-X" or "-XVALUE" */
static int letter_option(const cli_command* c, int argc, char** argv, int* i, void* a) {
  const char* arg = argv[*i];
  const cli_option* o = find_letter(c->options, arg[1]);
  char name[3] = {'-', arg[1], '\0'};
  if (!o && arg[2]) { /* "-format": a long option with one dash? */
    cli_unknown_option(c, arg);
    return -1;
  }
  if (!o || (!o->arg && arg[2])) {
    fprintf(stderr, "lockplan %s: unknown option '%s'\n", c->name, arg);
    return -1;
  }
  if (!o->arg) return apply(c, o, name, NULL, a);
  const char* value = arg[2] ? arg + 2 : *i + 1 < argc ? argv[++*i] : NULL;
  return apply(c, o, name, value, a);
}

int cli_parse_args(const cli_command* c, int argc, char** argv, void* a, const char** positional) {
  int opts_done = 0;
  *positional = NULL;
  for (int i = 1; i < argc; i++) {
    const char* arg = argv[i];
    int rc = 0;
    if (opts_done || arg[0] != '-' || strcmp(arg, "-") == 0) {
      if (*positional || !c->input) {
        fprintf(stderr, "lockplan %s: unexpected argument '%s'\n", c->name, arg);
        return -1;
      }
      *positional = arg;
    } else if (strcmp(arg, "--") == 0) {
      opts_done = 1;
    } else if (strcmp(arg, "-h") == 0 || strcmp(arg, "--help") == 0) {
      return 1;
    } else if (arg[1] == '-') {
      rc = long_option(c, argc, argv, &i, a);
    } else {
      rc = letter_option(c, argc, argv, &i, a);
    }
    if (rc != 0) return -1;
  }
  if (!*positional && c->input) { /* input NULL: a command without one (serve) */
    fprintf(stderr, "lockplan %s: missing %s\n", c->name, c->input);
    return -1;
  }
  return 0;
}
