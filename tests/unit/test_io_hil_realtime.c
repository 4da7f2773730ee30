/*
 * test_io_hil_realtime.c -- real-time mode of an external unit
 * (docs/protocol.md "Real time").
 *
 * The timing record: nearest-rank quantiles of the 1 us histogram.
 * The simulator (src/sim/sim.c) with a scripted unit: a missed deadline
 * holds the unit's last output, as a servo amplifier holds its command; a
 * lost unit is not called again and the brake is in its safe state (pedal
 * to valve, antiskid inop) for the rest of the run, which completes.
 * The client (src/io/hil_client.c) against a fake unit in a child process,
 * paced at 50 ms a period (pace 0.04) so that a loaded machine does not
 * make a reply late by itself: a reply 1.5 periods late is a missed
 * deadline, dropped when it comes, and the stream stays in step (the next
 * period gets its own reply); a unit that stops answering is lost after
 * lost_after misses in a row; the record counts periods, misses, late
 * replies and one jitter and response sample per period; summary.json
 * carries it.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <signal.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cmocka.h>

#include "hil_client.h"
#include "hil_fake.h"
#include "hil_params_id.h"
#include "hil_server.h"
#include "hil_stats.h"
#include "hil_transport.h"
#include "scenario_ini.h"
#include "summary_json.h"

#define SOCK(d) (&(hil_link_t){.fd = (d)})

static void quantiles(void **state)
{
    (void)state;
    static hil_hist_t h;
    hil_hist_clear(&h);
    assert_int_equal(hil_hist_quantile(&h, 0.5), -1);
    assert_int_equal(h.max_us, -1);
    for (int v = 1; v <= 100; v++) {
        hil_hist_add(&h, v);
    }
    assert_int_equal(hil_hist_quantile(&h, 0.50), 50);
    assert_int_equal(hil_hist_quantile(&h, 0.99), 99);
    assert_int_equal(hil_hist_quantile(&h, 1.0), 100);
    assert_int_equal(hil_hist_quantile(&h, 0.001), 1);
    hil_hist_add(&h, -5); /* counts as 0 */
    assert_int_equal(hil_hist_quantile(&h, 0.001), 0);
    hil_hist_add(&h, 10000000); /* above the bins: only max and the top rank see it */
    assert_int_equal(h.over, 1);
    assert_int_equal(h.max_us, 10000000);
    assert_int_equal(hil_hist_quantile(&h, 1.0), 10000000);
    assert_int_equal(hil_hist_quantile(&h, 0.5), 50);
}

/* A scripted unit: replies with valve_dac 1000 + period and situation 5,
 * misses periods 50..52, is lost at period 100. */
typedef struct script {
    long calls;
    uint32_t last_period;
} script_t;

#define LOST_AT 100u

static int script_init(void *ctx, const abs_params_t *p, char *err, size_t len)
{
    (void)ctx;
    (void)p;
    (void)err;
    (void)len;
    return 0;
}

static int script_reset(void *ctx, uint32_t period, char *err, size_t len)
{
    (void)ctx;
    (void)period;
    (void)err;
    (void)len;
    return 0;
}

static int script_step(void *ctx, uint32_t period, const abs_frame_t *in, const abs_exec_in_t *x,
                       abs_output_t *out, sim_unit_view_t *view, char *err, size_t len)
{
    script_t *s = ctx;
    (void)in;
    (void)x;
    (void)view;
    (void)err;
    (void)len;
    s->calls++;
    s->last_period = period;
    if (period >= 50u && period <= 52u) {
        return SIM_UNIT_MISSED;
    }
    if (period == LOST_AT) {
        return SIM_UNIT_LOST;
    }
    out->valve_dac = (uint16_t)(1000u + period);
    out->situation = 5u;
    return 0;
}

typedef struct rows {
    double valve_pa[400];
    uint32_t situation[400];
    uint32_t inop[400];
    double t[400];
    int n;
} rows_t;

static int keep_row(const sim_trace_row_t *r, void *ctx)
{
    rows_t *k = ctx;
    if (k->n < 400) {
        k->valve_pa[k->n] = r->valve_command_pa;
        k->situation[k->n] = r->situation;
        k->inop[k->n] = r->antiskid_inop;
        k->t[k->n] = r->time_s;
        k->n++;
    }
    return 0;
}

static void sim_holds_then_safe_state(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    sc.abs_unit = SIM_ABS_ON;
    sc.sim.trace_decimation = 1;
    sc.sim.max_time_s = 1.0;
    script_t s = {0, 0};
    sim_unit_ops_t ops = {&s, script_init, script_step, script_reset};
    static rows_t rows;
    static sim_summary_t sum;
    char err[256];
    int rc = sim_run_single_with_unit(&sc, &ops, keep_row, &rows, &sum, err, sizeof err);
    if (rc != SIM_OK) {
        fail_msg("%s", err);
    }
    /* row k is the state after control period k */
    assert_true(rows.n > 300);
    for (int k = 50; k <= 52; k++) {
        assert_true(rows.valve_pa[k] == rows.valve_pa[49]); /* period 49's command held */
        assert_int_equal(rows.situation[k], 5);
    }
    assert_true(rows.valve_pa[49] != rows.valve_pa[48]); /* the script's commands change */
    assert_true(rows.valve_pa[53] != rows.valve_pa[49]); /* period 53: a new reply */
    assert_int_equal(s.last_period, LOST_AT); /* not called after it was lost */
    assert_int_equal(s.calls, (long)LOST_AT + 1);
    assert_int_equal(rows.inop[LOST_AT - 1], 0);
    for (int k = (int)LOST_AT; k < rows.n; k++) {
        assert_int_equal(rows.inop[k], 1);
        assert_int_equal(rows.situation[k], 0);
    }
    assert_int_equal(sum.unit_missed_periods, 4);
    assert_true(sum.unit_lost_time_s > 0.19 && sum.unit_lost_time_s < 0.21); /* period 100 */
    assert_true(sum.end_time_s >= 0.999); /* the run went on to its end */
}

/* The fake unit: period k is answered with valve_dac 100 + k; SLOW_AT
 * 1.5 periods late; from STALL_AT on, nothing. */
#define WALL_PERIOD_NS 50000000LL
#define SLOW_AT 5u
#define STALL_AT 20u

static void fake_unit(int fd, uint32_t params_id)
{
    hil_link_t l = hil_link_socket(fd);
    for (;;) {
        hil_msg_t req, rep;
        if (hil_recv(&l, &req, 10000000) != HIL_OK) {
            _exit(0);
        }
        if (hil_fake_reply(&req, params_id, &rep)) {
            /* the accepting CONFIG */
        } else if (req.type == HIL_MSG_FRAME) {
            if (req.period >= STALL_AT) {
                continue;
            }
            if (req.period == SLOW_AT) {
                struct timespec t = {0, (long)(WALL_PERIOD_NS * 3 / 2)};
                (void)nanosleep(&t, NULL);
            }
            rep.type = HIL_MSG_OUTPUT;
            rep.out.valve_dac = (uint16_t)(100u + req.period);
        } else {
            _exit(0);
        }
        (void)hil_send(&l, &rep, 1000000);
    }
}

static void client_misses_drops_and_loses(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    int sv[2];
    assert_int_equal(socketpair(AF_UNIX, SOCK_STREAM, 0, sv), 0);
    (void)fflush(NULL);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        (void)close(sv[0]);
        fake_unit(sv[1], hil_params_id(&sc.abs));
    }
    (void)close(sv[1]);
    static hil_client_t c;
    sim_unit_ops_t ops;
    hil_client_attach(&c, hil_link_socket(sv[0]), 2000000, &ops);
    c.rt.on = 1;
    c.rt.period_ns = WALL_PERIOD_NS;
    c.rt.lost_after = 3;
    char err[256];
    assert_int_equal(ops.init(ops.ctx, &sc.abs, err, sizeof err), 0);
    abs_frame_t in;
    abs_exec_in_t x;
    memset(&in, 0, sizeof in);
    memset(&x, 0, sizeof x);
    int rc[STALL_AT + 3];
    uint16_t dac[STALL_AT + 3];
    for (uint32_t k = 0; k < STALL_AT + 3; k++) {
        abs_output_t out;
        sim_unit_view_t view;
        memset(&out, 0, sizeof out);
        rc[k] = ops.step(ops.ctx, k, &in, &x, &out, &view, err, sizeof err);
        dac[k] = out.valve_dac;
        if (rc[k] < 0) {
            fail_msg("period %u: %s", k, err);
        }
    }
    hil_client_close(&c);
    (void)kill(pid, SIGKILL);
    (void)waitpid(pid, NULL, 0);
    for (uint32_t k = 0; k < STALL_AT; k++) {
        if (k == SLOW_AT) {
            assert_int_equal(rc[k], SIM_UNIT_MISSED);
        } else {
            assert_int_equal(rc[k], 0);
            assert_int_equal(dac[k], 100u + k); /* its own reply: the late one was dropped */
        }
    }
    assert_int_equal(rc[STALL_AT], SIM_UNIT_MISSED);
    assert_int_equal(rc[STALL_AT + 1], SIM_UNIT_MISSED);
    assert_int_equal(rc[STALL_AT + 2], SIM_UNIT_LOST);
    assert_int_equal(c.rt.lost, 1);
    assert_int_equal(c.rt.periods, STALL_AT + 3);
    assert_int_equal(c.rt.missed, 4);
    assert_int_equal(c.rt.late_replies, 1);
    assert_int_equal(c.rt.max_consecutive, 3);
    assert_int_equal(c.rt.jitter_us.n, STALL_AT + 3);
    /* in time: every period but the slow one and the stalled ones; plus the late reply */
    assert_int_equal(c.rt.response_us.n, STALL_AT);
    assert_true(c.rt.response_us.max_us >= WALL_PERIOD_NS * 3 / 2 / 1000);

    /* the record in summary.json */
    static scenario_file_t f;
    scenario_file_default(&f);
    f.external.enabled = 1;
    f.external.mode = HIL_MODE_REALTIME;
    static sim_summary_t s;
    memset(&s, 0, sizeof s);
    s.unit_missed_periods = 4;
    s.unit_lost_time_s = 0.044;
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    assert_non_null(fp);
    assert_int_equal(summary_json_write_rt(fp, &f, NULL, &s, &c.rt), 0);
    assert_int_equal(fclose(fp), 0);
    const char *want[] = {"\"mode\": \"realtime\"", "\"missed_deadlines\": 4",
                          "\"late_replies\": 1", "\"unit_lost\": true",
                          "\"max_consecutive_misses\": 3", "\"jitter_us\"", "\"response_us\"",
                          "\"p99\""};
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
        if (strstr(buf, want[i]) == NULL) {
            fail_msg("summary.json lacks %s:\n%s", want[i], buf);
        }
    }
    free(buf);
}

/* The whole path: hil_client_open in real time against the unit server
 * (a child process, `skidproof unit`'s function) on a Unix socket, in
 * real time (2 ms a period, 1 s): the run completes with a record of every
 * period. Whether a deadline is missed depends on the machine, so it is
 * not asserted, and lost_after is at its maximum, above the run's 500
 * periods: a loaded machine cannot lose the unit and cut the run short. */
static void realtime_run_against_the_unit(void **state)
{
    (void)state;
    static scenario_file_t f;
    scenario_file_default(&f);
    f.sc.sim.max_time_s = 1.0;
    char sock[64];
    (void)snprintf(sock, sizeof sock, "/tmp/skidproof-rt-%d.sock", (int)getpid());
    pid_t pid = hil_fake_start_unit(HIL_TRANSPORT_UNIX, sock, 0, &f.sc.abs, 1);
    assert_true(pid >= 0);
    f.external.enabled = 1;
    f.external.mode = HIL_MODE_REALTIME;
    f.external.lost_after = HIL_LOST_AFTER_MAX;
    (void)snprintf(f.external.address, sizeof f.external.address, "%s", sock);
    static hil_client_t c;
    sim_unit_ops_t ops;
    char err[256];
    assert_int_equal(hil_client_open(&c, &f.external, f.sc.sim.control_period_s, &ops, err,
                                     sizeof err), 0);
    assert_int_equal(c.rt.on, 1);
    assert_int_equal(c.rt.period_ns, 2000000);
    static sim_summary_t s;
    int rc = sim_run_with_unit(&f.sc, &ops, NULL, NULL, &s, err, sizeof err);
    hil_client_close(&c);
    int st = 0;
    assert_int_equal(waitpid(pid, &st, 0), pid);
    if (rc != SIM_OK) {
        fail_msg("%s", err);
    }
    assert_int_equal(c.rt.lost, 0);
    assert_true(s.end_time_s >= 0.999); /* to the end of the run */
    assert_true(c.rt.periods >= 500);
    assert_int_equal(c.rt.jitter_us.n, (uint64_t)c.rt.periods);
    assert_int_equal(s.unit_missed_periods, c.rt.missed);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(quantiles),
        cmocka_unit_test(sim_holds_then_safe_state),
        cmocka_unit_test(client_misses_drops_and_loses),
        cmocka_unit_test(realtime_run_against_the_unit),
    };
    return cmocka_run_group_tests_name("io_hil_realtime", tests, NULL, NULL);
}
