// PNG plot of an evaluation (OpenCV drawing): top view of estimate vs ground truth and
// position error over time; or of an estimate alone.
#pragma once

#include <filesystem>

#include <opencv2/core.hpp>

#include "navion/eval/metrics.h"

namespace navion::eval {

// The top view is fitted to the aligned estimate and the ground truth over
// the matched span (the rest of the ground truth drawn clipped); the text
// gives the alignment (and the Sim(3) scale), ATE, normalized and relative
// error, the unaligned drift and the warnings' names.
cv::Mat plot_metrics(const Metrics& m, const Trajectory& full_gt);
void write_plot(const std::filesystem::path& png, const Metrics& m, const Trajectory& full_gt);
// A run without ground truth: the estimate's top view and height over time.
cv::Mat plot_estimate(const Trajectory& est);
void write_estimate_plot(const std::filesystem::path& png, const Trajectory& est);

}  // namespace navion::eval
