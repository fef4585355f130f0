#pragma once

#include <filesystem>
#include <string>

#include "motion/Motion.h"
#include "scene/JsonReader.h"

namespace pivot {

inline constexpr const char* kMotionFormat = "pivot-motion/1";

/// The motion as pivot-motion/1 text: header fields one per line, then one frame and one event
/// per line. Positions, angles and joints are written to 1e-6 (m, rad, quaternion components),
/// the CoM to 1e-9 m, since the cart-table ZMP takes its second differences.
std::string motionToText(const Motion& motion);
/// Saves atomically; throws InputError when it cannot.
void saveMotion(const Motion& motion, const std::filesystem::path& file);

/// Reads a pivot-motion/1 file; throws InputError naming the file, JSON path and problem
/// (an unknown format among them).
Motion loadMotion(const std::filesystem::path& file);
/// Reads a parsed pivot-motion/1 document; errors name `file`.
Motion parseMotion(const Json& doc, const std::string& file);

}  // namespace pivot
