#pragma once

#include <string>

namespace pivot::render {

/// The outcome of a rendering step: the library never prints or exits, it says what went wrong.
struct Status {
  enum class Code {
    Ok,
    NoDisplay,  ///< no EGL display or GL context could be opened: nothing can be drawn here
    Failed,     ///< anything else (bad mesh, framebuffer, file)
  };
  Code code = Code::Ok;
  std::string message;

  bool ok() const { return code == Code::Ok; }
  static Status success() { return {}; }
  static Status noDisplay(std::string why) { return {Code::NoDisplay, std::move(why)}; }
  static Status failed(std::string why) { return {Code::Failed, std::move(why)}; }
};

}  // namespace pivot::render
