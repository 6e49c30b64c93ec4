#pragma once
/// A lower bound on the time of any schedule of an order that a good schedule can approach (lb_tight_s), for
/// vehicles that drive as the timing model says (nominal speed, turning in place, lifts, stations producing one pallet
/// a while after the last was taken). The largest of: (a) the work: every mission's approach (the first of each vehicle
/// from its dock, the others from the truck of
///     another mission, matched so that the total is least: any schedule is such a matching) plus its loaded leg,
///     its lifts and the turns it cannot avoid (turning round in a dead end), spread evenly over the vehicles; and
///     the longest single mission from the nearest dock;
/// (b) every single-lane cul-de-sac with one station or truck at its end (a vehicle inside keeps everyone else out,
///     or it could not come out): the earliest a vehicle can reach its mouth, then every visit it must serve, one
///     after another, and the way on after the last one;
/// (c) each loading station's pallets, produced one after another.
#include <map_processing/lane_graph.h>
#include <mission_planner/mission.h>

#include "warehouse_model/timing_model.h"

namespace warehouse_model
{
/// The three parts, for reports and tests.
struct TightBound
{
  double work_s = 0.0;        ///< (a) spread over the vehicles, or the longest mission, whichever is larger
  double cul_de_sac_s = 0.0;  ///< (b) the busiest cul-de-sac
  double production_s = 0.0;  ///< (c) the busiest station
  double value() const;
};

/// Vehicle i starts at the i-th dock (as both simulators place them). Missions no station can serve are left out.
TightBound tightTimeLowerBound(const map_processing::LaneGraph& graph, const mission_planner::MissionPlan& plan,
                               const TimingModel& params, std::size_t vehicles);

}  // namespace warehouse_model
