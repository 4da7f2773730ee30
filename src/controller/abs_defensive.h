/*
 * abs_defensive.h -- SQLite-style markers for defensive code that cannot be
 * reached (mk/coverage.mk). In every build NEVER(x) is (x) and ALWAYS(x) is
 * (x): the check stays and WP proves the code with it. In the coverage and
 * MC/DC builds (SKIDPROOF_COVERAGE) they are the constants 0 and 1, so the
 * impossible branch does not exist in the measured build and 100 % branch
 * and MC/DC coverage stay honest. Every use says why it cannot happen.
 */
#ifndef SKIDPROOF_ABS_DEFENSIVE_H
#define SKIDPROOF_ABS_DEFENSIVE_H

#ifdef SKIDPROOF_COVERAGE
/* sizeof keeps the operands "used" (no unused-variable warnings) without
 * evaluating them: no code and no branch of x exists in these builds */
#define NEVER(x) ((void)sizeof(x), 0)
#define ALWAYS(x) ((void)sizeof(x), 1)
#else
#define NEVER(x) (x)
#define ALWAYS(x) (x)
#endif

#endif /* SKIDPROOF_ABS_DEFENSIVE_H */
