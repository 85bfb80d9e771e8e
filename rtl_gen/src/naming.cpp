#include "naming.h"

#include <cctype>

namespace rtlgen {
namespace {
const std::set<std::string>& keywords() {
  static const std::set<std::string> k = {
      "always", "and", "assign", "automatic", "begin", "buf", "case", "casex", "casez", "cell",
      "cmos", "config", "deassign", "default", "defparam", "design", "disable", "edge", "else",
      "end", "endcase", "endconfig", "endfunction", "endgenerate", "endmodule", "endprimitive",
      "endspecify", "endtable", "endtask", "event", "for", "force", "forever", "fork", "function",
      "generate", "genvar", "highz0", "highz1", "if", "ifnone", "incdir", "include", "initial",
      "inout", "input", "instance", "integer", "join", "large", "liblist", "library", "localparam",
      "macromodule", "medium", "module", "nand", "negedge", "nmos", "nor", "noshowcancelled", "not",
      "notif0", "notif1", "or", "output", "parameter", "pmos", "posedge", "primitive", "pull0",
      "pull1", "pulldown", "pullup", "pulsestyle_onevent", "pulsestyle_ondetect", "rcmos", "real",
      "realtime", "reg", "release", "repeat", "rnmos", "rpmos", "rtran", "rtranif0", "rtranif1",
      "scalared", "showcancelled", "signed", "small", "specify", "specparam", "strong0", "strong1",
      "supply0", "supply1", "table", "task", "time", "tran", "tranif0", "tranif1", "tri", "tri0",
      "tri1", "triand", "trior", "trireg", "unsigned", "use", "uwire", "vectored", "wait", "wand",
      "weak0", "weak1", "while", "wire", "wor", "xnor", "xor",
      // SystemVerilog words Verilator and Yosys also reserve
      "bit", "byte", "int", "logic", "longint", "shortint", "string", "struct", "union", "enum",
      "typedef", "class", "package", "import", "export", "interface", "modport", "program",
      "property", "sequence", "type", "var", "void", "const", "static", "local", "virtual", "new",
      "null", "this", "super", "return", "break", "continue", "do", "final", "inside", "priority",
      "unique", "clk", "rst", "start", "done", "idle", "ap_return"};
  return k;
}
}  // namespace

std::string verilogIdentifier(const std::string& name, const std::string& fallback) {
  std::string out;
  for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  while (out.find("__") != std::string::npos) out.replace(out.find("__"), 2, "_");
  if (!out.empty() && out.back() == '_' && out.size() > 1) out.pop_back();
  if (out.empty() || out == "_") out = fallback;
  if (std::isdigit(static_cast<unsigned char>(out[0]))) out = fallback + "_" + out;
  // A suffix that is not '_': port names append "_addr" etc., and Verilator
  // renames identifiers containing "__".
  if (keywords().count(out)) out += "_v";
  return out;
}

std::string NameTable::uniqueFamily(const std::string& base,
                                    std::initializer_list<const char*> suffixes) {
  auto taken = [&](const std::string& c) {
    for (const char* s : suffixes)
      if (has(c + s)) return true;
    return false;
  };
  std::string cand = base;
  for (int i = 1; taken(cand); ++i) cand = base + "_" + std::to_string(i);
  for (const char* s : suffixes) reserve(cand + s);
  return cand;
}

std::string NameTable::unique(const std::string& wanted) {
  std::string name = wanted;
  for (int i = 1; used_.count(name); ++i) name = wanted + "_" + std::to_string(i);
  used_.insert(name);
  return name;
}

}  // namespace rtlgen
