/*
 * phf_verify_enclosure.c -- host test tool: prints the coefficient bounds
 * phf_verify asks its sign questions with (src/phf_internal_verify.h), for
 * tests/python/test_verify_enclosure.py to hold against exact rational
 * polynomials.
 *
 *   phf_verify_enclosure w0x w0y w1x w1y w2x w2y x y
 *
 * (w sqrt(km), the slot km; any strtod syntax, hex floats included).
 * Output, per family 0..2 (N and sigma^2; D and sigma^4; the turn-rate
 * lead and sigma^2 D): "family F", then lines "NAME DEGREE C0 C1 ..." for
 * a_lo, a_hi, b_lo, b_hi, the coefficients as hex floats.  Exit status 0,
 * 2 on a malformed command line, 3 when the library refuses the input.
 */
#include <stdio.h>
#include <stdlib.h>
#include "phf/phf.h"
#include "../../src/phf_internal_verify.h"

int main(int argc, char **argv)
{
    static const char *names[4] = { "a_lo", "a_hi", "b_lo", "b_hi" };
    double v[8];
    phf_vec2 w[3], slot;
    int i, f, k;
    if (argc != 9) {
        fprintf(stderr, "usage: %s w0x w0y w1x w1y w2x w2y x y\n", argv[0]);
        return 2;
    }
    for (i = 0; i < 8; ++i) {
        char *end;
        v[i] = strtod(argv[i + 1], &end);
        if (end == argv[i + 1] || *end) return 2;
    }
    for (i = 0; i < 3; ++i) w[i] = phf_v2(v[2 * i], v[2 * i + 1]);
    slot = phf_v2(v[6], v[7]);
    for (f = 0; f < 3; ++f) {
        phf_bpoly out[4];
        if (phf_verify_enclosure(w, slot, f, out) != PHF_OK) return 3;
        printf("family %d\n", f);
        for (k = 0; k < 4; ++k) {
            printf("%s %d", names[k], out[k].degree);
            for (i = 0; i <= out[k].degree; ++i) printf(" %a", out[k].c[i]);
            printf("\n");
        }
    }
    return 0;
}
