/* bench_serve.c: round trip of POST /v1/solve against a running `lockplan
 * serve` on loopback (HTTP/1.1 keep-alive, one connection per client, raw
 * sockets so that the client costs little): one client alone, then 16 at
 * once; p50 and p99 in ms. A benchmark, never run by ctest.
 *
 *   build/release/lockplan serve --robots configs/robots --port 8080 &
 *   sed 's|^robot:.*|robot: paper-b|' configs/sequences/case3.yaml > /tmp/case3.yaml
 *   build/bench/bench_bench_serve 8080 /tmp/case3.yaml 500
 */
#define _POSIX_C_SOURCE 200809L

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

enum { N_CLIENT = 16 };

static int port;
static char* request;
static size_t request_len;
static int per_client;

static double now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int connect_local(void) {
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  struct sockaddr_in a;
  memset(&a, 0, sizeof a);
  a.sin_family = AF_INET;
  a.sin_port = htons((unsigned short)port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  if (connect(fd, (struct sockaddr*)&a, sizeof a) != 0) {
    perror("connect");
    exit(1);
  }
  return fd;
}

/* one request and its whole answer; returns the status */
static int round_trip(int fd, char* buf, size_t cap) {
  size_t off = 0;
  while (off < request_len) {
    ssize_t n = write(fd, request + off, request_len - off);
    if (n <= 0) return -1;
    off += (size_t)n;
  }
  size_t len = 0;
  char* body = NULL;
  while (!body) {
    ssize_t n = read(fd, buf + len, cap - 1 - len);
    if (n <= 0) return -1;
    len += (size_t)n;
    buf[len] = '\0';
    body = strstr(buf, "\r\n\r\n");
  }
  char* cl = strstr(buf, "Content-Length:");
  if (!cl) cl = strstr(buf, "content-length:");
  size_t want = (size_t)(body + 4 - buf) + (cl ? strtoul(cl + 15, NULL, 10) : 0);
  while (len < want) {
    ssize_t n = read(fd, buf + len, cap - 1 - len < want - len ? cap - 1 - len : want - len);
    if (n <= 0) return -1;
    len += (size_t)n;
  }
  return atoi(buf + 9);
}

typedef struct client {
  double* t;
  int n;
} client;

static void* run(void* arg) {
  client* c = arg;
  size_t cap = 1 << 20;
  char* buf = malloc(cap);
  int fd = connect_local();
  for (int i = 0; i < c->n; i++) {
    double t0 = now_s();
    int st = round_trip(fd, buf, cap);
    c->t[i] = now_s() - t0;
    if (st != 200) {
      fprintf(stderr, "bench_serve: status %d\n", st);
      exit(1);
    }
  }
  close(fd);
  free(buf);
  return NULL;
}

static int cmp(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

static double pct(double* t, int n, double p) {
  int i = (int)(p / 100.0 * n);
  return 1e3 * t[i < n ? i : n - 1];
}

int main(int argc, char** argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: %s PORT SEQUENCE.yaml [REQUESTS_PER_CLIENT]\n", argv[0]);
    return 2;
  }
  port = atoi(argv[1]);
  per_client = argc > 3 ? atoi(argv[3]) : 500;
  FILE* f = fopen(argv[2], "rb");
  if (!f) {
    perror(argv[2]);
    return 2;
  }
  char doc[65536];
  size_t n = fread(doc, 1, sizeof doc, f);
  fclose(f);
  request = malloc(n + 256);
  request_len = (size_t)sprintf(request,
                                "POST /v1/solve HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: "
                                "application/yaml\r\nContent-Length: %zu\r\n\r\n",
                                n);
  memcpy(request + request_len, doc, n);
  request_len += n;

  double* t = malloc(sizeof(double) * (size_t)per_client * N_CLIENT);
  client one = {t, per_client};
  client warm = {t, 50 < per_client ? 50 : per_client};
  run(&warm);
  run(&one);
  qsort(t, (size_t)per_client, sizeof *t, cmp);
  printf("1 client:   %d requests, p50 %.3f ms, p99 %.3f ms\n", per_client, pct(t, per_client, 50),
         pct(t, per_client, 99));
  pthread_t th[N_CLIENT];
  client cs[N_CLIENT];
  double t0 = now_s();
  for (int i = 0; i < N_CLIENT; i++) {
    cs[i].t = t + (size_t)i * (size_t)per_client;
    cs[i].n = per_client;
    pthread_create(&th[i], NULL, run, &cs[i]);
  }
  for (int i = 0; i < N_CLIENT; i++) pthread_join(th[i], NULL);
  double wall = now_s() - t0;
  int total = per_client * N_CLIENT;
  qsort(t, (size_t)total, sizeof *t, cmp);
  printf("16 clients: %d requests in %.2f s (%.0f/s), p50 %.3f ms, p99 %.3f ms\n", total, wall,
         total / wall, pct(t, total, 50), pct(t, total, 99));
  free(t);
  free(request);
  return 0;
}
