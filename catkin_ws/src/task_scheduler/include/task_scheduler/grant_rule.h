#pragma once
/// How the supervisor decides: which routes it accepts and which requests it grants (nav_core style, chosen by
/// name). The Banker family judges each decision by a safety test of the state alone (SafetyRule); `tpg` executes
/// committed plans through a temporal plan graph (TpgRule).
#include <memory>
#include <string>
#include <vector>

#include "task_scheduler/fleet_state.h"
#include "task_scheduler/plan_graph.h"
#include "task_scheduler/safety_test.h"
#include "task_scheduler/scheduler_params.h"
#include "task_scheduler/verdict.h"

namespace task_scheduler
{
class GrantRule
{
public:
  virtual ~GrantRule() = default;
  /// The parameter value that selects it (SchedulerParams::supervisor).
  virtual std::string name() const = 0;
  /// The state gained vehicle v (at its parking) at time now.
  virtual void addVehicle(const FleetState& state, VehicleIndex v, double now) = 0;
  /// v's route in state was just replaced; plan holds its stages after the current one with their timing and
  /// planned entries, or is null (no timing known). On false the caller puts the old route back.
  virtual bool acceptRoute(FleetState& state, VehicleIndex v, const std::vector<PlannedStage>* plan, double now) = 0;
  /// Whether v may enter its next stage at time now; called once the physical check passed and v is not blocked.
  /// Leaves the state as it found it.
  virtual Verdict decide(FleetState& state, VehicleIndex v, double now) = 0;
  /// v was granted its next stage at time now (state.enterNext done).
  virtual void entered(const FleetState& state, VehicleIndex v, double now) = 0;
  /// v released the stage it came from (state.clearPrevious done).
  virtual void left(const FleetState& state, VehicleIndex v) = 0;
  /// v broke down for good (state.retire done): it stays where it is for ever.
  virtual void retired(const FleetState& /*state*/, VehicleIndex /*v*/) {}
  /// Marks (resizing finishable to vehicleCount()) the candidates that can all finish with offline vehicles static.
  virtual void findFinishable(FleetState& state, std::vector<char>& finishable) = 0;
  /// After decide() answered Unsafe: vehicles one of which must move first (SafetyTest::obstacles()), or null.
  virtual const std::vector<VehicleIndex>* obstacles() const { return nullptr; }
  /// Whether a grant into a resource can let a vehicle waiting for that resource in (first-in first-out order).
  virtual bool grantsOpenResources() const { return false; }
  /// The plan graph, for rules that execute plans; null otherwise.
  virtual const PlanGraph* planGraph() const { return nullptr; }
  /// Replaces the plan graph by graph (a joint re-plan of it; the state's routes already match it).
  /// @throws std::logic_error for rules without one
  virtual void installPlans(PlanGraph graph);
};

/// The Banker family: a route is accepted and a move granted only if the resulting state is safe by the test.
class SafetyRule : public GrantRule
{
public:
  explicit SafetyRule(std::unique_ptr<SafetyTest> test);
  std::string name() const override { return test_->name(); }
  void addVehicle(const FleetState&, VehicleIndex, double) override {}
  bool acceptRoute(FleetState& state, VehicleIndex v, const std::vector<PlannedStage>*, double) override
  {
    return test_->isSafe(state, v);
  }
  Verdict decide(FleetState& state, VehicleIndex v, double now) override;
  void entered(const FleetState&, VehicleIndex, double) override {}
  void left(const FleetState&, VehicleIndex) override {}
  void findFinishable(FleetState& state, std::vector<char>& finishable) override
  {
    test_->findFinishable(state, finishable);
  }
  const std::vector<VehicleIndex>* obstacles() const override { return test_->obstacles(); }

private:
  std::unique_ptr<SafetyTest> test_;
};

/// "tpg", or a safety test's name (safety_test.h). params give tpg its prediction headway.
/// @throws std::invalid_argument naming the rule if unknown
std::unique_ptr<GrantRule> makeGrantRule(const std::string& name, const ResourceModel& model,
                                         const SchedulerParams& params);

}  // namespace task_scheduler
