#include "scene/JsonReader.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

#include "scene/InputLimits.h"

namespace pivot {

namespace {

// nlohmann reports the byte where parsing stopped; people want line and column.
std::string lineColumn(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  const std::size_t end = std::min(byte > 0 ? byte - 1 : 0, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

// Drops nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 2: " prefix.
std::string plainMessage(const std::string& what) {
  std::string m = what;
  if (auto p = m.find("] "); p != std::string::npos) m = m.substr(p + 2);
  if (auto p = m.find(": "); p != std::string::npos && m.rfind("parse error", 0) == 0)
    m = m.substr(p + 2);
  return m;
}

const char* typeName(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::object:
      return "an object";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::boolean:
      return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return "a number";
    default:
      return "a value";
  }
}

}  // namespace

Json parseJsonText(const std::string& text, const std::string& file) {
  // nlohmann's copies, comparisons and dumps recurse once per level: a deep enough document
  // would overflow the stack after parsing, so depth is checked on the text before it.
  int depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limits::kJsonDepth)
        throw InputError(file + ":" + lineColumn(text, i + 1) + ": nested deeper than " +
                         std::to_string(limits::kJsonDepth) + " arrays and objects");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw InputError(file + ":" + lineColumn(text, e.byte) +
                     ": malformed JSON: " + plainMessage(e.what()));
  } catch (const Json::exception& e) {
    throw InputError(file + ": malformed JSON: " + plainMessage(e.what()) +
                     " (numbers must be finite)");
  }
}

Json parseJsonFile(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError(file.string() + ": is a directory, expected a JSON file");
  if (const std::uintmax_t size = std::filesystem::file_size(file, ec);
      !ec && size > limits::kJsonFileBytes)
    throw InputError(file.string() + ": " + std::to_string(size >> 20) + " MiB, more than the " +
                     std::to_string(limits::kJsonFileBytes >> 20) + " MiB a JSON file may have");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(file.string() + ": cannot read file");
  return parseJsonText(text.str(), file.string());
}

Json poseJson(const Pose2& p) {
  return Json::array({p.x, p.y, p.yaw});
}

Pose2 readPose(const JsonReader& r) {
  r.expectArray(3);
  using limits::kAngle, limits::kCoordinate;
  return {r.at(0).inRange(-kCoordinate, kCoordinate), r.at(1).inRange(-kCoordinate, kCoordinate),
          r.at(2).inRange(-kAngle, kAngle)};
}

std::string dumpJson(const Json& value, int indent) {
  return value.dump(indent, ' ', false, Json::error_handler_t::replace);
}

std::string describeJson(const Json& value) {
  constexpr std::size_t kShown = 40;
  // Never the whole value: a message names a few characters of it, however big it is.
  std::string s;
  if (value.is_string()) {
    const auto& text = value.get_ref<const Json::string_t&>();
    s = dumpJson(Json(text.substr(0, kShown)));
  } else if (value.is_array() || value.is_object()) {
    s = value.is_array() ? "[" : "{";
    for (auto it = value.begin(); it != value.end() && s.size() < kShown; ++it) {
      if (it != value.begin()) s += ",";
      if (value.is_object()) s += dumpJson(Json(it.key().substr(0, kShown))) + ":";
      s += it->is_primitive() ? describeJson(*it) : (it->is_array() ? "[...]" : "{...}");
    }
    s += value.is_array() ? "]" : "}";
  } else {
    s = dumpJson(value);
  }
  if (s.size() > kShown) s = s.substr(0, kShown - 3) + "...";
  return s;
}

JsonReader::JsonReader(const Json& value, std::string file, std::string path)
    : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

void JsonReader::fail(const std::string& what) const {
  throw InputError(file_ + ": " + (path_.empty() ? std::string("(top level)") : path_) + ": " +
                   what);
}

void JsonReader::expectObject() const {
  if (!value_->is_object()) fail(std::string("expected an object, got ") + typeName(*value_));
}

std::size_t JsonReader::expectArray(std::optional<std::size_t> size) const {
  if (!value_->is_array()) fail(std::string("expected an array, got ") + typeName(*value_));
  if (size && value_->size() != *size)
    fail("expected an array of " + std::to_string(*size) + " numbers, got " +
         std::to_string(value_->size()) + " elements");
  return value_->size();
}

bool JsonReader::has(const std::string& key) const {
  return value_->is_object() && value_->contains(key) && !(*value_)[key].is_null();
}

JsonReader JsonReader::at(const std::string& key) const {
  expectObject();
  const std::string child = path_.empty() ? key : path_ + "." + key;
  auto it = value_->find(key);
  if (it == value_->end() || it->is_null())
    throw InputError(file_ + ": " + child + ": missing required field");
  return JsonReader(*it, file_, child);
}

std::optional<JsonReader> JsonReader::find(const std::string& key) const {
  expectObject();
  auto it = value_->find(key);
  if (it == value_->end() || it->is_null()) return std::nullopt;
  return JsonReader(*it, file_, path_.empty() ? key : path_ + "." + key);
}

JsonReader JsonReader::at(std::size_t index) const {
  expectArray();
  if (index >= value_->size()) fail("index " + std::to_string(index) + " out of range");
  return JsonReader((*value_)[index], file_, path_ + "[" + std::to_string(index) + "]");
}

double JsonReader::number() const {
  if (!value_->is_number()) fail(std::string("expected a number, got ") + typeName(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("must be a finite number, got " + describeJson(*value_));
  return v;
}

double JsonReader::positive() const {
  const double v = number();
  if (!(v > 0.0)) fail("must be > 0, got " + describeJson(*value_));
  return v;
}

double JsonReader::inRange(double lo, double hi) const {
  const double v = number();
  if (!(v >= lo && v <= hi))
    fail("must be in [" + describeJson(lo) + ", " + describeJson(hi) + "], got " +
         describeJson(*value_));
  return v;
}

std::size_t JsonReader::expectArrayOfAtMost(std::size_t most, const std::string& what) const {
  const std::size_t n = expectArray();
  if (n > most)
    fail(std::to_string(n) + " " + what + ", more than the " + std::to_string(most) + " allowed");
  return n;
}

double JsonReader::nonNegative() const {
  const double v = number();
  if (v < 0.0) fail("must be >= 0, got " + describeJson(*value_));
  return v;
}

std::int64_t JsonReader::integer() const {
  if (!value_->is_number_integer())
    fail(std::string("expected an integer, got ") + describeJson(*value_));
  return value_->get<std::int64_t>();
}

std::uint64_t JsonReader::unsignedInteger() const {
  if (!value_->is_number_integer() ||
      (value_->is_number_integer() && !value_->is_number_unsigned() &&
       value_->get<std::int64_t>() < 0))
    fail(std::string("expected an integer >= 0, got ") + describeJson(*value_));
  return value_->get<std::uint64_t>();
}

bool JsonReader::boolean() const {
  if (!value_->is_boolean()) fail(std::string("expected true or false, got ") + typeName(*value_));
  return value_->get<bool>();
}

std::string JsonReader::string() const {
  if (!value_->is_string()) fail(std::string("expected a string, got ") + typeName(*value_));
  const auto& text = value_->get_ref<const Json::string_t&>();
  if (text.size() > limits::kStringBytes)
    fail("a string of " + std::to_string(text.size()) + " bytes, more than the " +
         std::to_string(limits::kStringBytes) + " allowed");
  return text;
}

}  // namespace pivot
