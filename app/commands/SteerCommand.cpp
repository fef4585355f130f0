#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "Command.h"
#include "OptionChecks.h"
#include "SteerLine.h"
#include "scene/InputLimits.h"
#include "steering/ReedsShepp.h"

namespace pivot::app {

void addSteerCommand(CLI::App& app, CommandRun& run) {
  auto radius = std::make_shared<double>(0.5);
  CLI::App* sub = app.add_subcommand("steer",
                                     "Reeds-Shepp shortest paths: reads lines 'x0 y0 yaw0 x1 y1 "
                                     "yaw1' on standard input and prints "
                                     "'length word' for each");
  sub->add_option("--radius", *radius, "turning radius, meters")
      ->capture_default_str()
      ->check(numberIn(limits::kMinTurningRadius, limits::kMaxTurningRadius));
  sub->callback([&run, radius] {
    run = [radius] {
      const ReedsSheppSteering steering(*radius);
      std::string line;
      long number = 0;
      while (std::getline(std::cin, line)) {
        ++number;
        const SteerLine q = parseSteerLine(line);
        if (q.kind == SteerLine::Kind::Blank) continue;
        if (q.kind == SteerLine::Kind::Bad) {
          std::cerr << "stdin:" << number
                    << ": expected six finite numbers 'x0 y0 yaw0 x1 y1 yaw1' (|x|, |y| <= 1e6 m, "
                       "|yaw| <= 1000 rad), got '"
                    << line.substr(0, 80) << (line.size() > 80 ? "...'" : "'") << "\n";
          return static_cast<int>(kBadInput);
        }
        const ReedsSheppWord w = steering.word(q.from, q.to);
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.12g", w.length);
        std::cout << buf << " " << (w.count == 0 ? "-" : w.text()) << "\n";
      }
      return static_cast<int>(kOk);
    };
  });
}

}  // namespace pivot::app
