/* out_html.c: the interactive view: one self-contained HTML file.
 *
 * The file holds the 3D scene as data (const TDCR = {...}: per panel its
 * shapes (steps, shapes on the paths and the paths' waypoints) with the
 * backbone samples of the model's arcs, disk frames, mechanisms, tendons,
 * loads (force and moment per disk) and tip; a reading's measured points;
 * trails, obstacles, workspace), the
 * legend as inline SVG (the same items as the pictures' legend) and the
 * viewer (planner/draw/viewer.js, embedded at build time), which draws on a
 * canvas 2D with its own orthographic projection: no network, no external
 * script or font. Numbers are printed with 10 significant digits (1e-10
 * relative: far below what a pixel shows, and enough for a test to compare
 * the tip the page drew with the model's).
 */
#include <math.h>
#include <stdio.h>

#include "draw_internal.h"
#include "viewer_js.h" /* generated: static const char tdcr_viewer_js[] */

static void num(FILE* f, double x) {
  if (isfinite(x))
    fprintf(f, "%.10g", x);
  else
    fputs("null", f);
}

static void vec(FILE* f, const double* x, int n) {
  fputc('[', f);
  for (int i = 0; i < n; i++) {
    if (i) fputc(',', f);
    num(f, x[i]);
  }
  fputc(']', f);
}

/* JSON string (also safe inside <script>: '<' is escaped) */
static void str(FILE* f, const char* s) {
  fputc('"', f);
  for (; s && *s; s++) {
    unsigned char c = (unsigned char)*s;
    if (c == '"' || c == '\\')
      fprintf(f, "\\%c", c);
    else if (c < 0x20 || c == '<' || c == '>' || c == '&')
      fprintf(f, "\\u%04x", c);
    else
      fputc(c, f);
  }
  fputc('"', f);
}

static void runs(FILE* f, const tdcr_robot* r, const draw_shape* s, int m) {
  fputs("\"runs\":[", f);
  int first = 1;
  for (int a = 1; a <= r->n_disk;) {
    int locked = draw_locked(s, a), b = a;
    while (b < r->n_disk && draw_locked(s, b + 1) == locked) b++;
    fprintf(f, "%s{\"locked\":%s,\"from\":%d,\"to\":%d,\"pts\":[", first ? "" : ",",
            locked ? "true" : "false", a - 1, b);
    first = 0;
    for (int i = 0; i < 3; i++) {
      if (i) fputc(',', f);
      num(f, s->pos[3 * (a - 1) + i]);
    }
    for (int j = a; j <= b; j++)
      for (int k = 1; k <= m; k++) {
        double p[3];
        tdcr_arc_point(r, s->q, s->pos, s->rot, j, r->seg_length * k / m, p, NULL);
        for (int i = 0; i < 3; i++) fputc(',', f), num(f, p[i]);
      }
    fputs("]}", f);
    a = b + 1;
  }
  fputc(']', f);
}

static void disks(FILE* f, const tdcr_robot* r, const draw_shape* s) {
  fputs(",\"disks\":[", f);
  for (int j = 0; j <= r->n_disk; j++) {
    const double* R = s->rot + 9 * j;
    double d[9] = {
        s->pos[3 * j], s->pos[3 * j + 1], s->pos[3 * j + 2], R[0], R[3], R[6], R[1], R[4], R[7]};
    if (j) fputc(',', f);
    vec(f, d, 9);
  }
  fputs("],\"mech\":[", f);
  for (int i = 0; i < r->n_lock; i++)
    fprintf(f, "%s[%d,%d]", i ? "," : "", r->lock_disk[i], draw_engaged(s, r->lock_disk[i]));
  fputc(']', f);
}

static void tendons(FILE* f, const tdcr_robot* r, const draw_shape* s) {
  fputs(",\"tendons\":[", f);
  for (int k = 0; k < r->n_tendon; k++) {
    double h[2] = {r->pitch_tendon * cos(r->tendon_angle[k]),
                   r->pitch_tendon * sin(r->tendon_angle[k])};
    fputs(k ? ",[" : "[", f);
    for (int j = 0; j <= r->tendon_end[k]; j++) {
      const double* R = s->rot + 9 * j;
      for (int i = 0; i < 3; i++) {
        if (j || i) fputc(',', f);
        num(f, s->pos[3 * j + i] + R[3 * i] * h[0] + R[3 * i + 1] * h[1]);
      }
    }
    fputc(']', f);
  }
  fputc(']', f);
}

static const char* role_name(tdcr_shape_role role) {
  return role == TDCR_SHAPE_PATH ? "path" : role == TDCR_SHAPE_WAYPOINT ? "waypoint" : "step";
}

/* the loads summed per disk: [centre, force, moment] */
static void loads(FILE* f, const draw_shape* s) {
  fputs(",\"loads\":[", f);
  int first = 1;
  for (int disk = 1; disk <= s->r->n_disk; disk++) {
    double v[9];
    if (!draw_disk_load(s, disk, 0, v + 3)) continue;
    draw_disk_load(s, disk, 1, v + 6);
    for (int i = 0; i < 3; i++) v[i] = s->pos[3 * disk + i];
    if (!first) fputc(',', f);
    first = 0;
    vec(f, v, 9);
  }
  fputc(']', f);
}

static void shape(FILE* f, const draw_shape* s, int m) {
  const tdcr_robot* r = s->r;
  fprintf(f, "{\"step\":%d,\"role\":\"%s\",\"point\":%d,\"locks\":", s->step, role_name(s->role),
          s->point);
  fputc('[', f);
  for (int i = 0; i < s->n_engaged; i++) fprintf(f, "%s%d", i ? "," : "", s->engaged[i]);
  fputs("],\"tensions\":", f);
  vec(f, s->tension, r->n_tendon);
  fputs(",\"gravity\":", f);
  vec(f, s->gravity, 3);
  fputc(',', f);
  runs(f, r, s, m);
  disks(f, r, s);
  tendons(f, r, s);
  loads(f, s);
  fputs(",\"disk_radius\":", f);
  num(f, draw_disk_radius(r));
  fputs(",\"tip\":", f);
  vec(f, s->pos + 3 * r->n_disk, 3);
  fputc('}', f);
}

static void obstacle(FILE* f, const tdcr_obstacle* ob) {
  static const char* const kind[] = {"sphere", "box", "cylinder"};
  fprintf(f, "{\"kind\":\"%s\",\"center\":", kind[ob->kind]);
  vec(f, ob->center, 3);
  fputs(",\"radius\":", f);
  num(f, ob->radius);
  fputs(",\"size\":", f);
  vec(f, ob->size, 3);
  fputs(",\"axis\":", f);
  vec(f, ob->axis, 3);
  fputs(",\"length\":", f);
  num(f, ob->length);
  fputc('}', f);
}

/* a reading's points: {step, label, pts: [[disk, measured (3), predicted (3), error], ...]} */
static void meas(FILE* f, const draw_meas* m) {
  fprintf(f, "{\"step\":%d,\"line\":%d,\"label\":", m->step, m->line);
  str(f, m->label);
  fputs(",\"pts\":[", f);
  for (int k = 0; k < m->n; k++) {
    double v[8] = {m->disk[k],         m->measured[k][0],  m->measured[k][1],  m->measured[k][2],
                   m->predicted[k][0], m->predicted[k][1], m->predicted[k][2], m->error[k]};
    if (k) fputc(',', f);
    vec(f, v, 8);
  }
  fputs("]}", f);
}

static void lines(FILE* f, const char* key, const char* s) {
  fprintf(f, ",\"%s\":", key);
  str(f, s ? s : "");
}

static void panel(FILE* f, const tdcr_drawing* dr, const tdcr_draw_opts* o) {
  const tdcr_robot* r = dr->r;
  fputs("{\"shapes\":[", f);
  for (int i = 0; i < dr->n_shape; i++) {
    if (i) fputc(',', f);
    shape(f, &dr->shape[i], o->disk_points);
  }
  fputs("],\"meas\":[", f);
  for (int i = 0; i < dr->n_meas; i++) {
    if (i) fputc(',', f);
    meas(f, &dr->meas[i]);
  }
  fputs("],\"trails\":[", f);
  for (int t = 0; t < dr->n_trail; t++) {
    fprintf(f, "%s{\"step\":%d,\"pts\":", t ? "," : "", dr->trail[t].step);
    vec(f, dr->trail[t].p, 3 * dr->trail[t].n);
    fputc('}', f);
  }
  fputs("],\"obstacles\":[", f);
  for (int i = 0; i < dr->n_obstacle; i++) {
    if (i) fputc(',', f);
    obstacle(f, &dr->obstacle[i]);
  }
  fputs("],\"workspace\":", f);
  if (dr->has_workspace) {
    fputs("{\"min\":", f);
    vec(f, dr->ws_min, 3);
    fputs(",\"max\":", f);
    vec(f, dr->ws_max, 3);
    fputc('}', f);
  } else {
    fputs("null", f);
  }
  lines(f, "title", dr->title);
  lines(f, "caption", dr->caption);
  fprintf(f, ",\"n_step\":%d,\"is_meas\":%s,\"length\":", tdcr_drawing_n_step(dr),
          dr->is_meas ? "true" : "false");
  num(f, r->length);
  fputc('}', f);
}

static void colours(FILE* f) {
  fprintf(f,
          "\"colors\":{\"free\":\"#%06x\",\"locked\":\"#%06x\",\"mech\":\"#%06x\","
          "\"trail\":\"#%06x\",\"load\":\"#%06x\",\"moment\":\"#%06x\",\"measured\":\"#%06x\","
          "\"tendons\":[",
          TDCR_DRAW_FREE_RGB, TDCR_DRAW_LOCKED_RGB, TDCR_DRAW_MECH_RGB, TDCR_DRAW_TRAIL_RGB,
          TDCR_DRAW_LOAD_RGB, TDCR_DRAW_MOMENT_RGB, TDCR_DRAW_MEASURED_RGB);
  for (int k = 0; k < 6; k++) fprintf(f, "%s\"#%06x\"", k ? "," : "", draw_tendon_rgb(k));
  fputs("]}", f);
}

static const char HEAD[] =
    "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    "<title>lockplan drawing</title>\n<style>\n"
    "body{margin:0;font:13px sans-serif;color:#222;background:#fff;overflow:hidden}\n"
    "#main{position:absolute;left:0;top:0;right:330px;bottom:44px}\n"
    "#c{display:block;width:100%;height:100%;cursor:grab}\n"
    "#side{position:absolute;right:0;top:0;width:330px;bottom:0;overflow:auto}\n"
    "#bar{position:absolute;left:0;right:330px;bottom:0;height:44px;display:flex;"
    "align-items:center;gap:8px;padding:0 8px;border-top:1px solid #ddd}\n"
    "#slider{flex:1}\n#tdcr-report{display:none}\n"
    "</style>\n</head>\n<body>\n"
    "<div id=\"main\"><canvas id=\"c\"></canvas></div>\n"
    "<div id=\"bar\"><button id=\"play\">play</button><input id=\"slider\" type=\"range\" "
    "min=\"0\" max=\"0\" value=\"0\"><span id=\"label\"></span>"
    "<button data-view=\"front\">front</button><button data-view=\"side\">side</button>"
    "<button data-view=\"top\">top</button><button data-view=\"iso\">iso</button>"
    "<label><input id=\"overlay\" type=\"checkbox\" checked>earlier steps</label></div>\n"
    "<div id=\"side\">\n";

tdcr_status draw_out_html(const tdcr_drawing* const* drs, int n, const tdcr_draw_opts* o, FILE* f) {
  draw_list leg = {0};
  double h = draw_legend(&leg, drs, n, o, 8.0, 320.0, HUGE_VAL, 0); /* the legend scrolls */
  if (leg.oom) {
    draw_list_release(&leg);
    return TDCR_ENOMEM;
  }
  fputs(HEAD, f);
  fprintf(f,
          "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"330\" height=\"%.0f\" "
          "font-family=\"sans-serif\">\n",
          h + 10.0);
  draw_svg_items(&leg, f);
  draw_list_release(&leg);
  fputs("</svg>\n</div>\n<pre id=\"tdcr-report\"></pre>\n<script>\nconst TDCR = {", f);
  fprintf(f, "\"view\":\"%s\",\"step\":%d,\"tendons\":%d,", tdcr_view_name(o->view), o->step,
          o->tendons);
  colours(f);
  fputs(",\"panels\":[", f);
  for (int i = 0; i < n; i++) {
    if (i) fputc(',', f);
    panel(f, drs[i], o);
  }
  fputs("]};\n</script>\n<script>\n", f);
  fputs(tdcr_viewer_js, f);
  fputs("</script>\n</body>\n</html>\n", f);
  return ferror(f) ? TDCR_EIO : TDCR_OK;
}
