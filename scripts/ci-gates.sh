#!/usr/bin/env bash
# Reliability gates (docs/reliability.md). Runs every gate, prints a table, and exits
# non-zero when any gate fails:
#   asan    the `asan` preset (AddressSanitizer + UBSan, no recovery) builds and runs the
#           whole test suite
#   tidy    clang-tidy 14 (.clang-tidy) over src/ and apps/ and, through them, include/,
#           with the compile database of the asan build
#   format  clang-format 14 --dry-run --Werror over every tracked C++ file (.clang-format)
#   fuzz    libFuzzer on the scenario reader (tests/fuzz/), bounded to FUZZ_SECONDS (60)
#   py      pyflakes over the Python files git tracks or does not ignore (unused imports
#           and names, undefined names, shadowed definitions)
#
#   scripts/ci-gates.sh                 all gates
#   scripts/ci-gates.sh tidy format     only these
# Environment: JOBS (2), FUZZ_SECONDS (60), CLANG_TIDY, CLANG_FORMAT, CLANGXX, PYTHON.
set -uo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

jobs=${JOBS:-2}
fuzz_seconds=${FUZZ_SECONDS:-60}
clang_tidy=${CLANG_TIDY:-clang-tidy-14}
clang_format=${CLANG_FORMAT:-clang-format-14}
clangxx=${CLANGXX:-clang++-14}
# Debian's interpreter, where apt-get puts python3-pyflakes (a python3 earlier on PATH may
# be another installation without it).
python=${PYTHON:-/usr/bin/python3}

gates=("$@")
[ ${#gates[@]} -eq 0 ] && gates=(asan tidy format fuzz py)

declare -A status
log() { printf '\n===== %s\n' "$*"; }

# The asan build directory also provides the compile database for clang-tidy.
configure_asan() {
  [ -f build/asan/compile_commands.json ] && [ -f build/asan/CMakeCache.txt ] && return 0
  cmake --preset asan -DCMAKE_EXPORT_COMPILE_COMMANDS=ON
}

gate_asan() {
  log "asan: cmake --preset asan && cmake --build --preset asan && ctest --preset asan"
  configure_asan &&
    cmake --build --preset asan -j "$jobs" &&
    ctest --preset asan -j "$jobs"
}

gate_tidy() {
  log "tidy: $clang_tidy over src/ apps/ (headers of include/ through them)"
  configure_asan || return 1
  local files
  files=$(git ls-files --cached --others --exclude-standard -- 'src/*.cpp' 'apps/*.cpp')
  # g++ is the compiler of the database and defaults to C++17; clang-tidy 14 does not.
  printf '%s\n' $files | xargs -P "$jobs" -n 1 \
    "$clang_tidy" -p build/asan --quiet --extra-arg=-std=c++17 --extra-arg=-Wno-unknown-warning-option
}

gate_format() {
  log "format: $clang_format --dry-run --Werror over the tracked C++ files"
  # shellcheck disable=SC2046
  git ls-files --cached --others --exclude-standard -- '*.cpp' '*.hpp' '*.h' ':!:build/**' |
    xargs "$clang_format" --dry-run --Werror
}

gate_py() {
  log "py: pyflakes over the Python files (tracked, and untracked ones not ignored)"
  git ls-files -z --cached --others --exclude-standard -- '*.py' ':!:build/**' |
    xargs -0 -r "$python" -m pyflakes
}

gate_fuzz() {
  log "fuzz: libFuzzer on parseScenario (scenario and vehicle files) for $fuzz_seconds s"
  local dir=build/fuzz
  rm -rf "$dir/artifacts"
  mkdir -p "$dir/corpus" "$dir/artifacts"
  # yaml-cpp comes from Debian uninstrumented: coverage guidance comes from the reader's files.
  "$clangxx" -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
    -I include -I src -isystem /usr/include/eigen3 \
    tests/fuzz/fuzz_scenario.cpp src/config/scenario.cpp src/config/scenario_yaml.cpp \
    src/config/scenario_checks.cpp src/config/input_file.cpp -lyaml-cpp \
    -o "$dir/fuzz_scenario" || return 1
  # Seeds: the scenario files, the bad inputs and tests/fuzz/corpus/; new inputs go to
  # the scratch corpus only. Any crash is written to build/fuzz/artifacts/.
  cp scenarios/*.yaml vehicles/*.yaml tests/badinput/*.yaml tests/fuzz/corpus/*.yaml "$dir/corpus/"
  "$dir/fuzz_scenario" -max_total_time="$fuzz_seconds" -max_len=8192 -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$dir/artifacts/" "$dir/corpus" 2>&1 |
    grep -v '^#[0-9]' | tail -25
  local rc=${PIPESTATUS[0]}
  if [ "$rc" -ne 0 ] || compgen -G "$dir/artifacts/*" > /dev/null; then
    echo "fuzz: finding(s) in $dir/artifacts/: add each as a file in tests/badinput/ (or a Catch2 case)"
    return 1
  fi
}

failed=0
for g in "${gates[@]}"; do
  case "$g" in
    asan | tidy | format | fuzz | py) ;;
    *) echo "ci-gates: unknown gate '$g' (asan tidy format fuzz py)" >&2; exit 2 ;;
  esac
  start=$SECONDS
  if "gate_$g"; then status[$g]="pass"; else status[$g]="FAIL"; failed=1; fi
  status[$g]="${status[$g]} ($((SECONDS - start)) s)"
done

printf '\n===== ci-gates summary (%s)\n' "$root"
for g in "${gates[@]}"; do printf '  %-7s %s\n' "$g" "${status[$g]}"; done
exit "$failed"
