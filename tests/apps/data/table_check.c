/* The compiled K_P table (`fuzzy compile`) as a C program would use it, checked against the exact
 * engine: `table_check points FILE` writes seeded points (CSV e,de), `table_check check FILE` reads
 * `fuzzy eval`'s output for them (e,de,kp) and fails when |table - exact| exceeds the certificate
 * written in the header. Built and run by tests/apps/compile_c_header.cmake. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "kp_table.h"

static unsigned long long state = 20161108ULL;
static double uniform(void) { /* [-1.1, 1.1]: a little outside the range, which clamps */
  state = state * 6364136223846793005ULL + 1442695040888963407ULL;
  return -1.1 + 2.2 * (double)(state >> 11) / 9007199254740992.0;
}

int main(int argc, char** argv) {
  FILE* f;
  if (argc != 3) return 2;
  if (strcmp(argv[1], "points") == 0) {
    int k;
    f = fopen(argv[2], "w");
    if (!f) return 2;
    fputs("e,de\n", f);
    for (k = 0; k < 20000; ++k) {
      double x = uniform(), y = uniform();
      fprintf(f, "%.17g,%.17g\n", x, y);
    }
    return fclose(f) == 0 ? 0 : 2;
  } else {
    char header[64];
    double x, y, z, worst = 0.0;
    long rows = 0;
    f = fopen(argv[2], "r");
    if (!f || !fgets(header, sizeof header, f)) return 2;
    while (fscanf(f, "%lf,%lf,%lf", &x, &y, &z) == 3) {
      double d = fabs(kp_table(x, y) - z);
      if (d > worst) worst = d;
      ++rows;
    }
    fclose(f);
    printf("rows %ld, max |table - exact| = %.6g, certified %.6g\n", rows, worst, KP_TABLE_CERTIFIED_ERROR);
    return rows == 20000 && worst <= KP_TABLE_CERTIFIED_ERROR && worst > 0.5 * KP_TABLE_CERTIFIED_ERROR ? 0 : 1;
  }
}
