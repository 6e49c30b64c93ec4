#include "map_processing/floorplan_reader.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "map_processing/parse_error.h"

#ifndef MAP_PROCESSING_TEST_DATA
#define MAP_PROCESSING_TEST_DATA "test/data"
#endif

namespace map_processing
{
namespace
{
/// Six header lines: the first object of a body is on line 7.
const std::string kHead = "Version 300\nDelimiter \",\"\nColumns 2\n  Role Char(20)\n  Name Char(40)\nData\n";

/// A room (line 7) and a dock (line 8); the extra objects start at line 9.
const std::string kBase = kHead + "Rect 0 0 10 10\nPoint 1 1\n";
const std::string kBaseMid = "Room,Hall\nDock,Dock-1\n";

Floorplan plan(const std::string& mif, const std::string& mid)
{
  std::istringstream mif_in(mif);
  std::istringstream mid_in(mid);
  return floorplanFromMif(parseMif(mif_in, "w.mif", &mid_in, "w.mid"));
}

std::string errorOf(const std::string& mif, const std::string& mid)
{
  try
  {
    plan(mif, mid);
  }
  catch (const ParseError& e)
  {
    return e.what();
  }
  return "no error";
}

std::string fileError(const std::string& path)
{
  try
  {
    readFloorplan(path);
  }
  catch (const ParseError& e)
  {
    return e.what();
  }
  return "no error";
}

void expectError(const std::string& message, const std::string& location, const std::string& phrase)
{
  EXPECT_EQ(message.rfind(location + ": ", 0), 0u) << message;
  EXPECT_NE(message.find(phrase), std::string::npos) << message;
}

void expectPoint(Point2 p, double x, double y)
{
  EXPECT_NEAR(p.x, x, 1e-9);
  EXPECT_NEAR(p.y, y, 1e-9);
}

std::string data(const std::string& name)
{
  return std::string(MAP_PROCESSING_TEST_DATA) + "/" + name;
}

TEST(FloorplanReader, SmallWarehouseFile)
{
  const Floorplan f = readFloorplan(data("floorplan/small_warehouse.mif"));
  EXPECT_EQ(f.source, data("floorplan/small_warehouse.mif"));
  ASSERT_EQ(f.rooms.size(), 1u);
  ASSERT_EQ(f.rooms[0].size(), 4u);
  expectPoint(f.rooms[0][2], 20, 10);
  ASSERT_EQ(f.obstacles.size(), 2u);
  EXPECT_EQ(f.obstacles[0].size(), 4u);  // closed region: the repeated point is dropped
  expectPoint(f.obstacles[0][0], 4, 4);
  expectPoint(f.obstacles[0][3], 4, 5);
  EXPECT_EQ(f.obstacles[1].size(), 32u);  // ellipse
  ASSERT_EQ(f.wall_lines.size(), 1u);
  ASSERT_EQ(f.wall_lines[0].size(), 2u);
  expectPoint(f.wall_lines[0][1], 8, 5);
  ASSERT_EQ(f.lanes.size(), 1u);
  EXPECT_EQ(f.lanes[0].size(), 3u);

  ASSERT_EQ(f.stations.size(), 5u);
  EXPECT_EQ(f.stations[0].kind, StationKind::Dock);
  EXPECT_EQ(f.stations[0].name, "Dock-1");
  EXPECT_EQ(f.stations[0].line, 24);
  expectPoint(f.stations[0].position, 1, 1);
  EXPECT_EQ(f.stations[1].kind, StationKind::Dock);
  EXPECT_EQ(f.stations[1].name, "Dock-2");
  EXPECT_EQ(f.stations[1].line, 26);
  EXPECT_EQ(f.stations[2].kind, StationKind::Loading);
  EXPECT_EQ(f.stations[2].name, "Loading-A");
  EXPECT_EQ(f.stations[2].pallet_type, "A");
  EXPECT_EQ(f.stations[3].kind, StationKind::Loading);
  EXPECT_EQ(f.stations[3].pallet_type, "B");  // after the last '-'
  EXPECT_EQ(f.stations[4].kind, StationKind::Unloading);
  EXPECT_EQ(f.stations[4].name, "Truck-1");
  EXPECT_TRUE(f.stations[4].pallet_type.empty());
  expectPoint(f.stations[4].position, 19, 1);
}

TEST(FloorplanReader, EveryGeometryOfEveryRole)
{
  const Floorplan f = plan(kBase +
                             "Region 2\n 3\n20 20\n21 20\n21 21\n 4\n30 30\n31 30\n31 31\n30 30\n"  // 9
                             "Rect 2 2 3 3\n"                                                       // 19
                             "RoundRect 4 4 5 5 0.1\n"                                              // 20
                             "Ellipse 6 6 7 7\n"                                                    // 21
                             "Rect 7 1 8 2\n"                                                       // 22
                             "Pline Multiple 2\n 2\n0 9\n1 9\n 2\n2 9\n3 9\n"                       // 23
                             "Line 5 0 5 1\n"                                                       // 30
                             "Line 1 5 9 5\n"                                                       // 31
                             "Pline 2\n1 6\n9 6\n"                                                  // 32
                             "Point 9 9\n"                                                          // 35
                             "Point 8 8\n"                                                          // 36
                             "Text \"label\" 1 1 2 2\n"                                             // 37
                             "None\n",                                                              // 38
                           kBaseMid +
                             "room,Annex\nObstacle,Box\nOBSTACLE,Round\nobstacle,Tank\nWall,Block\nwall,Shelf\n"
                             "Wall,Stub\nLane,Aisle\nlane,Aisle 2\nUnloading,Truck-1\nLoading,In-XL\n"
                             "Nonsense,ignored\n,\n");
  EXPECT_EQ(f.rooms.size(), 3u);
  EXPECT_EQ(f.rooms[1].size(), 3u);
  EXPECT_EQ(f.rooms[2].size(), 3u);
  EXPECT_EQ(f.obstacles.size(), 4u);
  EXPECT_EQ(f.wall_lines.size(), 3u);
  EXPECT_EQ(f.lanes.size(), 2u);
  ASSERT_EQ(f.stations.size(), 3u);
  EXPECT_EQ(f.stations[2].pallet_type, "XL");
}

// --- Errors ---

TEST(FloorplanReaderErrors, NoMidOrTooFewColumns)
{
  std::istringstream no_mid(kBase);
  try
  {
    floorplanFromMif(parseMif(no_mid, "w.mif", nullptr, ""));
    FAIL() << "no error";
  }
  catch (const ParseError& e)
  {
    expectError(e.what(), "w.mif:0", "no MID file");
  }
  expectError(errorOf("Version 300\nColumns 1\n  Role Char(9)\nData\nPoint 1 1\n", "Dock\n"), "w.mif:2",
              "at least 2 columns");
  expectError(errorOf("Version 300\nData\nPoint 1 1\n", "Dock\n"), "w.mif:0", "at least 2 columns");
  expectError(errorOf(kBase + "Point 2 2\n", kBaseMid + "Dock\n"), "w.mid:3",
              "row has 1 fields, but Columns (w.mif:3) declares 2");
}

TEST(FloorplanReaderErrors, UnknownRole)
{
  expectError(errorOf(kBase + "Point 2 2\n", kBaseMid + "Charger,C1\n"), "w.mif:9", "unknown role 'Charger'");
  expectError(errorOf(kBase + "Point 2 2\n", kBaseMid + ",C1\n"), "w.mif:9", "unknown role ''");
}

TEST(FloorplanReaderErrors, RoleWithTheWrongGeometry)
{
  expectError(errorOf(kBase + "Region 1\n 3\n1 1\n2 1\n2 2\n", kBaseMid + "Dock,D2\n"), "w.mif:9",
              "a Dock must be a point, not a region");
  expectError(errorOf(kBase + "Line 0 0 1 1\n", kBaseMid + "Room,R\n"), "w.mif:9", "must be a region or a rect");
  expectError(errorOf(kBase + "Ellipse 0 0 1 1\n", kBaseMid + "Room,R\n"), "w.mif:9", "not a ellipse");
  expectError(errorOf(kBase + "Rect 0 0 1 1\n", kBaseMid + "Lane,L\n"), "w.mif:9", "must be a line or a pline");
  expectError(errorOf(kBase + "Point 3 3\n", kBaseMid + "Wall,W\n"), "w.mif:9", "not a point");
  expectError(errorOf(kBase + "Arc 0 0 1 1 0 90\n", kBaseMid + "Obstacle,O\n"), "w.mif:9", "not a arc");
  expectError(errorOf(kBase + "Multipoint 1 2 2\n", kBaseMid + "Loading,L-A\n"), "w.mif:9", "not a multipoint");
  expectError(errorOf(kBase + "Collection 1\n Line 0 0 1 1\n", kBaseMid + "Wall,W\n"), "w.mif:9", "not a collection");
}

TEST(FloorplanReaderErrors, DegeneratePolygon)
{
  expectError(errorOf(kBase + "Region 1\n 3\n1 1\n2 2\n1 1\n", kBaseMid + "Wall,W\n"), "w.mif:9", "degenerate region");
  expectError(errorOf(kBase + "Rect 1 1 1 5\n", kBaseMid + "Obstacle,O\n"), "w.mif:9", "degenerate rect");
}

TEST(FloorplanReaderErrors, StationNames)
{
  expectError(errorOf(kBase + "Point 2 2\n", kBaseMid + "Unloading,\n"), "w.mif:9", "empty station name");
  expectError(errorOf(kBase + "Point 2 2\n", kBaseMid + "Dock,\"  \"\n"), "w.mif:9", "empty station name");
  expectError(errorOf(kBase + "Point 2 2\n", kBaseMid + "Dock,DOCK-1\n"), "w.mif:9",
              "duplicate station name 'DOCK-1' (first at line 8)");
  expectError(errorOf(kBase + "Point 2 2\nPoint 3 3\n", kBaseMid + "Loading,Truck-1\nUnloading,truck-1\n"), "w.mif:10",
              "duplicate station name");
  expectError(errorOf(kBase + "Point 2 2\n", kBaseMid + "Loading,Loading\n"), "w.mif:9",
              "Loading name 'Loading' has no pallet type");
  expectError(errorOf(kBase + "Point 2 2\n", kBaseMid + "Loading,Loading-\n"), "w.mif:9",
              "Loading name 'Loading-' has no pallet type");
}

TEST(FloorplanReaderErrors, StationOutsideRoomsOrInsideObstacles)
{
  expectError(errorOf(kBase + "Point 11 5\n", kBaseMid + "Unloading,Truck-1\n"), "w.mif:9",
              "station 'Truck-1' is outside every Room");
  // The obstacle comes after the station: positions are checked once the whole map is read.
  expectError(errorOf(kBase + "Point 5 5\nEllipse 4 4 6 6\n", kBaseMid + "Loading,Loading-A\nObstacle,Tank\n"),
              "w.mif:9", "station 'Loading-A' is inside an obstacle");
  expectError(errorOf(kHead + "Point 1 1\nRect 0 0 10 10\nRect 0 0 2 2\n", "Dock,D\nRoom,R\nWall,W\n"), "w.mif:7",
              "inside an obstacle");
  // A station in the second room is fine.
  EXPECT_EQ(plan(kBase + "Rect 20 0 30 10\nPoint 25 5\n", kBaseMid + "Room,Annex\nUnloading,T\n").stations.size(), 2u);
}

TEST(FloorplanReaderErrors, CoordinatesAreBoundedByTheRooms)
{
  // Issue 13, finding 3: "Rect 36 5 1e300 7" as an obstacle segfaulted the rasterisation, a Room
  // corner of 1e300 hung the choice of resolution. Both are errors where they are written.
  expectError(errorOf(kBase + "Rect 6 5 1e300 7\n", kBaseMid + "Obstacle,Rack\n"), "w.mif:9",
              "Obstacle 'Rack': vertex (1e+300, 5) lies outside the Rooms (x in [0, 10], y in [0, 10])");
  expectError(errorOf(kBase + "Line 1 1 1 -20\n", kBaseMid + "Wall,W\n"), "w.mif:9", "vertex (1, -20) lies outside");
  expectError(errorOf(kBase + "Pline 3\n1 1\n5 5\n12 5\n", kBaseMid + "Lane,L\n"), "w.mif:9",
              "Lane 'L': vertex (12, 5) lies outside");
  expectError(errorOf(kHead + "Rect 0 0 1e300 10\nPoint 1 1\n", kBaseMid), "w.mif:7",
              "Room vertex (1e+300, 0) is beyond max_coordinate_m (1e+08 m)");
  expectError(errorOf(kHead + "Rect 0 0 10 10\nPoint 1 1\nRect 0 0 20000 10\n", kBaseMid + "Room,Far\n"), "w.mif:9",
              "the Rooms span 20000 m (x in [0, 20000], y in [0, 10]), more than max_room_size_m (10000 m)");
  // On the Rooms' edge is inside; a second Room widens the box; limits are parameters.
  EXPECT_EQ(plan(kBase + "Rect 0 0 10 0.5\nLine 0 10 10 10\n", kBaseMid + "Wall,W1\nWall,W2\n").wall_lines.size(), 1u);
  EXPECT_EQ(plan(kBase + "Rect 20 0 30 10\nRect 12 2 14 4\n", kBaseMid + "Room,Annex\nObstacle,O\n").obstacles.size(),
            1u);
  std::istringstream mif_in(kHead + "Rect 0 0 20000 10\nPoint 1 1\n");
  std::istringstream mid_in(kBaseMid);
  FloorplanLimits wide;
  wide.max_room_size_m = 30000.0;
  EXPECT_EQ(floorplanFromMif(parseMif(mif_in, "w.mif", &mid_in, "w.mid"), wide).rooms.size(), 1u);
  wide.max_room_size_m = 0.0;
  EXPECT_NE(wide.validate(), "");
}

TEST(FloorplanReaderErrors, NoRoomOrNoDock)
{
  expectError(errorOf(kHead + "Point 1 1\n", "Dock,D\n"), "w.mif:0", "no Room");
  expectError(errorOf(kHead + "Rect 0 0 10 10\nPoint 1 1\n", "Room,R\nUnloading,T\n"), "w.mif:0", "no Dock");
  // Only labels with a room role do not make a room.
  expectError(errorOf(kHead + "Text \"Room\" 0 0 10 10\nPoint 1 1\n", "Room,R\nDock,D\n"), "w.mif:0", "no Room");
}

TEST(FloorplanReaderErrors, CoordinatesNotInMetres)
{
  const std::string mif =
    "Version 300\nDelimiter \",\"\nCoordSys Earth Projection 1, 104\nColumns 2\n"
    "  Role Char(20)\n  Name Char(40)\nData\nRect 0 0 10 10\nPoint 1 1\n";
  expectError(errorOf(mif, kBaseMid), "w.mif:3", "coordinates are not in metres");
  // Centimetres are converted, so they are fine.
  const std::string cm =
    "Version 300\nDelimiter \",\"\nCoordSys NonEarth Units \"cm\"\nColumns 2\n"
    "  Role Char(20)\n  Name Char(40)\nData\nRect 0 0 1000 1000\nPoint 100 100\n";
  const Floorplan f = plan(cm, kBaseMid);
  expectPoint(f.stations.at(0).position, 1, 1);
  expectPoint(f.rooms.at(0)[2], 10, 10);
}

TEST(FloorplanReaderErrors, CorpusFilesAreNotFloorplans)
{
  const std::string dir = data("mif-corpus/");
  expectError(fileError(dir + "all_geoms.mif"), dir + "all_geoms.mif:0", "no MID file");
  expectError(fileError(dir + "multilinemid.mif"), dir + "multilinemid.mif:5", "coordinates are not in metres");
  expectError(fileError(dir + "single_field.mif"), dir + "single_field.mif:4", "at least 2 columns");
  expectError(fileError(dir + "missing.mif"), dir + "missing.mif:0", "cannot open");
}

}  // namespace
}  // namespace map_processing
