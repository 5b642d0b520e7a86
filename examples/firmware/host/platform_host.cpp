// Platform layer for the host build of the firmware example: stdout, exit(), no counters.
#include <cstdio>
#include <cstdlib>

#include "platform.h"

extern "C" {

void fw_write(const char* s) { std::fputs(s, stdout); }

void fw_exit(int code) {
  std::fflush(stdout);
  std::exit(code);
}

void fw_fault(const char* what) {
  std::fprintf(stderr, "FAULT %s\n", what);
  fw_exit(1);
}

int fw_counter_available(void) { return 0; }
void fw_counter_init(void) {}
uint32_t fw_counter_sample(void) { return 0; }
uint32_t fw_counter_instructions(uint32_t, uint32_t) { return 0; }
uint32_t fw_counter_calibrate(void) { return 0; }
uint32_t fw_stack_high_water(void) { return 0; }
uint32_t fw_stack_size(void) { return 0; }
uint32_t fw_stack_paint(void) { return 0; }
uint32_t fw_stack_high_water_since_paint(void) { return 0; }

}  // extern "C"
