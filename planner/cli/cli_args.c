/* cli_args.c: the one argv scanner every subcommand uses.
 *
 * Accepts "--opt VALUE", "--opt=VALUE", "-oFILE", "-h"/"--help" and "--"
 * (which ends the options); exactly one positional argument (the input
 * file). --max-steps N, common to every subcommand, is handled here. What an option means is the
 * subcommand's: it gives whether a name takes a value, a setter, and optionally a handler for
 * flags. */
#include <stdio.h>
#include <string.h>

#include "cli_internal.h"

/* "--name=value": the name into buf (truncated), returns the value */
static const char* split_eq(const char* arg, char* buf, size_t sz) {
  const char* eq = strchr(arg, '=');
  size_t n = (size_t)(eq - arg);
  if (n >= sz) n = sz - 1;
  memcpy(buf, arg, n);
  buf[n] = '\0';
  return eq + 1;
}

int cli_parse_args(const cli_argspec* spec, int argc, char** argv, void* a,
                   const char** positional) {
  int opts_done = 0;
  *positional = NULL;
  for (int i = 1; i < argc; i++) {
    const char* arg = argv[i];
    if (opts_done || arg[0] != '-' || strcmp(arg, "-") == 0) {
      if (*positional) {
        fprintf(stderr, "lockplan %s: unexpected argument '%s'\n", spec->cmd, arg);
        return -1;
      }
      *positional = arg;
    } else if (strcmp(arg, "--") == 0) {
      opts_done = 1;
    } else if (strcmp(arg, "-h") == 0 || strcmp(arg, "--help") == 0) {
      return 1;
    } else if (spec->flag && spec->flag(a, arg)) {
      continue;
    } else if (strcmp(arg, "--max-steps") == 0 || strncmp(arg, "--max-steps=", 12) == 0) {
      /* a limit of every subcommand (limits.c) */
      const char* v = arg[11] == '=' ? arg + 12 : i + 1 < argc ? argv[++i] : NULL;
      if (cli_limit_set_steps(spec->cmd, v) != 0) return -1;
    } else if (strncmp(arg, "-o", 2) == 0 && arg[2]) {
      if (spec->set_option(a, "-o", arg + 2) != 0) return -1;
    } else if (strncmp(arg, "--", 2) == 0 && strchr(arg, '=')) {
      char name[32];
      const char* value = split_eq(arg, name, sizeof name);
      if (!spec->takes_value(name)) {
        fprintf(stderr, "lockplan %s: unknown option '%s'\n", spec->cmd, name);
        return -1;
      }
      if (spec->set_option(a, name, value) != 0) return -1;
    } else if (spec->takes_value(arg)) {
      if (spec->set_option(a, arg, i + 1 < argc ? argv[++i] : NULL) != 0) return -1;
    } else {
      fprintf(stderr, "lockplan %s: unknown option '%s'\n", spec->cmd, arg);
      return -1;
    }
  }
  if (!*positional) {
    fprintf(stderr, "lockplan %s: missing %s\n", spec->cmd, spec->input);
    return -1;
  }
  return 0;
}
