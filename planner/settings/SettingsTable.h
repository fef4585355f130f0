#pragma once

#include <algorithm>
#include <span>
#include <string>
#include <variant>

#include "scene/JsonReader.h"
#include "scene/Scene.h"

namespace pivot {

/// A number as the shortest text that reads back as it: "0.6", "200", "1e+09".
std::string formatNumber(double v);

/// One number of a settings struct S, declared once: its name (the JSON key; `--name-with-dashes`
/// on the command line), its unit, what it does, the range it accepts and where it lives in S.
/// A stage lists its settings in a table; the CLI options, the GUI's widgets, the scene's keys
/// and the settings section of docs/planner.md follow from it (a test holds the docs to it).
template <class S>
struct Setting {
  const char* name;
  const char* unit;  ///< "m", "s", or "" for a count
  const char* doc;
  double min, max;
  std::variant<int& (*)(S&), double& (*)(S&)> field;

  bool isInteger() const { return field.index() == 0; }
  double get(const S& s) const {
    S& m = const_cast<S&>(s);  // the accessors only read here
    return std::visit([&](auto f) { return static_cast<double>(f(m)); }, field);
  }
  /// Sets the value; false when it is outside [min, max] or not an integer where one is needed.
  bool set(S& s, double v) const {
    if (!(v >= min && v <= max)) return false;
    if (isInteger()) {
      if (v != static_cast<double>(static_cast<long long>(v))) return false;
      std::get<0>(field)(s) = static_cast<int>(v);
    } else {
      std::get<1>(field)(s) = v;
    }
    return true;
  }
  /// Its command-line option: "--visibility-stop" for "visibility_stop".
  std::string option() const {
    std::string o = "--";
    o += name;
    std::replace(o.begin(), o.end(), '_', '-');
    return o;
  }
  /// "[1, 1e+09]", "[0, 10] m": what `set` accepts, for messages and help.
  std::string range() const {
    std::string r = "[";  // appended, not added: GCC 12 warns falsely on "[" + std::string
    r += formatNumber(min);
    r += ", ";
    r += formatNumber(max);
    r += "]";
    if (*unit) (r += " ") += unit;
    return r;
  }
};

/// A setting's value as docs and help show it: "200", "0.6 m".
template <class S>
std::string settingText(const Setting<S>& setting, const S& s) {
  const std::string v = formatNumber(setting.get(s));
  return *setting.unit ? v + " " + setting.unit : v;
}

/// Sets the members of `section` (a JSON object) that the table names; other members are left
/// for their own readers. Throws InputError "file: planner.visibility_stop: must be an integer
/// in [1, 1e+09], got 0".
template <class S>
void readSettings(std::span<const Setting<S>> table, const JsonReader& section, S& s) {
  if (!section.value().is_object()) return;
  for (const Setting<S>& setting : table) {
    const auto value = section.find(setting.name);
    if (!value) continue;
    if (!setting.set(s, value->number()))
      value->fail(std::string("must be ") + (setting.isInteger() ? "an integer " : "") + "in " +
                  setting.range() + ", got " + describeJson(value->value()));
  }
}

/// Sets the settings the scene's section `key` ("planner", "motion", "physics") writes; the
/// scene keeps the sections it does not read itself in `extra`.
template <class S>
void readSceneSettings(std::span<const Setting<S>> table, const Scene& scene, const char* key,
                       S& s) {
  if (scene.extra.contains(key))
    readSettings(table, JsonReader(scene.extra.at(key), scene.source.string(), key), s);
}

}  // namespace pivot
