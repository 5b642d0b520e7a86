// Platform layer for the bare-metal Cortex-M4F image on QEMU's mps2-an386.
//
//  - console and exit: ARM semihosting (BKPT 0xAB on M-profile). QEMU handles it with
//    -semihosting-config enable=on,target=native and prints SYS_WRITE0 text on stderr;
//  - instruction counter: SysTick clocked from the CPU clock (CLKSOURCE = 1), free-running
//    24-bit down-counter, no interrupt. QEMU 7.2 models no DWT cycle counter; under
//    -icount shift=N the virtual clock advances 2^N ns per instruction, and SysTick counts
//    the 25 MHz system clock (40 ns), so a tick is a fixed fraction of an instruction.
//    fw_counter_calibrate() measures that ratio with a loop of known length, and the
//    overhead of taking two samples, so the figures do not depend on the shift chosen;
//  - stack: startup.c paints the stack region at reset; fw_stack_high_water() scans it.
#include <cstdint>

#include "platform.h"

extern "C" {
extern std::uint32_t __stack_bottom;
extern std::uint32_t __stack_top;
}

namespace {

constexpr std::uint32_t kStackPaint = 0xC0DEFACEu;  // same as startup.c

// Semihosting operations (ARM "Semihosting for AArch32 and AArch64", v2).
constexpr std::uint32_t kSysWrite0 = 0x04;
constexpr std::uint32_t kSysExit = 0x18;
constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;  // QEMU exits with status 0
constexpr std::uint32_t kAdpStoppedRunTimeError = 0x20023;     // QEMU exits with status 1

inline std::uint32_t semihost(std::uint32_t op, const void* arg) {
  register std::uint32_t r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

// SysTick registers (ARMv7-M Architecture Reference Manual, B3.3).
volatile std::uint32_t& systCsr() {
  return *reinterpret_cast<volatile std::uint32_t*>(0xE000E010u);
}
volatile std::uint32_t& systRvr() {
  return *reinterpret_cast<volatile std::uint32_t*>(0xE000E014u);
}
volatile std::uint32_t& systCvr() {
  return *reinterpret_cast<volatile std::uint32_t*>(0xE000E018u);
}
constexpr std::uint32_t kSysTickMask = 0x00FFFFFFu;

// Calibration, in ticks per 1024 instructions, and the ticks two back-to-back samples cost.
std::uint32_t g_ticks_per_1024 = 0;
std::uint32_t g_overhead_ticks = 0;
// Deepest stack use seen before the latest fw_stack_paint().
std::uint32_t g_stack_high_water_before_repaint = 0;

inline std::uint32_t ticksBetween(std::uint32_t start, std::uint32_t end) {
  return (start - end) & kSysTickMask;  // down-counter, modulo 2^24
}

// A loop of exactly 2 * n + 1 instructions between the two counter reads... plus the
// constant cost of the reads, which cancels in the difference of two loop lengths.
__attribute__((noinline)) std::uint32_t ticksForLoop(std::uint32_t n) {
  const std::uint32_t start = systCvr();
  asm volatile(
      "1:\n\t"
      "subs %0, %0, #1\n\t"
      "bne 1b\n\t"
      : "+r"(n)
      :
      : "cc");
  const std::uint32_t end = systCvr();
  return ticksBetween(start, end);
}

}  // namespace

extern "C" {

void fw_write(const char* s) { semihost(kSysWrite0, s); }

void fw_exit(int code) {
  semihost(kSysExit, reinterpret_cast<const void*>(code == 0 ? kAdpStoppedApplicationExit
                                                             : kAdpStoppedRunTimeError));
  for (;;) asm volatile("wfi");
}

void fw_fault(const char* what) {
  fw_write("FAULT ");
  fw_write(what);
  fw_write("\n");
  fw_exit(1);
}

int fw_counter_available(void) { return 1; }

void fw_counter_init(void) {
  systCsr() = 0;
  systRvr() = kSysTickMask;
  systCvr() = 0;               // any write clears the counter; it reloads on the next tick
  systCsr() = (1u << 2) | 1u;  // CLKSOURCE = processor clock, ENABLE, no TICKINT
}

uint32_t fw_counter_sample(void) { return systCvr(); }

uint32_t fw_counter_calibrate(void) {
  // Two loop lengths: the difference is exactly 2 * (n2 - n1) instructions, whatever the
  // fixed cost of the call and the reads. 32-bit arithmetic only (no __aeabi_uldivmod).
  constexpr std::uint32_t n1 = 1000, n2 = 201000;
  constexpr std::uint32_t dinstr = 2u * (n2 - n1);
  const std::uint32_t t1 = ticksForLoop(n1);
  const std::uint32_t t2 = ticksForLoop(n2);
  // dticks * 1024 fits 32 bits for -icount shift <= 8 (shift 6: 640000 ticks).
  const std::uint32_t dticks = t2 - t1;
  g_ticks_per_1024 = (dticks * 1024u + dinstr / 2u) / dinstr;
  // Cost of two consecutive samples, to subtract from every measurement.
  const std::uint32_t a = systCvr();
  const std::uint32_t b = systCvr();
  g_overhead_ticks = ticksBetween(a, b);
  return g_ticks_per_1024;
}

uint32_t fw_counter_instructions(uint32_t start_sample, uint32_t end_sample) {
  const std::uint32_t tpk = g_ticks_per_1024;
  if (tpk == 0) return 0;
  std::uint32_t ticks = ticksBetween(start_sample, end_sample);
  ticks = ticks > g_overhead_ticks ? ticks - g_overhead_ticks : 0u;
  // ticks * 1024 / tpk, rounded, without overflowing 32 bits.
  return (ticks / tpk) * 1024u + ((ticks % tpk) * 1024u + tpk / 2u) / tpk;
}

uint32_t fw_stack_high_water_since_paint(void) {
  const std::uint32_t* p = &__stack_bottom;
  while (p < &__stack_top && *p == kStackPaint) ++p;
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&__stack_top) -
                                    reinterpret_cast<std::uintptr_t>(p));
}

uint32_t fw_stack_high_water(void) {
  const std::uint32_t now = fw_stack_high_water_since_paint();
  return now > g_stack_high_water_before_repaint ? now : g_stack_high_water_before_repaint;
}

__attribute__((noinline)) uint32_t fw_stack_paint(void) {
  const std::uint32_t before = fw_stack_high_water();
  if (before > g_stack_high_water_before_repaint) g_stack_high_water_before_repaint = before;
  std::uintptr_t sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  for (std::uint32_t* p = &__stack_bottom; reinterpret_cast<std::uintptr_t>(p) < sp - 8u; ++p)
    *p = kStackPaint;
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&__stack_top) - sp);
}

uint32_t fw_stack_size(void) {
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&__stack_top) -
                                    reinterpret_cast<std::uintptr_t>(&__stack_bottom));
}

}  // extern "C"
