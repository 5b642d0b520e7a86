/* A tiny line formatter for the trace: fixed buffer, integers and fixed-point floats, no
 * printf (newlib's printf would bring in malloc, the stdio buffers and double arithmetic).
 * Header-only, C-callable; the host and the M4 builds print byte-identical formats. */
#ifndef UUVTRACK_FW_TRACE_H
#define UUVTRACK_FW_TRACE_H

#include <stdint.h>

#include "platform.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fw_line {
  char buf[256];
  uint32_t len;
} fw_line;

static inline void fw_line_clear(fw_line* l) {
  l->len = 0;
  l->buf[0] = '\0';
}

static inline void fw_line_char(fw_line* l, char c) {
  if (l->len + 1u < sizeof l->buf) {
    l->buf[l->len++] = c;
    l->buf[l->len] = '\0';
  }
}

static inline void fw_line_str(fw_line* l, const char* s) {
  while (*s) fw_line_char(l, *s++);
}

static inline void fw_line_u32(fw_line* l, uint32_t v) {
  char digits[10];
  int n = 0;
  do {
    digits[n++] = (char)('0' + (int)(v % 10u));
    v /= 10u;
  } while (v != 0u && n < 10);
  while (n > 0) fw_line_char(l, digits[--n]);
}

static inline void fw_line_i32(fw_line* l, int32_t v) {
  if (v < 0) {
    fw_line_char(l, '-');
    fw_line_u32(l, (uint32_t)(-(v + 1)) + 1u);
  } else {
    fw_line_u32(l, (uint32_t)v);
  }
}

/* x with `decimals` (<= 6) digits after the point, rounded half away from zero, in float
 * arithmetic only. |x| >= 4e9 or NaN print as "nan"/"inf" markers. */
static inline void fw_line_fixed(fw_line* l, float x, int decimals) {
  if (__builtin_isnan(x)) {
    fw_line_str(l, "nan");
    return;
  }
  uint32_t scale = 1u;
  for (int i = 0; i < decimals; ++i) scale *= 10u;
  float a = x < 0.0f ? -x : x;
  if (a >= 4.0e9f / (float)scale) {
    fw_line_str(l, x < 0.0f ? "-inf" : "inf");
    return;
  }
  const uint32_t q = (uint32_t)(a * (float)scale + 0.5f);
  const uint32_t ip = q / scale, fp = q % scale;
  if (x < 0.0f && q != 0u) fw_line_char(l, '-');
  fw_line_u32(l, ip);
  if (decimals > 0) {
    fw_line_char(l, '.');
    for (uint32_t d = scale / 10u; d > 0u; d /= 10u)
      fw_line_char(l, (char)('0' + (int)((fp / d) % 10u)));
  }
}

static inline void fw_line_flush(fw_line* l) {
  fw_line_char(l, '\n');
  fw_write(l->buf);
  fw_line_clear(l);
}

#ifdef __cplusplus
}
#endif

#endif
