// libFuzzer target for the pivot-plan/1 reader. Any text either reads as a plan or is refused
// with an InputError; a plan that was read also saves. Anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "plan/PlanJson.h"
#include "scene/JsonReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const pivot::Plan plan = pivot::parsePlan(pivot::parseJsonText(text, "plan.json"), "plan.json");
    (void)pivot::planToText(plan);
  } catch (const pivot::InputError&) {
    // bad input, refused with a message: the expected outcome
  }
  return 0;
}
