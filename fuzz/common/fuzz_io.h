/*
 * fuzz_io.h -- the aircraft-like I/O configuration the controller
 * harnesses start from (the default scenario's: 2 ms, 4096 teeth on a
 * 0.56 m main and a 0.38 m nose wheel, a 25 MPa transducer, 20.684 MPa
 * supply).
 */
#ifndef SKIDPROOF_FUZZ_IO_H
#define SKIDPROOF_FUZZ_IO_H

#include "abs_frame.h"

static inline void fuzz_default_io(abs_io_config_t *io)
{
    io->period_us = 2000u;
    io->wheel_pulses_per_rev = 4096u;
    io->wheel_radius_mm = 560u;
    io->nose_pulses_per_rev = 4096u;
    io->nose_radius_mm = 380u;
    io->pressure_full_scale_kpa = 25000u;
    io->supply_kpa = 20684u;
}

#endif /* SKIDPROOF_FUZZ_IO_H */
