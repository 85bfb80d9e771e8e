// The stage registry: which (stage, implementation) pairs this program has,
// and the factory that builds the selected ones. NAVION_STAGES_RTL_GV and
// NAVION_STAGES_RTL_FULL (and NAVION_STAGES_RTL_IFE, NAVION_STAGES_RTL_BE) are
// set by testbench/stages/CMakeLists.txt when the Verilated models are linked
// in.
#include <sstream>

#include "backend_stages.h"
#include "kernel_stages.h"

namespace navion::stages {

namespace {

#if defined(NAVION_STAGES_RTL_FULL)
constexpr bool kRtlFull = true;  // ft, fd, ur, sm, fc
#else
constexpr bool kRtlFull = false;
#endif
#if defined(NAVION_STAGES_RTL_GV)
constexpr bool kRtlGv = true;
#else
constexpr bool kRtlGv = false;
#endif
#if defined(NAVION_STAGES_RTL_IFE)
constexpr bool kRtlIfe = true;
#else
constexpr bool kRtlIfe = false;
#endif
#if defined(NAVION_STAGES_RTL_BE)
constexpr bool kRtlBe = true;
#else
constexpr bool kRtlBe = false;
#endif

bool is_vfe(const std::string& s) {
  for (const char* v : golden::vio::StageSelection::kVfeStages)
    if (s == v) return true;
  return false;
}

}  // namespace

void require(bool ok, const char* stage, const char* impl, const std::string& what) {
  if (!ok)
    throw StageError(std::string("stage ") + stage + "=" + impl + ": " + what +
                     " (the size the kernel's top is built for)");
}

void require_frame(const golden::PinholeRadtan& cam, const char* stage, const char* impl) {
  require(cam.width == kCols && cam.height == kRows, stage, impl,
          "frames must be 752x480, the sequence's are " + std::to_string(cam.width) + "x" +
              std::to_string(cam.height));
}

const std::uint8_t* raster(const cv::Mat& img8, cv::Mat& scratch) {
  if (img8.type() != CV_8UC1 || img8.rows != kRows || img8.cols != kCols)
    throw StageError("kernel stage: expected an 8-bit 752x480 frame, got " +
                     std::to_string(img8.cols) + "x" + std::to_string(img8.rows));
  if (img8.isContinuous()) return img8.ptr<std::uint8_t>();
  scratch = img8.clone();
  return scratch.ptr<std::uint8_t>();
}

bool has_oracle(const std::string& stage) {
  return stage == "ft" || stage == "sm" || stage == "imu" || stage == "init";
}

bool kernel(const std::string& impl) { return impl == "csim" || impl == "rtl"; }

bool available(const std::string& stage, const std::string& impl) {
  if (impl == "oracle") return has_oracle(stage);
  if (stage == "imu" || stage == "init") return impl == "golden";
  if (impl == "golden") return is_vfe(stage) || stage == "ife" || stage == "be";
  if (stage == "ife") return impl == "csim" || (impl == "rtl" && kRtlIfe);
  if (stage == "be") return impl == "csim" || (impl == "rtl" && kRtlBe);
  if (!is_vfe(stage)) return false;
  if (impl == "csim") return true;
  if (impl == "rtl") return stage == "gv" ? kRtlGv : kRtlFull;
  return false;
}

std::vector<std::string> available_list() {
  std::vector<std::string> out;
  for (const char* s : {"ft", "fd", "ur", "sm", "gv", "fc", "ife", "be", "imu", "init"})
    for (const char* i : {"golden", "csim", "rtl", "oracle"})
      if (available(s, i)) out.push_back(std::string(s) + "=" + i);
  return out;
}

bool all_golden(const golden::vio::StageSelection& sel) {
  bool all = true;
  golden::vio::StageSelection::fields(
      sel, [&](const char*, const std::string& v) { all = all && v == "golden"; });
  return all;
}

golden::vfe::StageFactory make_vfe_stages(const golden::vio::StageSelection& sel,
                                          const OracleContext* oracle) {
  golden::vio::StageSelection::fields(sel, [&](const char* stage, const std::string& impl) {
    if (!golden::vio::StageSelection::valid_implementation(impl))
      throw StageError(std::string("stage ") + stage + ": unknown implementation '" + impl +
                       "' (golden, csim, rtl or oracle)");
    if (impl == "oracle" && !has_oracle(stage))
      throw StageError(std::string("stage ") + stage +
                       "=oracle: this stage has no oracle (oracles: ft, sm, imu, init)");
    if (impl == "oracle" && (!oracle || !oracle->truth))
      throw StageError(
          oracle::no_truth_error(stage, oracle ? oracle->dataset : std::string("the sequence")));
    if (available(stage, impl)) return;
    if (std::string(stage) == "imu" || std::string(stage) == "init")
      throw StageError(std::string("stage ") + stage + "=" + impl +
                       ": this stage is golden (the sequence's IMU, the initializer) or oracle");
    if (std::string(stage) == "be")
      throw StageError(std::string("stage be=") + impl +
                       ": this navion was built without the BE tops' RTL models; reconfigure with "
                       "-DNAVION_BE_WINDOW_RTL=ON (clang, without NAVION_SANITIZE)");
    if (std::string(stage) == "ife")
      throw StageError(std::string("stage ife=") + impl +
                       ": this navion was built without the IFE's RTL model; reconfigure with "
                       "-DNAVION_RTL_STAGES=ON (clang, without NAVION_SANITIZE)");
    if (!is_vfe(stage))
      throw StageError(std::string("stage ") + stage + "=" + impl +
                       ": only the golden implementation exists for this stage so far");
    throw StageError(std::string("stage ") + stage + "=" + impl +
                     ": this navion was built without RTL stages; reconfigure with "
                     "-DNAVION_RTL_STAGES=ON (clang, without NAVION_SANITIZE)");
  });
  bool vfe_golden = true;
  for (const char* v : golden::vio::StageSelection::kVfeStages)
    vfe_golden = vfe_golden && sel.get(v) == "golden";
  if (vfe_golden) return {};
  std::shared_ptr<const oracle::SyntheticTruth> truth = oracle ? oracle->truth : nullptr;
  const oracle::OracleOptions oracle_options = oracle ? oracle->options : oracle::OracleOptions{};
  return [sel, truth, oracle_options](const StageContext& c) {
    golden::vfe::VfeStages s;
    const bool stereo = c.rectifier != nullptr;
    std::shared_ptr<FrameCompressor> fc;
    if (stereo && (kernel(sel.ur) || kernel(sel.sm)))
      fc = sel.fc == "rtl" ? make_fc_rtl() : sel.fc == "csim" ? make_fc_csim() : make_fc_golden();
    const auto pick = [](const std::string& impl, auto golden, auto csim, auto rtl) {
      return impl == "csim" ? csim() : impl == "rtl" ? rtl() : golden();
    };
    s.ft = sel.ft == "oracle"
               ? oracle::make_ft_oracle(truth, c, oracle_options)
               : pick(
                     sel.ft, [&] { return golden::vfe::golden_ft(c); },
                     [&] { return make_ft_csim(c); }, [&] { return make_ft_rtl(c); });
    s.fd = pick(
        sel.fd, [&] { return golden::vfe::golden_fd(c); }, [&] { return make_fd_csim(c); },
        [&] { return make_fd_rtl(c); });
    s.gv = pick(
        sel.gv, [&] { return golden::vfe::golden_gv(c); }, [&] { return make_gv_csim(c); },
        [&] { return make_gv_rtl(c); });
    if (stereo) {
      s.ur = pick(
          sel.ur, [&] { return golden::vfe::golden_ur(c); }, [&] { return make_ur_csim(c, fc); },
          [&] { return make_ur_rtl(c, fc); });
      s.sm = sel.sm == "oracle"
                 ? oracle::make_sm_oracle(truth, c)
                 : pick(
                       sel.sm, [&] { return golden::vfe::golden_sm(c); },
                       [&] { return make_sm_csim(c, fc); }, [&] { return make_sm_rtl(c, fc); });
    }
    if (fc) s.extra.push_back(fc);
    return s;
  };
}

golden::vio::PipelineStages make_pipeline_stages(const golden::vio::StageSelection& sel,
                                                 const OracleContext* oracle) {
  golden::vio::PipelineStages s(make_vfe_stages(sel, oracle));
  if (sel.init == "oracle") s.initial_state = oracle::true_initial_state(oracle->truth);
  if (sel.ife == "csim") s.ife = make_ife_csim;
  if (sel.ife == "rtl") s.ife = make_ife_rtl;
  if (sel.be == "csim") s.be = make_be_csim;
  if (sel.be == "rtl") s.be = make_be_rtl;
  return s;
}

}  // namespace navion::stages
