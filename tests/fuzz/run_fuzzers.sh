#!/usr/bin/env bash
# Runs both libFuzzer programs of the `fuzz` preset for SECONDS each (default 60), with the committed
# seeds, and prints what each did. A crash leaves its input in the work directory: add it to
# tests/fuzz/regressions/<target>/ (it then replays in every test build) and fix the defect.
#   tests/fuzz/run_fuzzers.sh [SECONDS] [BUILD_DIR=build/fuzz]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
seconds="${1:-60}"
build="${2:-build/fuzz}"
work="$build/fuzz-work"
mkdir -p "$work"

run() {
  local target="$1" max_len="$2"
  shift 2
  local corpus="$work/corpus_$target"
  local program="$build/tests/fuzz/vereshchagin_fuzz_$target"
  # (the output filter below would hide "No such file or directory", and the run would pass)
  if [ ! -x "$program" ]; then
    echo "fuzz: $program is not built (cmake --workflow --preset fuzz)" >&2
    return 1
  fi
  mkdir -p "$corpus" "$work/artifacts_$target"
  echo "fuzz: $target for ${seconds} s"
  # -print_final_stats: executions and coverage for the log; the committed seeds are read-only inputs.
  "$program" "$corpus" "$@" \
    -max_total_time="$seconds" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -dict="tests/fuzz/$target.dict" -artifact_prefix="$work/artifacts_$target/" 2>&1 |
    grep -E "^(stat::|#[0-9]+ +DONE|Done |INFO: (Seed|Loaded)|==|SUMMARY|ERROR|.*Test unit written)" || true
  if ls "$work/artifacts_$target"/* > /dev/null 2>&1; then
    echo "fuzz: $target found a defect: $(ls "$work/artifacts_$target")" >&2
    return 1
  fi
}

run urdf 65536 robots robots/malformed tests/fuzz/regressions/urdf
run task 16384 tests/cli/tasks tests/cli/tasks/bad tests/fuzz/regressions/task
