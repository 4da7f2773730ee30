/*
 * test_io_hil_external.c -- the scenario keys of an external unit:
 * abs_unit = external with an [external] section loads as abs_unit = on
 * plus the connection settings; every wrong combination or value is an
 * input error naming its key.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "scenario_ini.h"
#include "test_files.h"

static char g_dir[TEST_PATH_MAX];

static int load(const char *text, scenario_file_t *f, char *err, size_t len)
{
    char path[TEST_PATH_MAX + 32];
    assert_int_equal(test_write_file(g_dir, "x_on.ini", text, path, sizeof path), 0);
    return scenario_file_load(path, f, err, len);
}

static void refused(const char *text, const char *want)
{
    static scenario_file_t f;
    char err[512];
    assert_int_equal(load(text, &f, err, sizeof err), -1);
    if (strstr(err, want) == NULL) {
        fail_msg("expected '%s' in: %s", want, err);
    }
}

static void external_loads_as_on(void **state)
{
    (void)state;
    static scenario_file_t f;
    char err[512];
    int rc = load("[scenario]\nabs_unit = external\n[external]\ntransport = tcp\n"
                  "address = 127.0.0.1:5017\ntimeout_us = 250000\nmode = lockstep\n",
                  &f, err, sizeof err);
    if (rc != 0) {
        fail_msg("%s", err);
    }
    assert_int_equal(f.sc.abs_unit, SIM_ABS_ON);
    assert_int_equal(f.external.enabled, 1);
    assert_int_equal(f.external.transport, HIL_TRANSPORT_TCP);
    assert_string_equal(f.external.address, "127.0.0.1:5017");
    assert_int_equal(f.external.timeout_us, 250000);
    assert_int_equal(f.external.mode, HIL_MODE_LOCKSTEP);
    assert_int_equal(f.external.baud, 115200);
}

static void serial_and_realtime_keys(void **state)
{
    (void)state;
    static scenario_file_t f;
    char err[512];
    int rc = load("[scenario]\nabs_unit = external\n[external]\ntransport = serial\n"
                  "address = /dev/ttyUSB0\nbaud = 921600\nmode = realtime\npace = 2.5\n"
                  "lost_after = 4\n",
                  &f, err, sizeof err);
    if (rc != 0) {
        fail_msg("%s", err);
    }
    assert_int_equal(f.external.transport, HIL_TRANSPORT_SERIAL);
    assert_string_equal(f.external.address, "/dev/ttyUSB0");
    assert_int_equal(f.external.baud, 921600);
    assert_int_equal(f.external.mode, HIL_MODE_REALTIME);
    assert_true(f.external.pace == 2.5);
    assert_int_equal(f.external.lost_after, 4);
}

static void plain_on_is_not_external(void **state)
{
    (void)state;
    static scenario_file_t f;
    char err[512];
    assert_int_equal(load("[scenario]\nabs_unit = on\n", &f, err, sizeof err), 0);
    assert_int_equal(f.external.enabled, 0);
}

static void wrong_combinations_and_values(void **state)
{
    (void)state;
    refused("[scenario]\nabs_unit = external\n", "address");
    refused("[scenario]\nabs_unit = on\n[external]\naddress = /tmp/u.sock\n", "abs_unit");
    refused("[scenario]\nabs_unit = external\n[external]\naddress = /tmp/u\ntransport = udp\n",
            "transport");
    refused("[scenario]\nabs_unit = external\n[external]\naddress = /tmp/u\nmode = fast\n",
            "mode");
    refused("[scenario]\nabs_unit = external\n[external]\naddress = /tmp/u\npace = 0\n",
            "pace");
    refused("[scenario]\nabs_unit = external\n[external]\naddress = /tmp/u\npace = 101\n",
            "pace");
    refused("[scenario]\nabs_unit = external\n[external]\naddress = /tmp/u\nlost_after = 0\n",
            "lost_after");
    refused("[scenario]\nabs_unit = external\n[external]\naddress = /tmp/u\nlost_after = 2.5\n",
            "lost_after");
    refused("[scenario]\nabs_unit = external\n[external]\naddress = /tmp/u\nbaud = 100000\n",
            "baud");
    refused("[scenario]\nabs_unit = external\n[external]\naddress = /tmp/u\ntimeout_us = 5\n",
            "timeout_us");
    refused("[scenario]\nabs_unit = external\n[external]\naddress = /tmp/u\ntimeout_us = 1e99\n",
            "timeout_us");
    refused("[scenario]\nabs_unit = external\n[external]\naddress = /tmp/u\nspeed = 9600\n",
            "speed");
}

static int setup(void **state)
{
    (void)state;
    test_make_scratch_dir(g_dir, sizeof g_dir);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    test_remove_tree(g_dir);
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(external_loads_as_on),
        cmocka_unit_test(plain_on_is_not_external),
        cmocka_unit_test(serial_and_realtime_keys),
        cmocka_unit_test(wrong_combinations_and_values),
    };
    return cmocka_run_group_tests_name("io_hil_external", tests, setup, teardown);
}
