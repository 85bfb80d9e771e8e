// Strict parsing of EuRoC CSV files from memory: '#' header/comment lines, CRLF or LF,
// blank lines skipped; every error names file and line.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "navion/dataset/error.h"
#include "navion/dataset/types.h"

namespace navion::dataset {

struct CsvRow {
  std::size_t line = 0;             // 1-based line number in the file
  std::vector<std::string> fields;  // trimmed
  bool unterminated = false;        // the file's last line, without a final newline
};

// What a lenient parse survived (the reader's policy for real downloads):
// a last row cut short (it has no final newline and does not parse) and a
// first row that is a header without '#' are skipped, each with a warning.
// Without a Lenient every such row is an error, as any other bad row.
struct Lenient {
  std::vector<DatasetWarning>* warnings = nullptr;
  std::size_t truncated_rows = 0, header_rows = 0;
};

// Splits content into rows of comma-separated fields; skips comment and blank lines.
std::vector<CsvRow> parse_csv(std::string_view content, const std::string& file);

// Field parsers: reject empty, malformed, trailing garbage, NaN and inf.
std::int64_t parse_int64_field(const std::string& text, const std::string& file, std::size_t line,
                               const std::string& field);
double parse_double_field(const std::string& text, const std::string& file, std::size_t line,
                          const std::string& field);

struct CameraRow {
  std::size_t line = 0;
  std::int64_t timestamp_ns = 0;
  std::string filename;
};

// cam*/data.csv, imu0/data.csv, state_groundtruth_estimate0/data.csv. Timestamps must be
// strictly increasing.
std::vector<CameraRow> parse_camera_csv(std::string_view content, const std::string& file,
                                        Lenient* lenient = nullptr);
// IMU samples beyond the stated full scale (kGyroFullScale, kAccelFullScale:
// 2000 deg/s and 16 g, the largest ranges of common MEMS IMUs) are an error
// naming the line and the axis.
std::vector<ImuSample> parse_imu_csv(std::string_view content, const std::string& file,
                                     Lenient* lenient = nullptr);
constexpr double kGyroFullScale = 34.906585;   // rad/s (2000 deg/s)
constexpr double kAccelFullScale = 156.90640;  // m/s^2 (16 g)
std::vector<GroundTruthState> parse_groundtruth_csv(std::string_view content,
                                                    const std::string& file,
                                                    Lenient* lenient = nullptr);

// Formatting used by the writer: shortest text that reads back to the same double.
std::string format_double(double v);

std::string read_text_file(const std::string& file);

}  // namespace navion::dataset
