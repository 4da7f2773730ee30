/* mps2_an385.ld -- memory map of the MPS2 AN385 (Cortex-M3) as qemu's
 * mps2-an385 models it: 4 MB of code SSRAM at 0, 4 MB of data SSRAM at
 * 0x20000000. The stack is a fixed region at the top of RAM, PIL_STACK
 * bytes, painted at reset so that its high-water mark can be read
 * (docs/pil.md); no heap. */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

PIL_STACK = 8K;
ENTRY(pil_reset)

SECTIONS
{
    .isr_vector : { KEEP(*(.isr_vector)) } > FLASH
    .text : { *(.text*) *(.rodata*) . = ALIGN(4); } > FLASH
    .ARM.exidx : { *(.ARM.exidx*) } > FLASH
    _sidata = LOADADDR(.data);
    .data : { _sdata = .; *(.data*) . = ALIGN(4); _edata = .; } > RAM AT > FLASH
    .bss (NOLOAD) : { _sbss = .; *(.bss*) *(COMMON) . = ALIGN(4); _ebss = .; } > RAM
    .stack (NOLOAD) : { . = ALIGN(8); _sstack = .; . = . + PIL_STACK; _estack = .; } > RAM
}
