/* robots.c: the robots a request may name: every *.yaml and *.yml file of
 * --robots DIR, named by its file name without the extension, loaded once
 * at start and again on SIGHUP (cmd_serve.c).
 *
 * A set is immutable once published and shared by reference count: a
 * request takes a reference for its whole life, so a reload never frees a
 * robot that a solve is using; the old set goes when its last user lets go.
 * A reload that fails (a robot that does not load) keeps the current set,
 * so a bad edit on disk does not take robots away from running clients.
 */
#define _POSIX_C_SOURCE 200809L

#include <dirent.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "serve_internal.h"

static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static serve_robots* current;
static unsigned long generations;

static void set_free(serve_robots* s) {
  if (!s) return;
  for (int i = 0; i < s->n; i++) {
    free(s->name[i]);
    free(s->path[i]);
    tdcr_robot_destroy(s->robot[i]);
  }
  free(s->name);
  free(s->path);
  free(s->robot);
  free(s);
}

static int has_ext(const char* f, const char* ext) {
  size_t n = strlen(f), e = strlen(ext);
  return n > e && strcmp(f + n - e, ext) == 0;
}

static int by_name(const void* a, const void* b) {
  return strcmp(*(char* const*)a, *(char* const*)b);
}

int serve_robots_load(const char* dir, char* err, size_t err_sz) {
  serve_robots* s = calloc(1, sizeof *s);
  char** files = NULL;
  int n_file = 0, cap = 0, rc = -1;
  if (!s) goto oom;
  if (dir) {
    DIR* d = opendir(dir);
    if (!d) {
      snprintf(err, err_sz, "--robots %s: cannot open the directory", dir);
      goto fail;
    }
    struct dirent* e;
    while ((e = readdir(d))) {
      if (e->d_name[0] == '.' || !(has_ext(e->d_name, ".yaml") || has_ext(e->d_name, ".yml")))
        continue;
      if (n_file == cap) {
        cap = cap ? 2 * cap : 16;
        char** f = realloc(files, (size_t)cap * sizeof *f);
        if (!f) {
          closedir(d);
          goto oom;
        }
        files = f;
      }
      if (!(files[n_file] = strdup(e->d_name))) {
        closedir(d);
        goto oom;
      }
      n_file++;
    }
    closedir(d);
    qsort(files, (size_t)n_file, sizeof *files, by_name);
  }
  s->name = calloc((size_t)n_file + 1, sizeof *s->name);
  s->path = calloc((size_t)n_file + 1, sizeof *s->path);
  s->robot = calloc((size_t)n_file + 1, sizeof *s->robot);
  if (!s->name || !s->path || !s->robot) goto oom;
  for (int i = 0; i < n_file; i++) {
    size_t len = strlen(dir) + strlen(files[i]) + 2;
    char* path = malloc(len);
    char* name = strdup(files[i]);
    if (!path || !name) {
      free(path);
      free(name);
      goto oom;
    }
    snprintf(path, len, "%s/%s", dir, files[i]);
    *strrchr(name, '.') = '\0';
    s->path[s->n] = path;
    s->name[s->n] = name;
    s->n++;
    if (!(s->robot[s->n - 1] = tdcr_robot_load(path, err, err_sz))) goto fail;
  }
  pthread_mutex_lock(&lock);
  s->refs = 1;
  s->generation = ++generations;
  serve_robots* old = current;
  current = s;
  s = NULL;
  pthread_mutex_unlock(&lock);
  serve_robots_release(old);
  rc = 0;
  goto fail;
oom:
  snprintf(err, err_sz, "--robots: out of memory");
fail:
  set_free(s);
  for (int i = 0; i < n_file; i++) free(files[i]);
  free(files);
  return rc;
}

serve_robots* serve_robots_get(void) {
  pthread_mutex_lock(&lock);
  serve_robots* s = current;
  if (s) s->refs++;
  pthread_mutex_unlock(&lock);
  return s;
}

void serve_robots_release(serve_robots* s) {
  if (!s) return;
  pthread_mutex_lock(&lock);
  int last = --s->refs == 0;
  pthread_mutex_unlock(&lock);
  if (last) set_free(s);
}

int serve_robots_find(const serve_robots* s, const char* name) {
  for (int i = 0; s && i < s->n; i++)
    if (strcmp(s->name[i], name) == 0) return i;
  return -1;
}

void serve_robots_shutdown(void) {
  pthread_mutex_lock(&lock);
  serve_robots* s = current;
  current = NULL;
  pthread_mutex_unlock(&lock);
  serve_robots_release(s);
}
