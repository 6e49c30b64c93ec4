#pragma once
/// The `tpg` supervisor's rule: routes are committed plans in a temporal plan graph (plan_graph.h); a request is
/// granted when the order of visits allows it and the physical check passes. Safety needs no look at the future:
/// the graph stays acyclic and nothing waits on a parked vehicle, so every wait ends (plan_graph.h).
#include <string>
#include <utility>
#include <vector>

#include "task_scheduler/grant_rule.h"
#include "task_scheduler/plan_graph.h"

namespace task_scheduler
{
class TpgRule : public GrantRule
{
public:
  TpgRule(const ResourceModel& model, double headway_s) : graph_(model, headway_s) {}
  std::string name() const override { return "tpg"; }
  void addVehicle(const FleetState& state, VehicleIndex v, double now) override;
  /// With a plan, its visits go where its planned entries put them among the others' predicted ones; without one
  /// (or if that order would close a cycle), after every visit already planned.
  bool acceptRoute(FleetState& state, VehicleIndex v, const std::vector<PlannedStage>* plan, double now) override;
  /// The order of visits, after letting v go ahead of visits whose vehicles are not about to come (promote()).
  Verdict decide(FleetState&, VehicleIndex v, double now) override;
  void entered(const FleetState& state, VehicleIndex v, double now) override;
  void left(const FleetState& state, VehicleIndex v) override;
  void retired(const FleetState&, VehicleIndex v) override { graph_.retire(v); }
  /// Nobody is blocked: a vehicle whose turn depends on an offline one waits in order (OutOfOrder).
  void findFinishable(FleetState& state, std::vector<char>& finishable) override;
  bool grantsOpenResources() const override { return true; }
  const PlanGraph* planGraph() const override { return &graph_; }
  void installPlans(PlanGraph graph) override { graph_ = std::move(graph); }

private:
  PlanGraph graph_;
};

}  // namespace task_scheduler
