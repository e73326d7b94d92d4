/* out_svg.c: pass 3 for SVG, written here rather than through cairo's SVG
 * surface so that the file says what each mark is: every item is one
 * element with a class (disk, backbone locked, backbone free, mechanism
 * engaged, tip, obstacle, trail, waypoint, load, moment, moment-arc,
 * measured, meas-error, scalebar, ...; a chart's frame, tick, tick-label,
 * series, legend, ...) and data-* attributes (step, disk, from, to, tendon,
 * index, error-mm), disks are <ellipse> elements, measured points
 * <polygon> diamonds centred on the point, a chart's series one <path>
 * each (a gap is a new "M"), and
 * each panel is a <g class="panel"> stating its view, scale (px/m) and the
 * page position of the base frame's origin (tdcr_draw.h). Numbers are
 * printed with fixed precision (0.001 px), so the same input gives the same
 * bytes.
 */
#include <math.h>
#include <stdio.h>

#include "draw_internal.h"

#define DEG (180.0 / 3.14159265358979323846)

/* XML-escaped text */
static void esc(FILE* f, const char* s) {
  for (; s && *s; s++) {
    if (*s == '<')
      fputs("&lt;", f);
    else if (*s == '>')
      fputs("&gt;", f);
    else if (*s == '&')
      fputs("&amp;", f);
    else if (*s == '"')
      fputs("&quot;", f);
    else
      fputc(*s, f);
  }
}

/* -0.000 prints as 0.000 */
static double z(double x) {
  return fabs(x) < 5e-4 ? 0.0 : x;
}

static void attrs(FILE* f, const draw_item* it) {
  if (it->cls) fprintf(f, " class=\"%s\"", it->cls);
  if (it->step >= 0) fprintf(f, " data-step=\"%d\"", it->step);
  if (it->disk >= 0) fprintf(f, " data-disk=\"%d\"", it->disk);
  if (it->from >= 0) fprintf(f, " data-from=\"%d\" data-to=\"%d\"", it->from, it->to);
  if (it->tendon >= 0) fprintf(f, " data-tendon=\"%d\"", it->tendon);
  if (it->index >= 0) fprintf(f, " data-index=\"%d\"", it->index);
  if (it->error_mm >= 0.0) fprintf(f, " data-error-mm=\"%.6f\"", it->error_mm);
}

static void style(FILE* f, const draw_item* it, int closed) {
  if (closed && it->fill_a > 0.0)
    fprintf(f, " fill=\"#%06x\" fill-opacity=\"%.3g\"", it->fill, it->fill_a);
  else
    fputs(" fill=\"none\"", f);
  if (it->stroke_a > 0.0)
    fprintf(f, " stroke=\"#%06x\" stroke-width=\"%.3g\"", it->stroke, it->width);
  if (it->stroke_a > 0.0 && it->stroke_a < 1.0)
    fprintf(f, " stroke-opacity=\"%.3g\"", it->stroke_a);
  if (it->dash == 1) fputs(" stroke-dasharray=\"5 4\"", f);
  if (it->dash == 2) fputs(" stroke-dasharray=\"0 4\"", f); /* round caps: dots */
}

static void item(FILE* f, const draw_item* it) {
  switch (it->kind) {
    case DI_LINE:
    case DI_POLY:
      if (it->n < 1) return;
      fputs(it->kind == DI_POLY ? "<polygon" : "<polyline", f);
      attrs(f, it);
      fputs(" points=\"", f);
      for (int k = 0; k < it->n; k++)
        fprintf(f, "%s%.3f,%.3f", k ? " " : "", z(it->xy[2 * k]), z(it->xy[2 * k + 1]));
      fputc('"', f);
      style(f, it, it->kind == DI_POLY);
      fputs("/>\n", f);
      return;
    case DI_ELLIPSE:
      fputs("<ellipse", f);
      attrs(f, it);
      fprintf(f, " cx=\"%.3f\" cy=\"%.3f\" rx=\"%.3f\" ry=\"%.3f\"", z(it->cx), z(it->cy),
              z(it->rx), z(it->ry));
      if (fabs(it->angle) > 1e-9)
        fprintf(f, " transform=\"rotate(%.3f %.3f %.3f)\"", z(it->angle * DEG), z(it->cx),
                z(it->cy));
      style(f, it, 1);
      fputs("/>\n", f);
      return;
    case DI_PATH: {
      int pen = 0, first = 1;
      fputs("<path", f);
      attrs(f, it);
      fputs(" d=\"", f);
      for (int k = 0; k < it->n; k++) {
        double x = it->xy[2 * k], y = it->xy[2 * k + 1];
        if (!isfinite(x) || !isfinite(y)) {
          pen = 0;
          continue;
        }
        fprintf(f, "%s%c%.3f,%.3f", first ? "" : " ", pen ? 'L' : 'M', z(x), z(y));
        pen = 1;
        first = 0;
      }
      fputc('"', f);
      style(f, it, 0);
      fputs("/>\n", f);
      return;
    }
    case DI_MARKER:
      if (it->shape == 3) { /* triangle, point up */
        double r = 0.5 * it->size;
        fputs("<polygon", f);
        attrs(f, it);
        fprintf(f, " points=\"%.3f,%.3f %.3f,%.3f %.3f,%.3f\"", z(it->cx), z(it->cy - 1.2 * r),
                z(it->cx + 1.1 * r), z(it->cy + 0.8 * r), z(it->cx - 1.1 * r), z(it->cy + 0.8 * r));
      } else if (it->shape == 2) { /* diamond: its centre is the mean of its corners */
        double h = 0.5 * it->size;
        fputs("<polygon", f);
        attrs(f, it);
        fprintf(f, " points=\"%.3f,%.3f %.3f,%.3f %.3f,%.3f %.3f,%.3f\"", z(it->cx), z(it->cy - h),
                z(it->cx + h), z(it->cy), z(it->cx), z(it->cy + h), z(it->cx - h), z(it->cy));
      } else if (it->shape == 1) {
        fputs("<circle", f);
        attrs(f, it);
        fprintf(f, " cx=\"%.3f\" cy=\"%.3f\" r=\"%.3f\"", z(it->cx), z(it->cy), 0.5 * it->size);
      } else {
        fputs("<rect", f);
        attrs(f, it);
        fprintf(f, " x=\"%.3f\" y=\"%.3f\" width=\"%.3f\" height=\"%.3f\"",
                z(it->cx - 0.5 * it->size), z(it->cy - 0.5 * it->size), it->size, it->size);
      }
      style(f, it, 1);
      fputs("/>\n", f);
      return;
    case DI_TEXT:
      fputs("<text", f);
      attrs(f, it);
      fprintf(f, " x=\"%.3f\" y=\"%.3f\" font-size=\"%.3g\" fill=\"#%06x\"%s", z(it->cx), z(it->cy),
              it->size, it->stroke,
              it->anchor == 1   ? " text-anchor=\"middle\""
              : it->anchor == 2 ? " text-anchor=\"end\""
                                : "");
      if (fabs(it->angle) > 1e-9)
        fprintf(f, " transform=\"rotate(%.3f %.3f %.3f)\"", z(it->angle * DEG), z(it->cx),
                z(it->cy));
      fputc('>', f);
      esc(f, it->text);
      fputs("</text>\n", f);
      return;
    case DI_GROUP:
      fputs("<g class=\"panel\" data-view=\"", f);
      esc(f, it->text);
      fprintf(f, "\" data-scale=\"%.6f\" data-ox=\"%.6f\" data-oy=\"%.6f\">\n", it->rx, it->cx,
              it->cy);
      return;
    case DI_END:
      fputs("</g>\n", f);
      return;
    case DI_CLIP:
      if (it->n < 2) return;
      fprintf(f,
              "<clipPath id=\"clip-%d\"><rect x=\"%.3f\" y=\"%.3f\" width=\"%.3f\" "
              "height=\"%.3f\"/></clipPath>\n<g class=\"framed\" clip-path=\"url(#clip-%d)\">\n",
              it->index, z(it->xy[0]), z(it->xy[1]), z(it->xy[2] - it->xy[0]),
              z(it->xy[3] - it->xy[1]), it->index);
      return;
  }
}

void draw_svg_items(const draw_list* l, FILE* f) {
  for (int i = 0; i < l->n; i++) item(f, &l->item[i]);
}

tdcr_status draw_out_svg(const draw_list* page, int w, int h, FILE* f) {
  fprintf(f,
          "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
          "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
          "viewBox=\"0 0 %d %d\" font-family=\"sans-serif\" stroke-linecap=\"round\" "
          "stroke-linejoin=\"round\">\n"
          "<rect class=\"background\" x=\"0\" y=\"0\" width=\"%d\" height=\"%d\" "
          "fill=\"#ffffff\"/>\n",
          w, h, w, h, w, h);
  draw_svg_items(page, f);
  fputs("</svg>\n", f);
  return ferror(f) ? TDCR_EIO : TDCR_OK;
}
