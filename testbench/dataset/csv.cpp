#include "navion/dataset/csv.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace navion::dataset {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

void expect_fields(const CsvRow& row, std::size_t n, const std::string& file, const char* what) {
  if (row.fields.size() != n) {
    throw DatasetError(file, row.line,
                       "malformed row: expected " + std::to_string(n) +
                           " comma-separated fields (" + what + "), found " +
                           std::to_string(row.fields.size()));
  }
}

void check_increasing(std::int64_t prev, std::int64_t t, bool have_prev, const std::string& file,
                      std::size_t line) {
  if (t < 0) throw DatasetError(file, line, "negative timestamp " + std::to_string(t));
  if (!have_prev) return;
  if (t == prev) throw DatasetError(file, line, "duplicated timestamp " + std::to_string(t));
  if (t < prev) {
    throw DatasetError(
        file, line,
        "non-monotonic timestamp " + std::to_string(t) + " after " + std::to_string(prev));
  }
}

Eigen::Vector3d vec3(const CsvRow& row, std::size_t first, const std::string& file,
                     const char* const* names) {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i)
    v[i] = parse_double_field(row.fields[first + i], file, row.line, names[i]);
  return v;
}

// A first row whose first field starts with a letter: a header written
// without '#' ("timestamp,filename").
bool looks_like_header(const CsvRow& row) {
  if (row.fields.empty() || row.fields[0].empty()) return false;
  const unsigned char c = static_cast<unsigned char>(row.fields[0][0]);
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

// Runs parse on every row of content; with a Lenient, skips a header row
// without '#' (first row only) and a last row cut short (unterminated and
// failing to parse), each with a warning.
template <class Parse>
void for_each_row(std::string_view content, const std::string& file, Lenient* lenient,
                  Parse parse) {
  const std::vector<CsvRow> rows = parse_csv(content, file);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const CsvRow& row = rows[i];
    if (lenient && i == 0 && looks_like_header(row)) {
      ++lenient->header_rows;
      if (lenient->warnings)
        lenient->warnings->push_back(
            {file, row.line, "first row read as a header (it does not start with '#')"});
      continue;
    }
    if (lenient && row.unterminated) {
      try {
        parse(row);
      } catch (const DatasetError& e) {
        ++lenient->truncated_rows;
        if (lenient->warnings)
          lenient->warnings->push_back(
              {file, row.line,
               "last row skipped: the file ends without a newline, the row is cut short (" +
                   e.message() + ")"});
      }
      continue;
    }
    parse(row);
  }
}

}  // namespace

std::vector<CsvRow> parse_csv(std::string_view content, const std::string& file) {
  std::vector<CsvRow> rows;
  if (content.size() >= 3 && static_cast<unsigned char>(content[0]) == 0xEF &&
      static_cast<unsigned char>(content[1]) == 0xBB &&
      static_cast<unsigned char>(content[2]) == 0xBF) {
    content.remove_prefix(3);  // UTF-8 byte order mark
  }
  std::size_t line_no = 0;
  std::size_t pos = 0;
  while (pos < content.size()) {
    std::size_t end = content.find('\n', pos);
    const bool unterminated = end == std::string_view::npos;
    if (unterminated) end = content.size();
    std::string_view line = content.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    std::string_view body = trim(line);
    if (body.empty() || body.front() == '#') continue;
    if (body.find('\0') != std::string_view::npos)
      throw DatasetError(file, line_no, "NUL byte in row");
    if (body.find('\r') != std::string_view::npos) {
      throw DatasetError(file, line_no, "stray carriage return inside a row");
    }
    CsvRow row;
    row.line = line_no;
    row.unterminated = unterminated;
    std::size_t f = 0;
    while (true) {
      std::size_t comma = body.find(',', f);
      std::string_view field =
          body.substr(f, comma == std::string_view::npos ? body.size() - f : comma - f);
      row.fields.emplace_back(trim(field));
      if (comma == std::string_view::npos) break;
      f = comma + 1;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::int64_t parse_int64_field(const std::string& text, const std::string& file, std::size_t line,
                               const std::string& field) {
  if (text.empty()) throw DatasetError(file, line, "field '" + field + "' is empty");
  std::int64_t v = 0;
  const char* b = text.data();
  const char* e = text.data() + text.size();
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec == std::errc::result_out_of_range) {
    throw DatasetError(file, line, "field '" + field + "' out of range: '" + text + "'");
  }
  if (ec != std::errc() || p != e) {
    throw DatasetError(file, line, "field '" + field + "' is not an integer: '" + text + "'");
  }
  return v;
}

double parse_double_field(const std::string& text, const std::string& file, std::size_t line,
                          const std::string& field) {
  if (text.empty()) throw DatasetError(file, line, "field '" + field + "' is empty");
  const char* b = text.data();
  const char* e = text.data() + text.size();
  if (*b == '+') ++b;
  double v = 0;
  auto [p, ec] = std::from_chars(b, e, v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) {
    throw DatasetError(file, line, "field '" + field + "' out of range: '" + text + "'");
  }
  if (ec != std::errc() || p != e) {
    throw DatasetError(file, line, "field '" + field + "' is not a number: '" + text + "'");
  }
  if (!std::isfinite(v)) {
    throw DatasetError(file, line, "field '" + field + "' is not finite: '" + text + "'");
  }
  return v;
}

std::vector<CameraRow> parse_camera_csv(std::string_view content, const std::string& file,
                                        Lenient* lenient) {
  std::vector<CameraRow> out;
  for_each_row(content, file, lenient, [&](const CsvRow& row) {
    expect_fields(row, 2, file, "timestamp [ns],filename");
    CameraRow r;
    r.line = row.line;
    r.timestamp_ns = parse_int64_field(row.fields[0], file, row.line, "timestamp");
    check_increasing(out.empty() ? 0 : out.back().timestamp_ns, r.timestamp_ns, !out.empty(), file,
                     row.line);
    r.filename = row.fields[1];
    if (r.filename.empty()) throw DatasetError(file, row.line, "field 'filename' is empty");
    if (r.filename.find('/') != std::string::npos || r.filename.find('\\') != std::string::npos ||
        r.filename == "." || r.filename == "..") {
      throw DatasetError(file, row.line,
                         "field 'filename' must be a plain file name: '" + r.filename + "'");
    }
    out.push_back(std::move(r));
  });
  return out;
}

std::vector<ImuSample> parse_imu_csv(std::string_view content, const std::string& file,
                                     Lenient* lenient) {
  static const char* const kGyro[] = {"w_RS_S_x", "w_RS_S_y", "w_RS_S_z"};
  static const char* const kAcc[] = {"a_RS_S_x", "a_RS_S_y", "a_RS_S_z"};
  std::vector<ImuSample> out;
  for_each_row(content, file, lenient, [&](const CsvRow& row) {
    expect_fields(row, 7, file, "timestamp, w_RS_S xyz, a_RS_S xyz");
    ImuSample s;
    s.t_ns = parse_int64_field(row.fields[0], file, row.line, "timestamp");
    check_increasing(out.empty() ? 0 : out.back().t_ns, s.t_ns, !out.empty(), file, row.line);
    s.gyro = vec3(row, 1, file, kGyro);
    s.accel = vec3(row, 4, file, kAcc);
    for (int i = 0; i < 3; ++i) {
      if (!(std::abs(s.gyro[i]) <= kGyroFullScale))
        throw DatasetError(file, row.line,
                           std::string("'") + kGyro[i] + "' " + format_double(s.gyro[i]) +
                               " rad/s is beyond the IMU full scale of +-" +
                               format_double(kGyroFullScale) + " rad/s (2000 deg/s)");
      if (!(std::abs(s.accel[i]) <= kAccelFullScale))
        throw DatasetError(file, row.line,
                           std::string("'") + kAcc[i] + "' " + format_double(s.accel[i]) +
                               " m/s^2 is beyond the IMU full scale of +-" +
                               format_double(kAccelFullScale) + " m/s^2 (16 g)");
    }
    out.push_back(s);
  });
  return out;
}

std::vector<GroundTruthState> parse_groundtruth_csv(std::string_view content,
                                                    const std::string& file, Lenient* lenient) {
  static const char* const kP[] = {"p_RS_R_x", "p_RS_R_y", "p_RS_R_z"};
  static const char* const kV[] = {"v_RS_R_x", "v_RS_R_y", "v_RS_R_z"};
  static const char* const kBw[] = {"b_w_RS_S_x", "b_w_RS_S_y", "b_w_RS_S_z"};
  static const char* const kBa[] = {"b_a_RS_S_x", "b_a_RS_S_y", "b_a_RS_S_z"};
  static const char* const kQ[] = {"q_RS_w", "q_RS_x", "q_RS_y", "q_RS_z"};
  std::vector<GroundTruthState> out;
  for_each_row(content, file, lenient, [&](const CsvRow& row) {
    expect_fields(row, 17, file, "timestamp, p xyz, q wxyz, v xyz, b_w xyz, b_a xyz");
    GroundTruthState s;
    s.timestamp_ns = parse_int64_field(row.fields[0], file, row.line, "timestamp");
    check_increasing(out.empty() ? 0 : out.back().timestamp_ns, s.timestamp_ns, !out.empty(), file,
                     row.line);
    s.p_w_b = vec3(row, 1, file, kP);
    double q[4];
    for (int i = 0; i < 4; ++i) q[i] = parse_double_field(row.fields[4 + i], file, row.line, kQ[i]);
    s.q_w_b = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    const double n = s.q_w_b.norm();
    if (std::abs(n - 1.0) > 1e-3) {
      throw DatasetError(file, row.line,
                         "quaternion q_RS is not unit (norm " + format_double(n) + ")");
    }
    s.v_w_b = vec3(row, 8, file, kV);
    s.gyro_bias = vec3(row, 11, file, kBw);
    s.accel_bias = vec3(row, 14, file, kBa);
    out.push_back(s);
  });
  return out;
}

std::string format_double(double v) {
  char buf[64];
  auto [p, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, p);
}

std::string read_text_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DatasetError(file, 0, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw DatasetError(file, 0, "read error");
  return ss.str();
}

}  // namespace navion::dataset
