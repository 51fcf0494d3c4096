/* startup.c - Cortex-M4F reset: vector table, .data copied from flash,
 * .bss zeroed, the FPU enabled, the stack painted for the high-water and
 * guard checks; then main(), whose return value is the exit status. */
#include <stdint.h>

#include "semihost.h"

/* linker script symbols, as arrays: their addresses are what counts */
extern uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[], _sstack[], _estack[];
extern int main(void);

#define PAINT 0xC0FFEE11u
#define GUARD_WORDS 16u /* 64 bytes, STACK_GUARD in the linker script */

void Reset_Handler(void);
void Fault_Handler(void);

/* as integers: ISO C has no conversion between object and function pointers */
#define H(f) ((uintptr_t)(f))
__attribute__((section(".isr_vector"), used)) static const uintptr_t vectors[16] = {
    (uintptr_t)_estack, H(Reset_Handler), H(Fault_Handler), H(Fault_Handler), H(Fault_Handler),
    H(Fault_Handler), H(Fault_Handler), 0u, 0u, 0u, 0u, H(Fault_Handler), H(Fault_Handler), 0u,
    H(Fault_Handler), H(Fault_Handler),
};

void Fault_Handler(void)
{
    sh_puts("FAULT: processor exception\n");
    sh_exit(3);
}

/* words between two linker symbols: as integers (the symbols are
 * different objects to C, so their pointers must not be compared) */
static uint32_t words(const uint32_t *lo, const uint32_t *hi)
{
    return (uint32_t)(((uintptr_t)hi - (uintptr_t)lo) / 4u);
}

/* bytes of the stack never written: the high-water mark is the rest */
uint32_t stack_unused_bytes(void)
{
    const uint32_t n = words(_sstack, _estack);
    uint32_t i = 0;
    while (i < n && _sstack[i] == PAINT) ++i;
    return 4u * i;
}

int stack_guard_intact(void)
{
    for (uint32_t i = 0; i < GUARD_WORDS; ++i)
        if (_sstack[i] != PAINT) return 0;
    return 1;
}

__attribute__((noreturn)) void Reset_Handler(void)
{
    const uint32_t ndata = words(_sdata, _edata), nbss = words(_sbss, _ebss);
    for (uint32_t i = 0; i < ndata; ++i) _sdata[i] = _sidata[i];
    for (uint32_t i = 0; i < nbss; ++i) _sbss[i] = 0u;
    /* CPACR: full access to CP10 and CP11 (the FPU) */
    *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    /* paint from the bottom of the stack to a little below the live frame */
    uint32_t *sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    const uint32_t live = words(_sstack, sp) - 16u; /* keep clear of the live frame */
    for (uint32_t i = 0; i < live; ++i) _sstack[i] = PAINT;
    sh_exit(main());
}

/* newlib's libm sets errno through this; the core ignores errno
 * (it checks NaN and range itself), so one static int is enough */
int *__errno(void)
{
    static int e;
    return &e;
}
