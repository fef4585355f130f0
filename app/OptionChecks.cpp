#include "OptionChecks.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

namespace pivot::app {
namespace {

// The value as the user typed it, cut short: a message names it, it need not reprint it.
std::string shown(const std::string& text) {
  return text.size() <= 24 ? "'" + text + "'" : "'" + text.substr(0, 21) + "...'";
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// A finite number that `accept` takes, described as `range` in the help and in the message.
CLI::Validator finiteNumber(const std::function<bool(double)>& accept, const std::string& range) {
  return CLI::Validator(
      [accept, range](std::string& text) -> std::string {
        const char* begin = text.c_str();
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(begin, &end);
        if (end == begin || *end != '\0') return "expected a number, got " + shown(text);
        if (!std::isfinite(v) || errno == ERANGE || !accept(v))
          return "must be a number in " + range + ", got " + shown(text);
        return {};
      },
      "NUMBER in " + range);
}

}  // namespace

CLI::Validator numberIn(double lo, double hi) {
  return finiteNumber([lo, hi](double v) { return v >= lo && v <= hi; },
                      "[" + number(lo) + ", " + number(hi) + "]");
}

CLI::Validator positiveUpTo(double most) {
  return finiteNumber([most](double v) { return v > 0.0 && v <= most; },
                      "(0, " + number(most) + "]");
}

CLI::Validator integerIn(long long lo, unsigned long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        const bool negative = !text.empty() && text[0] == '-';
        const std::string digits = negative ? text.substr(1) : text;
        if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
          return "expected a whole number, got " + shown(text);
        errno = 0;
        const unsigned long long magnitude = std::strtoull(digits.c_str(), nullptr, 10);
        // -m is below lo when m > -lo, written as m - 1 > -(lo + 1) so that no value overflows;
        // "-0" is 0.
        const bool belowZero = negative && magnitude != 0;
        const bool outside =
            belowZero ? lo >= 0 || magnitude - 1 > static_cast<unsigned long long>(-(lo + 1))
                      : errno == ERANGE || magnitude > hi ||
                            (lo > 0 && magnitude < static_cast<unsigned long long>(lo));
        if (outside) return "must be a whole number in " + range + ", got " + shown(text);
        return {};
      },
      "INT in " + range);
}

}  // namespace pivot::app
