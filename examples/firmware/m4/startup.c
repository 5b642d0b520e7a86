/* Startup code for the Cortex-M4F on QEMU's mps2-an386: vector table, reset handler,
 * fault handlers. Written for this example (no CMSIS, no vendor files).
 *
 * Reset_Handler:
 *   1. paints the unused stack with a pattern (for the high-water mark, platform_m4.cpp);
 *   2. enables the FPU (CP10/CP11 full access in CPACR) before any floating-point code;
 *   3. copies .data from its load address, zeroes .bss;
 *   4. runs the C++ static constructors (.preinit_array, .init_array);
 *   5. calls main() and leaves through semihosting with main's return code. */
#include <stdint.h>

extern uint32_t __stack_bottom, __stack_top;
extern uint32_t __data_start, __data_end, __data_load;
extern uint32_t __bss_start, __bss_end;
extern void (*__preinit_array_start[])(void);
extern void (*__preinit_array_end[])(void);
extern void (*__init_array_start[])(void);
extern void (*__init_array_end[])(void);

int main(void);
void fw_exit(int code) __attribute__((noreturn));
void fw_fault(const char* what) __attribute__((noreturn));

/* The pattern the stack is painted with; platform_m4.cpp scans for it. */
#define FW_STACK_PAINT 0xC0DEFACEu

#define SCB_CPACR (*(volatile uint32_t*)0xE000ED88u)

void Reset_Handler(void) __attribute__((noreturn));
void Reset_Handler(void) {
  /* 1. Paint [__stack_bottom, sp - 64): everything below the few words this function
   *    itself may have pushed. Pure integer code, before .data/.bss exist. */
  uint32_t sp;
  __asm volatile("mov %0, sp" : "=r"(sp));
  for (uint32_t* p = &__stack_bottom; (uint32_t)p < sp - 64u; ++p) *p = FW_STACK_PAINT;

  /* 2. FPU: CP10 and CP11 full access, then barriers so the next instruction sees it. */
  SCB_CPACR |= (0xFu << 20);
  __asm volatile("dsb\n\tisb" ::: "memory");

  /* 3. .data and .bss. */
  const uint32_t* src = &__data_load;
  for (uint32_t* dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (uint32_t* dst = &__bss_start; dst < &__bss_end;) *dst++ = 0u;

  /* 4. Static constructors (none are expected, but honour them if present). */
  for (void (**f)(void) = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (void (**f)(void) = __init_array_start; f < __init_array_end; ++f) (*f)();

  /* 5. Run. */
  fw_exit(main());
}

static void fw_hard_fault(void) { fw_fault("HardFault"); }
static void fw_mem_fault(void) { fw_fault("MemManage"); }
static void fw_bus_fault(void) { fw_fault("BusFault"); }
static void fw_usage_fault(void) { fw_fault("UsageFault"); }
static void fw_unexpected(void) { fw_fault("unexpected exception"); }

typedef void (*fw_vector)(void);

/* Cortex-M vector table: initial SP, then the exception handlers. The 32 external
 * interrupts of the AN386 are not used; they all go to fw_unexpected. */
__attribute__((section(".isr_vector"), used)) const fw_vector fw_vectors[16 + 32] = {
    (fw_vector)(uintptr_t)&__stack_top, /* 0: initial main stack pointer */
    Reset_Handler,                      /* 1: reset */
    fw_unexpected,                      /* 2: NMI */
    fw_hard_fault,                      /* 3: HardFault */
    fw_mem_fault,                       /* 4: MemManage */
    fw_bus_fault,                       /* 5: BusFault */
    fw_usage_fault,                     /* 6: UsageFault */
    0, 0, 0, 0,                         /* 7-10: reserved */
    fw_unexpected,                      /* 11: SVCall */
    fw_unexpected,                      /* 12: DebugMonitor */
    0,                                  /* 13: reserved */
    fw_unexpected,                      /* 14: PendSV */
    fw_unexpected,                      /* 15: SysTick (counted, never interrupts) */
    /* 16..47: external interrupts */
    fw_unexpected, fw_unexpected, fw_unexpected, fw_unexpected, fw_unexpected, fw_unexpected,
    fw_unexpected, fw_unexpected, fw_unexpected, fw_unexpected, fw_unexpected, fw_unexpected,
    fw_unexpected, fw_unexpected, fw_unexpected, fw_unexpected, fw_unexpected, fw_unexpected,
    fw_unexpected, fw_unexpected, fw_unexpected, fw_unexpected, fw_unexpected, fw_unexpected,
    fw_unexpected, fw_unexpected, fw_unexpected, fw_unexpected, fw_unexpected, fw_unexpected,
    fw_unexpected, fw_unexpected,
};
