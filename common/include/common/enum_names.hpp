// EnumNames — the one text form of an enumeration: every value with its name, so that printing
// and parsing are one pair that round-trips every value, and an unknown name is an error that
// lists the valid ones.
//
//   enum class Shape { box, cylinder };
//   inline constexpr auto kShapeNames = enum_names<Shape>("shape", {{Shape::box, "box"},
//                                                                   {Shape::cylinder,
//                                                                   "cylinder"}});
//   kShapeNames.print(Shape::box);  // "box"
//   kShapeNames.parse("sphere");    // throws: "unknown shape 'sphere' (expected box or cylinder)"
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.hpp"

namespace icub {

template <typename Enum>
struct EnumName {
  Enum value;
  std::string_view name;
};

template <typename Enum, std::size_t N>
class EnumNames {
 public:
  // `what` names the kind of value in messages ("coder", "pooling").
  constexpr EnumNames(std::string_view what, std::array<EnumName<Enum>, N> names)
      : what_(what), names_(names) {}

  std::string print(Enum value) const { return std::string(name_of(value)); }
  // The same as a view of the name given at construction (a string literal, usually).
  constexpr std::string_view name_of(Enum value) const {
    for (const auto& entry : names_)
      if (entry.value == value) return entry.name;
    return "?";  // only for a value cast from an integer outside the enumeration
  }

  // Throws icub::Error (bad_usage, no field: the caller knows which field it parses).
  Enum parse(std::string_view text) const {
    for (const auto& entry : names_)
      if (entry.name == text) return entry.value;
    // Appended piece by piece: gcc 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
    std::string message = "unknown ";
    message.append(what_).append(" '").append(text).append("' (expected ");
    message.append(list()).append(")");
    throw Error(message, Error::Kind::bad_usage);
  }

  // "a, b or c" (the default), or e.g. list(" | ", " | ") for "a | b | c".
  std::string list(std::string_view separator = ", ", std::string_view last = " or ") const {
    std::string text;
    for (std::size_t i = 0; i < N; ++i) {
      if (i > 0) text += i + 1 == N ? last : separator;
      text += names_[i].name;
    }
    return text;
  }

  std::vector<Enum> values() const {
    std::vector<Enum> all;
    for (const auto& entry : names_) all.push_back(entry.value);
    return all;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> all;
    for (const auto& entry : names_) all.emplace_back(entry.name);
    return all;
  }
  std::string_view what() const { return what_; }

 private:
  std::string_view what_;
  std::array<EnumName<Enum>, N> names_;
};

// Deduces N from the braced list: enum_names<Shape>("shape", {{Shape::box, "box"}, ...}).
template <typename Enum, std::size_t N>
constexpr EnumNames<Enum, N> enum_names(std::string_view what, const EnumName<Enum> (&names)[N]) {
  std::array<EnumName<Enum>, N> all{};
  for (std::size_t i = 0; i < N; ++i) all[i] = names[i];
  return EnumNames<Enum, N>(what, all);
}

}  // namespace icub
