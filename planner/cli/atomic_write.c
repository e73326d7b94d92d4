/* atomic_write.c: output files that appear whole or not at all.
 *
 * A report to FILE is written into a temporary file FILE.XXXXXX created with
 * mkstemp in the same directory (so rename() never crosses a file system),
 * flushed and fsync'ed, then renamed over FILE. Invariant: when
 * cli_output_commit fails or cli_output_abort is called, the temporary file is
 * removed and FILE is untouched, so no partial report is ever left behind.
 * A FILE that exists and is not a regular file (a device such as /dev/stdout,
 * a FIFO) cannot be replaced by rename: it is written in place instead.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli_internal.h"

/* Permissions a newly created file would get (0666 minus umask), or the
 * existing file's, so replacing a report keeps its mode. mkstemp always
 * creates 0600, which would surprise a user sharing reports. */
static mode_t target_mode(const char* path) {
  struct stat st;
  if (stat(path, &st) == 0 && S_ISREG(st.st_mode)) return st.st_mode & 07777;
  mode_t mask = umask(0);
  umask(mask);
  return 0666 & ~mask;
}

/* fsync the directory holding path, so the rename itself is durable.
 * Best effort: some file systems refuse fsync on a directory. */
static void sync_parent(const char* path) {
  char* dir = strdup(path);
  if (!dir) return;
  char* slash = strrchr(dir, '/');
  const char* name = ".";
  if (slash == dir) {
    name = "/";
  } else if (slash) {
    *slash = '\0';
    name = dir;
  }
  int fd = open(name, O_RDONLY);
  if (fd >= 0) {
    (void)fsync(fd);
    close(fd);
  }
  free(dir);
}

int cli_output_open(cli_output* out, const char* path, char* err, size_t err_sz) {
  memset(out, 0, sizeof(*out));
  if (!path || strcmp(path, "-") == 0) {
    out->f = stdout;
    return 0;
  }
  struct stat st;
  if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISDIR(st.st_mode)) {
      snprintf(err, err_sz, "%s: is a directory", path);
      return -1;
    }
    out->f = fopen(path, "w");
    if (!out->f) {
      snprintf(err, err_sz, "%s: cannot open: %s", path, strerror(errno));
      return -1;
    }
    out->special = 1;
    return 0;
  }
  size_t n = strlen(path);
  int fd = -1;
  out->path = strdup(path);
  out->tmp = malloc(n + 8);
  if (!out->path || !out->tmp) {
    snprintf(err, err_sz, "%s: out of memory", path);
    goto fail;
  }
  memcpy(out->tmp, path, n);
  memcpy(out->tmp + n, ".XXXXXX", 8);
  fd = mkstemp(out->tmp);
  if (fd < 0) {
    snprintf(err, err_sz, "%s: cannot create file: %s", path, strerror(errno));
    free(out->tmp);
    out->tmp = NULL; /* nothing was created: nothing to remove */
    goto fail;
  }
  if (fchmod(fd, target_mode(path)) != 0) {
    snprintf(err, err_sz, "%s: %s", out->tmp, strerror(errno));
    goto fail;
  }
  out->f = fdopen(fd, "w");
  if (!out->f) {
    snprintf(err, err_sz, "%s: %s", out->tmp, strerror(errno));
    goto fail;
  }
  return 0;
fail:
  if (fd >= 0 && !out->f) close(fd);
  cli_output_abort(out);
  return -1;
}

int cli_output_commit(cli_output* out, char* err, size_t err_sz) {
  if (!out->path) {
    /* stdout or a device: a full disk or closed pipe shows up only at the
     * flush (or, for a device, at the close) */
    int bad = fflush(out->f) != 0 || ferror(out->f);
    int e = errno;
    int special = out->special;
    if (special && fclose(out->f) != 0 && !bad) {
      bad = 1;
      e = errno;
    }
    out->f = NULL;
    out->special = 0;
    if (bad) {
      snprintf(err, err_sz, "%s: write failed: %s", special ? "output" : "standard output",
               strerror(e));
    }
    return bad ? -1 : 0;
  }
  const char* what = NULL;
  if (fflush(out->f) != 0 || ferror(out->f)) {
    what = "write";
  } else if (fsync(fileno(out->f)) != 0) {
    what = "fsync";
  }
  int e = errno;
  if (fclose(out->f) != 0 && !what) {
    what = "close";
    e = errno;
  }
  out->f = NULL;
  if (!what && rename(out->tmp, out->path) != 0) {
    what = "rename";
    e = errno;
  }
  if (what) {
    snprintf(err, err_sz, "%s: %s failed: %s", out->path, what, strerror(e));
    cli_output_abort(out);
    return -1;
  }
  sync_parent(out->path);
  free(out->tmp);
  free(out->path);
  out->tmp = out->path = NULL;
  return 0;
}

void cli_output_abort(cli_output* out) {
  if (out->f && out->f != stdout) fclose(out->f);
  out->f = NULL;
  out->special = 0;
  if (out->tmp) remove(out->tmp);
  free(out->tmp);
  free(out->path);
  out->tmp = out->path = NULL;
}
