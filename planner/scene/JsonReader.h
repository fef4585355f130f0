#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "error/InputError.h"
#include "geometry/Pose2.h"

namespace pivot {

/// JSON documents keep their key order, so a file saved again reads like the one loaded.
using Json = nlohmann::ordered_json;

/// Parses JSON text; malformed text throws InputError with "file:line:column: ...".
Json parseJsonText(const std::string& text, const std::string& file);
/// Reads and parses a file; unreadable files throw InputError.
Json parseJsonFile(const std::filesystem::path& file);

/// A view of one value in a JSON document that knows where it is (file and JSON path), so every
/// error it raises reads like "scenes/x.json: obstacles[2].box.size[0]: must be > 0, got -1".
class JsonReader {
 public:
  JsonReader(const Json& value, std::string file, std::string path = {});

  const Json& value() const { return *value_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

  bool has(const std::string& key) const;
  /// A required member of an object.
  JsonReader at(const std::string& key) const;
  /// An optional member of an object; null counts as absent.
  std::optional<JsonReader> find(const std::string& key) const;
  /// An element of an array.
  JsonReader at(std::size_t index) const;

  void expectObject() const;
  /// Expects an array; with `size` set, of exactly that many elements.
  std::size_t expectArray(std::optional<std::size_t> size = std::nullopt) const;
  /// Expects an array of at most `most` elements (`what` names them in the message).
  std::size_t expectArrayOfAtMost(std::size_t most, const std::string& what) const;

  double number() const;    ///< a finite number
  double positive() const;  ///< a finite number > 0
  double nonNegative() const;
  double inRange(double lo, double hi) const;  ///< a finite number in [lo, hi]
  std::int64_t integer() const;
  std::uint64_t unsignedInteger() const;
  bool boolean() const;
  std::string string() const;

  /// Throws InputError "file: path: what".
  [[noreturn]] void fail(const std::string& what) const;

 private:
  const Json* value_;
  std::string file_;
  std::string path_;
};

/// A pose written as [x, y, yaw].
Json poseJson(const Pose2& p);
/// Reads [x, y, yaw] with located errors.
Pose2 readPose(const JsonReader& r);

/// A JSON value shown briefly in an error message: at most 40 characters, whatever its size.
std::string describeJson(const Json& value);
/// JSON text of `value` (indented by `indent` spaces, or on one line when -1); bytes that are
/// not UTF-8 (a file name, say) come out as U+FFFD instead of failing the write.
std::string dumpJson(const Json& value, int indent = -1);

}  // namespace pivot
