// Co-simulation figures for the QoR report: every rtl::<top>(...) call adds
// its cycles (start to done) and its wall time to per-module totals, which
// are written at process exit to $NAVION_QOR_DIR/<module>.measured.json
// (merged with what earlier processes wrote there, under a file lock, so a
// whole ctest run accumulates). Without NAVION_QOR_DIR nothing is written.
// Models built with PROFILE also count the cycles of every call per FSM
// state; those go to $NAVION_QOR_DIR/<module>.profile.json the same way.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace navion::rtl {

void record_call(const char* module, std::uint64_t cycles, double seconds);

// The cycles one call spent in each of the module's `states` FSM states
// (index as in the Verilog: S_IDLE first, S_DONE last). Summed per module;
// merged into <module>.profile.json ({"module", "calls", "cycles_total",
// "state_visits"}) with what is on disk when the state count matches, else the
// file is replaced (the kernel was recompiled) with a note on stderr.
void record_profile(const char* module, const std::uint64_t* visits, std::size_t states);

// Writes the totals now (also done at exit); returns the directory used, "" when
// NAVION_QOR_DIR is unset.
std::string flush_measurements();

}  // namespace navion::rtl
