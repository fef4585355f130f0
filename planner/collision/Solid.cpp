#include "collision/Solid.h"

#include <fcl/fcl.h>

#include <cmath>
#include <memory>

#include "collision/SolidShape.h"

namespace pivot {

std::shared_ptr<fcl::CollisionGeometryd> solidGeometry(const Solid& s) {
  switch (s.shape) {
    case Solid::Shape::Box:
      return std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
    case Solid::Shape::Cylinder:
      return std::make_shared<fcl::Cylinderd>(s.size.x(), s.size.y());
    case Solid::Shape::Sphere:
      return std::make_shared<fcl::Sphered>(s.size.x());
  }
  return nullptr;
}

double boundingRadius(const Solid& s) {
  switch (s.shape) {
    case Solid::Shape::Box:
      return s.size.norm() / 2.0;
    case Solid::Shape::Cylinder:
      return std::hypot(s.size.x(), s.size.y() / 2.0);
    case Solid::Shape::Sphere:
      return s.size.x();
  }
  return 0.0;
}

bool solidsTouch(const Solid& a, const Solid& b) {
  // Most pairs are far apart: their bounding spheres say so without FCL.
  const double reach = boundingRadius(a) + boundingRadius(b);
  if ((a.pose.translation() - b.pose.translation()).squaredNorm() > reach * reach) return false;
  const fcl::CollisionObjectd oa(solidGeometry(a), a.pose);
  const fcl::CollisionObjectd ob(solidGeometry(b), b.pose);
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&oa, &ob, request, result);
  return result.isCollision();
}

}  // namespace pivot
