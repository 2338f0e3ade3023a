/* The driver of examples/embedded/fpid.c in the tests (test_fpid.cpp): reads from the file named by
 * argv[1] the channel's settings "gp gi gd e_max de_max i_max step tau angular", then one error per
 * line, runs fpid_step on each and prints "u F_KP F_KI F_KD" per step with %a. */
#include <stdio.h>

#include "fpid.h"

int main(int argc, char **argv) {
  FILE *f = argc > 1 ? fopen(argv[1], "r") : NULL;
  double s[9], e;
  fpid_config config;
  fpid_channel ch;
  int i;
  if (f == NULL) {
    fprintf(stderr, "fpid_driver: cannot open the input file\n");
    return 3;
  }
  /* C99's %lf reads what strtod reads: hex floats included */
  for (i = 0; i < 9; ++i)
    if (fscanf(f, "%lf", &s[i]) != 1) {
      fprintf(stderr, "fpid_driver: bad settings\n");
      return 3;
    }
  config.gp = s[0];
  config.gi = s[1];
  config.gd = s[2];
  config.e_max = s[3];
  config.de_max = s[4];
  config.i_max = s[5];
  config.step = s[6];
  config.tau = s[7];
  config.angular = s[8] != 0.0;
  fpid_init(&ch, &config);
  while (fscanf(f, "%lf", &e) == 1) {
    const double u = fpid_step(&ch, e);
    printf("%a %a %a %a\n", u, ch.factors[0], ch.factors[1], ch.factors[2]);
  }
  return feof(f) ? 0 : 3;
}
