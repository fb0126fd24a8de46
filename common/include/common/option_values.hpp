// How an option table (option_table.hpp) reads, writes and checks a value of each type.
//
// OptionCodec<T>: the text form (command line), the JSON form and the YAML form of a T. The
// default codecs cover int, std::uint64_t, float, double, bool, std::string and lists of int and
// double (text "8,16,24"); enum_codec(names) covers an enumeration by its EnumNames. A struct
// with another type gives its own codec. Codec errors carry only a message: the table adds the
// field's dotted name.
//
// OptionCheck<T>: throws icub::Error(message) when a value is not allowed; option_checks has the
// usual ones ("must be ≥ 1, got 0", "must lie in [0, 1], got 2").
#pragma once

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <vector>

#include "common/enum_names.hpp"
#include "common/error.hpp"
#include "common/json_integer.hpp"
#include "common/strict_yaml.hpp"

namespace icub {

template <typename T>
struct OptionCodec {
  std::string kind;  // what a value looks like, for help texts: "integer", "list of integers"
  std::function<nlohmann::json(const T&)> to_json;
  std::function<T(const nlohmann::json&)> from_json;  // may throw nlohmann::json::exception
  std::function<T(std::string_view)> parse;
  std::function<std::string(const T&)> print;
  std::function<T(const YAML::Node&, const std::string& field, const yaml::YamlContext&)> from_yaml;
};

template <typename T>
using OptionCheck = std::function<void(const T&)>;

namespace option_values {

template <typename T>
inline constexpr bool is_integer_list = false;
template <typename Item>
inline constexpr bool is_integer_list<std::vector<Item>> =
    std::is_integral_v<Item> && !std::is_same_v<Item, bool>;

template <typename T>
std::string text_of(const T& value) {
  if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return value;
  } else {
    std::ostringstream text;
    text << value;
    return text.str();
  }
}

template <typename T>
std::string list_text(const std::vector<T>& values) {
  std::string text;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) text += ',';  // appended separately: gcc 12 warns falsely on "," + string
    text += text_of(values[i]);
  }
  return text;
}

// A whole-string number; anything else is an Error naming what was expected.
template <typename T>
T parse_number(std::string_view text) {
  T value{};
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end) {
    const char* expected = std::is_integral_v<T>
                               ? (std::is_signed_v<T> ? "an integer" : "a non-negative integer")
                               : "a number";
    throw Error(
        std::string("expected ").append(expected).append(", got '").append(text).append("'"),
        Error::Kind::bad_usage);
  }
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value) || std::abs(value) > yaml::kLargestNumber)
      throw Error(std::string("expected a finite number of magnitude at most 1e9, got '")
                      .append(text)
                      .append("'"),
                  Error::Kind::bad_usage);
  }
  return value;
}

inline bool parse_bool(std::string_view text) {
  if (text == "true" || text == "1" || text == "yes" || text == "on") return true;
  if (text == "false" || text == "0" || text == "no" || text == "off") return false;
  throw Error(std::string("expected true or false, got '").append(text).append("'"),
              Error::Kind::bad_usage);
}

// "a,b,c" → {"a", "b", "c"}, as written (empty items kept: "a," → {"a", ""}).
inline std::vector<std::string> split_comma_list(std::string_view text) {
  std::vector<std::string> items;
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    items.emplace_back(text.substr(start, comma - start));
    if (comma == std::string_view::npos) return items;
    start = comma + 1;
  }
}

// "8,16,24" → {8, 16, 24}; an empty item or a non-number is an Error.
template <typename T>
std::vector<T> parse_list(std::string_view text) {
  std::vector<T> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view item = text.substr(start, comma - start);
    try {
      values.push_back(parse_number<T>(item));
    } catch (const Error&) {
      throw Error(std::string("expected a comma-separated list of ")
                      .append(std::is_integral_v<T> ? "integers" : "numbers")
                      .append(", got '")
                      .append(text)
                      .append("'"),
                  Error::Kind::bad_usage);
    }
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return values;
}

template <typename T>
T number_from_yaml(const YAML::Node& node, const std::string& field,
                   const yaml::YamlContext& context) {
  if constexpr (std::is_same_v<T, int>) {
    return yaml::as_int(node, field, context);
  } else if constexpr (std::is_integral_v<T>) {
    // Parsed from the text, not through a double: a 64-bit seed keeps every digit.
    if (!node.IsScalar()) context.fail(node, field, "expected a non-negative integer");
    try {
      return parse_number<T>(node.Scalar());
    } catch (const Error& e) {
      context.fail(node, field, e.message());
    }
  } else {
    return static_cast<T>(yaml::as_number(node, field, context));
  }
}

}  // namespace option_values

// The codec of a number, a bool, a string or a list of numbers.
template <typename T>
OptionCodec<T> default_codec() {
  namespace v = option_values;
  OptionCodec<T> codec;
  codec.to_json = [](const T& value) { return nlohmann::json(value); };
  codec.from_json = [](const nlohmann::json& json) {
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      return json_integer<T>(json);
    } else if constexpr (option_values::is_integer_list<T>) {
      if (!json.is_array()) throw Error("expected a list of whole numbers");
      T values;
      for (const auto& item : json) values.push_back(json_integer<typename T::value_type>(item));
      return values;
    } else {
      return json.get<T>();
    }
  };
  if constexpr (std::is_same_v<T, bool>) {
    codec.kind = "true | false";
    codec.parse = v::parse_bool;
    codec.print = v::text_of<bool>;
    codec.from_yaml = yaml::as_bool;
  } else if constexpr (std::is_same_v<T, std::string>) {
    codec.kind = "text";
    codec.parse = [](std::string_view text) { return std::string(text); };
    codec.print = v::text_of<std::string>;
    codec.from_yaml = yaml::as_string;
  } else if constexpr (std::is_arithmetic_v<T>) {
    codec.kind = std::is_integral_v<T> ? "integer" : "number";
    codec.parse = v::parse_number<T>;
    codec.print = v::text_of<T>;
    codec.from_yaml = v::number_from_yaml<T>;
  } else {
    using Item = typename T::value_type;
    static_assert(std::is_same_v<T, std::vector<Item>> && std::is_arithmetic_v<Item>,
                  "no default codec for this type: give the field an OptionCodec");
    codec.kind =
        std::is_integral_v<Item> ? "integers, comma-separated" : "numbers, comma-separated";
    codec.parse = v::parse_list<Item>;
    codec.print = v::list_text<Item>;
    codec.from_yaml = [](const YAML::Node& node, const std::string& field,
                         const yaml::YamlContext& context) {
      if (!node.IsSequence()) context.fail(node, field, "expected a list [a, b, ...]");
      T values;
      for (std::size_t i = 0; i < node.size(); ++i)
        values.push_back(
            v::number_from_yaml<Item>(node[i], field + "[" + std::to_string(i) + "]", context));
      return values;
    };
  }
  return codec;
}

// The codec of an enumeration: its names, in text, JSON and YAML alike.
template <typename Enum, std::size_t N>
OptionCodec<Enum> enum_codec(const EnumNames<Enum, N>& names) {
  OptionCodec<Enum> codec;
  codec.kind = names.list(" | ", " | ");
  codec.to_json = [names](const Enum& value) { return nlohmann::json(names.print(value)); };
  codec.from_json = [names](const nlohmann::json& json) {
    return names.parse(json.get<std::string>());
  };
  codec.parse = [names](std::string_view text) { return names.parse(text); };
  codec.print = [names](const Enum& value) { return names.print(value); };
  codec.from_yaml = [names](const YAML::Node& node, const std::string& field,
                            const yaml::YamlContext& context) {
    const std::string text = yaml::as_string(node, field, context);
    try {
      return names.parse(text);
    } catch (const Error& e) {
      context.fail(node, field, e.message());
    }
  };
  return codec;
}

namespace option_checks {

// "must be ≥ 1, got 0"; built with a stream (gcc 12 warns falsely on chained string appends).
template <typename T>
std::string bound_message(const char* relation, const T& bound, const T& value) {
  std::ostringstream text;
  text << "must " << relation << ' ' << option_values::text_of(bound) << ", got "
       << option_values::text_of(value);
  return text.str();
}

template <typename T>
OptionCheck<T> at_least(T low) {
  return [low](const T& value) {
    if (!(value >= low)) throw Error(bound_message("be ≥", low, value));
  };
}

template <typename T>
OptionCheck<T> above(T low) {
  return [low](const T& value) {
    if (!(value > low)) throw Error(bound_message("be >", low, value));
  };
}

template <typename T>
OptionCheck<T> in_range(T low, T high) {
  return [low, high](const T& value) {
    if (!(value >= low && value <= high)) {
      std::ostringstream text;
      text << "must lie in [" << option_values::text_of(low) << ", " << option_values::text_of(high)
           << "], got " << option_values::text_of(value);
      throw Error(text.str());
    }
  };
}

// `message` when `allowed(value)` is false.
template <typename T>
OptionCheck<T> require(std::function<bool(const T&)> allowed, std::string message) {
  return [allowed, message](const T& value) {
    if (!allowed(value)) throw Error(message);
  };
}

// Every entry of a list passes `item` (an empty list passes).
template <typename T>
OptionCheck<std::vector<T>> each(OptionCheck<T> item) {
  return [item](const std::vector<T>& values) {
    for (const T& value : values) item(value);
  };
}

// At least one entry, and every entry passes `item` (if given).
template <typename T>
OptionCheck<std::vector<T>> non_empty(OptionCheck<T> item = {}) {
  return [item](const std::vector<T>& values) {
    if (values.empty()) throw Error("needs at least one value");
    if (item)
      for (const T& value : values) item(value);
  };
}

}  // namespace option_checks

}  // namespace icub
