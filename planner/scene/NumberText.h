#pragma once

#include <charconv>
#include <string>
#include <string_view>

namespace pivot {

/// Appends `x` in fixed point with `digits` decimals and no trailing zeros ("-0" as "0"): short,
/// exact to the digits asked for, and the same text on every run.
inline void appendNumber(std::string& out, double x, int digits) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, digits);
  std::string_view s(buf, static_cast<std::size_t>(r.ptr - buf));
  if (s.find('.') != std::string_view::npos) {
    while (s.back() == '0') s.remove_suffix(1);
    if (s.back() == '.') s.remove_suffix(1);
  }
  if (s == "-0") s = "0";
  out += s;
}

}  // namespace pivot
