/*
 * test_io_hil_unit.c -- the unit's session logic (src/io/hil_unit.c), the
 * part the host unit and the PIL firmware share: HELLO configures with
 * the flashed parameters and HELLO's io and answers CONFIG with the
 * parameter-set identity; FRAME runs the step and answers OUTPUT with the
 * unit's view; RESET before an accepted HELLO, a FRAME before it, a
 * message of the other direction and a request out of sequence are
 * refused with their codes; BYE ends with nothing to send; the clock hook
 * is read around the step and survives a new session.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "hil_params_id.h"
#include "hil_unit.h"
#include "scenario.h"

static uint32_t g_ticks;
static uint32_t fake_clock(void)
{
    return g_ticks += 7u;
}

static hil_msg_t request(uint8_t type, uint32_t seq, uint32_t period)
{
    hil_msg_t m;
    memset(&m, 0, sizeof m);
    m.type = type;
    m.seq = seq;
    m.period = period;
    return m;
}

static void session(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    static hil_unit_t u;
    memset(&u, 0, sizeof u);
    u.clock = fake_clock;
    hil_unit_start(&u);
    assert_ptr_equal(u.clock, fake_clock); /* kept by a new session */
    hil_msg_t rep;
    hil_msg_t m = request(HIL_MSG_RESET, 0, 0);
    assert_int_equal(hil_unit_answer(&u, &sc.abs, &m, &rep), HIL_ERR_UNEXPECTED);
    hil_unit_start(&u);
    m = request(HIL_MSG_FRAME, 0, 0);
    assert_int_equal(hil_unit_answer(&u, &sc.abs, &m, &rep), HIL_ERR_UNEXPECTED);
    hil_unit_start(&u);
    m = request(HIL_MSG_HELLO, 0, 0);
    m.io = sc.abs.io;
    assert_int_equal(hil_unit_answer(&u, &sc.abs, &m, &rep), HIL_OK);
    assert_int_equal(rep.type, HIL_MSG_CONFIG);
    assert_int_equal(rep.config.init_rc, 0);
    assert_int_equal(rep.config.params_id, hil_params_id(&sc.abs));
    assert_int_equal(rep.config.param_count, hil_param_count());
    m = request(HIL_MSG_FRAME, 1, 0);
    assert_int_equal(hil_unit_answer(&u, &sc.abs, &m, &rep), HIL_OK);
    assert_int_equal(rep.type, HIL_MSG_OUTPUT);
    assert_int_equal(rep.seq, 1);
    assert_int_equal(u.step_end - u.step_start, 7u); /* read just around the step */
    m = request(HIL_MSG_RESET, 2, 1);
    assert_int_equal(hil_unit_answer(&u, &sc.abs, &m, &rep), HIL_OK);
    assert_int_equal(rep.type, HIL_MSG_CONFIG);
    m = request(HIL_MSG_OUTPUT, 3, 1); /* the other direction */
    assert_int_equal(hil_unit_answer(&u, &sc.abs, &m, &rep), HIL_ERR_UNEXPECTED);
    m = request(HIL_MSG_FRAME, 9, 1); /* out of sequence: 4 expected */
    assert_int_equal(hil_unit_answer(&u, &sc.abs, &m, &rep), HIL_ERR_SEQUENCE);
    hil_unit_start(&u);
    m = request(HIL_MSG_BYE, 0, 0);
    assert_int_equal(hil_unit_answer(&u, &sc.abs, &m, &rep), HIL_OK);
    assert_int_equal(rep.type, 0);
    hil_unit_error(&m, HIL_ERR_CRC, &rep);
    assert_int_equal(rep.type, HIL_MSG_ERROR);
    assert_int_equal(rep.error_code, HIL_ERR_CRC);
    hil_unit_error(NULL, HIL_ERR_MAGIC, &rep);
    assert_int_equal(rep.seq, 0);
}

/* A HELLO whose io abs_init refuses: CONFIG says so, FRAME is then refused. */
static void refused_configuration(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    static hil_unit_t u;
    memset(&u, 0, sizeof u);
    hil_unit_start(&u);
    hil_msg_t rep;
    hil_msg_t m = request(HIL_MSG_HELLO, 0, 0);
    m.io = sc.abs.io;
    m.io.period_us = 0;
    assert_int_equal(hil_unit_answer(&u, &sc.abs, &m, &rep), HIL_OK);
    assert_int_not_equal(rep.config.init_rc, 0);
    m = request(HIL_MSG_FRAME, 1, 0);
    assert_int_equal(hil_unit_answer(&u, &sc.abs, &m, &rep), HIL_ERR_UNEXPECTED);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(session),
        cmocka_unit_test(refused_configuration),
    };
    return cmocka_run_group_tests_name("io_hil_unit", tests, NULL, NULL);
}
