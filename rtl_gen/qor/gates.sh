#!/usr/bin/env bash
# gates.sh — gate count of a Verilog module with Yosys and the qflow-tech-osu018
# standard cells, printed as one JSON object on stdout.
#
#   gates.sh --top MODULE [--liberty LIB] [--timeout SECONDS] [--param NAME=VALUE]...
#            [--hier [--cache DIR]] [--blackbox FILE.v]... [--filelist FILE.f] [FILE.v...]
#
# Flow: read_verilog; hierarchy -top (with the parameters); synth -flatten up to
# the fine stage (proc, opt, fsm, wreduce, alumacc, share, memory -nomap), then
# the rest of synth's fine stage without memory_map (opt -fast -full; opt -full; techmap;
# opt -fast; abc -fast; opt -fast); dfflibmap and abc -fast onto the liberty;
# stat -liberty. Memories stay $mem_v2 cells (a RAM/ROM macro each: no area in
# the logic count) and are listed with their words x width, so register files
# are not counted as flip-flops; a module without memories goes through exactly
# synth -flatten; dfflibmap; abc -fast -liberty.
#
# Area in NAND2 equivalents: chip area / area of NAND2X1. The run is killed after
# --timeout seconds (default 300): {"status": "timeout", ...}. A Yosys error gives
# {"status": "failed", "error": <last lines of the log>}. Exit code 0 in all three
# cases (the status says what happened), 2 for bad options.
#
# --blackbox: modules of these files are black boxes (no area). --hier counts
# hierarchically: the file defining MODULE is synthesized with the other files'
# modules as black boxes, each distinct instantiated module and parameter set
# (from the instance lines "<module> #(.P(v), ...) <name> (" of the generated
# Verilog) is synthesized once on its own, flat, with all Verilog files of its
# directory, and the figures are own + sum(instances x module); with --cache
# the module figures are kept in DIR, keyed by module, parameters and the hash
# of those files and the liberty. Constants on a unit's inputs and unused
# outputs are not propagated into it (flat synthesis does). The result has
# "method": "hierarchical" and the per-module figures.
set -uo pipefail
lib=/usr/share/qflow/tech/osu018/osu018_stdcells.lib
timeout_s=300
top=
files=()
chparam=()
param_args=()
blackbox=()
hier=0
cache=
while (($#)); do
  case $1 in
    --top) top=$2; shift 2 ;;
    --liberty) lib=$2; shift 2 ;;
    --timeout) timeout_s=$2; shift 2 ;;
    --param) chparam+=(-chparam "${2%%=*}" "${2#*=}"); param_args+=(--param "$2"); shift 2 ;;
    --blackbox) blackbox+=("$2"); shift 2 ;;
    --hier) hier=1; shift ;;
    --cache) cache=$2; shift 2 ;;
    --filelist)
      [[ -f $2 ]] || { echo "gates.sh: file list $2 not found" >&2; exit 2; }
      while IFS= read -r f; do [[ -n $f ]] && files+=("$f"); done < "$2"
      shift 2 ;;
    -h|--help) sed -n '2,28p' "$0"; exit 0 ;;
    -*) echo "gates.sh: unknown option $1" >&2; exit 2 ;;
    *) files+=("$1"); shift ;;
  esac
done
[[ -n $top ]] || { echo "gates.sh: --top MODULE is required" >&2; exit 2; }
((${#files[@]})) || { echo "gates.sh: no Verilog files" >&2; exit 2; }
[[ -f $lib ]] || { echo "gates.sh: liberty $lib not found (Debian package qflow-tech-osu018)" >&2; exit 2; }
command -v yosys >/dev/null || { echo "gates.sh: yosys not found" >&2; exit 2; }

json_string() {  # JSON string literal of $1
  local s=$1
  s=${s//\\/\\\\}; s=${s//\"/\\\"}; s=${s//$'\t'/ }; s=${s//$'\r'/}; s=${s//$'\n'/\\n}
  printf '"%s"' "$s"
}

# The file defining the top, and the modules the other files define.
topfile=
libfiles=()
if ((hier)); then
  for f in "${files[@]}"; do
    if [[ -z $topfile ]] && grep -qE "^module[[:space:]]+$top([[:space:](#]|$)" "$f"; then topfile=$f; else libfiles+=("$f"); fi
  done
  # Nothing to count apart (or no file defines the top): the flat flow reports it.
  ((${#libfiles[@]})) && [[ -n $topfile ]] || hier=0
fi
if ((hier)); then
  libmods=$(cat "${libfiles[@]}" | sed -nE 's/^module[[:space:]]+([A-Za-z_][A-Za-z0-9_$]*).*/\1/p' | sort -u | tr '\n' ' ')
  # Instances: "<module> [#(<params>)] <name> (" with <module> one of libmods -> "module|P=V P=V".
  insts=$(LIBMODS=$libmods perl -ne 'BEGIN { %lib = map { $_ => 1 } split " ", $ENV{LIBMODS}; }
      if (/^\s*([A-Za-z_]\w*)\s+(?:#\((.*)\)\s+)?[A-Za-z_]\w*\s*\(/ && $lib{$1}) {
      my ($m, $p) = ($1, $2 // ""); my @kv; while ($p =~ /\.(\w+)\s*\(\s*([^()]*?)\s*\)/g) { push @kv, "$1=$2"; }
      print "$m|", join(" ", @kv), "\n"; }' "$topfile" | sort | uniq -c)
  [[ -n $cache ]] && mkdir -p "$cache"
  hwork=$(mktemp -d)
  trap 'rm -rf "$hwork"' EXIT
  self=$(readlink -f "$0")
  common=(--liberty "$lib" --timeout "$timeout_s")
  start=$(date +%s.%N)
  # The kernel's own logic, library modules as black boxes.
  bb=()
  for f in "${libfiles[@]}"; do bb+=(--blackbox "$f"); done
  own=$("$self" --top "$top" "${common[@]}" "${param_args[@]}" "${bb[@]}" "$topfile")
  field() { grep -oE "\"$2\": \"?[^,\"}]*" <<< "$1" | head -1 | sed -E "s/^\"$2\": \"?//"; }
  status=$(field "$own" status)
  if [[ $status != ok ]]; then echo "$own"; exit 0; fi
  total=$(field "$own" nand2_eq); ffs=$(field "$own" flip_flops); cells=$(field "$own" cells)
  mods_json=
  sep=
  while read -r count key; do
    [[ -n $key ]] || continue
    mod=${key%%|*}; params=${key#*|}
    pargs=()
    for kv in $params; do pargs+=(--param "$kv"); done
    # A module is synthesized with every Verilog file of its directory (the
    # same set for every kernel: ABC's result depends on what was read).
    modfile=$(grep -lE "^module[[:space:]]+$mod([[:space:](#]|$)" "${libfiles[@]}" | head -1)
    modfiles=("$(dirname "$modfile")"/*.v)
    modhash=$(cat "${modfiles[@]}" "$lib" | sha1sum | cut -c1-16)
    tag=$(printf '%s' "$mod ${params}" | tr -c 'A-Za-z0-9_=\n' '_')
    cfile=${cache:-$hwork}/${tag}_${modhash}.json
    if [[ ! -s $cfile ]]; then
      "$self" --top "$mod" "${common[@]}" "${pargs[@]}" "${modfiles[@]}" > "$cfile.tmp" && mv "$cfile.tmp" "$cfile"
    fi
    m=$(cat "$cfile")
    ms=$(field "$m" status)
    if [[ $ms != ok ]]; then
      [[ -z $cache ]] || rm -f "$cfile"
      echo "$m" | sed -E "s/^\{/{\"module\": \"$mod\", /"
      exit 0
    fi
    g=$(field "$m" nand2_eq); mf=$(field "$m" flip_flops); mc=$(field "$m" cells)
    total=$(echo "$total + $count * $g" | bc -l); ffs=$((ffs + count * mf)); cells=$((cells + count * mc))
    mods_json+="$sep{\"module\": \"$mod\", \"params\": \"$params\", \"instances\": $count, \"nand2_eq\": $g, \"flip_flops\": $mf, \"seconds\": $(field "$m" seconds)}"
    sep=", "
  done <<< "$insts"
  seconds=$(printf '%.2f' "$(echo "$(date +%s.%N) - $start" | bc -l)")
  printf '{"status": "ok", "method": "hierarchical", "top": %s, "liberty": %s, "nand2_eq": %s, "cells": %s, "flip_flops": %s, "seconds": %s, "own": %s, "modules": [%s]}\n' \
    "$(json_string "$top")" "$(json_string "$lib")" "$(printf '%.1f' "$total")" "$cells" "$ffs" "$seconds" "$own" "$mods_json"
  exit 0
fi

nand2=$(awk '/cell \(NAND2X1\)/ {f=1} f && /area/ {gsub(/[^0-9.]/, "", $3); print $3; exit}' "$lib")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
{
  ((${#blackbox[@]})) && { printf 'read_verilog -lib -sv'; printf ' %q' "${blackbox[@]}"; printf '\n'; }
  printf 'read_verilog -sv'; printf ' %q' "${files[@]}"; printf '\n'
  printf 'hierarchy -check -top %q' "$top"; ((${#chparam[@]})) && printf ' %q' "${chparam[@]}"; printf '\n'
  echo "synth -flatten -top $top -run begin:fine"
  echo "tee -q -o $work/mem.txt dump t:\$mem_v2"
  echo "opt -fast -full; opt -full; techmap; opt -fast; abc -fast; opt -fast"
  echo "dfflibmap -liberty $lib"
  echo "abc -fast -liberty $lib"
  echo "opt_clean"
  echo "tee -q -o $work/stat.txt stat -liberty $lib"
} > "$work/flow.ys"

start=$(date +%s.%N)
{ timeout --signal=KILL "$timeout_s" yosys -q -l "$work/yosys.log" -s "$work/flow.ys" > /dev/null 2>&1; } 2> /dev/null
rc=$?
seconds=$(echo "$(date +%s.%N) - $start" | bc -l)
seconds=$(printf '%.2f' "$seconds")
if ((rc == 137 || rc == 124)); then
  printf '{"status": "timeout", "timeout_s": %s, "seconds": %s, "top": %s}\n' "$timeout_s" "$seconds" "$(json_string "$top")"
  exit 0
fi
if ((rc != 0)) || [[ ! -s $work/stat.txt ]]; then
  err=$(grep -iE "error|fatal" "$work/yosys.log" 2>/dev/null | tail -5)
  [[ -n $err ]] || err=$(tail -5 "$work/yosys.log" 2>/dev/null)
  printf '{"status": "failed", "exit_code": %d, "seconds": %s, "top": %s, "error": %s}\n' "$rc" "$seconds" \
    "$(json_string "$top")" "$(json_string "$err")"
  exit 0
fi

area=$(grep -oE "Chip area for (top )?module '[^']+': [0-9.]+" "$work/stat.txt" | tail -1 | awk '{print $NF}')
cells=$(awk '/Number of cells:/ {n = $NF} END {print n + 0}' "$work/stat.txt")
# Cell table lines: "     <name>   <count>" (the liberty's cells and unmapped $ cells).
cell_json=$(awk 'f && NF == 2 && $2 ~ /^[0-9]+$/ {printf "%s\"%s\": %s", sep, $1, $2; sep = ", "}
                 /Number of cells:/ {f = 1} /Chip area/ {f = 0}' "$work/stat.txt")
ffs=$(awk 'f && NF == 2 && $1 ~ /^(DFF|LATCH)/ {n += $2} /Number of cells:/ {f = 1} /Chip area/ {f = 0} END {print n + 0}' \
  "$work/stat.txt")
mem_json=$(awk '
  /^ *cell \$mem_v2 / {name = $3; memid = ""; size = 0; width = 0; rd = 0; wr = 0}
  /parameter \\MEMID / {memid = $3; gsub(/"|\\/, "", memid)}
  /parameter \\SIZE / {size = $3}
  /parameter \\WIDTH / {width = $3}
  /parameter \\RD_PORTS / {rd = $3}
  /parameter \\WR_PORTS / {wr = $3}
  /^ *end$/ && name != "" {
    printf "%s{\"name\": \"%s\", \"words\": %d, \"width\": %d, \"read_ports\": %d, \"write_ports\": %d}", sep, memid, size, width, rd, wr
    sep = ", "; name = ""
  }' "$work/mem.txt" 2>/dev/null)
printf '{"status": "ok", "top": %s, "liberty": %s, "nand2_area": %s, "area": %s, "nand2_eq": %s, "cells": %s, "flip_flops": %s, "seconds": %s, "cell_counts": {%s}, "memories": [%s]}\n' \
  "$(json_string "$top")" "$(json_string "$lib")" "$nand2" "${area:-0}" "$(printf '%.1f' "$(echo "${area:-0} / $nand2" | bc -l)")" \
  "$cells" "$ffs" "$seconds" "$cell_json" "$mem_json"
