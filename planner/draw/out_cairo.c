/* out_cairo.c: pass 3 for PNG: the page list painted with cairo on an
 * ARGB image (white background, antialiased) and written as PNG to a
 * stream, so the caller can write it atomically. Text uses cairo's toy
 * font API ("sans-serif"), as the CMI chart does.
 */
#include <math.h>

#include <cairo.h>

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
  static const double dash[] = {5.0, 4.0};
  cairo_set_dash(cr, it->dash ? dash : NULL, it->dash ? 2 : 0, 0.0);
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
    case DI_MARKER:
      if (it->shape == 1) {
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
      cairo_move_to(cr, it->cx - 0.5 * it->anchor * e.x_advance, it->cy);
      cairo_show_text(cr, it->text);
      return;
    }
    default:
      return;
  }
}

static cairo_status_t write_stream(void* closure, const unsigned char* data, unsigned int len) {
  FILE* f = closure;
  return fwrite(data, 1, len, f) == len ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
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
  for (int i = 0; i < page->n; i++) item(cr, &page->item[i]);
  cairo_destroy(cr);
  cairo_status_t cs = cairo_surface_write_to_png_stream(sf, write_stream, f);
  cairo_surface_destroy(sf);
  if (cs == CAIRO_STATUS_WRITE_ERROR) return TDCR_EIO;
  return cs == CAIRO_STATUS_SUCCESS ? TDCR_OK : TDCR_ENOMEM;
}
