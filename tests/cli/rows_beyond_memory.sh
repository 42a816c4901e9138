#!/usr/bin/env bash
# A task of 100,000 rows: its solver would need 400 GB of m x m matrices. It is refused as bad input
# (exit 2, naming the field) before anything is allocated; it used to end as an internal error
# (std::bad_alloc), or with memory overcommitted in the out-of-memory killer.
#   tests/cli/rows_beyond_memory.sh CLI ROOT
set -uo pipefail
cli="$1"
cd "$2"
err="$(mktemp)"
trap 'rm -f "$err"' EXIT
awk 'BEGIN {
  printf "{\"tip\": \"link_7\", \"constraints\": [{\"link\": \"link_7\", \"frame\": \"base\", \"directions\": [";
  for (k = 0; k < 100000; ++k) printf "%s[1, 0, 0, 0, 0, 0]", (k ? ", " : "");
  printf "], \"acceleration_energy\": [";
  for (k = 0; k < 100000; ++k) printf "%s0", (k ? ", " : "");
  printf "]}]}\n" }' | "$cli" solve robots/kuka_lwr.urdf - > /dev/null 2> "$err"
status=$?
expected="<stdin>: constraints: 100000 rows in total: the solver's m x m matrices would need 400 GB"
if [ "$status" != 2 ] || ! grep -qF "$expected" "$err" || [ "$(wc -l < "$err")" != 1 ]; then
  echo "FAILED: exit $status, stderr: $(head -c 300 "$err")"
  exit 1
fi
echo "refused: $(cat "$err")"
