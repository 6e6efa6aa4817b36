/* lcg.h - POV-Ray's 32-bit linear congruential generator, written once.
 *
 * POV-Ray draws its noise hash, its jitter order, its wave sources and the
 * SDL's rand() streams from one recurrence: s = s * 1812433253 + 12345
 * (mod 2^32).  Tables use bits 16..30 of the new state; rand() uses the
 * whole state scaled to 0..1.  Every user in strahl calls these.
 */
#ifndef STRAHL_UTIL_LCG_H
#define STRAHL_UTIL_LCG_H

#include <stdint.h>

/* one step; returns the new state */
static inline uint32_t lcg_step(uint32_t *s)
{
	*s = *s * 1812433253u + 12345u;
	return *s;
}

/* one step; returns bits 16..30 of the new state (0..32767) */
static inline int lcg_rand15(uint32_t *s)
{
	return (int)((lcg_step(s) >> 16) & 0x7FFFu);
}

#endif
