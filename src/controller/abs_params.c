/* abs_params.c -- the defaults of the anti-skid parameters (their values
 * and reasons: abs_param_table.h). */
#include "abs_params.h"

#define ABS_PARAM_SET_DEFAULT(g, f, t, k, lo, hi, o, def, ...) p->f = (t)(def);

void abs_params_default(abs_params_t *p, const abs_io_config_t *io)
{
    /* The thresholds are physical (mm/s, mm/s^2, kPa/s, ms); abs_init
     * derives their per-period and per-count forms from io. io is stored
     * last: its equality is then the last store's, with no frame argument
     * over one store per table row (stored first, it timed out once the
     * table had grown to 34 rows). */
    ABS_PARAM_TABLE(ABS_PARAM_SET_DEFAULT)
    p->io = *io;
}
