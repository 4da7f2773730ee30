/*
 * scenario_keys.c -- the key table of scenario files. One row per INI key:
 * parsing, range checks and the generated reference (docs/scenarios.md)
 * all come from here. The plant/sim rows between the GENERATED ROWS markers
 * are produced from the field comments of plant_params.h, plant.h and
 * scenario.h by src/io/gen_scenario_keys.py (rerun it when a field or range
 * changes, then `make docs-keys`); defaults are read from scenario_default().
 */
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "scenario_ini.h"
#include "value_parse.h"

_Static_assert(sizeof(sim_abs_kind_t) == sizeof(int), "enum fields are stored as int");
_Static_assert(sizeof(plant_mu_model_t) == sizeof(int), "enum fields are stored as int");

#define KD(sec, k, off, u, lo, hi, desc)                                                  \
    { .section = (sec), .key = (k), .type = KEY_DOUBLE, .offset = (off), .unit = (u),     \
      .min = (lo), .max = (hi), .description = (desc) }
#define KI(sec, k, off, u, lo, hi, desc)                                                  \
    { .section = (sec), .key = (k), .type = KEY_INT, .offset = (off), .unit = (u),        \
      .min = (lo), .max = (hi), .description = (desc) }
#define KB(sec, k, off, desc)                                                             \
    { .section = (sec), .key = (k), .type = KEY_BOOL, .offset = (off), .unit = "-",       \
      .description = (desc) }

static const key_enum_t abs_unit_names[] = {
    {"off", SIM_ABS_OFF},
    {"ideal", SIM_ABS_IDEAL},
    {"on", SIM_ABS_ON},
    {"external", SCENARIO_ABS_EXTERNAL},
};

static const key_enum_t mu_model_names[] = {
    {"shape", PLANT_MU_SHAPE},
    {"table", PLANT_MU_TABLE},
};

/* mu_curve_points = "slip:mu_ratio, ..." -> the friction table. */
static int parse_mu_curve(void *target, const char *text, const char **why)
{
    scenario_file_t *f = target;
    plant_friction_params_t *fr = &f->sc.plant.friction;
    double xs[PLANT_MU_TABLE_MAX];
    double ys[PLANT_MU_TABLE_MAX];
    size_t n = 0;
    if (value_parse_pairs(text, xs, ys, PLANT_MU_TABLE_MAX, &n, why) != 0) {
        return -1;
    }
    if (n < 2) {
        *why = "need at least 2 slip:mu_ratio points";
        return -1;
    }
    for (size_t i = 0; i < n; i++) {
        if (xs[i] < 0.0 || xs[i] > 1.0 || ys[i] < 0.0 || ys[i] > 1.0) {
            *why = "slip and mu_ratio must lie in [0, 1]";
            return -1;
        }
        if (i > 0 && !(xs[i] > xs[i - 1])) {
            *why = "slip points must be strictly increasing";
            return -1;
        }
        if (i > 0 && xs[i] - xs[i - 1] < 1e-6) {
            *why = "slip points must be at least 1e-6 apart (plant_params_check)";
            return -1;
        }
    }
    if (xs[0] != 0.0 || ys[0] != 0.0 || xs[n - 1] != 1.0) {
        *why = "curve must start at 0:0 and end at slip 1";
        return -1;
    }
    memcpy(fr->table_slip, xs, n * sizeof xs[0]);
    memcpy(fr->table_mu_ratio, ys, n * sizeof ys[0]);
    fr->table_count = (int)n;
    return 0;
}

static int format_mu_curve(const void *target, char *buf, size_t len)
{
    const scenario_file_t *f = target;
    const plant_friction_params_t *fr = &f->sc.plant.friction;
    size_t used = 0;
    buf[0] = '\0';
    if (fr->table_count <= 0) {
        return snprintf(buf, len, "(none)") < (int)len ? 0 : -1;
    }
    for (int i = 0; i < fr->table_count && i < PLANT_MU_TABLE_MAX; i++) {
        int n = snprintf(buf + used, len - used, "%s%.9g:%.9g", i > 0 ? ", " : "",
                         fr->table_slip[i], fr->table_mu_ratio[i]);
        if (n < 0 || (size_t)n >= len - used) {
            return -1;
        }
        used += (size_t)n;
    }
    return 0;
}

const key_desc_t scenario_keys[] = {
    { .section = "scenario", .key = "name", .type = KEY_STRING,
      .offset = offsetof(scenario_file_t, name), .unit = "-", .capacity = SCENARIO_NAME_MAX,
      .description = "label in tables and the --out subfolder name (default: file basename)" },
    { .section = "scenario", .key = "group", .type = KEY_STRING,
      .offset = offsetof(scenario_file_t, group), .unit = "-", .capacity = SCENARIO_NAME_MAX,
      .description = "comparison row: scenarios of one group are shown off / ideal / on side by side "
                     "(default: name without a trailing _off, _ideal or _on)" },
    { .section = "scenario", .key = "description", .type = KEY_STRING,
      .offset = offsetof(scenario_file_t, description), .unit = "-",
      .capacity = SCENARIO_TEXT_MAX, .description = "free text, one line" },
    { .section = "scenario", .key = "abs_unit", .type = KEY_ENUM,
      .offset = offsetof(scenario_file_t, sc.abs_unit), .unit = "-", .enums = abs_unit_names,
      .enum_count = sizeof abs_unit_names / sizeof abs_unit_names[0],
      .description = "unit behind the controller boundary: off (pedal straight to the valve), "
                     "ideal (oracle at the friction peak), on (the verified controller), external (the same "
                     "controller as a unit of its own behind docs/protocol.md, [external] section)" },
    { .section = "runway", .key = "mu_model", .type = KEY_ENUM,
      .offset = offsetof(scenario_file_t, sc.plant.friction.model), .unit = "-",
      .enums = mu_model_names, .enum_count = sizeof mu_model_names / sizeof mu_model_names[0],
      .description = "mu(slip) form: shape (built-in, peak mu_max at slip_peak) or table "
                     "(mu_curve_points scaled by mu_max)" },
    { .section = "runway", .key = "mu_curve_points", .type = KEY_CUSTOM, .offset = 0,
      .unit = "-", .parse = parse_mu_curve, .format = format_mu_curve,
      .range_text = "2 to 32 slip:mu_ratio pairs, slip strictly increasing from 0 to 1, "
                    "mu_ratio in [0, 1] starting at 0",
      .description = "custom mu(slip)/mu_max curve, linear between points; used when "
                     "mu_model = table" },
    /* BEGIN GENERATED ROWS (src/io/gen_scenario_keys.py) */
    KD("airframe", "mass_kg", offsetof(scenario_file_t, sc.plant.airframe.mass_kg), "kg", 1e3, 6e5, "landing mass"),
    KD("airframe", "pitch_inertia_kgm2", offsetof(scenario_file_t, sc.plant.airframe.pitch_inertia_kgm2), "kg m^2", 1e4, 1e8, "pitch moment of inertia about the CG"),
    KD("airframe", "wing_area_m2", offsetof(scenario_file_t, sc.plant.airframe.wing_area_m2), "m^2", 10, 900, "reference wing area S"),
    KD("airframe", "chord_m", offsetof(scenario_file_t, sc.plant.airframe.chord_m), "m", 1, 15, "mean aerodynamic chord b (pitch-moment length)"),
    KD("aero", "cl0", offsetof(scenario_file_t, sc.plant.aero.cl0), "-", 0, 3, "lift coefficient at zero angle of attack"),
    KD("aero", "cl_alpha_per_rad", offsetof(scenario_file_t, sc.plant.aero.cl_alpha_per_rad), "1/rad", 0, 8, "lift-curve slope"),
    KD("aero", "cd0", offsetof(scenario_file_t, sc.plant.aero.cd0), "-", 0, 0.3, "zero-lift drag coefficient (flaps, gear)"),
    KD("aero", "cd_k", offsetof(scenario_file_t, sc.plant.aero.cd_k), "-", 0, 0.2, "induced-drag factor, CD = cd0 + cd_k CL^2"),
    KD("aero", "cm0", offsetof(scenario_file_t, sc.plant.aero.cm0), "-", -0.5, 0.5, "pitch-moment coefficient at zero alpha (trim)"),
    KD("aero", "cm_alpha_per_rad", offsetof(scenario_file_t, sc.plant.aero.cm_alpha_per_rad), "1/rad", -3, 0, "pitch stiffness"),
    KD("aero", "cm_q_per_rad", offsetof(scenario_file_t, sc.plant.aero.cm_q_per_rad), "1/rad", -40, 0, "pitch damping, Cm += cm_q q chord/(2 V)"),
    KD("aero", "spoiler_cl_factor", offsetof(scenario_file_t, sc.plant.aero.spoiler_cl_factor), "-", 0, 1, "CL multiplier with spoilers fully out"),
    KD("aero", "spoiler_cd_increment", offsetof(scenario_file_t, sc.plant.aero.spoiler_cd_increment), "-", 0, 0.3, "CD added with spoilers fully out"),
    KD("aero", "spoiler_deploy_time_s", offsetof(scenario_file_t, sc.plant.aero.spoiler_deploy_time_s), "s", 0.05, 5, "time from nose-gear touchdown to fully out"),
    KB("aero", "spoilers_enabled", offsetof(scenario_file_t, sc.plant.aero.spoilers_enabled), "true = ground spoilers deploy after nose-gear touchdown"),
    KI("engine", "engine_count", offsetof(scenario_file_t, sc.plant.engine.engine_count), "-", 0, 8, "number of engines n"),
    KD("engine", "idle_thrust_n", offsetof(scenario_file_t, sc.plant.engine.idle_thrust_n), "N", 0, 5e4, "forward idle thrust per engine"),
    KD("engine", "thrust_angle_rad", offsetof(scenario_file_t, sc.plant.engine.thrust_angle_rad), "rad", -0.2, 0.2, "thrust-line angle alpha to the body x axis"),
    KD("engine", "thrust_arm_m", offsetof(scenario_file_t, sc.plant.engine.thrust_arm_m), "m", -5, 5, "thrust-line distance below the CG, ME = n F L"),
    KB("engine", "reverse_enabled", offsetof(scenario_file_t, sc.plant.engine.reverse_enabled), "true = reversers deploy after touchdown"),
    KD("engine", "reverse_thrust_n", offsetof(scenario_file_t, sc.plant.engine.reverse_thrust_n), "N", 0, 2e5, "reverse thrust magnitude per engine when deployed"),
    KD("engine", "reverse_deploy_delay_s", offsetof(scenario_file_t, sc.plant.engine.reverse_deploy_delay_s), "s", 0, 10, "delay from main-gear touchdown to start of deployment"),
    KD("engine", "reverse_spool_time_s", offsetof(scenario_file_t, sc.plant.engine.reverse_spool_time_s), "s", 0.1, 10, "ramp from idle to full reverse"),
    KD("engine", "reverse_stow_speed_mps", offsetof(scenario_file_t, sc.plant.engine.reverse_stow_speed_mps), "m/s", 0, 60, "reversers stowed (back to idle) below this ground speed"),
    KI("nose_strut", "strut_count", offsetof(scenario_file_t, sc.plant.nose_strut.strut_count), "-", 1, 8, "struts acting in parallel"),
    KD("nose_strut", "attach_x_m", offsetof(scenario_file_t, sc.plant.nose_strut.attach_x_m), "m", -40, 40, "body-x of the gear relative to the CG (main < 0)"),
    KD("nose_strut", "extended_height_m", offsetof(scenario_file_t, sc.plant.nose_strut.extended_height_m), "m", 0.5, 8, "wheel bottom below the CG with the strut fully extended"),
    KD("nose_strut", "stroke_max_m", offsetof(scenario_file_t, sc.plant.nose_strut.stroke_max_m), "m", 0.05, 1, "usable stroke; bottoming beyond is a plant error"),
    KD("nose_strut", "gas_length_m", offsetof(scenario_file_t, sc.plant.nose_strut.gas_length_m), "m", 0.1, 2, "effective gas-column length L (> stroke_max_m)"),
    KD("nose_strut", "polytropic_exponent", offsetof(scenario_file_t, sc.plant.nose_strut.polytropic_exponent), "-", 1, 1.4, "n, 1.0 isothermal .. 1.4 adiabatic"),
    KD("nose_strut", "spring_force_scale_n", offsetof(scenario_file_t, sc.plant.nose_strut.spring_force_scale_n), "N", 1e3, 1e7, "gas force scale per strut"),
    KD("nose_strut", "damping_linear_nspm", offsetof(scenario_file_t, sc.plant.nose_strut.damping_linear_nspm), "N s/m", 0, 1e7, "linear orifice/seal damping per strut, N s/m"),
    KD("nose_strut", "damping_quad_ns2pm2", offsetof(scenario_file_t, sc.plant.nose_strut.damping_quad_ns2pm2), "N s^2/m^2", 0, 1e8, "quadratic orifice damping per strut, N s^2/m^2"),
    KD("nose_strut", "rebound_factor", offsetof(scenario_file_t, sc.plant.nose_strut.rebound_factor), "-", 1, 10, "quadratic damping multiplier on extension"),
    KB("nose_strut", "axial_projection", offsetof(scenario_file_t, sc.plant.nose_strut.axial_projection), "true = the paper's eq. 13 projection, X = -F (sin theta + mu cos theta): the axial strut force also pushes horizontally; 0 = the runway reaction only, X = -mu N (default, energy-consistent)"),
    KI("main_strut", "strut_count", offsetof(scenario_file_t, sc.plant.main_strut.strut_count), "-", 1, 8, "struts acting in parallel"),
    KD("main_strut", "attach_x_m", offsetof(scenario_file_t, sc.plant.main_strut.attach_x_m), "m", -40, 40, "body-x of the gear relative to the CG (main < 0)"),
    KD("main_strut", "extended_height_m", offsetof(scenario_file_t, sc.plant.main_strut.extended_height_m), "m", 0.5, 8, "wheel bottom below the CG with the strut fully extended"),
    KD("main_strut", "stroke_max_m", offsetof(scenario_file_t, sc.plant.main_strut.stroke_max_m), "m", 0.05, 1, "usable stroke; bottoming beyond is a plant error"),
    KD("main_strut", "gas_length_m", offsetof(scenario_file_t, sc.plant.main_strut.gas_length_m), "m", 0.1, 2, "effective gas-column length L (> stroke_max_m)"),
    KD("main_strut", "polytropic_exponent", offsetof(scenario_file_t, sc.plant.main_strut.polytropic_exponent), "-", 1, 1.4, "n, 1.0 isothermal .. 1.4 adiabatic"),
    KD("main_strut", "spring_force_scale_n", offsetof(scenario_file_t, sc.plant.main_strut.spring_force_scale_n), "N", 1e3, 1e7, "gas force scale per strut"),
    KD("main_strut", "damping_linear_nspm", offsetof(scenario_file_t, sc.plant.main_strut.damping_linear_nspm), "N s/m", 0, 1e7, "linear orifice/seal damping per strut, N s/m"),
    KD("main_strut", "damping_quad_ns2pm2", offsetof(scenario_file_t, sc.plant.main_strut.damping_quad_ns2pm2), "N s^2/m^2", 0, 1e8, "quadratic orifice damping per strut, N s^2/m^2"),
    KD("main_strut", "rebound_factor", offsetof(scenario_file_t, sc.plant.main_strut.rebound_factor), "-", 1, 10, "quadratic damping multiplier on extension"),
    KB("main_strut", "axial_projection", offsetof(scenario_file_t, sc.plant.main_strut.axial_projection), "true = the paper's eq. 13 projection, X = -F (sin theta + mu cos theta): the axial strut force also pushes horizontally; 0 = the runway reaction only, X = -mu N (default, energy-consistent)"),
    KI("nose_wheel", "wheel_count", offsetof(scenario_file_t, sc.plant.nose_wheel.wheel_count), "-", 1, 16, "wheels represented"),
    KD("nose_wheel", "radius_m", offsetof(scenario_file_t, sc.plant.nose_wheel.radius_m), "m", 0.2, 1, "rolling radius R"),
    KD("nose_wheel", "inertia_kgm2", offsetof(scenario_file_t, sc.plant.nose_wheel.inertia_kgm2), "kg m^2", 0.5, 1000, "total rotating inertia of all wheels (and brake rotors)"),
    KD("nose_wheel", "rolling_resistance", offsetof(scenario_file_t, sc.plant.nose_wheel.rolling_resistance), "-", 0, 0.1, "rolling-resistance coefficient mu_roll (force/normal load)"),
    KI("main_wheel", "wheel_count", offsetof(scenario_file_t, sc.plant.main_wheel.wheel_count), "-", 1, 16, "wheels represented"),
    KD("main_wheel", "radius_m", offsetof(scenario_file_t, sc.plant.main_wheel.radius_m), "m", 0.2, 1, "rolling radius R"),
    KD("main_wheel", "inertia_kgm2", offsetof(scenario_file_t, sc.plant.main_wheel.inertia_kgm2), "kg m^2", 0.5, 1000, "total rotating inertia of all wheels (and brake rotors)"),
    KD("main_wheel", "rolling_resistance", offsetof(scenario_file_t, sc.plant.main_wheel.rolling_resistance), "-", 0, 0.1, "rolling-resistance coefficient mu_roll (force/normal load)"),
    KD("runway", "mu_max", offsetof(scenario_file_t, sc.plant.friction.mu_max_peak), "-", 0.05, 1.2, "peak friction coefficient: 0.8 dry, 0.6, 0.4 wet, 0.2 snowy"),
    KD("runway", "slip_peak", offsetof(scenario_file_t, sc.plant.friction.slip_peak), "-", 0.05, 0.2, "slip of the peak (shape model)"),
    KD("runway", "locked_ratio", offsetof(scenario_file_t, sc.plant.friction.locked_ratio), "-", 0.5, 0.8, "mu(slip=1)/mu_max_peak (shape model)"),
    KD("runway", "slip_guard_speed_mps", offsetof(scenario_file_t, sc.plant.friction.slip_guard_speed_mps), "m/s", 0.1, 5, "slip denominator max(V, guard) near standstill"),
    KB("runway", "wet_speed_enabled", offsetof(scenario_file_t, sc.plant.friction.wet_speed_enabled), "true = mu_max falls with ground speed (14 CFR 25.109(c)-like)"),
    KD("runway", "wet_ref_speed_mps", offsetof(scenario_file_t, sc.plant.friction.wet_ref_speed_mps), "m/s", 10, 100, "speed at which mu_max has fallen to wet_ratio_at_ref"),
    KD("runway", "wet_ratio_at_ref", offsetof(scenario_file_t, sc.plant.friction.wet_ratio_at_ref), "-", 0.1, 1, "mu_max(ref)/mu_max(0)"),
    KB("runway", "patch_enabled", offsetof(scenario_file_t, sc.plant.friction.patch_enabled), "true = a low-friction (hydroplaning) patch lies on the runway"),
    KD("runway", "patch_start_m", offsetof(scenario_file_t, sc.plant.friction.patch_start_m), "m", 0, 5000, "patch start, runway distance from the initial CG position"),
    KD("runway", "patch_length_m", offsetof(scenario_file_t, sc.plant.friction.patch_length_m), "m", 0, 5000, "patch length"),
    KD("runway", "patch_mu_max", offsetof(scenario_file_t, sc.plant.friction.patch_mu_max_peak), "-", 0.01, 1, "peak mu on the patch"),
    KD("hydraulics", "supply_pressure_pa", offsetof(scenario_file_t, sc.plant.hydraulics.supply_pressure_pa), "Pa", 5e6, 4e7, "supply ps (3000 psi = 20.7 MPa)"),
    KD("hydraulics", "return_pressure_pa", offsetof(scenario_file_t, sc.plant.hydraulics.return_pressure_pa), "Pa", 0, 2e6, "return line pr"),
    KD("hydraulics", "vapour_pressure_pa", offsetof(scenario_file_t, sc.plant.hydraulics.vapour_pressure_pa), "Pa", 0, 1e5, "evaporation floor pv (< return)"),
    KD("hydraulics", "bulk_modulus_pa", offsetof(scenario_file_t, sc.plant.hydraulics.bulk_modulus_pa), "Pa", 1e8, 2e9, "effective bulk modulus incl. hose expansion"),
    KD("hydraulics", "fluid_density_kgpm3", offsetof(scenario_file_t, sc.plant.hydraulics.fluid_density_kgpm3), "kg/m^3", 700, 1100, "hydraulic fluid density"),
    KD("hydraulics", "valve_gain_mppa", offsetof(scenario_file_t, sc.plant.hydraulics.valve_gain_mppa), "m/Pa", 1e-12, 1e-8, "spool displacement per Pa of (command - line pressure), m/Pa"),
    KD("hydraulics", "valve_max_displacement_m", offsetof(scenario_file_t, sc.plant.hydraulics.valve_max_displacement_m), "m", 1e-4, 5e-3, "spool stroke limit |xv|"),
    KD("hydraulics", "valve_time_constant_s", offsetof(scenario_file_t, sc.plant.hydraulics.valve_time_constant_s), "s", 1e-4, 0.05, "spool first-order lag"),
    KD("hydraulics", "valve_flow_gain_m2pm", offsetof(scenario_file_t, sc.plant.hydraulics.valve_flow_gain_m2pm), "m^2/m", 1e-4, 0.1, "orifice area per spool displacement times Cd, m^2/m"),
    KD("hydraulics", "orifice_transition_pa", offsetof(scenario_file_t, sc.plant.hydraulics.orifice_transition_pa), "Pa", 1e3, 1e6, "laminar/turbulent transition of the orifice law (keeps dQ/dp finite)"),
    KD("hydraulics", "line_volume_m3", offsetof(scenario_file_t, sc.plant.hydraulics.line_volume_m3), "m^3", 1e-6, 1e-3, "pipeline volume valve->brake (one lumped section)"),
    KD("hydraulics", "line_resistance_pasm3", offsetof(scenario_file_t, sc.plant.hydraulics.line_resistance_pasm3), "Pa s/m^3", 1e6, 1e12, "laminar pipeline resistance, Pa s/m^3"),
    KD("hydraulics", "cylinder_dead_volume_m3", offsetof(scenario_file_t, sc.plant.hydraulics.cylinder_dead_volume_m3), "m^3", 1e-6, 1e-3, "brake-cylinder volume at piston zero"),
    KD("hydraulics", "piston_area_m2", offsetof(scenario_file_t, sc.plant.hydraulics.piston_area_m2), "m^2", 1e-4, 0.1, "total piston area S_br"),
    KD("hydraulics", "piston_mass_kg", offsetof(scenario_file_t, sc.plant.hydraulics.piston_mass_kg), "kg", 0.1, 50, "brake movable parts m_br"),
    KD("hydraulics", "piston_viscous_nspm", offsetof(scenario_file_t, sc.plant.hydraulics.piston_viscous_nspm), "N s/m", 0, 1e6, "viscous friction h_br, N s/m"),
    KD("hydraulics", "piston_dry_friction_n", offsetof(scenario_file_t, sc.plant.hydraulics.piston_dry_friction_n), "N", 0, 5e4, "dry (seal) friction R_dry"),
    KD("hydraulics", "piston_dry_velocity_mps", offsetof(scenario_file_t, sc.plant.hydraulics.piston_dry_velocity_mps), "m/s", 1e-6, 1e-2, "regularisation speed of the dry friction"),
    KD("hydraulics", "running_clearance_m", offsetof(scenario_file_t, sc.plant.hydraulics.running_clearance_m), "m", 0, 5e-3, "piston travel before the disk stack is clamped"),
    KD("hydraulics", "return_spring_npm", offsetof(scenario_file_t, sc.plant.hydraulics.return_spring_npm), "N/m", 0, 1e7, "retraction spring stiffness"),
    KD("hydraulics", "return_spring_preload_n", offsetof(scenario_file_t, sc.plant.hydraulics.return_spring_preload_n), "N", 0, 5e4, "retraction spring force at piston zero"),
    KD("hydraulics", "stack_stiffness_npm", offsetof(scenario_file_t, sc.plant.hydraulics.stack_stiffness_npm), "N/m", 1e6, 1e10, "disk-stack stiffness once clamped"),
    KD("hydraulics", "piston_travel_max_m", offsetof(scenario_file_t, sc.plant.hydraulics.piston_travel_max_m), "m", 1e-3, 0.05, "piston stop (end of travel)"),
    KD("brake", "torque_gain_nmppa", offsetof(scenario_file_t, sc.plant.brake.torque_gain_nmppa), "N m/Pa", 1e-4, 0.1, "torque per Pa of equivalent clamp pressure (all wheels)"),
    KD("brake", "hysteresis_pa", offsetof(scenario_file_t, sc.plant.brake.hysteresis_pa), "Pa", 0, 3e6, "half-width of the play operator on clamp pressure"),
    KD("brake", "torque_capacity_nm", offsetof(scenario_file_t, sc.plant.brake.torque_capacity_nm), "N m", 1e3, 1e6, "maximum torque of all braked wheels"),
    KD("environment", "gravity_mps2", offsetof(scenario_file_t, sc.plant.env.gravity_mps2), "m/s^2", 9.7, 9.9, "free-fall acceleration g"),
    KD("environment", "air_density_kgpm3", offsetof(scenario_file_t, sc.plant.env.air_density_kgpm3), "kg/m^3", 0.5, 1.4, "air density rho"),
    KD("environment", "headwind_mps", offsetof(scenario_file_t, sc.plant.env.headwind_mps), "m/s", -20, 40, "head wind (positive against the motion)"),
    KB("touchdown", "on_ground", offsetof(scenario_file_t, sc.initial.on_ground), "true = start in static equilibrium on both gears at theta 0"),
    KD("touchdown", "main_gear_height_m", offsetof(scenario_file_t, sc.initial.main_gear_height_m), "m", 0, 10, "main wheel bottom above the runway (ignored on ground)"),
    KD("touchdown", "ground_speed_mps", offsetof(scenario_file_t, sc.initial.ground_speed_mps), "m/s", 0, 120, "forward ground speed"),
    KD("touchdown", "sink_rate_mps", offsetof(scenario_file_t, sc.initial.sink_rate_mps), "m/s", 0, 4, "descent rate, positive down (ignored on ground)"),
    KD("touchdown", "pitch_rad", offsetof(scenario_file_t, sc.initial.pitch_rad), "rad", -0.1, 0.25, "pitch attitude (ignored on ground)"),
    KB("touchdown", "wheels_spun_up", offsetof(scenario_file_t, sc.initial.wheels_spun_up), "true = wheels start rolling at ground speed (no spin-up)"),
    KD("sim", "control_period_s", offsetof(scenario_file_t, sc.sim.control_period_s), "s", 0.0005, 0.02, "ABS control period (whole us)"),
    KI("sim", "plant_substeps", offsetof(scenario_file_t, sc.sim.plant_substeps), "-", 1, 100, "plant steps per control period"),
    KD("sim", "max_time_s", offsetof(scenario_file_t, sc.sim.max_time_s), "s", 1, 1000, "end of run if not stopped"),
    KD("sim", "stop_speed_mps", offsetof(scenario_file_t, sc.sim.stop_speed_mps), "m/s", 0.1, 10, "\"stopped\" below this ground speed"),
    KI("sim", "trace_decimation", offsetof(scenario_file_t, sc.sim.trace_decimation), "-", 1, 100000, "control periods per trace row"),
    KD("sim", "locked_slip", offsetof(scenario_file_t, sc.sim.locked_slip), "-", 0.5, 1, "a wheel is locked above this slip ..."),
    KD("sim", "locked_min_speed_mps", offsetof(scenario_file_t, sc.sim.locked_min_speed_mps), "m/s", 0, 50, "... while ground speed is above this"),
    KD("sim", "locked_min_time_s", offsetof(scenario_file_t, sc.sim.locked_min_time_s), "s", 0, 10, "wheels_locked flag when locked longer than this"),
    KD("pedal", "fraction", offsetof(scenario_file_t, sc.pedal.fraction), "-", 0, 1, "pedal travel (1 = full demand = supply pressure)"),
    KD("pedal", "apply_time_s", offsetof(scenario_file_t, sc.pedal.apply_time_s), "s", 0, 60, "start of application after main-gear touchdown"),
    KB("pedal", "before_touchdown", offsetof(scenario_file_t, sc.pedal.before_touchdown), "true = pedal already pressed from the start of the run (apply_time ignored)"),
    KD("pedal", "ramp_time_s", offsetof(scenario_file_t, sc.pedal.ramp_time_s), "s", 0, 10, "travel from 0 to fraction"),
    KI("io", "wheel_pulses_per_rev", offsetof(scenario_file_t, sc.io.wheel_pulses_per_rev), "-", 1, 65535, "main-wheel sensor teeth"),
    KI("io", "nose_pulses_per_rev", offsetof(scenario_file_t, sc.io.nose_pulses_per_rev), "-", 1, 65535, "nose-wheel sensor teeth"),
    KD("io", "pressure_full_scale_pa", offsetof(scenario_file_t, sc.io.pressure_full_scale_pa), "Pa", 1e6, 6.5e7, "transducer span (ADC 1023)"),
    KD("io", "wow_stroke_m", offsetof(scenario_file_t, sc.io.wow_stroke_m), "m", 0, 0.3, "WOW discrete when the main strut is compressed beyond"),
    KB("io", "abs_switch", offsetof(scenario_file_t, sc.io.abs_switch), "crew antiskid switch at start: true armed, false off"),
    KD("faults", "nose_sensor_fail_time_s", offsetof(scenario_file_t, sc.faults.nose_sensor_fail_time_s), "s", -1, 1000, "nose-wheel sensor dead from this time (FM-07; < 0 = never)"),
    KD("faults", "main_sensor_fail_time_s", offsetof(scenario_file_t, sc.faults.main_sensor_fail_time_s), "s", -1, 1000, "main-wheel sensor dead from this time (FM-01; < 0 = never)"),
    KD("faults", "pressure_saturate_time_s", offsetof(scenario_file_t, sc.faults.pressure_saturate_time_s), "s", -1, 1000, "pressure ADC stuck at 1023 from this time (FM-11; < 0 = never)"),
    KD("faults", "abs_switch_off_time_s", offsetof(scenario_file_t, sc.faults.abs_switch_off_time_s), "s", -1, 1000, "crew switches antiskid off at this time (FM-21; < 0 = never)"),
    KD("faults", "main_sensor_stuck_time_s", offsetof(scenario_file_t, sc.faults.main_sensor_stuck_time_s), "s", -1, 1000, "main-wheel pulse count frozen at its last value from this time (FM-02; < 0 = never)"),
    KD("faults", "nose_sensor_stuck_time_s", offsetof(scenario_file_t, sc.faults.nose_sensor_stuck_time_s), "s", -1, 1000, "nose-wheel pulse count frozen at its last value from this time (FM-08; < 0 = never)"),
    KD("faults", "pressure_zero_time_s", offsetof(scenario_file_t, sc.faults.pressure_zero_time_s), "s", -1, 1000, "pressure ADC reads 0 from this time (FM-10; < 0 = never)"),
    KD("faults", "pressure_stuck_time_s", offsetof(scenario_file_t, sc.faults.pressure_stuck_time_s), "s", -1, 1000, "pressure ADC frozen at its last value from this time (FM-13; < 0 = never)"),
    KD("faults", "pedal_stuck_time_s", offsetof(scenario_file_t, sc.faults.pedal_stuck_time_s), "s", -1, 1000, "pedal transducer A's ADC frozen at its last value from this time (FM-14; < 0 = never)"),
    KD("faults", "wow_stuck_air_time_s", offsetof(scenario_file_t, sc.faults.wow_stuck_air_time_s), "s", -1, 1000, "WOW discrete reads air (0) from this time (FM-18; < 0 = never)"),
    KD("faults", "wow_stuck_ground_time_s", offsetof(scenario_file_t, sc.faults.wow_stuck_ground_time_s), "s", -1, 1000, "WOW discrete reads ground (1) from this time (FM-19; < 0 = never)"),
    KD("faults", "valve_stuck_time_s", offsetof(scenario_file_t, sc.faults.valve_stuck_time_s), "s", -1, 1000, "servo valve holds the pressure command of the last period from this time (FM-24; < 0 = never)"),
    KD("faults", "valve_open_time_s", offsetof(scenario_file_t, sc.faults.valve_open_time_s), "s", -1, 1000, "servo valve stuck open to supply from this time (FM-25; < 0 = never)"),
    KD("faults", "valve_closed_time_s", offsetof(scenario_file_t, sc.faults.valve_closed_time_s), "s", -1, 1000, "servo valve stuck closed to return from this time (FM-26; < 0 = never)"),
    KD("faults", "missed_period_time_s", offsetof(scenario_file_t, sc.faults.missed_period_time_s), "s", -1, 1000, "the unit misses the first control period at or after this time: the valve keeps its command, the next frame counts two periods of pulses (FM-35; < 0 = never)"),
    KD("faults", "unit_reset_time_s", offsetof(scenario_file_t, sc.faults.unit_reset_time_s), "s", -1, 1000, "the unit is reset at the first control period at or after this time: a warm restart (abs_restart) or, with unit_reset_warm = 0, a power-up (abs_init) (FM-36; < 0 = never)"),
    KD("faults", "inop_stuck_off_time_s", offsetof(scenario_file_t, sc.faults.inop_stuck_off_time_s), "s", -1, 1000, "the antiskid-inop annunciation reads off from this time, whatever the unit drives (FM-39; < 0 = never)"),
    KD("faults", "main_sensor_dropout_time_s", offsetof(scenario_file_t, sc.faults.main_sensor_dropout_time_s), "s", -1, 1000, "main-wheel sensor signal drops out intermittently from this time: the pulses during each dropout are lost (FM-03; < 0 = never)"),
    KD("faults", "main_sensor_noise_time_s", offsetof(scenario_file_t, sc.faults.main_sensor_noise_time_s), "s", -1, 1000, "spurious main-wheel pulses (interference) are counted from this time (FM-04; < 0 = never)"),
    KD("faults", "nose_sensor_noise_time_s", offsetof(scenario_file_t, sc.faults.nose_sensor_noise_time_s), "s", -1, 1000, "spurious nose-wheel pulses (interference) are counted from this time (FM-09; < 0 = never)"),
    KD("faults", "pedal_open_time_s", offsetof(scenario_file_t, sc.faults.pedal_open_time_s), "s", -1, 1000, "pedal transducer A open circuit from this time: the ADC input is pulled down and reads 0, below the live zero (FM-15; < 0 = never)"),
    KD("faults", "wow_invalid_time_s", offsetof(scenario_file_t, sc.faults.wow_invalid_time_s), "s", -1, 1000, "WOW discrete reads wow_invalid_value, neither air nor ground, from this time (FM-20; < 0 = never)"),
    KD("faults", "supply_loss_time_s", offsetof(scenario_file_t, sc.faults.supply_loss_time_s), "s", -1, 1000, "hydraulic supply lost from this time: the supply pressure decays to the return pressure (FM-28; < 0 = never)"),
    KD("faults", "supply_reduced_time_s", offsetof(scenario_file_t, sc.faults.supply_reduced_time_s), "s", -1, 1000, "hydraulic supply pressure falls to supply_reduced_pa from this time (FM-29; < 0 = never)"),
    KD("faults", "brake_leak_time_s", offsetof(scenario_file_t, sc.faults.brake_leak_time_s), "s", -1, 1000, "the brake line leaks to the return from this time; the fluid lost empties the reservoir, then the supply is lost (FM-31; < 0 = never)"),
    KD("faults", "pedal_b_stuck_time_s", offsetof(scenario_file_t, sc.faults.pedal_b_stuck_time_s), "s", -1, 1000, "pedal transducer B's ADC frozen at its last value from this time (FM-14; < 0 = never)"),
    KD("faults", "pedal_b_open_time_s", offsetof(scenario_file_t, sc.faults.pedal_b_open_time_s), "s", -1, 1000, "pedal transducer B open circuit from this time: reads 0 (FM-15; < 0 = never)"),
    KD("faults", "pressure_offset_time_s", offsetof(scenario_file_t, sc.faults.pressure_offset_time_s), "s", -1, 1000, "pressure transducer reads pressure_offset_pa + pressure_drift_paps x (t - onset) off the true pressure from this time, before the ADC (FM-12; < 0 = never)"),
    KD("faults", "abs_switch_stuck_armed_time_s", offsetof(scenario_file_t, sc.faults.abs_switch_stuck_armed_time_s), "s", -1, 1000, "antiskid switch discrete reads armed (1) from this time, whatever the crew selects (FM-22; < 0 = never)"),
    KD("faults", "valve_dac_stuck_time_s", offsetof(scenario_file_t, sc.faults.valve_dac_stuck_time_s), "s", -1, 1000, "valve drive DAC output holds the count of the last period (or valve_dac_stuck_count) from this time, whatever the unit writes (FM-38; < 0 = never)"),
    KD("faults", "fault_discretes_lost_time_s", offsetof(scenario_file_t, sc.faults.fault_discretes_lost_time_s), "s", -1, 1000, "the fault discretes read 0 at the aircraft from this time, whatever the unit drives (FM-41; < 0 = never)"),
    KD("faults", "inop_stuck_on_time_s", offsetof(scenario_file_t, sc.faults.inop_stuck_on_time_s), "s", -1, 1000, "the antiskid-inop annunciation reads on from this time, whatever the unit drives (FM-40: a false annunciation; < 0 = never)"),
    KD("faults", "param_corrupt_time_s", offsetof(scenario_file_t, sc.faults.param_corrupt_time_s), "s", -1, 1000, "one field of the unit's parameter memory (RAM) is corrupted at the first control period at or after this time: param_corrupt_row's field XOR param_corrupt_xor (FM-37; < 0 = never)"),
    KD("faults", "fault_discretes_stuck_time_s", offsetof(scenario_file_t, sc.faults.fault_discretes_stuck_time_s), "s", -1, 1000, "the fault discretes read fault_discretes_stuck_value at the aircraft from this time, whatever the unit drives (FM-41 stuck; < 0 = never)"),
    KD("faults", "pedal_noise_time_s", offsetof(scenario_file_t, sc.faults.pedal_noise_time_s), "s", -1, 1000, "pedal transducer A reads uniform noise of +-pedal_noise_counts about its count from this time (FM-16; < 0 = never)"),
    KD("faults", "pedal_overrange_time_s", offsetof(scenario_file_t, sc.faults.pedal_overrange_time_s), "s", -1, 1000, "pedal transducer A's ADC word reads pedal_overrange_count, above the 10-bit range, from this time (FM-17; < 0 = never)"),
    KD("faults", "abs_switch_invalid_time_s", offsetof(scenario_file_t, sc.faults.abs_switch_invalid_time_s), "s", -1, 1000, "the antiskid switch byte reads abs_switch_invalid_value, neither off nor armed, from this time (FM-23; < 0 = never)"),
    KD("faults", "return_blocked_time_s", offsetof(scenario_file_t, sc.faults.return_blocked_time_s), "s", -1, 1000, "the return line is partly blocked from this time: the brake releases only down to return_blocked_pa (FM-30; < 0 = never)"),
    KI("faults", "fault_seed", offsetof(scenario_file_t, sc.fault_params.fault_seed), "-", 0, 999999999, "seed of the random fault models (dropout gaps, spurious pulses)"),
    KD("faults", "main_sensor_dropout_s", offsetof(scenario_file_t, sc.fault_params.main_sensor_dropout_s), "s", 1e-5, 1, "length of one dropout of the main-wheel sensor signal"),
    KD("faults", "main_sensor_dropout_gap_s", offsetof(scenario_file_t, sc.fault_params.main_sensor_dropout_gap_s), "s", 1e-4, 100, "mean time with the signal present between two dropouts (exponentially distributed)"),
    KD("faults", "main_sensor_noise_rate_hz", offsetof(scenario_file_t, sc.fault_params.main_sensor_noise_rate_hz), "Hz", 1, 1e6, "mean rate of spurious main-wheel pulses (Poisson)"),
    KD("faults", "nose_sensor_noise_rate_hz", offsetof(scenario_file_t, sc.fault_params.nose_sensor_noise_rate_hz), "Hz", 1, 1e6, "mean rate of spurious nose-wheel pulses (Poisson)"),
    KI("faults", "wow_invalid_value", offsetof(scenario_file_t, sc.fault_params.wow_invalid_value), "-", 2, 255, "the byte the WOW discrete reads while invalid"),
    KD("faults", "supply_loss_tau_s", offsetof(scenario_file_t, sc.fault_params.supply_loss_tau_s), "s", 0, 60, "time constant of the supply decay after a loss (accumulator bleed-down; 0 = at once)"),
    KD("faults", "supply_reduced_pa", offsetof(scenario_file_t, sc.fault_params.supply_reduced_pa), "Pa", 0, 4e7, "supply pressure after the reduction (below [hydraulics] supply_pressure_pa)"),
    KD("faults", "brake_leak_flow_m3ps", offsetof(scenario_file_t, sc.fault_params.brake_leak_flow_m3ps), "m^3/s", 1e-7, 1e-2, "leak flow with the nominal supply pressure across the leak (orifice: flow ~ sqrt of the pressure)"),
    KD("faults", "brake_leak_fluid_m3", offsetof(scenario_file_t, sc.fault_params.brake_leak_fluid_m3), "m^3", 1e-5, 1, "fluid the system can lose through the leak before the pump runs dry"),
    KI("faults", "unit_reset_warm", offsetof(scenario_file_t, sc.fault_params.unit_reset_warm), "-", 0, 1, "1: the injected reset keeps the unit's retained failure record (a watchdog or brown-out reset, SR-22); 0: the record is lost too (a power interruption: the unit starts as at power-up); the linked unit only (an external unit restarts as it is built; the bench's emulated unit keeps it)"),
    KD("faults", "pressure_offset_pa", offsetof(scenario_file_t, sc.fault_params.pressure_offset_pa), "Pa", -6.5e7, 6.5e7, "pressure transducer zero shift, signed (reading minus truth): -1.5 MPa, 6 % of the 25 MPa span, is a zero shifted by an over-pressure or a drifted bridge reference, reading low (the direction that lowers the skid-onset pressure) by more than the unit's 1 MPa disagreement tolerance"),
    KD("faults", "pressure_drift_paps", offsetof(scenario_file_t, sc.fault_params.pressure_drift_paps), "Pa/s", -1e7, 1e7, "pressure transducer drift, signed, Pa per s since the onset, added to the offset (0: the default fault is a steady shift; -1e5 adds 1.5 MPa in 15 s)"),
    KI("faults", "valve_dac_stuck_count", offsetof(scenario_file_t, sc.fault_params.valve_dac_stuck_count), "-", -1, 4095, "the count the stuck valve DAC holds: -1 = the count of the last period before the onset (a frozen output latch), 0..4095 a count of its own (a shorted bit pattern)"),
    KD("faults", "missed_period_repeat_s", offsetof(scenario_file_t, sc.fault_params.missed_period_repeat_s), "s", 0, 100, "after the first missed period, the unit misses another one every this long (an overrunning task; 0 = the first only)"),
    KI("faults", "param_corrupt_row", offsetof(scenario_file_t, sc.fault_params.param_corrupt_row), "-", 0, 37, "the corrupted parameter: its row in abs_param_table.h, 0-based (14 = decel_enter_mmps2; `skidproof keys` lists the [abs] keys in that order)"),
    KI("faults", "param_corrupt_xor", offsetof(scenario_file_t, sc.fault_params.param_corrupt_xor), "-", 1, 65535, "the bits flipped in that field (32768 makes the default decel_enter of 40 m/s^2 7.2 m/s^2, inside the accepts: every braking deceleration then reads as a skid)"),
    KI("faults", "fault_discretes_stuck_value", offsetof(scenario_file_t, sc.fault_params.fault_discretes_stuck_value), "-", 0, 255, "the word the stuck fault discretes read (each bit one line)"),
    KI("faults", "pedal_noise_counts", offsetof(scenario_file_t, sc.fault_params.pedal_noise_counts), "-", 1, 1023, "amplitude of the pedal noise, ADC counts (100 is 12 % of the 819-count span, above SR-21's 81-count disagreement tolerance)"),
    KI("faults", "pedal_overrange_count", offsetof(scenario_file_t, sc.fault_params.pedal_overrange_count), "-", 1024, 65535, "the word the over- ADC reads (a stuck bit above the ten the converter drives)"),
    KI("faults", "abs_switch_invalid_value", offsetof(scenario_file_t, sc.fault_params.abs_switch_invalid_value), "-", 2, 255, "the byte the antiskid switch reads while invalid"),
    KD("faults", "return_blocked_pa", offsetof(scenario_file_t, sc.fault_params.return_blocked_pa), "Pa", 0, 4e7, "pressure behind a partly blocked return line, the lowest the brake releases to (below [hydraulics] supply_pressure_pa; 2 MPa is ten times the nominal return)"),
    /* END GENERATED ROWS */
};

const size_t scenario_key_count = sizeof scenario_keys / sizeof scenario_keys[0];
