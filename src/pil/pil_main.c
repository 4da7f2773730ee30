/* pil_main.c -- see pil_main.h. */
#include "pil_main.h"

#include <stdint.h>

#include "abs_params.h"
#include "hil_codec.h"
#include "hil_unit.h"
#include "pil_board.h"

extern uint32_t _sstack, _estack;

/* The cost of abs_exec_step over one session. */
typedef struct pil_record {
    uint32_t requests;
    uint32_t steps;
    uint32_t ticks_min;
    uint32_t ticks_max;
    uint32_t ticks_sum;
} pil_record_t;

static hil_unit_t g_unit;
static abs_params_t g_flashed; /* the table's defaults: what this unit was built with */
static pil_record_t g_rec;
static uint32_t g_calib_ticks; /* ticks of the calibration loop */

#define PIL_CALIB_LOOPS 10000u /* 2 n + 2 instructions, pil_board.h */

static void send(const hil_msg_t *m)
{
    uint8_t b[HIL_MAX_FRAME];
    uint32_t n = (uint32_t)hil_encode(m, b, sizeof b);
    pil_uart_write(PIL_UART0, b, n);
}

/* Stack words still painted, from the bottom: the deepest use since reset. */
static uint32_t stack_used_bytes(void)
{
    const uint32_t *p = &_sstack;
    while (p < &_estack && *p == PIL_STACK_PAINT) {
        p++;
    }
    return (uint32_t)((uintptr_t)&_estack - (uintptr_t)p);
}

static void field(const char *key, uint32_t v)
{
    pil_uart_puts(PIL_UART1, key);
    pil_uart_putu(PIL_UART1, v);
}

/* One line per session, read by tools/pil/pil_run.sh. */
static void end_session(uint32_t end)
{
    field("pil-session requests=", g_rec.requests);
    field(" steps=", g_rec.steps);
    field(" ticks_min=", g_rec.steps > 0u ? g_rec.ticks_min : 0u);
    field(" ticks_max=", g_rec.ticks_max);
    field(" ticks_sum=", g_rec.ticks_sum);
    field(" stack_used=", stack_used_bytes());
    field(" end=", end);
    pil_uart_puts(PIL_UART1, "\n");
    hil_unit_start(&g_unit);
    g_rec = (pil_record_t){0u, 0u, 0xFFFFFFFFu, 0u, 0u};
}

static void note_step(void)
{
    uint32_t t = (g_unit.step_end - g_unit.step_start) & PIL_TICK_MASK;
    g_rec.steps++;
    g_rec.ticks_sum += t;
    g_rec.ticks_min = t < g_rec.ticks_min ? t : g_rec.ticks_min;
    g_rec.ticks_max = t > g_rec.ticks_max ? t : g_rec.ticks_max;
}

/* A decoded request: answered, or refused with ERROR (the session ends). */
static void serve(const hil_msg_t *req)
{
    hil_msg_t rep;
    int rc = hil_unit_answer(&g_unit, &g_flashed, req, &rep);
    if (rc != HIL_OK) {
        hil_unit_error(req, rc, &rep);
        send(&rep);
        end_session((uint32_t)rc);
        return;
    }
    if (rep.type == 0u) {
        end_session(HIL_OK); /* BYE */
        return;
    }
    if (rep.type == HIL_MSG_OUTPUT) {
        note_step();
    }
    g_rec.requests++;
    send(&rep);
}

void pil_main(void)
{
    pil_uart_init(PIL_UART0);
    pil_uart_init(PIL_UART1);
    pil_tick_init();
    g_calib_ticks = pil_tick_calibrate(PIL_CALIB_LOOPS);
    abs_io_config_t io = {0};
    abs_params_default(&g_flashed, &io); /* io: HELLO's */
    g_unit.clock = pil_tick_now;
    field("pil-boot calib_ticks=", g_calib_ticks);
    field(" calib_insns=", 2u * PIL_CALIB_LOOPS + 2u);
    pil_uart_puts(PIL_UART1, "\n");
    hil_unit_start(&g_unit);
    g_rec = (pil_record_t){0u, 0u, 0xFFFFFFFFu, 0u, 0u};
    uint8_t b[HIL_MAX_FRAME];
    size_t have = 0;
    size_t need = HIL_HEADER_SIZE;
    for (;;) {
        b[have++] = pil_uart_get(PIL_UART0);
        if (have < need) {
            continue;
        }
        int rc = HIL_OK;
        if (need == HIL_HEADER_SIZE) {
            rc = hil_header_check(b, have, &need);
            if (rc == HIL_OK && have < need) {
                continue; /* the payload and CRC follow */
            }
        }
        hil_msg_t req;
        if (rc == HIL_OK) {
            rc = hil_decode(b, have, &req);
        }
        have = 0;
        need = HIL_HEADER_SIZE;
        if (rc != HIL_OK) {
            /* out of step: say so, start again at the next HELLO */
            hil_msg_t e;
            hil_unit_error(NULL, rc, &e);
            send(&e);
            end_session((uint32_t)rc);
            continue;
        }
        serve(&req);
    }
}
