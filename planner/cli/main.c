/* main.c: entry point of `lockplan`: subcommand dispatch and top-level help.
 *
 * Each subcommand is one cli_command (its name, summary, option table,
 * help texts and main function; cli_internal.h), defined in its own file
 * under planner/cli/; a new command is one row of `commands`. GSL's error
 * handler is process-global and aborts by default, so it is switched off
 * before anything else (the library never installs one). A misspelt
 * command gets the nearest one, an option before the command the corrected
 * line (messages.c); stdout is checked before the exit (cli_stdout_finish).
 */
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "cli_internal.h"

static const cli_command* const commands[] = {
    &cli_solve_command,     &cli_evaluate_command, &cli_sweep_command,
    &cli_plan_command,      &cli_path_command,     &cli_draw_command,
    &cli_calibrate_command, &cli_study_command,    &cli_serve_command,
};

enum { N_COMMAND = sizeof commands / sizeof commands[0] };

static const cli_command* find_command(const char* name) {
  for (int i = 0; i < N_COMMAND; i++) {
    if (strcmp(commands[i]->name, name) == 0) return commands[i];
  }
  return NULL;
}

/* "lockplan: unknown command 'slove'; did you mean 'solve'?" (who: "lockplan"
 * or "lockplan help"); the words of `lockplan --help` count too */
static void unknown_command(const char* who, const char* name) {
  const char* names[N_COMMAND + 2];
  for (int i = 0; i < N_COMMAND; i++) names[i] = commands[i]->name;
  names[N_COMMAND] = "help";
  names[N_COMMAND + 1] = "version";
  const char* near = tdcr_nearest_word(name, names, N_COMMAND + 2);
  if (near)
    fprintf(stderr, "%s: unknown command '%s'; did you mean '%s'?\n", who, name, near);
  else
    fprintf(stderr, "%s: unknown command '%s'\n", who, name);
}

/* argv[1] is an option that is not the program's own: when a command
 * follows, say that options follow the command and show the corrected line */
static void option_first(int argc, char** argv) {
  for (int i = 2; i < argc; i++) {
    if (!find_command(argv[i])) continue;
    fprintf(stderr, "lockplan: '%s' before the command: options follow the command, as in\n",
            argv[1]);
    cli_print_moved_command(stderr, argc, argv, i);
    return;
  }
  const char* const own[] = {"--help", "--version", NULL};
  const char* near = tdcr_nearest_word(argv[1], own, -1);
  if (near)
    fprintf(stderr, "lockplan: unknown option '%s'; did you mean '%s'?\n", argv[1], near);
  else
    fprintf(stderr,
            "lockplan: unknown option '%s' (the options of a command follow it: "
            "lockplan COMMAND [OPTIONS] INPUT)\n",
            argv[1]);
}

static void usage(FILE* f) {
  fputs(
      "usage: lockplan COMMAND [ARGS...]\n"
      "       lockplan help [COMMAND] | --help | --version | -v | version\n",
      f);
}

static void help(FILE* f) {
  fputs("lockplan " LOCKPLAN_VERSION
        ": static model and lock planning for tendon-driven continuum robots\n"
        "with rod-based locking.\n\n",
        f);
  usage(f);
  fputs("\ncommands:\n", f);
  for (int i = 0; i < N_COMMAND; i++) {
    fprintf(f, "  %-10s %s\n", commands[i]->name, commands[i]->summary);
  }
  fputs(
      "\nRun 'lockplan help COMMAND' or 'lockplan COMMAND --help' for its options.\n"
      "Units are SI (m, N, N*m, rad) in every input and output; every compliance and\n"
      "CMI names its unit (the 6x6 CMI in rad^3/N^6, the translational one in m^3/N^3).\n"
      "An option's value is --name VALUE or --name=VALUE (-o VALUE or -oVALUE for a\n"
      "letter); where -o is optional, no -o or -o - writes to stdout.\n\n"
      "exit codes:\n",
      f);
  for (int i = 0; cli_exit_codes[i].text; i++)
    fprintf(f, "  %-5d%s\n", cli_exit_codes[i].code, cli_exit_codes[i].text);
  fprintf(f, "%s\n", cli_exit_note);
}

/* lockplan help [COMMAND] */
static int help_main(int argc, char** argv) {
  if (argc < 3) {
    help(stdout);
    return CLI_EXIT_OK;
  }
  if (argc > 3) {
    fputs("lockplan help: too many arguments\n", stderr);
    usage(stderr);
    return CLI_EXIT_INPUT;
  }
  const cli_command* c = find_command(argv[2]);
  if (!c) {
    unknown_command("lockplan help", argv[2]);
    usage(stderr);
    return CLI_EXIT_INPUT;
  }
  cli_help(stdout, c);
  return CLI_EXIT_OK;
}

/* lockplan --dump-man FILE [DATADIR] | --dump-completion FILE: the man
 * page and the bash completion, from the command tables, written atomically
 * ("-": stdout). The build runs them (CMakeLists.txt); not in --help. */
static int dump_main(int argc, char** argv) {
  int man = strcmp(argv[1], "--dump-man") == 0;
  if (argc < 3 || argc > (man ? 4 : 3)) {
    fprintf(stderr, "usage: lockplan %s FILE%s\n", argv[1], man ? " [DATADIR]" : "");
    return CLI_EXIT_INPUT;
  }
  char err[1024] = "";
  cli_output out;
  if (cli_output_open(&out, argv[2], err, sizeof err) != 0) {
    fprintf(stderr, "lockplan %s: %s\n", argv[1], err);
    return CLI_EXIT_IO;
  }
  int bad = man ? cli_write_man(out.f, commands, N_COMMAND, argc > 3 ? argv[3] : NULL)
                : cli_write_completion(out.f, commands, N_COMMAND);
  if (bad) {
    fprintf(stderr, "lockplan %s: %s: write failed\n", argv[1], argv[2]);
    cli_output_abort(&out);
    return CLI_EXIT_IO;
  }
  if (cli_output_commit(&out, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan %s: %s\n", argv[1], err);
    return CLI_EXIT_IO;
  }
  return CLI_EXIT_OK;
}

static int run(int argc, char** argv) {
  if (argc < 2) {
    usage(stderr);
    fputs("Run 'lockplan --help' for the list of commands.\n", stderr);
    return CLI_EXIT_INPUT;
  }
  const char* name = argv[1];
  if (strcmp(name, "--help") == 0 || strcmp(name, "-h") == 0) {
    help(stdout);
    return CLI_EXIT_OK;
  }
  if (strcmp(name, "--version") == 0 || strcmp(name, "-v") == 0 || strcmp(name, "version") == 0) {
    printf("lockplan %s\n", LOCKPLAN_VERSION);
    return CLI_EXIT_OK;
  }
  if (strcmp(name, "help") == 0) return help_main(argc, argv);
  if (strcmp(name, "--dump-man") == 0 || strcmp(name, "--dump-completion") == 0)
    return dump_main(argc, argv);
  const cli_command* c = find_command(name);
  if (!c && name[0] == '-' && name[1]) {
    option_first(argc, argv);
    usage(stderr);
    return CLI_EXIT_INPUT;
  }
  if (!c) {
    unknown_command("lockplan", name);
    usage(stderr);
    return CLI_EXIT_INPUT;
  }
  return c->run(argc - 1, argv + 1);
}

int main(int argc, char** argv) {
  gsl_set_error_handler_off();
  cli_signals_install();
  /* a help text or version that did not reach stdout is exit 3, as a report */
  return cli_stdout_finish(run(argc, argv));
}
