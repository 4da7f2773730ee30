/* scenario.c -- default scenario and the controller I/O configuration. */
#include "scenario.h"

#include <math.h>
#include <string.h>

void scenario_default(scenario_t *sc)
{
    memset(sc, 0, sizeof *sc);
    plant_params_default(&sc->plant);
    plant_initial_default(&sc->initial);

    sc->sim.control_period_s = 0.002;
    sc->sim.plant_substeps = 2;
    sc->sim.max_time_s = 120.0;
    sc->sim.stop_speed_mps = 0.5;
    sc->sim.trace_decimation = 10;
    sc->sim.locked_slip = 0.9;
    sc->sim.locked_min_speed_mps = 5.0;
    sc->sim.locked_min_time_s = 0.1;

    sc->pedal.fraction = 1.0;
    sc->pedal.apply_time_s = 1.0;
    sc->pedal.before_touchdown = 0;
    sc->pedal.ramp_time_s = 0.5;

    sc->abs_unit = SIM_ABS_ON;

    sc->io.wheel_pulses_per_rev = 4096;
    sc->io.nose_pulses_per_rev = 4096;
    sc->io.pressure_full_scale_pa = 25.0e6;
    sc->io.wow_stroke_m = 0.02;
    sc->io.abs_switch = 1;

#define NO_FAULT(f) sc->faults.f = -1.0;
    SIM_FAULT_FIELDS(NO_FAULT)
#undef NO_FAULT
    sc->fault_params.fault_seed = 1;
    sc->fault_params.main_sensor_dropout_s = 0.0005;
    sc->fault_params.main_sensor_dropout_gap_s = 0.05;
    sc->fault_params.main_sensor_noise_rate_hz = 2000.0;
    sc->fault_params.nose_sensor_noise_rate_hz = 2000.0;
    sc->fault_params.wow_invalid_value = 2;
    sc->fault_params.supply_loss_tau_s = 0.5;
    sc->fault_params.supply_reduced_pa = 10.0e6;
    sc->fault_params.brake_leak_flow_m3ps = 2.0e-4;
    sc->fault_params.brake_leak_fluid_m3 = 0.002;
    sc->fault_params.unit_reset_warm = 1;
    sc->fault_params.pressure_offset_pa = -1.5e6;
    sc->fault_params.pressure_drift_paps = 0.0;
    sc->fault_params.valve_dac_stuck_count = -1;
    sc->fault_params.missed_period_repeat_s = 0.0;
    sc->fault_params.param_corrupt_row = 14;
    sc->fault_params.param_corrupt_xor = 32768;
    sc->fault_params.fault_discretes_stuck_value = 255;
    sc->fault_params.pedal_noise_counts = 100;
    sc->fault_params.pedal_overrange_count = 2047;
    sc->fault_params.abs_switch_invalid_value = 2;
    sc->fault_params.return_blocked_pa = 2.0e6;

    abs_io_config_t io;
    (void)scenario_io_config(sc, &io); /* defaults always fit */
    abs_params_default(&sc->abs, &io);
}

/* round(v) into [lo, hi] as uint16, or 0 when it does not fit. */
static int to_u16(double v, double lo, double hi, uint16_t *out)
{
    double r = floor(v + 0.5);
    if (!(r >= lo && r <= hi)) {
        return 0;
    }
    *out = (uint16_t)r;
    return 1;
}

int scenario_io_config(const scenario_t *sc, abs_io_config_t *io)
{
    memset(io, 0, sizeof *io);
    int ok = 1;
    ok &= to_u16(sc->sim.control_period_s * 1e6, 1.0, 65535.0, &io->period_us);
    ok &= to_u16((double)sc->io.wheel_pulses_per_rev, 1.0, 65535.0, &io->wheel_pulses_per_rev);
    ok &= to_u16((double)sc->io.nose_pulses_per_rev, 1.0, 65535.0, &io->nose_pulses_per_rev);
    ok &= to_u16(sc->plant.main_wheel.radius_m * 1e3, 1.0, 65535.0, &io->wheel_radius_mm);
    ok &= to_u16(sc->plant.nose_wheel.radius_m * 1e3, 1.0, 65535.0, &io->nose_radius_mm);
    ok &= to_u16(sc->io.pressure_full_scale_pa * 1e-3, 1.0, 65535.0,
                 &io->pressure_full_scale_kpa);
    ok &= to_u16(sc->plant.hydraulics.supply_pressure_pa * 1e-3, 1.0, 65535.0, &io->supply_kpa);
    return ok ? 0 : 1;
}
