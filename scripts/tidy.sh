#!/usr/bin/env bash
# Runs clang-tidy-16 (checks in .clang-tidy) over the project's own
# translation units of a configured and built build directory.
#   scripts/tidy.sh [build-dir] [path...]
# build-dir defaults to build/clang; it must hold compile_commands.json and
# be built (the cosim tests include the generated <kernel>_rtl.h headers).
# Paths (folders or files relative to the repository root, e.g. rtl_gen/src
# golden) restrict the run to the translation units in or below them.
# Checked: every file of compile_commands.json inside the repository and
# outside build directories; so Verilator's runtime (/usr), the Verilated
# models and rtl_gen's generated <kernel>_rtl.cpp wrappers (build/) are not.
# A file compiled several times (tops built at two sizes) is checked once,
# with its first command. Prints one line per finding, path:line:col:
# [check] message, then a summary; exits 1 on any finding, 2 on a usage or
# setup error. Jobs: NAVION_TIDY_JOBS, default nproc.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
build=${1:-build/clang}
[ $# -gt 0 ] && shift
tidy=$(command -v clang-tidy-16 || true)
if [ -z "$tidy" ]; then
  echo "tidy.sh: clang-tidy-16 not found (scripts/setup.sh installs it)" >&2
  exit 2
fi
db=$build/compile_commands.json
if [ ! -f "$db" ]; then
  echo "tidy.sh: $db not found (configure the build first: cmake -S . -B $build ...)" >&2
  exit 2
fi
build_abs=$(cd "$build" && pwd)
jobs=${NAVION_TIDY_JOBS:-$(nproc)}

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The translation units to check, one per line, relative to the root.
python3 - "$db" "$root" "$build_abs" "$@" >"$work/files" <<'EOF'
import json, os, sys
db, root, build = sys.argv[1], sys.argv[2], sys.argv[3]
paths = [p.rstrip("/") for p in sys.argv[4:]]
seen = set()
for entry in json.load(open(db)):
    path = os.path.normpath(os.path.join(entry["directory"], entry["file"]))
    rel = os.path.relpath(path, root)
    if rel.startswith("..") or path.startswith(build + os.sep):
        continue  # outside the repository (Verilator's runtime) or generated
    if "build" in rel.split(os.sep)[:-1]:
        continue  # another build directory inside the tree
    if paths and not any(rel == p or rel.startswith(p + "/") for p in paths):
        continue
    if rel not in seen:
        seen.add(rel)
        print(rel)
EOF
count=$(wc -l <"$work/files")
if [ "$count" -eq 0 ]; then
  echo "tidy.sh: no translation units selected from $db" >&2
  exit 2
fi
echo "tidy.sh: $count translation units, $jobs jobs, $(basename "$tidy")"

start=$(date +%s)
mkdir "$work/out"
# One output file per translation unit (its path with / as %), so parallel
# runs never interleave; clang-tidy's exit status is kept beside it.
export tidy build work
xargs -P "$jobs" -I{} sh -c '
  out="$work/out/$(printf %s "$1" | tr / %)"
  "$tidy" -p "$build" --quiet "$1" >"$out.log" 2>&1
  echo $? >"$out.rc"' sh {} <"$work/files"
elapsed=$(($(date +%s) - start))

# Findings: "file:line:col: warning|error: message [check]", deduplicated
# (a header's finding is reported by every translation unit including it).
cat "$work"/out/*.log |
  sed -nE 's#^(/[^:]+|[^/][^:]*):([0-9]+):([0-9]+): (warning|error): (.*) \[([^],]+)(,-warnings-as-errors)?\]$#\1\t\2\t\3\t\6\t\5#p' |
  while IFS=$'\t' read -r file line col check msg; do
    file=$(realpath -m --relative-to="$root" "$file")
    printf '%s:%s:%s: [%s] %s\n' "$file" "$line" "$col" "$check" "$msg"
  done | sort -t: -k1,1 -k2,2n -k3,3n | uniq >"$work/findings"

# Translation units clang-tidy could not process (e.g. a missing generated
# header reported without a check name, or a crash).
failed=0
for rc in "$work"/out/*.rc; do
  if [ "$(cat "$rc")" -ne 0 ] &&
    ! grep -qE '^[^ ]+:[0-9]+:[0-9]+: (warning|error): .* \[[^]]+\]$' "${rc%.rc}.log"; then
    name=$(basename "${rc%.rc}" | tr % /)
    echo "tidy.sh: clang-tidy failed on $name:"
    sed 's/^/  /' "${rc%.rc}.log" | head -20
    failed=$((failed + 1))
  fi
done

cat "$work/findings"
n=$(wc -l <"$work/findings")
if [ "$n" -gt 0 ]; then
  echo "tidy.sh: findings per check:"
  sed -E 's/^[^[]*\[([^]]+)\].*/\1/' "$work/findings" | sort | uniq -c | sort -rn | sed 's/^/  /'
fi
echo "tidy.sh: $n findings in $(cut -d: -f1 "$work/findings" | sort -u | wc -l) files;" \
  "$count translation units in ${elapsed} s; $failed failed"
[ "$n" -eq 0 ] && [ "$failed" -eq 0 ]
