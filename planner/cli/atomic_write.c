/* atomic_write.c: output files that appear whole or not at all.
 *
 * A report to FILE is written into a temporary file in the same directory
 * (so rename() never crosses a file system), flushed and fsync'ed, then
 * renamed over FILE. Where the file system supports it (Linux O_TMPFILE)
 * the temporary file has no name while it is written: a process killed in
 * any way, kill -9 included, leaves nothing behind, because the kernel
 * frees an unnamed file when its last descriptor closes. Only once complete
 * is it linked under FILE.tmpPID.N (linkat through /proc/self/fd) and
 * renamed over FILE, with SIGINT/SIGTERM blocked for those two calls.
 * Elsewhere it is mkstemp's FILE.XXXXXX, registered with signals.c so that
 * SIGINT and SIGTERM remove it (kill -9 can still leave it there).
 * Invariant: when cli_output_commit fails or cli_output_abort is called,
 * the temporary file is removed and FILE is untouched, so no partial report
 * is ever left behind. A FILE that exists and is not a regular file (a
 * device such as /dev/stdout, a FIFO) cannot be replaced by rename: it is
 * written in place instead.
 */
#define _GNU_SOURCE /* O_TMPFILE, linkat's AT_EMPTY_PATH */

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <signal.h>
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

/* Block the signals whose handler removes temporary files. */
static void block_signals(sigset_t* old) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  sigprocmask(SIG_BLOCK, &set, old);
}

/* The directory part of path ("." when it has none), malloc'd. */
static char* parent_dir(const char* path) {
  char* dir = strdup(path);
  if (!dir) return NULL;
  char* slash = strrchr(dir, '/');
  if (slash == dir) {
    dir[1] = '\0';
  } else if (slash) {
    *slash = '\0';
  } else {
    dir[0] = '.';
    dir[1] = '\0';
  }
  return dir;
}

/* An unnamed file in path's directory: fd, -1 with errno on failure, or -2
 * when the file system (or kernel) has no O_TMPFILE, so mkstemp must do. */
static int open_unnamed(const char* path, mode_t mode) {
#ifdef O_TMPFILE
  /* the file systems without O_TMPFILE, on demand (tests/planner/cli/cli_signals.sh) */
  const char* off = getenv("LOCKPLAN_NO_TMPFILE");
  if (off && *off && strcmp(off, "0") != 0) return -2;
  char* dir = parent_dir(path);
  if (!dir) return -1;
  int fd = open(dir, O_TMPFILE | O_WRONLY | O_CLOEXEC, mode);
  int e = errno;
  free(dir);
  if (fd >= 0) return fd;
  errno = e;
  return e == EOPNOTSUPP || e == EISDIR || e == EINVAL ? -2 : -1;
#else
  (void)path;
  (void)mode;
  return -2;
#endif
}

/* mkstemp's FILE.XXXXXX, registered for removal on a signal. */
static int open_named(cli_output* out, size_t n) {
  out->tmp = malloc(n + 8);
  if (!out->tmp) return -1;
  memcpy(out->tmp, out->path, n);
  memcpy(out->tmp + n, ".XXXXXX", 8);
  sigset_t old;
  block_signals(&old); /* no window where the file exists unregistered */
  int fd = mkstemp(out->tmp);
  int e = errno;
  if (fd >= 0) out->slot = cli_signals_track(out->tmp) + 1;
  sigprocmask(SIG_SETMASK, &old, NULL);
  if (fd < 0) {
    free(out->tmp);
    out->tmp = NULL; /* nothing was created: nothing to remove */
    errno = e;
  }
  return fd;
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
  int fd = -1;
  out->path = strdup(path);
  if (!out->path) {
    snprintf(err, err_sz, "%s: out of memory", path);
    goto fail;
  }
  mode_t mode = target_mode(path);
  fd = open_unnamed(path, mode);
  if (fd >= 0) out->unnamed = 1;
  if (fd == -2) fd = open_named(out, strlen(path));
  if (fd < 0) {
    snprintf(err, err_sz, "%s: cannot create file: %s", path, strerror(errno));
    goto fail;
  }
  if (fchmod(fd, mode) != 0) {
    snprintf(err, err_sz, "%s: %s", path, strerror(errno));
    goto fail;
  }
  out->f = fdopen(fd, "w");
  if (!out->f) {
    snprintf(err, err_sz, "%s: %s", path, strerror(errno));
    goto fail;
  }
  return 0;
fail:
  if (fd >= 0 && !out->f) close(fd);
  cli_output_abort(out);
  return -1;
}

/* Give the complete unnamed file fd a name next to out->path: out->tmp.
 * Returns 0, or -1 with errno. */
static int link_unnamed(cli_output* out, int fd) {
  size_t n = strlen(out->path) + 48;
  out->tmp = malloc(n);
  if (!out->tmp) return -1;
  char proc[64];
  snprintf(proc, sizeof proc, "/proc/self/fd/%d", fd);
  for (int k = 0; k < 100; k++) {
    snprintf(out->tmp, n, "%s.tmp%ld.%d", out->path, (long)getpid(), k);
    int r = linkat(AT_FDCWD, proc, AT_FDCWD, out->tmp, AT_SYMLINK_FOLLOW);
    /* without /proc, AT_EMPTY_PATH does it (it needs CAP_DAC_READ_SEARCH) */
    if (r != 0 && errno == ENOENT) r = linkat(fd, "", AT_FDCWD, out->tmp, AT_EMPTY_PATH);
    if (r == 0) return 0;
    if (errno != EEXIST) break;
  }
  int e = errno;
  free(out->tmp);
  out->tmp = NULL;
  errno = e;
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
  /* from the name's creation to the rename, a signal waits (its handler
   * then finds the report complete and nothing to remove) */
  sigset_t old;
  block_signals(&old);
  if (!what && out->unnamed && link_unnamed(out, fileno(out->f)) != 0) {
    what = "link";
    e = errno;
  }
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
    sigprocmask(SIG_SETMASK, &old, NULL);
    return -1;
  }
  cli_signals_untrack(out->slot - 1);
  out->slot = 0;
  sigprocmask(SIG_SETMASK, &old, NULL);
  sync_parent(out->path);
  free(out->tmp);
  free(out->path);
  out->tmp = out->path = NULL;
  return 0;
}

void cli_output_abort(cli_output* out) {
  if (out->f && out->f != stdout) fclose(out->f); /* an unnamed file vanishes here */
  out->f = NULL;
  out->special = 0;
  out->unnamed = 0;
  if (out->tmp) remove(out->tmp);
  cli_signals_untrack(out->slot - 1);
  out->slot = 0;
  free(out->tmp);
  free(out->path);
  out->tmp = out->path = NULL;
}

/* ---------------------------------------------------------------- checked before any work */

/* Why the directory dir cannot receive a new file, or NULL when it can. */
static const char* dir_problem(const char* dir, char* buf, size_t sz) {
  struct stat st;
  if (stat(dir, &st) != 0) {
    snprintf(buf, sz, "directory %s %s", dir, errno == ENOENT ? "does not exist" : strerror(errno));
    return buf;
  }
  if (!S_ISDIR(st.st_mode)) {
    snprintf(buf, sz, "%s is not a directory", dir);
    return buf;
  }
  /* the temporary file is created there and renamed: write and search */
  if (access(dir, W_OK | X_OK) != 0) {
    snprintf(buf, sz, "directory %s is not writable: %s", dir, strerror(errno));
    return buf;
  }
  return NULL;
}

int cli_output_check(const char* cmd, const char* option, const char* path) {
  if (!path || strcmp(path, "-") == 0) return CLI_EXIT_OK;
  char why[PATH_MAX + 128];
  const char* problem = NULL;
  struct stat st;
  if (!*path) {
    problem = "empty file name";
  } else if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
    problem = "is a directory";
  } else if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
    /* a device or FIFO is written in place */
    if (access(path, W_OK) != 0) {
      snprintf(why, sizeof why, "cannot write: %s", strerror(errno));
      problem = why;
    }
  } else {
    char* dir = parent_dir(path);
    if (!dir) {
      problem = "out of memory";
    } else {
      problem = dir_problem(dir, why, sizeof why);
      free(dir);
    }
  }
  if (!problem) return CLI_EXIT_OK;
  fprintf(stderr, "lockplan %s: %s %s: %s\n", cmd, option, path, problem);
  return CLI_EXIT_IO;
}
