#pragma once

#include <filesystem>

#include "plan/Plan.h"

namespace pivot {

inline constexpr const char* kPlanFormat = "pivot-plan/1";

/// Reads a pivot-plan/1 file; throws InputError naming the file, JSON path and problem.
Plan loadPlan(const std::filesystem::path& file);
Plan parsePlan(const Json& doc, const std::string& file);

Json planToJson(const Plan& plan);
/// The plan as JSON text laid out one sample per line.
std::string planToText(const Plan& plan);
/// Saves atomically; throws InputError when it cannot.
void savePlan(const Plan& plan, const std::filesystem::path& file);

}  // namespace pivot
