/* fpid_q15.c: the fixed-point F-PID channel of fpid_q15.h. */
#include "fpid_q15.h"

#include "kd.h"
#include "ki.h"
#include "kp.h"

/* v / 2^s rounded to nearest, ties up (s >= 1; >> of a negative value is arithmetic on the
 * compilers this targets, as in the generated code). */
static int64_t fpidq_shift(int64_t v, int s) {
  return (v + ((int64_t)1 << (s - 1))) >> s;
}

static int64_t fpidq_clamp(int64_t v, int64_t lo, int64_t hi) {
  return v < lo ? lo : (hi < v ? hi : v);
}

/* log2 of a scheduler's scale 2^F (its header's NAME_IN_SCALE / NAME_OUT_SCALE), F in 0..30. */
static int fpidq_log2(int64_t scale) {
  int f = 0;
  while (f < 30 && ((int64_t)1 << f) < scale) ++f;
  return f;
}

void fpidq_init(fpidq_channel *ch, const fpidq_config *config) {
  ch->config = *config;
  ch->first = 1;
  ch->previous = 0;
  ch->integral = 0;
  ch->derivative = 0;
  ch->in[0] = ch->in[1] = 0;
  ch->factors[0] = ch->factors[1] = ch->factors[2] = 0;
}

/* A normalised input t (Q16, |t| <= 1) in the schedulers' input format, real = q / 2^F. The three
 * schedulers share their inputs' ranges, hence their format (K_P's is used). */
static int16_t fpidq_input(int64_t t) {
  const int f = fpidq_log2((int64_t)KP_IN_SCALE(0));
  return (int16_t)(f > 16 ? t * ((int64_t)1 << (f - 16)) : (f == 16 ? t : fpidq_shift(t, 16 - f)));
}

/* round(round(F G) s): F with `frac` fraction bits, G and s in Q16; the result Q16. */
static int64_t fpidq_term(int16_t factor, int frac, int32_t gain, int64_t s) {
  const int64_t fg = frac > 0 ? fpidq_shift((int64_t)factor * gain, frac) : (int64_t)factor * gain;
  return fpidq_shift(fg * s, 16);
}

int fpidq_step(fpidq_channel *ch, int32_t e, int32_t *u) {
  const fpidq_config *c = &ch->config;
  const int64_t one = 65536;
  int64_t r = 0, sum;
  int status = 0;
  ch->integral = fpidq_clamp(ch->integral + fpidq_shift((int64_t)e * c->step, 15), -c->i_max, c->i_max);
  if (!ch->first) r = fpidq_clamp(fpidq_shift(((int64_t)e - ch->previous) * c->inv_step, 16), INT32_MIN, INT32_MAX);
  ch->first = 0;
  ch->previous = e;
  ch->derivative = (int32_t)fpidq_clamp(fpidq_shift((int64_t)c->alpha * ch->derivative + (int64_t)c->beta * r, 30),
                                        INT32_MIN, INT32_MAX);
  ch->in[0] = fpidq_input(fpidq_clamp(fpidq_shift((int64_t)e * c->inv_e_max, 16), -one, one));
  ch->in[1] = fpidq_input(fpidq_clamp(fpidq_shift((int64_t)ch->derivative * c->inv_de_max, 16), -one, one));
  status |= kp_evaluate(ch->in, &ch->factors[0]);
  status |= ki_evaluate(ch->in, &ch->factors[1]);
  status |= kd_evaluate(ch->in, &ch->factors[2]);
  if (status != 0) {
    *u = 0;
    return status;
  }
  sum = fpidq_term(ch->factors[0], fpidq_log2((int64_t)KP_OUT_SCALE(0)), c->gp, e) +
        fpidq_term(ch->factors[1], fpidq_log2((int64_t)KI_OUT_SCALE(0)), c->gi, fpidq_shift(ch->integral, 16)) +
        fpidq_term(ch->factors[2], fpidq_log2((int64_t)KD_OUT_SCALE(0)), c->gd, ch->derivative);
  *u = (int32_t)fpidq_clamp(sum, INT32_MIN, INT32_MAX);
  return 0;
}
