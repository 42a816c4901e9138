#!/usr/bin/env bash
# Fails when a file of the repository refers outside it. Three rules, none of which needs to know
# what lies outside:
#   1. an absolute path is allowed only under the system's own directories (/usr, /tmp, /dev, ...),
#      or when it continues a root variable with a directory of the repository ("${SRC}/robots/...");
#   2. a relative path that climbs (../) must still end inside the repository;
#   3. a Markdown file named anywhere must be a file of the repository, found from the naming file's
#      directory, the repository root or docs/ (except the tables the benchmark scripts write into
#      build/); Markdown links likewise.
# Usage: check_self_contained.sh SOURCE_DIR. Files: what git tracks (plus untracked, not ignored
# files), or everything outside build/ and .git/ when git is not available.
set -uo pipefail
cd "$1" || exit 2
root=$(pwd -P)

if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard)
else
  mapfile -t files < <(find . -type f -not -path './build/*' -not -path './.git/*' | sed 's|^\./||')
fi

problems=0
report() { echo "$1"; problems=$((problems + 1)); }
system_roots='^/(usr|tmp|dev|proc|sys|etc|lib|lib64|bin|sbin|opt|var|run)/'
generated_markdown='(^|/)(tables|builds)\.md$'  # written by benchmarks/run_benchmarks.sh into build/

# A name resolves when it exists relative to the file's directory, the root or docs/.
resolves() {
  local dir="$1" name="$2"
  [ -e "$dir/$name" ] || [ -e "$name" ] || [ -e "docs/$name" ]
}

for file in "${files[@]}"; do
  [ -f "$file" ] || continue
  case "$file" in
    *.png|*.jpg|*.gz|*.zip|*.json|tests/fuzz/regressions/*) continue ;;  # data, not references
  esac
  dir=$(dirname "$file")
  # 1. Absolute paths: a '/' that starts a token, followed by a directory name.
  while IFS= read -r hit; do
    path=${hit#*:}
    path=/${path#*/}
    first=${path#/}
    first=${first%%/*}
    [[ "$path" =~ $system_roots ]] || [ -d "$first" ] || report "$file:${hit%%:*}: absolute path '$path' (not a file of the repository)"
  done < <(grep -noE "(^|[[:space:]\"'=(<\`])/[A-Za-z][A-Za-z0-9_.-]*/" "$file" 2>/dev/null)
  # 2. Climbing relative paths.
  while IFS= read -r hit; do
    rel=${hit#*:}
    target=$(realpath -m "$dir/$rel")
    [[ "$target" == "$root" || "$target" == "$root"/* ]] ||
      report "$file:${hit%%:*}: '$rel' leads outside the repository"
  done < <(grep -noE '(\.\./)+[A-Za-z0-9_.-]*' "$file" 2>/dev/null)
  # 3. Markdown files named in any file, and Markdown links in Markdown files.
  while IFS= read -r hit; do
    name=${hit#*:}
    [[ "$name" =~ $generated_markdown ]] || resolves "$dir" "$name" || report "$file:${hit%%:*}: names '$name', which is not in the repository"
  done < <(grep -noE '[A-Za-z0-9_][A-Za-z0-9_./-]*\.md\b' "$file" 2>/dev/null | grep -v '://')
  if [[ "$file" == *.md ]]; then
    while IFS= read -r hit; do
      target=${hit#*:}
      target=${target#](}
      target=${target%)}
      target=${target%%#*}
      case "$target" in
        http://*|https://*|mailto:*|'') continue ;;
      esac
      [ -e "$dir/$target" ] || report "$file:${hit%%:*}: link to '$target', which is not in the repository"
    done < <(grep -noE '\]\([^) ]+\)' "$file")
  fi
done

if [ "$problems" -gt 0 ]; then
  echo "the repository refers outside itself in $problems place(s)" >&2
  exit 1
fi
echo "${#files[@]} files checked: the repository is self-contained"
