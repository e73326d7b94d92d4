/* yaml_internal.h: helpers shared by the YAML readers of model/ and by
 * robot.c. Not part of the public API; no other module includes it.
 *
 * File order of the model's input side (each uses only the ones above it):
 *   library.c      version, tdcr_errf, clock, GSL handler switch
 *   lu.c, math3.c  the numeric kernel (tdcr_math.h)
 *   yaml_doc.c     the YAML tree (libyaml); file_path.c: tdcr_strdup, tdcr_path_resolve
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

/* A physical quantity's plausible range (plausible.c, docs/file-formats.md "Plausible
 * values"), its unit, and the factor from a likely wrong unit (slip: a value
 * outside the range that is inside it times slip is hinted to be in
 * slip_unit; 0: no hint). */
typedef tdcr_yquantity model_quantity;

/* the shared ones are public (tdcr_yaml.h) */
#define MODEL_Q_LENGTH tdcr_yq_length
#define MODEL_Q_FORCE tdcr_yq_force
#define MODEL_Q_LOAD_FORCE tdcr_yq_load_force
#define MODEL_Q_LOAD_MOMENT tdcr_yq_load_moment
#define MODEL_Q_GRAVITY tdcr_yq_gravity
#define MODEL_Q_MODULUS tdcr_yq_modulus /* Young's and shear moduli, Pa */

extern const model_quantity MODEL_Q_ROD_RADIUS;   /* backbone radii, m */
extern const model_quantity MODEL_Q_INNER_RADIUS; /* central tube's bore, m */
extern const model_quantity MODEL_Q_PITCH;        /* pitch and disk radii, m */
extern const model_quantity MODEL_Q_MASS;         /* per disk or mechanism, kg */
extern const model_quantity MODEL_Q_CLAMP;        /* lock clamp axial stiffness, N/m */
extern const model_quantity MODEL_Q_RIGIDITY;     /* lock torsion rigidity, N*m^2 */
extern const model_quantity MODEL_Q_MOMENT;       /* holding moment, N*m */
extern const model_quantity MODEL_Q_DISPLACEMENT; /* tendon displacement, m */
extern const model_quantity MODEL_Q_TENDON_EA;    /* tendon axial stiffness E*A, N */

/* A number at n inside q's range, else "PATH: X UNIT is outside the
 * plausible range [lo, hi] UNIT" (with a unit-slip hint) at n. */
tdcr_status model_physical(const tdcr_ynode* n, const model_quantity* q, double* out, char* err,
                           size_t err_sz);
/* The same for map.key (absent: an error when required, else TDCR_OK). */
tdcr_status model_ymap_physical(const tdcr_ynode* map, const char* key, int required,
                                const model_quantity* q, double* out, char* err, size_t err_sz);
/* A list of n_min..n_max such numbers (as tdcr_ynode_doubles). */
tdcr_status model_physicals(const tdcr_ynode* n, int n_min, int n_max, const model_quantity* q,
                            double* out, int* n_out, char* err, size_t err_sz);

#endif /* TDCR_YAML_INTERNAL_H */
