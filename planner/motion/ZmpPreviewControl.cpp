#include "motion/ZmpPreviewControl.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace pivot {

CartTable cartTable(const ZmpPreviewSettings& s) {
  const double t = s.period;
  CartTable m;
  m.a << 1.0, t, t * t / 2.0, 0.0, 1.0, t, 0.0, 0.0, 1.0;
  m.b << t * t * t / 6.0, t * t / 2.0, t;
  m.c << 1.0, 0.0, -s.com_height / s.gravity;
  return m;
}

Eigen::MatrixXd solveDare(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                          const Eigen::MatrixXd& q, const Eigen::MatrixXd& r, int* iterations) {
  // SDA: A_k -> 0 while H_k -> P quadratically, where plain iteration of the Riccati map needs
  // thousands of steps at 200 Hz because the closed loop's poles are close to 1.
  const Eigen::Index n = a.rows();
  const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd ak = a;
  Eigen::MatrixXd gk = b * r.ldlt().solve(b.transpose());
  Eigen::MatrixXd hk = q;
  int k = 0;
  for (; k < 100; ++k) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> w(id + gk * hk);
    const Eigen::MatrixXd wa = w.solve(ak);
    const Eigen::MatrixXd wg = w.solve(gk);
    const Eigen::MatrixXd hNext = hk + ak.transpose() * hk * wa;
    gk = gk + ak * wg * ak.transpose();
    ak = ak * wa;
    const double change = (hNext - hk).norm();
    hk = (hNext + hNext.transpose()) / 2.0;
    if (change <= 1e-13 * std::max(1.0, hk.norm())) break;
  }
  if (iterations) *iterations = k + 1;
  return hk;
}

ZmpPreviewController::ZmpPreviewController(const ZmpPreviewSettings& settings)
    : settings_(settings), model_(cartTable(settings)) {
  // The augmented system of Katayama et al.: state (sum of ZMP errors, x); its first column is
  // the integrator, the others F = (C A; A).
  Eigen::Matrix4d at = Eigen::Matrix4d::Zero();
  at(0, 0) = 1.0;
  at.block<1, 3>(0, 1) = model_.c * model_.a;
  at.block<3, 3>(1, 1) = model_.a;
  Eigen::Vector4d bt;
  bt(0) = model_.c * model_.b;
  bt.tail<3>() = model_.b;
  Eigen::Matrix4d qt = Eigen::Matrix4d::Zero();
  qt(0, 0) = settings.q_error;
  const Eigen::Matrix<double, 1, 1> r(settings.r_input);
  const Eigen::Matrix4d p = solveDare(at, bt, qt, r);
  gains_.riccati = p;

  const double denom = settings.r_input + bt.dot(p * bt);
  const Eigen::RowVector4d k = (bt.transpose() * p * at) / denom;
  gains_.gi = k(0);
  gains_.gx = k.tail<3>();
  const Eigen::Matrix4d ac = at - bt * k;
  const Eigen::Vector4d it(1.0, 0.0, 0.0, 0.0);
  const int n = std::max(1, static_cast<int>(std::lround(settings.preview_time / settings.period)));
  gains_.gp.resize(static_cast<std::size_t>(n));
  gains_.gp[0] = -gains_.gi;
  Eigen::Vector4d x = -ac.transpose() * p * it;
  for (int j = 1; j < n; ++j) {
    gains_.gp[static_cast<std::size_t>(j)] = bt.dot(x) / denom;
    x = ac.transpose() * x;
  }
}

ZmpTrack ZmpPreviewController::track(const std::vector<Eigen::Vector2d>& zmpReference,
                                     const Eigen::Vector2d& initialCom) const {
  return trackWithHeights({this}, {0}, zmpReference, initialCom);
}

ZmpTrack trackWithHeights(const std::vector<const ZmpPreviewController*>& controllers,
                          const std::vector<int>& which,
                          const std::vector<Eigen::Vector2d>& zmpReference,
                          const Eigen::Vector2d& initialCom,
                          const std::function<bool(double done)>& keepGoing) {
  ZmpTrack out;
  const std::size_t steps = zmpReference.size();
  if (steps == 0 || controllers.empty() || which.empty()) return out;
  out.com.reserve(steps);
  out.velocity.reserve(steps);
  out.acceleration.reserve(steps);
  out.jerk.reserve(steps);
  out.zmp.reserve(steps);
  // One state per axis: rows (c, c', c''), columns (x, y).
  // Relative to the start (see the header): x and the reference shifted by initialCom.
  const Eigen::RowVector2d origin = initialCom.transpose();
  Eigen::Matrix<double, 3, 2> x = Eigen::Matrix<double, 3, 2>::Zero();
  Eigen::RowVector2d errorSum = Eigen::RowVector2d::Zero();
  auto controllerAt = [&](std::size_t k) -> const ZmpPreviewController& {
    return *controllers[static_cast<std::size_t>(which[std::min(k, which.size() - 1)])];
  };
  auto previewTerm = [&](const ZmpPreviewGains& gains, std::size_t k) {
    Eigen::RowVector2d preview = Eigen::RowVector2d::Zero();
    for (std::size_t j = 1; j <= gains.gp.size(); ++j)
      preview += gains.gp[j - 1] * (zmpReference[std::min(k + j, steps - 1)].transpose() - origin);
    return preview;
  };
  for (std::size_t k = 0; k < steps; ++k) {
    if (keepGoing && k % 4096 == 0 && !keepGoing(static_cast<double>(k) / steps)) return out;
    const ZmpPreviewController& c = controllerAt(k);
    const ZmpPreviewGains& gains = c.gains();
    const Eigen::RowVector2d p = c.model().c * x;
    out.com.emplace_back(x(0, 0) + origin(0), x(0, 1) + origin(1), c.settings().com_height);
    out.velocity.emplace_back(x(1, 0), x(1, 1));
    out.acceleration.emplace_back(x(2, 0), x(2, 1));
    out.zmp.emplace_back(p(0) + origin(0), p(1) + origin(1));
    const Eigen::RowVector2d target = zmpReference[k].transpose() - origin;
    const Eigen::RowVector2d preview = previewTerm(gains, k);
    if (k > 0 && &c != &controllerAt(k - 1)) {
      // Bumpless change: the integral of the error that makes the new law give the jerk the
      // old one would have, so the CoM does not jolt (the integral holds what a law's gains
      // need to stand still away from its origin, which differs from one law to the other).
      const ZmpPreviewController& before = controllerAt(k - 1);
      const ZmpPreviewGains& old = before.gains();
      const Eigen::RowVector2d jerk =
          -old.gi * (errorSum + before.model().c * x - target) - old.gx * x - previewTerm(old, k);
      errorSum = -(jerk + gains.gx * x + preview) / gains.gi;
    } else {
      errorSum += p - target;
    }
    const Eigen::RowVector2d u = -gains.gi * errorSum - gains.gx * x - preview;
    out.jerk.emplace_back(u(0), u(1));
    x = c.model().a * x + c.model().b * u;
  }
  return out;
}

std::vector<Eigen::Vector2d> cartTableZmp(const std::vector<Eigen::Vector3d>& com, double dt,
                                          double gravity) {
  std::vector<Eigen::Vector2d> out;
  const std::size_t n = com.size();
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    Eigen::Vector2d acc = Eigen::Vector2d::Zero();
    if (n >= 3) {
      // Central where possible; the ends use the nearest central stencil.
      const std::size_t m = std::clamp<std::size_t>(k, 1, n - 2);
      acc = (com[m + 1].head<2>() - 2.0 * com[m].head<2>() + com[m - 1].head<2>()) / (dt * dt);
    }
    out.push_back(com[k].head<2>() - com[k].z() / gravity * acc);
  }
  return out;
}

}  // namespace pivot
