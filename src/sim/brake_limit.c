/* brake_limit.c -- see brake_limit.h. */
#include "brake_limit.h"

double brake_static_torque_nm(const plant_params_t *p, double pressure_pa)
{
    const plant_hydraulic_params_t *h = &p->hydraulics;
    /* P A = preload + k_ret x + k_stack (x - c) for x beyond the clearance */
    const double push_n = pressure_pa * h->piston_area_m2 - h->return_spring_preload_n;
    const double x_m = (push_n + h->stack_stiffness_npm * h->running_clearance_m) /
                       (h->return_spring_npm + h->stack_stiffness_npm);
    if (!(x_m > h->running_clearance_m)) {
        return 0.0; /* the stack is not reached */
    }
    const double clamp_pa = h->stack_stiffness_npm * (x_m - h->running_clearance_m) / h->piston_area_m2;
    const double t = p->brake.torque_gain_nmppa * (clamp_pa - p->brake.hysteresis_pa);
    if (!(t > 0.0)) {
        return 0.0;
    }
    return t > p->brake.torque_capacity_nm ? p->brake.torque_capacity_nm : t;
}
