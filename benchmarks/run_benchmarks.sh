#!/usr/bin/env bash
# Builds the benchmarks (preset `bench`: -O3 -DNDEBUG), runs both programs with JSON output, records
# the machine, and draws docs/figures/ (PNG) plus the Markdown tables used in docs/benchmarks.md.
#
#   benchmarks/run_benchmarks.sh                 # everything, about 4 minutes on 2 cores
#   BENCH_FILTER='kuka' benchmarks/run_benchmarks.sh --benchmark_min_time=0.2   # extra flags go to both
#
# Results: build/bench/results/{machine.txt,kuka.json,chains.json,tables.md}; the JSON files are also
# copied to docs/figures/ so that the plots can be redrawn without re-running
# (python3 benchmarks/plot_benchmarks.py --out docs/figures docs/figures/kuka.json docs/figures/chains.json).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
results="${BENCH_RESULTS:-build/bench/results}"
figures="docs/figures"
bin="build/bench/benchmarks"

cmake --preset bench
cmake --build --preset bench

mkdir -p "$results" "$figures"
{
  echo "date: $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo "commit: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet HEAD -- include 2>/dev/null || echo ' (include/ modified)')"
  echo "cpu: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, $(lscpu | sed -n 's/^Thread(s) per core: *//p') thread(s)/core"
  echo "compiler: $(c++ --version | head -1)"
  echo "flags: $(grep -m1 '^CMAKE_CXX_FLAGS_RELEASE' build/bench/CMakeCache.txt | cut -d= -f2-)"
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

# Debian's python3-matplotlib belongs to /usr/bin/python3, which need not be the python3 on PATH.
python=python3
for candidate in python3 /usr/bin/python3; do
  if "$candidate" -c 'import matplotlib' > /dev/null 2>&1; then python="$candidate"; break; fi
done
# The data behind docs/benchmarks.md, kept next to the figures (compact JSON, same content).
for f in kuka chains; do
  "$python" -c 'import json, sys; json.dump(json.load(open(sys.argv[1])), open(sys.argv[2], "w"), separators=(",", ":"))' \
    "$results/$f.json" "$figures/$f.json"
done
cp "$results/machine.txt" "$figures/machine.txt"
"$python" benchmarks/plot_benchmarks.py --out "$figures" --tables "$results/tables.md" \
  "$results/kuka.json" "$results/chains.json" > /dev/null
cat "$results/machine.txt"
echo "tables: $results/tables.md; figures: $figures/"
