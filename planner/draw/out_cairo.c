/* out_cairo.c: pass 3 for PNG: the page list painted with cairo on an
 * ARGB image (white background, antialiased) and written as PNG to a
 * stream, so the caller can write it atomically (a drawing's page and a
 * chart's). Text uses cairo's toy font API ("sans-serif"), and text.c
 * measures it the same way for the layouts.
 *
 * The PNG is encoded here with zlib rather than by cairo: cairo's writer
 * (libpng's adaptive filters at the default level) took 120 ms for a
 * 1000 x 750 page, six times the budget for a whole drawing. The
 * page is opaque (painted white first), so it is written as 8-bit RGB with
 * the Up filter and the fastest deflate level: a few ms, and a file about
 * as small, because a drawing is mostly runs of background.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cairo.h>
#include <zlib.h>

#include "draw_internal.h"

static void source(cairo_t* cr, unsigned rgb, double a) {
  cairo_set_source_rgba(cr, ((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0,
                        (rgb & 0xff) / 255.0, a);
}

/* fill (if any) then stroke the current path */
static void paint(cairo_t* cr, const draw_item* it, int closed) {
  if (closed && it->fill_a > 0.0) {
    source(cr, it->fill, it->fill_a);
    cairo_fill_preserve(cr);
  }
  static const double dash[] = {5.0, 4.0}, dot[] = {0.0, 4.0}; /* round caps: dots */
  cairo_set_dash(cr, it->dash == 2 ? dot : it->dash ? dash : NULL, it->dash ? 2 : 0, 0.0);
  cairo_set_line_width(cr, it->width);
  if (it->stroke_a > 0.0) {
    source(cr, it->stroke, it->stroke_a);
    cairo_stroke(cr);
  } else {
    cairo_new_path(cr);
  }
}

static void item(cairo_t* cr, const draw_item* it) {
  switch (it->kind) {
    case DI_LINE:
    case DI_POLY:
      if (it->n < 1) return;
      cairo_move_to(cr, it->xy[0], it->xy[1]);
      for (int k = 1; k < it->n; k++) cairo_line_to(cr, it->xy[2 * k], it->xy[2 * k + 1]);
      if (it->kind == DI_POLY) cairo_close_path(cr);
      paint(cr, it, it->kind == DI_POLY);
      return;
    case DI_ELLIPSE:
      if (!(it->rx > 0.0)) return;
      cairo_save(cr);
      cairo_translate(cr, it->cx, it->cy);
      cairo_rotate(cr, it->angle);
      /* a flat disk seen edge-on is a line: keep the minor axis above 0 */
      cairo_scale(cr, it->rx, fmax(it->ry, 1e-3 * it->rx));
      cairo_arc(cr, 0.0, 0.0, 1.0, 0.0, 2.0 * 3.14159265358979323846);
      cairo_restore(cr);
      paint(cr, it, 1);
      return;
    case DI_PATH: {
      int pen = 0;
      for (int k = 0; k < it->n; k++) {
        double x = it->xy[2 * k], y = it->xy[2 * k + 1];
        if (!isfinite(x) || !isfinite(y)) {
          pen = 0;
          continue;
        }
        if (pen)
          cairo_line_to(cr, x, y);
        else
          cairo_move_to(cr, x, y);
        pen = 1;
      }
      paint(cr, it, 0);
      return;
    }
    case DI_MARKER:
      if (it->shape == 3) {
        double r = 0.5 * it->size;
        cairo_move_to(cr, it->cx, it->cy - 1.2 * r);
        cairo_line_to(cr, it->cx + 1.1 * r, it->cy + 0.8 * r);
        cairo_line_to(cr, it->cx - 1.1 * r, it->cy + 0.8 * r);
        cairo_close_path(cr);
      } else if (it->shape == 2) {
        double h = 0.5 * it->size;
        cairo_move_to(cr, it->cx, it->cy - h);
        cairo_line_to(cr, it->cx + h, it->cy);
        cairo_line_to(cr, it->cx, it->cy + h);
        cairo_line_to(cr, it->cx - h, it->cy);
        cairo_close_path(cr);
      } else if (it->shape == 1) {
        cairo_new_sub_path(cr);
        cairo_arc(cr, it->cx, it->cy, 0.5 * it->size, 0.0, 2.0 * 3.14159265358979323846);
      } else {
        cairo_rectangle(cr, it->cx - 0.5 * it->size, it->cy - 0.5 * it->size, it->size, it->size);
      }
      paint(cr, it, 1);
      return;
    case DI_TEXT: {
      if (!it->text) return;
      cairo_text_extents_t e;
      cairo_set_font_size(cr, it->size);
      cairo_text_extents(cr, it->text, &e);
      source(cr, it->stroke, 1.0);
      if (fabs(it->angle) > 1e-9) {
        cairo_save(cr);
        cairo_translate(cr, it->cx, it->cy);
        cairo_rotate(cr, it->angle);
        cairo_move_to(cr, -0.5 * it->anchor * e.x_advance, 0.0);
        cairo_show_text(cr, it->text);
        cairo_restore(cr);
        return;
      }
      cairo_move_to(cr, it->cx - 0.5 * it->anchor * e.x_advance, it->cy);
      cairo_show_text(cr, it->text);
      return;
    }
    default:
      return;
  }
}

/* one PNG chunk: length, type, data, CRC of type and data */
static int chunk(FILE* f, const char* type, const unsigned char* data, size_t n) {
  unsigned char head[8] = {(unsigned char)(n >> 24), (unsigned char)(n >> 16),
                           (unsigned char)(n >> 8),  (unsigned char)n,
                           (unsigned char)type[0],   (unsigned char)type[1],
                           (unsigned char)type[2],   (unsigned char)type[3]};
  uLong crc = crc32(crc32(0L, Z_NULL, 0), head + 4, 4);
  if (n) crc = crc32(crc, data, (uInt)n);
  unsigned char tail[4] = {(unsigned char)(crc >> 24), (unsigned char)(crc >> 16),
                           (unsigned char)(crc >> 8), (unsigned char)crc};
  return fwrite(head, 1, 8, f) != 8 || (n && fwrite(data, 1, n, f) != n) ||
         fwrite(tail, 1, 4, f) != 4;
}

/* Deflate the opaque ARGB32 image as PNG rows (filter byte 2, Up; 8-bit
 * RGB) straight into IDAT chunks of at most OUT_CHUNK bytes: row by row
 * through one z_stream, so nothing of the image's size is allocated twice. */
#define OUT_CHUNK 65536

static tdcr_status write_idat(cairo_surface_t* sf, int w, int h, FILE* f) {
  const unsigned char* data = cairo_image_surface_get_data(sf);
  int stride = cairo_image_surface_get_stride(sf);
  size_t row = 1 + 3 * (size_t)w;
  unsigned char *prev = calloc(row, 1), *cur = malloc(row), *line = malloc(row),
                *out = malloc(OUT_CHUNK);
  z_stream z;
  memset(&z, 0, sizeof z);
  tdcr_status st = TDCR_ENOMEM;
  if (!prev || !cur || !line || !out || deflateInit(&z, Z_BEST_SPEED) != Z_OK) goto out;
  st = TDCR_OK;
  z.next_out = out;
  z.avail_out = OUT_CHUNK;
  for (int y = 0; y <= h && st == TDCR_OK; y++) {
    int flush = y == h ? Z_FINISH : Z_NO_FLUSH;
    if (y < h) {
      const uint32_t* px = (const uint32_t*)(const void*)(data + (size_t)y * (size_t)stride);
      for (int x = 0; x < w; x++) { /* premultiplied, but opaque: plain RGB */
        cur[1 + 3 * x] = (unsigned char)(px[x] >> 16);
        cur[2 + 3 * x] = (unsigned char)(px[x] >> 8);
        cur[3 + 3 * x] = (unsigned char)px[x];
      }
      line[0] = 2;
      for (size_t i = 1; i < row; i++) line[i] = (unsigned char)(cur[i] - prev[i]);
      unsigned char* t = prev;
      prev = cur;
      cur = t;
      z.next_in = line;
      z.avail_in = (uInt)row;
    }
    int zr;
    do {
      zr = deflate(&z, flush);
      if (z.avail_out == 0 || (flush == Z_FINISH && zr == Z_STREAM_END)) {
        if (chunk(f, "IDAT", out, OUT_CHUNK - z.avail_out)) st = TDCR_EIO;
        z.next_out = out;
        z.avail_out = OUT_CHUNK;
      }
    } while (st == TDCR_OK && (z.avail_in > 0 || (flush == Z_FINISH && zr != Z_STREAM_END)));
  }
  deflateEnd(&z);
out:
  free(prev);
  free(cur);
  free(line);
  free(out);
  return st;
}

static tdcr_status write_png(cairo_surface_t* sf, int w, int h, FILE* f) {
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  unsigned char ihdr[13] = {(unsigned char)(w >> 24),
                            (unsigned char)(w >> 16),
                            (unsigned char)(w >> 8),
                            (unsigned char)w,
                            (unsigned char)(h >> 24),
                            (unsigned char)(h >> 16),
                            (unsigned char)(h >> 8),
                            (unsigned char)h,
                            8,
                            2,
                            0,
                            0,
                            0}; /* 8-bit RGB, deflate, no interlace */
  if (fwrite(sig, 1, 8, f) != 8 || chunk(f, "IHDR", ihdr, 13)) return TDCR_EIO;
  tdcr_status st = write_idat(sf, w, h, f);
  if (st == TDCR_OK && chunk(f, "IEND", NULL, 0)) st = TDCR_EIO;
  return st;
}

tdcr_status draw_out_png(const draw_list* page, int w, int h, FILE* f) {
  cairo_surface_t* sf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_t* cr = cairo_create(sf);
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
    cairo_destroy(cr);
    cairo_surface_destroy(sf);
    return TDCR_ENOMEM;
  }
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  /* groups nest (a panel, its framed part): a framed one is cut to its rectangle */
  int depth = 0;
  unsigned char clipped[16] = {0};
  for (int i = 0; i < page->n; i++) {
    const draw_item* it = &page->item[i];
    if (it->kind == DI_GROUP || it->kind == DI_CLIP) {
      int clip = it->kind == DI_CLIP && it->n >= 2;
      if (clip) {
        cairo_save(cr);
        cairo_rectangle(cr, it->xy[0], it->xy[1], it->xy[2] - it->xy[0], it->xy[3] - it->xy[1]);
        cairo_clip(cr);
      }
      if (depth < 16) clipped[depth] = (unsigned char)clip;
      depth++;
    } else if (it->kind == DI_END) {
      if (depth > 0 && --depth < 16 && clipped[depth]) cairo_restore(cr);
    } else {
      item(cr, it);
    }
  }
  cairo_destroy(cr);
  cairo_surface_flush(sf);
  tdcr_status st = write_png(sf, w, h, f);
  cairo_surface_destroy(sf);
  return st;
}
