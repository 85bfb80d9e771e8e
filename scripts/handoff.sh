#!/usr/bin/env bash
# handoff.sh — the synthesis hand-off folder of an rtl_gen top.
#
#   handoff.sh [options] <verilog-dir | kernel> <out>
#
# <verilog-dir> is rtl_gen's output folder of a kernel (<k>.f, <k>.v,
# <k>.qor.json); a <kernel> name is looked up as <build>/hls/*/<kernel>_rtl.
# Writes <out>/ (a temporary folder renamed at the end; an existing <out> is
# replaced):
#   rtl/, macros/, files.f   the top and every module it instantiates, the
#                            memories as macro instances (behavioural models
#                            and black boxes in macros/), the file list
#   ports.md/.csv            the top's ports: direction, width, protocol
#   <top>.sdc                clock, input/output delays, reset
#   memories.md/.csv         every memory: macro, depth x width, ports, latency
#   netlist/<top>.v          osu018 gate netlist (Yosys), hierarchical
#   reports/                 Yosys and OpenSTA logs: timing, area, power, FPGA
#   summary.json, README.md  the figures
# Options:
#   --clock-ns NS      clock period of the SDC and the timing (default: the
#                      kernel's qor.json clock_ns, else 10)
#   --io-delay FRAC    input and output delays as a fraction of the period (0.2)
#   --mem-access-ns NS clk to read data of the macros' timing view (2.0)
#   --build DIR        build folder for a kernel name (build/clang)
#   --cycles N         cycle limit of the activity run (1000000)
#   --scalar N=V       a scalar argument of the activity run (repeatable)
#   --mem N=FILE       data of memory port N in the activity run (repeatable)
#   --skip STEP        leave out asic, power or fpga (repeatable)
#   --timeout S        limit of each Yosys run in seconds (3600)
# Needs python3, yosys, sta (Debian opensta), verilator, the osu018 liberty.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
helpers=$here/handoff
lib=/usr/share/qflow/tech/osu018/osu018_stdcells.lib
clock_ns=
io_frac=0.2
access_ns=2.0
build=$root/build/clang
cycles=1000000
timeout_s=3600
act_args=()
skip=" "
pos=()
die() { echo "handoff.sh: $*" >&2; exit 2; }
while (($#)); do
  case $1 in
    --clock-ns) clock_ns=$2; shift 2 ;;
    --io-delay) io_frac=$2; shift 2 ;;
    --mem-access-ns) access_ns=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    --cycles) cycles=$2; shift 2 ;;
    --scalar) act_args+=(--scalar "$2"); shift 2 ;;
    --mem) [[ -f ${2#*=} ]] || die "--mem $2: file ${2#*=} not found"
           act_args+=(--mem "${2%%=*}=$(readlink -f "${2#*=}")"); shift 2 ;;
    --skip) [[ $2 =~ ^(asic|power|fpga)$ ]] || die "--skip $2: not one of asic, power, fpga"
            skip+="$2 "; shift 2 ;;
    --timeout) timeout_s=$2; shift 2 ;;
    -h|--help) sed -n '2,35p' "$0"; exit 0 ;;
    -*) die "unknown option $1" ;;
    *) pos+=("$1"); shift ;;
  esac
done
((${#pos[@]} == 2)) || die "usage: handoff.sh [options] <verilog-dir | kernel> <out>"
src=${pos[0]}
out=${pos[1]}
skipped() { [[ $skip == *" $1 "* ]]; }

for tool in python3 yosys; do command -v $tool >/dev/null || die "$tool not found (scripts/setup.sh installs it)"; done
skipped asic || command -v sta >/dev/null || die "sta not found (Debian package opensta; scripts/setup.sh)"
skipped power || command -v verilator >/dev/null || die "verilator not found (scripts/setup.sh)"
[[ -f $lib ]] || die "liberty $lib not found (Debian package qflow-tech-osu018)"

# The kernel's folder.
if [[ -d $src ]]; then
  dir=$(readlink -f "$src")
else
  matches=("$build"/hls/*/"${src}_rtl")
  [[ -d ${matches[0]} ]] || die "no Verilog folder for kernel '$src' under $build/hls/*/${src}_rtl (build it first: ninja -C $build hls/<block>/${src}_rtl/${src}.v)"
  dir=${matches[0]}
fi
flist=("$dir"/*.f)
[[ -f ${flist[0]} ]] || die "$dir: no file list (*.f) of rtl_gen"
((${#flist[@]} == 1)) || die "$dir: more than one file list: ${flist[*]}"
top=$(basename "${flist[0]}" .f)
qor=$dir/$top.qor.json
vfiles=()
while IFS= read -r f; do
  [[ -n $f ]] || continue
  [[ -f $f ]] || die "${flist[0]}: Verilog file $f not found"
  vfiles+=("$f")
done < "${flist[0]}"
grep -qE "^module[[:space:]]+$top([[:space:](#]|$)" "${vfiles[@]}" || die "${flist[0]}: no file defines module $top"
if [[ -z $clock_ns ]]; then
  clock_ns=10
  [[ -f $qor ]] && clock_ns=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["clock_ns"])' "$qor")
fi
python3 -c 'import sys; v = float(sys.argv[1]); sys.exit(0 if v > 0 else 1)' "$clock_ns" 2>/dev/null ||
  die "--clock-ns $clock_ns: not a positive number"

mkdir -p "$(dirname "$out")"
work=$(readlink -f "$(mktemp -d "$(dirname "$out")/.$(basename "$out").tmp.XXXXXX")")
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/reports" "$work/netlist"
t0=$SECONDS
log() { echo "handoff: $top: [$((SECONDS - t0)) s] $*" >&2; }

# ---- RTL, memories, ports, file list
python3 "$helpers/memories.py" --out "$work" --access-ns "$access_ns" "${vfiles[@]}"
python3 "$helpers/ports.py" --top "$top" --out "$work" "$work/rtl/$(basename "$(grep -lE "^module[[:space:]]+$top([[:space:](#]|$)" "${vfiles[@]}" | head -1)")"
[[ -f $qor ]] && cp "$qor" "$work/reports/rtl_gen.qor.json"
macro_models=()
for m in "$work"/macros/navion_*.v; do [[ -f $m ]] && macro_models+=("$m"); done
{
  for m in "${macro_models[@]}"; do echo "macros/$(basename "$m")"; done
  for f in "${vfiles[@]}"; do echo "rtl/$(basename "$f")"; done
} > "$work/files.f"
rtl_files=()
rel_rtl=()
for f in "${vfiles[@]}"; do rtl_files+=("$work/rtl/$(basename "$f")"); rel_rtl+=("rtl/$(basename "$f")"); done
rel_macros=()
for m in "${macro_models[@]}"; do rel_macros+=("macros/$(basename "$m")"); done

# ---- SDC
io_ns=$(python3 -c "print(round($clock_ns * $io_frac, 4))")
cat > "$work/$top.sdc" << EOF
# $top: timing constraints of the hand-off (scripts/handoff.sh).
# Clock: $clock_ns ns ($(python3 -c "print(round(1000 / $clock_ns, 2))") MHz) on port clk, ideal (no clock tree).
create_clock -name clk -period $clock_ns [get_ports clk]
# Inputs arrive, and outputs are needed, $io_ns ns ($io_frac of the period) after/before the edge.
set_input_delay $io_ns -clock clk [delete_from_list [all_inputs] [get_ports clk]]
set_output_delay $io_ns -clock clk [all_outputs]
# rst is synchronous and active high: an ordinary input timed to clk (above).
set_load 0.05 [all_outputs]
EOF

# ---- ASIC: Yosys onto osu018, hierarchical; OpenSTA
if ! skipped asic; then
  log "Yosys synthesis onto osu018"
  # ABC maps for the clock period and buffers and sizes the netlist (buffer,
  # upsize, dnsize) for a driving cell and load at the register outputs.
  printf 'set_driving_cell INVX1\nset_load 0.02\n' > "$work/reports/abc.constr"
  {
    echo "read_verilog -lib macros/blackbox.v"
    printf 'read_verilog -sv'; printf ' %q' "${rel_rtl[@]}"; printf '\n'
    echo "hierarchy -check -top $top"
    echo "synth -top $top"
    echo "dfflibmap -liberty $lib"
    echo "abc -D $(python3 -c "print(round($clock_ns * 1000))") -constr reports/abc.constr -liberty $lib"
    echo "opt_clean"
    echo "setundef -zero"
    echo "splitnets -ports -format __"
    echo "opt_clean"
    echo "tee -q -o reports/asic_area.txt stat -liberty $lib"
    echo "write_verilog -noattr -noexpr -nohex -nodec netlist/$top.v"
  } > "$work/reports/asic.ys"
  (cd "$work" && timeout --signal=KILL "$timeout_s" yosys -q -l reports/asic_yosys.log -s reports/asic.ys > /dev/null) ||
    die "Yosys (ASIC) failed or timed out after ${timeout_s} s: see the last lines of the log:
$(tail -5 "$work/reports/asic_yosys.log")"
  python3 "$helpers/netlist_names.py" "$work/netlist/$top.v" > "$work/reports/module_names.tsv"
  modules=$(sed -nE 's/^module ([A-Za-z_][A-Za-z0-9_]*)\(.*/\1/p' "$work/netlist/$top.v" | sort -u | tr '\n' ' ')
  log "OpenSTA timing"
  {
    echo "read_liberty $lib"
    echo "read_liberty macros/macros.lib"
    echo "read_verilog netlist/$top.v"
    echo "link_design $top"
    echo "read_sdc $top.sdc"
    echo "puts \"navion worst_slack [expr {[sta::worst_slack_cmd max] * 1e9}]\""
    echo "report_checks -path_delay max -digits 3 -fields {fanout cap slew} -format full_clock_expanded"
    echo "report_checks -path_delay min -digits 3"
    echo "report_tns"
    echo "report_wns"
    # Worst slack by path group (register and macro pins, the ports).
    echo "puts \"navion_group reg2reg\""
    echo "report_checks -path_delay max -from [all_registers -clock_pins] -to [all_registers -data_pins] -format summary -digits 4"
    echo "puts \"navion_group in2reg\""
    echo "report_checks -path_delay max -from [all_inputs] -to [all_registers -data_pins] -format summary -digits 4"
    echo "puts \"navion_group reg2out\""
    echo "report_checks -path_delay max -from [all_registers -clock_pins] -to [all_outputs] -format summary -digits 4"
    echo "puts \"navion_group end\""
    for m in $modules; do
      [[ $m == "$top" ]] && continue
      echo "link_design $m"
      echo "if {[llength [get_ports -quiet clk]]} {"
      echo "  create_clock -name clk -period $clock_ns [get_ports clk]"
      echo "  puts \"navion module_slack $m [expr {[sta::worst_slack_cmd max] * 1e9}]\""
      echo "} else {"
      echo "  puts \"navion module_slack $m none\""
      echo "}"
    done
  } > "$work/reports/timing.tcl"
  (cd "$work" && sta -no_init -no_splash -exit reports/timing.tcl > reports/timing.rpt 2>&1) ||
    die "OpenSTA failed: $(tail -5 "$work/reports/timing.rpt")"
  grep -q "^navion worst_slack" "$work/reports/timing.rpt" || die "OpenSTA gave no slack: $(grep -m3 -i error "$work/reports/timing.rpt")"
fi

# ---- Power: Verilator toggle counts of a run, OpenSTA report_power
if ! skipped power && ! skipped asic; then
  log "Verilator activity run"
  python3 "$helpers/activity_harness.py" --ports "$work/ports.json" --out "$work/reports/activity_harness.cpp"
  # A fixed folder beside <out> (not the random temporary one): compiler
  # caches find the same paths on the next run.
  act=$(readlink -f "$(dirname "$out")")/.$(basename "$out").activity
  rm -rf "$act"
  mkdir -p "$act"
  verilator --cc --exe --build -j 2 -O3 --coverage-toggle -Wno-fatal -Wno-lint -Wno-style --Mdir "$act" \
    --top-module "$top" -I"$work/macros" "${macro_models[@]}" "${rtl_files[@]}" "$work/reports/activity_harness.cpp" \
    -MAKEFLAGS "OBJCACHE=$(command -v ccache || true) CXX=${CXX:-clang++-16} LINK=${CXX:-clang++-16} OPT_FAST=-O1 OPT_SLOW=-O0 OPT_GLOBAL=-O1" \
    -CFLAGS -O1 -o harness > "$work/reports/activity_build.log" 2>&1 ||
    die "Verilator build of the activity run failed: $(grep -m5 -iE "error" "$work/reports/activity_build.log")"
  (cd "$work/macros" && "$act/harness" --cycles "$cycles" "${act_args[@]}" "$act/coverage.dat") > "$work/reports/activity_run.txt" ||
    die "activity run failed: $(cat "$work/reports/activity_run.txt")"
  ran=$(awk '{print $2}' "$work/reports/activity_run.txt")
  python3 "$helpers/activity.py" --top "$top" --cycles "$ran" --coverage "$act/coverage.dat" \
    --ports "$work/ports.json" --out "$work/reports/activity.tcl" > "$work/reports/activity.json"
  {
    echo "read_liberty $lib"
    echo "read_liberty macros/macros.lib"
    echo "read_verilog netlist/$top.v"
    echo "link_design $top"
    echo "read_sdc $top.sdc"
    echo "source reports/activity.tcl"
    echo "report_power -digits 6"
  } > "$work/reports/power.tcl"
  (cd "$work" && sta -no_init -no_splash -exit reports/power.tcl > reports/power.rpt 2>&1) ||
    die "OpenSTA power failed: $(tail -5 "$work/reports/power.rpt")"
  rm -rf "$act"
fi

# ---- FPGA: Yosys synth_xilinx (7-series), hierarchical
if ! skipped fpga; then
  log "Yosys synth_xilinx"
  {
    printf 'read_verilog -sv'; printf ' ../%q' "${rel_macros[@]}" "${rel_rtl[@]}"; printf '\n'
    echo "synth_xilinx -family xc7 -top $top"
    echo "tee -q -o ../reports/fpga_stat.txt stat"
  } > "$work/reports/fpga.ys"
  (cd "$work/macros" && timeout --signal=KILL "$timeout_s" yosys -q -l ../reports/fpga_yosys.log -s ../reports/fpga.ys > /dev/null) ||
    die "Yosys (synth_xilinx) failed or timed out after ${timeout_s} s: $(tail -5 "$work/reports/fpga_yosys.log")"
fi

# The scripts in reports/ run from the folder: cd <out>; sta reports/timing.tcl
# ---- Figures and README
python3 "$helpers/report.py" --dir "$work" --top "$top" --clock-ns "$clock_ns" --liberty "$lib" \
  --access-ns "$access_ns" --io-delay "$io_frac" > /dev/null
if [[ -e $out ]]; then
  old=$(mktemp -d "$(dirname "$out")/.$(basename "$out").old.XXXXXX")
  mv "$out" "$old/"
  mv "$work" "$out"
  rm -rf "$old"
else
  mv "$work" "$out"
fi
trap - EXIT
log "wrote $out"
