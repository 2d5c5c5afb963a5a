/*
 * phf_internal_verify.h -- phf_verify's coefficient bounds, for the tests
 * (not exported).
 */
#ifndef PHF_INTERNAL_VERIFY_H
#define PHF_INTERNAL_VERIFY_H

#include "phf/phf_verify.h"

/* The bounds the sign questions are asked with (src/phf_verify.c,
 * enclose): family 0 encloses A = N and B = sigma^2, 1 D and sigma^4, 2
 * the turn-rate lead and sigma^2 D of the UAV in slot (km).  out[0..3] =
 * a_lo, a_hi, b_lo, b_hi, so that a_lo <= A <= a_hi and b_lo <= B <= b_hi
 * coefficient by coefficient, for the exact polynomials of w and slot
 * (with room besides for the question's own lincomb). */
PHF_WARN_UNUSED phf_status phf_verify_enclosure(const phf_vec2 w[3], phf_vec2 slot, int family,
                                                phf_bpoly out[4]);

#endif /* PHF_INTERNAL_VERIFY_H */
