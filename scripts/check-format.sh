#!/usr/bin/env bash
# scripts/check-format.sh: fails when a C++ file changed between a base commit and HEAD is not
# formatted as .clang-format says (clang-format --dry-run --Werror). Files nobody touched since
# the base are not checked, so the code written before .clang-format existed is left as it is
# until someone changes it.
#
# Environment (optional):
#   NAV_FORMAT_BASE  the commit to compare HEAD with (a branch, tag or hash; in CI the target
#                    branch, e.g. origin/main); default: the commit that added .clang-format.
#                    Files are those changed since the merge base of NAV_FORMAT_BASE and HEAD.
#   NAV_CLANG_FORMAT the clang-format binary, default clang-format-14, else clang-format
#                    (Debian 12: clang-format-14 or clang-format, scripts/bootstrap.sh installs it)
# Without the base (a shallow clone, or a base that is not in the history) it checks nothing and
# says so. Exits 0 when every checked file is formatted (or there is nothing to check), 1 when
# one is not or clang-format is missing.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

note() { echo "check-format.sh: $*" >&2; }

clang_format="${NAV_CLANG_FORMAT:-}"
if [ -z "$clang_format" ]; then
  for candidate in clang-format-14 clang-format; do
    if command -v "$candidate" > /dev/null 2>&1; then clang_format="$candidate"; break; fi
  done
fi
if [ -z "$clang_format" ] || ! command -v "$clang_format" > /dev/null 2>&1; then
  note "clang-format not found: install the Debian package clang-format (scripts/bootstrap.sh does)"
  exit 1
fi

if ! git rev-parse --git-dir > /dev/null 2>&1; then
  note "not a git checkout: nothing checked"
  exit 0
fi
shallow=$(git rev-parse --is-shallow-repository)

base="${NAV_FORMAT_BASE:-}"
if [ -z "$base" ]; then
  if [ "$shallow" = true ]; then
    # A shallow history's oldest commit seems to add every file: which commit added
    # .clang-format cannot be told.
    note "shallow clone: cannot find the commit that added .clang-format; nothing checked" \
      "(fetch the history, or set NAV_FORMAT_BASE)"
    exit 0
  fi
  base=$(git log --diff-filter=A --format=%H -- .clang-format | tail -n 1)
  if [ -z "$base" ]; then
    note "no commit adds .clang-format yet: nothing checked"
    exit 0
  fi
fi
if ! git rev-parse --verify --quiet "$base^{commit}" > /dev/null; then
  note "base '$base' is not in this clone's history (shallow clone: $shallow): nothing checked"
  exit 0
fi
if ! merge_base=$(git merge-base "$base" HEAD); then
  note "base '$base' shares no history with HEAD here (shallow clone: $shallow): nothing checked"
  exit 0
fi

files=()
while IFS= read -r -d '' file; do
  case "$file" in
    *.cpp | *.cc | *.cxx | *.h | *.hpp) [ -f "$file" ] && files+=("$file") ;;
  esac
done < <(git diff -z --name-only --diff-filter=ACMR "$merge_base" HEAD --)

base_name=$(git rev-parse --short "$base")
if [ ${#files[@]} -eq 0 ]; then
  echo "check-format.sh: no C++ file changed since $base_name: nothing to check"
  exit 0
fi
echo "check-format.sh: $("$clang_format" --version | head -n 1) over ${#files[@]} C++ file(s) changed since $base_name"
if "$clang_format" --style=file --dry-run --Werror "${files[@]}"; then
  echo "check-format.sh: all formatted"
  exit 0
fi
note "not formatted as .clang-format says: run $clang_format -i on the files named above"
exit 1
