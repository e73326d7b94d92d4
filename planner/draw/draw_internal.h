/* draw_internal.h: what the files of planner/draw/ share.
 *
 * A picture is made in three passes. (1) build.c turns a drawing into a
 * display list of 2D items in *view space*: metres along the view's right
 * and up axes (tdcr_draw_view_matrix), so the picture keeps true
 * proportions. (2) layout.c fits every panel's view-space items into the
 * page with one scale (px/m), maps them to page pixels (y down) and adds
 * what lives in pixels: titles, scale bars, the gravity arrow, and the
 * legend (legend.c). (3) out_cairo.c (PNG) and out_svg.c (SVG) paint the
 * page list; out_html.c writes the 3D scene for the browser viewer instead.
 * draw.c is the entry point above them; view.c (the views), items.c (the
 * display list) and drawing.c (what a drawing holds) are below them all.
 * The charts (chart.c) build a page list of their own and paint it with
 * the same two painters.
 */
#ifndef TDCR_DRAW_INTERNAL_H
#define TDCR_DRAW_INTERNAL_H

#include <stdio.h>

#include "tdcr_calibrate.h"
#include "tdcr_draw.h"

/* text on the page (titles, legend, labels) */
#define DRAW_TEXT_RGB 0x222222
/* an earlier step's backbone behind a step drawn in a panel of its own */
#define DRAW_EARLIER_RGB 0xc8c8c8

/* ------------------------------------------------------------ the drawing */

typedef struct draw_shape {
  const tdcr_robot* r; /* the robot it was solved with (the drawing's, or a reading's own) */
  int step;            /* 1-based */
  tdcr_shape_role role;
  int point;   /* TDCR_SHAPE_WAYPOINT: the waypoint (1-based) of the step's path; else 0 */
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

/* The measured points of a reading (tdcr_draw_measurements), drawn with
 * the reading's shape (step). */
typedef struct draw_meas {
  int step; /* the reading's number (1-based): its shape's step */
  int line; /* of the reading in its file, 0 if none */
  char label[TDCR_MEAS_LABEL];
  int n; /* measured points */
  int disk[TDCR_MEAS_MAX_POINTS];
  double measured[TDCR_MEAS_MAX_POINTS][3];  /* after the base rotation: base frame, m */
  double predicted[TDCR_MEAS_MAX_POINTS][3]; /* the model's disk centre, m */
  double error[TDCR_MEAS_MAX_POINTS];        /* distance, m */
} draw_meas;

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
  int is_meas; /* a drawing of measurements: readings are not a sequence */
  int n_meas, cap_meas;
  draw_meas* meas;
  double meas_rotation[3]; /* base rotation of the file's robot's readings, rad (legend) */
  int n_own;
  tdcr_robot* own[TDCR_MEAS_MAX_ROBOTS]; /* robots the drawing made (readings' robots) */
};

/* disk radius drawn, m */
double draw_disk_radius(const tdcr_robot* r);

/* 1 if subsegment j (1..n) lies in a locked portion of the shape */
int draw_locked(const draw_shape* s, int j);

/* 1 if the disk's mechanism is engaged in the shape */
int draw_engaged(const draw_shape* s, int disk);

/* the shapes drawn for opts.step (0: all): 1 if shape i is drawn */
int draw_shape_shown(const tdcr_drawing* dr, int i, int step);

/* Add a converged equilibrium of any robot (d->robot, which must outlive
 * the drawing) as a shape; point is the waypoint of a TDCR_SHAPE_WAYPOINT
 * (else 0). TDCR_OK, TDCR_EINVAL (not converged) or TDCR_ENOMEM. */
tdcr_status draw_add_shape(tdcr_drawing* dr, const tdcr_data* d, int step, tdcr_shape_role role,
                           int point);

/* How much the shapes of a step are mixed towards white when steps
 * 1..n_step are overlaid (shown 0) or one is drawn alone: earlier steps of
 * a sequence lighter (the paper's Fig. 4); readings of a measurements file
 * are not a sequence, and all keep their colour. */
double draw_step_light(const tdcr_drawing* dr, int step, int n_step, int shown);

/* the gravity (m/s^2, 3) of the last shape drawn for step (0: all), or NULL */
const double* draw_shown_gravity(const tdcr_drawing* dr, int step);

/* the measured points of step (a reading), or NULL */
const draw_meas* draw_meas_of(const tdcr_drawing* dr, int step);

/* Errors of the measured points of the steps shown (0: all): count, RMS
 * and largest (m), and where the largest is. Returns the count. */
int draw_meas_stats(const tdcr_drawing* dr, int shown, double* rms, double* max, int* max_step,
                    int* max_disk);

/* ------------------------------------------------------------ display list */

typedef enum draw_kind {
  DI_LINE = 0, /* open polyline */
  DI_POLY,     /* closed polygon */
  DI_ELLIPSE,  /* centre, semi-axes, rotation */
  DI_MARKER,   /* square (shape 0), circle (1), diamond (2) or triangle (3, point up) of a
                  size in px at a point */
  DI_TEXT,     /* text at a point (size px; anchor 0 left, 1 middle, 2 right), turned by
                  angle (rad, clockwise on the page) round that point */
  DI_GROUP,    /* start of a panel group (text: view name; cx, cy: origin; rx: scale) */
  DI_END,      /* end of a group */
  DI_PATH,     /* open polyline with gaps: a non-finite point lifts the pen (a chart's
                  series) */
  DI_CLIP      /* start of a group cut to a rectangle (xy: two corners; index: its
                  number on the page), ended by DI_END */
} draw_kind;

typedef struct draw_item {
  draw_kind kind;
  const char* cls;                  /* static string: the SVG class */
  int step, disk, from, to, tendon; /* data-* attributes, -1: none */
  int index;                        /* data-index (obstacles, waypoints), -1: none */
  double error_mm;                  /* data-error-mm (measured points), < 0: none */
  unsigned stroke, fill;            /* 0xRRGGBB */
  double stroke_a, fill_a;          /* opacity, 0: none */
  double width;                     /* stroke width, px */
  int dash;                         /* 0 solid, 1 dashed, 2 dotted */
  int n;                            /* points of a line or polygon */
  double* xy;                       /* 2n */
  double cx, cy, rx, ry, angle;     /* ellipse (angle rad, counter-clockwise in view
                                       space, clockwise on the page), marker, text */
  int shape;                        /* marker: 0 square, 1 circle, 2 diamond */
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

/* A text (left-aligned at x, baseline y; size px, colour rgb) and a
 * two-point line (width px); NULL on no memory. */
draw_item* draw_push_text(draw_list* l, double x, double y, double size, unsigned rgb,
                          const char* cls, const char* s);
draw_item* draw_push_segment(draw_list* l, double x0, double y0, double x1, double y1, unsigned rgb,
                             double width, const char* cls);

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

/* text.c: width (px) of a text at size px as the PNG painter sets it
 * (cairo's "sans-serif"), what the layouts measure so that no text leaves
 * the page (an SVG viewer's font may differ by a few per cent). */
double draw_text_width(const char* s, double size);

/* s into out (n bytes), shortened with "..." to at most w px if wider */
void draw_fit_text(char* out, size_t n, const char* s, double size, double w);

/* Where to break s so that its first line fits w px: the length of the
 * longest prefix before a space that fits, else of as many characters as
 * fit (at least one); strlen(s) when the whole fits. */
size_t draw_wrap_text(const char* s, double size, double w);

/* Bounds of a list's geometry (view space or page): lo, hi (2 each).
 * Returns 0 if the list has no geometry. Text and markers count as points. */
int draw_list_bounds(const draw_list* l, double lo[2], double hi[2]);

/* Grow lo, hi by one item's geometry; 1 if it has any. */
int draw_item_bounds(const draw_item* it, double lo[2], double hi[2]);

/* ------------------------------------------------------------ passes */

/* Largest force (N) and moment (N*m) of the loads of the shapes drawn for
 * step (0: all), summed per disk (0 without loads), and the length the
 * largest one's arrow gets, m. */
double draw_force_max(const tdcr_drawing* dr, int step);
double draw_moment_max(const tdcr_drawing* dr, int step);
double draw_force_arrow(const tdcr_drawing* dr);

/* the sum of the forces (moment 0) or moments (moment 1) of a shape's
 * loads on a disk into v; 1 if the disk has a load */
int draw_disk_load(const draw_shape* s, int disk, int moment, double v[3]);

/* Pass 1: the items of one drawing in view V, steps per o->step. */
void draw_build_panel(const tdcr_drawing* dr, const tdcr_draw_opts* o, const double V[9],
                      draw_list* l);

/* Pass 1 of a step drawn apart (TDCR_DRAW_STEPS_APART): the backbones of
 * the steps before step (m samples per subsegment), grey, one line each
 * (class backbone-earlier), to go behind the step's own items. */
void draw_build_earlier(const tdcr_drawing* dr, int step, const double V[9], int m, draw_list* l);

/* Pass 2: the whole page in pixels. Returns TDCR_OK, TDCR_EINVAL (nothing
 * to draw; message in err) or TDCR_ENOMEM. */
tdcr_status draw_layout_page(const tdcr_drawing* const* drs, int n, const tdcr_draw_opts* o,
                             draw_list* page, char* err, size_t err_sz);

/* The legend's items from (x, 20) px, w wide; the list of steps stops
 * short of max_y (px) so that the caption and notes still fit, saying how
 * many were left out. Returns the y below it. */
double draw_legend(draw_list* l, const tdcr_drawing* const* drs, int n, const tdcr_draw_opts* o,
                   double x, double w, double max_y, unsigned flags);

/* draw_legend's flags: the page's panels are framed on the robot (context
 * cut at their edge); each step has a panel of its own */
#define DRAW_LEGEND_FRAMED 1u
#define DRAW_LEGEND_APART 2u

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
