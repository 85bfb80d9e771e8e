// The report tool: the gate flow (gates.sh, Yosys onto osu018) on modules whose
// cell count can be worked out by hand, memories kept out of the logic count,
// time-outs and Yosys errors reported as such, and the merge of a report with
// the scheduler's loops, co-simulation measurements and cached gate counts.
#include "qor_tool.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "scratch_dir.h"

namespace navion::qor {
namespace {

namespace fs = std::filesystem;

// A fresh directory, removed when the test process exits.
fs::path tempDir(const std::string& name) {
  return rtlgen::testing::processScratchDir("qor_tool_test_" + name);
}

// <dir>/<module>.v, <module>.f and a minimal <module>.qor.json.
fs::path kernel(const fs::path& dir, const std::string& module, const std::string& verilog) {
  std::ofstream(dir / (module + ".v")) << verilog;
  std::ofstream(dir / (module + ".f")) << (dir / (module + ".v")).string() << "\n";
  Json j;
  j["format"] = "navion-qor-1";
  j["kernel"] = {{"module", module}, {"top", module}, {"clock_ns", 10}, {"compile_seconds", 0.1}};
  j["latency"] = {{"fsm_states", 3},
                  {"straight_path_states", 1},
                  {"scheduled_cycles", 2},
                  {"scheduled_max_cycles", 2}};
  j["loops"] = Json::array();
  j["registers"] = {{"bits", 16}};
  j["operators"] = Json::array({{{"kind", "add"}, {"width", 16}, {"count", 1}}});
  j["memories"] = Json::array();
  j["memory_bits"] = 0;
  j["critical_path_ns"] = 1.14;
  j["gates"] = nullptr;
  j["measured"] = nullptr;
  fs::path p = dir / (module + ".qor.json");
  std::ofstream(p) << j.dump(2);
  return p;
}

Options options() {
  Options o;
  o.gatesScript = NAVION_QOR_GATES_SCRIPT;
  o.timeoutS = 120;
  return o;
}

const char* kAdder =
    "module add16(input [15:0] a, input [15:0] b, output [15:0] s);\n  assign s = a + "
    "b;\nendmodule\n";

// A 16-bit ripple-carry adder by hand: 15 full adders of 9 NAND2 each and a
// half adder of 5 (the carry out is dropped): 140 NAND2. ABC's mapping onto
// osu018 (XOR/XNOR, AOI/OAI cells) must land within [0.6, 1.5] x 140.
TEST(QorGates, SixteenBitAdderIsNearItsHandCount) {
  fs::path d = tempDir("add16");
  fs::path q = kernel(d, "add16", kAdder);
  Json g = runGates(q, "add16", options());
  ASSERT_EQ(g["status"], "ok") << g.dump(2);
  const double eq = g["nand2_eq"].get<double>();
  std::printf("add16: %.1f NAND2 eq. in %d cells (hand count 140)\n", eq, g["cells"].get<int>());
  EXPECT_GE(eq, 0.6 * 140) << g.dump(2);
  EXPECT_LE(eq, 1.5 * 140) << g.dump(2);
  EXPECT_EQ(g["flip_flops"], 0);
  EXPECT_EQ(g["nand2_area"], 24);  // NAND2X1 of osu018
  EXPECT_DOUBLE_EQ(eq, std::round(g["area"].get<double>() / 24 * 10) / 10);
  EXPECT_TRUE(g["memories"].empty());
}

// The same adder with a registered sum: exactly 16 flip-flops (DFFPOSX1, area
// 96 = 4 NAND2 each) on top of the adder.
TEST(QorGates, RegisteredSumAddsSixteenFlipFlops) {
  fs::path d = tempDir("add16r");
  fs::path q =
      kernel(d, "add16r",
             "module add16r(input clk, input [15:0] a, input [15:0] b, output reg [15:0] s);\n"
             "  always @(posedge clk) s <= a + b;\nendmodule\n");
  Json g = runGates(q, "add16r", options());
  ASSERT_EQ(g["status"], "ok") << g.dump(2);
  EXPECT_EQ(g["flip_flops"], 16) << g.dump(2);
  EXPECT_EQ(g["cell_counts"]["DFFPOSX1"], 16) << g.dump(2);
  EXPECT_GE(g["nand2_eq"].get<double>(), 0.6 * 140 + 16 * 4);
  EXPECT_LE(g["nand2_eq"].get<double>(), 1.5 * 140 + 16 * 4);
}

// A 256 x 8 RAM stays one memory macro: its 2,048 bits are listed as a memory,
// not mapped onto flip-flops (only the 8-bit address register around it is).
TEST(QorGates, MemoriesAreNotMappedToFlipFlops) {
  fs::path d = tempDir("ram");
  fs::path q = kernel(d, "ram256",
                      "module ram256(input clk, input we, input [7:0] addr, input [7:0] wdata, "
                      "output reg [7:0] rdata);\n"
                      "  reg [7:0] buf_mem [0:255];\n"
                      "  always @(posedge clk) begin\n"
                      "    if (we) buf_mem[addr] <= wdata;\n"
                      "    else rdata <= buf_mem[addr];\n"
                      "  end\nendmodule\n");
  Json g = runGates(q, "ram256", options());
  ASSERT_EQ(g["status"], "ok") << g.dump(2);
  ASSERT_EQ(g["memories"].size(), 1u) << g.dump(2);
  EXPECT_EQ(g["memories"][0]["name"], "buf_mem");
  EXPECT_EQ(g["memories"][0]["words"], 256);
  EXPECT_EQ(g["memories"][0]["width"], 8);
  EXPECT_LT(g["flip_flops"].get<int>(), 64) << g.dump(2);
  EXPECT_LT(g["nand2_eq"].get<double>(), 200) << g.dump(2);
}

// Hierarchical count: the library module (one file of the .f list) is
// synthesized once, the top with it as a black box, total = own + 2 x module;
// with no constant into the instances it agrees with flat synthesis within
// 15 % (ABC maps the module alone and inside the flat netlist differently:
// +9.3 % measured at W = 16; real kernels: docs/qor.md).
TEST(QorGates, HierarchicalCountSumsInstancesAndAgreesWithFlat) {
  fs::path d = tempDir("hier");
  fs::create_directories(d / "lib");
  std::ofstream(d / "lib" / "mac.v") << "module mac #(parameter integer W = 8) (input clk, input "
                                        "[W-1:0] a, input [W-1:0] b, output reg [W-1:0] r);\n"
                                        "  always @(posedge clk) r <= a * b + r;\nendmodule\n";
  fs::path q = kernel(d, "two_macs",
                      "module two_macs(input clk, input [15:0] a, input [15:0] b, input [15:0] c, "
                      "output [15:0] s);\n"
                      "  wire [15:0] p, q;\n"
                      "  mac #(.W(16)) u_p (.clk(clk), .a(a), .b(b), .r(p));\n"
                      "  mac #(.W(16)) u_q (.clk(clk), .a(b ^ c), .b(a + c), .r(q));\n"
                      "  assign s = p ^ q;\nendmodule\n");
  std::ofstream(d / "two_macs.f") << (d / "lib" / "mac.v").string() << "\n"
                                  << (d / "two_macs.v").string() << "\n";
  Options o = options();
  o.gatesCache = (d / "cache").string();
  Json h = runGates(q, "two_macs", o);
  ASSERT_EQ(h["status"], "ok") << h.dump(2);
  EXPECT_EQ(h["method"], "hierarchical");
  ASSERT_EQ(h["modules"].size(), 1u) << h.dump(2);
  const Json& m = h["modules"][0];
  EXPECT_EQ(m["module"], "mac");
  EXPECT_EQ(m["params"], "W=16");
  EXPECT_EQ(m["instances"], 2);
  EXPECT_EQ(m["flip_flops"], 16);
  const double own = h["own"]["nand2_eq"].get<double>(), mod = m["nand2_eq"].get<double>();
  EXPECT_NEAR(h["nand2_eq"].get<double>(), own + 2 * mod, 0.11) << h.dump(2);
  EXPECT_EQ(h["flip_flops"], 32);
  EXPECT_FALSE(fs::is_empty(d / "cache"));  // the module's count is kept for the next kernel
  o.flatGates = true;
  Json f = runGates(q, "two_macs", o);
  ASSERT_EQ(f["status"], "ok") << f.dump(2);
  EXPECT_FALSE(f.contains("method"));
  const double flat = f["nand2_eq"].get<double>(), hier = h["nand2_eq"].get<double>();
  std::printf("two_macs: hierarchical %.1f (own %.1f + 2 x %.1f), flat %.1f NAND2 eq. (%+.1f %%)\n",
              hier, own, mod, flat, 100 * (hier - flat) / flat);
  EXPECT_NEAR(hier, flat, 0.15 * flat);
  EXPECT_EQ(f["flip_flops"], 32);
}

TEST(QorGates, TimeoutIsReportedNotWaitedFor) {
  fs::path d = tempDir("timeout");
  fs::path q =
      kernel(d, "big",
             "module big(input [63:0] a, input [63:0] b, output [63:0] p, output [63:0] q);\n"
             "  assign p = a * b;\n  assign q = a / (b | 64'd1);\nendmodule\n");
  Options o = options();
  o.timeoutS = 1;
  o.gates = true;
  o.roots = {d.string()};
  std::ostringstream log;
  Json r = loadReport(q, o, log);
  ASSERT_TRUE(r["gates"].is_object()) << r.dump(2);
  EXPECT_EQ(r["gates"]["status"], "timeout") << r["gates"].dump(2);
  EXPECT_LT(r["gates"]["seconds"].get<double>(), 10.0);
  std::ostringstream table;
  printTable({r}, table, false, false);
  EXPECT_NE(table.str().find("timeout (1 s)"), std::string::npos) << table.str();
  // Without --gates the cached time-out is shown, not retried.
  EXPECT_EQ(loadReport(q, options(), log)["gates"]["status"], "timeout");
}

TEST(QorGates, YosysErrorIsReportedWithItsMessage) {
  fs::path d = tempDir("broken");
  fs::path q =
      kernel(d, "broken", "module broken(input a, output b);\n  assign b = a +;\nendmodule\n");
  Options o = options();
  o.gates = true;
  std::ostringstream log;
  Json r = loadReport(q, o, log);
  EXPECT_EQ(r["gates"]["status"], "failed") << r["gates"].dump(2);
  EXPECT_NE(r["gates"]["error"].get<std::string>().find("broken.v:2"), std::string::npos)
      << r["gates"].dump(2);
  std::ostringstream table;
  printTable({r}, table, true, true);
  EXPECT_NE(table.str().find("| failed |"), std::string::npos) << table.str();
  EXPECT_NE(table.str().find("Yosys failed:"), std::string::npos) << table.str();
  // A failure is not cached: the next run tries again.
  EXPECT_FALSE(fs::exists(d / "broken.gates.json"));
}

TEST(QorTool, MergesSchedulerLoopsMeasurementsAndCachedGates) {
  fs::path d = tempDir("merge");
  fs::path q = kernel(d, "add16", kAdder);
  {
    Json j = Json::parse(std::ifstream(q));
    j["loops"] = Json::array({{{"name", "rows"},
                               {"location", "k.cpp:4"},
                               {"depth", 1},
                               {"ii_achieved", 6},
                               {"trip_count", 100},
                               {"pipelined", false},
                               {"reason", "not pipelined"}},
                              {{"name", "loop_9"},
                               {"location", "k.cpp:9"},
                               {"depth", 1},
                               {"ii_achieved", 4},
                               {"trip_count", nullptr},
                               {"pipelined", false},
                               {"reason", "not pipelined"}}});
    // The scheduler's figures of the same kernel, in the same report.
    j["pipelines"] = Json::parse(
        R"([{"name": "rows", "location": "/src/k.cpp:4", "ii_requested": 1, "ii_achieved": 2, "pipelined": true, "depth": 5, "trip_count": null, "reason": "memory port a"}, {"name": "other", "location": "k.cpp:9", "ii_requested": 0, "ii_achieved": 0, "pipelined": false, "depth": 0, "trip_count": 3, "reason": "no pragma"}])");
    std::ofstream(q) << j.dump(2);
  }
  fs::create_directories(d / "qor");
  std::ofstream(d / "qor" / "add16.measured.json")
      << R"({"module": "add16", "calls": 4, "cycles_total": 40, "cycles_min": 9, "cycles_max": 11, "sim_seconds": 0.001, "cycles_per_second": 40000})";
  Options o = options();
  o.roots = {d.string()};
  o.measuredDirs = {(d / "qor").string()};
  o.gates = true;
  std::ostringstream log;
  Json r = loadReport(q, o, log);
  ASSERT_EQ(r["loops"].size(), 2u) << r["loops"].dump(2);
  EXPECT_EQ(r["loops"][0]["ii_achieved"], 2);
  EXPECT_EQ(r["loops"][0]["ii_requested"], 1);
  EXPECT_EQ(r["loops"][0]["pipelined"], true);
  EXPECT_EQ(r["loops"][0]["reason"], "memory port a");
  EXPECT_EQ(r["loops"][0]["depth"],
            1);  // loop nesting; the scheduler's depth is its pipeline stages
  EXPECT_EQ(r["loops"][0]["pipeline_depth"], 5);
  EXPECT_EQ(r["loops"][0]["trip_count"], 100);  // a null from the scheduler keeps the known count
  EXPECT_EQ(r["loops"][0]["cycles"], 99 * 2 + 5);
  // Matched by file:line; not pipelined: its II stays the iteration's cycles.
  EXPECT_EQ(r["loops"][1]["ii_achieved"], 4);
  EXPECT_EQ(r["loops"][1]["pipelined"], false);
  EXPECT_EQ(r["loops"][1]["trip_count"], 3);
  EXPECT_EQ(r["loops"][1]["reason"], "no pragma");
  EXPECT_EQ(r["measured"]["calls"], 4);
  EXPECT_EQ(r["gates"]["status"], "ok");
  ASSERT_TRUE(fs::exists(d / "add16.gates.json"));
  // The merged report is written back and the gate count is cached with the Verilog's hash.
  Json back = Json::parse(std::ifstream(q));
  EXPECT_EQ(back["gates"]["verilog_hash"], verilogHash(q));
  std::ostringstream table;
  printTable({r}, table, false, false);
  EXPECT_NE(table.str().find("9-11"), std::string::npos) << table.str();
  EXPECT_NE(table.str().find("rows=2p"), std::string::npos) << table.str();
  EXPECT_NE(table.str().find("0.04"), std::string::npos) << table.str();  // Mcycles/s
  // Without --gates the cached count is used; a changed Verilog makes it stale.
  Options noGates = options();
  EXPECT_EQ(loadReport(q, noGates, log)["gates"]["status"], "ok");
  std::ofstream(d / "add16.v", std::ios::app) << "// changed\n";
  EXPECT_EQ(loadReport(q, noGates, log)["gates"]["status"], "stale");
}

TEST(QorTool, FindsReportsAndSelectsKernels) {
  fs::path d = tempDir("find");
  fs::create_directories(d / "a" / "obj");
  fs::create_directories(d / "b");
  kernel(d / "a", "alpha", kAdder);
  kernel(d / "b", "beta", kAdder);
  kernel(d / "a" / "obj", "hidden", kAdder);  // Verilator's object directories are skipped
  Options o = options();
  o.roots = {d.string()};
  std::vector<fs::path> all = findReports(o);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].filename(), "alpha.qor.json");
  EXPECT_EQ(all[1].filename(), "beta.qor.json");
  o.kernels = {"b*"};
  ASSERT_EQ(findReports(o).size(), 1u);
  EXPECT_EQ(findReports(o)[0].filename(), "beta.qor.json");
  o.kernels = {"gamma"};
  std::ostringstream out, err;
  EXPECT_EQ(run(o, "", "", out, err), 1);
  EXPECT_NE(err.str().find("no <kernel>.qor.json found"), std::string::npos) << err.str();
}

TEST(QorTool, MalformedReportNamesTheFileAndField) {
  fs::path d = tempDir("bad");
  std::ofstream(d / "bad.qor.json") << "{\"kernel\": {";
  Options o = options();
  std::ostringstream log;
  try {
    loadReport(d / "bad.qor.json", o, log);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.qor.json: not valid JSON"), std::string::npos)
        << e.what();
  }
  std::ofstream(d / "bad.qor.json") << R"({"kernel": {"module": "bad"}, "latency": {}})";
  try {
    loadReport(d / "bad.qor.json", o, log);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.qor.json: field 'loops' missing"), std::string::npos)
        << e.what();
  }
}

// A report with a two-deep nest and a loop after it, and a profile of its
// 9 states: idle, entry, rows (2 states), cols (2), rows again, tail, done.
fs::path profiledKernel(const fs::path& dir) {
  fs::path q = kernel(dir, "prof", kAdder);
  Json j = Json::parse(std::ifstream(q));
  j["latency"]["fsm_states"] = 9;
  j["loops"] = Json::array({{{"name", "rows"},
                             {"location", "k.cpp:4"},
                             {"depth", 1},
                             {"ii_achieved", 30},
                             {"pipelined", false}},
                            {{"name", "cols"},
                             {"location", "k.cpp:6"},
                             {"depth", 2},
                             {"parent", "rows"},
                             {"ii_achieved", 2},
                             {"pipelined", false}},
                            {{"name", "tail"},
                             {"location", "k.cpp:9"},
                             {"depth", 1},
                             {"ii_achieved", 1},
                             {"pipelined", true}}});
  j["state_loops"] = Json::array({-1, -1, 0, 0, 1, 1, 0, 2, -1});
  std::ofstream(q) << j.dump(2);
  fs::create_directories(dir / "qor");
  std::ofstream(dir / "qor" / "prof.profile.json")
      << R"({"module": "prof", "calls": 2, "cycles_total": 294, "state_visits": [2, 4, 8, 8, 120, 120, 8, 24, 0]})";
  return q;
}

TEST(QorProfile, InnerLoopCyclesCountInTheirParents) {
  fs::path d = tempDir("profile");
  fs::path q = profiledKernel(d);
  Options o = options();
  o.measuredDirs = {(d / "qor").string()};
  o.profile = true;
  std::ostringstream log;
  Json r = loadReport(q, o, log);
  ASSERT_TRUE(r.contains("profile")) << log.str();
  EXPECT_EQ(r["profile"]["file"], (d / "qor" / "prof.profile.json").string());
  ProfileSummary s = summarizeProfile(r, r["profile"]);
  EXPECT_EQ(s.calls, 2u);
  EXPECT_EQ(s.cycles, 294u);
  EXPECT_EQ(s.outside, 6u);  // idle and entry
  ASSERT_EQ(s.loops.size(), 3u);
  EXPECT_EQ(s.loops[0].loop, 0u);
  EXPECT_EQ(s.loops[0].self, 24u);
  EXPECT_EQ(s.loops[0].inclusive, 24u + 240u);
  EXPECT_EQ(s.loops[1].self, 240u);
  EXPECT_EQ(s.loops[1].inclusive, 240u);
  EXPECT_EQ(s.loops[2].self, 24u);
  EXPECT_EQ(s.loops[2].inclusive, 24u);
  EXPECT_EQ(s.outside + s.loops[0].inclusive + s.loops[2].inclusive, s.cycles);
  // Not written into the report on disk.
  EXPECT_FALSE(Json::parse(std::ifstream(q)).contains("profile"));

  std::ostringstream table;
  printProfile(r, s, table, false, 0);
  const std::string t = table.str();
  EXPECT_NE(t.find("prof profile: 2 calls, 294 cycles"), std::string::npos) << t;
  EXPECT_NE(t.find("rows "), std::string::npos) << t;
  EXPECT_NE(t.find("  cols "), std::string::npos) << t;  // indented by depth
  EXPECT_NE(t.find("89.8"), std::string::npos) << t;     // 264 of 294 cycles
  EXPECT_NE(t.find("(outside loops)"), std::string::npos) << t;
  EXPECT_LT(t.find("rows"), t.find("cols"));
  EXPECT_LT(t.find("cols"), t.find("tail"));
  // The loop of the most cycles only, still in loop order.
  std::ostringstream top;
  printProfile(r, s, top, true, 1);
  EXPECT_NE(top.str().find("| rows | k.cpp:4 | 30 | no | 264 | 89.8 | 24 |"), std::string::npos)
      << top.str();
  EXPECT_EQ(top.str().find("tail"), std::string::npos) << top.str();
  EXPECT_NE(top.str().find("| (outside loops) |"), std::string::npos) << top.str();

  // The whole command: the profile after the kernel table, also in Markdown.
  o.roots = {d.string()};
  std::ostringstream out, err;
  const fs::path md = d / "qor.md";
  EXPECT_EQ(run(o, md.string(), "", out, err), 0) << err.str();
  EXPECT_NE(out.str().find("prof profile:"), std::string::npos) << out.str();
  std::stringstream mdText;
  mdText << std::ifstream(md).rdbuf();
  EXPECT_NE(mdText.str().find("#### prof profile:"), std::string::npos) << mdText.str();
  EXPECT_NE(mdText.str().find("| &nbsp;&nbsp;cols |"), std::string::npos) << mdText.str();
}

TEST(QorProfile, ProfileOfAnotherStateCountIsAnErrorNamingBothFiles) {
  fs::path d = tempDir("profile_stale");
  fs::path q = profiledKernel(d);
  const fs::path p = d / "qor" / "prof.profile.json";
  std::ofstream(p)
      << R"({"module": "prof", "calls": 1, "cycles_total": 7, "state_visits": [1, 2, 4]})";
  Options o = options();
  o.measuredDirs = {(d / "qor").string()};
  o.profile = true;
  std::ostringstream log;
  Json r = loadReport(q, o, log);
  try {
    summarizeProfile(r, r["profile"]);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(p.string() + " has 3 states"), std::string::npos) << m;
    EXPECT_NE(m.find(q.string() + " has 9"), std::string::npos) << m;
  }
  o.roots = {d.string()};
  std::ostringstream out, err;
  EXPECT_EQ(run(o, "", "", out, err), 1);
  EXPECT_NE(err.str().find(p.string() + " has 3 states"), std::string::npos) << err.str();
  EXPECT_EQ(out.str().find("prof profile:"), std::string::npos) << out.str();
  // A report without state_loops (an older rtl_gen) is named as well.
  r.erase("state_loops");
  try {
    summarizeProfile(r, r["profile"]);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("field 'state_loops' missing"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace navion::qor
