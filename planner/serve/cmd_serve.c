/* cmd_serve.c: `lockplan serve`: shape requests as a service (HTTP and JSON
 * on libmicrohttpd) and the interactive page; docs/serve.md is the API.
 *
 * Start: options, the robots of --robots DIR, the plan workers (jobs.c),
 * the HTTP threads (http.c); then the main thread waits for signals with
 * sigwait (they are blocked in every thread, so no handler runs inside a
 * solve): SIGHUP reloads the robots (a failed reload keeps the old set and
 * says why on stderr), SIGINT and SIGTERM stop: no new connection is
 * accepted, running plan jobs are cancelled through their progress callback
 * and queued ones dropped, the requests being answered finish (each is cut
 * at --timeout, default 4 s), and the program exits 0.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "serve_internal.h"

static const char description[] =
    "Answer shape requests over HTTP with JSON: the robots of --robots DIR are\n"
    "loaded once (again on SIGHUP); POST /v1/solve, /v1/compliance, /v1/evaluate\n"
    "and /v1/path take a sequence document (JSON or YAML, as the files), POST\n"
    "/v1/plan a goal document (a job: GET or DELETE /v1/jobs/ID); the answers are\n"
    "the JSON of the matching command's --format json. GET / is an interactive\n"
    "page (tensions, locks, shape, compliance, plans). A request's robot: is a\n"
    "loaded robot's name or an inline robot mapping, never a path. The server binds\n"
    "127.0.0.1 unless --bind says otherwise, which needs --token. SIGTERM or\n"
    "SIGINT stop it (running plan jobs are cancelled) and it exits 0.\n"
    "  lockplan serve --robots configs/robots --port 8080\n"
    "  curl -s -H 'Content-Type: application/yaml' --data-binary @seq.yaml \\\n"
    "      http://127.0.0.1:8080/v1/solve";

static const cli_option options[] = {
    {"--bind", 0, "ADDR", "IPv4 or IPv6 address to listen on (default:~127.0.0.1)", NULL, NULL, 0},
    {"--port", 0, "N", "TCP port, 0: any free one (printed) (default:~8080)", NULL, NULL, 0},
    {"--robots", 0, "DIR", "the robots requests may name: DIR/NAME.yaml (default:~none)", "file",
     NULL, 0},
    {"--jobs", 0, "N", "plan jobs that run at once (default:~1)", NULL, NULL, 0},
    {"--queue", 0, "N", "plan jobs that may wait; more: 503 (default:~16)", NULL, NULL, 0},
    {"--threads", 0, "N",
     "HTTP threads, each answering solves on its own warm data (default:~the CPUs, 2..16)", NULL,
     NULL, 0},
    {"--token", 0, "T",
     "require 'Authorization: Bearer T' on /v1/ (needed with a --bind other than loopback)", NULL,
     NULL, 0},
    {"--max-body", 0, "BYTES", "largest request body; more: 413 (default:~1048576)", NULL, NULL, 0},
    {"--timeout", 0, "S",
     "cut a solve, evaluate or path request after S seconds with 504 (default:~4)", NULL, NULL, 0},
    {"--keep-s", 0, "S", "finished plan jobs are kept S seconds (default:~600)", NULL, NULL, 0},
    {"--keep", 0, "N", "and at most N of them (default:~100)", NULL, NULL, 0},
    {"--port-file", 0, "FILE", "write the port listened on to FILE (for scripts)", "file", NULL, 0},
    CLI_OPTION_MAX_STEPS,
    {NULL, 0, NULL, NULL, NULL, NULL, 0}};

static const char notes[] =
    "Status codes: 200, 202 (plan job accepted), 400 (bad document: {error, where:\n"
    "{line, column, key}}), 401 (token), 404 (unknown robot, job or path), 405,\n"
    "413 (body too large), 415 (not JSON or YAML), 422 (no tension path), 503\n"
    "(plan queue full; Retry-After), 504 (request cut at --timeout). The limits of\n"
    "the other commands apply (--max-steps; a goal's search.max_solves and\n"
    "structures: --max-solves and --max-structures of plan's defaults).";

static const cli_exit exits[] = {{0, "stopped by SIGTERM or SIGINT"},
                                 {2, "bad arguments, or --robots DIR does not load"},
                                 {3, "cannot listen on the address"},
                                 {0, NULL}};

typedef struct serve_args {
  serve_config cfg;
} serve_args;

static int parse_long(const char* s, long lo, long hi, long* out) {
  char* end;
  errno = 0;
  long v = strtol(s, &end, 10);
  if (errno || end == s || *end || v < lo || v > hi) return -1;
  *out = v;
  return 0;
}

static int parse_pos(const char* s, double* out) {
  char* end;
  errno = 0;
  double v = strtod(s, &end);
  if (errno || end == s || *end || !isfinite(v) || v <= 0) return -1;
  *out = v;
  return 0;
}

static int set_option(void* args, const char* name, const char* value) {
  serve_config* c = &((serve_args*)args)->cfg;
  long v = 0;
  int bad = 0;
  if (strcmp(name, "--bind") == 0) {
    c->bind = value;
  } else if (strcmp(name, "--port") == 0) {
    bad = parse_long(value, 0, 65535, &v);
    c->port = (int)v;
  } else if (strcmp(name, "--robots") == 0) {
    c->robots_dir = value;
  } else if (strcmp(name, "--jobs") == 0) {
    bad = parse_long(value, 1, 64, &v);
    c->jobs = (int)v;
  } else if (strcmp(name, "--queue") == 0) {
    bad = parse_long(value, 0, 100000, &v);
    c->queue = (int)v;
  } else if (strcmp(name, "--threads") == 0) {
    bad = parse_long(value, 1, 128, &v);
    c->threads = (int)v;
  } else if (strcmp(name, "--token") == 0) {
    bad = !value[0];
    c->token = value;
  } else if (strcmp(name, "--max-body") == 0) {
    bad = parse_long(value, 1, LONG_MAX, &v);
    c->max_body = (size_t)v;
  } else if (strcmp(name, "--timeout") == 0) {
    bad = parse_pos(value, &c->timeout_s);
  } else if (strcmp(name, "--keep-s") == 0) {
    bad = parse_pos(value, &c->keep_s);
  } else if (strcmp(name, "--keep") == 0) {
    bad = parse_long(value, 0, 1000000, &v);
    c->keep = (int)v;
  } else if (strcmp(name, "--port-file") == 0) {
    c->port_file = value;
  } else {
    fprintf(stderr, "lockplan serve: unknown option '%s'\n", name);
    return -1;
  }
  if (bad) fprintf(stderr, "lockplan serve: bad value '%s' for %s\n", value, name);
  return bad ? -1 : 0;
}

const cli_command cli_serve_command = {.name = "serve",
                                       .summary =
                                           "answer solve, compliance and plan requests "
                                           "over HTTP (JSON); an interactive page",
                                       .input = NULL,
                                       .description = description,
                                       .options = options,
                                       .help_column = 26,
                                       .notes = notes,
                                       .exits = exits,
                                       .help_value = NULL,
                                       .run = cli_serve_main,
                                       .set_option = set_option,
                                       .flag = NULL};

/* 127.0.0.0/8, ::1, localhost */
static int is_loopback(const char* a) {
  return strncmp(a, "127.", 4) == 0 || strcmp(a, "::1") == 0 || strcmp(a, "localhost") == 0;
}

static int write_port(const char* path, int port) {
  char err[512] = "";
  cli_output out;
  if (cli_output_open(&out, path, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan serve: %s\n", err);
    return -1;
  }
  fprintf(out.f, "%d\n", port);
  if (cli_output_commit(&out, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan serve: %s\n", err);
    return -1;
  }
  return 0;
}

int cli_serve_main(int argc, char** argv) {
  serve_args a;
  memset(&a, 0, sizeof a);
  serve_config* c = &a.cfg;
  c->bind = "127.0.0.1";
  c->port = 8080;
  c->jobs = 1;
  c->queue = 16;
  long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
  c->threads = ncpu < 2 ? 2 : ncpu > 16 ? 16 : (int)ncpu;
  c->max_body = 1048576;
  c->timeout_s = 4.0;
  c->keep_s = 600.0;
  c->keep = 100;
  const char* positional = NULL;
  int p = cli_parse_args(&cli_serve_command, argc, argv, &a, &positional);
  if (p == 1) {
    cli_help(stdout, &cli_serve_command);
    return CLI_EXIT_OK;
  }
  if (p != 0) {
    cli_usage(stderr, &cli_serve_command);
    return CLI_EXIT_INPUT;
  }
  if (strcmp(c->bind, "localhost") == 0) c->bind = "127.0.0.1";
  if (!is_loopback(c->bind) && !c->token) {
    fprintf(stderr,
            "lockplan serve: --bind %s is not loopback: give --token T (clients then send "
            "'Authorization: Bearer T')\n",
            c->bind);
    return CLI_EXIT_INPUT;
  }
  /* every thread made from here on inherits the mask: only sigwait sees them */
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &set, NULL);
  signal(SIGPIPE, SIG_IGN);
  char err[1024] = "";
  if (serve_robots_load(c->robots_dir, err, sizeof err) != 0) {
    fprintf(stderr, "lockplan serve: %s\n", err);
    return CLI_EXIT_INPUT;
  }
  if (serve_jobs_start(c) != 0) {
    fputs("lockplan serve: cannot start the plan workers\n", stderr);
    serve_jobs_stop();
    serve_robots_shutdown();
    return CLI_EXIT_IO;
  }
  serve_http* h = serve_http_start(c, err, sizeof err);
  if (!h) {
    fprintf(stderr, "lockplan serve: %s\n", err);
    serve_jobs_stop();
    serve_robots_shutdown();
    return CLI_EXIT_IO;
  }
  int port = serve_http_port(h);
  serve_robots* rs = serve_robots_get();
  fprintf(stderr, "lockplan serve: listening on http://%s%s%s:%d/ (%d robots, %d threads)\n",
          strchr(c->bind, ':') ? "[" : "", c->bind, strchr(c->bind, ':') ? "]" : "", port,
          rs ? rs->n : 0, c->threads);
  serve_robots_release(rs);
  int rc = CLI_EXIT_OK;
  if (c->port_file && write_port(c->port_file, port) != 0) rc = CLI_EXIT_IO;
  while (rc == CLI_EXIT_OK) {
    int sig = 0;
    if (sigwait(&set, &sig) != 0) continue;
    if (sig != SIGHUP) {
      fprintf(stderr, "lockplan serve: %s: stopping\n", sig == SIGINT ? "SIGINT" : "SIGTERM");
      break;
    }
    err[0] = '\0';
    if (serve_robots_load(c->robots_dir, err, sizeof err) != 0) {
      fprintf(stderr, "lockplan serve: SIGHUP: robots not reloaded (the old ones stay): %s\n", err);
    } else {
      rs = serve_robots_get();
      fprintf(stderr, "lockplan serve: SIGHUP: %d robots reloaded\n", rs ? rs->n : 0);
      serve_robots_release(rs);
    }
  }
  serve_jobs_stop(); /* running plans are cancelled: they return within a progress call */
  serve_http_stop(h);
  serve_ops_shutdown();
  serve_robots_shutdown();
  return rc;
}
