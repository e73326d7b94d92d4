/* scene_note.c: `lockplan solve` does not check obstacles or a workspace
 * (only `lockplan path` and `plan` plan around them), so a sequence that has
 * a scene but steps without a path: says so on stderr instead of ignoring
 * the scene silently. Steps with a path: replay a path that was checked
 * when it was made. */
#include <stdio.h>

#include "cli_internal.h"
#include "tdcr_paths.h"
#include "tdcr_planner.h"
#include "tdcr_yaml.h"

void cli_note_unchecked_scene(const char* path, const tdcr_sequence* seq) {
  char err[256] = "";
  tdcr_input_limits lim;
  tdcr_yopts yo;
  tdcr_ydoc* doc = NULL;
  tdcr_scene* sc = NULL;
  cli_input_limits(&lim);
  tdcr_yopts_from_limits(&lim, &yo);
  if (path && tdcr_ydoc_load_opts(path, &yo, &doc, err, sizeof err) == TDCR_OK)
    tdcr_scene_parse(tdcr_ydoc_root(doc), &sc, err, sizeof err);
  tdcr_ydoc_destroy(doc);
  if (!sc) return; /* no scene (or one the sequence loader already judged) */
  int n_free = 0, first = -1;
  for (int k = 0; k < seq->n_step; k++) {
    if (seq->paths && seq->paths[k].n_point > 0) continue;
    if (first < 0) first = k;
    n_free++;
  }
  if ((sc->n_obstacle > 0 || sc->has_workspace) && n_free > 0)
    fprintf(stderr,
            "%s: note: %d obstacle%s%s not checked by solve: %d step%s (from steps[%d]) have "
            "no path: and are reached by straight interpolation; 'lockplan path' plans "
            "around the scene\n",
            path, sc->n_obstacle, sc->n_obstacle == 1 ? "" : "s",
            sc->has_workspace ? " and the workspace are" : " are", n_free, n_free == 1 ? "" : "s",
            first);
  tdcr_scene_destroy(sc);
}
