#!/usr/bin/env bash
# scripts/check-format.sh: fails when the C++ files changed between a base commit and HEAD are
# not formatted as .clang-format says (clang-format --dry-run --Werror). Only the lines a change
# adds or modifies are checked (--lines), so the code written before .clang-format existed is
# not reformatted as a side effect of a small edit or of a rename; NAV_FORMAT_WHOLE_FILES=1 checks
# the whole of each changed file instead.
#
# Environment (optional):
#   NAV_FORMAT_BASE  the commit to compare HEAD with (a branch, tag or hash; in CI the target
#                    branch, e.g. origin/main); default: the commit that added .clang-format.
#                    Files are those changed since the merge base of NAV_FORMAT_BASE and HEAD.
#   NAV_CLANG_FORMAT the clang-format binary, default clang-format-14, else clang-format
#                    (Debian 12: clang-format-14 or clang-format, scripts/bootstrap.sh installs it)
#   NAV_FORMAT_WHOLE_FILES=1  check every line of each changed file, not only the changed ones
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
done < <(git diff -z -M --name-only --diff-filter=ACMR "$merge_base" HEAD --)

base_name=$(git rev-parse --short "$base")
if [ ${#files[@]} -eq 0 ]; then
  echo "check-format.sh: no C++ file changed since $base_name: nothing to check"
  exit 0
fi

# The lines the change adds or modifies, "FILE<TAB>FIRST:LAST" a run (renames detected, so a
# moved file counts only the lines that differ).
declare -A ranges_of=()
while IFS=$'\t' read -r file range; do
  ranges_of["$file"]+=" --lines=$range"
done < <(git diff -M -U0 --diff-filter=ACMR "$merge_base" HEAD -- |
  awk '/^\+\+\+ b\// { file = substr($0, 7) }
       /^@@ / { split($3, a, ","); first = substr(a[1], 2); count = (2 in a) ? a[2] : 1
                if (count > 0) printf "%s\t%d:%d\n", file, first, first + count - 1 }')

what="the lines they change"
[ "${NAV_FORMAT_WHOLE_FILES:-0}" = 1 ] && what="whole files"
echo "check-format.sh: $("$clang_format" --version | head -n 1) over ${#files[@]} C++ file(s) changed since" \
  "$base_name ($what)"
status=0
for file in "${files[@]}"; do
  ranges=()
  if [ "${NAV_FORMAT_WHOLE_FILES:-0}" != 1 ]; then
    [ -n "${ranges_of[$file]:-}" ] || continue  # only deletions
    read -r -a ranges <<< "${ranges_of[$file]}"
  fi
  "$clang_format" --style=file --dry-run --Werror "${ranges[@]}" "$file" || status=1
done
if [ "$status" -eq 0 ]; then
  echo "check-format.sh: all formatted"
  exit 0
fi
note "not formatted as .clang-format says: 'git clang-format-14 $(git rev-parse --short "$merge_base")' formats" \
  "the changed lines (clang-format-14 -i FILE the whole file)"
exit 1
