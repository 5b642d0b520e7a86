/* The few services the example programs need from the machine they run on. Two
 * implementations: m4/platform_m4.cpp (bare metal, ARM semihosting, SysTick under QEMU
 * -icount, stack painting) and host/platform_host.cpp (stdio, no counters). C-callable so
 * that the C demo of the facade uses the same layer. */
#ifndef UUVTRACK_FW_PLATFORM_H
#define UUVTRACK_FW_PLATFORM_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Writes a NUL-terminated string to the console (semihosting SYS_WRITE0 on the M4). */
void fw_write(const char* s);

/* Ends the program: code 0 is success, anything else failure (QEMU exits with 0 / 1). */
void fw_exit(int code) __attribute__((noreturn));

/* Prints `what` and ends the program with failure. */
void fw_fault(const char* what) __attribute__((noreturn));

/* 1 when fw_count_* measure instructions (the M4 image), 0 on the host. */
int fw_counter_available(void);

/* Starts the instruction counter (SysTick at the CPU clock; under QEMU -icount a tick is
 * a fixed number of instructions, calibrated by fw_counter_calibrate()). */
void fw_counter_init(void);

/* A raw counter sample; fw_counter_instructions() turns the difference of two samples
 * into instructions (the measurement overhead already subtracted). */
uint32_t fw_counter_sample(void);
uint32_t fw_counter_instructions(uint32_t start_sample, uint32_t end_sample);

/* Measures ticks per instruction with a loop of known length. Returns the number of
 * ticks per 1024 instructions (0 on the host). */
uint32_t fw_counter_calibrate(void);

/* Stack high-water mark in bytes since reset (paint at reset, scan now; repaints by
 * fw_stack_paint() are accounted for), and the size of the stack region. 0 on the host. */
uint32_t fw_stack_high_water(void);
uint32_t fw_stack_size(void);

/* Repaints the free stack below the current stack pointer and returns the depth in bytes
 * in use at this call; fw_stack_high_water_since_paint() minus that depth is then the stack
 * used by whatever ran in between. 0 on the host. */
uint32_t fw_stack_paint(void);
uint32_t fw_stack_high_water_since_paint(void);

#ifdef __cplusplus
}
#endif

#endif
