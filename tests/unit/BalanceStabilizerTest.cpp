// The balance stabilizer (simulate/BalanceStabilizer): which way each sole turns for a push off
// its place, the DCM's error moving the desired ZMP, and the turns going back to flat.
#include <gtest/gtest.h>

#include <cmath>

#include "simulate/BalanceStabilizer.h"

namespace pivot {
namespace {

// The robot standing on both soles, facing +x, with its weight's push where the plan has it.
BalanceReading standing() {
  BalanceReading in;
  in.weight = 570.0;
  in.force = 570.0;
  in.foot_force = {285.0, 285.0};
  in.touching = {true, true};
  return in;
}

TEST(BalanceStabilizer, APushOnTheHeelsLowersTheToes) {
  BalanceStabilizer s(BalanceGains{});
  BalanceReading in = standing();
  in.zmp = Eigen::Vector2d(-0.05, 0.0);  // behind the plan's
  s.update(in, 0.01);
  for (const Eigen::Vector2d& turn : s.soleTurns()) {
    EXPECT_GT(turn.y(), 0.0);  // pitch: toe down
    EXPECT_NEAR(turn.x(), 0.0, 1e-12);
  }
  // The rate is the moment error over the damping, shared between the soles.
  EXPECT_NEAR(s.soleTurns()[0].y(), 0.01 * 0.5 * 570.0 * 0.05 / BalanceGains{}.foot_damping, 1e-9);
}

TEST(BalanceStabilizer, APushOnTheLeftEdgesLowersTheRightEdges) {
  BalanceStabilizer s(BalanceGains{});
  BalanceReading in = standing();
  in.zmp = Eigen::Vector2d(0.0, 0.03);
  s.update(in, 0.01);
  EXPECT_GT(s.soleTurns()[0].x(), 0.0);  // roll about +x: the left edge up, the right down
  EXPECT_GT(s.soleTurns()[1].x(), 0.0);
}

TEST(BalanceStabilizer, TurnsInEachSolesOwnFrame) {
  BalanceStabilizer s(BalanceGains{});
  BalanceReading in = standing();
  in.sole_yaw = {M_PI / 2, M_PI / 2};    // facing +y
  in.zmp = Eigen::Vector2d(0.0, -0.05);  // behind the soles
  s.update(in, 0.01);
  EXPECT_GT(s.soleTurns()[0].y(), 0.0);
  EXPECT_NEAR(s.soleTurns()[0].x(), 0.0, 1e-9);
}

TEST(BalanceStabilizer, OnlyTheSolesOnTheFloorTurn) {
  BalanceStabilizer s(BalanceGains{});
  BalanceReading in = standing();
  in.foot_force = {570.0, 0.0};
  in.touching = {true, false};
  in.zmp = Eigen::Vector2d(-0.05, 0.0);
  s.update(in, 0.01);
  EXPECT_GT(s.soleTurns()[0].y(), 0.0);
  EXPECT_EQ(s.soleTurns()[1].y(), 0.0);
}

TEST(BalanceStabilizer, ADcmAheadOfThePlanMovesTheDesiredZmpAhead) {
  BalanceGains gains;
  gains.dcm_gain = 1.5;
  BalanceStabilizer s(gains);
  BalanceReading in = standing();
  in.com_height = 0.8;
  in.com = Eigen::Vector2d(0.01, 0.0);
  in.com_velocity = Eigen::Vector2d(0.1, 0.0);
  s.update(in, 0.01);
  const double w = std::sqrt(9.81 / 0.8);
  EXPECT_NEAR(s.desiredZmp().x(), 1.5 * (0.01 + 0.1 / w), 1e-12);
  // The push is where the plan has it, so behind the desired ZMP: the toes go down.
  EXPECT_GT(s.soleTurns()[0].y(), 0.0);
}

TEST(BalanceStabilizer, TheDesiredZmpStaysInsideTheSupport) {
  BalanceGains gains;
  gains.dcm_gain = 2.0;
  BalanceStabilizer s(gains);
  BalanceReading in = standing();
  in.support = {{-0.1, -0.15}, {0.1, -0.15}, {0.1, 0.15}, {-0.1, 0.15}};
  in.com_velocity = Eigen::Vector2d(1.0, 0.0);  // a DCM far ahead
  s.update(in, 0.01);
  EXPECT_NEAR(s.desiredZmp().x(), 0.1 - gains.zmp_margin_m, 1e-4);
  EXPECT_NEAR(s.desiredZmp().y(), 0.0, 1e-9);
  // Inside, it is left where the DCM puts it.
  in.com_velocity = Eigen::Vector2d(0.05, 0.0);
  s.update(in, 0.01);
  EXPECT_NEAR(s.desiredZmp().x(), 2.0 * 0.05 / std::sqrt(9.81 / in.com_height), 1e-12);
}

TEST(BalanceStabilizer, TurnsGoBackToFlatAndStayBounded) {
  BalanceGains gains;
  BalanceStabilizer s(gains);
  BalanceReading in = standing();
  in.zmp = Eigen::Vector2d(-0.10, 0.0);
  for (int i = 0; i < 1000; ++i) s.update(in, 0.01);
  EXPECT_LE(s.soleTurns()[0].y(), gains.max_turn_rad);
  const double held = s.soleTurns()[0].y();
  EXPECT_GT(held, 0.0);
  in.zmp = Eigen::Vector2d::Zero();
  for (int i = 0; i < 100; ++i) s.update(in, 0.01);  // two return times
  EXPECT_NEAR(s.soleTurns()[0].y(), held * std::exp(-1.0 / gains.return_s), 0.01 * held);
  // Falling, with nothing on the soles, the turns only go back.
  in.force = 0.0;
  in.zmp = Eigen::Vector2d(-0.10, 0.0);
  const double before = s.soleTurns()[0].y();
  s.update(in, 0.01);
  EXPECT_LT(s.soleTurns()[0].y(), before);
}

}  // namespace
}  // namespace pivot
