#!/usr/bin/env bash
# Builds the benchmarks (preset `bench`: -O3 -DNDEBUG), runs the three programs with JSON output, records
# the machine, and draws docs/figures/ (PNG) plus the Markdown tables used in docs/benchmarks.md.
#
#   benchmarks/run_benchmarks.sh                 # everything, about 7 minutes on 2 cores (plus the build)
#   BENCH_FILTER='kuka' benchmarks/run_benchmarks.sh --benchmark_min_time=0.2   # extra flags go to both
#                                                (a filtered run's figures go to build/<preset>/results/figures)
#   BENCH_PRESET=bench-clang benchmarks/run_benchmarks.sh    # another build (bench-native, bench-clang)
#   BENCH_PRESETS='bench bench-native bench-clang' benchmarks/run_benchmarks.sh   # builds compared
#
# Results: build/<preset>/results/{machine.txt,kuka.json,chains.json,floating.json,tables.md}; for the reference build
# `bench` the JSON files are also copied to docs/figures/ so that the plots can be redrawn without
# re-running (python3 benchmarks/plot_benchmarks.py --out docs/figures docs/figures/{kuka,chains,floating}.json).
#
# BENCH_PRESETS (several builds): only the KUKA program, of every build in turn, in BENCH_ROUNDS rounds
# (default 3) of 3 repetitions each, so that a burst of load hits all builds alike; the medians over all
# rounds and the ratios between builds go to build/bench/results/builds.md (kuka.<preset>.json beside it).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

# Debian's python3-matplotlib belongs to /usr/bin/python3, which need not be the python3 on PATH.
python=python3
have_matplotlib=no
for candidate in python3 /usr/bin/python3; do
  if "$candidate" -c 'import matplotlib' > /dev/null 2>&1; then python="$candidate"; have_matplotlib=yes; break; fi
done

if [ -n "${BENCH_PRESETS:-}" ]; then
  read -r -a presets <<< "$BENCH_PRESETS"
  results="${BENCH_RESULTS:-build/bench/results}"
  mkdir -p "$results"
  for preset in "${presets[@]}"; do
    cmake --preset "$preset" > /dev/null
    cmake --build --preset "$preset" --target vereshchagin_bench_kuka
  done
  {
    echo "date: $(date -u '+%Y-%m-%d %H:%M UTC')"
    echo "commit: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet HEAD -- include 2>/dev/null || echo ' (include/ modified)')"
    echo "cpu: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
    for preset in "${presets[@]}"; do
      echo "$preset: $(grep -m1 '^CMAKE_CXX_COMPILER:' "build/$preset/CMakeCache.txt" | cut -d= -f2-)" \
        "$(grep -m1 '^CMAKE_CXX_FLAGS_RELEASE' "build/$preset/CMakeCache.txt" | cut -d= -f2-)"
    done
    echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
  } > "$results/builds.txt"
  builds=()
  for round in $(seq 1 "${BENCH_ROUNDS:-3}"); do
    for preset in "${presets[@]}"; do
      "build/$preset/benchmarks/vereshchagin_bench_kuka" --benchmark_filter="${BENCH_FILTER:-.}" \
        --benchmark_repetitions=3 --benchmark_out="$results/kuka.$preset.r$round.json" --benchmark_out_format=json \
        "$@" > /dev/null
    done
  done
  for preset in "${presets[@]}"; do
    "$python" benchmarks/plot_benchmarks.py --merge "$results/kuka.$preset.json" "$results"/kuka."$preset".r*.json
    rm -f "$results"/kuka."$preset".r*.json
    builds+=("$preset=$results/kuka.$preset.json")
  done
  echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$results/builds.txt"
  "$python" benchmarks/plot_benchmarks.py --builds "${builds[@]}" > "$results/builds.md"
  cat "$results/builds.txt" "$results/builds.md"
  exit 0
fi

preset="${BENCH_PRESET:-bench}"
results="${BENCH_RESULTS:-build/$preset/results}"
figures="docs/figures"
[ "$preset" = bench ] || figures="$results/figures"  # docs/figures/ shows the reference build only
[ -z "${BENCH_FILTER:-}" ] || figures="$results/figures"  # and a full run only: a filtered one is partial
# Checked before the build and the runs: the figures come last, after docs/figures/*.json are replaced.
if [ "$have_matplotlib" != yes ]; then
  echo "run_benchmarks.sh: the figures need matplotlib for python3 (Debian: python3-matplotlib)" >&2
  exit 1
fi
bin="build/$preset/benchmarks"

cmake --preset "$preset"
cmake --build --preset "$preset"

mkdir -p "$results" "$figures"
{
  echo "date: $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo "commit: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet HEAD -- include 2>/dev/null || echo ' (include/ modified)')"
  echo "cpu: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, $(lscpu | sed -n 's/^Thread(s) per core: *//p') thread(s)/core"
  echo "preset: $preset"
  echo "compiler: $("$(grep -m1 '^CMAKE_CXX_COMPILER:' "build/$preset/CMakeCache.txt" | cut -d= -f2-)" --version | head -1)"
  echo "flags: $(grep -m1 '^CMAKE_CXX_FLAGS_RELEASE' "build/$preset/CMakeCache.txt" | cut -d= -f2-)"
  echo "eigen: $(dpkg-query -W -f='${Version}' libeigen3-dev 2>/dev/null || echo '?')"
  echo "google benchmark: $(dpkg-query -W -f='${Version}' libbenchmark-dev 2>/dev/null || echo '?')"
  echo "kdl: $(dpkg-query -W -f='${Version}' liborocos-kdl-dev 2>/dev/null || echo 'not installed')"
  echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$results/machine.txt"

filter=(--benchmark_filter="${BENCH_FILTER:-.}")
# KUKA: 9 repetitions, randomly interleaved, medians (program defaults); every repetition kept in the JSON.
"$bin/vereshchagin_bench_kuka" "${filter[@]}" --benchmark_out="$results/kuka.json" --benchmark_out_format=json "$@"
echo "load after kuka: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$results/machine.txt"
# Chains: 5 repetitions, randomly interleaved, medians; aggregates only in the JSON (it stays small).
"$bin/vereshchagin_bench_chains" "${filter[@]}" --benchmark_report_aggregates_only=true \
  --benchmark_out="$results/chains.json" --benchmark_out_format=json "$@"
echo "load after chains: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$results/machine.txt"
# Floating bases: as the KUKA program (9 repetitions, interleaved, medians).
"$bin/vereshchagin_bench_floating" "${filter[@]}" --benchmark_out="$results/floating.json" --benchmark_out_format=json "$@"
echo "load after floating: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$results/machine.txt"

# The data behind docs/benchmarks.md, kept next to the figures (compact JSON, same content).
for f in kuka chains floating; do
  "$python" -c 'import json, sys; json.dump(json.load(open(sys.argv[1])), open(sys.argv[2], "w"), separators=(",", ":"))' \
    "$results/$f.json" "$figures/$f.json"
done
cp "$results/machine.txt" "$figures/machine.txt"
"$python" benchmarks/plot_benchmarks.py --out "$figures" --tables "$results/tables.md" \
  "$results/kuka.json" "$results/chains.json" "$results/floating.json" > /dev/null
cat "$results/machine.txt"
echo "tables: $results/tables.md; figures: $figures/"
