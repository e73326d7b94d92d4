/* tdcr_draw.h: pictures of the robot and charts (PNG painted with cairo,
 * SVG by the library's own writer, and a self-contained interactive HTML
 * view).
 *
 * A drawing (tdcr_drawing) collects what to show: converged equilibria
 * (shapes) copied from a tdcr_data, tension-path tip trails, a scene
 * (obstacles, workspace box), a title and caption lines. tdcr_draw_write
 * renders one or more drawings side by side on one page in a view.
 *
 * What a picture shows, in true proportions: the backbone as the model's
 * curve inside every subsegment (tdcr_arc_point, eqs. 3-4 with twist),
 * free stretches in TDCR_DRAW_FREE_RGB and locked portions in
 * TDCR_DRAW_LOCKED_RGB; every disk as the ellipse its circle (radius: the
 * robot's disk_radius, or TDCR_DRAW_DEFAULT_DISK_RADIUS, stated in the
 * legend) makes in the view; engaged mechanisms as filled squares, free
 * mechanisms as open ones; the tendons; gravity's direction; external
 * forces as arrows and external moments as double-headed arrows along
 * their axis (right-hand rule) with a curved arrow round it; obstacles and
 * the workspace box; tip trails of paths with their waypoints and a few
 * intermediate shapes faded; a scale bar in mm and the base-frame axes.
 * Shapes of earlier steps are drawn lighter. A drawing of measurements
 * (tdcr_draw_measurements) has one "step" per reading: the model's shape
 * after the reading's sequence, the measured points as diamonds
 * (TDCR_DRAW_MEASURED_RGB) and a thin line from each to its model disk.
 *
 * Projection (orthographic, documented because tests and users measure
 * pictures with it): a view is a rotation with rows right, up and
 * towards-the-viewer (tdcr_draw_view_matrix). A point p (m, base frame)
 * lands at page pixel
 *   x = ox + scale * right . p,   y = oy - scale * up . p
 * with scale (px/m) and (ox, oy) the page position of the base frame's
 * origin, chosen per page so that the robot fits with its trails, axes,
 * loads and every obstacle within half that frame's size of it (one scale
 * for all the panels of a page); a larger or farther obstacle (a floor)
 * and a wider workspace box are context, drawn lighter and cut at the
 * panel's edge (in the SVG a <g class="framed"> with a clipPath; the legend
 * says so). The SVG states them on every panel:
 *   <g class="panel" data-view="front" data-scale="..." data-ox="..." data-oy="...">
 * Legend lines too wide for the legend column wrap, and panel titles too
 * wide for their panel are shortened: no text leaves the page.
 * Views: front looks along +y (right = x, up = z), side along -x
 * (right = y, up = z), top along -z (right = x, up = y), iso from the
 * direction (1, -1, 1) (right = (1, 1, 0)/sqrt 2, up = (-1, 1, 2)/sqrt 6);
 * grid is front, side, top and iso in four panels.
 *
 * Charts (tdcr_chart_write, tdcr_sweep_chart) are this library's too, drawn
 * by the same two painters as the pictures: the model, stiffness and
 * planner libraries stay free of cairo; only this one (tdcr_draw) links it.
 */
#ifndef TDCR_DRAW_H
#define TDCR_DRAW_H

#include <stdio.h>

#include "tdcr_calibrate.h"
#include "tdcr_model.h"
#include "tdcr_planner.h"
#include "tdcr_paths.h"
#include "tdcr_stiffness.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------ colours */

#define TDCR_DRAW_FREE_RGB 0x1f4e9c     /* free backbone */
#define TDCR_DRAW_LOCKED_RGB 0xd62728   /* backbone of a locked portion */
#define TDCR_DRAW_MECH_RGB 0x111111     /* locking mechanisms */
#define TDCR_DRAW_TRAIL_RGB 0x2ca02c    /* tip trail of a tension path */
#define TDCR_DRAW_LOAD_RGB 0xe6550d     /* external forces */
#define TDCR_DRAW_MOMENT_RGB 0x01665e   /* external moments */
#define TDCR_DRAW_MEASURED_RGB 0xc51b7d /* measured points and their error lines */

/* disk radius drawn when the robot gives none, m */
#define TDCR_DRAW_DEFAULT_DISK_RADIUS 6.0e-3

/* ------------------------------------------------------------ drawing */

typedef struct tdcr_drawing tdcr_drawing;

/* What a shape is in its drawing. */
typedef enum tdcr_shape_role {
  TDCR_SHAPE_STEP = 0,    /* the equilibrium of a step */
  TDCR_SHAPE_PATH = 1,    /* an intermediate equilibrium on the tension path into a step (faded) */
  TDCR_SHAPE_WAYPOINT = 2 /* the equilibrium at a waypoint of that path: a frame of the HTML
                             view; pictures mark its tip on the trail */
} tdcr_shape_role;

/* A new, empty drawing of robot r (which must outlive it). Caller owns it
 * (tdcr_drawing_destroy). NULL on no memory. */
tdcr_drawing* tdcr_drawing_create(const tdcr_robot* r);

/* Nullable: dr. */
void tdcr_drawing_destroy(tdcr_drawing* dr);

/* Add the equilibrium in d (which must be converged: a shape that did not
 * converge is never drawn) as part of step `step` (1-based): configuration,
 * disk frames, engaged locks, tensions (pretension included), gravity and
 * loads are copied. Returns TDCR_OK, TDCR_EINVAL (d not converged, or not
 * made from the drawing's robot) or TDCR_ENOMEM. */
tdcr_status tdcr_drawing_add_shape(tdcr_drawing* dr, const tdcr_data* d, int step,
                                   tdcr_shape_role role);

/* Add a tip trail (n points of 3 values, m, base frame) of the path into
 * step `step`. Returns TDCR_OK, TDCR_EINVAL (n < 2) or TDCR_ENOMEM. */
tdcr_status tdcr_drawing_add_trail(tdcr_drawing* dr, int step, const double* pts, int n);

/* Copy a scene's obstacles and workspace box. Nullable: sc (no scene). */
tdcr_status tdcr_drawing_set_scene(tdcr_drawing* dr, const tdcr_scene* sc);

/* Title (one line) and caption (lines separated by '\n', e.g. a plan's
 * result), copied. Nullable: text (none). */
tdcr_status tdcr_drawing_set_title(tdcr_drawing* dr, const char* text);
tdcr_status tdcr_drawing_set_caption(tdcr_drawing* dr, const char* text);

/* Add a note to the legend (one line, copied), e.g. "step 3: did not converge". */
tdcr_status tdcr_drawing_add_note(tdcr_drawing* dr, const char* text);

/* The notes (e.g. those tdcr_draw_measurements adds): count, and note i
 * (0-based; NULL out of range). */
int tdcr_drawing_n_note(const tdcr_drawing* dr);
const char* tdcr_drawing_note(const tdcr_drawing* dr, int i);

/* Number of steps with a shape (the largest step index added). */
int tdcr_drawing_n_step(const tdcr_drawing* dr);

/* 1 if step (1-based) has a shape: a step that did not converge has none. */
int tdcr_drawing_has_step(const tdcr_drawing* dr, int step);

/* Solve steps[0..n_step-1] in order on d (from d's current state) and add
 * every step's equilibrium. A step with a path (paths[k].n_point >= 2;
 * paths nullable) has its waypoints replayed first, in order, at the step's
 * lock set, loads and gravity, each segment in sub-steps of at most
 * res_tension (N, > 0) so that the tip's trail is smooth: the trail and up
 * to n_faded intermediate shapes are added, and the equilibrium at every
 * waypoint (TDCR_SHAPE_WAYPOINT). The first step that does not
 * converge ends the replay: it returns TDCR_ENOCONV with *failed its index
 * (0-based; -1 when all converged) and d->errmsg naming the step; the
 * steps before it are in the drawing. Returns TDCR_OK, TDCR_ENOCONV,
 * TDCR_EINVAL (a bad step, message in d->errmsg) or TDCR_ENOMEM.
 * Nullable: paths, failed. */
tdcr_status tdcr_draw_replay(tdcr_drawing* dr, const tdcr_robot* r, tdcr_data* d,
                             const tdcr_step* steps, const tdcr_path* paths, int n_step,
                             double res_tension, int n_faded, int* failed);

/* ------------------------------------------------------------ measurements */

/* What tdcr_draw_measurements drew. Errors are distances of the measured
 * points (after the base rotation) from the model's disk centres. */
typedef struct tdcr_draw_meas_result {
  int n_reading;    /* readings in the file */
  int n_drawn;      /* readings whose sequence converged: drawn */
  int n_point;      /* measured points drawn */
  double rms, max;  /* error over the points drawn, m (NAN when none) */
  int max_reading;  /* 0-based reading of the largest error, -1 when none */
  int max_disk;     /* its disk */
  int first_failed; /* 0-based first reading that did not converge, -1 when none */
} tdcr_draw_meas_result;

/* Add every reading of m as step i + 1 of the drawing (reading i): each
 * reading's sequence is solved from the straight start step by step with
 * m->calib.solve, as `lockplan calibrate` evaluates it, and the last
 * equilibrium is the shape; the measured points are rotated into the base
 * frame by Rz(gamma) Ry(beta) Rx(alpha) of the reading's robot's
 * base_rotation (CONVENTIONS.md, Measurements) and drawn with their error.
 * A reading whose sequence does not converge is not drawn: a note names it
 * (tdcr_drawing_note). The drawing's robot stands for the file's robot:
 * (m->robot[0] itself, or a replacement such as a robot written by
 * `lockplan calibrate -o`): readings on the file's robot use it, and
 * readings on another robot of the file get, on a copy the drawing owns,
 * what the replacement changed, as the calibration shares fitted values:
 * E scaled by the replacement's E over the file robot's, and the
 * replacement's friction, pretension and base rotation where they differ
 * from the file robot's. Returns TDCR_OK (also when readings did not
 * converge: res->first_failed), TDCR_EINVAL (a step the robot cannot take,
 * e.g. a lock it does not have; "reading K (line L), step S: ..." in err)
 * or TDCR_ENOMEM. Nullable: res, err. */
tdcr_status tdcr_draw_measurements(tdcr_drawing* dr, const tdcr_measurements* m,
                                   tdcr_draw_meas_result* res, char* err, size_t err_sz);

/* ------------------------------------------------------------ rendering */

typedef enum tdcr_view {
  TDCR_VIEW_ISO = 0,
  TDCR_VIEW_FRONT,
  TDCR_VIEW_SIDE,
  TDCR_VIEW_TOP,
  TDCR_VIEW_GRID /* front, side, top, iso in four panels */
} tdcr_view;

typedef enum tdcr_draw_format { TDCR_DRAW_PNG = 0, TDCR_DRAW_SVG, TDCR_DRAW_HTML } tdcr_draw_format;

typedef struct tdcr_draw_opts {
  tdcr_view view; /* default TDCR_VIEW_ISO */
  int width;      /* page size, px (default 1000 x 750) */
  int height;
  int step;        /* 1-based step to draw, 0: every step overlaid (default 0), or
                      TDCR_DRAW_STEPS_APART: every step in a panel of its own */
  int tendons;     /* 1: draw the tendons (default 1) */
  int disk_points; /* backbone samples per subsegment (default 8) */
} tdcr_draw_opts;

/* tdcr_draw_opts.step: every step with a shape in a panel of its own, side
 * by side at one scale (small multiples; up to 4 in a row, 5 to 8 in two
 * rows), each in full colour with the earlier steps' backbones grey behind
 * it, so that a step a later one covers (the same locked portion) still
 * shows. One drawing, not the grid view; HTML draws every step as with 0. */
#define TDCR_DRAW_STEPS_APART (-1)

void tdcr_draw_opts_default(tdcr_draw_opts* o);

/* Rotation of a view (rows: right, up, towards the viewer) into V (9).
 * TDCR_VIEW_GRID gives the iso matrix. */
void tdcr_draw_view_matrix(tdcr_view v, double V[9]);

/* "iso", "front", "side", "top", "grid" (static strings); parse returns 0,
 * or -1 on another name. */
const char* tdcr_view_name(tdcr_view v);
int tdcr_view_parse(const char* name, tdcr_view* v);

/* Format from a file name's extension (.png, .svg, .html or .htm, any
 * case). Returns 0, or -1 for another extension. */
int tdcr_draw_format_from_path(const char* path, tdcr_draw_format* fmt);

/* Render drawings[0..n-1] side by side on one page (each drawing is one
 * panel; with TDCR_VIEW_GRID a single drawing fills four panels) into f.
 * The same input gives the same bytes (SVG and HTML; PNG too on one
 * machine). HTML is one self-contained file: the 3D scene as data and a
 * viewer (canvas 2D, no external resource) with mouse rotation and zoom, a
 * slider and play button through the steps and path points, the legend and
 * caption (TDCR_VIEW_GRID: front, side and top beside the turning view);
 * with #step=K in its URL it opens at step K (#step=K&point=P: at waypoint
 * P of the path into step K) and writes what it drew into
 * <pre id="tdcr-report"> (JSON: step, role, point, tip in m, tip's pixel,
 * and a reading's measured points: disk, position in m, pixel). Returns
 * TDCR_OK, TDCR_EINVAL (bad options, step out of range or without a shape,
 * nothing to draw; message in err), TDCR_EIO (write failed) or
 * TDCR_ENOMEM. Nullable: o (defaults), err. */
tdcr_status tdcr_draw_write(const tdcr_drawing* const* drawings, int n, const tdcr_draw_opts* o,
                            tdcr_draw_format fmt, FILE* f, char* err, size_t err_sz);

/* ------------------------------------------------------------ charts
 *
 * Line charts (axes with ticks and labels, legend) as PNG or SVG, and the
 * chart of a sweep's rows (log10 CMI against the lock disk d). The SVG
 * names its marks by class: chart-title, grid, frame, tick, tick-label,
 * axis-title (x or y), one <path class="series" data-index="S"> per series
 * (S 0-based; a gap starts a new subpath), series-marker, legend-box and,
 * per series with its data-index, legend-swatch, legend-marker and the
 * label <text class="legend">. A label too long for the page is shortened
 * with "..."; no text leaves the page. */

typedef enum tdcr_chart_format { TDCR_CHART_PNG = 0, TDCR_CHART_SVG = 1 } tdcr_chart_format;

/* Where chart bytes go: return 0 on success, nonzero on a write error. */
typedef int (*tdcr_write_fn)(void* user, const unsigned char* data, size_t n);

#define TDCR_CHART_MAX_SERIES 32

/* One line of a chart. Points with a non-finite y are gaps. */
typedef struct tdcr_chart_series {
  const char* label; /* legend text (not owned) */
  int n;             /* points */
  const double* x;   /* (n), not owned */
  const double* y;   /* (n), not owned */
  int hline;         /* 1: draw y[0] as a horizontal line across the plot; x unused */
  int color;         /* palette index */
  int dash;          /* 0 solid, 1 dashed, 2 dotted */
  int marker;        /* 0 none, 1 circle, 2 square, 3 triangle */
} tdcr_chart_series;

typedef struct tdcr_chart {
  const char* title;  /* nullable */
  const char* xlabel; /* axis labels, with units, e.g. "lock disk d" */
  const char* ylabel;
  double width, height; /* pixels (PNG and SVG), at most 8000; <= 0: 800 x 520 */
  int n_series;
  tdcr_chart_series series[TDCR_CHART_MAX_SERIES];
} tdcr_chart;

/* Render a line chart (axes with ticks and labels, legend) to a write
 * callback (the whole file in one call). Returns TDCR_OK, TDCR_EINVAL (no
 * finite point, n_series out of 0..TDCR_CHART_MAX_SERIES, or a size above
 * 8000 px), TDCR_EIO (the write failed) or TDCR_ENOMEM. */
tdcr_status tdcr_chart_render(const tdcr_chart* c, tdcr_chart_format fmt, tdcr_write_fn write,
                              void* user);

/* Same, to a stdio stream (a file, or a buffer from open_memstream);
 * TDCR_EIO when writing it failed. */
tdcr_status tdcr_chart_write(const tdcr_chart* c, tdcr_chart_format fmt, FILE* f);

/* Chart of log10 CMI against d for a sweep's rows: one line per case and
 * combination of the other grid variables; a case without d (the unlocked
 * robot) is a horizontal line. Unconverged rows are gaps. */
tdcr_status tdcr_sweep_chart(const tdcr_sweep_result* res, tdcr_cmi_kind kind,
                             tdcr_chart_format fmt, FILE* f);

#ifdef __cplusplus
}
#endif

#endif /* TDCR_DRAW_H */
