/* yaml_internal.h: helpers shared by the YAML readers of model/ and by
 * robot.c. Not part of the public API; no other module includes it.
 *
 * File order of the model's input side (each uses only the ones above it):
 *   library.c      version, tdcr_errf, clock, GSL handler switch
 *   lu.c, math3.c  the numeric kernel (tdcr_math.h)
 *   yaml_doc.c     the YAML tree (libyaml), model_strdup
 *   yaml_read.c    typed readers of nodes
 *   robot.c        the robot's lifecycle and checks
 *   robot_io.c     robot files
 *   sequence_io.c  sequence files
 * The solver side (kinematics.c, statics.c, jacobian.c, newton.c, solve.c,
 * linearize.c, data.c) is documented in model_internal.h. */
#ifndef TDCR_YAML_INTERNAL_H
#define TDCR_YAML_INTERNAL_H

#include <stdarg.h>
#include <stddef.h>

#include "tdcr_model.h"
#include "tdcr_math.h"
#include "tdcr_yaml.h"

/* Copy of s (malloc), or NULL if s is NULL or memory ran out. */
char* model_strdup(const char* s);

#define MODEL_PI 3.14159265358979323846
#define MODEL_DISK_MARGIN 1.5e-3 /* default disk radius beyond the outermost hole, m */
#define MODEL_G0 9.80665         /* standard gravity, m/s^2: grams of hanging weight to N */

/* Read map.key with tdcr_ynode_double / tdcr_ynode_int. An absent key is
 * an error when required, else TDCR_OK with *out untouched. Nullable: range. */
tdcr_status model_ymap_double(const tdcr_ynode* map, const char* key, int required,
                              const tdcr_yrange* range, double* out, char* err, size_t err_sz);
tdcr_status model_ymap_int(const tdcr_ynode* map, const char* key, int required, int lo, int hi,
                           int* out, char* err, size_t err_sz);

/* Exactly one (or, when !required, at most one) of keys a and b in map.
 * *na and *nb get the values (NULL when absent). Both present: error at b;
 * neither (required): "PATH: missing key 'a' (or 'b')" at map. */
tdcr_status model_ymap_one_of(const tdcr_ynode* map, const char* a, const char* b, int required,
                              const tdcr_ynode** na, const tdcr_ynode** nb, char* err,
                              size_t err_sz);

/* Value of map.key, which must be a mapping with only the keys in allowed
 * (NULL-terminated). An absent key is an error when required, else TDCR_OK
 * with *out = NULL. */
tdcr_status model_ymap_sub(const tdcr_ynode* map, const char* key, int required,
                           const char* const* allowed, const tdcr_ynode** out, char* err,
                           size_t err_sz);

#endif /* TDCR_YAML_INTERNAL_H */
