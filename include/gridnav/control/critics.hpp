#pragma once
// The critics of DWA's evaluation (SPEC section 4), after nav2's DWB: each scores every rollout
// of a cycle in one batch, has a weight, and names the critic whose raw scores set its scale
// (its normalization basis: itself, or a term in the same unit). The planner normalizes, weighs
// and sums them. Scores of inadmissible rollouts are left at 0 and never used.
#include <memory>
#include <string>
#include <vector>

#include "gridnav/control/rollout.hpp"
#include "gridnav/core/costmap.hpp"

namespace gridnav::control {

struct DwaParams;
struct DwaInput;

/// What every critic may read in one cycle.
struct CriticContext {
  const DwaParams& params;
  const DwaInput& input;
  const std::vector<Rollout>& rollouts;
  const std::vector<uint8_t>& admissible;  // per rollout
  double d_near = 0.0;                     // [m] free distance at the current pose
  double clearance_cap = 0.0;              // [m] after clearance_to_path
  double d_safe = 0.0;                     // [m] after penalty_to_path
  double stand_horizon = 0.0;              // [s] of the rollouts' stand check
  /// A costmap's inflation (DwaPlanner::read_costmap), else nullptr; with centre_offset [m], what
  /// turns a rollout's least static gap into its distance to the nearest obstacle cell's centre.
  const CostmapParams* costmap = nullptr;
  double centre_offset = 0.0;
};

class Critic {
 public:
  virtual ~Critic() = default;
  virtual const char* name() const = 0;
  /// The weight this cycle (negative: a cost).
  virtual double weight(const CriticContext& c) const = 0;
  /// What normalizes this one's raw scores: nullptr, itself; "count", the number of admissible
  /// rollouts (a score already in [0, 1]: Sum divides by the count, MinMax keeps it); else the
  /// name of the critic whose raw scores set the scale.
  virtual const char* basis() const { return nullptr; }
  /// Raw scores for the admissible rollouts (raw has one entry per rollout, set to 0).
  virtual void score(const CriticContext& c, std::vector<double>& raw) const = 0;
};

/// pi - |angle from the rollout's end pose to the target| (the sub-goal with subgoal_heading,
/// else the goal) [rad].
class HeadingCritic final : public Critic {
 public:
  const char* name() const override { return "heading"; }
  double weight(const CriticContext& c) const override;
  void score(const CriticContext& c, std::vector<double>& raw) const override;
};

/// The rollout's least free distance, capped [m]. With a costmap (nav2 DWB's BaseObstacle
/// critic, which scores a trajectory by the highest cost it crosses): the static part is
/// cap x (1 - cost / 252), the cost that of the rollout's nearest approach to an obstacle by the
/// costmap's inflation formula (inflation_cost), the movers' part stays their capped gap.
class ClearanceCritic final : public Critic {
 public:
  const char* name() const override { return "clearance"; }
  double weight(const CriticContext& c) const override;
  void score(const CriticContext& c, std::vector<double>& raw) const override;
};

/// The forward speed v [m/s], weighted by lambda (the dynamic velocity weight) when it is on.
class VelocityCritic final : public Critic {
 public:
  const char* name() const override { return "velocity"; }
  double weight(const CriticContext& c) const override;
  void score(const CriticContext& c, std::vector<double>& raw) const override;
  /// lambda from the free distance now (1 when the dynamic weight is off).
  static double lambda(const DwaParams& p, double d_near);
};

/// The paper's safety penalty 1.2 max(0, d_safe - d_min) [m], a cost scaled like the clearance.
class SafetyPenaltyCritic final : public Critic {
 public:
  const char* name() const override { return "safety_penalty"; }
  double weight(const CriticContext& c) const override;
  const char* basis() const override { return "clearance"; }
  void score(const CriticContext& c, std::vector<double>& raw) const override;
};

/// [ours] A cost for a short time to collision with the predicted movers, over the rollout and
/// the stop after it: (T - min(contact, T)) / T with T the stand horizon, in [0, 1].
class MoverTimeCritic final : public Critic {
 public:
  const char* name() const override { return "time_to_collision"; }
  double weight(const CriticContext& c) const override;
  const char* basis() const override { return "count"; }
  void score(const CriticContext& c, std::vector<double>& raw) const override;
};

/// The critics the parameters switch on, in the order they are summed.
std::vector<std::unique_ptr<Critic>> make_critics(const DwaParams& p);

}  // namespace gridnav::control
