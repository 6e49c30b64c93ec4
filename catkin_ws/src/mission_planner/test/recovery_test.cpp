// A planner that restarts mid-run rebuilds its state from the pallet events and the missions the vehicles hold
// (what the task scheduler's record gives it): from then on it decides exactly as the lost one would have.
#include <gtest/gtest.h>

#include <memory>

#include "mission_planner/mission_planner.h"
#include "test_maps.h"

namespace mission_planner
{
namespace
{
using map_processing::NodeId;

/// A fleet that takes next missions (dispatch_busy, time costs) driven round by round, as in planner_test, with
/// the planner thrown away and rebuilt from the record at round restart_at (0: never).
class RoundRun
{
public:
  /// Vehicles deliver every period-th round only, so they carry pallets of later stops while others are pending
  /// and hold their next missions for a while.
  /// busy: the tpg planner (next missions for busy vehicles, time costs); else the paper's (idle ones, distances).
  RoundRun(const std::string& scenario, bool busy, int period, int restart_at)
    : scenario_(scenario), period_(period), restart_at_(restart_at)
  {
    params_.method = "munkres";  // deterministic for its state
    params_.dispatch_busy = busy;
    params_.cost = busy ? "time" : "distance";
    planner_ = std::make_unique<MissionPlanner>(vmac2011(), scenarioPlan(scenario_), params_);
    for (NodeId d : vmac2011().stations(map_processing::NodeKind::Dock))
    {
      fleet_.push_back(vmac2011().node(d).name);
      update({vmac2011().node(d).name, d, 0.0, true});
    }
  }

  /// Every dispatch, in order, as "round vehicle mission input".
  std::vector<std::string> dispatches()
  {
    for (int round = 1; !planner_->book().complete() && round < 1000; ++round)
    {
      rounds_ = round;
      if (round == restart_at_)
        restart();
      for (const Dispatch& d : planner_->dispatch())
      {
        log_.push_back(std::to_string(round) + " " + d.vehicle + " " + std::to_string(d.mission) + " " +
                       std::to_string(d.input));
        if (carrying_.count(d.vehicle) > 0)
          next_[d.vehicle] = d;
        else
          pick(d);
      }
      for (const std::string& v : fleet_)
        drive(v, round);
    }
    EXPECT_TRUE(planner_->book().complete()) << scenario_ << " stalled";
    EXPECT_EQ(planner_->book().count(MissionState::Delivered), planner_->book().plan().missions.size());
    return log_;
  }
  int rounds() const { return rounds_; }

private:
  struct Event
  {
    bool delivered = false;  ///< else picked
    MissionId mission = 0;
    std::string vehicle;
  };

  void pick(const Dispatch& d)
  {
    carrying_[d.vehicle] = d;
    planner_->picked(d.mission);
    events_.push_back({false, d.mission, d.vehicle});
  }

  void update(const VehicleStatus& status)
  {
    planner_->updateVehicle(status);
    status_[status.name] = status;
  }

  void drive(const std::string& v, int round)
  {
    const auto it = carrying_.find(v);
    if (it == carrying_.end())
      return;
    if (planner_->book().mayDeliver(it->second.mission) && round % period_ == 0)
    {
      planner_->delivered(it->second.mission);
      events_.push_back({true, it->second.mission, v});
      const NodeId at = it->second.output;
      carrying_.erase(it);
      const auto n = next_.find(v);
      if (n == next_.end())
        return update({v, at, 0.0, true});
      pick(n->second);
      next_.erase(n);
    }
    VehicleStatus busy{v, carrying_[v].output, 10.0, false};
    busy.takes_next = next_.count(v) == 0;
    update(busy);
  }

  /// What the ROS node does when it starts mid-run: the events first, then what the vehicles hold, then their states.
  void restart()
  {
    planner_ = std::make_unique<MissionPlanner>(vmac2011(), scenarioPlan(scenario_), params_);
    for (const Event& e : events_)
    {
      if (e.delivered)
      {
        planner_->delivered(e.mission);
        continue;
      }
      if (planner_->book().state(e.mission) == MissionState::Pending)
      {
        EXPECT_FALSE(planner_->adopt({e.vehicle, e.mission, NodeId(map_processing::kNoNode)}).empty());
      }
      planner_->picked(e.mission);
    }
    std::vector<HeldMission> held;
    for (const std::string& v : fleet_)
      for (const auto* missions : {&carrying_, &next_})
        if (missions->count(v) > 0)
          held.push_back({v, missions->at(v).mission, missions->at(v).input});
    planner_->reconcile(held);
    for (const std::string& v : fleet_)
      planner_->updateVehicle(status_.at(v));
  }

  std::string scenario_;
  int period_;
  int restart_at_;
  PlannerParams params_;
  std::unique_ptr<MissionPlanner> planner_;
  std::vector<std::string> fleet_;
  std::map<std::string, VehicleStatus> status_;  ///< each vehicle's last state, as the scheduler's states give it
  std::map<std::string, Dispatch> carrying_, next_;
  std::vector<Event> events_;
  std::vector<std::string> log_;
  int rounds_ = 0;
};

TEST(PlannerRecoveryTest, ARestartedPlannerDecidesAsTheLostOneWouldHave)
{
  for (const std::string scenario : {"s1", "s2", "s3"})
    for (const bool busy : {true, false})
      for (int period = 1; period <= 4; ++period)
      {
        RoundRun run(scenario, busy, period, 0);
        const std::vector<std::string> reference = run.dispatches();
        ASSERT_GT(reference.size(), 0u);
        for (int restart = 1; restart <= run.rounds(); ++restart)
          EXPECT_EQ(RoundRun(scenario, busy, period, restart).dispatches(), reference)
            << scenario << (busy ? ", next missions" : ", idle vehicles only") << ", deliveries every " << period
            << " rounds, restart at " << restart;
      }
}

TEST(PlannerRecoveryTest, MissionsHeldAreTakenAndThoseNobodyHoldsArePendingAgain)
{
  const auto& graph = vmac2011();
  MissionPlanner planner(graph, scenarioPlan("s2"), PlannerParams());  // s2: trucks with later groups
  planner.updateVehicle({"agv_1", graph.findStation("Dock-1"), 0.0, true});
  planner.updateVehicle({"agv_2", graph.findStation("Dock-2"), 0.0, true});
  const std::vector<Dispatch> first = planner.dispatch();
  ASSERT_EQ(first.size(), 2u);
  // The scheduler dropped the second (a duplicate of a predecessor's answer, say) and agv_2 holds another.
  ASSERT_FALSE(planner.book().assignable().empty());
  const MissionId other = planner.book().assignable().front();
  const std::vector<std::string> changes = planner.reconcile({{first[0].vehicle, first[0].mission, first[0].input},
                                                              {first[1].vehicle, other, NodeId(-1)},
                                                              {"agv_9", 999, NodeId(-1)}});
  EXPECT_EQ(planner.book().state(first[0].mission), MissionState::Assigned);
  EXPECT_EQ(planner.book().state(other), MissionState::Assigned);
  EXPECT_EQ(planner.book().state(first[1].mission), MissionState::Pending);
  ASSERT_EQ(changes.size(), 3u);
  EXPECT_NE(changes[0].find("held by agv_2: assigned"), std::string::npos) << changes[0];
  EXPECT_NE(changes[1].find("no order has"), std::string::npos) << changes[1];
  EXPECT_NE(changes[2].find("held by no vehicle"), std::string::npos) << changes[2];
  // A mission of a loading group not yet released cannot be held: said, not thrown.
  MissionId later = -1;
  for (const Mission& m : planner.book().plan().missions)
    if (planner.book().state(m.id) == MissionState::Pending && !planner.book().mayDeliver(m.id))
      later = m.id;
  ASSERT_GE(later, 0);
  const std::vector<std::string> refused = planner.reconcile({{first[0].vehicle, first[0].mission, first[0].input},
                                                              {first[1].vehicle, other, NodeId(-1)},
                                                              {"agv_3", later, NodeId(-1)}});
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_NE(refused[0].find("not taken"), std::string::npos) << refused[0];
  EXPECT_EQ(planner.book().state(later), MissionState::Pending);
  // As it stands, nothing changes.
  EXPECT_TRUE(
    planner.reconcile({{first[0].vehicle, first[0].mission, first[0].input}, {first[1].vehicle, other, NodeId(-1)}})
      .empty());
}

}  // namespace
}  // namespace mission_planner
