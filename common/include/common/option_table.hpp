// OptionTable — every field of an options struct declared once: its dotted name, the member it
// lives in, a help line and its check. The default is the struct's member initialiser. From the
// one table come the struct's check() (errors name the dotted field), its JSON both ways (the
// dotted names nested: "dictionary.size" is {"dictionary": {"size": ...}}), values from text
// (the command line) and from YAML (scenario files). Libraries declare tables; tools/ turns the
// dotted names into flags, e.g. --dictionary.size.
//
//   struct Grid { int step = 4; std::vector<int> sizes{16}; };
//   const OptionTable<Grid>& grid_table() {
//     static const auto table = OptionTable<Grid>()
//         .add("grid.step", &Grid::step, "Grid step in pixels", option_checks::at_least(1))
//         .add("grid.sizes", &Grid::sizes, "Patch sides in pixels",
//         option_checks::non_empty<int>());
//     return table;
//   }
//   grid_table().check(grid);                 // Error "grid.step: must be ≥ 1, got 0"
//   grid_table().set(grid, "grid.sizes", "8,16");
//   nlohmann::json j = grid_table().to_json(grid);  // {"grid": {"sizes": [8, 16], "step": 4}}
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/enum_names.hpp"
#include "common/error.hpp"
#include "common/option_values.hpp"
#include "common/strict_yaml.hpp"

namespace icub {

template <typename Options>
class OptionTable {
 public:
  struct Field {
    std::string name;            // dotted, e.g. "dictionary.size"
    std::string help;            // one line; the allowed values of an enumeration are appended
    std::string kind;            // what a value looks like: "integer", "vq | sc | llc", ...
    bool is_switch = false;      // a true/false field (a flag on the command line)
    bool may_be_absent = false;  // from_json keeps the value when the key is missing
    std::function<void(const Options&)> check;  // throws a usage error naming `name`
    std::function<nlohmann::json(const Options&)> to_json;
    std::function<void(Options&, const nlohmann::json&)> from_json;
    std::function<void(Options&, std::string_view)> parse;  // from text
    std::function<std::string(const Options&)> print;       // as text
    std::function<void(Options&, const YAML::Node&, const std::string& field,
                       const yaml::YamlContext&)>
        from_yaml;
  };

  // A field of any type with a default codec (option_values.hpp), or with `codec`.
  template <typename T>
  OptionTable& add(std::string name, T Options::*member, std::string help,
                   OptionCheck<T> check = {}, OptionCodec<T> codec = default_codec<T>()) {
    Field field;
    field.name = std::move(name);
    field.help = std::move(help);
    field.kind = codec.kind;
    field.is_switch = std::is_same_v<T, bool>;
    const std::string dotted = field.name;
    if (check) {
      field.check = [member, check, dotted](const Options& o) {
        try {
          check(o.*member);
        } catch (const Error& e) {
          throw usage_error(e.message(), dotted);
        }
      };
    } else {
      field.check = [](const Options&) {};
    }
    field.to_json = [member, codec](const Options& o) { return codec.to_json(o.*member); };
    field.from_json = [member, codec](Options& o, const nlohmann::json& j) {
      o.*member = codec.from_json(j);
    };
    field.parse = [member, codec, dotted](Options& o, std::string_view text) {
      try {
        o.*member = codec.parse(text);
      } catch (const Error& e) {
        throw usage_error(e.message(), dotted);
      }
    };
    field.print = [member, codec](const Options& o) { return codec.print(o.*member); };
    field.from_yaml = [member, codec](Options& o, const YAML::Node& node, const std::string& where,
                                      const yaml::YamlContext& context) {
      o.*member = codec.from_yaml(node, where, context);
    };
    fields_.push_back(std::move(field));
    return *this;
  }

  // The field added last may be missing from JSON (files written before it existed): from_json
  // then keeps the value the struct had, its default for a fresh struct.
  OptionTable& absent_means_default() {
    if (fields_.empty()) throw Error("absent_means_default() needs a field before it");
    fields_.back().may_be_absent = true;
    return *this;
  }

  // An enumeration field: its text is the EnumNames' (the help line lists them).
  template <typename Enum, std::size_t N>
  OptionTable& add_enum(std::string name, Enum Options::*member, std::string help,
                        const EnumNames<Enum, N>& names) {
    help.append(" (").append(names.list(" | ", " | ")).append(")");
    return add(std::move(name), member, std::move(help), OptionCheck<Enum>{}, enum_codec(names));
  }

  // Every field (and rule) of `part`, reached through `member`; names stay as `part` has them.
  template <typename Part>
  OptionTable& include(Part Options::*member, const OptionTable<Part>& part) {
    for (const auto& inner : part.fields()) {
      Field field;
      field.name = inner.name;
      field.help = inner.help;
      field.kind = inner.kind;
      field.is_switch = inner.is_switch;
      field.may_be_absent = inner.may_be_absent;
      field.check = [member, f = inner.check](const Options& o) { f(o.*member); };
      field.to_json = [member, f = inner.to_json](const Options& o) { return f(o.*member); };
      field.from_json = [member, f = inner.from_json](Options& o, const nlohmann::json& j) {
        f(o.*member, j);
      };
      field.parse = [member, f = inner.parse](Options& o, std::string_view text) {
        f(o.*member, text);
      };
      field.print = [member, f = inner.print](const Options& o) { return f(o.*member); };
      field.from_yaml = [member, f = inner.from_yaml](Options& o, const YAML::Node& node,
                                                      const std::string& where,
                                                      const yaml::YamlContext& context) {
        f(o.*member, node, where, context);
      };
      fields_.push_back(std::move(field));
    }
    for (const auto& inner : part.rules())
      rules_.push_back([member, inner](const Options& o) { inner(o.*member); });
    return *this;
  }

  // A check across fields, run after every field's own; it throws usage_error(message, field).
  OptionTable& rule(std::function<void(const Options&)> check) {
    rules_.push_back(std::move(check));
    return *this;
  }

  const std::vector<Field>& fields() const { return fields_; }
  const std::vector<std::function<void(const Options&)>>& rules() const { return rules_; }

  const Field* find(std::string_view name) const {
    for (const auto& field : fields_)
      if (field.name == name) return &field;
    return nullptr;
  }

  // The first failing field check or rule, as an icub::Error (bad_usage) naming the field.
  void check(const Options& options) const {
    for (const auto& field : fields_) field.check(options);
    for (const auto& check : rules_) check(options);
  }

  nlohmann::json to_json(const Options& options) const {
    nlohmann::json json = nlohmann::json::object();
    for (const auto& field : fields_) {
      const auto parts = split_name(field.name);
      nlohmann::json* node = &json;
      for (std::size_t i = 0; i + 1 < parts.size(); ++i) node = &(*node)[parts[i]];
      (*node)[parts.back()] = field.to_json(options);
    }
    return json;
  }

  // Every field must be present but those marked absent_means_default; keys the table does not
  // know are ignored. Throws icub::Error (field = the dotted name) on a missing or ill-typed value.
  void from_json(const nlohmann::json& json, Options& options) const {
    for (const auto& field : fields_) {
      try {
        const nlohmann::json* node = &json;
        for (const auto& part : split_name(field.name)) {
          if (field.may_be_absent && !(node->is_object() && node->contains(part))) {
            node = nullptr;
            break;
          }
          node = &node->at(part);
        }
        if (node != nullptr) field.from_json(options, *node);
      } catch (const nlohmann::json::exception& e) {
        throw Error(std::string("bad or missing option: ") + e.what()).field(field.name);
      } catch (const Error& e) {
        throw Error(e.message()).field(field.name);
      }
    }
  }

  // Sets one field from text; a usage error names the field (also for an unknown name).
  void set(Options& options, std::string_view name, std::string_view text) const {
    const Field* field = find(name);
    if (field == nullptr)
      throw usage_error(std::string("unknown option '").append(name).append("'"),
                        std::string(name));
    field->parse(options, text);
  }

 private:
  static std::vector<std::string> split_name(const std::string& name) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t dot; (dot = name.find('.', start)) != std::string::npos; start = dot + 1)
      parts.push_back(name.substr(start, dot - start));
    parts.push_back(name.substr(start));
    return parts;
  }

  std::vector<Field> fields_;
  std::vector<std::function<void(const Options&)>> rules_;
};

}  // namespace icub
