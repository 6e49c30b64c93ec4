#pragma once
/// A warehouse floorplan: what the MIF/MID conventions of ARCHITECTURE.md describe.
#include <string>
#include <vector>

#include "map_processing/geometry.h"

namespace map_processing
{
enum class StationKind
{
  Loading,    ///< produces pallets of one type ("Loading-A" produces type "A")
  Unloading,  ///< a truck ("Truck-1")
  Dock        ///< a vehicle's parking; vehicle i starts at the i-th dock (file order)
};

/// A point of interest a vehicle drives to.
struct Station
{
  StationKind kind = StationKind::Dock;
  std::string name;         ///< as written in the MID, e.g. "Loading-A"
  std::string pallet_type;  ///< Loading only: the part after the last '-'
  Point2 position;
  int line = 0;  ///< MIF line of the object, for error messages
};

/// Everything the lane graph is built from.
struct Floorplan
{
  std::string source;                ///< file name, for messages
  std::vector<Polygon> rooms;        ///< floor regions: outside them is blocked
  std::vector<Polygon> obstacles;    ///< walls and obstacles given as areas
  std::vector<Polyline> wall_lines;  ///< walls and obstacles given as lines (zero width)
  std::vector<Station> stations;     ///< in file order
  std::vector<Polyline> lanes;       ///< explicit lanes; empty: generate them
};

}  // namespace map_processing
