/* demo_q15.c: the fixed-point F-PID of fpid_q15.h closing the loop of demo.c's motor model (the
 * model in double on the host; the controller in integers). Prints every 100th step: t, the
 * speed, the command and the three gain factors (converted back to real values for printing). */
#include <stdio.h>

#include "fpid_q15.h"
#include "kd.h"
#include "ki.h"
#include "kp.h"

int main(void) {
  static const fpidq_config config = FPIDQ_CONFIG(4, 8, 0.02, 1, 20, 0.5, 0.001, 0.005);
  const double step = 0.001, t_motor = 0.2, gain = 1, reference = 1;
  fpidq_channel ch;
  double w = 0;
  int k;
  fpidq_init(&ch, &config);
  printf("%6s %9s %9s %9s %6s %6s %6s\n", "t", "ref", "w", "u", "F_KP", "F_KI", "F_KD");
  for (k = 0; k <= 2000; ++k) {
    int32_t u;
    double uf;
    fpidq_step(&ch, FPIDQ_Q16(reference - w), &u);
    uf = (double)u / 65536.0;
    if (k % 100 == 0)
      printf("%6.3f %9.5f %9.5f %9.4f %6.4f %6.4f %6.4f\n", (double)k * step, reference, w, uf,
             KP_FROM_Q(0, ch.factors[0]), KI_FROM_Q(0, ch.factors[1]), KD_FROM_Q(0, ch.factors[2]));
    w += step * (gain * uf - w) / t_motor;
  }
  return 0;
}
