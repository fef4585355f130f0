// libFuzzer target for the pivot-motion/1 reader. Any text either reads as a motion or is
// refused with an InputError; a motion that was read also saves. Anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "motion/MotionJson.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const pivot::Motion motion =
        pivot::parseMotion(pivot::parseJsonText(text, "motion.json"), "motion.json");
    (void)pivot::motionToText(motion);
  } catch (const pivot::InputError&) {
    // bad input, refused with a message: the expected outcome
  }
  return 0;
}
