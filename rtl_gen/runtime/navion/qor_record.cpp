#include "navion/qor_record.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

namespace navion::rtl {
namespace {

struct Totals {
  std::uint64_t calls = 0;
  std::uint64_t cycles = 0;
  std::uint64_t minCycles = 0;
  std::uint64_t maxCycles = 0;
  std::uint64_t lastCycles = 0;
  double seconds = 0;
};

// The records directory's lock (.measured.lock, shared by the measured and
// the profile files), held while the object lives; ok() is false when it
// cannot be opened (the message names what is not recorded).
class DirLock {
 public:
  DirLock(const std::string& dir, const char* what, const std::string& module)
      : fd_(::open((dir + "/.measured.lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644)) {
    if (fd_ < 0)
      std::fprintf(stderr, "navion rtl: cannot open %s/.measured.lock; %s of %s not recorded\n",
                   dir.c_str(), what, module.c_str());
    else
      ::flock(fd_, LOCK_EX);
  }
  ~DirLock() {
    if (fd_ >= 0) {
      ::flock(fd_, LOCK_UN);
      ::close(fd_);
    }
  }
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;
  bool ok() const { return fd_ >= 0; }

 private:
  int fd_;
};

// Writes `j` to `path` through a temporary file (the caller holds the lock).
bool replace(const std::string& path, const nlohmann::ordered_json& j) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream o(tmp);
    o << j.dump(2) << "\n";
  }
  return std::rename(tmp.c_str(), path.c_str()) == 0;
}

void merge(const std::string& dir, const std::string& module, const Totals& t) {
  const std::string path = dir + "/" + module + ".measured.json";
  const DirLock lock(dir, "cycles", module);
  if (!lock.ok()) return;
  nlohmann::json j;
  {
    std::ifstream in(path);
    if (in) {
      j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
      if (j.is_discarded() || !j.is_object() || !j.contains("calls")) j = nlohmann::json();
    }
  }
  Totals all = t;
  if (j.is_object()) {
    all.calls += j.value("calls", std::uint64_t(0));
    all.cycles += j.value("cycles_total", std::uint64_t(0));
    all.seconds += j.value("sim_seconds", 0.0);
    all.minCycles = std::min(all.minCycles, j.value("cycles_min", all.minCycles));
    all.maxCycles = std::max(all.maxCycles, j.value("cycles_max", all.maxCycles));
  }
  nlohmann::ordered_json out;
  out["module"] = module;
  out["calls"] = all.calls;
  out["cycles_total"] = all.cycles;
  out["cycles_min"] = all.minCycles;
  out["cycles_max"] = all.maxCycles;
  out["cycles_last"] = all.lastCycles;
  out["cycles_mean"] = all.calls ? double(all.cycles) / double(all.calls) : 0.0;
  out["sim_seconds"] = all.seconds;
  out["cycles_per_second"] = all.seconds > 0 ? double(all.cycles) / all.seconds : 0.0;
  if (!replace(path, out))
    std::fprintf(stderr, "navion rtl: cannot write %s; cycles of %s not recorded\n", path.c_str(),
                 module.c_str());
}

struct Profile {
  std::uint64_t calls = 0;
  std::uint64_t cycles = 0;
  std::vector<std::uint64_t> visits;  // per FSM state
};

void mergeProfile(const std::string& dir, const std::string& module, const Profile& p) {
  const std::string path = dir + "/" + module + ".profile.json";
  const DirLock lock(dir, "profile", module);
  if (!lock.ok()) return;
  Profile all = p;
  {
    std::ifstream in(path);
    if (in) {
      nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
      const bool valid = !j.is_discarded() && j.is_object() && j.contains("state_visits") &&
                         j["state_visits"].is_array();
      if (valid && j["state_visits"].size() == p.visits.size()) {
        all.calls += j.value("calls", std::uint64_t(0));
        all.cycles += j.value("cycles_total", std::uint64_t(0));
        for (std::size_t s = 0; s < all.visits.size(); ++s)
          if (j["state_visits"][s].is_number_unsigned())
            all.visits[s] += j["state_visits"][s].get<std::uint64_t>();
      } else {
        std::fprintf(stderr,
                     "navion rtl: %s holds %zu states, %s has %zu now (recompiled); replaced\n",
                     path.c_str(), valid ? j["state_visits"].size() : std::size_t(0),
                     module.c_str(), p.visits.size());
      }
    }
  }
  nlohmann::ordered_json out;
  out["module"] = module;
  out["calls"] = all.calls;
  out["cycles_total"] = all.cycles;
  out["state_visits"] = all.visits;
  if (!replace(path, out))
    std::fprintf(stderr, "navion rtl: cannot write %s; profile of %s not recorded\n", path.c_str(),
                 module.c_str());
}

struct Recorder {
  std::mutex mutex;
  std::map<std::string, Totals> totals;
  std::map<std::string, Profile> profiles;
  ~Recorder() { flush(); }
  std::string flush() {
    const char* dir = std::getenv("NAVION_QOR_DIR");
    if (!dir || !*dir) return "";
    std::lock_guard<std::mutex> g(mutex);
    ::mkdir(dir, 0755);
    for (auto& [module, t] : totals)
      if (t.calls) merge(dir, module, t);
    totals.clear();
    for (auto& [module, p] : profiles)
      if (p.calls) mergeProfile(dir, module, p);
    profiles.clear();
    return dir;
  }
};

bool recording() {
  static const bool enabled = [] {
    const char* dir = std::getenv("NAVION_QOR_DIR");
    return dir && *dir;
  }();
  return enabled;
}

Recorder& recorder() {
  static Recorder r;
  return r;
}

}  // namespace

void record_call(const char* module, std::uint64_t cycles, double seconds) {
  if (!recording()) return;
  Recorder& r = recorder();
  std::lock_guard<std::mutex> g(r.mutex);
  Totals& t = r.totals[module];
  t.minCycles = t.calls ? std::min(t.minCycles, cycles) : cycles;
  t.maxCycles = std::max(t.maxCycles, cycles);
  t.lastCycles = cycles;
  t.cycles += cycles;
  t.seconds += seconds;
  ++t.calls;
}

void record_profile(const char* module, const std::uint64_t* visits, std::size_t states) {
  if (!recording()) return;
  Recorder& r = recorder();
  std::lock_guard<std::mutex> g(r.mutex);
  Profile& p = r.profiles[module];
  if (p.visits.size() != states) p = Profile{0, 0, std::vector<std::uint64_t>(states)};
  for (std::size_t s = 0; s < states; ++s) {
    p.visits[s] += visits[s];
    p.cycles += visits[s];
  }
  ++p.calls;
}

std::string flush_measurements() { return recorder().flush(); }

}  // namespace navion::rtl
