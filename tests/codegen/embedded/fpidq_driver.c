/* The driver of examples/embedded/fpid_q15.c in the tests (test_fpid.cpp): reads from the file
 * named by argv[1] the channel's real settings "gp gi gd e_max de_max i_max step tau", then one
 * error per line (an integer, Q16), runs fpidq_step on each and prints per step
 * "status u E DE F_KP F_KI F_KD": u (Q16), E and DE in the schedulers' input format as integers,
 * the factors as real values (%a, KP_FROM_Q). */
#include <stdio.h>

#include "fpid_q15.h"
#include "kd.h"
#include "ki.h"
#include "kp.h"

int main(int argc, char **argv) {
  FILE *f = argc > 1 ? fopen(argv[1], "r") : NULL;
  double s[8];
  long e;
  int i;
  fpidq_channel ch;
  if (f == NULL) {
    fprintf(stderr, "fpidq_driver: cannot open the input file\n");
    return 3;
  }
  for (i = 0; i < 8; ++i)
    if (fscanf(f, "%lf", &s[i]) != 1) {  /* C99: hex floats too */
      fprintf(stderr, "fpidq_driver: bad settings\n");
      return 3;
    }
  {
    const fpidq_config config = FPIDQ_CONFIG(s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7]);
    fpidq_init(&ch, &config);
  }
  while (fscanf(f, "%ld", &e) == 1) {
    int32_t u;
    const int status = fpidq_step(&ch, (int32_t)e, &u);
    printf("%d %ld %d %d %a %a %a\n", status, (long)u, ch.in[0], ch.in[1], KP_FROM_Q(0, ch.factors[0]),
           KI_FROM_Q(0, ch.factors[1]), KD_FROM_Q(0, ch.factors[2]));
  }
  return feof(f) ? 0 : 3;
}
