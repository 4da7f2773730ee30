/*
 * pil_board.h -- the little of the MPS2 AN385 board the PIL firmware
 * uses: two CMSDK APB UARTs (UART0 carries the HIL protocol, UART1 the
 * firmware's record of each session) and the Cortex-M3 SysTick as a
 * free-running counter. Polled: no interrupts, no RTOS, no heap.
 */
#ifndef SKIDPROOF_PIL_BOARD_H
#define SKIDPROOF_PIL_BOARD_H

#include <stdint.h>

#define PIL_UART0 0x40004000u /* the protocol line */
#define PIL_UART1 0x40005000u /* the session record */

/* TX and RX enabled; baud divider for 115200 at the 25 MHz peripheral clock
 * (qemu does not pace the line; a board would). */
void pil_uart_init(uint32_t base);

/* Blocks until a byte has come. */
uint8_t pil_uart_get(uint32_t base);

void pil_uart_put(uint32_t base, uint8_t c);
void pil_uart_write(uint32_t base, const uint8_t *b, uint32_t n);
void pil_uart_puts(uint32_t base, const char *s);
void pil_uart_putu(uint32_t base, uint32_t v); /* decimal */

/* SysTick free-running on the processor clock: a 24-bit up-count. */
#define PIL_TICK_MASK 0x00FFFFFFu
void pil_tick_init(void);
uint32_t pil_tick_now(void);

/* Cycles of a known instruction loop, 2 n + 2 instructions, for the
 * calibration of ticks against instructions under qemu's -icount. */
uint32_t pil_tick_calibrate(uint32_t n);

#endif /* SKIDPROOF_PIL_BOARD_H */
