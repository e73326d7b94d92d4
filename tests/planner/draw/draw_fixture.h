/* draw_fixture.h: what the drawing tests share: a render into memory, the
 * documented projection read back from an SVG panel (data-scale, data-ox,
 * data-oy: tdcr_draw.h), a PNG decoded with cairo and its pixels, and the
 * LeakSanitizer suppression of fontconfig's process-wide caches (cairo's
 * fonts come from fontconfig; they are not leaks of this code). */
#ifndef TDCR_DRAW_FIXTURE_H
#define TDCR_DRAW_FIXTURE_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cairo.h>

#include "check.h"
#include "tdcr_draw.h"

const char* __lsan_default_suppressions(void);
const char* __lsan_default_suppressions(void) {
  return "leak:libfontconfig\n";
}
const char* __lsan_default_options(void);
const char* __lsan_default_options(void) {
  return "print_suppressions=0";
}

/* a file of the source tree (TDCR_SOURCE_DIR, set by ctest); caller frees */
static inline char* src_path(const char* rel) {
  const char* s = getenv("TDCR_SOURCE_DIR");
  char* p = malloc(1024);
  snprintf(p, 1024, "%s/%s", s ? s : ".", rel);
  return p;
}

/* the whole output of a render, NUL-terminated (caller frees) */
static inline char* render(const tdcr_drawing* const* drs, int n, const tdcr_draw_opts* o,
                           tdcr_draw_format fmt, size_t* size) {
  FILE* f = tmpfile();
  char err[512] = "";
  tdcr_status st = tdcr_draw_write(drs, n, o, fmt, f, err, sizeof err);
  CHECK(st == TDCR_OK);
  if (st != TDCR_OK) fprintf(stderr, "render: %s\n", err);
  long len = ftell(f);
  char* buf = malloc((size_t)len + 1);
  rewind(f);
  *size = fread(buf, 1, (size_t)len, f);
  buf[*size] = '\0';
  fclose(f);
  return buf;
}

typedef struct panel_map {
  double s, ox, oy;
} panel_map;

/* the i-th panel's scale and origin */
static inline panel_map panel_of(const char* svg, int i) {
  panel_map m = {NAN, NAN, NAN};
  const char* p = svg;
  for (int k = 0; k <= i && p; k++) {
    p = strstr(p, "<g class=\"panel\"");
    if (p && k < i) p++;
  }
  if (p) p = strstr(p, "data-scale=");
  if (p) sscanf(p, "data-scale=\"%lf\" data-ox=\"%lf\" data-oy=\"%lf\"", &m.s, &m.ox, &m.oy);
  return m;
}

/* the documented projection: x = ox + s right.p, y = oy - s up.p */
static inline void px_of(const double V[9], panel_map m, const double p[3], double* x, double* y) {
  *x = m.ox + m.s * (V[0] * p[0] + V[1] * p[1] + V[2] * p[2]);
  *y = m.oy - m.s * (V[3] * p[0] + V[4] * p[1] + V[5] * p[2]);
}

/* count of occurrences of key in s */
static inline int count_of(const char* s, const char* key) {
  int n = 0;
  for (const char* p = strstr(s, key); p; p = strstr(p + 1, key)) n++;
  return n;
}

/* the n numbers of a points="x,y x,y ..." attribute after p into xy (2n);
 * returns how many points were read */
static inline int points_of(const char* p, double* xy, int n) {
  const char* a = strstr(p, "points=\"");
  if (!a) return 0;
  a += 8;
  int k = 0, used;
  while (k < n && sscanf(a, "%lf,%lf%n", &xy[2 * k], &xy[2 * k + 1], &used) == 2) {
    k++;
    a += used;
    if (*a == ' ') a++;
  }
  return k;
}

/* the value of attribute name="..." of the element that starts at p */
static inline double attr_of(const char* p, const char* name) {
  char key[64];
  snprintf(key, sizeof key, " %s=\"", name);
  const char* end = strchr(p, '>');
  const char* a = strstr(p, key);
  double v = NAN;
  if (a && (!end || a < end)) sscanf(a + strlen(key), "%lf", &v);
  return v;
}

/* the pixel (RGB) of an ARGB32 image at x, y */
static inline void rgb_at(cairo_surface_t* img, int x, int y, int c[3]) {
  const unsigned char* row =
      cairo_image_surface_get_data(img) + y * cairo_image_surface_get_stride(img);
  unsigned v = ((const unsigned*)(const void*)row)[x];
  c[0] = (int)((v >> 16) & 0xff);
  c[1] = (int)((v >> 8) & 0xff);
  c[2] = (int)(v & 0xff);
}

typedef struct mem_read {
  const unsigned char* p;
  size_t n, at;
} mem_read;

static inline cairo_status_t read_mem(void* closure, unsigned char* data, unsigned int len) {
  mem_read* m = closure;
  if (m->at + len > m->n) return CAIRO_STATUS_READ_ERROR;
  memcpy(data, m->p + m->at, len);
  m->at += len;
  return CAIRO_STATUS_SUCCESS;
}

/* a PNG in memory decoded (caller destroys) */
static inline cairo_surface_t* png_decode(const char* png, size_t n) {
  mem_read mr = {(const unsigned char*)png, n, 0};
  return cairo_image_surface_create_from_png_stream(read_mem, &mr);
}

#endif /* TDCR_DRAW_FIXTURE_H */
