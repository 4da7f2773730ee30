/*
 * abs_exec_in.h -- the executive's inputs at the controller boundary (with
 * abs_frame.h). A header of its own, included by abs_exec.h and the I/O
 * code, and not by abs_frame.h: WP numbers the C structs in the order the
 * unit's sources define them, and every goal that names a field carries
 * its struct's number, so a struct defined before the core's would have
 * renumbered, hence changed the cache key of, every goal of the core.
 */
#ifndef SKIDPROOF_ABS_EXEC_IN_H
#define SKIDPROOF_ABS_EXEC_IN_H

#include <stdint.h>

/* Inputs of the unit's executive (abs_exec.h, SR-23, SR-25), sampled with
 * abs_frame_t: the sample timer, and the wrap-around of the annunciation
 * discretes (the aircraft side's reading of what the unit drove in the last
 * period). The control law never reads them. */
typedef struct abs_exec_in {
    uint16_t elapsed_us;     /* us since the last frame's sample, saturating at 65535 */
    uint8_t inop_readback;   /* the antiskid_inop line as the aircraft side reads it */
    uint8_t faults_readback; /* the fault word as the aircraft side reads it */
} abs_exec_in_t;

#endif /* SKIDPROOF_ABS_EXEC_IN_H */
