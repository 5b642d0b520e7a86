#!/usr/bin/env bash
# The firmware lane: the uuvtrack controller cross-built for a Cortex-M4F, run under QEMU
# (mps2-an386), checked against a host build of the same program, and held to budgets.
#
#   scripts/firmware-ci.sh            everything below; exits non-zero when any check fails
#   FW_SKIP_NEGATIVE=1 scripts/firmware-ci.sh   the same without the negative builds (local use)
#   FW_RECORD=1 scripts/firmware-ci.sh   also writes the figures to docs/results/firmware.json
#                                        (then `python3 scripts/results.py` puts them in
#                                        docs/results.md)
#
# Steps (docs/firmware.md explains each one and the figures):
#   1. install the cross toolchain and QEMU (scripts/install-deps.sh --firmware)
#   2. cross build (build/fw-m4) and host build (build/fw-host) of examples/firmware
#   3. symbol check of both images: no heap, no C++ runtime, no unwinder, no RTTI, no
#      software double
#   4. size: image text (vectors + code + read-only data) <= 48 KiB for every image (an
#      STM32F4-class part has 128 KiB of flash or more); the six-channel EDLISMC image is
#      also reported against 32 KiB
#   5. run under QEMU with -icount (deterministic): EDLISMC instructions per controller
#      step <= 10000, stack high-water mark <= 2 KiB; the C facade demo passes; the same
#      budgets for the 8-thruster image (uuvtrack_fw_thr8) and its C facade demo
#      (uuvtrack_fw_c_thr8) and the standard 6-thruster BlueROV2 (uuvtrack_fw_std6); for
#      the navigation image (uuvtrack_fw_nav8) the instruction budget holds filter +
#      controller per control step
#   6. trace of QEMU vs host within the tolerances of examples/firmware/compare_traces.py
#   7. negative tests, each expected to FAIL: an Eigen::VectorXf on the step path (link
#      error: no heap), the same linked against a fake heap (symbol check), a double on
#      the step path (symbol check), the Eigen::VectorXf on the host (EIGEN_NO_MALLOC abort)
# Logs and traces: build/fw-ci/.
set -euo pipefail
cd "$(dirname "$0")/.."

# ------------------------------------------------------------------ budgets
# (Overridable from the environment, e.g. to see the lane fail: FW_BUDGET_STEP=5000.)
BUDGET_STEP_INSTRUCTIONS=${FW_BUDGET_STEP:-10000}  # float EDLISMC step (location + speed loop + gate)
BUDGET_TEXT_BYTES=${FW_BUDGET_TEXT:-49152}         # arm-none-eabi-size "text" (vectors, code, rodata)
REPORT_TEXT_SIX_CHANNEL=32768                       # the six-channel image, reported against 32 KiB
BUDGET_STACK_BYTES=${FW_BUDGET_STACK:-2048}        # painted stack high-water mark, whole program
ICOUNT_SHIFT=6                   # 2^6 ns per instruction: 1.6 SysTick ticks (25 MHz) each

JOBS=2
M4=build/fw-m4
HOST=build/fw-host
LOG=build/fw-ci
TOOLCHAIN="$PWD/cmake/arm-none-eabi.cmake"
mkdir -p "$LOG"

# Every image, for the M4 ($M4/<name>.elf) and the host ($HOST/<name>).
IMAGES=(uuvtrack_fw uuvtrack_fw_c uuvtrack_fw_thr8 uuvtrack_fw_c_thr8 uuvtrack_fw_nav8 uuvtrack_fw_std6)

failures=()
fail() { echo "firmware-ci: FAIL $*"; failures+=("$*"); }
pass() { echo "firmware-ci: ok   $*"; }

qemu_run() {  # qemu_run ELF OUT: semihosting output (QEMU 7.2 writes it to stderr) -> OUT
  timeout 300 qemu-system-arm -M mps2-an386 -cpu cortex-m4 -nographic -monitor none \
    -semihosting-config enable=on,target=native -icount shift=${ICOUNT_SHIFT},sleep=off \
    -kernel "$1" >"$2.stdout" 2>"$2"
}

# Forbidden in the images: the heap (malloc family, _sbrk), C++ allocation (operator new /
# delete), the C++ runtime support (__cxa_*: exceptions, guards, atexit, pure virtual), the
# unwinder (__gxx_personality*, _Unwind_*, __aeabi_unwind_cpp_pr*), typeinfo (_ZTI*, _ZTS*)
# and, in the float image, every software double routine (__aeabi_d*, __aeabi_[lu]2d, f2d,
# d2*, and the soft-float internals __adddf3 ... behind them).
FORBIDDEN='^(malloc|free|calloc|realloc|memalign|aligned_alloc|posix_memalign|_malloc_r|_free_r|_calloc_r|_realloc_r|_sbrk|_sbrk_r|__cxa_.*|__gxx_personality.*|_Unwind_.*|__aeabi_unwind.*|_ZTI.*|_ZTS.*|_Znw.*|_Zna.*|_ZdlPv.*|_ZdaPv.*|__aeabi_d.*|__aeabi_[lu]2d|__aeabi_f2d|__aeabi_i2d|__aeabi_ui2d|__(add|sub|mul|div|neg|eq|ne|lt|le|gt|ge|unord)df[23]|__(extendsf|truncdfsf|fixdf|fixunsdf|floatsidf|floatunsidf|floatdidf)[a-z0-9]*)$'
symbol_check() {  # symbol_check ELF: prints the forbidden symbols, returns 1 if any
  local found
  found=$(arm-none-eabi-nm "$1" | awk '{print $NF}' | grep -E "$FORBIDDEN" | sort -u || true)
  if [ -n "$found" ]; then
    echo "$found" | sed 's/^/    forbidden symbol: /'
    return 1
  fi
  return 0
}

# ------------------------------------------------------------------ 1. packages
./scripts/install-deps.sh --firmware

# ------------------------------------------------------------------ 2. builds
echo "== cross build ($M4) and host build ($HOST)"
cmake -S examples/firmware -B "$M4" -DCMAKE_TOOLCHAIN_FILE="$TOOLCHAIN" -DUUVTRACK_FW_NEGATIVE=none >"$LOG/configure-m4.log"
cmake --build "$M4" -j "$JOBS" >"$LOG/build-m4.log" 2>&1 || {
  grep -E "error|warning" "$LOG/build-m4.log" | head -40
  echo "firmware-ci: FAIL build: the cross build failed (see $LOG/build-m4.log)"
  exit 1
}
grep -E "FLASH|RAM" "$LOG/build-m4.log" || true
cmake -S examples/firmware -B "$HOST" -DUUVTRACK_FW_NEGATIVE=none >"$LOG/configure-host.log"
cmake --build "$HOST" -j "$JOBS" >"$LOG/build-host.log" 2>&1 || { cat "$LOG/build-host.log"; exit 1; }
for image in "${IMAGES[@]}"; do
  for f in "$M4/$image.elf" "$HOST/$image"; do
    [ -f "$f" ] || { echo "firmware-ci: FAIL build: $f missing"; exit 1; }
  done
done
pass "builds"

# ------------------------------------------------------------------ 3. symbols
echo "== symbol check"
for image in "${IMAGES[@]}"; do
  elf="$M4/$image.elf"
  if symbol_check "$elf"; then pass "symbols: $(basename "$elf") has no heap/C++ runtime/unwinder/RTTI/double"
  else fail "symbols: $(basename "$elf")"; fi
done

# ------------------------------------------------------------------ 4. size
echo "== size"
elfs=()
for image in "${IMAGES[@]}"; do elfs+=("$M4/$image.elf"); done
arm-none-eabi-size "${elfs[@]}" | tee "$LOG/size.txt"
arm-none-eabi-size -A "$M4/uuvtrack_fw.elf" | grep -E "^\.(isr_vector|text|ARM|data|bss|stack)" || true
textof() { arm-none-eabi-size "$M4/$1.elf" | awk 'NR==2 {print $1}'; }
for image in "${IMAGES[@]}"; do
  elf="$M4/$image.elf"
  text=$(textof "$image")
  if [ "$text" -le "$BUDGET_TEXT_BYTES" ]; then pass "size: $(basename "$elf") text $text <= $BUDGET_TEXT_BYTES B"
  else fail "size: $(basename "$elf") text $text > $BUDGET_TEXT_BYTES B"; fi
done
six_text=$(textof uuvtrack_fw)
if [ "$six_text" -le "$REPORT_TEXT_SIX_CHANNEL" ]; then
  echo "   report: six-channel EDLISMC image text $six_text B, within $REPORT_TEXT_SIX_CHANNEL B"
else
  echo "   report: six-channel EDLISMC image text $six_text B, above $REPORT_TEXT_SIX_CHANNEL B"
fi

# ------------------------------------------------------------------ 5. QEMU runs + budgets
echo "== QEMU mps2-an386 runs (-icount shift=$ICOUNT_SHIFT)"
# check_image KEY IMAGE STATS WHAT: runs $M4/IMAGE.elf under QEMU (trace $LOG/m4_<IMAGE
# without uuvtrack_>.txt), checks that it ran to the end, holds the maximum of its "I STATS"
# line (instructions per control step) to BUDGET_STEP_INSTRUCTIONS and its stack high-water
# mark to BUDGET_STACK_BYTES, and prints its largest frames. WHAT names the counted step in
# the messages. Sets KEY_max, KEY_mean (instructions), KEY_stack (high-water mark, whole
# program) and KEY_step_stack (one controller step), empty when not measured.
check_image() {
  local key=$1 image=$2 stats=$3 what=$4
  local out="$LOG/m4_${image#uuvtrack_}.txt" max mean stack step_stack
  if qemu_run "$M4/$image.elf" "$out" && grep -q '^# done' "$out"; then
    pass "qemu: $image ran to the end"
  else
    fail "qemu: $image did not finish (see $out)"
  fi
  grep -E '^[SNIM] ' "$out" || true
  max=$(sed -n "s/^I $stats .* max=\([0-9]*\).*/\1/p" "$out")
  mean=$(sed -n "s/^I $stats .* mean=\([0-9]*\).*/\1/p" "$out")
  stack=$(sed -n 's/^M stack_high_water_bytes=\([0-9]*\).*/\1/p' "$out")
  step_stack=$(sed -n 's/^M .*controller_step_stack_bytes=\([0-9]*\).*/\1/p' "$out")
  if [ -n "$max" ] && [ "$max" -le "$BUDGET_STEP_INSTRUCTIONS" ]; then
    pass "instructions: $image, $what max $max (mean $mean) <= $BUDGET_STEP_INSTRUCTIONS"
  else
    fail "instructions: $image, $what max '${max}' > $BUDGET_STEP_INSTRUCTIONS (or not measured)"
  fi
  if [ -n "$stack" ] && [ "$stack" -le "$BUDGET_STACK_BYTES" ]; then
    pass "stack: $image high-water mark $stack <= $BUDGET_STACK_BYTES B"
  else
    fail "stack: $image high-water mark '${stack}' > $BUDGET_STACK_BYTES B (or not measured)"
  fi
  echo "   largest frames of $image (-fstack-usage):"
  find "$M4/CMakeFiles/$image.dir" "$M4/CMakeFiles/fw_platform.dir" -name '*.su' -exec cat {} + |
    sort -t$'\t' -k2 -n | tail -5 | sed -E 's/^[^:]*:[0-9]+:[0-9]+://' |
    awk -F'\t' '{printf "    %6d B  %s\n", $2, substr($1, 1, 110)}'
  printf -v "${key}_max" '%s' "$max"
  printf -v "${key}_mean" '%s' "$mean"
  printf -v "${key}_stack" '%s' "$stack"
  printf -v "${key}_step_stack" '%s' "$step_stack"
}
# check_c_demo IMAGE WHAT: the C facade demo IMAGE under QEMU passes its own checks.
check_c_demo() {
  local image=$1 what=$2 out="$LOG/m4_${1#uuvtrack_}.txt"
  if qemu_run "$M4/$image.elf" "$out" && grep -q '^C result failures=0' "$out"; then
    pass "qemu: $what passes its checks"
  else
    grep 'C FAIL' "$out" || true
    fail "qemu: $what (see $out)"
  fi
}

# The six-channel image: the EDLISMC step (location loop + speed loop + gate).
check_image fw uuvtrack_fw controller_step_edlismc "EDLISMC step"
check_c_demo uuvtrack_fw_c "C facade demo"
# The 8-thruster image: its EDLISMC step (law, allocation, per-thruster gate).
check_image thr8 uuvtrack_fw_thr8 controller_step_edlismc_thr8 "8-thruster EDLISMC step"
check_c_demo uuvtrack_fw_c_thr8 "8-thruster C facade demo"
# The navigation image: the 8-thruster controller fed by the navigation observer. The
# instruction budget holds the control step as a whole, filter + controller (the sum of the
# two counted calls of each sample); the filter alone is reported.
check_image nav uuvtrack_fw_nav8 nav_step_edlismc_thr8 "navigation image, filter + EDLISMC step"
nav_filter_max=$(sed -n 's/^I filter_step_thr8 .* max=\([0-9]*\).*/\1/p' "$LOG/m4_fw_nav8.txt")
nav_filter_mean=$(sed -n 's/^I filter_step_thr8 .* mean=\([0-9]*\).*/\1/p' "$LOG/m4_fw_nav8.txt")
nav_filter_stack=$(sed -n 's/^M filter_step_stack_bytes=\([0-9]*\).*/\1/p' "$LOG/m4_fw_nav8.txt")
if grep -qE '^N E .* rejected_steps=0' "$LOG/m4_fw_nav8.txt"; then
  pass "navigation image: the observer rejected no step"
else
  fail "navigation image: the observer rejected steps or printed no N line"
fi
# The standard BlueROV2 (6 thrusters, pitch passive): its EDLISMC step (law, allocation on
# five DoFs, per-thruster gate).
check_image std6 uuvtrack_fw_std6 controller_step_edlismc_std6 "6-thruster BlueROV2 EDLISMC step"

# ------------------------------------------------------------------ 6. host vs QEMU
echo "== host runs and trace comparison"
# compare_image IMAGE WHAT [--thr8 | --c]: runs the host build of IMAGE (trace
# $LOG/host_<IMAGE without uuvtrack_>.txt) and compares it with the QEMU trace
# (examples/firmware/compare_traces.py; --thr8: 8 counts per trace line, --c: a C demo).
compare_image() {
  local image=$1 what=$2 mode=${3:-}
  local name=${1#uuvtrack_}
  local ran="ran"
  if [ "$mode" = --c ]; then ran="ran and passed its checks"; fi
  if "$HOST/$image" >"$LOG/host_$name.txt"; then pass "host: $image $ran"
  else fail "host: $image (see $LOG/host_$name.txt)"; fi
  if python3 examples/firmware/compare_traces.py ${mode:+"$mode"} "$LOG/host_$name.txt" "$LOG/m4_$name.txt"; then
    pass "trace: $what QEMU matches host within tolerance"
  else fail "trace: $what QEMU vs host"; fi
}
compare_image uuvtrack_fw "six-channel image"
compare_image uuvtrack_fw_c "C demo" --c
compare_image uuvtrack_fw_thr8 "8-thruster image" --thr8
compare_image uuvtrack_fw_c_thr8 "8-thruster C demo" --c
compare_image uuvtrack_fw_nav8 "navigation image" --thr8
compare_image uuvtrack_fw_std6 "6-thruster BlueROV2 image"

# ------------------------------------------------------------------ 7. negative tests
if [ "${FW_SKIP_NEGATIVE:-0}" = 1 ]; then
  echo "== negative tests skipped (FW_SKIP_NEGATIVE=1)"
else
echo "== negative tests (each must fail)"
neg_build() {  # neg_build NAME NEGATIVE [extra cmake args...]: returns the build status
  local name=$1 neg=$2
  shift 2
  cmake -S examples/firmware -B "build/fw-neg-$name" -DCMAKE_TOOLCHAIN_FILE="$TOOLCHAIN" \
    -DUUVTRACK_FW_NEGATIVE="$neg" "$@" >"$LOG/neg-$name.log" 2>&1 &&
    cmake --build "build/fw-neg-$name" -j "$JOBS" --target uuvtrack_fw >>"$LOG/neg-$name.log" 2>&1
}
# (a) Eigen::VectorXf on the step path: there is no heap, so the link must fail on _sbrk.
if neg_build heap heap; then
  fail "negative (heap): the build succeeded"
elif grep -qE "_sbrk|undefined reference to .end'" "$LOG/neg-heap.log"; then
  pass "negative (heap): Eigen::VectorXf on the step path fails to link (no heap: _sbrk needs 'end')"
else
  fail "negative (heap): the build failed for another reason (see $LOG/neg-heap.log)"
fi
# (b) The same with a fake heap symbol so that it links: the symbol check must fail.
if neg_build heap-linked heap-linked; then
  if symbol_check "build/fw-neg-heap-linked/uuvtrack_fw.elf" >"$LOG/neg-heap-linked.sym"; then
    fail "negative (heap, linked): the symbol check passed"
  else
    pass "negative (heap, linked): the symbol check rejects it ($(grep -cE 'malloc|free|sbrk' "$LOG/neg-heap-linked.sym") heap symbols)"
  fi
else
  fail "negative (heap, linked): did not build (see $LOG/neg-heap-linked.log)"
fi
# (c) A double on the step path: links, but the symbol check must find the soft double.
if neg_build double double; then
  if symbol_check "build/fw-neg-double/uuvtrack_fw.elf" >"$LOG/neg-double.sym"; then
    fail "negative (double): the symbol check passed"
  else
    pass "negative (double): the symbol check rejects it ($(tr '\n' ' ' <"$LOG/neg-double.sym" | sed 's/ *forbidden symbol: / /g'))"
  fi
else
  fail "negative (double): did not build (see $LOG/neg-double.log)"
fi

# (d) On the host, where Eigen's asserts are on, EIGEN_NO_MALLOC must stop the same
#     allocation at run time.
if cmake -S examples/firmware -B build/fw-neg-heap-host -DUUVTRACK_FW_NEGATIVE=heap >"$LOG/neg-heap-host.log" 2>&1 &&
   cmake --build build/fw-neg-heap-host -j "$JOBS" --target uuvtrack_fw >>"$LOG/neg-heap-host.log" 2>&1; then
  if build/fw-neg-heap-host/uuvtrack_fw >"$LOG/neg-heap-host.txt" 2>&1; then
    fail "negative (heap, host): the program ran to the end"
  elif grep -q "heap allocation is forbidden" "$LOG/neg-heap-host.txt"; then
    pass "negative (heap, host): EIGEN_NO_MALLOC aborts the run at the first allocation"
  else
    fail "negative (heap, host): failed for another reason (see $LOG/neg-heap-host.txt)"
  fi
else
  fail "negative (heap, host): did not build (see $LOG/neg-heap-host.log)"
fi
fi  # FW_SKIP_NEGATIVE

# ------------------------------------------------------------------ result
echo "== firmware lane figures"
text=$(arm-none-eabi-size "$M4/uuvtrack_fw.elf" | awk 'NR==2 {print $1 " text, " $2 " data, " $3 " bss"}')
echo "   image uuvtrack_fw.elf: $text (budget text $BUDGET_TEXT_BYTES)"
echo "   EDLISMC step: max ${fw_max:-?} mean ${fw_mean:-?} instructions (budget $BUDGET_STEP_INSTRUCTIONS)"
echo "   stack high-water: ${fw_stack:-?} B (budget $BUDGET_STACK_BYTES)"
for image in "${IMAGES[@]:1}"; do
  text=$(arm-none-eabi-size "$M4/$image.elf" | awk 'NR==2 {print $1 " text, " $2 " data, " $3 " bss"}')
  echo "   image $image.elf: $text"
done
echo "   8-thruster EDLISMC step: max ${thr8_max:-?} mean ${thr8_mean:-?} instructions; stack high-water ${thr8_stack:-?} B (one step ${thr8_step_stack:-?} B)"
echo "   navigation image, filter + EDLISMC step: max ${nav_max:-?} mean ${nav_mean:-?} instructions (filter alone max ${nav_filter_max:-?} mean ${nav_filter_mean:-?}); stack high-water ${nav_stack:-?} B (one filter step ${nav_filter_stack:-?} B)"
echo "   6-thruster BlueROV2 EDLISMC step: max ${std6_max:-?} mean ${std6_mean:-?} instructions; stack high-water ${std6_stack:-?} B (one step ${std6_step_stack:-?} B)"
if [ "${FW_RECORD:-0}" = 1 ] && [ "${#failures[@]}" -eq 0 ]; then
  python3 scripts/results.py --record-firmware \
    "step_max=$fw_max" "step_mean=$fw_mean" "stack=$fw_stack" \
    "thr8_max=$thr8_max" "thr8_mean=$thr8_mean" "thr8_stack=$thr8_stack" \
    "thr8_step_stack=$thr8_step_stack" "text_fw=$(textof uuvtrack_fw)" \
    "text_fw_c=$(textof uuvtrack_fw_c)" "text_thr8=$(textof uuvtrack_fw_thr8)" \
    "text_c_thr8=$(textof uuvtrack_fw_c_thr8)" \
    "nav8_max=$nav_max" "nav8_mean=$nav_mean" "nav8_filter_max=$nav_filter_max" \
    "nav8_filter_mean=$nav_filter_mean" "nav8_stack=$nav_stack" \
    "nav8_filter_stack=$nav_filter_stack" "text_nav8=$(textof uuvtrack_fw_nav8)" \
    "std6_max=$std6_max" "std6_mean=$std6_mean" "std6_stack=$std6_stack" \
    "std6_step_stack=$std6_step_stack" "text_std6=$(textof uuvtrack_fw_std6)" \
    "budget_text=$BUDGET_TEXT_BYTES" \
    "budget_step=$BUDGET_STEP_INSTRUCTIONS" "budget_stack=$BUDGET_STACK_BYTES" \
    "report_text=$REPORT_TEXT_SIX_CHANNEL" || fail "record: docs/results/firmware.json"
fi
if [ "${#failures[@]}" -ne 0 ]; then
  echo "firmware-ci: ${#failures[@]} check(s) failed:"
  printf '  - %s\n' "${failures[@]}"
  exit 1
fi
echo "firmware-ci: all checks passed"
