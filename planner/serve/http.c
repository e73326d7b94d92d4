/* http.c: the HTTP side of `lockplan serve`, on libmicrohttpd: a pool of
 * --threads threads (MHD's thread pool) that read requests and answer them
 * themselves (the solves run there, on warm per-thread data: ops.c); plan
 * jobs go to their own workers (jobs.c).
 *
 * Routes: GET / (the page), GET /healthz, GET /v1/robots, POST /v1/solve,
 * /v1/compliance, /v1/evaluate, /v1/path, /v1/draw, /v1/plan, GET /v1/jobs,
 * GET and DELETE /v1/jobs/ID. Another path is 404, another method 405.
 *
 * Limits and security: a body over --max-body bytes is 413 (at once when
 * Content-Length says so, else once it has grown past it, the rest read and
 * dropped); with --token every /v1/ request needs "Authorization: Bearer
 * TOKEN", compared in constant time (401 otherwise); no CORS header is ever
 * sent and a POST must say application/json or a YAML type (415 for
 * text/plain and the form types, which a web page of another origin could
 * send without asking), so a page in the user's browser cannot drive the
 * server.
 */
#define _POSIX_C_SOURCE 200809L

#include <arpa/inet.h>
#include <errno.h>
#include <netinet/in.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/socket.h>

#include <microhttpd.h>

#include "serve_internal.h"

struct serve_http {
  struct MHD_Daemon* d;
  const serve_config* cfg;
  int port;
};

/* one request being read */
typedef struct conn {
  char* body;
  size_t len, cap;
  int too_big;
} conn;

/* ---------------------------------------------------------------- helpers */

/* 1 when a and b are equal; the time does not depend on where they differ */
static int same_secret(const char* a, const char* b) {
  size_t na = strlen(a), nb = strlen(b);
  size_t n = na > nb ? na : nb;
  unsigned char diff = (unsigned char)(na != nb);
  for (size_t i = 0; i < n; i++) {
    unsigned char x = i < na ? (unsigned char)a[i] : 0;
    unsigned char y = i < nb ? (unsigned char)b[i] : 0;
    diff |= (unsigned char)(x ^ y);
  }
  return diff == 0;
}

static int authorized(const serve_config* cfg, struct MHD_Connection* c) {
  if (!cfg->token) return 1;
  const char* h = MHD_lookup_connection_value(c, MHD_HEADER_KIND, MHD_HTTP_HEADER_AUTHORIZATION);
  if (!h || strncasecmp(h, "Bearer ", 7) != 0) return 0;
  h += 7;
  while (*h == ' ') h++;
  return same_secret(h, cfg->token);
}

static enum MHD_Result send_reply(struct MHD_Connection* c, serve_reply* r) {
  struct MHD_Response* resp =
      MHD_create_response_from_buffer(r->len, r->body, MHD_RESPMEM_MUST_FREE);
  if (!resp) {
    free(r->body);
    return MHD_NO;
  }
  r->body = NULL;
  MHD_add_response_header(resp, MHD_HTTP_HEADER_CONTENT_TYPE, r->type ? r->type : "text/plain");
  MHD_add_response_header(resp, MHD_HTTP_HEADER_CACHE_CONTROL, "no-store");
  MHD_add_response_header(resp, "X-Content-Type-Options", "nosniff");
  if (r->retry_after > 0) {
    char buf[16];
    snprintf(buf, sizeof buf, "%d", r->retry_after);
    MHD_add_response_header(resp, MHD_HTTP_HEADER_RETRY_AFTER, buf);
  }
  if (r->status == 405) MHD_add_response_header(resp, MHD_HTTP_HEADER_ALLOW, "GET, POST, DELETE");
  if (r->status == 401) MHD_add_response_header(resp, MHD_HTTP_HEADER_WWW_AUTHENTICATE, "Bearer");
  enum MHD_Result ret = MHD_queue_response(c, (unsigned int)r->status, resp);
  MHD_destroy_response(resp);
  return ret;
}

static enum MHD_Result send_error(struct MHD_Connection* c, int status, const char* msg) {
  serve_reply r = {0};
  serve_reply_error(&r, status, msg);
  return send_reply(c, &r);
}

/* -1: not a document type (415), 1: JSON, 0: YAML */
static int body_kind(struct MHD_Connection* c) {
  const char* t = MHD_lookup_connection_value(c, MHD_HEADER_KIND, MHD_HTTP_HEADER_CONTENT_TYPE);
  if (!t) return -1;
  if (strncasecmp(t, "application/json", 16) == 0) return 1;
  if (strncasecmp(t, "application/yaml", 16) == 0 ||
      strncasecmp(t, "application/x-yaml", 18) == 0 || strncasecmp(t, "text/yaml", 9) == 0 ||
      strncasecmp(t, "text/x-yaml", 11) == 0)
    return 0;
  return -1;
}

/* ---------------------------------------------------------------- routes */

static void healthz(serve_reply* out) {
  serve_robots* s = serve_robots_get();
  json_t* o = json_object();
  int bad = !o;
  bad |= cli_put(o, "status", json_string("ok"));
  bad |= cli_put(o, "tool", json_string("lockplan " LOCKPLAN_VERSION));
  bad |= cli_put(o, "robots", json_integer(s ? s->n : 0));
  serve_robots_release(s);
  if (bad) {
    json_decref(o);
    serve_reply_error(out, 500, "out of memory");
    return;
  }
  serve_reply_json(out, 200, o);
}

static void robots(serve_reply* out) {
  serve_robots* s = serve_robots_get();
  json_t* a = json_array();
  int bad = !a;
  for (int i = 0; !bad && s && i < s->n; i++) {
    const tdcr_robot* r = s->robot[i];
    json_t* o = json_object();
    json_t* locks = json_array();
    bad |= !o || !locks;
    for (int k = 0; !bad && k < r->n_lock; k++)
      bad |= json_array_append_new(locks, json_integer(r->lock_disk[k])) != 0;
    bad |= cli_put(o, "name", json_string(s->name[i]));
    bad |= cli_put(o, "disks", json_integer(r->n_disk));
    bad |= cli_put(o, "tendons", json_integer(r->n_tendon));
    bad |= cli_put(o, "length_m", cli_num(r->length));
    bad |= cli_put(o, "pretension_N", cli_num(r->pretension));
    bad |= cli_put(o, "mechanisms", locks);
    bad |= json_array_append_new(a, o) != 0;
  }
  json_t* o = json_object();
  bad |= !o || cli_put(o, "robots", a);
  if (s) bad |= cli_put(o, "generation", json_integer((json_int_t)s->generation));
  serve_robots_release(s);
  if (bad) {
    json_decref(o);
    serve_reply_error(out, 500, "out of memory");
    return;
  }
  serve_reply_json(out, 200, o);
}

static void page(serve_reply* out) {
  out->status = 200;
  out->type = "text/html; charset=utf-8";
  out->body = strdup(serve_page_html());
  out->len = out->body ? strlen(out->body) : 0;
  if (!out->body) serve_reply_error(out, 500, "out of memory");
}

static const struct {
  const char* path;
  serve_op op;
} OPS[] = {{"/v1/solve", SERVE_OP_SOLVE},
           {"/v1/compliance", SERVE_OP_COMPLIANCE},
           {"/v1/evaluate", SERVE_OP_EVALUATE},
           {"/v1/path", SERVE_OP_PATH},
           {"/v1/draw", SERVE_OP_DRAW}};

static int is_post_route(const char* url) {
  if (strcmp(url, "/v1/plan") == 0) return 1;
  for (size_t i = 0; i < sizeof OPS / sizeof OPS[0]; i++)
    if (strcmp(url, OPS[i].path) == 0) return 1;
  return 0;
}

/* the answer to a complete request */
static void route(const serve_config* cfg, const char* method, const char* url, conn* k, int kind,
                  serve_reply* out) {
  int get = strcmp(method, "GET") == 0, post = strcmp(method, "POST") == 0;
  int del = strcmp(method, "DELETE") == 0;
  if (strcmp(url, "/") == 0 || strcmp(url, "/index.html") == 0) {
    if (get) {
      page(out);
      return;
    }
  } else if (strcmp(url, "/healthz") == 0) {
    if (get) {
      healthz(out);
      return;
    }
  } else if (strcmp(url, "/v1/robots") == 0) {
    if (get) {
      robots(out);
      return;
    }
  } else if (strcmp(url, "/v1/jobs") == 0) {
    if (get) {
      serve_jobs_list(out);
      return;
    }
  } else if (strncmp(url, "/v1/jobs/", 9) == 0 && url[9] && !strchr(url + 9, '/')) {
    if (get) {
      serve_jobs_get(url + 9, out);
      return;
    }
    if (del) {
      serve_jobs_cancel(url + 9, out);
      return;
    }
  } else if (is_post_route(url)) {
    if (post) {
      if (strcmp(url, "/v1/plan") == 0) {
        serve_jobs_submit(k->body, k->len, kind, out);
        return;
      }
      for (size_t i = 0; i < sizeof OPS / sizeof OPS[0]; i++)
        if (strcmp(url, OPS[i].path) == 0) {
          serve_run_op(cfg, OPS[i].op, k->body, k->len, kind, out);
          return;
        }
    }
  } else {
    {
      serve_reply_error(out, 404, "no such resource");
      return;
    }
  }
  serve_reply_error(out, 405, "method not allowed here");
}

static enum MHD_Result on_request(void* cls, struct MHD_Connection* c, const char* url,
                                  const char* method, const char* version, const char* upload,
                                  size_t* upload_size, void** con_cls) {
  (void)version;
  const serve_config* cfg = cls;
  conn* k = *con_cls;
  if (!k) { /* the headers: checks that need no body */
    if (!(k = calloc(1, sizeof *k))) return MHD_NO;
    *con_cls = k;
    if (strncmp(url, "/v1/", 4) == 0 && !authorized(cfg, c))
      return send_error(c, 401, "missing or wrong token (Authorization: Bearer TOKEN)");
    if (strcmp(method, "POST") == 0 && is_post_route(url)) {
      if (body_kind(c) < 0)
        return send_error(c, 415,
                          "send the document as application/json or application/yaml "
                          "(Content-Type)");
      const char* cl =
          MHD_lookup_connection_value(c, MHD_HEADER_KIND, MHD_HTTP_HEADER_CONTENT_LENGTH);
      if (cl && strtoull(cl, NULL, 10) > cfg->max_body)
        return send_error(c, 413, "request body too large (--max-body)");
    }
    return MHD_YES;
  }
  if (*upload_size) {
    if (!k->too_big && k->len + *upload_size > cfg->max_body) {
      k->too_big = 1;
      free(k->body);
      k->body = NULL;
      k->len = k->cap = 0;
    }
    if (!k->too_big) {
      if (k->len + *upload_size > k->cap) {
        size_t cap = k->cap ? k->cap : 4096;
        while (cap < k->len + *upload_size) cap *= 2;
        char* b = realloc(k->body, cap);
        if (!b) return MHD_NO;
        k->body = b;
        k->cap = cap;
      }
      memcpy(k->body + k->len, upload, *upload_size);
      k->len += *upload_size;
    }
    *upload_size = 0;
    return MHD_YES;
  }
  if (k->too_big) return send_error(c, 413, "request body too large (--max-body)");
  serve_reply r = {0};
  route(cfg, method, url, k, body_kind(c) == 1, &r);
  return send_reply(c, &r);
}

static void on_completed(void* cls, struct MHD_Connection* c, void** con_cls,
                         enum MHD_RequestTerminationCode toe) {
  (void)cls;
  (void)c;
  (void)toe;
  conn* k = *con_cls;
  if (k) {
    free(k->body);
    free(k);
  }
  *con_cls = NULL;
}

/* ---------------------------------------------------------------- daemon */

serve_http* serve_http_start(const serve_config* cfg, char* err, size_t err_sz) {
  serve_http* h = calloc(1, sizeof *h);
  if (!h) {
    snprintf(err, err_sz, "out of memory");
    return NULL;
  }
  h->cfg = cfg;
  struct sockaddr_in a4;
  struct sockaddr_in6 a6;
  struct sockaddr* sa;
  unsigned int flags = MHD_USE_INTERNAL_POLLING_THREAD | MHD_USE_POLL | MHD_USE_ITC;
  memset(&a4, 0, sizeof a4);
  memset(&a6, 0, sizeof a6);
  if (inet_pton(AF_INET, cfg->bind, &a4.sin_addr) == 1) {
    a4.sin_family = AF_INET;
    a4.sin_port = htons((uint16_t)cfg->port);
    sa = (struct sockaddr*)&a4;
  } else if (inet_pton(AF_INET6, cfg->bind, &a6.sin6_addr) == 1) {
    a6.sin6_family = AF_INET6;
    a6.sin6_port = htons((uint16_t)cfg->port);
    sa = (struct sockaddr*)&a6;
    flags |= MHD_USE_IPv6;
  } else {
    snprintf(err, err_sz, "--bind %s: not an IPv4 or IPv6 address", cfg->bind);
    free(h);
    return NULL;
  }
  h->d = MHD_start_daemon(flags, (uint16_t)cfg->port, NULL, NULL, on_request, (void*)cfg,
                          MHD_OPTION_SOCK_ADDR, sa, MHD_OPTION_THREAD_POOL_SIZE,
                          (unsigned int)cfg->threads, MHD_OPTION_NOTIFY_COMPLETED, on_completed,
                          NULL, MHD_OPTION_CONNECTION_TIMEOUT, (unsigned int)30,
                          MHD_OPTION_CONNECTION_LIMIT, (unsigned int)1000,
                          MHD_OPTION_LISTENING_ADDRESS_REUSE, (unsigned int)1, MHD_OPTION_END);
  if (!h->d) {
    snprintf(err, err_sz, "cannot listen on %s port %d: %s", cfg->bind, cfg->port,
             strerror(errno ? errno : EADDRINUSE));
    free(h);
    return NULL;
  }
  const union MHD_DaemonInfo* info = MHD_get_daemon_info(h->d, MHD_DAEMON_INFO_BIND_PORT);
  h->port = info ? (int)info->port : cfg->port;
  return h;
}

int serve_http_port(const serve_http* h) {
  return h->port;
}

void serve_http_stop(serve_http* h) {
  if (!h) return;
  MHD_quiesce_daemon(h->d); /* no new connection from here on */
  MHD_stop_daemon(h->d);    /* waits for the requests being answered */
  free(h);
}
