/*
 * pil_main.h -- the processor-in-the-loop firmware: the proved controller
 * (src/controller, the same sources as abs_unit = on) behind the HIL
 * protocol (src/io/hil_codec.c decodes, src/io/hil_unit.c answers) on a
 * Cortex-M3, reading frames from UART0 and writing the replies back; a
 * line per session on UART1 with the cost of abs_exec_step in SysTick
 * ticks and the stack's high-water mark (docs/pil.md).
 */
#ifndef SKIDPROOF_PIL_MAIN_H
#define SKIDPROOF_PIL_MAIN_H

#define PIL_STACK_PAINT 0x5AFE57ACu /* what an unused stack word holds */

__attribute__((noreturn)) void pil_main(void);

#endif /* SKIDPROOF_PIL_MAIN_H */
