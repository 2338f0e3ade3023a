/* fpid.c: the F-PID channel of fpid.h. */
#include "fpid.h"

#include "kd.h"
#include "ki.h"
#include "kp.h"

#include <math.h>

#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

/* std::clamp(v, lo, hi): lo if v < lo, hi if hi < v, else v (a NaN stays NaN). */
static fpid_real fpid_clamp(fpid_real v, fpid_real lo, fpid_real hi) {
  return v < lo ? lo : (hi < v ? hi : v);
}

/* The difference of two errors on an angular channel, wrapped to [-pi, pi] as robot::wrap_angle
 * does: atan2(sin a, cos a) (libm; a linear channel calls none). */
static fpid_real fpid_difference(const fpid_channel *ch, fpid_real e) {
  fpid_real d = e - ch->previous;
#ifdef FPID_FLOAT
  if (ch->config.angular) d = atan2f(sinf(d), cosf(d));
#else
  if (ch->config.angular) d = atan2(sin(d), cos(d));
#endif
  return d;
}

void fpid_init(fpid_channel *ch, const fpid_config *config) {
  ch->config = *config;
  ch->alpha = config->tau / (config->tau + config->step);
  ch->first = 1;
  ch->previous = 0;
  ch->integral = 0;
  ch->derivative = 0;
  ch->factors[0] = ch->factors[1] = ch->factors[2] = 0;
}

fpid_real fpid_step(fpid_channel *ch, fpid_real e) {
  const fpid_config *c = &ch->config;
  const fpid_real one = 1;
  fpid_real r = 0;
  fpid_real in[2];
  int status = 0;
  ch->integral = fpid_clamp(ch->integral + c->step * e, -c->i_max, c->i_max);
  if (!ch->first) r = fpid_difference(ch, e) / c->step;
  ch->first = 0;
  ch->previous = e;
  ch->derivative = ch->alpha * ch->derivative + (one - ch->alpha) * r;
  /* the engines' inputs in their order: e, de (rules/paper/kp.ini) */
  in[0] = fpid_clamp(e / c->e_max, -one, one);
  in[1] = fpid_clamp(ch->derivative / c->de_max, -one, one);
  status |= kp_evaluate(in, &ch->factors[0]);
  status |= ki_evaluate(in, &ch->factors[1]);
  status |= kd_evaluate(in, &ch->factors[2]);
  if (status != 0) return ch->factors[0];  /* NaN */
  return ch->factors[0] * c->gp * e + ch->factors[1] * c->gi * ch->integral +
         ch->factors[2] * c->gd * ch->derivative;
}
