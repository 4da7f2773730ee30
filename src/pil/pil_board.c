/* pil_board.c -- see pil_board.h. */
#include "pil_board.h"

#define REG(a) (*(volatile uint32_t *)(a))
#define UART_DATA(b) REG((b) + 0x000u)
#define UART_STATE(b) REG((b) + 0x004u)
#define UART_CTRL(b) REG((b) + 0x008u)
#define UART_BAUDDIV(b) REG((b) + 0x010u)
#define UART_STATE_TXFULL 0x1u
#define UART_STATE_RXFULL 0x2u

#define SYST_CSR REG(0xE000E010u)
#define SYST_RVR REG(0xE000E014u)
#define SYST_CVR REG(0xE000E018u)

void pil_uart_init(uint32_t base)
{
    UART_BAUDDIV(base) = 25000000u / 115200u;
    UART_CTRL(base) = 0x3u; /* TX and RX enable */
}

uint8_t pil_uart_get(uint32_t base)
{
    while ((UART_STATE(base) & UART_STATE_RXFULL) == 0u) {
    }
    return (uint8_t)(UART_DATA(base) & 0xFFu);
}

void pil_uart_put(uint32_t base, uint8_t c)
{
    while ((UART_STATE(base) & UART_STATE_TXFULL) != 0u) {
    }
    UART_DATA(base) = c;
}

void pil_uart_write(uint32_t base, const uint8_t *b, uint32_t n)
{
    for (uint32_t i = 0; i < n; i++) {
        pil_uart_put(base, b[i]);
    }
}

void pil_uart_puts(uint32_t base, const char *s)
{
    while (*s != '\0') {
        pil_uart_put(base, (uint8_t)*s++);
    }
}

void pil_uart_putu(uint32_t base, uint32_t v)
{
    char d[10];
    int n = 0;
    do {
        d[n++] = (char)('0' + v % 10u);
        v /= 10u;
    } while (v != 0u && n < 10);
    while (n > 0) {
        pil_uart_put(base, (uint8_t)d[--n]);
    }
}

void pil_tick_init(void)
{
    SYST_RVR = PIL_TICK_MASK;
    SYST_CVR = 0u;
    SYST_CSR = 0x5u; /* enable, processor clock, no interrupt */
}

uint32_t pil_tick_now(void)
{
    return PIL_TICK_MASK - (SYST_CVR & PIL_TICK_MASK);
}

uint32_t pil_tick_calibrate(uint32_t n)
{
    uint32_t t0 = pil_tick_now();
    __asm__ volatile("1: subs %0, %0, #1\n\t"
                     "bne 1b"
                     : "+r"(n)
                     :
                     : "cc");
    return (pil_tick_now() - t0) & PIL_TICK_MASK;
}
