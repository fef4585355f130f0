#include "OrbitCamera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace pivot::render {
namespace {

double aspect(Size s) {
  return static_cast<double>(std::max(s.width, 1)) / std::max(s.height, 1);
}

}  // namespace

OrbitCamera OrbitCamera::frame(const Bounds& bounds, Size viewport, double height) {
  OrbitCamera c;
  c.viewport = viewport;
  c.target = {(bounds.xmin + bounds.xmax) / 2.0, (bounds.ymin + bounds.ymax) / 2.0, 0.0};
  c.azimuth = -std::numbers::pi / 2.0 - 0.35;  // from the south, a little west
  c.elevation = 0.75;
  // The nearest distance at which the floor's corners, and points `height` above them, all
  // land inside the picture with a small margin: bisection, as the fit only improves with it.
  const double w = bounds.xmax - bounds.xmin, h = bounds.ymax - bounds.ymin;
  auto fits = [&](double d) {
    c.distance = d;
    const Eigen::Matrix4f m = c.view().worldToClip;
    for (double x : {bounds.xmin, bounds.xmax})
      for (double y : {bounds.ymin, bounds.ymax})
        for (double z : {0.0, height}) {
          const Eigen::Vector4f p =
              m * Eigen::Vector4f(static_cast<float>(x), static_cast<float>(y),
                                  static_cast<float>(z), 1.0f);
          if (p.w() <= 0.0f || std::abs(p.x() / p.w()) > 0.94f || std::abs(p.y() / p.w()) > 0.94f)
            return false;
        }
    return true;
  };
  double lo = 0.1, hi = 10.0 * (std::sqrt(w * w + h * h + height * height) + 1.0);
  for (int i = 0; i < 50; ++i) {
    const double mid = (lo + hi) / 2.0;
    (fits(mid) ? hi : lo) = mid;
  }
  c.distance = hi;
  return c;
}

Eigen::Vector3d OrbitCamera::eye() const {
  const double ce = std::cos(elevation);
  return target + distance * Eigen::Vector3d(ce * std::cos(azimuth), ce * std::sin(azimuth),
                                             std::sin(elevation));
}

CameraView OrbitCamera::view() const {
  const Eigen::Vector3d e = eye();
  const Eigen::Vector3d f = (target - e).normalized();
  Eigen::Vector3d up(0, 0, 1);
  if (std::abs(f.dot(up)) > 0.999) up = {0, 1, 0};  // looking straight down
  const Eigen::Vector3d s = f.cross(up).normalized(), u = s.cross(f);
  Eigen::Matrix4d lookAt = Eigen::Matrix4d::Identity();
  lookAt.block<1, 3>(0, 0) = s.transpose();
  lookAt.block<1, 3>(1, 0) = u.transpose();
  lookAt.block<1, 3>(2, 0) = -f.transpose();
  lookAt(0, 3) = -s.dot(e);
  lookAt(1, 3) = -u.dot(e);
  lookAt(2, 3) = f.dot(e);

  const double zNear = std::max(0.01, distance * 0.02), zFar = distance * 4.0 + 10.0;
  const double t = 1.0 / std::tan(fovY / 2.0);
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = t / aspect(viewport);
  projection(1, 1) = t;
  projection(2, 2) = (zFar + zNear) / (zNear - zFar);
  projection(2, 3) = 2.0 * zFar * zNear / (zNear - zFar);
  projection(3, 2) = -1.0;

  CameraView v;
  v.viewport = viewport;
  v.topDown = false;
  v.worldToClip = (projection * lookAt).cast<float>();
  v.metersPerPixel = 2.0 * distance * std::tan(fovY / 2.0) / std::max(viewport.height, 1);
  return v;
}

void OrbitCamera::ray(double px, double py, Eigen::Vector3d& origin,
                      Eigen::Vector3d& direction) const {
  const Eigen::Vector3d e = eye();
  const Eigen::Vector3d f = (target - e).normalized();
  Eigen::Vector3d up(0, 0, 1);
  if (std::abs(f.dot(up)) > 0.999) up = {0, 1, 0};
  const Eigen::Vector3d s = f.cross(up).normalized(), u = s.cross(f);
  const double t = std::tan(fovY / 2.0);
  const double nx = (2.0 * px / std::max(viewport.width, 1) - 1.0) * t * aspect(viewport);
  const double ny = (1.0 - 2.0 * py / std::max(viewport.height, 1)) * t;
  origin = e;
  direction = (f + nx * s + ny * u).normalized();
}

}  // namespace pivot::render
