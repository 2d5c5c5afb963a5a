/* phf_internal_attr.h -- the compiler hints the core's files share (not
 * exported, not part of the API): one definition each, a no-op where the
 * compiler is not GCC or Clang.
 *
 * PHF_NOINLINE keeps a helper's frame out of its caller's where the
 * caller lies on a deep call chain (the 4 KiB stack budget,
 * doc/FOOTPRINT.md); PHF_ALWAYS_INLINE makes one piece of code serve
 * callers that each need it as lean as a copy of their own (the hot
 * loops of the certified screens). */
#ifndef PHF_INTERNAL_ATTR_H
#define PHF_INTERNAL_ATTR_H

#if defined(__GNUC__) || defined(__clang__)
#define PHF_NOINLINE __attribute__((noinline))
#define PHF_ALWAYS_INLINE __attribute__((always_inline)) inline
#else
#define PHF_NOINLINE
#define PHF_ALWAYS_INLINE inline
#endif

#endif /* PHF_INTERNAL_ATTR_H */
