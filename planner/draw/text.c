/* text.c: text measured as the PNG painter sets it (cairo's toy font API,
 * "sans-serif", on an image surface, as out_cairo.c paints), so that the
 * layouts (legend.c, layout.c, chart.c) keep every text inside the page:
 * a line too wide is wrapped at a space or shortened with "...", always at
 * a UTF-8 character's start. An SVG viewer's font may differ by a few per
 * cent; the layouts leave that much room.
 */
#include <stdio.h>
#include <string.h>

#include <cairo.h>

#include "draw_internal.h"

double draw_text_width(const char* s, double size) {
  double w = 0.65 * size * (double)strlen(s); /* if cairo cannot measure: wider than any glyph */
  cairo_surface_t* sf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(sf);
  if (cairo_status(cr) == CAIRO_STATUS_SUCCESS) {
    cairo_text_extents_t e;
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    cairo_text_extents(cr, s, &e);
    if (cairo_status(cr) == CAIRO_STATUS_SUCCESS) w = e.x_advance;
  }
  cairo_destroy(cr);
  cairo_surface_destroy(sf);
  return w;
}

/* the start of the UTF-8 character before byte k of s (k > 0) */
static size_t char_before(const char* s, size_t k) {
  do k--;
  while (k > 0 && ((unsigned char)s[k] & 0xc0) == 0x80);
  return k;
}

void draw_fit_text(char* out, size_t n, const char* s, double size, double w) {
  snprintf(out, n, "%s", s);
  size_t len = strlen(out);
  if (draw_text_width(out, size) <= w) return;
  while (len > 0) {
    len = char_before(out, len);
    if (len + 4 > n) continue;
    memcpy(out + len, "...", 4);
    if (draw_text_width(out, size) <= w) return;
  }
  snprintf(out, n, "...");
}

size_t draw_wrap_text(const char* s, double size, double w) {
  size_t n = strlen(s);
  char buf[1024];
  if (n < sizeof buf) {
    memcpy(buf, s, n + 1);
    if (draw_text_width(buf, size) <= w) return n;
  } else {
    n = sizeof buf - 1; /* longer lines are measured in pieces */
    memcpy(buf, s, n);
    buf[n] = '\0';
  }
  /* the longest prefix ending before a space that fits */
  for (size_t k = n; k > 0; k--) {
    if (buf[k - 1] != ' ' && k < n && buf[k] == ' ') {
      buf[k] = '\0';
      if (draw_text_width(buf, size) <= w) return k;
      buf[k] = ' ';
    }
  }
  /* no space fits: as many characters as fit, at least one */
  size_t k = n;
  while (k > 0) {
    k = char_before(buf, k);
    char c = buf[k];
    buf[k] = '\0';
    double tw = draw_text_width(buf, size);
    buf[k] = c;
    if (k > 0 && tw <= w) return k;
  }
  size_t one = 1;
  while (one < n && ((unsigned char)s[one] & 0xc0) == 0x80) one++;
  return one;
}
