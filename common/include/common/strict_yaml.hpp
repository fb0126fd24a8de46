// Strict YAML reading, shared by the scene files (sim/src/model/scene_spec.cpp) and the scenario
// files (scenarios/src/spec/scenario_spec.cpp): every mapping key must be consumed, every value has
// the expected type, and every error names "<file>:<line>: <field>: <message>".
// Numbers are checked where they enter: finite (no .nan, no .inf), integers whole and in range,
// and, where a caller gives one, inside the accepted range, which the message states. A key given
// twice in one mapping is an error (YAML readers differ on which copy wins). Limits:
// docs/reliability.md.
//
//   const YamlContext context{"scenario.yaml"};
//   MapReader map(root, "", context);
//   if (auto n = map.take("seed"); n) seed = as_seed(n, map.field("seed"), context);
//   h = as_number(n, map.field("height"), context, {0, 3, Bound::open, Bound::open});  // (0, 3)
//   map.finish();  // unknown keys → error
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.hpp"

namespace icub::yaml {

struct YamlContext {
  std::string file;

  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& message) const {
    Error error(message);
    error.file(file).field(field);
    if (node.IsDefined() && !node.Mark().is_null()) error.line(node.Mark().line + 1);
    throw error;
  }
};

class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string field, const YamlContext& context)
      : node_(node), field_(std::move(field)), context_(context) {
    if (!node.IsMap())
      context.fail(node, field_.empty() ? "(top)" : field_, "expected a mapping (key: value ...)");
    std::set<std::string> seen;
    for (const auto& entry : node_) {
      if (!entry.first.IsScalar()) context.fail(entry.first, this->field("?"), "expected a key");
      const auto key = entry.first.Scalar();
      if (!seen.insert(key).second)
        context.fail(entry.first, this->field(key), "the key is given twice");
    }
  }
  YAML::Node take(const std::string& key) {
    used_.insert(key);
    return node_[key];
  }
  std::string field(const std::string& key) const {
    return field_.empty() ? key : field_ + "." + key;
  }
  void finish() const {
    for (const auto& entry : node_) {
      const auto key = entry.first.as<std::string>();
      if (!used_.contains(key)) context_.fail(entry.first, field(key), "unknown key (typo?)");
    }
  }
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node node_;
  std::string field_;
  const YamlContext& context_;
  std::set<std::string> used_;
};

// Larger magnitudes are refused everywhere: no quantity of the twin comes near them, and
// beyond them doubles stop holding integers and sums overflow.
inline constexpr double kLargestNumber = 1e9;

enum class Bound { closed, open };

// The accepted range of a number: [min, max] by default, an end excluded with Bound::open.
struct NumberRange {
  double min = -kLargestNumber;
  double max = kLargestNumber;
  Bound min_bound = Bound::closed;
  Bound max_bound = Bound::closed;

  bool contains(double value) const {
    const bool above = min_bound == Bound::open ? value > min : value >= min;
    const bool below = max_bound == Bound::open ? value < max : value <= max;
    return above && below;
  }
  std::string text() const {  // "[0, 3)", "(0, 1e+09]"
    std::ostringstream out;
    out << (min_bound == Bound::open ? "(" : "[") << min << ", " << max
        << (max_bound == Bound::open ? ")" : "]");
    return out.str();
  }
};

inline double as_number(const YAML::Node& node, const std::string& field,
                        const YamlContext& context, const NumberRange& range = {}) {
  if (!node.IsScalar()) context.fail(node, field, "expected a number");
  double value = 0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    context.fail(node, field, "expected a number, got '" + node.Scalar() + "'");
  }
  if (!std::isfinite(value))
    context.fail(node, field, "expected a finite number, got '" + node.Scalar() + "'");
  if (!range.contains(value))
    context.fail(node, field, "must lie in " + range.text() + ", got " + node.Scalar());
  return value;
}

inline int as_int(const YAML::Node& node, const std::string& field, const YamlContext& context,
                  int min = -1'000'000'000, int max = 1'000'000'000) {
  const double value = as_number(node, field, context);
  if (value != std::floor(value)) context.fail(node, field, "expected an integer");
  if (value < min || value > max) {
    context.fail(node, field,
                 "must lie in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
                     node.Scalar());
  }
  return static_cast<int>(value);
}

// A seed: a whole number in [0, 2^32 − 1] (a negative one would wrap round silently).
inline std::uint32_t as_seed(const YAML::Node& node, const std::string& field,
                             const YamlContext& context) {
  if (!node.IsScalar()) context.fail(node, field, "expected a seed (a whole number)");
  const std::string& text = node.Scalar();
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
      text.size() > 10 || std::stoull(text) > 0xFFFFFFFFull) {
    context.fail(node, field, "expected a seed: an integer in [0, 4294967295], got '" + text + "'");
  }
  return static_cast<std::uint32_t>(std::stoull(text));
}

inline bool as_bool(const YAML::Node& node, const std::string& field, const YamlContext& context) {
  if (!node.IsScalar()) context.fail(node, field, "expected true or false");
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    context.fail(node, field, "expected true or false, got '" + node.Scalar() + "'");
  }
}

inline std::string as_string(const YAML::Node& node, const std::string& field,
                             const YamlContext& context) {
  if (!node.IsScalar()) context.fail(node, field, "expected a string");
  return node.Scalar();
}

inline std::vector<std::string> as_strings(const YAML::Node& node, const std::string& field,
                                           const YamlContext& context) {
  if (!node.IsSequence()) context.fail(node, field, "expected a list [a, b, ...]");
  std::vector<std::string> values;
  for (size_t i = 0; i < node.size(); ++i) {
    values.push_back(as_string(node[i], field + "[" + std::to_string(i) + "]", context));
  }
  return values;
}

inline std::vector<int> as_ints(const YAML::Node& node, const std::string& field,
                                const YamlContext& context) {
  if (!node.IsSequence()) context.fail(node, field, "expected a list of integers [a, b, ...]");
  std::vector<int> values;
  for (size_t i = 0; i < node.size(); ++i) {
    values.push_back(as_int(node[i], field + "[" + std::to_string(i) + "]", context));
  }
  return values;
}

// A list of numbers whose length is one of `sizes`, e.g. a pose of 3 or 7 numbers.
inline std::vector<double> as_numbers(const YAML::Node& node, const std::string& field,
                                      const YamlContext& context,
                                      std::initializer_list<size_t> sizes,
                                      const NumberRange& range = {}) {
  std::ostringstream expected;
  size_t index = 0;
  for (size_t size : sizes) {
    expected << (index == 0 ? "" : (index + 1 == sizes.size() ? " or " : ", ")) << size;
    ++index;
  }
  const std::string message = "expected " + expected.str() + " numbers";
  if (!node.IsSequence()) context.fail(node, field, message + " in [ ]");
  bool size_ok = false;
  for (size_t size : sizes) size_ok = size_ok || node.size() == size;
  if (!size_ok) context.fail(node, field, message);
  std::vector<double> values;
  for (size_t i = 0; i < node.size(); ++i) {
    values.push_back(as_number(node[i], field + "[" + std::to_string(i) + "]", context, range));
  }
  return values;
}

// A YAML file's text. Files larger than `max_bytes` are refused before they are read: the
// parser needs hundreds of bytes of memory per byte of input. `what` names the file's kind.
inline constexpr std::uintmax_t kMaxYamlFileBytes = 1u << 20;
std::string read_yaml_file(const std::string& path, const std::string& what,
                           std::uintmax_t max_bytes = kMaxYamlFileBytes);

// Parses YAML text; a syntax error, text that is not UTF-8 (YAML is Unicode, and the values end
// up in JSON reports, which must be UTF-8) or a control character YAML does not allow (NUL, ...)
// is an icub::Error naming `source` and the line.
YAML::Node load_yaml(const std::string& text, const std::string& source);

// A mapping key as text; a key that is itself a list or a mapping is an error naming `field`.
inline std::string key_text(const YAML::Node& key, const std::string& field,
                            const YamlContext& context) {
  if (!key.IsScalar()) context.fail(key, field, "expected a key");
  return key.Scalar();
}

}  // namespace icub::yaml
