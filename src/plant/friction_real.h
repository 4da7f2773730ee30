/*
 * friction_real.h -- ACSL only, read by the typed+real proof module alone
 * (plant-real defines PLANT_PROOF_REAL; nothing here is compiled, and
 * plant-ieee, Eva and E-ACSL never see it). A real-valued model of
 * friction.c's mu_shape and the lemmas that it rises up to the peak slip
 * and falls after it (PR-01, docs/proofs.md "mu shape").
 *
 * Why a separate, guarded model: friction.h's PR_01_mu_shape_model states
 * that mu_shape returns exactly this real formula. That holds when doubles
 * are reals (typed+real) and is false under IEEE rounding, so no module
 * that reasons about IEEE doubles may take it as a hypothesis.
 *
 * Proof structure: cvc5 1.0.3 and cvc4 1.8 (no complete non-linear real
 * arithmetic) fail on "2u/(1+u^2) is monotone" in one step and on quotient
 * comparisons whose numerators and denominators are polynomials. Every
 * lemma below is one small step: the non-linear pieces are named logic
 * functions (pr_sq, pr_quot, pr_mul, pr_clamp) so that the provers
 * instantiate generic facts about them on atomic arguments, and
 * 2u/(1+u^2) = 1 - (1-u)^2/(1+u^2) turns the rising piece into a quotient
 * with a falling, non-negative numerator over a rising denominator.
 * Every lemma sits in an axiomatic block with a logic function of its own:
 * WP adds lemmas of symbol-free blocks (and top-level lemmas) to every goal
 * of the module, these only to goals that use their symbols. There are no
 * axioms: the blocks only define functions and prove lemmas.
 */
#ifndef SKIDPROOF_FRICTION_REAL_H
#define SKIDPROOF_FRICTION_REAL_H

/*@
  axiomatic PlantRealSquare {
    logic real pr_sq(real x) = x * x;
    lemma pr_sq_nonneg: \forall real x; 0.0 <= pr_sq(x);
    lemma pr_sq_mono: \forall real x, y; 0.0 <= x <= y ==> pr_sq(x) <= pr_sq(y);
  }
  axiomatic PlantRealQuotient {
    logic real pr_quot(real n, real d) = n / d;
    lemma pr_quot_num_mono: \forall real n1, n2, d; 0.0 < d && n1 <= n2 ==> pr_quot(n1, d) <= pr_quot(n2, d);
    lemma pr_quot_unit: \forall real n, d; 0.0 <= n <= d && 0.0 < d ==> 0.0 <= pr_quot(n, d) <= 1.0;
    lemma pr_quot_le: \forall real n1, n2, d1, d2; 0.0 <= n1 <= n2 && 0.0 < d2 <= d1 ==>
      pr_quot(n1, d1) <= pr_quot(n2, d2);
  }
  axiomatic PlantRealProduct {
    logic real pr_mul(real x, real y) = x * y;
    lemma pr_mul_nonneg: \forall real x, y; 0.0 <= x && 0.0 <= y ==> 0.0 <= pr_mul(x, y);
    lemma pr_mul_mono: \forall real c, x, y; 0.0 <= c && x <= y ==> pr_mul(c, x) <= pr_mul(c, y);
  }
  axiomatic PlantRealClamp {
    logic real pr_clamp(real v, real lo, real hi) = v < lo ? lo : (v > hi ? hi : v);
    lemma pr_clamp_mono: \forall real v1, v2, lo, hi; lo <= hi && v1 <= v2 ==>
      pr_clamp(v1, lo, hi) <= pr_clamp(v2, lo, hi);
  }
  // Rising piece 2u/(1+u^2) = 1 - (1-u)^2/(1+u^2), monotone on [0, 1].
  axiomatic PlantRealMuRise {
    logic real pr_rise_num(real u) = pr_sq(1.0 - u);
    logic real pr_rise_den(real u) = 1.0 + pr_sq(u);
    logic real pr_rise_gap(real u) = pr_quot(pr_rise_num(u), pr_rise_den(u));
    logic real pr_mu_rise(real u) = 2.0 * u / (1.0 + u * u);
    lemma pr_mu_rise_gap_raw: \forall real u; 2.0 * u / (1.0 + u * u) == 1.0 - ((1.0 - u) * (1.0 - u)) / (1.0 + u * u);
    lemma pr_rise_gap_raw: \forall real u; pr_rise_gap(u) == ((1.0 - u) * (1.0 - u)) / (1.0 + u * u);
    lemma pr_rise_num_nonneg: \forall real u; 0.0 <= pr_rise_num(u);
    lemma pr_rise_num_dec: \forall real u1, u2; u1 <= u2 <= 1.0 ==> pr_rise_num(u2) <= pr_rise_num(u1);
    lemma pr_rise_den_pos: \forall real u; 1.0 <= pr_rise_den(u);
    lemma pr_rise_den_inc: \forall real u1, u2; 0.0 <= u1 <= u2 ==> pr_rise_den(u1) <= pr_rise_den(u2);
    lemma pr_rise_gap_dec: \forall real u1, u2; 0.0 <= u1 <= u2 <= 1.0 ==> pr_rise_gap(u2) <= pr_rise_gap(u1);
    lemma pr_mu_rise_gap_raw2: \forall real u; 1.0 - pr_rise_gap(u) == 2.0 * u / (1.0 + u * u);
    lemma pr_mu_rise_gap: \forall real u; pr_mu_rise(u) == 1.0 - pr_rise_gap(u);
    lemma pr_mu_rise_mono: \forall real u1, u2; 0.0 <= u1 <= u2 <= 1.0 ==> pr_mu_rise(u1) <= pr_mu_rise(u2);
  }
  // Falling piece 1 - (1-r) w^2 (3 - 2w), non-increasing in w on [0, 1].
  axiomatic PlantRealMuFall {
    logic real pr_smooth(real w) = w * w * (3.0 - 2.0 * w);
    logic real pr_smooth_fac(real w1, real w2) = 3.0 * (w1 + w2) - 2.0 * (w1 * w1 + w1 * w2 + w2 * w2);
    logic real pr_mu_fall(real w, real r) = 1.0 - pr_mul(1.0 - r, pr_smooth(w));
    lemma pr_smooth_diff_raw: \forall real w1, w2;
      w2 * w2 * (3.0 - 2.0 * w2) - w1 * w1 * (3.0 - 2.0 * w1) ==
      (w2 - w1) * (3.0 * (w1 + w2) - 2.0 * (w1 * w1 + w1 * w2 + w2 * w2));
    lemma pr_smooth_diff: \forall real w1, w2;
      pr_smooth(w2) - pr_smooth(w1) == pr_mul(w2 - w1, pr_smooth_fac(w1, w2));
    lemma pr_smooth_fac_nonneg: \forall real w1, w2; 0.0 <= w1 <= w2 <= 1.0 ==> 0.0 <= pr_smooth_fac(w1, w2);
    lemma pr_smooth_mono: \forall real w1, w2; 0.0 <= w1 <= w2 <= 1.0 ==> pr_smooth(w1) <= pr_smooth(w2);
    lemma pr_smooth_nonneg: \forall real w; 0.0 <= w <= 1.0 ==> 0.0 <= pr_smooth(w);
    lemma pr_mu_fall_raw: \forall real w, r; pr_mu_fall(w, r) == 1.0 - (1.0 - r) * w * w * (3.0 - 2.0 * w);
    lemma pr_mu_fall_mono: \forall real w1, w2, r; 0.0 <= w1 <= w2 <= 1.0 && r <= 1.0 ==>
      pr_mu_fall(w2, r) <= pr_mu_fall(w1, r);
    lemma pr_mu_fall_le_one: \forall real w, r; 0.0 <= w <= 1.0 && r <= 1.0 ==> pr_mu_fall(w, r) <= 1.0;
  }
  // shape_pos and mu_shape of friction.c over the reals.
  axiomatic PlantRealMuShape {
    logic real pr_shape_w(real a, real sp) = pr_clamp(pr_quot(a - sp, 1.0 - sp), 0.0, 1.0);
    logic real pr_shape_pos(real a, real sp, real r) =
      a <= sp ? pr_mu_rise(a / sp) : pr_mu_fall(pr_shape_w(a, sp), r);
    // value for a clamped slip c in [-1, 1]: odd in c
    logic real pr_mu_odd(real c, real sp, real r) =
      c < 0.0 ? -pr_clamp(pr_shape_pos(-c, sp, r), 0.0, 1.0) : pr_clamp(pr_shape_pos(c, sp, r), 0.0, 1.0);
    logic real pr_mu_shape(real s, real sp, real r) = pr_mu_odd(pr_clamp(s, -1.0, 1.0), sp, r);
    lemma pr_shape_w_mono: \forall real a, b, sp; 0.01 <= sp <= 0.5 && a <= b ==>
      pr_shape_w(a, sp) <= pr_shape_w(b, sp);
    lemma pr_shape_w_unit: \forall real a, sp; 0.01 <= sp <= 0.5 ==> 0.0 <= pr_shape_w(a, sp) <= 1.0;
    lemma pr_shape_u_unit: \forall real a, sp; 0.01 <= sp <= 0.5 && 0.0 <= a <= sp ==> 0.0 <= a / sp <= 1.0;
    lemma pr_shape_u_mono: \forall real a, b, sp; 0.01 <= sp <= 0.5 && a <= b ==> a / sp <= b / sp;
    lemma pr_shape_pos_rising: \forall real a, b, sp, r; 0.01 <= sp <= 0.5 && 0.0 <= a <= b <= sp ==>
      pr_shape_pos(a, sp, r) <= pr_shape_pos(b, sp, r);
    lemma pr_shape_pos_peak: \forall real sp, r; 0.01 <= sp <= 0.5 ==> pr_shape_pos(sp, sp, r) == 1.0;
    lemma pr_shape_pos_falling: \forall real a, b, sp, r; 0.01 <= sp <= 0.5 && 0.0 <= r <= 1.0 &&
      sp <= a <= b ==> pr_shape_pos(b, sp, r) <= pr_shape_pos(a, sp, r);
    lemma pr_clamp_range: \forall real v, lo, hi; lo <= hi ==> lo <= pr_clamp(v, lo, hi) <= hi;
    lemma pr_clamp_id: \forall real v, lo, hi; lo <= v <= hi ==> pr_clamp(v, lo, hi) == v;
    lemma pr_mu_odd_sign: \forall real c, sp, r; 0.01 <= sp <= 0.5 ==>
      (0.0 <= c ==> 0.0 <= pr_mu_odd(c, sp, r)) && (c <= 0.0 ==> pr_mu_odd(c, sp, r) <= 0.0);
    lemma pr_mu_shape_sign: \forall real s, sp, r; 0.01 <= sp <= 0.5 ==>
      (0.0 <= s ==> 0.0 <= pr_mu_shape(s, sp, r)) && (s <= 0.0 ==> pr_mu_shape(s, sp, r) <= 0.0);
    lemma pr_mu_shape_rising_pos: \forall real a, b, sp, r; 0.01 <= sp <= 0.5 && 0.0 <= a <= b <= sp ==>
      pr_mu_shape(a, sp, r) <= pr_mu_shape(b, sp, r);
    lemma pr_mu_shape_rising_neg: \forall real a, b, sp, r; 0.01 <= sp <= 0.5 && -sp <= a <= b <= 0.0 ==>
      pr_mu_shape(a, sp, r) <= pr_mu_shape(b, sp, r);
    // PR-01: mu rises on [-slip_peak, slip_peak] (|mu| non-decreasing in |slip| up to the peak)
    lemma PR_01_rising_lemma: \forall real a, b, sp, r; 0.01 <= sp <= 0.5 && -sp <= a <= b <= sp ==>
      pr_mu_shape(a, sp, r) <= pr_mu_shape(b, sp, r);
    lemma pr_mu_shape_falling_pos: \forall real a, b, sp, r; 0.01 <= sp <= 0.5 && 0.0 <= r <= 1.0 &&
      sp <= a <= b ==> pr_mu_shape(b, sp, r) <= pr_mu_shape(a, sp, r);
    lemma pr_mu_shape_falling_neg: \forall real a, b, sp, r; 0.01 <= sp <= 0.5 && 0.0 <= r <= 1.0 &&
      b <= a <= -sp ==> pr_mu_shape(a, sp, r) <= pr_mu_shape(b, sp, r);
    // PR-01: |mu| non-increasing in |slip| beyond the peak, on either side
    // (mu falls on [slip_peak, +oo) and rises on (-oo, -slip_peak])
    lemma PR_01_falling_lemma: \forall real a, b, sp, r; 0.01 <= sp <= 0.5 && 0.0 <= r <= 1.0 ==>
      (sp <= a <= b ==> pr_mu_shape(b, sp, r) <= pr_mu_shape(a, sp, r)) &&
      (b <= a <= -sp ==> pr_mu_shape(a, sp, r) <= pr_mu_shape(b, sp, r));
  }
*/

#endif /* SKIDPROOF_FRICTION_REAL_H */
