/* solve_sequence.c: load a sequence file (its loader loads the robot it
 * names, in the one parse), solve every step and print the tip position
 * after each one. Public headers only.
 *
 *   ./build/release/example_solve_sequence configs/sequences/case1.yaml
 */
#include <stdio.h>

#include "tdcr_model.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s SEQUENCE.yaml\n", argv[0]);
    return 2;
  }
  tdcr_gsl_error_handler_off(); /* the library reports errors by status */
  char err[1024];
  tdcr_sequence* seq = tdcr_sequence_load(argv[1], NULL, err, sizeof err);
  if (!seq) {
    fprintf(stderr, "%s\n", err);
    return 2;
  }
  const tdcr_robot* r = seq->robot; /* owned by the sequence */
  tdcr_data* d = tdcr_data_create(r);
  int rc = d ? 0 : 2;
  if (!d) fprintf(stderr, "lockplan: out of memory\n");
  for (int i = 0; d && i < seq->n_step; i++) {
    if (tdcr_solve_step(r, d, &seq->step[i]) != TDCR_OK) {
      printf("step %d: not converged (%s)\n", i + 1, d->errmsg);
      rc = 1;
      break;
    }
    const double* tip = d->pos + 3 * r->n_disk;
    printf("step %d: tip [%+.5f %+.5f %+.5f] m, %d locked portion(s), %d iterations\n", i + 1,
           tip[0], tip[1], tip[2], d->n_portion, d->iterations);
  }
  tdcr_data_destroy(d);
  tdcr_sequence_destroy(seq);
  return rc;
}
