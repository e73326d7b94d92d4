/* file_path.c: the relative paths of input files (tdcr_yaml.h). */
#include <stdlib.h>
#include <string.h>

#include "tdcr_yaml.h"

char* tdcr_strdup(const char* s) {
  size_t n = strlen(s) + 1;
  char* p = malloc(n);
  if (p) memcpy(p, s, n);
  return p;
}

char* tdcr_path_resolve(const char* base, const char* rel) {
  const char* slash = base ? strrchr(base, '/') : NULL;
  if (rel[0] == '/' || !slash) return tdcr_strdup(rel);
  size_t dir = (size_t)(slash - base) + 1, len = strlen(rel);
  char* p = malloc(dir + len + 1);
  if (!p) return NULL;
  memcpy(p, base, dir);
  memcpy(p + dir, rel, len + 1);
  return p;
}
