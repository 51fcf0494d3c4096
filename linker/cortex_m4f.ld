/* cortex_m4f.ld - towadvisor on a Cortex-M4F (the MPS2 AN386 map QEMU
 * emulates: code memory at 0x00000000, data memory at 0x20000000).
 *
 * No heap: nothing defines `end`, `_end` or an sbrk, and the image links
 * with -nostdlib (libm and libgcc only), so any call of malloc is an
 * undefined reference and the link fails (tests/target/test_selftest.sh proves it).
 * The flash budget is asserted below: the link fails when it is exceeded.
 */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 256K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 64K
}

STACK_SIZE = 4K;        /* the self-test's stack; the core's worst case is asserted separately */
STACK_GUARD = 64;       /* painted words at the stack's bottom that must stay intact */

ENTRY(Reset_Handler)

SECTIONS
{
    .isr_vector : { KEEP(*(.isr_vector)) } > FLASH

    .text :
    {
        *(.text*)
        *(.rodata*)
        . = ALIGN(4);
    } > FLASH

    .ARM.exidx : { *(.ARM.exidx*) } > FLASH

    /* the self-test's vectors: test data, not part of the flight image's budget */
    .testvec : { KEEP(*(.testvec*)) } > FLASH

    _sidata = LOADADDR(.data);
    .data :
    {
        . = ALIGN(4);
        _sdata = .;
        *(.data*)
        . = ALIGN(4);
        _edata = .;
    } > RAM AT > FLASH

    .bss (NOLOAD) :
    {
        . = ALIGN(4);
        _sbss = .;
        *(.bss*)
        *(COMMON)
        . = ALIGN(4);
        _ebss = .;
    } > RAM

    .stack (NOLOAD) :
    {
        . = ALIGN(8);
        _sstack = .;
        . = . + STACK_SIZE;
        . = ALIGN(8);
        _estack = .;
    } > RAM

    /DISCARD/ : { *(.heap*) *(.ARM.attributes) }
}

/* flash for code plus tables (everything but the self-test's vectors):
 * BUDGET_FLASH comes from linker/cortex_m4f.mk (the Makefile passes
 * --defsym BUDGET_FLASH=...) */
ASSERT(SIZEOF(.isr_vector) + SIZEOF(.text) + SIZEOF(.ARM.exidx) + SIZEOF(.data) <= BUDGET_FLASH,
       "flash budget exceeded: code + tables over BUDGET_FLASH")
ASSERT(_estack <= ORIGIN(RAM) + LENGTH(RAM), "RAM overflow")
