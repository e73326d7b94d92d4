/* main.c: entry point of `lockplan`: subcommand dispatch and top-level help.
 *
 * Each subcommand is one row of a table: its name, a one-line summary, its
 * main function and its help. A row whose main is NULL is a subcommand this
 * build does not have; it answers "not available in this build" with exit
 * code 2, so scripts can tell it from a failed run. GSL's error handler is
 * process-global and aborts by default, so it is switched off before
 * anything else (the library never installs one).
 */
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "cli_internal.h"

typedef struct command {
  const char* name;
  const char* summary;
  int (*run)(int argc, char** argv); /* NULL: not in this build */
  void (*help)(FILE* f);
  const char* needs; /* what a build needs for it, for the error message */
} command;

/* Each command's main and help live in their own file under planner/cli/;
 * a new command is one row here. */
static const command commands[] = {
    {"solve", "solve a lock sequence step by step; report shapes and locked portions",
     cli_solve_main, cli_solve_help, NULL},
    {"evaluate", "tip compliance and CMI of a sequence, and of its reversed-order counterpart",
     cli_evaluate_main, cli_evaluate_help, NULL},
    {"sweep", "CMI over a grid of lock disks and robot parameters: CSV and PNG/SVG charts",
     cli_sweep_main, cli_sweep_help, NULL},
    {"plan", "find a lock sequence that reaches a goal", cli_plan, cli_plan_help, NULL},
    {"path", "plan tension paths between the steps of a sequence (obstacles, lock limits)",
     cli_path_main, cli_path_help, NULL},
    {"draw", "pictures of a sequence, plan or tension path: PNG, SVG or interactive HTML",
     cli_draw_main, cli_draw_help, NULL},
    {"calibrate", "fit E, base rotation, friction, pretension to measured shapes (Tables I-II)",
     cli_calibrate_main, cli_calibrate_help, NULL},
    {"study", "run a study: designs x targets x objectives on all cores (and MPI ranks)",
     cli_study_main, cli_study_help, NULL},
};

enum { N_COMMAND = sizeof commands / sizeof commands[0] };

static const command* find_command(const char* name) {
  for (int i = 0; i < N_COMMAND; i++) {
    if (strcmp(commands[i].name, name) == 0) return &commands[i];
  }
  return NULL;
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
    fprintf(f, "  %-10s %s%s\n", commands[i].name, commands[i].summary,
            commands[i].run ? "" : " (not available in this build)");
  }
  fputs(
      "\nRun 'lockplan help COMMAND' or 'lockplan COMMAND --help' for its options.\n"
      "Units are SI (m, N, N*m, rad) in every input and output; every compliance and\n"
      "CMI names its unit (the 6x6 CMI in rad^3/N^6, the translational one in m^3/N^3).\n\n"
      "exit codes:\n"
      "  0  success (every step converged)\n"
      "  1  a step (or a sweep run) did not converge (its report is still written)\n"
      "  2  bad arguments or bad input file\n"
      "  3  output could not be written\n"
      "  4  plan: the goal was not reached (the closest plan is still written)\n"
      "  130, 143  interrupted by SIGINT, SIGTERM (129: SIGHUP); no output file\n"
      "     is left half written and no temporary file remains\n",
      f);
}

static int not_available(const command* c) {
  fprintf(stderr, "lockplan %s: not available in this build (needs %s)\n", c->name, c->needs);
  return CLI_EXIT_INPUT;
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
  const command* c = find_command(argv[2]);
  if (!c) {
    fprintf(stderr, "lockplan help: unknown command '%s'\n", argv[2]);
    usage(stderr);
    return CLI_EXIT_INPUT;
  }
  if (!c->run) return not_available(c);
  c->help(stdout);
  return CLI_EXIT_OK;
}

int main(int argc, char** argv) {
  gsl_set_error_handler_off();
  cli_signals_install();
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
  const command* c = find_command(name);
  if (!c) {
    fprintf(stderr, "lockplan: unknown command '%s'\n", name);
    usage(stderr);
    return CLI_EXIT_INPUT;
  }
  if (!c->run) return not_available(c);
  return c->run(argc - 1, argv + 1);
}
