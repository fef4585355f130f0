// libFuzzer target for the GUI's pivot-gui-script/1 reader. loadScript reads a file, so each
// input is written to a file of this process first. Any text either reads as a script or is
// refused with an InputError. Anything else is a finding.
#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "gui/GuiScript.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // One file per process, so parallel fuzzing jobs do not read each other's inputs.
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("pivot-fuzz-gui-script-" + std::to_string(static_cast<long>(::getpid())) + ".json");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)pivot::app::loadScript(file);
  } catch (const pivot::InputError&) {
    // bad input, refused with a message: the expected outcome
  }
  return 0;
}
