#pragma once
/// The state of the warehouse kept from the other modules' events (paper Fig. 2, "Warehouse
/// status"), and the live Table III figures with the simulators' definitions (warehouse_model/run_metrics.h).
#include <map_processing/lane_graph.h>
#include <mission_planner/mission.h>
#include <warehouse_model/lifelong_metrics.h>
#include <warehouse_model/run_metrics.h>
#include <warehouse_model/stall_watch.h>
#include <warehouse_model/timing_model.h>

#include <algorithm>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "warehouse_status/status_events.h"

namespace warehouse_status
{
enum class MissionPhase
{
  Pending,
  Active,
  Done,
  Undeliverable
};

/// A vehicle's figures at one time, kept so the metrics can be read at the last delivery.
struct VehicleSample
{
  double time = 0.0;
  double distance_m = 0.0;
  double idle_s = 0.0;
  double waiting_s = 0.0;
};

struct VehicleView
{
  VehicleReport last;       ///< the last accepted report
  double stamp = -1.0;      ///< its time
  double distance_m = 0.0;  ///< reported, or measured on the lane graph between reported nodes
  long pallet = -1;         ///< mission of the pallet it carries (PICKED, not yet DELIVERED)
  std::vector<VehicleSample> samples;
};

struct StationView
{
  std::string name, pallet_type;
  map_processing::NodeId node = 0;
  int produced = 0, picked = 0;
  int stock() const { return produced > picked ? produced - picked : 0; }
};

struct LoadedPallet
{
  long mission = -1;
  std::string pallet_type;
  int stop = 0;
  double time = 0.0;
  std::string vehicle;
};

/// One truck order at its truck's place: a truck announced when the order is accepted (the orders a run starts
/// with at 0), loading once the orders before it there are in, gone when its last pallet is in or given up.
struct TruckVisitView
{
  std::string source;  ///< the order's file name, or who sent it
  double announced_s = 0.0;
  std::vector<long> missions;
};

enum class VisitState
{
  Waiting,  ///< behind another truck at the same place
  Loading,
  Left
};

struct VisitProgress
{
  VisitState state = VisitState::Waiting;
  double left_s = -1.0;  ///< when its last pallet was loaded or given up
  int loaded = 0, undeliverable = 0;
};

struct TruckView
{
  std::string name;
  map_processing::NodeId node = 0;
  std::vector<LoadedPallet> loaded;    ///< in loading order
  std::vector<TruckVisitView> visits;  ///< in the order they load
};

/// Table III as warehouse_model defines it, plus what a live run knows.
struct LiveMetrics
{
  warehouse_model::RunMetrics run;
  int pallets_ordered = 0;
  bool complete = false;  ///< every mission settled (planner) and every ordered pallet delivered cleanly
};

class WarehouseState
{
public:
  /// production_delay_s: a station's, for the lower bounds (which take the vehicles' motion from the graph);
  /// deadlock_timeout_s: simulated s with missions left and no progress reported before it counts a deadlock.
  explicit WarehouseState(double production_delay_s = 5.0, double deadlock_timeout_s = 120.0);

  /// Every apply returns an empty string if the event was taken, else a warning saying why it was
  /// ignored (out of order: older than the last for that entity; duplicate; unknown). Never throws.
  std::string applyGraph(const map_processing::LaneGraph& graph, const std::string& map_name);
  /// Every mission of the truck orders, known before the planner assigns any. Each truck's missions not yet in a
  /// visit become its first, announced at 0 and named sources[truck] ("orders at start" if not given).
  std::string applyPlan(const std::vector<mission_planner::Mission>& missions,
                        const std::map<std::string, std::string>& sources = {});
  /// A truck order accepted while running (the planner's accepted_orders): the next visit at its truck.
  std::string applyOrder(const std::string& truck, const TruckVisitView& visit);
  std::string applyAssignment(const AssignmentReport& assignment, double time);
  std::string applyMissionStatus(const MissionProgress& status, double time);
  std::string applyVehicleState(const VehicleReport& report, double time);
  std::string applyPalletEvent(const PalletReport& event, double time);
  std::string applyCollision(const CollisionReport& collision, double time);

  const std::map<std::string, VehicleView>& vehicles() const { return vehicles_; }
  const std::map<std::string, StationView>& stations() const { return stations_; }
  const std::map<std::string, TruckView>& trucks() const { return trucks_; }
  const std::map<long, mission_planner::Mission>& missions() const { return missions_; }
  MissionPhase phase(long mission) const;
  const MissionProgress& missionProgress() const { return progress_; }
  const map_processing::LaneGraph* graph() const { return graph_.get(); }
  const std::string& mapName() const { return map_name_; }
  /// Latest stamp of any accepted event.
  double now() const { return now_; }
  int rejected() const { return rejected_; }

  /// Missions the warehouse ordered (the most the planner has counted), delivered so far.
  int palletsOrdered() const;
  int palletsDelivered() const { return static_cast<int>(deliveries_.size()); }
  /// The planner has settled every mission and at least one was ordered.
  bool allDone() const;
  /// Table III now: time_s is the last delivery (the latest event if none), and the vehicles'
  /// figures are their last reports at or before it.
  LiveMetrics metrics() const;
  /// Each of a truck's visits, as far as its missions have come (in visits' order).
  std::vector<VisitProgress> visitProgress(const TruckView& truck) const;
  /// A lifelong run (orders keep arriving): it is over at duration_s of simulated time, not when the orders in so
  /// far are done, and its rates leave out the first warmup_s. duration_s 0: a run of one order (the default).
  void setLifelong(double duration_s, double warmup_s);
  bool lifelong() const { return duration_s_ > 0.0; }
  /// The clock's time (the simulator's), for a lifelong run's end when no event comes at it.
  void applyClock(double time) { clock_ = std::max(clock_, time); }
  /// The run is over: its duration reached (lifelong), or every mission settled (allDone).
  bool runOver() const;
  /// The lifelong figures now (warehouse_model::lifelongMetrics over the visits): std::nullopt before the warm-up
  /// is over or when the run is not lifelong.
  std::optional<warehouse_model::LifelongMetrics> lifelongMetrics() const;
  /// Per truck, Table II's notation (warehouse_model::loadingSequences).
  std::map<std::string, std::string> loadingSequences() const;
  /// Per truck, deliveries out of its loading order (warehouse_model::LoadingOrder, as the monitors check it) so far.
  std::map<std::string, int> orderViolations() const;
  /// Missions seen so far as a plan (groups by truck), for the lower bound and the loading order.
  mission_planner::MissionPlan plan() const;

private:
  std::string reject(const std::string& why);
  void learnMission(const mission_planner::Mission& mission);
  void fillFromMission(PalletReport& event) const;
  double graphDistance(map_processing::NodeId from, map_processing::NodeId to) const;

  warehouse_model::TimingModel timing_;  ///< the graph's vehicle motion (once known) and the production delay
  std::unique_ptr<map_processing::LaneGraph> graph_;
  std::string map_name_;
  std::map<std::string, VehicleView> vehicles_;
  std::map<std::string, StationView> stations_;
  std::map<std::string, TruckView> trucks_;
  std::map<long, mission_planner::Mission> missions_;
  std::map<long, MissionPhase> phases_;
  MissionProgress progress_;
  double progress_stamp_ = -1.0;
  int ordered_ = 0;
  std::map<std::string, double> assignment_stamps_;
  /// Per mission: the kinds seen, and its last event time (out of order: older than that).
  std::map<long, std::set<PalletKind>> kinds_seen_;
  std::map<long, double> pallet_stamps_;
  std::map<long, std::pair<std::string, double>> last_returned_;
  std::map<std::pair<std::string, std::string>, double> collision_stamps_;
  std::vector<warehouse_model::Delivery> deliveries_;
  int collisions_ = 0;
  /// warehousim's deadlock as the scheduler's reports show it (StallWatch): missions left and, for the deadlock
  /// timeout, no vehicle reached a node or moved and no pallet changed hands.
  double last_activity_ = 0.0;
  warehouse_model::StallWatch stall_;
  std::map<long, double> settled_at_;  ///< per mission, when it was delivered or reported undeliverable
  double duration_s_ = 0.0, warmup_s_ = 0.0;
  double clock_ = 0.0;
  int deadlocks_ = 0;
  void checkDeadlock(double time);
  int rejected_ = 0;
  double now_ = 0.0;
  mutable std::pair<std::size_t, std::size_t> tight_for_{0, 0};  ///< missions and vehicles lb_tight_s is for
  mutable double tight_ = 0.0;
};

const char* modeName(VehicleMode mode);
const char* phaseName(MissionPhase phase);
const char* visitStateName(VisitState state);

}  // namespace warehouse_status
