/* robot_ref.c: the robot file as a written sequence should name it. */
#define _XOPEN_SOURCE 700 /* realpath */
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli_internal.h"

/* target relative to the directory dir (both absolute and canonical) */
static char* relative(const char* target, const char* dir) {
  size_t i = 0;
  while (target[i] && target[i] == dir[i]) i++;
  size_t common = i; /* just after the last directory both share */
  if (dir[i] == '\0' && target[i] == '/') {
    common = i + 1;
  } else {
    while (common > 0 && dir[common - 1] != '/') common--;
  }
  const char* rest = dir + (common < strlen(dir) ? common : strlen(dir));
  int ups = *rest ? 1 : 0;
  for (const char* c = rest; *c; c++) ups += *c == '/' && c[1];
  char* res = malloc(3 * (size_t)ups + strlen(target + common) + 1);
  if (!res) return NULL;
  res[0] = '\0';
  for (int u = 0; u < ups; u++) strcat(res, "../");
  return strcat(res, target + common);
}

/* The robot file as seen from the output's directory, so the output
 * replays from where it is written (as opened for stdout or a device).
 * Owned by the caller; NULL on no memory. */
char* cli_robot_ref(const char* robot, const char* output) {
  struct stat st;
  if (!output || strcmp(output, "-") == 0 || (stat(output, &st) == 0 && !S_ISREG(st.st_mode)))
    return strdup(robot);
  char* dir = strdup(output);
  char* rabs = realpath(robot, NULL);
  char *dabs = NULL, *res = NULL;
  if (dir && rabs) {
    char* slash = strrchr(dir, '/');
    if (!slash) {
      strcpy(dir, ".");
    } else {
      slash[slash == dir] = '\0'; /* "/x" -> "/" */
    }
    dabs = realpath(dir, NULL);
  }
  /* sharing no more than "/", an absolute path reads better than ../../.. */
  if (dabs && strncmp(rabs, dabs, strcspn(dabs + 1, "/") + 1) == 0) res = relative(rabs, dabs);
  free(dir);
  free(dabs);
  if (res || !rabs) {
    free(rabs);
    return res ? res : strdup(robot);
  }
  return rabs;
}
