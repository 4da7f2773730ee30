/*
 * abs_logic.h -- shared ACSL logic of the anti-skid unit (ACSL-by-Example
 * style): definitions used by the contracts of the controller headers.
 * Plain C compilers see only the constants.
 */
#ifndef SKIDPROOF_ABS_LOGIC_H
#define SKIDPROOF_ABS_LOGIC_H

#include "abs_frame.h"

#define ABS_CMD_Q8_MAX (4095u * 256u) /* largest command, DAC counts Q8 */

/*@ logic integer abs_pedal_dac(integer c) = (c * 4095 + 511) / 1023; */

/* Monotonicity of * and / over the naturals: the provers need them as
 * lemmas to carry the scaling bounds of abs_state_ok through the
 * windowed sums and the derived constants (each lemma is a proof goal). */
/*@ lemma abs_mul_mono: \forall integer a, b, c; 0 <= a <= b && 0 <= c ==> a * c <= b * c;
    lemma abs_div_mono: \forall integer a, b, c; 0 <= a <= b && 0 < c ==> a / c <= b / c;
*/

#endif /* SKIDPROOF_ABS_LOGIC_H */
