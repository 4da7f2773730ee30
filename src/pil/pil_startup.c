/* pil_startup.c -- reset and the vector table of the PIL firmware: copy
 * .data from flash, zero .bss, paint the stack (its high-water mark is in
 * the session record), run main. Every fault stops the core in a loop of
 * its own, where a debugger sees which. */
#include <stdint.h>

#include "pil_main.h"

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _sstack, _estack;

void pil_reset(void);
void pil_fault(void);

__attribute__((noreturn)) void pil_reset(void)
{
    const uint32_t *src = &_sidata;
    for (uint32_t *dst = &_sdata; dst < &_edata;) {
        *dst++ = *src++;
    }
    for (uint32_t *dst = &_sbss; dst < &_ebss;) {
        *dst++ = 0u;
    }
    /* below the frame this function runs in: the rest of the stack */
    uint32_t *sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    for (uint32_t *p = &_sstack; p < sp - 16; p++) {
        *p = PIL_STACK_PAINT;
    }
    pil_main();
}

__attribute__((noreturn)) void pil_fault(void)
{
    for (;;) {
    }
}

typedef void (*pil_vector_t)(void);

__attribute__((section(".isr_vector"), used)) static const pil_vector_t k_vectors[16] = {
    (pil_vector_t)(uintptr_t)&_estack, /* initial stack pointer */
    pil_reset,
    pil_fault, /* NMI */
    pil_fault, /* HardFault */
    pil_fault, /* MemManage */
    pil_fault, /* BusFault */
    pil_fault, /* UsageFault */
    0, 0, 0, 0,
    pil_fault, /* SVCall */
    pil_fault, /* DebugMonitor */
    0,
    pil_fault, /* PendSV */
    pil_fault, /* SysTick (never enabled as an interrupt) */
};
