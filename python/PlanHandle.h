#pragma once

#include <memory>

#include "plan/Plan.h"
#include "trace/TraceJson.h"

namespace pivot::python {

/// A plan with the trace of the run that made it (none for a plan read from a file).
struct PlanHandle {
  Plan plan;
  std::shared_ptr<TraceFile> trace;
};

}  // namespace pivot::python
