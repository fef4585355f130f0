// ZMP preview control (Kajita et al. 2003): the Riccati solution, the gains' shape, a step of
// the reference seen ahead of time, footstep tracking, and the cart-table ZMP of the CoM.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "motion/ZmpPreviewControl.h"

namespace pivot {
namespace {

constexpr double kT = 0.005;

// Reference that is `before` until time `at`, then `after`, for `duration` seconds.
std::vector<Eigen::Vector2d> stepReference(double at, double duration, Eigen::Vector2d before,
                                           Eigen::Vector2d after) {
  std::vector<Eigen::Vector2d> ref;
  for (int k = 0; k < static_cast<int>(std::lround(duration / kT)); ++k)
    ref.push_back(k * kT < at ? before : after);
  return ref;
}

// Footsteps: 0.8 s per step, 0.2 m forward and +-0.095 m sideways (HRP-2's feet), standing
// still for one step before and two after.
constexpr double kStepTime = 0.8;
std::vector<Eigen::Vector2d> footsteps(int steps) {
  std::vector<Eigen::Vector2d> ref;
  for (int k = 0; k < static_cast<int>(std::lround((steps + 3) * kStepTime / kT)); ++k) {
    const int i = static_cast<int>(k * kT / kStepTime);
    const double x = i < 1 ? 0.0 : std::min(i - 1, steps) * 0.2;
    const double y = (i < 1 || i > steps) ? 0.0 : (i % 2 ? 0.095 : -0.095);
    ref.emplace_back(x, y);
  }
  return ref;
}

TEST(ZmpPreviewControl, RiccatiSolutionSatisfiesTheEquationAndMatchesPlainIteration) {
  const ZmpPreviewSettings s;
  const CartTable m = cartTable(s);
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  a(0, 0) = 1.0;
  a.block<1, 3>(0, 1) = m.c * m.a;
  a.block<3, 3>(1, 1) = m.a;
  Eigen::Vector4d b;
  b(0) = m.c * m.b;
  b.tail<3>() = m.b;
  Eigen::Matrix4d q = Eigen::Matrix4d::Zero();
  q(0, 0) = s.q_error;
  const Eigen::Matrix<double, 1, 1> r(s.r_input);
  auto riccati = [&](const Eigen::Matrix4d& p) -> Eigen::Matrix4d {
    const double d = s.r_input + b.dot(p * b);
    return a.transpose() * p * a - (a.transpose() * p * b) * (b.transpose() * p * a) / d + q;
  };
  int doublings = 0;
  const Eigen::Matrix4d p = solveDare(a, b, q, r, &doublings);
  EXPECT_LT((riccati(p) - p).norm(), 1e-12 * p.norm());
  EXPECT_LT(doublings, 30);
  // Plain iteration of the Riccati map from Q converges to the same matrix, only slower.
  Eigen::Matrix4d plain = q;
  for (int i = 0; i < 5000; ++i) plain = riccati(plain);
  EXPECT_LT((plain - p).norm(), 1e-8 * p.norm());
  // P is symmetric positive definite, and the controller uses it.
  EXPECT_LT((p - p.transpose()).norm(), 1e-9 * p.norm());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(p).eigenvalues().minCoeff(), 0.0);
  EXPECT_LT((ZmpPreviewController(s).gains().riccati - p).norm(), 1e-9 * p.norm());
}

TEST(ZmpPreviewControl, GainsHaveTheKnownShape) {
  const ZmpPreviewController c;
  const ZmpPreviewGains& g = c.gains();
  EXPECT_EQ(c.previewSteps(), 320);  // 1.6 s at 5 ms
  EXPECT_GT(g.gi, 0.0);
  EXPECT_GT(g.gx(0), 0.0);
  EXPECT_GT(g.gx(1), 0.0);
  EXPECT_GT(g.gx(2), 0.0);
  EXPECT_DOUBLE_EQ(g.gp[0], -g.gi);
  // All preview gains pull towards the future reference (negative), grow in size for the first
  // few hundredths of a second and then decay monotonically towards zero at the horizon's end.
  const auto peak = std::min_element(g.gp.begin(), g.gp.end());
  EXPECT_LT(peak - g.gp.begin(), 40);
  for (auto it = g.gp.begin(); it != g.gp.end(); ++it) EXPECT_LT(*it, 0.0);
  for (auto it = peak; it + 1 != g.gp.end(); ++it) EXPECT_GE(*(it + 1), *it);
  EXPECT_LT(std::abs(g.gp.back()), 0.01 * std::abs(*peak));
  // Over an unlimited horizon the preview gains sum to -Gx(0), so that a constant reference is
  // a fixed point wherever it is; cut at 1.6 s they fall short, by a small part.
  ZmpPreviewSettings longer;
  longer.preview_time = 12.0;
  const ZmpPreviewController far(longer);
  double sum = 0.0, sumLong = 0.0;
  for (double v : g.gp) sum += v;
  for (double v : far.gains().gp) sumLong += v;
  EXPECT_NEAR(far.gains().gx(0) + sumLong, 0.0, 1e-9 * g.gx(0));
  EXPECT_GT(g.gx(0) + sum, 1.0);
  EXPECT_LT(g.gx(0) + sum, 0.01 * g.gx(0));
}

TEST(ZmpPreviewControl, SameMotionAnywhereOnTheFloor) {
  // At rest on a constant reference away from the origin, nothing moves.
  const std::vector<Eigen::Vector2d> rest(800, Eigen::Vector2d(5.0, 3.0));
  const ZmpTrack still = ZmpPreviewController().track(rest, Eigen::Vector2d(5.0, 3.0));
  for (std::size_t k = 0; k < rest.size(); ++k) {
    EXPECT_NEAR(still.com[k].x(), 5.0, 1e-12) << k;
    EXPECT_NEAR(still.zmp[k].y(), 3.0, 1e-12) << k;
  }
  // Footsteps shifted by (5, 3) give the same CoM motion shifted by (5, 3).
  const std::vector<Eigen::Vector2d> here = footsteps(3);
  std::vector<Eigen::Vector2d> there = here;
  for (Eigen::Vector2d& p : there) p += Eigen::Vector2d(5.0, 3.0);
  const ZmpTrack a = ZmpPreviewController().track(here, Eigen::Vector2d::Zero());
  const ZmpTrack b = ZmpPreviewController().track(there, Eigen::Vector2d(5.0, 3.0));
  for (std::size_t k = 0; k < here.size(); ++k) {
    EXPECT_LT((b.com[k].head<2>() - a.com[k].head<2>() - Eigen::Vector2d(5.0, 3.0)).norm(), 1e-9);
    EXPECT_LT((b.jerk[k] - a.jerk[k]).norm(), 1e-6);
  }
}

TEST(ZmpPreviewControl, HeightChangesAtRestWithoutAJolt) {
  // Three steps at 0.74 m, 0.6 m from where the robot started; standing still there, the model
  // changes to 0.80 m.
  ZmpPreviewSettings high;
  high.com_height = 0.80;
  ZmpPreviewSettings low = high;
  low.com_height = 0.74;
  const ZmpPreviewController lowLaw(low), highLaw(high);
  std::vector<Eigen::Vector2d> ref;
  for (const Eigen::Vector2d& p : footsteps(3)) ref.push_back(p + Eigen::Vector2d(5.0, 3.0));
  const std::size_t change = ref.size() + 400;
  ref.resize(change + 400, ref.back());
  std::vector<int> which(ref.size(), 1);
  std::fill(which.begin(), which.begin() + static_cast<std::ptrdiff_t>(change), 0);
  const ZmpTrack t = trackWithHeights({&lowLaw, &highLaw}, which, ref, Eigen::Vector2d(5.0, 3.0));
  ASSERT_EQ(t.com.size(), ref.size());
  const Eigen::Vector2d end = ref.back();
  for (std::size_t k = change - 20; k < ref.size(); ++k) {
    EXPECT_NEAR(t.com[k].z(), k < change ? 0.74 : 0.80, 1e-12) << k;
    EXPECT_LT((t.com[k].head<2>() - end).norm(), 1e-4) << k;
    EXPECT_LT((t.zmp[k] - end).norm(), 1e-4) << k;
    EXPECT_LT(t.jerk[k].norm(), 1e-2) << k;
  }
  // One law throughout is track().
  const ZmpTrack alone = highLaw.track(ref, Eigen::Vector2d(5.0, 3.0));
  const ZmpTrack same = trackWithHeights({&highLaw}, {0}, ref, Eigen::Vector2d(5.0, 3.0));
  for (std::size_t k = 0; k < ref.size(); ++k) EXPECT_EQ(same.com[k], alone.com[k]) << k;
}

TEST(ZmpPreviewControl, StepOfTheReferenceIsAnticipatedAndSettles) {
  const ZmpPreviewController c;
  const double stepAt = 2.0;
  const std::vector<Eigen::Vector2d> ref =
      stepReference(stepAt, 5.0, Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.1, -0.05));
  const ZmpTrack t = c.track(ref, Eigen::Vector2d::Zero());
  ASSERT_EQ(t.com.size(), ref.size());
  ASSERT_EQ(t.zmp.size(), ref.size());
  const int step = static_cast<int>(std::lround(stepAt / kT));
  // The CoM starts moving towards the new value before the step, and the ZMP moves too (first
  // backwards, which is what pushes the CoM forwards), but not before the preview sees it.
  int comMoves = -1, zmpMoves = -1;
  double zmpLowest = 0.0;
  for (int k = 0; k < step; ++k) {
    if (comMoves < 0 && t.com[k].x() > 1e-4) comMoves = k;
    if (zmpMoves < 0 && std::abs(t.zmp[k].x()) > 1e-4) zmpMoves = k;
    zmpLowest = std::min(zmpLowest, t.zmp[k].x());
  }
  ASSERT_GE(comMoves, 0);
  ASSERT_GE(zmpMoves, 0);
  EXPECT_LT(comMoves, step - static_cast<int>(0.5 / kT));
  EXPECT_GT(zmpMoves, step - c.previewSteps());
  EXPECT_LT(zmpLowest, -1e-3);
  EXPECT_GT(t.com[step].x(), 0.02);  // a good part of the way already
  EXPECT_LT(t.com[step].x(), 0.08);
  // Within a few millimetres soon after the step, and at the new value at the end.
  for (std::size_t k = step + static_cast<int>(0.1 / kT); k < ref.size(); ++k) {
    EXPECT_NEAR(t.zmp[k].x(), 0.1, 3e-3) << k;
    EXPECT_NEAR(t.zmp[k].y(), -0.05, 3e-3) << k;
  }
  EXPECT_NEAR(t.com.back().x(), 0.1, 1e-3);
  EXPECT_NEAR(t.com.back().y(), -0.05, 1e-3);
  EXPECT_NEAR(t.zmp.back().x(), 0.1, 1e-5);
  for (const Eigen::Vector3d& com : t.com) EXPECT_DOUBLE_EQ(com.z(), 0.81);
}

TEST(ZmpPreviewControl, FootstepsAreTrackedWithinTwoCentimetres) {
  const ZmpPreviewController c;
  const std::vector<Eigen::Vector2d> ref = footsteps(8);
  const ZmpTrack t = c.track(ref, Eigen::Vector2d::Zero());
  // The ZMP cannot jump (c'' is a state): it leaves one foot shortly before the change and
  // reaches the next shortly after; in between it stays on the foot.
  double worst = 0.0, rms = 0.0;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    const double e = (t.zmp[k] - ref[k]).norm();
    rms += e * e;
    const double phase = std::fmod(k * kT, kStepTime);
    if (phase > 0.1 && phase < kStepTime - 0.1) worst = std::max(worst, e);
  }
  EXPECT_LT(worst, 0.02);
  EXPECT_LT(std::sqrt(rms / ref.size()), 0.02);
  // The CoM sways less than the feet and ends over the last footstep's midpoint.
  double sway = 0.0;
  for (const Eigen::Vector3d& com : t.com) sway = std::max(sway, std::abs(com.y()));
  EXPECT_GT(sway, 0.01);
  EXPECT_LT(sway, 0.095);
  EXPECT_NEAR(t.com.back().x(), ref.back().x(), 0.01);
  EXPECT_NEAR(t.com.back().y(), 0.0, 0.01);
  // Continuity: the CoM never jumps, so velocities stay walking-like.
  for (const Eigen::Vector2d& v : t.velocity) EXPECT_LT(v.norm(), 1.0);
}

TEST(ZmpPreviewControl, CartTableZmpOfTheCoMMatchesTheModel) {
  const ZmpPreviewController c;
  const double zc = c.settings().com_height, g = c.settings().gravity;
  // On footsteps the finite differences see the jerk's change between periods, exactly.
  const ZmpTrack t = c.track(footsteps(4), Eigen::Vector2d::Zero());
  const std::vector<Eigen::Vector2d> fd = cartTableZmp(t.com, kT, g);
  ASSERT_EQ(fd.size(), t.com.size());
  double worstIdentity = 0.0;
  for (std::size_t k = 1; k + 1 < fd.size(); ++k) {
    const Eigen::Vector2d predicted = t.zmp[k] - zc / g * kT / 6.0 * (t.jerk[k] - t.jerk[k - 1]);
    worstIdentity = std::max(worstIdentity, (fd[k] - predicted).norm());
  }
  EXPECT_LT(worstIdentity, 1e-6);
  // On a smooth reference (sway of 5 cm at 0.6 Hz) the two agree directly.
  std::vector<Eigen::Vector2d> ref;
  for (int k = 0; k < 2000; ++k)
    ref.emplace_back(0.1 * k * kT, 0.05 * std::sin(2.0 * std::numbers::pi * 0.6 * k * kT));
  const ZmpTrack smooth = c.track(ref, Eigen::Vector2d::Zero());
  const std::vector<Eigen::Vector2d> fdSmooth = cartTableZmp(smooth.com, kT, g);
  double worst = 0.0;
  // Past the start from rest, and before the padded reference stops the ramp.
  for (std::size_t k = 400; k + 400 < fdSmooth.size(); ++k)
    worst = std::max(worst, (fdSmooth[k] - smooth.zmp[k]).norm());
  EXPECT_LT(worst, 5e-6);
  // A CoM at rest or moving uniformly has its ZMP right below it.
  std::vector<Eigen::Vector3d> line;
  for (int k = 0; k < 10; ++k) line.emplace_back(0.3 * k * kT, 1.0, 0.8);
  for (const Eigen::Vector2d& p : cartTableZmp(line, kT)) EXPECT_NEAR(p.y(), 1.0, 1e-12);
}

TEST(ZmpPreviewControl, EmptyReferenceGivesEmptyTrack) {
  const ZmpPreviewController c;
  EXPECT_TRUE(c.track({}, Eigen::Vector2d::Zero()).com.empty());
  EXPECT_TRUE(cartTableZmp({}, kT).empty());
}

}  // namespace
}  // namespace pivot
