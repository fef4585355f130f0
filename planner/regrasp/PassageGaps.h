#pragma once

#include <vector>

#include "collision/FootprintIndex.h"
#include "geometry/Pose2.h"

namespace pivot {

/// The narrow places between obstacles, read from their footprints: wherever two footprint
/// edges (of two obstacles, or of one non-convex one) come closer than `widest` but stay wider
/// than `narrowest`, with free floor between them, the middle of that span is a passage
/// candidate, headed across the span (along the passage). Candidates nearer than `narrowest`
/// to a narrower one are the same place and are dropped. Narrowest spans first; the result
/// depends only on the edges, not on how the obstacles were written.
std::vector<Pose2> passageGaps(const FootprintIndex& index, double narrowest, double widest);

}  // namespace pivot
