#include "frontend.h"

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <llvm/ADT/SmallString.h>
#include <llvm/Demangle/Demangle.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Metadata.h>
#include <llvm/IR/Module.h>
#include <llvm/IRReader/IRReader.h>
#include <llvm/Linker/Linker.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/MemoryBuffer.h>
#include <llvm/Support/Path.h>
#include <llvm/Support/Program.h>
#include <llvm/Support/SourceMgr.h>

#include "diagnostics.h"

namespace rtlgen {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct TempFile {
  std::string path;
  explicit TempFile(const char* suffix) {
    llvm::SmallString<128> p;
    if (llvm::sys::fs::createTemporaryFile("rtl_gen", suffix, p))
      throw CompileError("rtl_gen: error: cannot create a temporary file");
    path = std::string(p);
  }
  ~TempFile() { llvm::sys::fs::remove(path); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
};

// The definitions of `m` other modules may also define (external, not
// linkonce/weak/common): a second one is a link error.
std::vector<std::string> strongDefinitions(const llvm::Module& m) {
  std::vector<std::string> names;
  for (const llvm::GlobalValue& g : m.global_values()) {
    if (g.isDeclaration() || g.hasLocalLinkage() || g.isWeakForLinker()) continue;
    names.push_back(g.getName().str());
  }
  return names;
}

// The prerequisites of a Make-style depfile ("t: a b \\\n c"), absolute.
std::vector<std::string> filesOfDepfile(const std::string& text) {
  std::vector<std::string> files;
  std::string cur;
  bool target = true;
  auto flush = [&] {
    if (cur.empty()) return;
    if (target && cur.back() == ':') {
      target = false;
    } else if (!target) {
      llvm::SmallString<256> abs(cur);
      llvm::sys::fs::make_absolute(abs);
      llvm::sys::path::remove_dots(abs, true);
      files.push_back(std::string(abs.str()));
    }
    cur.clear();
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\\' && i + 1 < text.size() && text[i + 1] == ' ') {
      cur += ' ';
      ++i;
    } else if (c == '\\' && i + 1 < text.size() && text[i + 1] == '\n') {
      ++i;
    } else if (c == ' ' || c == '\n' || c == '\t' || c == '\r') {
      flush();
    } else {
      cur += c;
    }
  }
  flush();
  return files;
}

}  // namespace

bool isCSource(const std::string& path) { return llvm::sys::path::extension(path) == ".c"; }

void checkSourceFile(const std::string& path) {
  llvm::sys::fs::file_status st;
  if (llvm::sys::fs::status(path, st) || !llvm::sys::fs::exists(st))
    throw CompileError(path + ": error: the kernel source does not exist");
  if (llvm::sys::fs::is_directory(st))
    throw CompileError(path + ": error: is a directory, not a C or C++ source file");
  if (!llvm::sys::fs::is_regular_file(st))
    throw CompileError(path + ": error: is not a regular file, so not a C or C++ source file");
  const llvm::StringRef ext = llvm::sys::path::extension(path);
  for (const char* e : {".c", ".cc", ".cp", ".cpp", ".cxx", ".c++", ".C", ".CPP"})
    if (ext == e) return;
  throw CompileError(path +
                     ": error: not a C or C++ source file (rtl_gen compiles .c as C17 and "
                     ".cc, .cpp, .cxx, .C as C++20)");
}

std::vector<std::string> clangCommand(const FrontendOptions& options, const std::string& source,
                                      const std::string& output, const std::string& depFile) {
  const bool c = isCSource(source);
  std::vector<std::string> cmd = {
      options.clang.empty() ? std::string(NAVION_CLANG) : options.clang, "-x", c ? "c" : "c++",
      "-std=" + (c ? options.cStandard : options.standard),
      // Undefined behaviour that clang can see is an error at the user's line.
      "-Werror=division-by-zero", "-O1", "-Xclang",
      "-disable-llvm-passes",  // keep loop pragmas for rtl_gen's own pipeline
      "-fno-vectorize", "-fno-slp-vectorize", "-fno-unroll-loops", "-fno-builtin",
      "-ffp-contract=off", "-fno-jump-tables", "-fno-exceptions", "-fno-rtti",
      "-fno-discard-value-names", "-g", "-Wno-unknown-pragmas", "-Wno-bit-int-extension",
      // Complete debug types in every source: a struct parameter's port names
      // (its fields') come from the top's source even where it only passes
      // the pointer on to a function of another source.
      "-fstandalone-debug", "-DNAVION_SYNTHESIS=1"};
  for (const std::string& d : options.defines) cmd.push_back("-D" + d);
  for (const std::string& i : options.includeDirs) cmd.push_back("-I" + i);
  cmd.insert(cmd.end(), options.extraArgs.begin(), options.extraArgs.end());
  // After the user's arguments, so that none can redirect the output.
  cmd.insert(cmd.end(), {"-emit-llvm", "-c", source, "-o", output});
  if (!depFile.empty()) {
    cmd.insert(cmd.end(), {"-MD", "-MF", depFile, "-MT",
                           options.depTarget.empty() ? "rtl_gen" : options.depTarget});
  }
  return cmd;
}

std::unique_ptr<llvm::Module> compileToIr(const FrontendOptions& options,
                                          llvm::LLVMContext& context) {
  if (options.sources.empty()) throw CompileError("rtl_gen: error: no kernel source given");
  std::unique_ptr<llvm::Module> linked;
  std::string deps;
  std::map<std::string, std::string> definedIn;  // LLVM name -> the source defining it
  std::set<std::string> readFiles;
  for (const std::string& source : options.sources) checkSourceFile(source);
  for (const std::string& source : options.sources) {
    TempFile bc(".bc");
    TempFile err(".log");
    TempFile dep(".d");
    std::vector<std::string> cmd = clangCommand(options, source, bc.path, dep.path);
    std::vector<llvm::StringRef> args(cmd.begin(), cmd.end());
    std::optional<llvm::StringRef> redirects[] = {std::nullopt, std::nullopt,
                                                  llvm::StringRef(err.path)};
    std::string execError;
    int rc = llvm::sys::ExecuteAndWait(cmd[0], args, std::nullopt, redirects, 0, 0, &execError);
    std::string log = readFile(err.path);
    if (rc != 0) {
      throw CompileError(log + (log.empty() ? "" : "\n") + source +
                         ": error: the C++ front end (clang) rejected the kernel" +
                         (execError.empty() ? "" : " (" + execError + ")"));
    }
    const std::string depText = readFile(dep.path);
    if (!options.depFile.empty()) deps += depText;
    for (std::string& f : filesOfDepfile(depText)) readFiles.insert(std::move(f));
    llvm::SMDiagnostic diag;
    std::unique_ptr<llvm::Module> m = llvm::parseIRFile(bc.path, diag, context);
    if (!m)
      throw CompileError(
          source + ": error: the front end produced unreadable IR: " + diag.getMessage().str());
    for (const std::string& name : strongDefinitions(*m)) {
      auto [it, fresh] = definedIn.insert({name, source});
      if (!fresh) {
        throw CompileError(source + ": error: '" + llvm::demangle(name) +
                           "' is defined both here and in " + it->second +
                           "; define it in one source only (or make one of them static)");
      }
    }
    if (!linked) {
      linked = std::move(m);
    } else if (llvm::Linker::linkModules(*linked, std::move(m))) {
      throw CompileError(
          source + ": error: the kernel sources could not be linked (duplicate definitions?)");
    }
  }
  if (!options.depFile.empty()) {
    std::ofstream out(options.depFile);
    out << deps;
  }
  llvm::NamedMDNode* md = linked->getOrInsertNamedMetadata(kReadFilesMetadata);
  for (const std::string& f : readFiles)
    md->addOperand(llvm::MDNode::get(context, {llvm::MDString::get(context, f)}));
  return linked;
}

std::unique_ptr<llvm::Module> parseIrText(const std::string& text, llvm::LLVMContext& context) {
  llvm::SMDiagnostic diag;
  auto buffer = llvm::MemoryBuffer::getMemBuffer(text, "inline.ll");
  std::unique_ptr<llvm::Module> m = llvm::parseIR(buffer->getMemBufferRef(), diag, context);
  if (!m)
    throw CompileError("inline.ll:" + std::to_string(diag.getLineNo()) +
                       ": error: " + diag.getMessage().str());
  return m;
}

}  // namespace rtlgen
