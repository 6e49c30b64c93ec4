#pragma once
/// The MAPF community's grid maps as floorplans: a MovingAI `.map` (Sturtevant's benchmark format) and, optionally,
/// pibt2's `.map.pd` task marks, turned into a MIF/MID floorplan with lanes, stations and docks, so that the same
/// system runs on the maps the MAPF planners publish results for.
///
/// The floorplan: one Room over the whole grid, every blocked cell an Obstacle (runs of them in a row as one
/// rectangle), a two-way Lane through the cell centres of every run of two or more free cells in a row and in a
/// column (the lane builder splits them where they cross: the grid's 4-neighbour graph), and the stations on cell
/// centres: pickup cells are Loading stations (`Loading-P<n>`, pallet type `P<n>`, one type per cell: a MAPD task
/// is a pallet of one pickup cell's type to one delivery cell), delivery cells Unloading stations (`D<n>`), endpoints
/// Docks (`Dock-<n>`, where the vehicles start and rest). Numbered row by row from the top.
#include <string>
#include <vector>

#include "map_processing/floorplan.h"

namespace map_processing
{
struct GridMap
{
  int width = 0, height = 0;
  std::vector<std::string> rows;  ///< rows[r][c], r = 0 the top row as the file has it
  /// MovingAI's terrain: '.', 'G' and 'S' may be driven; '@', 'O', 'T' and 'W' may not.
  bool free(int r, int c) const;
};

/// A .map file's text: "type <name>" (optional), "height H", "width W", "map", then H rows of W characters.
/// @throws ParseError "file:line: what is wrong" (a missing or bad header line, a row of another width, too few or
/// too many rows, an unknown character, a grid over max_cells cells).
GridMap readMovingAiMap(const std::string& text, const std::string& file, long max_cells = 4000000);

/// Per cell, what the tasks may do there (pibt2's .map.pd letters).
enum class CellMark : char
{
  None = '.',
  Obstacle = 'T',
  Pickup = 'p',
  Delivery = 'd',
  Both = 's',      ///< pickup and delivery
  Endpoint = 'e',  ///< a place to rest, no task
  All = 'a'        ///< pickup, delivery and endpoint
};

/// A .map.pd's text: the map's height rows of its width characters, 'T' or '@' where the map is blocked and one of
/// ". p d s e a" where it is free. @throws ParseError naming the file, row (its line) and column.
std::vector<std::string> readTaskMarks(const std::string& text, const std::string& file, const GridMap& map);

/// Without a .pd: every free cell beside a blocked one (a shelf's face) is 's', and the free cells of the
/// leftmost and rightmost columns with any free cell are endpoints 'e' where they are not task cells.
std::vector<std::string> defaultTaskMarks(const GridMap& map);

struct GridFloorplan
{
  std::string mif, mid;
  int loading = 0, unloading = 0, docks = 0;
  /// Cells marked for a task or a rest that no lane reaches (a free cell with no free neighbour): left out.
  int cells_left_out = 0;
  /// A cell both pickup and delivery ('s', 'a') can be only one station here (a node has one kind): such cells are
  /// pickups and deliveries alternately, in a checkerboard (even r + c: pickup), so either kind is spread over the
  /// whole map. How many were so split.
  int both_split = 0;
};

/// The floorplan of the grid at cell_m metres per cell (x to the right, y up: row r's centre at
/// (height - r - 0.5) * cell_m). @throws std::invalid_argument if cell_m is not positive, or the marks give no
/// Loading, Unloading or Dock station (a floorplan needs one of each).
GridFloorplan gridFloorplan(const GridMap& map, const std::vector<std::string>& marks, double cell_m);

/// The floorplan as floorplan_reader.h reads it from files (named name.mif and name.mid in errors), without the
/// files: what map_tool --movingai writes, for the tests and benchmarks that build it at once.
Floorplan toFloorplan(const GridFloorplan& plan, const std::string& name);

}  // namespace map_processing
