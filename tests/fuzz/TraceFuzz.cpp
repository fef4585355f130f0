// libFuzzer target for the pivot-trace/1 reader. Any text either reads as a trace or is refused
// with an InputError. A trace that was read replays (the reader promises replay consistent
// events) and saves. Nothing is rendered. Anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/JsonReader.h"
#include "trace/TraceJson.h"
#include "trace/TraceReplay.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const pivot::TraceFile trace =
        pivot::parseTrace(pivot::parseJsonText(text, "trace.json"), "trace.json");
    (void)pivot::replay(trace.events, trace.events.size(), trace.header.grasps);
    (void)pivot::traceToText(trace.events, trace.header);
  } catch (const pivot::InputError&) {
    // bad input, refused with a message: the expected outcome
  }
  return 0;
}
