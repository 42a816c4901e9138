#!/usr/bin/env bash
# The scripts users run refuse what they cannot do, by name and with a failing exit status:
# plot_benchmarks.py on files that are not Google Benchmark JSON, --merge without inputs (it wrote
# null into OUT) and no files at all; run_fuzzers.sh without a fuzz build (its output filter hid
# "No such file or directory", and it passed).
#   tests/repository/check_scripts.sh ROOT
set -uo pipefail
root="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
# expect <exit status> <text stderr must contain> <command>...
expect() {
  local status="$1" text="$2"
  shift 2
  "$@" > /dev/null 2> "$work/err"
  local got=$?
  if [ "$got" != "$status" ] || ! grep -qF -- "$text" "$work/err"; then
    echo "FAILED: $* -> exit $got (expected $status), stderr: $(cat "$work/err")"
    failures=$((failures + 1))
  fi
}
python=python3
[ -x /usr/bin/python3 ] && python=/usr/bin/python3
plot="$root/benchmarks/plot_benchmarks.py"
echo '{' > "$work/broken.json"
echo '{}' > "$work/other.json"
expect 1 "$work/broken.json: cannot read it as JSON" "$python" "$plot" --out "$work" "$work/broken.json"
expect 1 "$work/other.json: not a Google Benchmark result" "$python" "$plot" --out "$work" "$work/other.json"
expect 1 "$work/missing.json: cannot read it as JSON" "$python" "$plot" --merge "$work/out.json" "$work/missing.json"
expect 2 "--merge OUT needs the JSON files to merge" "$python" "$plot" --merge "$work/out.json"
expect 2 "no JSON files given" "$python" "$plot"
expect 2 "expected LABEL=JSON, got 'x.json'" "$python" "$plot" --builds x.json
[ -e "$work/out.json" ] && { echo "FAILED: --merge wrote $work/out.json"; failures=$((failures + 1)); }
expect 1 "vereshchagin_fuzz_urdf is not built" bash "$root/tests/fuzz/run_fuzzers.sh" 1 "$work/no_build"
[ "$failures" = 0 ] && echo "scripts: every bad input refused by name"
exit "$failures"
