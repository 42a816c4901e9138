#!/usr/bin/env bash
# Where the time goes: the KUKA LWR row (regular poses, tip task) under valgrind's callgrind (exact
# instruction counts, inclusive per function) and, when the kernel lets us, perf with the software
# cpu-clock event (time samples, self per function). The driver is vereshchagin_profile_kuka: the same
# -O3 -DNDEBUG code as the benchmarks, plus -g.
#
#   benchmarks/profile_kuka.sh            # Svd, LdltRankOne, Rrqr at m = 6, LdltRankOne at m = 0, aba(),
#                                         # and Svd cold and warm (svdwarm) at m = 6 on the trajectory pool
#   CASES="svd:6 ldlt:3 svdwarm:6:trajectory" benchmarks/profile_kuka.sh   # policy:m[:pool], pool regular by default
#
# Output in build/bench/profile/: callgrind.<case>.out (open with callgrind_annotate or kcachegrind),
# <case>.callgrind.txt (inclusive instructions per call of every function of ours, Eigen's and libm's),
# <case>.perf.txt (self time share per symbol) and summary.txt (all of it, short names).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
out="build/bench/profile"
bin="build/bench/benchmarks/vereshchagin_profile_kuka"
calls="${CALLS:-2000}"              # callgrind: ~80k instructions per call, 2000 calls take ~1 s
perf_calls="${PERF_CALLS:-200000}"  # perf: ~2 s of solving, ~40k samples at 20 kHz
cases="${CASES:-svd:6 ldlt:6 rrqr:6 ldlt:0 aba:0 svd:6:trajectory svdwarm:6:trajectory svdwarm:6:regular}"

cmake --preset bench > /dev/null
cmake --build --preset bench --target vereshchagin_profile_kuka
mkdir -p "$out"
: > "$out/summary.txt"

have_perf=0
if command -v perf > /dev/null && perf record -q -e cpu-clock -o "$out/perf.probe" true > /dev/null 2>&1; then
  have_perf=1
fi
rm -f "$out/perf.probe"

for c in $cases; do
  IFS=: read -r policy m pool <<< "$c"
  pool="${pool:-regular}"
  tag="${policy}_m${m}"
  [ "$pool" = regular ] || tag="${tag}_${pool}"
  valgrind --tool=callgrind --callgrind-out-file="$out/callgrind.$tag.out" \
    --toggle-collect='*solveMany*' --toggle-collect='*abaMany*' "$bin" "$policy" "$m" "$pool" "$calls" \
    > "$out/$tag.driver.txt" 2> "$out/callgrind.$tag.log"
  callgrind_annotate --inclusive=yes --auto=no --threshold=99.9 "$out/callgrind.$tag.out" > "$out/$tag.callgrind.raw.txt"
  if [ "$have_perf" = 1 ]; then
    perf record -q -e cpu-clock -F 20000 -o "$out/perf.$tag.data" "$bin" "$policy" "$m" "$pool" "$perf_calls" > /dev/null 2>&1
    perf report -i "$out/perf.$tag.data" --no-children --sort symbol --stdio 2> /dev/null > "$out/$tag.perf.raw.txt"
  fi
  python3 - "$out" "$tag" "$calls" "$have_perf" >> "$out/summary.txt" <<'EOF'
import re, sys
out, tag, calls, have_perf = sys.argv[1], sys.argv[2], int(sys.argv[3]) + 100, sys.argv[4] == "1"  # + warm-up

def short(name):
    name = re.sub(r"\[clone [^\]]*\]", "", name)
    while True:  # drop template arguments and parameter lists, innermost first
        new = re.sub(r"<[^<>]*>", "", name)
        new = re.sub(r"\([^()]*\)", "", new)
        if new == name:
            break
        name = new
    return name.replace("vereshchagin::", "").replace("(anonymous namespace)::", "").strip()

# callgrind_annotate lists a function once per source file its code came from (inlined Eigen code
# appears under Eigen's files); the entry under the function's own file is its inclusive total, which
# is the largest one, so take the largest entry per function.
best = {}
for line in open(f"{out}/{tag}.callgrind.raw.txt").read().splitlines():
    m = re.match(r"\s*([\d,]+) \(\s*([\d.]+)%\)\s+(\S.*)$", line)
    if not m or "=>" in line:
        continue
    ir, pct, what = int(m.group(1).replace(",", "")), float(m.group(2)), m.group(3)
    if "PROGRAM TOTALS" in what or "events annotated" in what or "below main" in what or "libc_start" in what or "ld-linux" in what:
        continue
    what = re.sub(r"\s*\[[^\]]*\]\s*$", "", what)  # the object file
    fn = short(what.split(":", 1)[-1])
    if fn == "main":
        continue
    if ir > best.get(fn, (0, 0))[0]:
        best[fn] = (ir, pct)
print(f"=== {tag}: callgrind, inclusive instructions per call ({calls} calls collected)")
print("  driver: " + open(f"{out}/{tag}.driver.txt").read().strip())
for fn, (ir, pct) in sorted(best.items(), key=lambda kv: -kv[1][0]):
    if pct >= 0.8:
        print(f"  {ir / calls:10.0f} Ir/call  {pct:5.1f} %  {fn}")
if have_perf:
    print(f"=== {tag}: perf cpu-clock, self time share")
    for line in open(f"{out}/{tag}.perf.raw.txt"):
        m = re.match(r"\s*([\d.]+)%\s+\[[.k]\]\s+(.*?)\s*(?:-\s+-)?\s*$", line)
        if m and float(m.group(1)) >= 0.8:
            print(f"  {float(m.group(1)):5.1f} %  {short(m.group(2))}")
print()
EOF
done
cat "$out/summary.txt"
