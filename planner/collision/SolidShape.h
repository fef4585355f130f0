#pragma once

// FCL's side of Solid, for the collision files only: FCL stays out of the public headers.

#include <fcl/fcl.h>

#include <memory>

#include "collision/Solid.h"

namespace pivot {

std::shared_ptr<fcl::CollisionGeometryd> solidGeometry(const Solid& s);

}  // namespace pivot
