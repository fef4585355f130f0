// libFuzzer target for `pivot steer`'s input lines. The input is cut into lines as std::getline
// does; each line is blank, bad, or a query whose Reeds-Shepp word is computed and printed into
// a buffer as the command does. Anything that crashes or hangs is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "commands/SteerLine.h"
#include "steering/ReedsShepp.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const pivot::ReedsSheppSteering steering(0.5);  // the command's default radius
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const pivot::app::SteerLine q = pivot::app::parseSteerLine(text.substr(begin, end - begin));
    begin = end + 1;
    if (q.kind != pivot::app::SteerLine::Kind::Query) continue;
    const pivot::ReedsSheppWord w = steering.word(q.from, q.to);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.12g", w.length);
    (void)(w.count == 0 ? std::string("-") : w.text());
  }
  return 0;
}
