#pragma once
/// The temporal plan graph of the `tpg` supervisor (Hönig et al., "Persistent and robust execution of MAPF
/// schedules in warehouses", RA-L 2019): every resource keeps the order of the visits planned on it, and a
/// vehicle may enter its next resource only once every visit ordered before its own has left it (on an arc
/// travelled the same way: has entered it, first in first out, and left room).
///
/// Each vehicle's committed route is a chain of visits, one per stage of its route in the FleetState, from the
/// stage it holds (and, in transition, the one it comes from) to its parking. Execution moves along the chains:
/// entered() when the vehicle is granted its next stage, left() when it releases the one it came from.
///
/// Deadlock freedom rests on two properties that commit() keeps and checks at every change:
/// - the graph of events (each visit's entry and exit) with the edges the grant rule waits on is acyclic;
/// - nothing is ordered after a chain's last visit (its parking, where the vehicle may stay for ever).
/// Then in any state some vehicle that has not finished can act: the earliest pending entry in a topological order
/// has every visit it waits for gone (see grantable()), whatever the delays were. Timing errors make vehicles wait,
/// never change the order.
///
/// The edges, for consecutive visits a, b in the queue of a resource:
/// - a node or cluster: b enters after a has left (X(a) -> E(b));
/// - an arc travelled the other way: the same;
/// - an arc travelled the same way: b enters after a entered (E(a) -> E(b)) and, being behind it, asks for its
///   next stage only once a has left the arc (X(a) -> E(next(b))); with capacity c, the visit c places back
///   enters after a has left (X(a) -> E(b_c));
/// and along each chain: E(x) -> E(next(x)) -> X(x) (a vehicle releases a stage after entering the next one).
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "task_scheduler/fleet_state.h"
#include "task_scheduler/resource_model.h"
#include "task_scheduler/verdict.h"

namespace task_scheduler
{
using VisitId = std::uint32_t;
constexpr VisitId kNoVisit = std::numeric_limits<VisitId>::max();

/// How long a visit takes, for predictions (seconds).
struct VisitTiming
{
  double dwell = 0.0;  ///< from entering the stage to asking for the next one, at the earliest
  double clear = 0.0;  ///< from entering the next stage to having left this one
};

/// One stage of a route to commit, with where its visit goes in the resource's queue.
struct PlannedStage
{
  Stage stage;
  VisitTiming timing;
  double enter = 0.0;  ///< planned entry time: placement in the resource's order (earlier first)
  /// Where the planner placed the visit: right behind this other visit (kNoVisit: at the front, behind what has
  /// entered), if placed; else by time.
  bool placed = false;
  VisitId after = kNoVisit;
};

class PlanGraph
{
public:
  /// Predicted entry and exit times of the visits not yet done (seconds; infinity for the exit of a chain's last
  /// visit). Indexed by VisitId.
  struct Prediction
  {
    std::vector<double> enter;
    std::vector<double> exit;
    bool acyclic = true;
  };

  /// headway_s: a follower on an arc enters and leaves at least this long after the vehicle ahead (predictions).
  explicit PlanGraph(const ResourceModel& model, double headway_s = 0.0);

  const ResourceModel& model() const { return *model_; }

  /// A vehicle at its parking, whose stage it holds (entered at now). Vehicles are numbered as in the FleetState.
  void addVehicle(ResourceId parking, double now);
  std::size_t vehicleCount() const { return chains_.size(); }

  /// Replaces the visits v has not entered by stages (its route after the stage it holds, as in the FleetState),
  /// each placed in its resource's queue after every visit already entered there: a placed stage where the planner
  /// put it, another before the first planned visit that predicted (predict() of this graph, as the planner saw
  /// it) has entering later. If the result breaks acyclicity or puts a visit after another vehicle's last one, it
  /// tries again with every new visit at the end of its queue; if that fails too, nothing changes.
  /// With fallback false, the planner's placement only, and only acyclicity checked (in a joint re-plan the
  /// vehicles not planned yet will be: nothing may wait after their last visits only once the re-plan is done).
  /// @return whether the stages were committed
  bool commit(VehicleIndex v, const std::vector<PlannedStage>& stages, const Prediction& predicted,
              bool fallback = true);
  /// Takes v's visits not entered out of the graph (its chain ends at the stage it holds), as a re-plan starts.
  void dropPlanned(VehicleIndex v);
  /// v broke down for good: its chain ends at what it holds, and from now on nothing of a vehicle still running may
  /// be ordered after any of its visits (the one it came from, in transition, included: it never leaves either).
  void retire(VehicleIndex v);
  bool retired(VehicleIndex v) const { return retired_[v] != 0; }
  /// As commit(), every new visit at the end of its queue (the placement that needs no timing).
  bool commitLast(VehicleIndex v, const std::vector<Stage>& stages);

  /// Whether v's next visit may be entered as far as the order goes: every visit before it in the resource's
  /// queue has left, or (an arc travelled the same way) has entered. Granted or OutOfOrder.
  Verdict orderCheck(VehicleIndex v) const;
  /// Lets v's next visit go ahead of the planned visits before it in its resource's queue whose vehicles are not
  /// about to come, if the graph stays acyclic: plans order visits by predictions, and a vehicle that is there
  /// should not wait for one that is late (switchable dependencies, Berndt et al., 2020). Not about to come: their
  /// next visit is an earlier one of their own, or (given the time now) it is this one but they cannot ask for it
  /// before v, entering now, would have passed and left it (the stage they hold takes them that long, as its
  /// timing says, e.g. a long arc or a lift). Safety never rests on the times: any order kept acyclic is
  /// deadlock-free; they only decide who goes first. @return whether it moved
  bool promote(VehicleIndex v, double now = std::numeric_limits<double>::infinity());
  /// v entered its next stage at time now (the grant).
  void entered(VehicleIndex v, double now);
  /// v left the stage it came from (its trailing stage is released).
  void left(VehicleIndex v);

  /// The visits whose exit waits, directly or not, for v to leave the stage it holds (without v's planned visits):
  /// flags indexed by VisitId. A new plan for v must put its visits before them, or v could never get out.
  std::vector<char> waitingFor(VehicleIndex v) const;

  /// Predicted times, propagated from now through the graph with the visits' timings. leave_at, if given, says
  /// for vehicles whose chain is about to be re-planned when they will leave the stage they hold (infinity: never):
  /// the visits waiting for them are predicted from then, not as if they vanished.
  Prediction predict(double now, const std::vector<double>* leave_at = nullptr) const;
  /// Whether the two properties of deadlock freedom hold; empty if so, else what breaks.
  std::string check() const;
  /// The second property alone: nothing is ordered after a chain's last visit (or any visit of a retired vehicle),
  /// except visits of retired vehicles, which wait for nothing as they never move again.
  std::string parkedCheck() const;
  /// Whether a cycle runs through an event of one of these visits (after a change that touched only them, the
  /// only place a new cycle can be).
  bool cycleThrough(const std::vector<VisitId>& visits) const;
  /// The events of one cycle (2x: entry of visit x, 2x + 1: its exit), each with an edge to the next and the last
  /// to the first; empty if the graph is acyclic.
  std::vector<std::uint32_t> findCycle() const;

  /// The visits of v from the one it came from (in transition) or holds, to its last.
  const std::vector<VisitId>& chain(VehicleIndex v) const { return chains_[v]; }
  /// The visits not yet left of a resource, in order.
  const std::vector<VisitId>& queue(ResourceId r) const { return queues_[r]; }
  VehicleIndex vehicleOf(VisitId x) const { return visits_[x].vehicle; }
  const Stage& stageOf(VisitId x) const { return visits_[x].stage; }
  bool enteredVisit(VisitId x) const { return visits_[x].entered; }
  double enteredAt(VisitId x) const { return visits_[x].entered_at; }
  const VisitTiming& timing(VisitId x) const { return visits_[x].timing; }
  /// The visit after x in its vehicle's chain, kNoVisit for the last.
  VisitId next(VisitId x) const { return visits_[x].next; }
  /// The visit v will enter next, kNoVisit if it is at its last.
  VisitId nextOf(VehicleIndex v) const;
  /// v's visits not entered yet, in order.
  std::vector<VisitId> plannedOf(VehicleIndex v) const;

  /// Canonical encoding of the queues and chains (with FleetState::key(), the whole state for exhaustive search).
  std::string key() const;

private:
  struct Visit
  {
    VehicleIndex vehicle = kNoVehicle;
    Stage stage;
    VisitTiming timing;
    bool entered = false;
    double entered_at = 0.0;
    VisitId next = kNoVisit;
    VisitId prev = kNoVisit;
    bool used = false;
  };

  VisitId allocate(VehicleIndex v, const Stage& stage, const VisitTiming& timing);
  void release(VisitId x);
  void appendToChain(VehicleIndex v, VisitId x);
  /// Its index in its resource's queue (asked for on every edge of every prediction: inline, the check cold).
  std::size_t position(VisitId x) const
  {
    const std::size_t at = queue_pos_[x];
    const std::vector<VisitId>& queue = queues_[visits_[x].stage.resource];
    if (at >= queue.size() || queue[at] != x)
      misplaced(x);
    return at;
  }
  [[noreturn]] static void misplaced(VisitId x);
  /// Takes v's new visits out again after a commit that failed, where v had no planned visits before it: the
  /// graph is then as it was (visit numbers and the free list too), without copying it.
  void undoCommit(VehicleIndex v, std::size_t visits_before);
  /// Events: 2x is the entry of visit x, 2x + 1 its exit. Calls f(successor, minimum delay) for every edge leaving
  /// a pending event (pending: not yet happened).
  template <typename F>
  void forEachSuccessor(std::uint32_t event, F&& f) const;
  bool pending(std::uint32_t event) const
  {
    const Visit& visit = visits_[event / 2];
    if (!visit.used)
      return false;
    if (event % 2 == 0)
      return !visit.entered;
    return visit.next != kNoVisit;  // the last visit of a chain is never left
  }
  /// Whether an event of visit target is reachable from an event of the visits in from.
  bool reaches(const std::vector<VisitId>& from, VisitId target) const;
  /// Places the stages (by time if predicted is given, else at the ends of their queues).
  void place(VehicleIndex v, const std::vector<PlannedStage>& stages, const Prediction* predicted);

  const ResourceModel* model_;
  double headway_s_;
  std::vector<Visit> visits_;
  std::vector<VisitId> free_;
  std::vector<std::vector<VisitId>> queues_;  ///< per resource
  /// Per visit, its index in its resource's queue (position() is asked for on every edge of every prediction: a
  /// search of the queue each time was a tenth of a 50-vehicle run). Kept by reindex() wherever a queue changes.
  std::vector<std::uint32_t> queue_pos_;
  /// Renumbers queue r's visits from index `from` on.
  void reindex(ResourceId r, std::size_t from);
  std::vector<std::vector<VisitId>> chains_;  ///< per vehicle
  std::vector<char> retired_;                 ///< per vehicle
};

}  // namespace task_scheduler
