/*
 * brake_limit.h -- the torque the plant's own hydraulic brake produces at
 * rest under a constant brake pressure (docs/model.md "Metrics"): the
 * ceiling of every unit, the ideal oracle's included, and the line between
 * tyre-limited braking (the antiskid's job) and torque-limited braking.
 */
#ifndef SKIDPROOF_BRAKE_LIMIT_H
#define SKIDPROOF_BRAKE_LIMIT_H

#include "plant_params.h"

/* Steady apply-branch torque of all braked wheels at brake pressure
 * pressure_pa, N m: the piston at rest (the smooth dry friction vanishes)
 * balances P A against the return spring and the disk stack; the clamp
 * pressure k_stack (x - clearance) / A less the hysteresis half-width,
 * times the torque gain, within [0, torque_capacity_nm]. */
double brake_static_torque_nm(const plant_params_t *p, double pressure_pa);

#endif /* SKIDPROOF_BRAKE_LIMIT_H */
