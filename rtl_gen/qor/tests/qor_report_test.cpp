// <n>.qor.json as rtl_gen writes it: well-formed, and its figures agree with
// counts taken independently from the generated Verilog (memory declarations,
// multiplier instances, operator symbols) and with the loop structure of the source.
#include "qor_report.h"

#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "naming.h"
#include "test_support.h"

namespace rtlgen {
namespace {

using Json = nlohmann::json;

Json report(const testing::Compiled& c, const std::string& top) {
  KernelOptions o;
  o.name = "m";
  o.top = top;
  o.sources = {"snippet.cpp"};
  return Json::parse(reportJson(c.result, o, 0.5));
}

size_t countOf(const std::string& text, const std::regex& re) {
  return size_t(
      std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()));
}

const char* kMemories =
    "static const unsigned short kTab[16] = {1, 2, 3, 5, 8, 13, 21, 34, 55, 89, 144, 233, 377, "
    "610, 987, 1597};\n"
    "static unsigned char history[40];\n"
    "int top(const int* in, int* out, int n) {\n"
    "  int buf[24];\n"
    "  for (int i = 0; i < 24; ++i) buf[i] = in[i] + kTab[i & 15];\n"
    "  int s = 0;\n"
    "  for (int i = 0; i < n; ++i) { s += buf[i % 24]; history[i % 40] = (unsigned char)s; }\n"
    "  out[0] = s + history[n % 40];\n"
    "  return s;\n"
    "}\n";

TEST(QorReport, JsonIsWellFormed) {
  auto c = testing::compileSnippet(kMemories, "top");
  Json j = report(*c, "top");
  for (const char* key :
       {"format", "kernel", "latency", "loops", "registers", "operators", "units",
        "memory_accesses", "memories", "memory_bits", "critical_path_ns", "gates", "measured"})
    EXPECT_TRUE(j.contains(key)) << key << " missing in\n" << j.dump(2);
  EXPECT_EQ(j["format"], "navion-qor-1");
  EXPECT_EQ(j["kernel"]["module"], "m");
  EXPECT_EQ(j["kernel"]["compile_seconds"], 0.5);
  EXPECT_EQ(j["latency"]["fsm_states"], c->result.verilog.stats.states);
  EXPECT_EQ(j["registers"]["bits"], c->result.verilog.stats.registerBits);
  EXPECT_DOUBLE_EQ(j["critical_path_ns"].get<double>(),
                   std::round(c->result.schedule.criticalPathNs * 1000) / 1000);
  EXPECT_TRUE(j["gates"].is_null());
  EXPECT_TRUE(j["measured"].is_null());
  // n is data: no constant latency, but an upper bound and a straight path.
  EXPECT_TRUE(j["latency"]["scheduled_cycles"].is_null());
  EXPECT_GT(j["latency"]["straight_path_states"].get<int>(), 0);
}

// The module's figures (the keys of the former <n>.stats.json) are in the
// same report, equal to the emitter's and the scheduler's; writeReport puts
// one text under both file names.
TEST(QorReport, ModuleFiguresAndPipelinesInTheOneReport) {
  auto c = testing::compileSnippet(
      "int top(const int* x, int* y) {\n  int s = 0;\nscale:\n#pragma clang loop "
      "pipeline_initiation_interval(1)\n"
      "  for (int i = 0; i < 32; ++i) { y[i] = x[i] * 3; s += x[i]; }\n  return s;\n}\n",
      "top");
  Json j = report(*c, "top");
  const ModuleStats& s = c->result.verilog.stats;
  EXPECT_EQ(j["module"], "m");
  EXPECT_EQ(j["top"], "top");
  EXPECT_EQ(j["clock_ns"], 10.0);
  EXPECT_EQ(j["states"], s.states);
  EXPECT_EQ(j["register_bits"], s.registerBits);
  EXPECT_EQ(j["memory_bits"], s.memoryBits);
  EXPECT_EQ(j["multipliers"], s.multipliers);
  EXPECT_EQ(j["dividers"], s.dividers);
  EXPECT_EQ(j["fp64_units"], s.fp64Units);
  EXPECT_EQ(j["fp64_operations"], s.fp64Operations);
  ASSERT_EQ(j["memories"].size(), c->result.memories.banks.size());
  for (size_t i = 0; i < j["memories"].size(); ++i)
    EXPECT_EQ(j["memories"][i]["depth"], c->result.memories.banks[i].depth)
        << j["memories"][i].dump();
  ASSERT_EQ(j["pipelines"].size(), c->result.schedule.loops.size());
  ASSERT_EQ(j["pipelines"].size(), 1u) << j["pipelines"].dump(2);
  const LoopPipeline& l = c->result.schedule.loops[0];
  const Json& p = j["pipelines"][0];
  EXPECT_EQ(p["name"], "scale");
  EXPECT_EQ(p["ii_requested"], 1);
  EXPECT_EQ(p["ii_achieved"], l.iiAchieved);
  EXPECT_EQ(p["pipelined"], l.iiAchieved > 0);
  EXPECT_EQ(p["depth"], l.depth);
  EXPECT_EQ(p["trip_count"], 32);
  EXPECT_EQ(p["line"], 5);
  EXPECT_TRUE(j["flatten"].is_array());

  const testing::ScratchDir dir("qor_report_test");
  KernelOptions o;
  o.name = "m";
  o.top = "top";
  writeReport(c->result, o, dir.path().string(), 0.25);
  std::ifstream q(dir.path() / "m.qor.json");
  std::stringstream qs;
  qs << q.rdbuf();
  EXPECT_EQ(qs.str(), reportJson(c->result, o, 0.25));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "m.stats.json"))
      << "one report file per kernel";
}

TEST(QorReport, MemoryBitsAreWordsTimesWidthOfTheVerilogDeclarations) {
  auto c = testing::compileSnippet(kMemories, "top");
  Json j = report(*c, "top");
  const std::string& v = c->result.verilog.text;
  // reg [W-1:0] <bank>_mem [0:D-1];  (no range for 1-bit words)
  std::regex decl(R"(reg (\[(\d+):0\] )?(\w+)_mem \[0:(\d+)\];)");
  std::map<std::string, std::pair<uint64_t, uint64_t>> declared;  // name -> words, width
  uint64_t total = 0;
  for (auto it = std::sregex_iterator(v.begin(), v.end(), decl); it != std::sregex_iterator();
       ++it) {
    uint64_t width = (*it)[2].matched ? std::stoull((*it)[2]) + 1 : 1;
    uint64_t words = std::stoull((*it)[4]) + 1;
    declared[(*it)[3]] = {words, width};
    total += words * width;
  }
  ASSERT_EQ(declared.size(), 3u) << v;  // kTab (ROM), history (RAM), buf (RAM)
  size_t onChip = 0;
  for (const Json& m : j["memories"]) {
    if (m["kind"] == "port") {
      EXPECT_EQ(m["bits"], 0);
      continue;
    }
    ++onChip;
    const std::string name = m["name"];
    ASSERT_TRUE(declared.count(name)) << name << " not declared in the Verilog";
    EXPECT_EQ(m["words"].get<uint64_t>(), declared[name].first) << name;
    EXPECT_EQ(m["width"].get<uint64_t>(), declared[name].second) << name;
    EXPECT_EQ(m["bits"].get<uint64_t>(), declared[name].first * declared[name].second) << name;
  }
  EXPECT_EQ(onChip, declared.size());
  EXPECT_EQ(j["memory_bits"].get<uint64_t>(), total);
  std::map<std::string, std::string> kinds;
  for (const Json& m : j["memories"]) kinds[m["source"]] = m["kind"];
  EXPECT_EQ(kinds["kTab"], "rom");
  EXPECT_EQ(kinds["history"], "ram");
  EXPECT_EQ(kinds["in"], "port");
}

TEST(QorReport, OperatorCountsAgreeWithTheVerilog) {
  // Each operation is one operator instance in the FSMD (no sharing): the
  // Verilog has one " + " per add, " - " per sub, " ^ " per xor, and one
  // navion_mul instance per multiply of 16 bits and more.
  auto c = testing::compileSnippet(
      "long top(long a, long b, int c, int d, short e) {\n"
      "  long x = a * b + c;\n"
      "  int y = c * d - (int)a;\n"
      "  short z = (short)(e * e);\n"
      "  return (x ^ y) + z - (b ^ d);\n"
      "}\n",
      "top");
  Json j = report(*c, "top");
  const std::string& v = c->result.verilog.text;
  std::map<std::string, int> byKind;
  std::map<std::string, int> mulByWidth;
  for (const Json& op : j["operators"]) {
    byKind[op["kind"]] += op["count"].get<int>();
    if (op["kind"] == "mul")
      mulByWidth[std::to_string(op["width"].get<int>())] += op["count"].get<int>();
  }
  EXPECT_EQ(size_t(byKind["add"]), countOf(v, std::regex(R"( \+ )"))) << v;
  EXPECT_EQ(size_t(byKind["sub"]), countOf(v, std::regex(R"( - )"))) << v;
  EXPECT_EQ(size_t(byKind["xor"]), countOf(v, std::regex(R"( \^ )"))) << v;
  EXPECT_EQ(size_t(byKind["mul"]), countOf(v, std::regex(R"(navion_mul #\(\.W\()"))) << v;
  EXPECT_EQ(size_t(mulByWidth["64"]), countOf(v, std::regex(R"(navion_mul #\(\.W\(64\))"))) << v;
  EXPECT_EQ(byKind["mul"], j["units"]["multipliers"].get<int>());
  EXPECT_EQ(byKind["mul"], 3);  // a*b (64), c*d (32), e*e (16)
  EXPECT_EQ(byKind["xor"], 2);
}

TEST(QorReport, LoopsCarryLabelsTripCountsAndIterationStates) {
  auto c = testing::compileSnippet(
      "void top(const int* in, int* out) {\n"
      "rows:\n"
      "  for (int i = 0; i < 5; ++i) {\n"
      "  cols:\n"
      "    for (int j = 0; j < 7; ++j) out[i * 7 + j] = in[i * 7 + j] + i;\n"
      "  }\n"
      "  for (int k = 0; k < 3; ++k) out[40 + k] = in[k];\n"
      "}\n",
      "top");
  Json j = report(*c, "top");
  ASSERT_EQ(j["loops"].size(), 3u) << j["loops"].dump(2);
  const Json& rows = j["loops"][0];
  const Json& cols = j["loops"][1];
  const Json& tail = j["loops"][2];
  EXPECT_EQ(rows["name"], "rows");
  EXPECT_EQ(rows["location"], "snippet.cpp:3");
  EXPECT_EQ(rows["depth"], 1);
  EXPECT_EQ(cols["name"], "cols");
  EXPECT_EQ(cols["parent"], "rows");
  EXPECT_EQ(cols["depth"], 2);
  EXPECT_EQ(tail["name"], "loop_7");  // no label
  EXPECT_EQ(rows["trip_count"], 5);
  EXPECT_EQ(cols["trip_count"], 7);
  EXPECT_EQ(tail["trip_count"], 3);
  for (const Json& l : j["loops"]) {
    EXPECT_FALSE(l["pipelined"].get<bool>());
    EXPECT_EQ(l["reason"], "not pipelined");
    // Not pipelined: one iteration starts when the previous one ends.
    EXPECT_EQ(l["cycles"].get<uint64_t>(),
              l["trip_count"].get<uint64_t>() * l["ii_achieved"].get<uint64_t>())
        << l.dump();
  }
  // The inner loop is a single block: its II is its state count. The outer
  // iteration holds the inner loop's cycles instead of one pass through it.
  EXPECT_EQ(cols["ii_achieved"], cols["iteration_states"]);
  EXPECT_EQ(rows["ii_achieved"].get<int>(), rows["iteration_states"].get<int>() -
                                                cols["iteration_states"].get<int>() +
                                                cols["cycles"].get<int>());
  // Constant trip counts: a whole-kernel latency, equal to its upper bound.
  ASSERT_TRUE(j["latency"]["scheduled_cycles"].is_number());
  EXPECT_EQ(j["latency"]["scheduled_cycles"], j["latency"]["scheduled_max_cycles"]);
  EXPECT_EQ(j["latency"]["scheduled_cycles"],
            j["latency"]["scheduled_min_cycles"]);  // no branch in the bodies
  EXPECT_GT(j["latency"]["scheduled_cycles"].get<uint64_t>(),
            rows["cycles"].get<uint64_t>() + tail["cycles"].get<uint64_t>());
}

TEST(QorReport, BranchInALoopGivesALatencyRange) {
  // The odd iterations do a multiply (several states), the even ones an add.
  auto c = testing::compileSnippet(
      "void top(const int* in, int* out) {\n"
      "  for (int i = 0; i < 8; ++i) out[i] = (i & 1) ? in[i] * in[i + 1] * 3 : in[i] + 1;\n"
      "}\n",
      "top");
  Json j = report(*c, "top");
  ASSERT_EQ(j["loops"].size(), 1u);
  const Json& l = j["loops"][0];
  const uint64_t lo = j["latency"]["scheduled_min_cycles"], hi = j["latency"]["scheduled_cycles"];
  EXPECT_LT(lo, hi);
  EXPECT_EQ(l["min_cycles"].get<uint64_t>(), 8 * l["iteration_min_cycles"].get<uint64_t>());
  EXPECT_EQ(l["cycles"].get<uint64_t>(), 8 * l["ii_achieved"].get<uint64_t>());
  EXPECT_EQ(hi - lo, l["cycles"].get<uint64_t>() - l["min_cycles"].get<uint64_t>());
}

TEST(QorReport, StraightLineKernelLatencyIsItsStatesPlusOne) {
  auto c = testing::compileSnippet("int top(int a, int b) { return (a + b) ^ (a - b); }\n", "top");
  Json j = report(*c, "top");
  EXPECT_TRUE(j["loops"].empty());
  // idle -> body states -> done: one cycle per body state, one into done.
  EXPECT_EQ(j["latency"]["straight_path_states"].get<int>(), c->result.schedule.totalStates());
  EXPECT_EQ(j["latency"]["scheduled_cycles"].get<int>(), c->result.schedule.totalStates() + 1);
}

// "state_loops": one entry per FSM state in the order of the Verilog's
// localparams, each the innermost loop holding the state's block.
TEST(QorReport, StateLoopsMapEveryFsmStateToItsInnermostLoop) {
  auto c = testing::compileSnippet(
      "int top(const int* in, int* out, int n) {\n"
      "  int s = in[0] * 3 + n;\n"
      "rows:\n"
      "  for (int i = 0; i < 4; ++i) {\n"
      "  cols:\n"
      "    for (int j = 0; j < 5; ++j) out[i * 5 + j] = in[i * 5 + j] + i;\n"
      "    out[20 + i] = s;\n"
      "  }\n"
      "acc:\n"
      "#pragma clang loop pipeline_initiation_interval(2)\n"
      "  for (int k = 0; k < 8; ++k) s += in[k] ^ (k & 3);\n"
      "  return s;\n"
      "}\n",
      "top");
  Json j = report(*c, "top");
  ASSERT_EQ(j["loops"].size(), 3u) << j["loops"].dump(2);
  ASSERT_EQ(j["loops"][0]["name"], "rows");
  ASSERT_EQ(j["loops"][1]["name"], "cols");
  ASSERT_EQ(j["loops"][2]["name"], "acc");
  ASSERT_TRUE(j["loops"][2]["pipelined"].get<bool>()) << j["loops"][2].dump();
  const Json& sl = j["state_loops"];
  ASSERT_TRUE(sl.is_array());
  EXPECT_EQ(sl.size(), j["latency"]["fsm_states"].get<size_t>());
  EXPECT_EQ(int(sl.size()), c->result.verilog.stats.states);
  // localparam [W:0] S_<name> = W'd<index>;
  const std::string& v = c->result.verilog.text;
  std::regex param(R"(localparam \[\d+:0\] (S_\w+) = \d+'d(\d+);)");
  std::map<std::string, size_t> index;
  for (auto it = std::sregex_iterator(v.begin(), v.end(), param); it != std::sregex_iterator();
       ++it)
    index[(*it)[1]] = std::stoul((*it)[2]);
  ASSERT_EQ(index.size(), sl.size()) << v;
  EXPECT_EQ(sl[index.at("S_IDLE")], -1);
  EXPECT_EQ(sl[index.at("S_DONE")], -1);
  EXPECT_EQ(index.at("S_DONE"), sl.size() - 1);
  // The entry block's states come before the first loop.
  ASSERT_TRUE(index.count("S_entry_0")) << v;
  EXPECT_EQ(sl[index.at("S_entry_0")], -1);
  for (size_t l = 0; l < j["loops"].size(); ++l) {
    // Every state of a loop's header block maps to that loop (the header of
    // an inner loop to the inner loop, not to the one around it).
    const std::string prefix = "S_" + verilogIdentifier(j["loops"][l]["header"], "bb") + "_";
    int states = 0;
    for (const auto& [name, i] : index) {
      if (name.rfind(prefix, 0) != 0 ||
          name.find_first_not_of("0123456789", prefix.size()) != std::string::npos)
        continue;
      EXPECT_EQ(sl[i], int(l)) << name << " of loop " << j["loops"][l]["name"];
      ++states;
    }
    EXPECT_GT(states, 0) << "no state of " << j["loops"][l].dump();
  }
  // The pipelined loop runs in its header's II states, and only there.
  int acc = 0, cols = 0;
  for (const Json& e : sl) {
    EXPECT_GE(e.get<int>(), -1);
    EXPECT_LT(e.get<int>(), 3);
    acc += e == 2;
    cols += e == 1;
  }
  EXPECT_EQ(acc, j["loops"][2]["ii_achieved"].get<int>());
  EXPECT_EQ(cols, j["loops"][1]["iteration_states"].get<int>());
}

}  // namespace
}  // namespace rtlgen
