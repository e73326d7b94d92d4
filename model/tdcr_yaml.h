/* tdcr_yaml.h: the read-only YAML tree of the project's input files
 * (robots, sequences, goals, sweeps, scenes), so that other modules and
 * programs read YAML with FILE:LINE:COL messages without calling libyaml.
 * Part of the model library (lockplan::model); tdcr_model.h does not
 * include it, because a program that only solves needs none of it.
 */
#ifndef TDCR_YAML_H
#define TDCR_YAML_H

#include <stddef.h>

#include "tdcr_model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------- YAML documents */

/* A small read-only YAML tree for the project's input files (robots,
 * sequences, goals), so that other modules read YAML without calling libyaml.
 * Every node keeps its 1-based line:column and its key path, e.g.
 * "robot.tendons.angles_deg[2]" (sequence items are counted from 0, as
 * every index in a report: steps[0] is the first step). Mapping keys are unique scalars;
 * anchors, aliases and tags are rejected. A document is one tree; nodes
 * belong to it and are valid until tdcr_ydoc_destroy.
 *
 * Errors are written to err as "FILE:LINE:COL: PATH: message", e.g.
 *   configs/robots/x.yaml:4:12: robot.youngs_modulus: expected a finite
 *   number, got "abc"
 * Statuses: TDCR_EPARSE for a malformed file (syntax, duplicate key, alias,
 * unknown or missing key, wrong type or list length), TDCR_EINVAL for a
 * well-formed value that is not allowed (out of range, not finite),
 * TDCR_EIO (file cannot be read), TDCR_ENOMEM. err is always nullable
 * (nothing is written when err is NULL or err_sz is 0). */

typedef struct tdcr_ydoc tdcr_ydoc;
typedef struct tdcr_ynode tdcr_ynode;

typedef enum tdcr_ykind {
  TDCR_YSCALAR = 1, /* text (numbers, booleans, null and strings alike) */
  TDCR_YSEQUENCE,   /* list of items */
  TDCR_YMAPPING     /* key: value pairs, in file order */
} tdcr_ykind;

/* Parse a file holding exactly one YAML document. On success *doc is a new
 * document owned by the caller (tdcr_ydoc_destroy); on failure *doc is NULL.
 * An empty file is an error. Returns TDCR_OK, TDCR_EIO, TDCR_EPARSE or
 * TDCR_ENOMEM. */
tdcr_status tdcr_ydoc_load(const char* path, tdcr_ydoc** doc, char* err, size_t err_sz);

/* Same, from a NUL-terminated string; name is used as FILE in messages.
 * Nullable: name ("<string>"). */
tdcr_status tdcr_ydoc_load_string(const char* yaml, const char* name, tdcr_ydoc** doc, char* err,
                                  size_t err_sz);

/* ------------------------------------------------ limits while reading */

/* Limits enforced while a document is read (docs/limits.md), so that no
 * input costs more than a bounded time and memory to be refused: a list
 * is stopped at its first item past its limit, with that item's
 * FILE:LINE:COL and key path; the tree (nodes, key paths, scalars) and the
 * bytes read have a budget; reading stops at a deadline. */
typedef struct tdcr_ylimit {
  const char* path;  /* key path of a list, "[]" for any index: "steps[].loads" */
  long max;          /* most items */
  const char* what;  /* the items, for messages: "steps" */
  const char* raise; /* what raises it, for messages ("--max-steps"; NULL: fixed) */
} tdcr_ylimit;

#define TDCR_YDOC_MAX_LIMITS 24
#define TDCR_YDOC_MAX_KEYS 1024 /* keys of one mapping (the duplicate check is quadratic) */

typedef struct tdcr_yopts {
  tdcr_ylimit limit[TDCR_YDOC_MAX_LIMITS];
  int n_limit;
  double max_bytes;       /* budget of the file read and of its tree, bytes (> 0) */
  const char* bytes_what; /* what raises it (NULL: fixed) */
  double deadline;        /* tdcr_clock_s() by which reading ends; 0: none */
  const char* time_what;  /* what set the deadline, for messages ("--time-limit 5") */
} tdcr_yopts;

/* The limits of every file kind of the project (sequences, goals, scenes,
 * measurements, sweeps, studies, robots) from lim (NULL:
 * tdcr_input_limits_default), into o. */
void tdcr_yopts_from_limits(const tdcr_input_limits* lim, tdcr_yopts* o);

/* tdcr_ydoc_load and tdcr_ydoc_load_string with these limits (NULL:
 * tdcr_yopts_from_limits(NULL)); the plain loaders use the defaults.
 * Beyond a limit: TDCR_EINVAL, "FILE:LINE:COL: PATH: more than N WHAT
 * (the limit; RAISE raises it)". */
tdcr_status tdcr_ydoc_load_opts(const char* path, const tdcr_yopts* o, tdcr_ydoc** doc, char* err,
                                size_t err_sz);
tdcr_status tdcr_ydoc_load_string_opts(const char* yaml, const char* name, const tdcr_yopts* o,
                                       tdcr_ydoc** doc, char* err, size_t err_sz);

/* Nullable: doc. */
void tdcr_ydoc_destroy(tdcr_ydoc* doc);

/* Root node (never NULL for a loaded document) and file name of messages. */
const tdcr_ynode* tdcr_ydoc_root(const tdcr_ydoc* doc);
const char* tdcr_ydoc_name(const tdcr_ydoc* doc);

/* Node accessors. Line and column are 1-based (for a block mapping, the
 * position of its first key). path is "" for the root. text is the scalar's
 * text, NULL for a list or mapping. size is the number of items or pairs
 * (0 for a scalar). item(i), i in 0..size-1, is the i-th list item or the
 * i-th mapping value; key(i) is the i-th mapping key (a scalar). Out of
 * range or wrong kind gives NULL. */
tdcr_ykind tdcr_ynode_kind(const tdcr_ynode* n);
int tdcr_ynode_line(const tdcr_ynode* n);
int tdcr_ynode_col(const tdcr_ynode* n);
const char* tdcr_ynode_path(const tdcr_ynode* n);
const char* tdcr_ynode_text(const tdcr_ynode* n);
int tdcr_ynode_size(const tdcr_ynode* n);
const tdcr_ynode* tdcr_ynode_item(const tdcr_ynode* n, int i);
const tdcr_ynode* tdcr_ynode_key(const tdcr_ynode* n, int i);

/* Value of key in mapping map, or NULL if absent or map is not a mapping. */
const tdcr_ynode* tdcr_ynode_get(const tdcr_ynode* map, const char* key);

/* 1 if n is a plain null scalar ("", "~", "null", "Null", "NULL"). */
int tdcr_ynode_is_null(const tdcr_ynode* n);

/* 1 if n is a scalar written quoted or as a block ("1.5", '1.5', |), which
 * makes it a string: readers of numbers and booleans reject it. */
int tdcr_ynode_quoted(const tdcr_ynode* n);

/* Write "FILE:LINE:COL: " and the printf-style message for node n into err
 * and return s (so a failure is one line). The key path is not added. */
#if defined(__GNUC__)
__attribute__((format(printf, 5, 6)))
#endif
tdcr_status
tdcr_ynode_error(const tdcr_ynode* n, tdcr_status s, char* err, size_t err_sz, const char* fmt,
                 ...);

/* Typed readers. Each checks the node and writes *out only on success;
 * errors name the node's path. Numbers, booleans and null must be plain
 * (unquoted) scalars, following the YAML 1.2 core schema: a number is
 * decimal ("-1", "2.5e-3"; .inf and .nan are numbers but not finite),
 * a boolean is true/false (True, TRUE, False, FALSE). */

/* Optional range of a double: lo <= x <= hi, with -HUGE_VAL / HUGE_VAL for
 * no bound and the TDCR_YOPEN_* bits for strict bounds. */
typedef struct tdcr_yrange {
  double lo, hi;
  int open;
} tdcr_yrange;
#define TDCR_YOPEN_LO 1 /* lo < x */
#define TDCR_YOPEN_HI 2 /* x < hi */

/* A finite number, in range when range is non-NULL. Nullable: range. */
tdcr_status tdcr_ynode_double(const tdcr_ynode* n, const tdcr_yrange* range, double* out, char* err,
                              size_t err_sz);

/* A decimal integer in lo..hi (inclusive; INT_MIN/INT_MAX for none). */
tdcr_status tdcr_ynode_int(const tdcr_ynode* n, int lo, int hi, int* out, char* err, size_t err_sz);

/* A boolean: *out = 1 or 0. */
tdcr_status tdcr_ynode_bool(const tdcr_ynode* n, int* out, char* err, size_t err_sz);

/* A non-null scalar; *out points into the document (valid until it is
 * destroyed). */
tdcr_status tdcr_ynode_string(const tdcr_ynode* n, const char** out, char* err, size_t err_sz);

/* A list of min_count..max_count finite numbers (min_count == max_count
 * for an exact length), each in range when range is non-NULL. out holds
 * max_count values; *n_out gets the count. Nullable: range, n_out. */
tdcr_status tdcr_ynode_doubles(const tdcr_ynode* n, int min_count, int max_count,
                               const tdcr_yrange* range, double* out, int* n_out, char* err,
                               size_t err_sz);

/* A list of min_count..max_count integers in lo..hi. Nullable: n_out. */
tdcr_status tdcr_ynode_ints(const tdcr_ynode* n, int min_count, int max_count, int lo, int hi,
                            int* out, int* n_out, char* err, size_t err_sz);

/* TDCR_OK if n has the given kind, else TDCR_EPARSE
 * ("robot: expected a mapping, got a list"). */
tdcr_status tdcr_ynode_expect(const tdcr_ynode* n, tdcr_ykind kind, char* err, size_t err_sz);

/* Check that mapping map (of any kind: a non-mapping is an error) has only
 * keys from allowed, a NULL-terminated list. TDCR_EPARSE at the first other
 * key: "unknown key 'foo' in robot.tendons (allowed: pitch_radius, ...)",
 * followed by "; did you mean 'length'?" when an allowed key is near the
 * unknown one (tdcr_nearest_word: "lenght", "tensions"). */
tdcr_status tdcr_ymap_check_keys(const tdcr_ynode* map, const char* const* allowed, char* err,
                                 size_t err_sz);

/* The error for a required key absent from mapping map, at the mapping's
 * position: "robot: missing key 'length'". Returns TDCR_EPARSE. */
tdcr_status tdcr_ymap_missing(const tdcr_ynode* map, const char* key, char* err, size_t err_sz);

/* A physical quantity's plausible range (model/plausible.c, docs/file-formats.md
 * "Plausible values"), its unit, and the factor from a likely wrong unit
 * (slip: a value outside the range that is inside it times slip is hinted
 * to be in slip_unit; 0: no hint). */
typedef struct tdcr_yquantity {
  tdcr_yrange range;
  const char* unit;
  double slip;
  const char* slip_unit;
} tdcr_yquantity;

/* The robot files' quantities that other files share. */
extern const tdcr_yquantity tdcr_yq_length;      /* a robot's length, m */
extern const tdcr_yquantity tdcr_yq_force;       /* tensions and pretension, N */
extern const tdcr_yquantity tdcr_yq_load_force;  /* each component of an external force, N */
extern const tdcr_yquantity tdcr_yq_load_moment; /* each component of an external moment, N*m */
extern const tdcr_yquantity tdcr_yq_gravity;     /* each component, m/s^2 */
/* and the quantities of goals, studies, scenes and measurements, so that
 * every file kind checks a key against the same range */
extern const tdcr_yquantity tdcr_yq_position;      /* a point of the workspace, each
                                                      coordinate, m */
extern const tdcr_yquantity tdcr_yq_tolerance;     /* a target's position tolerance, m */
extern const tdcr_yquantity tdcr_yq_tolerance_deg; /* a target's angle tolerance, deg */
extern const tdcr_yquantity tdcr_yq_force_g;       /* a tension in grams of hanging weight */
extern const tdcr_yquantity tdcr_yq_time;          /* a time limit, s */
extern const tdcr_yquantity tdcr_yq_modulus;       /* Young's and shear moduli, Pa */

/* A number at n inside q's range, else TDCR_EINVAL with "FILE:LINE:COL:
 * PATH: X UNIT is outside the plausible range [lo, hi] UNIT" (and "; it
 * looks like a value in mm: Y m?" when it does). */
tdcr_status tdcr_ynode_quantity(const tdcr_ynode* n, const tdcr_yquantity* q, double* out,
                                char* err, size_t err_sz);
/* A list of n_min..n_max such numbers (as tdcr_ynode_doubles). Nullable: n_out. */
tdcr_status tdcr_ynode_quantities(const tdcr_ynode* n, int n_min, int n_max,
                                  const tdcr_yquantity* q, double* out, int* n_out, char* err,
                                  size_t err_sz);

/* The steps of a `steps:` list node, exactly as a sequence file's (lock,
 * tension or tension_g, loads; tension paths are not accepted), checked
 * against r, with gravity (m/s^2, base frame) copied into every step. At
 * most max_step steps into out; *n_out gets the count. Errors are
 * "FILE:LINE:COL: message" (TDCR_EPARSE or TDCR_EINVAL). */
tdcr_status tdcr_steps_read(const tdcr_ynode* steps, const tdcr_robot* r, const double gravity[3],
                            tdcr_step* out, int max_step, int* n_out, char* err, size_t err_sz);

/* A robot from a mapping node holding what a robot file holds (robot:,
 * name, description), e.g. the inline `robot:` of a request document
 * (lockplan serve); name is FILE in the messages that have no node.
 * Returns a new robot, or NULL with "FILE:LINE:COL: message" in err.
 * Nullable: name, err. */
tdcr_robot* tdcr_robot_from_ynode(const tdcr_ynode* root, const char* name, char* err,
                                  size_t err_sz);

/* A malloc'd copy of s (NULL on no memory). */
char* tdcr_strdup(const char* s);

/* The file rel names as seen from the directory of the file base: rel
 * itself when it is absolute or base is NULL or has no directory; malloc'd
 * (NULL on no memory). How every input file resolves the files it names. */
char* tdcr_path_resolve(const char* base, const char* rel);

#ifdef __cplusplus
}
#endif

#endif /* TDCR_YAML_H */
