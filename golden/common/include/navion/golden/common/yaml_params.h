// YAML loading for parameter structs.
//
// A parameter struct lists its fields once, in a static template
//   template <class S, class V> static void fields(S& s, V&& v) {
//     v("levels", s.levels, Range{1, 6, ""});  ...
//     v("subpixel", s.subpixel);  // bool and string fields carry no range
//   }
// and gets loading (with an error naming the file and the field on a wrong
// type, an unknown or duplicate key, a value outside its Range or a failed
// cross-field check), printing, the field list and the reference page
// (docs/config.md) from the helpers below. Every numeric field has a Range:
// it is the one table of allowed values, checked on the parsed number before
// it is converted to the field's type.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace navion::golden {

// A bad parameter file or field. what() names the file, the field and, when
// known, the line.
class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Allowed values of a numeric field: min <= value <= max (both finite), in
// `unit` ("" for a count or a ratio). Cross-field rules (max_depth above
// min_depth) stay in the struct's check().
struct Range {
  double min;
  double max;
  const char* unit;
};

// `s` for an error message: at most 40 characters, a longer one cut with its
// length ("aaaa... (52428800 characters)").
std::string shorten(const std::string& s);

// Reads a YAML file; a missing file or a syntax error is a ParamError naming
// the file (and the line of the syntax error). A leading OpenCV-style
// "%YAML:1.0" directive (as in EuRoC sensor.yaml files) is accepted.
YAML::Node load_yaml_file(const std::string& path);

// Visitor that reads the fields of one YAML map into a struct.
class YamlReader {
 public:
  // `node` is the map, `file` the file it came from, `path` the dotted prefix
  // of its fields in error messages ("ft" gives "ft.levels").
  YamlReader(const YAML::Node& node, std::string file, std::string path);

  template <class T>
  void operator()(const char* name, T& value) {
    seen_.insert(name);
    const YAML::Node field = std::as_const(node_)[name];
    if (!field) return;  // absent: keep the default
    read(field, name, value, nullptr);
  }
  template <class T>
  void operator()(const char* name, T& value, const Range& range) {
    static_assert(!std::is_same_v<T, bool> && !std::is_same_v<T, std::string>,
                  "a Range is for numeric fields");
    seen_.insert(name);
    const YAML::Node field = std::as_const(node_)[name];
    if (!field) return;
    read(field, name, value, &range);
  }

  // Marks a key as known without reading it (a sub-map read separately).
  void known(const char* name) { seen_.insert(name); }

  // Fails on keys of the map that no field consumed (a typo is an error, not
  // a silently ignored setting).
  void reject_unknown() const;

  // Throws a ParamError for `name` unless `ok`; `rule` says what is expected.
  void require(bool ok, const char* name, const std::string& rule) const;

  std::string where(const std::string& name) const;

 private:
  template <class T>
  void read(const YAML::Node& field, const char* name, T& value, const Range* range) {
    if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string> ||
                  std::is_arithmetic_v<T>) {
      if (!field.IsScalar()) fail(field, name, "expected a scalar");
      if constexpr (std::is_same_v<T, bool>) {
        const std::string& s = field.Scalar();
        if (s == "true" || s == "True" || s == "TRUE" || s == "1") {
          value = true;
        } else if (s == "false" || s == "False" || s == "FALSE" || s == "0") {
          value = false;
        } else {
          fail(field, name, "expected true or false, got '" + shorten(s) + "'");
        }
      } else if constexpr (std::is_same_v<T, std::string>) {
        value = field.Scalar();
      } else {
        value = parse_number<T>(field, name, range);
      }
    } else {
      // std::vector<double> and friends.
      if (!field.IsSequence()) fail(field, name, "expected a sequence");
      T out;
      for (std::size_t i = 0; i < field.size(); ++i) {
        typename T::value_type e{};
        read(field[i], name, e, range);
        out.push_back(e);
      }
      value = out;
    }
  }

  template <class T>
  T parse_number(const YAML::Node& field, const char* name, const Range* range) const {
    const std::string& s = field.Scalar();
    std::istringstream in(s);
    if constexpr (std::is_integral_v<T>) {
      long long v = 0;
      in >> v;
      if (in.fail() || !(in >> std::ws).eof())
        fail(field, name, "expected an integer, got '" + shorten(s) + "'");
      const bool in_range =
          std::is_signed_v<T>
              ? v >= static_cast<long long>(std::numeric_limits<T>::min()) &&
                    v <= static_cast<long long>(std::numeric_limits<T>::max())
              : v >= 0 && static_cast<unsigned long long>(v) <=
                              static_cast<unsigned long long>(std::numeric_limits<T>::max());
      if (!in_range) fail(field, name, "integer out of range: '" + shorten(s) + "'");
      if (range) check_range(field, name, static_cast<double>(v), *range);
      return static_cast<T>(v);
    } else {
      double v = 0;
      in >> v;
      if (in.fail() || !(in >> std::ws).eof())
        fail(field, name, "expected a number, got '" + shorten(s) + "'");
      if (range) check_range(field, name, v, *range);
      return static_cast<T>(v);
    }
  }

  [[noreturn]] void fail(const YAML::Node& field, const char* name, const std::string& why) const;
  void check_range(const YAML::Node& field, const char* name, double v, const Range& r) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> seen_;
};

// Loads the fields of `params` from the map `node` (absent keys keep their
// defaults), then runs `params.check(reader)` for range checks.
template <class P>
void load_fields(P& params, const YAML::Node& node, const std::string& file,
                 const std::string& path) {
  if (node && !node.IsMap()) throw ParamError(file + ": '" + path + "' must be a map");
  YamlReader reader(node ? node : YAML::Node(YAML::NodeType::Map), file, path);
  P::fields(params, reader);
  reader.reject_unknown();
  params.check(reader);
}

// Prints every field as "prefix.name: value", one a line.
class FieldPrinter {
 public:
  FieldPrinter(std::ostream& os, std::string prefix) : os_(os), prefix_(std::move(prefix)) {}
  template <class T>
  void operator()(const char* name, const T& value, const Range&) {
    (*this)(name, value);
  }
  template <class T>
  void operator()(const char* name, const T& value) {
    os_ << prefix_ << '.' << name << ": ";
    if constexpr (std::is_same_v<T, bool>) {
      os_ << (value ? "true" : "false");
    } else if constexpr (std::is_same_v<T, std::string> || std::is_arithmetic_v<T>) {
      os_ << value;
    } else {
      os_ << '[';
      for (std::size_t i = 0; i < value.size(); ++i) os_ << (i ? ", " : "") << value[i];
      os_ << ']';
    }
    os_ << '\n';
  }

 private:
  std::ostream& os_;
  std::string prefix_;
};

template <class P>
void print_fields(std::ostream& os, const P& params, const std::string& prefix) {
  P::fields(params, FieldPrinter(os, prefix));
}

}  // namespace navion::golden

namespace navion::golden {

// One row of the configuration reference: a field, its type, default and
// allowed values.
struct FieldInfo {
  std::string key;    // "ft.levels"
  std::string type;   // integer | number | bool | string
  std::string value;  // default, as printed
  bool has_range = false;
  Range range{0, 0, ""};
};

// Collects the FieldInfo rows of a parameter struct's fields.
class FieldTable {
 public:
  FieldTable(std::vector<FieldInfo>& rows, std::string prefix)
      : rows_(rows), prefix_(std::move(prefix)) {}
  template <class T>
  void operator()(const char* name, const T& value, const Range& range) {
    (*this)(name, value);
    rows_.back().has_range = true;
    rows_.back().range = range;
  }
  template <class T>
  void operator()(const char* name, const T& value) {
    FieldInfo f;
    f.key = prefix_ + "." + name;
    if constexpr (std::is_same_v<T, bool>) {
      f.type = "bool";
      f.value = value ? "true" : "false";
    } else if constexpr (std::is_same_v<T, std::string>) {
      f.type = "string";
      f.value = value;
    } else {
      f.type = std::is_integral_v<T> ? "integer" : "number";
      std::ostringstream os;
      os << value;
      f.value = os.str();
    }
    rows_.push_back(f);
  }

 private:
  std::vector<FieldInfo>& rows_;
  std::string prefix_;
};

template <class P>
void field_table(std::vector<FieldInfo>& rows, const P& params, const std::string& prefix) {
  P::fields(params, FieldTable(rows, prefix));
}

}  // namespace navion::golden
