/* ref_error.c: messages about a file that another file names (the robot:
 * of a sequence, goal or sweep), located at the naming key.
 *
 * A file that cannot be opened has no line of its own to point at, so the
 * message points at the key that names it:
 *   "SEQ.yaml:1:8: robot: cannot open nope.yaml: No such file or directory".
 * An error inside the named file is already located in it and is kept,
 * with the naming key appended so both places are known.
 */
#include <stdio.h>
#include <string.h>

#include "tdcr_model.h"

void tdcr_ref_error(char* err, size_t err_sz, const char* ref, int line, int col, const char* key,
                    const char* file, const char* load_err) {
  if (!err || !err_sz) return;
  char at[512];
  if (line > 0) {
    snprintf(at, sizeof at, "%s:%d:%d", ref ? ref : "<input>", line, col > 0 ? col : 1);
  } else {
    snprintf(at, sizeof at, "%s", ref ? ref : "<input>");
  }
  const char* msg = load_err && *load_err ? load_err : "cannot load";
  size_t n = strlen(file);
  const char* open = ": cannot open: ";
  if (strncmp(msg, file, n) == 0 && strncmp(msg + n, open, strlen(open)) == 0) {
    snprintf(err, err_sz, "%s: %s: cannot open %s: %s", at, key, file, msg + n + strlen(open));
  } else if (strncmp(msg, file, n) == 0 && msg[n] == ':') {
    /* located inside the named file */
    snprintf(err, err_sz, "%s (%s: of %s)", msg, key, at);
  } else {
    snprintf(err, err_sz, "%s: %s: %s: %s", at, key, file, msg);
  }
}
