#include "navion/chip/register_writes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <variant>

#include "navion/golden/vio/pipeline.h"

namespace navion::chip {

namespace {

using golden::vio::VioConfig;

// A field of the settings by name: a pointer to its member.
using FieldRef = std::variant<int*, double*, bool*, std::string*, std::uint32_t*>;

// Values of string fields held as an enumeration register.
struct EnumField {
  const char* field;
  std::vector<std::string> labels;  // label of register value 0, 1, ...
};
const std::vector<EnumField>& enum_fields() {
  static const std::vector<EnumField> e = {{"vio.init", {"auto", "rest", "motion"}}};
  return e;
}
const EnumField* enum_field(const std::string& name) {
  for (const EnumField& e : enum_fields())
    if (name == e.field) return &e;
  return nullptr;
}

template <class P>
void bind_section(std::map<std::string, FieldRef>& out, const std::string& prefix, P& p) {
  P::fields(p, [&](const char* name, auto& member, const auto&...) {
    out.emplace(prefix + name, &member);
  });
}

std::string idx2(const char* m, int r, int c) {
  return std::string(m) + "(" + std::to_string(r) + "," + std::to_string(c) + ")";
}

// Every field of the settings by name.
std::map<std::string, FieldRef> bind_fields(ChipSettings& s) {
  std::map<std::string, FieldRef> f;
  VioConfig& c = s.config;
  bind_section(f, "vio.", c.vio);
  bind_section(f, "be.", c.be);
  bind_section(f, "imu.", c.imu);
  bind_section(f, "vfe.ft.", c.vfe.ft);
  bind_section(f, "vfe.fd.", c.vfe.fd);
  bind_section(f, "vfe.ur.", c.vfe.ur);
  bind_section(f, "vfe.sm.", c.vfe.sm);
  bind_section(f, "vfe.gv.", c.vfe.gv);
  bind_section(f, "vfe.keyframe.", c.vfe.keyframe);
  bind_section(f, "stages.", c.stages);
  for (int k = 0; k < 2; ++k) {
    CameraCalibration& cam = s.calibration.cameras[static_cast<std::size_t>(k)];
    const std::string p = "calib.cam" + std::to_string(k) + ".";
    for (int i = 0; i < 4; ++i) {
      f.emplace(p + "intrinsics[" + std::to_string(i) + "]", &cam.intrinsics[i]);
      f.emplace(p + "distortion[" + std::to_string(i) + "]", &cam.distortion[i]);
    }
    for (int r = 0; r < 3; ++r)
      for (int col = 0; col < 4; ++col) f.emplace(p + idx2("T_B_S", r, col), &cam.T_B_S(r, col));
    f.emplace(p + "width", &cam.width);
    f.emplace(p + "height", &cam.height);
    f.emplace(p + "rate_hz", &cam.rate_hz);
  }
  ImuCalibration& imu = s.calibration.imu;
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 4; ++col)
      f.emplace("calib.imu." + idx2("T_B_S", r, col), &imu.T_B_S(r, col));
  f.emplace("calib.imu.rate_hz", &imu.rate_hz);
  f.emplace("calib.imu.gyroscope_noise_density", &imu.gyroscope_noise_density);
  f.emplace("calib.imu.gyroscope_random_walk", &imu.gyroscope_random_walk);
  f.emplace("calib.imu.accelerometer_noise_density", &imu.accelerometer_noise_density);
  f.emplace("calib.imu.accelerometer_random_walk", &imu.accelerometer_random_walk);
  golden::vfe::StereoRectification& rc = s.rect;
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col) {
      f.emplace("rect." + idx2("R_rl_c0", r, col), &rc.R_rl_c0(r, col));
      f.emplace("rect." + idx2("R_rr_c1", r, col), &rc.R_rr_c1(r, col));
    }
  f.emplace("rect.K_left(0,0)", &rc.K_left(0, 0));
  f.emplace("rect.K_left(0,2)", &rc.K_left(0, 2));
  f.emplace("rect.K_right(0,2)", &rc.K_right(0, 2));
  f.emplace("rect.K_left(1,2)", &rc.K_left(1, 2));
  f.emplace("rect.baseline", &rc.baseline);
  return f;
}

FieldRef field_of(std::map<std::string, FieldRef>& fields, const reg_info& r) {
  auto it = fields.find(r.field);
  if (it == fields.end())
    throw std::logic_error(std::string("chip_registers.def: register ") + r.name +
                           " names the field '" + r.field + "', which the settings do not have");
  return it->second;
}

std::string range_text(const reg_info& r) { return shortest(r.min) + " .. " + shortest(r.max); }

[[noreturn]] void does_not_fit(const reg_info& r, const std::string& shown, const char* why) {
  char a[16];
  std::snprintf(a, sizeof a, "0x%03X", static_cast<unsigned>(r.addr));
  throw std::invalid_argument(std::string(r.field) + " = " + shown + " " + why + " register " +
                              r.name + " (" + a + ", " + format_name(r) + "): allowed range " +
                              range_text(r));
}

// The port word of value v of register r; throws when it does not fit.
std::uint32_t encode_checked(const reg_info& r, double v, const std::string& shown) {
  if (!std::isfinite(v)) does_not_fit(r, shown, "is not a finite number for");
  if (r.kind == reg_kind::kF32) {
    if (std::fabs(v) > static_cast<double>(std::numeric_limits<float>::max()))
      does_not_fit(r, shown, "is outside the range of");  // beyond binary32 (the cast is UB)
    const float f = static_cast<float>(v);
    if (!(f >= static_cast<float>(r.min) && f <= static_cast<float>(r.max)))
      does_not_fit(r, shown, "is outside the range of");
    return encode_word(r, v);
  }
  const double scaled = v * pow2(frac_bits(r));
  if ((r.kind == reg_kind::kUINT || r.kind == reg_kind::kSINT) && scaled != std::floor(scaled))
    does_not_fit(r, shown, "is not an integer for");
  const double lo = static_cast<double>(to_raw_integer(r, r.min));
  const double hi = static_cast<double>(to_raw_integer(r, r.max));
  if (!(scaled > lo - 1.0 && scaled < hi + 1.0)) does_not_fit(r, shown, "is outside the range of");
  const auto raw = static_cast<double>(to_raw_integer(r, v));
  if (raw < lo || raw > hi) does_not_fit(r, shown, "is outside the range of");
  return encode_word(r, v);
}

struct FieldValue {
  double value;
  std::string shown;
};

FieldValue read_field(const FieldRef& ref, const reg_info& r) {
  if (auto* p = std::get_if<int*>(&ref)) return {static_cast<double>(**p), std::to_string(**p)};
  if (auto* p = std::get_if<std::uint32_t*>(&ref))
    return {static_cast<double>(**p), std::to_string(**p)};
  if (auto* p = std::get_if<bool*>(&ref)) return {**p ? 1.0 : 0.0, **p ? "true" : "false"};
  if (auto* p = std::get_if<double*>(&ref)) return {**p, shortest(**p)};
  const std::string& s = *std::get<std::string*>(ref);
  const EnumField* e = enum_field(r.field);
  if (e == nullptr)
    throw std::logic_error(std::string("register ") + r.name + ": text field " + r.field +
                           " has no enumeration");
  const auto it = std::find(e->labels.begin(), e->labels.end(), s);
  if (it == e->labels.end()) {
    std::string all;
    for (const std::string& l : e->labels) all += (all.empty() ? "" : ", ") + l;
    throw std::invalid_argument(std::string(r.field) + " = '" + s + "' has no value in register " +
                                r.name + " (one of " + all + ")");
  }
  return {static_cast<double>(it - e->labels.begin()), "'" + s + "'"};
}

void write_field(const FieldRef& ref, const reg_info& r, double v) {
  if (auto* p = std::get_if<int*>(&ref)) {
    **p = static_cast<int>(std::llround(v));
  } else if (auto* p = std::get_if<std::uint32_t*>(&ref)) {
    **p = static_cast<std::uint32_t>(std::llround(v));
  } else if (auto* p = std::get_if<bool*>(&ref)) {
    **p = v != 0.0;
  } else if (auto* p = std::get_if<double*>(&ref)) {
    **p = v;
  } else {
    const EnumField* e = enum_field(r.field);
    const auto k = static_cast<std::size_t>(std::llround(v));
    if (e == nullptr || k >= e->labels.size())
      throw std::invalid_argument(std::string("register ") + r.name + " holds " + shortest(v) +
                                  ", which is no value of " + r.field);
    *std::get<std::string*>(ref) = e->labels[k];
  }
}

// '*' matches any run of characters.
bool glob(std::string_view pat, std::string_view s) {
  if (pat.empty()) return s.empty();
  if (pat.front() == '*') {
    for (std::size_t k = 0; k <= s.size(); ++k)
      if (glob(pat.substr(1), s.substr(k))) return true;
    return false;
  }
  return !s.empty() && pat.front() == s.front() && glob(pat.substr(1), s.substr(1));
}

}  // namespace

ChipSettings chip_settings(const VioConfig& config, const Calibration& calibration) {
  ChipSettings s;
  s.config = config;
  s.calibration = calibration;
  if (config.vio.imu_noise_from_dataset) {
    s.config.imu.gyro_noise_density = calibration.imu.gyroscope_noise_density;
    s.config.imu.gyro_random_walk = calibration.imu.gyroscope_random_walk;
    s.config.imu.accel_noise_density = calibration.imu.accelerometer_noise_density;
    s.config.imu.accel_random_walk = calibration.imu.accelerometer_random_walk;
    s.config.imu.rate_hz = calibration.imu.rate_hz;
  }
  const golden::PinholeRadtan left =
      golden::vio::camera_from_calibration(calibration.cameras[0], calibration.imu);
  const golden::PinholeRadtan right =
      golden::vio::camera_from_calibration(calibration.cameras[1], calibration.imu);
  s.rect = golden::vfe::stereo_rectify(left, right, config.vfe.ur);
  return s;
}

std::vector<RegisterWrite> register_writes(const ChipSettings& settings) {
  const CameraCalibration& c0 = settings.calibration.cameras[0];
  const CameraCalibration& c1 = settings.calibration.cameras[1];
  if (c1.width != c0.width || c1.height != c0.height)
    throw std::invalid_argument("calib.cam1 frame " + std::to_string(c1.width) + "x" +
                                std::to_string(c1.height) + " differs from calib.cam0's " +
                                std::to_string(c0.width) + "x" + std::to_string(c0.height) +
                                " (one FRAME_COLS, FRAME_ROWS pair for both cameras)");
  ChipSettings s = settings;
  std::map<std::string, FieldRef> fields = bind_fields(s);
  std::vector<RegisterWrite> out;
  for (int i = 0; i < kRegCount; ++i) {
    const reg_info& r = kRegs[i];
    if (r.access != reg_access::kRW) continue;
    const FieldValue fv = read_field(field_of(fields, r), r);
    out.push_back({i, r.addr, encode_checked(r, fv.value, fv.shown), fv.value});
  }
  return out;
}

std::vector<RegisterWrite> register_writes(const VioConfig& config,
                                           const Calibration& calibration) {
  return register_writes(chip_settings(config, calibration));
}

RegisterWords apply_writes(const std::vector<RegisterWrite>& writes, const RegisterWords& start) {
  RegisterWords w = start;
  for (const RegisterWrite& x : writes) w.at(static_cast<std::size_t>(x.index)) = x.data;
  return w;
}

void decode_registers(const RegisterWords& words, ChipSettings& settings) {
  std::map<std::string, FieldRef> fields = bind_fields(settings);
  for (int i = 0; i < kRegCount; ++i) {
    const reg_info& r = kRegs[i];
    if (r.field[0] == '\0') continue;
    write_field(field_of(fields, r), r, decode_word(r, words[static_cast<std::size_t>(i)]));
  }
  CameraCalibration& c1 = settings.calibration.cameras[1];
  c1.width = settings.calibration.cameras[0].width;
  c1.height = settings.calibration.cameras[0].height;
  golden::vfe::StereoRectification& rc = settings.rect;
  const double f = rc.K_left(0, 0), cx0 = rc.K_left(0, 2), cx1 = rc.K_right(0, 2),
               cy = rc.K_left(1, 2);
  rc.K_left << f, 0, cx0, 0, f, cy, 0, 0, 1;
  rc.K_right << f, 0, cx1, 0, f, cy, 0, 0, 1;
}

double field_value(const ChipSettings& settings, const std::string& field) {
  ChipSettings s = settings;
  std::map<std::string, FieldRef> fields = bind_fields(s);
  const auto it = fields.find(field);
  if (it == fields.end()) throw std::invalid_argument("no settings field '" + field + "'");
  for (const reg_info& r : kRegs)
    if (field == r.field) return read_field(it->second, r).value;
  if (std::holds_alternative<std::string*>(it->second))
    throw std::invalid_argument("settings field '" + field + "' is text without a register");
  reg_info any{};
  any.field = field.c_str();
  return read_field(it->second, any).value;
}

std::vector<std::string> settings_field_names() {
  ChipSettings s;
  std::vector<std::string> names;
  for (const auto& [name, ref] : bind_fields(s)) names.push_back(name);
  return names;
}

bool host_only_field(const std::string& field) {
  for (const host_field_info& h : kHostFields) {
    std::string_view list = h.field;
    while (!list.empty()) {
      const std::size_t comma = list.find(',');
      std::string_view pat = list.substr(0, comma);
      while (!pat.empty() && pat.front() == ' ') pat.remove_prefix(1);
      if (glob(pat, field)) return true;
      if (comma == std::string_view::npos) break;
      list.remove_prefix(comma + 1);
    }
  }
  return false;
}

std::string format_name(const reg_info& r) {
  switch (r.kind) {
    case reg_kind::kUINT:
      return "uint" + std::to_string(r.width);
    case reg_kind::kSINT:
      return "sint" + std::to_string(r.width);
    case reg_kind::kUFIX:
      return "ufix<" + std::to_string(r.width) + "," + std::to_string(r.ibits) + ">";
    case reg_kind::kSFIX:
      return "sfix<" + std::to_string(r.width) + "," + std::to_string(r.ibits) + ">";
    case reg_kind::kF32:
      return "f32";
  }
  return "?";
}

std::string shortest(double v) {
  char buf[40];
  if (v == std::floor(v) && std::fabs(v) < 1e15) {  // integers in full: 300, not 3e+02
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  for (int p = 1; p <= 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*g", p, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string register_writes_csv(const std::vector<RegisterWrite>& writes) {
  std::ostringstream os;
  os << "address,register,data,value,chip_value,field\n";
  for (const RegisterWrite& w : writes) {
    const reg_info& r = kRegs[w.index];
    char a[16], d[16];
    std::snprintf(a, sizeof a, "0x%03X", static_cast<unsigned>(w.addr));
    std::snprintf(d, sizeof d, "0x%08X", static_cast<unsigned>(w.data));
    os << a << "," << r.name << "," << d << "," << shortest(w.value) << ","
       << shortest(decode_word(r, w.data)) << "," << r.field << "\n";
  }
  return os.str();
}

}  // namespace navion::chip
