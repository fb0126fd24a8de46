// Command-line flags from an option table (common/option_table.hpp): each field becomes
// "--<dotted name>" ("--dictionary.size"; a true/false field is a flag, "--x=false" turns it
// off), with the field's help and default. Older short spellings stay as aliases
// ("--dict-size"), listed in the help line of the flag they stand for. Values are parsed by the
// table after CLI11 has read the command line; a usage error naming a dotted field is renamed
// to the flag the user typed, so `--dict-size 1` fails with "--dict-size: must be ≥ 2, got 1".
//
//   auto flags = std::make_shared<OptionFlags<PipelineOptions>>(
//       *command, PipelineOptions::table(), PipelineOptions{},
//       std::vector<FlagAlias>{{"dictionary.size", "--dict-size"}});
//   ... in the callback:
//   PipelineOptions options;
//   flags->apply(options);                      // the given flags only
//   flags->checked([&] { options.check(); });   // errors name flags
#pragma once

#include <CLI/CLI.hpp>
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/option_table.hpp"

namespace icub::cli {

struct FlagAlias {
  std::string field;  // dotted name, "dictionary.size"
  std::string flag;   // "--dict-size"
};

// CLI11's placeholder for a value of the field's kind, e.g. "INT" or "NAME".
std::string flag_type_name(const std::string& kind);

// An icub::Error like `error`, its field replaced by `flag`.
Error with_field(const Error& error, const std::string& flag);

// Runs `work`; an error naming one of the fields of `flags` is renamed to its flag.
template <typename Work>
void naming_flags(const std::vector<FlagAlias>& flags, Work&& work) {
  try {
    work();
  } catch (const Error& e) {
    for (const auto& [field, flag] : flags)
      if (e.field() == field) throw with_field(e, flag);
    throw;
  }
}

template <typename Options>
class OptionFlags {
 public:
  // Adds the flags of `fields` (every field of `table` when empty) to `command`, in table
  // order; --help shows the values of `defaults`.
  OptionFlags(CLI::App& command, const OptionTable<Options>& table, const Options& defaults,
              const std::vector<FlagAlias>& aliases = {},
              const std::vector<std::string>& fields = {}) {
    for (const auto& field : table.fields()) {
      if (!fields.empty() && std::find(fields.begin(), fields.end(), field.name) == fields.end())
        continue;
      auto entry = std::make_unique<Entry>();
      entry->field = &field;
      std::string help = field.help;
      std::vector<std::string> names;
      for (const auto& alias : aliases)
        if (alias.field == field.name) names.push_back(alias.flag);
      if (!names.empty()) {
        help += " (also";
        for (const auto& name : names) help.append(" ").append(name);
        help += ")";
      }
      const std::string main = "--" + field.name;
      entry->main = {main, add(command, main, *entry, help)};
      entry->main.option->default_str(field.print(defaults));
      for (const auto& name : names) {
        CLI::Option* alias = add(command, name, *entry, "Same as " + main);
        alias->group("");  // hidden (and so nameless to CLI11): the main flag's help lists it
        entry->aliases.push_back({name, alias});
      }
      entries_.push_back(std::move(entry));
    }
  }
  OptionFlags(const OptionFlags&) = delete;
  OptionFlags& operator=(const OptionFlags&) = delete;

  // The CLI11 option of a field (e.g. to mark it required).
  CLI::Option* option(const std::string& field) const {
    for (const auto& entry : entries_)
      if (entry->field->name == field) return entry->main.option;
    throw Error("no flag for option '" + field + "'");
  }

  // A flag of the command's own (not in the table) that sets `field`, for error messages.
  void add_rename(std::string field, std::string flag) {
    renames_.push_back({std::move(field), std::move(flag)});
  }

  // Sets the field of every flag given on the command line; errors name the flag typed.
  void apply(Options& options) const {
    for (const auto& entry : entries_) {
      const Flag* given = given_flag(*entry);
      if (given == nullptr) continue;
      const std::string text =
          entry->field->is_switch ? (entry->on ? "true" : "false") : entry->text;
      try {
        entry->field->parse(options, text);
      } catch (const Error& e) {
        throw usage_error(e.message(), given->name);
      }
    }
  }

  // Runs `check`; a usage error naming a field of this command is renamed to its flag.
  template <typename Check>
  void checked(Check&& check) const {
    try {
      check();
    } catch (const Error& e) {
      const std::string flag = flag_of(e.field().value_or(""));
      if (flag.empty()) throw;
      throw with_field(e, flag);
    }
  }

  // The flag the user typed for `field` (the main one if none was typed), or "" if this
  // command has no flag for it.
  std::string flag_of(const std::string& field) const {
    for (const auto& entry : entries_) {
      if (entry->field->name != field) continue;
      const Flag* given = given_flag(*entry);
      return given != nullptr ? given->name : entry->main.name;
    }
    for (const auto& [name, flag] : renames_)
      if (name == field) return flag;
    return "";
  }

 private:
  struct Flag {
    std::string name;  // "--dictionary.size", or an alias such as "--dict-size"
    CLI::Option* option = nullptr;
  };
  struct Entry {
    const typename OptionTable<Options>::Field* field = nullptr;
    Flag main;
    std::vector<Flag> aliases;
    std::string text;  // the value given (not a switch)
    bool on = false;   // the value given (a switch)
  };

  static CLI::Option* add(CLI::App& command, const std::string& name, Entry& entry,
                          const std::string& help) {
    if (entry.field->is_switch) return command.add_flag(name, entry.on, help);
    return command.add_option(name, entry.text, help)
        ->type_name(flag_type_name(entry.field->kind))
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // the last value given wins
  }

  // The one spelling of the field given on the command line, or nullptr; two are an error.
  static const Flag* given_flag(const Entry& entry) {
    const Flag* given = entry.main.option->count() > 0 ? &entry.main : nullptr;
    for (const Flag& alias : entry.aliases) {
      if (alias.option->count() == 0) continue;
      if (given != nullptr)
        throw usage_error(
            std::string("give only one of ").append(given->name).append(" and ").append(alias.name),
            alias.name);
      given = &alias;
    }
    return given;
  }

  std::vector<std::unique_ptr<Entry>> entries_;
  std::vector<std::pair<std::string, std::string>> renames_;
};

}  // namespace icub::cli
