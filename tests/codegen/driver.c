/* A generic driver of one generated engine (tests/codegen/codegen_harness.hpp builds it):
 * reads rows of CG_INPUTS numbers (C99 strtod syntax: hex floats, nan, inf) from the file named
 * by argv[1] or standard input, evaluates each row with NAME_evaluate (in order, through one state
 * for an engine with lock_previous) and prints "status out_0 ... out_m-1" per row, the outputs
 * with %a.
 *
 * Macros (-D): CG_NAME the generated name (kp), CG_UPPER its upper-case (KP), CG_T the scalar type
 * (default double), CG_STATEFUL 1 for NAME_evaluate(NAME_state *, ...), CG_FROM_DOUBLE(x) and
 * CG_TO_DOUBLE(y) the conversions of a fixed-point type (default: casts).
 *
 * With -DCG_TIME=1 it times instead (scripts/codegen_matrix.py): it reads every row first, then
 * evaluates them over and over for at least a fifth of a second of processor time and prints
 * "ns_per_call X", the processor time per NAME_evaluate call. */
#include <stdio.h>
#include <stdlib.h>
#if CG_TIME
#include <time.h>
#endif

#define CG_CAT2(a, b) a##b
#define CG_CAT(a, b) CG_CAT2(a, b)
#define CG_STR2(x) #x
#define CG_STR(x) CG_STR2(x)

#include CG_STR(CG_NAME.h)

#ifndef CG_T
#define CG_T double
#endif
#ifndef CG_STATEFUL
#define CG_STATEFUL 0
#endif
#ifndef CG_FROM_DOUBLE
#define CG_FROM_DOUBLE(x) ((CG_T)(x))
#endif
#ifndef CG_TO_DOUBLE
#define CG_TO_DOUBLE(y) ((double)(y))
#endif

#define CG_INPUTS CG_CAT(CG_UPPER, _INPUTS)
#define CG_OUTPUTS CG_CAT(CG_UPPER, _OUTPUTS)

static int read_number(FILE *f, double *v) {
  char word[128];
  char *end;
  if (fscanf(f, "%127s", word) != 1) return 0;
  *v = strtod(word, &end);
  return *end == '\0';
}

#if CG_TIME
static volatile double cg_sink;  /* keeps the calls' results alive */

static int time_rows(FILE *f) {
  size_t n = 0, cap = 1024, r, i, o, calls = 0;
  CG_T *rows = (CG_T *)malloc(cap * CG_INPUTS * sizeof(CG_T));
  CG_T out[CG_OUTPUTS];
  double v, acc = 0.0;
  clock_t start, elapsed;
#if CG_STATEFUL
  CG_CAT(CG_NAME, _state) state;
  CG_CAT(CG_NAME, _init)(&state);
#endif
  if (rows == NULL) return 3;
  for (;;) {
    if (n == cap) {
      CG_T *grown = (CG_T *)realloc(rows, 2 * cap * CG_INPUTS * sizeof(CG_T));
      if (grown == NULL) return 3;
      rows = grown;
      cap *= 2;
    }
    for (i = 0; i < CG_INPUTS; ++i) {
      if (!read_number(f, &v)) break;
      rows[n * CG_INPUTS + i] = CG_FROM_DOUBLE(v);
    }
    if (i < CG_INPUTS) break;
    ++n;
  }
  if (n == 0) return 3;
  start = clock();
  do {
    for (r = 0; r < n; ++r) {
#if CG_STATEFUL
      CG_CAT(CG_NAME, _evaluate)(&state, rows + r * CG_INPUTS, out);
#else
      CG_CAT(CG_NAME, _evaluate)(rows + r * CG_INPUTS, out);
#endif
      for (o = 0; o < CG_OUTPUTS; ++o) acc += CG_TO_DOUBLE(out[o]);
    }
    calls += n;
    elapsed = clock() - start;
  } while ((double)elapsed < 0.2 * (double)CLOCKS_PER_SEC);
  cg_sink = acc;
  printf("ns_per_call %.3f\n", 1e9 * (double)elapsed / (double)CLOCKS_PER_SEC / (double)calls);
  free(rows);
  return 0;
}
#endif

int main(int argc, char **argv) {
  FILE *f = argc > 1 ? fopen(argv[1], "r") : stdin;
  CG_T in[CG_INPUTS], out[CG_OUTPUTS];
  size_t i, o;
#if CG_STATEFUL
  CG_CAT(CG_NAME, _state) state;
  CG_CAT(CG_NAME, _init)(&state);
#endif
  if (f == NULL) {
    fprintf(stderr, "driver: cannot open %s\n", argv[1]);
    return 3;
  }
#if CG_TIME
  return time_rows(f);
#endif
  for (;;) {
    int status;
    double v;
    for (i = 0; i < CG_INPUTS; ++i) {
      if (!read_number(f, &v)) {
        if (i == 0 && feof(f)) return 0;
        fprintf(stderr, "driver: bad or missing number in row\n");
        return 3;
      }
      in[i] = CG_FROM_DOUBLE(v);
    }
#if CG_STATEFUL
    status = CG_CAT(CG_NAME, _evaluate)(&state, in, out);
#else
    status = CG_CAT(CG_NAME, _evaluate)(in, out);
#endif
    printf("%d", status);
    for (o = 0; o < CG_OUTPUTS; ++o) printf(" %a", CG_TO_DOUBLE(out[o]));
    printf("\n");
  }
}
