// Any floorplan that follows the conventions, not only ours: random warehouses (aisle grids of
// random pitch and width, racks, open bays with pillars, stations anywhere on the aisles) must all
// give one connected graph, every station attached, clearance kept, no crossing arcs.
#include <gtest/gtest.h>

#include <random>

#include "graph_checks.h"
#include "map_processing/lane_builder.h"

namespace map_processing
{
namespace
{
struct RandomWarehouse
{
  Floorplan plan;
  std::vector<double> aisle_x, aisle_y;  // aisle centre lines
};

RandomWarehouse randomWarehouse(unsigned seed)
{
  std::mt19937 rng(seed);
  auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  RandomWarehouse w;
  w.plan.source = "random_" + std::to_string(seed) + ".mif";
  const double aisle = uniform(1.8, 3.0);
  const double pitch_x = uniform(5.0, 9.0), pitch_y = uniform(5.0, 9.0);
  const int columns = std::uniform_int_distribution<int>(2, 5)(rng);
  const int rows = std::uniform_int_distribution<int>(2, 4)(rng);
  const double width = columns * pitch_x + aisle, height = rows * pitch_y + aisle;
  w.plan.rooms = {rectangle(0, 0, width, height)};
  for (int c = 0; c <= columns; ++c)
    w.aisle_x.push_back(aisle / 2 + c * pitch_x);
  for (int r = 0; r <= rows; ++r)
    w.aisle_y.push_back(aisle / 2 + r * pitch_y);
  for (int c = 0; c < columns; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const double x0 = w.aisle_x[c] + aisle / 2, x1 = w.aisle_x[c + 1] - aisle / 2;
      const double y0 = w.aisle_y[r] + aisle / 2, y1 = w.aisle_y[r + 1] - aisle / 2;
      if (uniform(0, 1) < 0.25)  // an open bay with a pillar in its middle
      {
        const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
        w.plan.obstacles.push_back(rectangle(cx - 0.3, cy - 0.3, cx + 0.3, cy + 0.3));
      }
      else
        w.plan.obstacles.push_back(rectangle(x0, y0, x1, y1));
    }
  // Stations on random aisle centre lines, away from each other.
  const char* names[] = {"Loading-A", "Loading-B", "Truck-1", "Dock-1", "Dock-2", "Dock-3"};
  const StationKind kinds[] = {StationKind::Loading, StationKind::Loading, StationKind::Unloading,
                               StationKind::Dock,    StationKind::Dock,    StationKind::Dock};
  for (int k = 0; k < 6; ++k)
  {
    for (int attempt = 0; attempt < 1000; ++attempt)
    {
      Point2 p;
      if (uniform(0, 1) < 0.5)
        p = {w.aisle_x[std::uniform_int_distribution<int>(0, columns)(rng)], uniform(aisle, height - aisle)};
      else
        p = {uniform(aisle, width - aisle), w.aisle_y[std::uniform_int_distribution<int>(0, rows)(rng)]};
      bool apart = true;
      for (const Station& other : w.plan.stations)
        apart = apart && distance(other.position, p) > 1.5;
      if (apart)
      {
        w.plan.stations.push_back(station(kinds[k], names[k], p.x, p.y));
        break;
      }
    }
  }
  return w;
}

TEST(RandomFloorplanTest, EveryConventionalFloorplanGivesOneSoundGraph)
{
  const GraphParams params;
  for (unsigned seed = 1; seed <= 40; ++seed)
  {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const RandomWarehouse w = randomWarehouse(seed);
    ASSERT_EQ(w.plan.stations.size(), 6u);
    const LaneBuildResult built = buildLaneGraphWithGrid(w.plan, params);
    EXPECT_EQ(built.graph.components(), 1);
    expectStationsAttached(built.graph, w.plan);
    expectSoundArcs(built, params);
    const NodeId dock = built.graph.findStation("Dock-1");
    for (const Station& s : w.plan.stations)
      EXPECT_TRUE(std::isfinite(built.graph.shortestPath(dock, built.graph.findStation(s.name)).length)) << s.name;
  }
}

}  // namespace
}  // namespace map_processing
