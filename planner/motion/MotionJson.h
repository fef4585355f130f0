#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "motion/Motion.h"
#include "robot/RobotModel.h"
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

/// The robot a motion was made for: its `robot` URDF, with its `profile` when it names one
/// (else the profile beside the URDF). `find` looks a name up as the caller does (beside the
/// motion file, the scene, the project). Throws InputError "motion.json: robot: file 'x' not
/// found (looked `where`)", or the model's and the profile's own errors.
RobotModel loadMotionRobot(
    const Motion& motion, const std::string& file, const std::string& where,
    const std::function<std::optional<std::filesystem::path>(const std::string&)>& find);

}  // namespace pivot
