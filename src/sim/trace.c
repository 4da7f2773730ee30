/* trace.c -- trace column table for the generic CSV writer; see sim.h. */
#include <stddef.h>

#include "sim.h"

#define COL_D(field, unit) {#field, unit, SIM_COL_DOUBLE, offsetof(sim_trace_row_t, field)}
#define COL_U(field, unit) {#field, unit, SIM_COL_U32, offsetof(sim_trace_row_t, field)}

const sim_trace_column_t sim_trace_columns[] = {
    COL_D(time_s, "s"),
    COL_D(x_m, "m"),
    COL_D(z_m, "m"),
    COL_D(theta_rad, "rad"),
    COL_D(ground_speed_mps, "m/s"),
    COL_D(nose_wheel_speed_mps, "m/s"),
    COL_D(main_wheel_speed_mps, "m/s"),
    COL_D(main_slip, "1"),
    COL_D(main_mu, "1"),
    COL_D(mu_peak_available, "1"),
    COL_D(brake_pressure_pa, "Pa"),
    COL_D(valve_command_pa, "Pa"),
    COL_D(brake_torque_nm, "N m"),
    COL_D(brake_torque_applied_nm, "N m"),
    COL_D(nose_strut_force_n, "N"),
    COL_D(main_strut_force_n, "N"),
    COL_D(main_normal_n, "N"),
    COL_D(nose_normal_n, "N"),
    COL_D(pedal_demand, "1"),
    COL_D(spoiler_fraction, "1"),
    COL_D(net_thrust_n, "N"),
    COL_D(lift_n, "N"),
    COL_D(drag_n, "N"),
    COL_D(decel_g, "1"),
    COL_U(situation, "1"),
    COL_U(faults, "1"),
    COL_U(weight_on_wheels, "1"),
    COL_U(antiskid_inop, "1"),
    COL_D(unit_decel_mps2, "m/s^2"),
    COL_D(unit_slip, "1"),
    COL_U(decel_flag, "1"),
    COL_U(slip_flag, "1"),
    COL_U(modulating, "1"),
    COL_D(main_strut_stroke_m, "m"),
    COL_D(nose_strut_stroke_m, "m"),
    COL_D(main_tyre_friction_n, "N"),
    COL_D(nose_tyre_friction_n, "N"),
};

const size_t sim_trace_column_count = sizeof sim_trace_columns / sizeof sim_trace_columns[0];

double sim_trace_value(const sim_trace_row_t *row, const sim_trace_column_t *c)
{
    const char *base = (const char *)row + c->offset;
    if (c->type == SIM_COL_U32) {
        return (double)*(const uint32_t *)(const void *)base;
    }
    return *(const double *)(const void *)base;
}
