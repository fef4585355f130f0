#pragma once

#include <cstdlib>
#include <map>
#include <optional>
#include <span>
#include <string>

#include <CLI/CLI.hpp>

#include "settings/SettingsTable.h"

namespace pivot::app {

/// Command-line values of a settings table, by setting name; unset when not given.
using GivenSettings = std::map<std::string, std::optional<double>>;

/// One option per setting of `table` (its doc, default and range in the help), refused out of
/// range or, for a count, when not an integer.
template <class S>
void addSettingOptions(CLI::App& app, std::span<const Setting<S>> table, GivenSettings& given) {
  const S defaults{};
  for (const Setting<S>& setting : table) {
    app.add_option(setting.option(), given[setting.name],
                   std::string(setting.doc) + " (default " + settingText(setting, defaults) +
                       ", in " + setting.range() + ")")
        ->check(CLI::Validator(
            [&setting](std::string& text) -> std::string {
              S scratch{};
              char* end = nullptr;
              const double v = std::strtod(text.c_str(), &end);
              if (end != text.c_str() && *end == '\0' && setting.set(scratch, v)) return "";
              return std::string("expected ") +
                     (setting.isInteger() ? "an integer " : "a number ") + "in " + setting.range() +
                     ", got '" + text.substr(0, 40) + "'";
            },
            ""))
        ->type_name(setting.isInteger() ? "INT" : "NUMBER");
  }
}

/// Sets in `s` the settings given on the command line (checked when parsed).
template <class S>
void applySettingOptions(std::span<const Setting<S>> table, const GivenSettings& given, S& s) {
  for (const Setting<S>& setting : table)
    if (const auto it = given.find(setting.name); it != given.end() && it->second)
      setting.set(s, *it->second);
}

}  // namespace pivot::app
