// Members of the Verilog emitter (verilog_emitter.cpp) for library units
// shared by several operations (unit_binding.h).
//
// A shared unit <u> (instance u_<u>) gets its operands from multiplexers on
// the FSM state: in the state where one of its operations starts (for a
// pipelined loop, the II slot of its offset) the unit sees that operation's
// operands; iterative units get start = the OR of those states. Each
// operation's result wire is the unit's output, read in its result state
// (and registered there when used later) exactly as with a unit of its own.

bool sharedUnit(int b, int i) const {
  const BoundUnit* u = binding_.unitFor(b, i);
  return u && u->ops.size() > 1;
}

// The state (index into stateNames_) in which operation i of block b starts.
int issueState(int b, int i) const {
  int st = s_.blocks[size_t(b)].ops[size_t(i)].state;
  if (blockLoop_[size_t(b)] >= 0) st %= pipes_[size_t(blockLoop_[size_t(b)])]->iiAchieved;
  return firstState_[size_t(b)] + st;
}

std::string sharedUnitName(const std::string& kind) {
  static const char* const sfx[] = {"", "_a", "_b", "_x", "_sub", "_pred", "_start", "_r", "_q", "_valid",
                                    "_eq", "_lt", "_gt", "_un"};
  for (int n = 0;; ++n) {
    std::string base = "fu_" + kind + "_" + std::to_string(n);
    bool taken = names_.has("u_" + base);
    for (const char* s : sfx) taken = taken || names_.has(base + s);
    if (taken) continue;
    names_.reserve("u_" + base);
    for (const char* s : sfx) names_.reserve(base + s);
    return base;
  }
}

// The result wire of operation i of block b, bound to a shared unit.
void emitSharedUse(int b, int i, std::ostream& wires, std::ostream& units) {
  const int u = binding_.unitOf.at({b, i});
  if (!sharedNames_.count(u)) emitSharedUnit(u, wires, units);
  const std::string& base = sharedNames_.at(u);
  const CdfgOp& op = g_.blocks[size_t(b)].ops[size_t(i)];
  std::string out = base + "_r";
  if (op.kind == OpKind::UDiv || op.kind == OpKind::SDiv) out = base + "_q";
  wires << "  wire " << range(op.width) << valueName_.at(op.inst) << " = " << out << ";";
  if (op.inst->getDebugLoc()) {
    std::string loc = locationOf(op.inst);
    wires << "  // " << loc.substr(loc.find_last_of('/') + 1);
  }
  wires << "\n";
}

void emitSharedUnit(int u, std::ostream& wires, std::ostream& units) {
  const BoundUnit& bu = binding_.units[size_t(u)];
  const auto [b0, i0] = bu.ops.front();
  const CdfgOp& first = g_.blocks[size_t(b0)].ops[size_t(i0)];
  const OpKind kind = first.kind;
  const std::string base = sharedUnitName(bu.kind);
  sharedNames_[u] = base;

  // Ports driven per operation: name, width, and each operation's expression.
  struct Drive {
    std::string port;
    unsigned width;
    std::vector<std::string> perOp;
  };
  std::vector<Drive> drives;
  auto addDrive = [&](const std::string& port, unsigned w, auto&& expr) {
    Drive d{port, w, {}};
    for (auto [b, i] : bu.ops) d.perOp.push_back(expr(b, i));
    drives.push_back(std::move(d));
  };
  auto operand = [&](unsigned k) {
    return [this, k](int b, int i) {
      const CdfgOp& op = g_.blocks[size_t(b)].ops[size_t(i)];
      return ref(op.inst->getOperand(k), b, s_.blocks[size_t(b)].ops[size_t(i)].state);
    };
  };
  const unsigned w0 = widthOf(first.inst->getOperand(0));
  std::string mod, params, outs;
  uint64_t regBits = 0;
  if (isFp64Kind(kind)) {
    DelayModel::Fp64Unit cfg = model_.fp64Unit(kind);
    mod = fp64Module(kind);
    libs_.insert("fp64/" + mod);
    for (const std::string& n : fp64Needs(kind)) libs_.insert("fp64/" + n);
    regBits = uint64_t(cfg.latency) * first.width;
    ++fp64Units_;
    switch (kind) {
      case OpKind::FAdd:
      case OpKind::FSub:
        params = " #(.LATENCY(" + std::to_string(cfg.param) + "))";
        addDrive("a", 64, operand(0));
        addDrive("b", 64, operand(1));
        addDrive("sub", 1, [this](int b, int i) {
          return std::string(g_.blocks[size_t(b)].ops[size_t(i)].kind == OpKind::FSub ? "1'b1" : "1'b0");
        });
        break;
      case OpKind::FMul:
        params = " #(.LATENCY(" + std::to_string(cfg.param) + "))";
        addDrive("a", 64, operand(0));
        addDrive("b", 64, operand(1));
        break;
      case OpKind::FDiv:
      case OpKind::FSqrt:
        params = " #(.BITS(" + std::to_string(cfg.param) + "))";
        addDrive("a", 64, operand(0));
        if (kind == OpKind::FDiv) addDrive("b", 64, operand(1));
        outs = ", .valid(" + base + "_valid)";
        wires << "  wire " << base << "_valid;\n";
        break;
      case OpKind::FCmp:
        addDrive("a", 64, operand(0));
        addDrive("b", 64, operand(1));
        addDrive("pred", 4, [this](int b, int i) {
          const llvm::Instruction* inst = g_.blocks[size_t(b)].ops[size_t(i)].inst;
          return "4'd" + std::to_string(llvm::cast<llvm::ConstantInt>(inst->getOperand(2))->getZExtValue());
        });
        outs = ", .eq(" + base + "_eq), .lt(" + base + "_lt), .gt(" + base + "_gt), .un(" + base + "_un)";
        wires << "  wire " << base << "_eq, " << base << "_lt, " << base << "_gt, " << base << "_un;\n";
        break;
      case OpKind::FFromInt:
        params = " #(.W(" + std::to_string(w0) + "), .SIGNED(" + (first.isSigned ? "1" : "0") + "))";
        addDrive("x", w0, operand(0));
        break;
      case OpKind::FToInt:
        params = " #(.W(" + std::to_string(first.width) + "), .SIGNED(" + (first.isSigned ? "1" : "0") + "))";
        addDrive("a", 64, operand(0));
        break;
      default:
        addDrive("a", w0, operand(0));
        break;
    }
    wires << "  wire " << range(first.width) << base << "_r;\n";
    outs = ", .r(" + base + "_r)" + outs;
  } else if (kind == OpKind::Mul) {
    const OpSchedule& os = s_.blocks[size_t(b0)].ops[size_t(i0)];
    unsigned stages = unsigned(os.endState - os.state);
    mod = "navion_mul";
    params = " #(.W(" + std::to_string(first.width) + "), .STAGES(" + std::to_string(stages) + "))";
    libs_.insert("navion_mul");
    addDrive("a", first.width, operand(0));
    addDrive("b", first.width, operand(1));
    wires << "  wire " << range(first.width) << base << "_r;\n";
    outs = ", .p(" + base + "_r)";
    regBits = uint64_t(stages) * first.width;
    ++multipliers_;
  } else {
    mod = "navion_div";
    params = " #(.W(" + std::to_string(first.width) + "), .SIGNED(" + (first.isSigned ? "1" : "0") + "))";
    libs_.insert("navion_div");
    addDrive("a", first.width, operand(0));
    addDrive("b", first.width, operand(1));
    wires << "  wire " << range(first.width) << base << "_q;\n  wire " << range(first.width) << base << "_r;\n";
    outs = ", .q(" + base + "_q), .r(" + base + "_r)";
    regBits = 3ull * first.width + 8;
    ++dividers_;
  }
  registerBits_ += regBits;

  // Operand multiplexers: the last operation's operands by default.
  std::ostringstream mux;
  mux << "  // " << mod << " shared by " << bu.ops.size() << " operations:";
  for (auto [b, i] : bu.ops) mux << " " << valueName_.at(g_.blocks[size_t(b)].ops[size_t(i)].inst);
  mux << "\n  always @(*) begin\n";
  for (const Drive& d : drives) {
    wires << "  reg " << range(d.width) << base << "_" << d.port << ";\n";
    mux << "    " << base << "_" << d.port << " = " << d.perOp.back() << ";\n";
  }
  // Operations started in the same state (a quotient and a remainder) have the same operands.
  std::set<int> seen = {issueState(bu.ops.back().first, bu.ops.back().second)};
  std::ostringstream cases;
  for (size_t k = 0; k + 1 < bu.ops.size(); ++k) {
    if (!seen.insert(issueState(bu.ops[k].first, bu.ops[k].second)).second) continue;
    cases << "      " << stateNames_[size_t(issueState(bu.ops[k].first, bu.ops[k].second))] << ": begin";
    for (const Drive& d : drives) cases << " " << base << "_" << d.port << " = " << d.perOp[k] << ";";
    cases << " end\n";
  }
  if (!cases.str().empty()) mux << "    case (state)\n" << cases.str() << "      default: ;\n    endcase\n";
  mux << "  end\n";
  std::string ports = ".clk(clk)";
  if (bu.iterative) {
    std::string start;
    std::set<int> starts;
    for (auto [b, i] : bu.ops) starts.insert(issueState(b, i));
    for (int st : starts) start += (start.empty() ? "" : " | ") + ("(state == " + stateNames_[size_t(st)] + ")");
    wires << "  wire " << base << "_start = " << start << ";\n";
    ports += ", .start(" + base + "_start)";
  }
  for (const Drive& d : drives) ports += ", ." + d.port + "(" + base + "_" + d.port + ")";
  units << mux.str() << "  " << mod << params << " u_" << base << " (" << ports << outs << ");\n";
}
