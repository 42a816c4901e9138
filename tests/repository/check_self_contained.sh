#!/usr/bin/env bash
# Fails when a file of the repository refers outside it: a path of some developer's machine, the
# design notes the project grew from, or a relative Markdown link to a file that does not exist.
# Usage: check_self_contained.sh SOURCE_DIR. Files: what git tracks (plus untracked, not ignored
# files), or everything outside build/ and .git/ when git is not available.
set -uo pipefail
cd "$1" || exit 2

if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard)
else
  mapfile -t files < <(find . -type f -not -path './build/*' -not -path './.git/*' | sed 's|^\./||')
fi

problems=0
report() { echo "$1"; problems=$((problems + 1)); }
forbidden='/work/|/home/|/Users/|\.\./shared|shared/reference|DESIGN\.md|kdl\.md|seed-report|numerics\.md|peers-performance'
for file in "${files[@]}"; do
  [ -f "$file" ] || continue
  case "$file" in
    *.png|*.jpg|*.gz|*.zip|tests/repository/*) continue ;;
  esac
  while IFS= read -r hit; do
    report "$file:${hit%%:*}: refers outside the repository: ${hit#*:}"
  done < <(grep -nE "$forbidden" "$file" 2>/dev/null)
  if [[ "$file" == *.md ]]; then
    dir=$(dirname "$file")
    while IFS= read -r hit; do
      line=${hit%%:*}
      target=${hit#*:}
      target=${target#](}
      target=${target%)}
      target=${target%%#*}
      case "$target" in
        http://*|https://*|mailto:*|'') continue ;;
      esac
      [ -e "$dir/$target" ] || report "$file:$line: link to '$target', which is not in the repository"
    done < <(grep -noE '\]\([^) ]+\)' "$file")
  fi
done

if [ "$problems" -gt 0 ]; then
  echo "the repository refers outside itself in $problems place(s)" >&2
  exit 1
fi
echo "${#files[@]} files checked: the repository is self-contained"
