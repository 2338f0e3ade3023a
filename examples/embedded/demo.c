/* demo.c: the F-PID of fpid.h on a host, closing the speed loop of a first-order motor model
 * T_m dw/dt = K u - w (explicit Euler at the control period), with a step of the speed reference.
 * Prints every 100th step: t, the reference, the speed, the command and the three gain factors. */
#include <stdio.h>

#include "fpid.h"

int main(void) {
  const fpid_config config = {
      /* gp, gi, gd */ 4, 8, (fpid_real)0.02,
      /* e_max, de_max, i_max */ 1, 20, (fpid_real)0.5,
      /* step, tau */ (fpid_real)0.001, (fpid_real)0.005,
      /* angular */ 0};
  const fpid_real t_motor = (fpid_real)0.2, gain = 1, reference = 1;
  fpid_channel ch;
  fpid_real w = 0;
  int k;
  fpid_init(&ch, &config);
  printf("%6s %9s %9s %9s %6s %6s %6s\n", "t", "ref", "w", "u", "F_KP", "F_KI", "F_KD");
  for (k = 0; k <= 2000; ++k) {
    const fpid_real u = fpid_step(&ch, reference - w);
    if (k % 100 == 0)
      printf("%6.3f %9.5f %9.5f %9.4f %6.4f %6.4f %6.4f\n", (double)k * (double)config.step,
             (double)reference, (double)w, (double)u, (double)ch.factors[0], (double)ch.factors[1],
             (double)ch.factors[2]);
    w += config.step * (gain * u - w) / t_motor;
  }
  return 0;
}
