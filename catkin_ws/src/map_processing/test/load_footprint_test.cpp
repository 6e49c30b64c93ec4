// The load's footprint: lanes keep the larger of vehicle and load clear, the graph carries it to the other modules,
// and a hall too tight for the load says where and by how much at start-up.
#include <gtest/gtest.h>

#include <string>

#include "graph_checks.h"
#include "map_processing/graph_conversion.h"
#include "map_processing/lane_builder.h"

namespace map_processing
{
namespace
{
GraphParams withPallet()
{
  GraphParams params;
  params.load_length = 1.2;
  params.load_width = 0.8;
  return params;
}

/// A 12 x 4 m hall with a dock and a truck, and a 0.95 m wide corridor up to a loading station: wide enough for
/// the 0.635 m vehicle (0.42 m clearance each side), not for a 0.8 m wide pallet (0.5 m).
Floorplan corridorToAStation()
{
  Floorplan plan;
  plan.source = "tight.mif";
  plan.rooms = {rectangle(0, 0, 12, 4), rectangle(5.525, 3.5, 6.475, 9)};
  plan.stations = {station(StationKind::Loading, "Loading-A", 6.0, 8.2),
                   station(StationKind::Unloading, "Truck-1", 11.0, 2.0),
                   station(StationKind::Dock, "Dock-1", 1.0, 2.0)};
  return plan;
}

std::string buildError(const Floorplan& plan, const GraphParams& params)
{
  try
  {
    buildLaneGraph(plan, params);
  }
  catch (const GraphBuildError& error)
  {
    return error.what();
  }
  return "";
}

TEST(LoadFootprint, TheLargerOfVehicleAndLoadSetsEveryDerivedDistance)
{
  const GraphParams bare;
  const GraphParams loaded = withPallet();
  EXPECT_DOUBLE_EQ(bare.clearance(), 0.5 * 0.635 + 0.1);
  EXPECT_DOUBLE_EQ(loaded.clearance(), 0.5 * 0.8 + 0.1);
  EXPECT_DOUBLE_EQ(loaded.mergeDistance(), 1.2);
  EXPECT_DOUBLE_EQ(loaded.defaultLaneSeparation(), std::hypot(1.2, 0.8) + 0.1);
  EXPECT_DOUBLE_EQ(loaded.twoLaneMinWidth(), 2 * 0.8 + 0.6);
  EXPECT_EQ(loaded.footprintName(), "the vehicle with its 1.2 x 0.8 m load");
  EXPECT_EQ(bare.footprintName(), "the vehicle");
  // A load within the vehicle's outline changes nothing.
  GraphParams small = bare;
  small.load_length = small.load_width = 0.5;
  EXPECT_FALSE(small.loadWiderThanVehicle());
  EXPECT_DOUBLE_EQ(small.clearance(), bare.clearance());
  GraphParams bad = bare;
  bad.load_width = -0.8;
  EXPECT_EQ(bad.validate().substr(0, bad.validate().find(':')), "load_width");
  // The open areas' lattice pitch is checked only where lattices are made: a load must not stop other halls.
  EXPECT_EQ(loaded.validate(), "");
  GraphParams lattice = loaded;
  lattice.open_area_roadmaps = true;
  EXPECT_EQ(lattice.validate().substr(0, lattice.validate().find(':')), "roadmap_pitch");
}

TEST(LoadFootprint, TheGraphCarriesTheFootprintItWasBuiltForThroughItsMessage)
{
  Floorplan plan;
  plan.source = "corridor.mif";
  plan.rooms = {rectangle(0, 0, 12, 1.8)};
  plan.stations = {station(StationKind::Dock, "Dock-1", 0.9, 0.9), station(StationKind::Dock, "Dock-2", 11.1, 0.9)};
  const LaneBuildResult built = buildLaneGraphWithGrid(plan, withPallet());
  EXPECT_DOUBLE_EQ(built.graph.footprint().length(), 1.2);
  EXPECT_DOUBLE_EQ(built.graph.footprint().width(), 0.8);
  EXPECT_DOUBLE_EQ(built.graph.footprint().length(false), 0.762);
  // Arcs hold as many loaded vehicles as fit: floor(10.2 / (1.2 + 0.5)).
  ASSERT_EQ(built.graph.arcs().size(), 1u);
  EXPECT_EQ(built.graph.arcs()[0].capacity, 6u);
  expectSoundArcs(built, withPallet());

  warehouse_msgs::WarehouseGraph message = toMessage(built.graph, "corridor");
  const LaneGraph back = fromMessage(message);
  EXPECT_DOUBLE_EQ(back.footprint().vehicle_length, 0.762);
  EXPECT_DOUBLE_EQ(back.footprint().vehicle_width, 0.635);
  EXPECT_DOUBLE_EQ(back.footprint().load_length, 1.2);
  EXPECT_DOUBLE_EQ(back.footprint().load_width, 0.8);
  // A publisher that leaves the footprint out is told, not taken for some vehicle.
  message.vehicle_width = 0.0;
  try
  {
    fromMessage(message);
    FAIL() << "a graph without a vehicle width was taken";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("vehicle_width"), std::string::npos) << e.what();
  }
  message.vehicle_width = 0.635;
  message.load_length = -1.0;
  EXPECT_THROW(fromMessage(message), std::invalid_argument);
}

TEST(LoadFootprint, AHallTooTightForTheLoadSaysWhereAndByHowMuch)
{
  const Floorplan plan = corridorToAStation();
  ASSERT_EQ(buildError(plan, GraphParams()), "");  // the empty vehicle fits
  const std::string generated = buildError(plan, withPallet());
  EXPECT_NE(generated.find("tight.mif: station Loading-A"), std::string::npos) << generated;
  EXPECT_NE(generated.find("the vehicle with its 1.2 x 0.8 m load needs 0.50 m"), std::string::npos) << generated;
  EXPECT_NE(generated.find("m more)"), std::string::npos) << generated;
  EXPECT_NE(generated.find("the empty vehicle fits"), std::string::npos) << generated;
  EXPECT_NE(generated.find("too tight for the load"), std::string::npos) << generated;

  // Drawn lanes: the lane up the corridor is named, with the clearance it has and the load's.
  Floorplan drawn = plan;
  drawn.lanes = {{{1.0, 2.0}, {11.0, 2.0}}, {{6.0, 2.0}, {6.0, 8.2}}};
  ASSERT_EQ(buildError(drawn, GraphParams()), "");
  const std::string explicit_lane = buildError(drawn, withPallet());
  EXPECT_NE(explicit_lane.find("tight.mif: lane 1 violates the clearance"), std::string::npos) << explicit_lane;
  EXPECT_NE(explicit_lane.find("needs 0.50 m"), std::string::npos) << explicit_lane;
  EXPECT_NE(explicit_lane.find("the empty vehicle fits"), std::string::npos) << explicit_lane;

  // A hall broken for the vehicle too is not blamed on the load.
  Floorplan sealed = plan;
  sealed.rooms[1] = rectangle(5.2, 3.5, 6.8, 9);                               // 1.6 m: room to turn with the pallet
  sealed.stations.push_back(station(StationKind::Dock, "Dock-2", 20.0, 2.0));  // outside every room
  const std::string broken = buildError(sealed, withPallet());
  EXPECT_NE(broken.find("station Dock-2"), std::string::npos) << broken;
  EXPECT_EQ(broken.find("the empty vehicle fits"), std::string::npos) << broken;
}

}  // namespace
}  // namespace map_processing
