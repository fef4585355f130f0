#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "scene/JsonReader.h"
#include "trace/Trace.h"

namespace pivot {

inline constexpr const char* kTraceFormat = "pivot-trace/1";

/// What a trace file says about the run that made it, ahead of its events.
struct TraceHeader {
  std::string scene;            ///< the scene's name
  std::uint64_t seed = 1;       ///< the planner's seed
  int grasps = 0;               ///< grasp roadmaps "grasp 0" .. "grasp <grasps - 1>"
  double turning_radius = 0.5;  ///< Reeds-Shepp radius of the supporting edge, m
};

/// A loaded trace file.
struct TraceFile {
  TraceHeader header;
  std::vector<TraceEvent> events;
};

/// One event as a compact JSON object holding only the fields of its type.
Json traceEventToJson(const TraceEvent& event);

/// The trace as JSON text: header fields one per line, then one event per line. Numbers print
/// as shortest round-trip doubles, so the same events give the same text byte for byte.
std::string traceToText(const std::vector<TraceEvent>& events, const TraceHeader& header);
std::string traceToText(const Trace& trace, const TraceHeader& header);

/// Saves atomically; throws InputError when it cannot.
void saveTrace(const std::vector<TraceEvent>& events, const TraceHeader& header,
               const std::filesystem::path& file);
void saveTrace(const Trace& trace, const TraceHeader& header, const std::filesystem::path& file);

/// Reads a pivot-trace/1 file. Throws InputError naming the file, the JSON path and the problem,
/// also when the events are not self-consistent (a node whose id is not the next one of its
/// roadmap, an edge to a node that does not exist yet), so replay can trust what it gets.
TraceFile loadTrace(const std::filesystem::path& file);
TraceFile parseTrace(const Json& doc, const std::string& file);

}  // namespace pivot
