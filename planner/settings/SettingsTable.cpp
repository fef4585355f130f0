#include "settings/SettingsTable.h"

#include <charconv>

namespace pivot {

std::string formatNumber(double v) {
  char buf[32];
  const auto [end, error] = std::to_chars(buf, buf + sizeof buf, v);
  return error == std::errc() ? std::string(buf, end) : std::string("?");
}

}  // namespace pivot
