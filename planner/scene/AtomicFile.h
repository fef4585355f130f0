#pragma once

#include <filesystem>
#include <string_view>

namespace pivot {

/// Writes `bytes` to `file` so that no reader ever sees half of it and nothing is left behind:
/// - a regular file (or a new one) is replaced atomically: the data goes into an unnamed file
///   in the same folder (O_TMPFILE), which gets a name only once complete and is renamed over
///   the target at once, so a crash or a signal while writing leaves the old file and no
///   temporary one;
/// - a symbolic link is followed: its target is written, the link stays;
/// - a character device or a FIFO (/dev/null, a pipe) is written into, as a shell would;
/// - a directory, or anything else, is refused.
/// Throws InputError naming the file and the reason.
void writeFileAtomically(const std::filesystem::path& file, std::string_view bytes);

/// Throws InputError when writeFileAtomically(file, ...) would certainly fail (a directory, a
/// missing or read-only folder), so a command can refuse before long work rather than after.
void checkWritable(const std::filesystem::path& file);

}  // namespace pivot
