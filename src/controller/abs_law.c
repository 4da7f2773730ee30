/* abs_law.c -- pure control laws of the anti-skid unit (contracts in abs_law.h). */
#include "abs_law.h"

/* The live zero's span maps onto the DAC exactly (Frama-C 25 parses
 * _Static_assert only with -c11; WP proves the bound of the result). */
#ifndef __FRAMAC__
_Static_assert((ABS_ADC_MAX - ABS_PEDAL_ZERO_ADC) * ABS_PEDAL_DAC_PER_COUNT == ABS_DAC_MAX,
               "pedal span x DAC counts per count must be the DAC span");
#endif

uint16_t abs_pedal_to_dac(uint16_t pedal_adc)
{
    if (pedal_adc <= ABS_PEDAL_ZERO_ADC) {
        return 0u;
    }
    /* (1023 - 204) x 5 = 4095 at most */
    return (uint16_t)((pedal_adc - ABS_PEDAL_ZERO_ADC) * ABS_PEDAL_DAC_PER_COUNT);
}

uint8_t abs_pedal_channel_ok(uint16_t count, uint8_t dead)
{
    return (dead == 0u && count >= ABS_PEDAL_OPEN_ADC && count <= ABS_ADC_MAX) ? 1u : 0u;
}

uint16_t abs_pedal_count(uint16_t a, uint8_t a_ok, uint16_t b, uint8_t b_ok)
{
    if (a_ok == 1u && b_ok == 1u) {
        return (a <= b) ? a : b;
    }
    if (a_ok == 1u) {
        return a;
    }
    return (b_ok == 1u) ? b : 0u;
}

int32_t abs_slip_q10(int32_t ref_mmps, int32_t wheel_mmps)
{
    if (ref_mmps <= wheel_mmps) {
        return 0;
    }
    /* (ref - wheel) * 1024 <= 2^31 - 1024: no overflow for speeds < 2^21 */
    return ((ref_mmps - wheel_mmps) * 1024) / ref_mmps;
}

uint8_t abs_hysteresis(uint8_t flag, int32_t value, int32_t enter, int32_t exit)
{
    if (value >= enter) {
        return 1u;
    }
    if (value < exit) {
        return 0u;
    }
    return flag;
}

uint8_t abs_lock_flag(uint8_t flag, int32_t ref_mmps, int32_t wheel_mmps,
                      int32_t min_mmps, int32_t enter_q10, int32_t exit_q10)
{
    if (ref_mmps < min_mmps) {
        return 0u; /* below the lock-detection speed the wheel may stop */
    }
    if (wheel_mmps * 1024 < enter_q10 * ref_mmps) {
        return 1u;
    }
    if (wheel_mmps * 1024 >= exit_q10 * ref_mmps) {
        return 0u;
    }
    return flag;
}

uint8_t abs_classify(uint8_t wow, uint8_t spun_up, uint8_t passthrough, uint8_t lock,
                     uint8_t skid, uint8_t skid_prev, uint8_t decel_flag,
                     uint8_t above_init, uint8_t holding, uint8_t reapplying)
{
    /* Priority order: prohibitions first (SR-03, SR-04), then the pass-through
     * modes, the locked wheel (SR-05), skid handling, recovery. */
    if (wow == 0u) {
        return ABS_SIT_AIRBORNE;
    }
    if (spun_up == 0u) {
        return ABS_SIT_NO_SPINUP;
    }
    if (passthrough != 0u) {
        return ABS_SIT_INCREASE;
    }
    if (lock != 0u) {
        return ABS_SIT_LOCKED;
    }
    if (skid != 0u) {
        if (skid_prev == 0u) {
            return (decel_flag != 0u) ? ABS_SIT_DECEL : ABS_SIT_SLIP;
        }
        return (above_init != 0u) ? ABS_SIT_DROP : ABS_SIT_SLOW_DOWN;
    }
    if (holding != 0u) {
        return ABS_SIT_FINISH;
    }
    if (reapplying != 0u) {
        return ABS_SIT_SLOW_UP;
    }
    return ABS_SIT_INCREASE;
}

uint32_t abs_release_q8(uint32_t cmd_q8, uint32_t rate_q8, uint16_t floor_dac)
{
    uint32_t whole = cmd_q8 / 256u;
    if (whole == 0u) {
        return 0u;
    }
    uint32_t next = (cmd_q8 > rate_q8) ? (cmd_q8 - rate_q8) : 0u;
    uint32_t floor_q8 = (uint32_t)floor_dac * 256u;
    if (next < floor_q8) {
        next = floor_q8;
    }
    /* SR-06: at least one whole count lower, whatever the rate and floor */
    uint32_t cap = (whole - 1u) * 256u;
    if (next > cap) {
        next = cap;
    }
    return next;
}

uint32_t abs_apply_q8(uint32_t cmd_q8, uint32_t rate_q8, uint16_t target_dac)
{
    uint32_t target_q8 = (uint32_t)target_dac * 256u;
    if (cmd_q8 >= target_q8) {
        return cmd_q8;
    }
    if (rate_q8 >= target_q8 - cmd_q8) {
        return target_q8;
    }
    return cmd_q8 + rate_q8;
}

uint16_t abs_scale_q10(uint16_t dac, uint16_t ratio_q10)
{
    return (uint16_t)(((uint32_t)ratio_q10 * dac) / 1024u);
}
