/* serve_internal.h: declarations shared by the files of `lockplan serve`
 * (planner/serve/), compiled into the lockplan program beside planner/cli/.
 *
 * The pieces, one file each:
 *   cmd_serve.c  the command (options, --help, man page), start, signals, shutdown
 *   http.c       libmicrohttpd: routing, bodies, auth, limits, answers
 *   request.c    request documents (JSON or YAML, in memory), robot:, errors
 *   robots.c     the robots of --robots DIR, loaded at start and on SIGHUP
 *   ops.c        solve, compliance, evaluate, path, draw on warm per-thread data
 *   jobs.c       the plan jobs: bounded queue, workers, progress, cancel, retention
 *   page.c       the page of GET /
 * Answers are the CLI's JSON (planner/cli/output.c, report_stream.c), written
 * into memory.
 */
#ifndef LOCKPLAN_SERVE_INTERNAL_H
#define LOCKPLAN_SERVE_INTERNAL_H

#include <stddef.h>

#include <jansson.h>

#include "cli_internal.h"
#include "tdcr_yaml.h"

/* ------------------------------------------------------------ settings */

typedef struct serve_config {
  const char* bind;       /* address (default 127.0.0.1) */
  int port;               /* 0: any free port (printed) */
  const char* robots_dir; /* NULL: no named robots */
  int jobs;               /* plan jobs running at once */
  int queue;              /* plan jobs waiting at most */
  int threads;            /* HTTP threads (each solves its requests) */
  const char* token;      /* NULL: no auth (loopback only) */
  size_t max_body;        /* bytes */
  double timeout_s;       /* a solve request longer than this: 504 */
  double keep_s;          /* finished jobs are kept this long */
  int keep;               /* and at most this many */
  const char* port_file;  /* nullable: the bound port is written there */
} serve_config;

/* ------------------------------------------------------------ answers */

/* One HTTP answer: status, content type and an owned body. */
typedef struct serve_reply {
  int status;
  const char* type; /* static string */
  char* body;       /* malloc'd */
  size_t len;
  int retry_after; /* > 0: a Retry-After header (s) */
} serve_reply;

/* reply with v rendered as the CLI's JSON (v stolen). Returns 0, or -1 on
 * no memory (then a 500 body). */
int serve_reply_json(serve_reply* out, int status, json_t* v);

/* {error: msg} with status. */
void serve_reply_error(serve_reply* out, int status, const char* msg);

/* A loader's "FILE:LINE:COL: KEY: message" as a 400 answer:
 * {error, where: {line, column, key}} (where's members null when unknown). */
void serve_reply_located(serve_reply* out, int status, const char* err);

/* ------------------------------------------------------------ robots (robots.c) */

/* An immutable set of loaded robots, shared by reference count. */
typedef struct serve_robots {
  int refs;
  unsigned long generation; /* new for every load */
  int n;
  char** name;        /* file name without .yaml (n) */
  char** path;        /* (n) */
  tdcr_robot** robot; /* (n) */
} serve_robots;

/* Load every *.yaml / *.yml robot of dir (NULL: none) as the current set.
 * Returns 0, or -1 with a message in err (the current set is kept). */
int serve_robots_load(const char* dir, char* err, size_t err_sz);
/* The current set, referenced (release it). */
serve_robots* serve_robots_get(void);
void serve_robots_release(serve_robots* s);
/* index of name in s, or -1 */
int serve_robots_find(const serve_robots* s, const char* name);
/* at exit */
void serve_robots_shutdown(void);

/* ------------------------------------------------------------ requests (request.c) */

/* A request document parsed, with the robot it names. */
typedef struct serve_doc {
  char* text;             /* NUL-terminated body (owned) */
  tdcr_ydoc* doc;         /* the YAML tree */
  serve_robots* set;      /* referenced when robot is a named one */
  int robot_index;        /* index in set, or -1 for an inline robot */
  tdcr_robot* inline_bot; /* owned inline robot, or NULL */
  const tdcr_robot* robot;
  char robot_label[160]; /* the report's robot: the name, or "inline" */
} serve_doc;

/* Parse body (len bytes, JSON or YAML; json: the Content-Type said JSON)
 * and resolve its robot:. need_robot 0: a document without robot: is fine
 * (robot NULL). Returns 0, or -1 with the answer in err_reply (400, 404). */
int serve_doc_open(serve_doc* d, const char* body, size_t len, int json, int need_robot,
                   serve_reply* err_reply);
void serve_doc_close(serve_doc* d);

/* ------------------------------------------------------------ operations (ops.c) */

typedef enum serve_op {
  SERVE_OP_SOLVE = 0,
  SERVE_OP_COMPLIANCE,
  SERVE_OP_EVALUATE,
  SERVE_OP_PATH,
  SERVE_OP_DRAW
} serve_op;

/* Run op on the document body; the answer into out. */
void serve_run_op(const serve_config* cfg, serve_op op, const char* body, size_t len, int json,
                  serve_reply* out);

/* Free every thread's warm data (after the HTTP threads have stopped). */
void serve_ops_shutdown(void);

/* ------------------------------------------------------------ plan jobs (jobs.c) */

int serve_jobs_start(const serve_config* cfg);
/* POST /v1/plan */
void serve_jobs_submit(const char* body, size_t len, int json, serve_reply* out);
/* GET /v1/jobs/ID, DELETE /v1/jobs/ID */
void serve_jobs_get(const char* id, serve_reply* out);
void serve_jobs_cancel(const char* id, serve_reply* out);
/* GET /v1/jobs: the ids and states */
void serve_jobs_list(serve_reply* out);
/* Cancel the running jobs, drop the queued ones, join the workers. */
void serve_jobs_stop(void);

/* ------------------------------------------------------------ HTTP (http.c) */

typedef struct serve_http serve_http;
serve_http* serve_http_start(const serve_config* cfg, char* err, size_t err_sz);
int serve_http_port(const serve_http* h);
/* stop accepting and join the threads */
void serve_http_stop(serve_http* h);

/* ------------------------------------------------------------ page (page.c) */

const char* serve_page_html(void);

#endif /* LOCKPLAN_SERVE_INTERNAL_H */
