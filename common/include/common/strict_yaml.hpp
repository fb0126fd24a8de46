// Strict YAML reading, shared by the scene files (sim/src/model/scene_spec.cpp) and the scenario
// files (scenarios/src/spec/scenario_spec.cpp): every mapping key must be consumed, every value has
// the expected type, and every error names "<file>:<line>: <field>: <message>".
//
//   const YamlContext context{"scenario.yaml"};
//   MapReader map(root, "", context);
//   if (auto n = map.take("seed"); n) seed = as_int(n, map.field("seed"), context);
//   map.finish();  // unknown keys → error
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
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

inline double as_number(const YAML::Node& node, const std::string& field,
                        const YamlContext& context) {
  if (!node.IsScalar()) context.fail(node, field, "expected a number");
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    context.fail(node, field, "expected a number, got '" + node.Scalar() + "'");
  }
}

inline int as_int(const YAML::Node& node, const std::string& field, const YamlContext& context) {
  const double value = as_number(node, field, context);
  if (value != std::floor(value) || std::abs(value) > 1e9) {
    context.fail(node, field, "expected an integer");
  }
  return static_cast<int>(value);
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
                                      std::initializer_list<size_t> sizes) {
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
    values.push_back(as_number(node[i], field + "[" + std::to_string(i) + "]", context));
  }
  return values;
}

}  // namespace icub::yaml
