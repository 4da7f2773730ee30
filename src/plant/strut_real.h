/*
 * strut_real.h -- ACSL only, read by the typed+real proof module alone
 * (PLANT_PROOF_REAL, see friction_real.h for why such models are guarded).
 * Real-valued models of the two pow-free stages of strut.c's gas spring and
 * their monotonicity (PR-04): the compression ratio L/(L - min(d, d_max))
 * rises with the stroke d, and count * max(0, scale (p - 1)) rises with the
 * pow value p. Between them sits libm pow(ratio, n); that it is
 * non-decreasing in the ratio is an assumption (Frama-C's pow contract
 * gives a finite result, no order), checked numerically by
 * test_PR_04_pow_monotone_assumption (tests/unit/test_plant_components.c).
 */
#ifndef SKIDPROOF_STRUT_REAL_H
#define SKIDPROOF_STRUT_REAL_H

#include "friction_real.h" /* pr_quot, pr_mul and their lemmas */

/*@
  axiomatic PlantRealStrutRatio {
    logic real pr_gas_stroke(real d, real dmax) = d < dmax ? d : dmax;
    logic real pr_gas_ratio(real d, real len, real dmax) = pr_quot(len, len - pr_gas_stroke(d, dmax));
    lemma pr_gas_stroke_mono: \forall real d1, d2, dmax; d1 <= d2 ==>
      pr_gas_stroke(d1, dmax) <= pr_gas_stroke(d2, dmax) <= dmax;
    lemma pr_gas_den_mono: \forall real d1, d2, len, dmax; 0.0 < dmax < len && d1 <= d2 ==>
      0.0 < len - pr_gas_stroke(d2, dmax) <= len - pr_gas_stroke(d1, dmax);
    lemma pr_gas_ratio_mono: \forall real d1, d2, len, dmax; 0.0 < dmax < len && d1 <= d2 ==>
      pr_gas_ratio(d1, len, dmax) <= pr_gas_ratio(d2, len, dmax);
  }
  axiomatic PlantRealStrutSpring {
    logic real pr_pos(real x) = x > 0.0 ? x : 0.0;
    logic real pr_spring_of_pow(real p, real count, real scale) =
      pr_mul(count, pr_pos(pr_mul(scale, p - 1.0)));
    lemma pr_pos_mono: \forall real x, y; x <= y ==> pr_pos(x) <= pr_pos(y);
    lemma pr_pos_nonneg: \forall real x; 0.0 <= pr_pos(x);
    lemma pr_spring_of_pow_mono: \forall real p1, p2, count, scale;
      0.0 <= count && 0.0 <= scale && p1 <= p2 ==>
      pr_spring_of_pow(p1, count, scale) <= pr_spring_of_pow(p2, count, scale);
  }
*/

#endif /* SKIDPROOF_STRUT_REAL_H */
