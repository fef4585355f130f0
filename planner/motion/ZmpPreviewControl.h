#pragma once

#include <functional>

#include <vector>

#include <Eigen/Core>

namespace pivot {

/// The cart-table model and the preview controller's weights (Kajita et al. 2003, "Biped
/// walking pattern generation by using preview control of zero-moment point").
struct ZmpPreviewSettings {
  double period = 0.005;      ///< control period T, s (HRP-2's 200 Hz pattern rate)
  double com_height = 0.81;   ///< constant CoM height z_c of HRP-2 walking, m
  double gravity = 9.81;      ///< m/s^2
  double preview_time = 1.6;  ///< how far ahead the reference is used, s (Kajita: 1.6 s)
  double q_error = 1.0;       ///< weight Qe of the ZMP error (Kajita: 1)
  double r_input = 1e-6;      ///< weight R of the jerk (Kajita: 1e-6)
};

/// The gains of the preview control law, the same for both axes:
/// u(k) = -Gi sum_{i<=k} (p(i) - p_ref(i)) - Gx x(k) - sum_{j=1..N} Gp(j) p_ref(k + j).
struct ZmpPreviewGains {
  double gi = 0.0;                                     ///< integral gain of the ZMP error
  Eigen::RowVector3d gx = Eigen::RowVector3d::Zero();  ///< state gain on (c, c', c'')
  std::vector<double> gp;                              ///< gp[j - 1] = Gp(j), j = 1..N
  Eigen::Matrix4d riccati = Eigen::Matrix4d::Zero();   ///< P of the augmented system's DARE
};

/// The cart-table system per axis: x = (c, c', c''), jerk input u, ZMP p = C x.
struct CartTable {
  Eigen::Matrix3d a;
  Eigen::Vector3d b;
  Eigen::RowVector3d c;
};

/// The discrete cart-table matrices for period T and CoM height z_c.
CartTable cartTable(const ZmpPreviewSettings& settings);

/// What the controller produced, one entry per period: time k T.
struct ZmpTrack {
  std::vector<Eigen::Vector3d> com;           ///< (x, y, z_c)
  std::vector<Eigen::Vector2d> velocity;      ///< of the CoM, m/s
  std::vector<Eigen::Vector2d> acceleration;  ///< of the CoM, m/s^2
  std::vector<Eigen::Vector2d> jerk;          ///< the input held from k T to (k + 1) T, m/s^3
  std::vector<Eigen::Vector2d> zmp;           ///< of the cart-table model
};

/// Preview control of the ZMP: the CoM motion whose cart-table ZMP follows a reference.
/// The gains are computed once, from the discrete algebraic Riccati equation of the system
/// augmented with the integral of the ZMP error, solved by the structured doubling algorithm.
class ZmpPreviewController {
 public:
  explicit ZmpPreviewController(const ZmpPreviewSettings& settings = {});

  const ZmpPreviewSettings& settings() const { return settings_; }
  const ZmpPreviewGains& gains() const { return gains_; }
  /// N: the number of future reference samples the law uses.
  int previewSteps() const { return static_cast<int>(gains_.gp.size()); }

  /// The CoM per period following `zmpReference` (one value per period, padded with its last
  /// value for the preview), starting at rest at `initialCom`. The law runs in coordinates
  /// centred there: the preview gains, cut at the horizon, sum to less than -Gx(0) (by 283 at
  /// the defaults), so in world coordinates a robot at rest 1 m from the origin would start
  /// with a jerk of 283 m/s^3.
  ZmpTrack track(const std::vector<Eigen::Vector2d>& zmpReference,
                 const Eigen::Vector2d& initialCom) const;
  /// The cart-table matrices it controls.
  const CartTable& model() const { return model_; }

 private:
  ZmpPreviewSettings settings_;
  CartTable model_;
  ZmpPreviewGains gains_;
};

/// As ZmpPreviewController::track, with the CoM height changing: period k is controlled by
/// controllers[which[k]] (same period, weights and preview, other heights; `which` padded with
/// its last value). Where the controller changes the state carries over and the integral of
/// the ZMP error is set so that the new law gives the jerk the old one would (a bumpless
/// change); change it where the CoM is at rest: the model's ZMP there jumps by the change of
/// z_c / g times the CoM's acceleration. `keepGoing`, when given, is asked now and then with
/// the share done; when it says no, the track made so far is returned (shorter than the
/// reference).
ZmpTrack trackWithHeights(const std::vector<const ZmpPreviewController*>& controllers,
                          const std::vector<int>& which,
                          const std::vector<Eigen::Vector2d>& zmpReference,
                          const Eigen::Vector2d& initialCom,
                          const std::function<bool(double done)>& keepGoing = {});

/// The cart-table ZMP p = c - (z / g) c'' of any CoM trajectory sampled every `dt`, with c''
/// from central differences (the nearest central stencil at both ends) and z each sample's
/// height. On a track() result it differs from the model's ZMP by (z / g) (T / 6) times the
/// jerk's change between periods: nothing for smooth motions, centimetres at a reference jump.
std::vector<Eigen::Vector2d> cartTableZmp(const std::vector<Eigen::Vector3d>& com, double dt,
                                          double gravity = 9.81);

/// Solves P = A'PA - A'PB (R + B'PB)^-1 B'PA + Q by structured doubling; `iterations`, if
/// given, receives how many doublings it took.
Eigen::MatrixXd solveDare(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                          const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                          int* iterations = nullptr);

}  // namespace pivot
