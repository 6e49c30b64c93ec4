// MovingAI grid maps and pibt2's task marks as floorplans: the format's errors located, the floorplan's lanes a
// grid's 4-neighbour graph with the stations on their cells.
#include "map_processing/movingai.h"

#include <gtest/gtest.h>

#include <cmath>

#include "map_processing/floorplan_reader.h"
#include "map_processing/lane_builder.h"
#include "map_processing/parse_error.h"
#include "map_processing/well_formed.h"

namespace map_processing
{
namespace
{
// 6 x 4 with a two-cell shelf: 22 free cells.
const char* const kMap =
  "type octile\n"
  "height 4\n"
  "width 6\n"
  "map\n"
  "......\n"
  "..TT..\n"
  "......\n"
  "......\n";
const char* const kMarks =
  "e.ss.e\n"
  "..TT.d\n"
  "p.ss..\n"
  "......\n";

std::string errorOf(const std::string& text, const std::string& marks = "")
{
  try
  {
    const GridMap map = readMovingAiMap(text, "test.map");
    if (!marks.empty())
      readTaskMarks(marks, "test.map.pd", map);
  }
  catch (const ParseError& e)
  {
    return e.what();
  }
  return "";
}

TEST(MovingAiTest, ReadsTheHeaderAndTheRows)
{
  const GridMap map = readMovingAiMap(kMap, "test.map");
  EXPECT_EQ(map.width, 6);
  EXPECT_EQ(map.height, 4);
  EXPECT_TRUE(map.free(0, 0));
  EXPECT_FALSE(map.free(1, 2));
  EXPECT_FALSE(map.free(-1, 0));
  EXPECT_FALSE(map.free(0, 6));
  // Without "type", with Windows line ends, with G and S (free) and @ O W (blocked).
  const GridMap other = readMovingAiMap("height 1\r\nwidth 5\r\nmap\r\nGS@OW\r\n", "other.map");
  EXPECT_TRUE(other.free(0, 0));
  EXPECT_TRUE(other.free(0, 1));
  EXPECT_FALSE(other.free(0, 2));
  EXPECT_FALSE(other.free(0, 4));
}

TEST(MovingAiTest, BadMapsAreRefusedWithFileAndLine)
{
  EXPECT_EQ(errorOf("width 4\nheight 2\nmap\n....\n....\n"), "test.map:1: expected 'height N', found 'width 4'");
  EXPECT_EQ(errorOf("height 2\nwidth x\nmap\n"), "test.map:2: expected 'width N', found 'width x'");
  EXPECT_EQ(errorOf("height 0\nwidth 4\nmap\n"), "test.map:1: height must be in 1..100000, not 0");
  EXPECT_EQ(errorOf("height 2\nwidth 4\nmop\n"), "test.map:3: expected 'map'");
  EXPECT_EQ(errorOf("height 2\nwidth 4\nmap\n....\n...\n"), "test.map:5: a row of 3 cells, the header says 4");
  EXPECT_EQ(errorOf("height 2\nwidth 4\nmap\n....\n"), "test.map:5: the map has 1 rows, its header says 2");
  EXPECT_EQ(errorOf("height 1\nwidth 4\nmap\n....\n....\n"), "test.map:5: more rows than the header's 1");
  EXPECT_EQ(errorOf("height 1\nwidth 4\nmap\n..x.\n"),
            "test.map:4: column 3: 'x' is not a MovingAI terrain (. G S free, @ O T W blocked)");
  EXPECT_EQ(errorOf("height 1\nwidth 2\nmap\n.\x01\n"),
            "test.map:4: column 2: byte 0x01 is not a MovingAI terrain (. G S free, @ O T W blocked)");
  EXPECT_EQ(errorOf("height 100000\nwidth 100000\nmap\n"), "test.map:2: 100000 x 100000 cells: more than 4000000");
}

TEST(MovingAiTest, BadTaskMarksAreRefusedWithFileRowAndColumn)
{
  EXPECT_EQ(errorOf(kMap, kMarks), "");
  EXPECT_EQ(errorOf(kMap, "e.ss.e\n..TT.d\np.ss..\n"), "test.map.pd:3: 3 rows, the map has 4");
  EXPECT_EQ(errorOf(kMap, "e.ss.e\n..TT.d\np.ss..\n.....\n"), "test.map.pd:4: a row of 5 cells, the map has 6");
  EXPECT_EQ(errorOf(kMap, "e.ss.e\n..TT.d\np.ss.q\n......\n"),
            "test.map.pd:3: column 6: 'q' is not a task mark (T @ . p d s e a)");
  EXPECT_EQ(errorOf(kMap, "e.ss.e\n..T..d\np.ss..\n......\n"),
            "test.map.pd:2: column 4: free here, blocked in the map");
  EXPECT_EQ(errorOf(kMap, "T.ss.e\n..@@.d\np.ss..\n......\n"),
            "test.map.pd:1: column 1: blocked here, free in the map");
}

LaneGraph built(const GridFloorplan& plan)
{
  return buildLaneGraph(toFloorplan(plan, "movingai_test"), GraphParams());
}

TEST(MovingAiTest, TheFloorplanIsTheGridsGraphWithItsStationsOnTheirCells)
{
  const GridMap map = readMovingAiMap(kMap, "test.map");
  const GridFloorplan plan = gridFloorplan(map, readTaskMarks(kMarks, "test.map.pd", map), 3.0);
  // s cells alternate (even row + column: pickup): (0,2) pickup, (0,3) delivery, (2,2) pickup, (2,3) delivery.
  EXPECT_EQ(plan.loading, 3);    // and p at (2,0)
  EXPECT_EQ(plan.unloading, 3);  // and d at (1,5)
  EXPECT_EQ(plan.docks, 2);
  EXPECT_EQ(plan.both_split, 4);
  EXPECT_EQ(plan.cells_left_out, 0);
  const LaneGraph graph = built(plan);
  // A node per free cell but the two bottom corners: no station there and no crossing, a lane only bends there.
  EXPECT_EQ(graph.nodes().size(), 22u - 2u);
  // One arc per pair of free neighbours (4 rows of 5 pairs less the shelf's 3, 6 columns of 3 less the shelf's 4),
  // the two pairs at each bottom corner one arc round it.
  EXPECT_EQ(graph.arcs().size(), 20u - 3u + 18u - 4u - 2u);
  int cell_long = 0, round_a_corner = 0;
  for (const LaneArc& arc : graph.arcs())
  {
    cell_long += std::abs(arc.length - 3.0) < 1e-6;
    round_a_corner += std::abs(arc.length - 6.0) < 1e-6;
  }
  EXPECT_EQ(cell_long, 27);
  EXPECT_EQ(round_a_corner, 2);
  const NodeId dock = graph.findStation("Dock-1");
  ASSERT_NE(dock, kNoNode);
  EXPECT_NEAR(graph.node(dock).position.x, 1.5, 1e-9);   // column 0's centre
  EXPECT_NEAR(graph.node(dock).position.y, 10.5, 1e-9);  // row 0 is the top: (4 - 0.5) * 3
  const NodeId pickup = graph.findStation("Loading-P1");
  ASSERT_NE(pickup, kNoNode);
  EXPECT_EQ(graph.node(pickup).pallet_type, "P1");
  EXPECT_NEAR(graph.node(pickup).position.x, 7.5, 1e-9);  // (0, 2)
  EXPECT_EQ(graph.components(), 1);
}

TEST(MovingAiTest, WithoutMarksShelfFacesAreTaskCellsAndTheOuterColumnsRest)
{
  const GridMap map = readMovingAiMap(kMap, "test.map");
  const std::vector<std::string> marks = defaultTaskMarks(map);
  EXPECT_EQ(marks[0], "e.ss.e");
  EXPECT_EQ(marks[1], "esTTse");
  EXPECT_EQ(marks[2], "e.ss.e");
  EXPECT_EQ(marks[3], "e....e");
  const GridFloorplan plan = gridFloorplan(map, marks, 3.0);
  EXPECT_EQ(plan.docks, 8);
  EXPECT_EQ(plan.loading + plan.unloading, 6);
}

TEST(MovingAiTest, ACellNoLaneReachesIsLeftOutAndAGridWithoutAStationKindIsRefused)
{
  const GridMap map = readMovingAiMap("height 3\nwidth 3\nmap\n.T.\nTTT\n...\n", "island.map");
  // (0,0) and (0,2) have no free neighbour: no lane reaches them.
  const GridFloorplan plan = gridFloorplan(map, readTaskMarks("eTp\nTTT\npde\n", "island.map.pd", map), 2.0);
  EXPECT_EQ(plan.cells_left_out, 2);
  EXPECT_EQ(plan.loading, 1);
  EXPECT_THROW(gridFloorplan(map, readTaskMarks("eTp\nTTT\npp.\n", "island.map.pd", map), 2.0), std::invalid_argument);
  EXPECT_THROW(gridFloorplan(map, defaultTaskMarks(map), 0.0), std::invalid_argument);
  EXPECT_THROW(gridFloorplan(map, defaultTaskMarks(map), std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace map_processing
