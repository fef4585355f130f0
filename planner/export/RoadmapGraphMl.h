#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "trace/Trace.h"
#include "trace/TraceJson.h"

namespace pivot {

/// The roadmaps a trace built, after its first `count` events (all of them when count exceeds
/// their number), as one undirected GraphML graph that networkx, Gephi and yEd read. A node is
/// "<roadmap>/<index>" ("object/12", "grasp2/5", "regrasp/3", "walk/7") with its roadmap, grasp,
/// index, kind, pose and the event that added it; an edge carries its roadmap, grasp, steering
/// word, length and event, and the grasps a regrasp link joins (word "regrasp", the walk's length;
/// -1 on other edges). docs/formats.md has the keys. The events must be consistent (as parseTrace
/// checks them).
std::string roadmapGraphMl(const TraceHeader& header, const std::vector<TraceEvent>& events,
                           std::size_t count);

}  // namespace pivot
