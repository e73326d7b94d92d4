/* draw_internal.h: what the files of planner/draw/ share.
 *
 * A picture is made in three passes. (1) build.c turns a drawing into a
 * display list of 2D items in *view space*: metres along the view's right
 * and up axes (tdcr_draw_view_matrix), so the picture keeps true
 * proportions. (2) layout.c fits every panel's view-space items into the
 * page with one scale (px/m), maps them to page pixels (y down) and adds
 * what lives in pixels: titles, scale bars, the gravity arrow, the legend.
 * (3) out_cairo.c (PNG) and out_svg.c (SVG) paint the page list; out_html.c
 * writes the 3D scene for the browser viewer instead.
 */
#ifndef TDCR_DRAW_INTERNAL_H
#define TDCR_DRAW_INTERNAL_H

#include <stdio.h>

#include "tdcr_draw.h"

/* ------------------------------------------------------------ the drawing */

typedef struct draw_shape {
  int step; /* 1-based */
  tdcr_shape_role role;
  double* q;   /* 3n, 1/m */
  double* pos; /* 3(n+1), m */
  double* rot; /* 9(n+1), rows */
  int n_engaged;
  int engaged[TDCR_MAX_LOCKS];
  double tension[TDCR_MAX_TENDONS]; /* N, pretension included */
  double gravity[3];                /* m/s^2 */
  int n_load;
  tdcr_load load[2 * TDCR_MAX_STEP_LOADS];
} draw_shape;

typedef struct draw_trail {
  int step;
  int n;
  double* p; /* 3n, m */
} draw_trail;

struct tdcr_drawing {
  const tdcr_robot* r;
  int n_shape, cap_shape;
  draw_shape* shape;
  int n_trail, cap_trail;
  draw_trail* trail;
  int n_obstacle;
  tdcr_obstacle* obstacle;
  int has_workspace;
  double ws_min[3], ws_max[3];
  char* title;
  char* caption;
  int n_note;
  char** note;
};

/* disk radius drawn, m */
double draw_disk_radius(const tdcr_robot* r);

/* 1 if subsegment j (1..n) lies in a locked portion of the shape */
int draw_locked(const draw_shape* s, int j);

/* 1 if the disk's mechanism is engaged in the shape */
int draw_engaged(const draw_shape* s, int disk);

/* the shapes drawn for opts.step (0: all): 1 if shape i is drawn */
int draw_shape_shown(const tdcr_drawing* dr, int i, int step);

/* ------------------------------------------------------------ display list */

typedef enum draw_kind {
  DI_LINE = 0, /* open polyline */
  DI_POLY,     /* closed polygon */
  DI_ELLIPSE,  /* centre, semi-axes, rotation */
  DI_MARKER,   /* square (shape 0) or circle (shape 1) of a size in px at a point */
  DI_TEXT,     /* text at a point (size px; anchor 0 left, 1 middle, 2 right) */
  DI_GROUP,    /* start of a panel group (text: view name; cx, cy: origin; rx: scale) */
  DI_END       /* end of a group */
} draw_kind;

typedef struct draw_item {
  draw_kind kind;
  const char* cls;                  /* static string: the SVG class */
  int step, disk, from, to, tendon; /* data-* attributes, -1: none */
  int index;                        /* data-index (obstacles), -1: none */
  unsigned stroke, fill;            /* 0xRRGGBB */
  double stroke_a, fill_a;          /* opacity, 0: none */
  double width;                     /* stroke width, px */
  int dash;                         /* 1: dashed */
  int n;                            /* points of a line or polygon */
  double* xy;                       /* 2n */
  double cx, cy, rx, ry, angle;     /* ellipse (angle rad, counter-clockwise in view
                                       space, clockwise on the page), marker, text */
  int shape;                        /* marker: 0 square, 1 circle */
  double size;                      /* marker side / text size, px */
  int anchor;
  char* text;
} draw_item;

typedef struct draw_list {
  int n, cap;
  draw_item* item;
  int oom; /* an allocation failed: the list is incomplete */
} draw_list;

void draw_list_release(draw_list* l);

/* A new item of a kind, all attributes -1/0 (stroke black, opaque, 1 px);
 * NULL on no memory (l->oom set). The pointer is valid until the next push. */
draw_item* draw_push(draw_list* l, draw_kind kind, const char* cls);

/* Set an item's points (copied) / text (copied). 0, or -1 on no memory. */
int draw_item_points(draw_list* l, draw_item* it, const double* xy, int n);
int draw_item_text(draw_list* l, draw_item* it, const char* fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Mix a colour towards white by t (0: itself, 1: white). */
unsigned draw_lighten(unsigned rgb, double t);

/* The ellipse a circle (centre c, radius rho, in the plane of the unit
 * vectors ex, ey) makes in view V: centre (u, v), semi-axes and angle. */
void draw_circle_ellipse(const double V[9], const double c[3], const double ex[3],
                         const double ey[3], double rho, double* cu, double* cv, double* ra,
                         double* rb, double* angle);

/* view-space point of p */
void draw_project(const double V[9], const double p[3], double uv[2]);

/* Convex hull of n points (2n values) in place; returns the hull's size. */
int draw_hull(double* xy, int n);

/* Bounds of a list's geometry (view space or page): lo, hi (2 each).
 * Returns 0 if the list has no geometry. Text and markers count as points. */
int draw_list_bounds(const draw_list* l, double lo[2], double hi[2]);

/* ------------------------------------------------------------ passes */

/* Largest force of the loads of the shapes drawn for step (0: all), N
 * (0 without loads), and the length its arrow gets, m. */
double draw_force_max(const tdcr_drawing* dr, int step);
double draw_force_arrow(const tdcr_drawing* dr);

/* Pass 1: the items of one drawing in view V, steps per o->step. */
void draw_build_panel(const tdcr_drawing* dr, const tdcr_draw_opts* o, const double V[9],
                      draw_list* l);

/* Pass 2: the whole page in pixels. Returns TDCR_OK, TDCR_EINVAL (nothing
 * to draw; message in err) or TDCR_ENOMEM. */
tdcr_status draw_layout_page(const tdcr_drawing* const* drs, int n, const tdcr_draw_opts* o,
                             draw_list* page, char* err, size_t err_sz);

/* The legend's items from (x, 20) px, w wide; returns the y below it. */
double draw_legend(draw_list* l, const tdcr_drawing* const* drs, int n, const tdcr_draw_opts* o,
                   double x, double w);

/* Pass 3: painters. Return TDCR_OK, TDCR_EIO or TDCR_ENOMEM. */
tdcr_status draw_out_png(const draw_list* page, int w, int h, FILE* f);
tdcr_status draw_out_svg(const draw_list* page, int w, int h, FILE* f);
/* the items of a list as SVG elements (no document around them) */
void draw_svg_items(const draw_list* l, FILE* f);
tdcr_status draw_out_html(const tdcr_drawing* const* drs, int n, const tdcr_draw_opts* o, FILE* f);

/* ------------------------------------------------------------ misc */

/* printf into err (nullable); returns s */
tdcr_status draw_fail(char* err, size_t err_sz, tdcr_status s, const char* fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* the tendon colours (n_tendon cycles through them) */
unsigned draw_tendon_rgb(int k);

#endif /* TDCR_DRAW_INTERNAL_H */
