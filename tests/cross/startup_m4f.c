/* startup_m4f.c - reset vector of the Cortex-M4F test programs (tests/cross): turns the FPU on,
 * which is off at reset and faults on the first floating-point instruction, then enters newlib's
 * crt0 (_start), which zeroes .bss, opens the semihosting console and calls main; main's return
 * value reaches QEMU's exit status through semihosting. */
#include <stdint.h>

extern void _start(void);
extern uint32_t __stack; /* mps2_an386.ld: the top of RAM */

void eom_m4f_reset(void);

/* CPACR, the coprocessor access control register: bits 20-23 give full access to CP10 and CP11. */
#define EOM_M4F_CPACR (*(volatile uint32_t *)0xE000ED88u)

void eom_m4f_reset(void)
{
    EOM_M4F_CPACR |= 0xFu << 20;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    _start();
}

/* Any fault stops the program here; the test's timeout then reports it. */
static void eom_m4f_fault(void)
{
    for (;;) {
    }
}

/* Initial stack pointer, reset, then NMI, HardFault, MemManage, BusFault, UsageFault, four
 * reserved entries, SVCall, DebugMonitor, a reserved entry, PendSV and SysTick. */
__attribute__((section(".vectors"), used)) static void (*const eom_m4f_vectors[16])(void) = {
    (void (*)(void))(uintptr_t)&__stack, eom_m4f_reset, eom_m4f_fault, eom_m4f_fault, eom_m4f_fault,
    eom_m4f_fault, eom_m4f_fault, 0, 0, 0, 0, eom_m4f_fault, eom_m4f_fault, 0, eom_m4f_fault,
    eom_m4f_fault};
