#pragma once
/// Turns a MIF/MID pair into a Floorplan, by the conventions of ARCHITECTURE.md.
#include <string>

#include "map_processing/floorplan.h"
#include "map_processing/mif_reader.h"

namespace map_processing
{
/// How large a floorplan may be: every number of the map ends up in a raster and in integer cell
/// indices, so one of 1e300 must be refused where it is written, not crash or hang the pipeline.
struct FloorplanLimits
{
  double max_room_size_m = 10000.0;  ///< largest width or height of the Rooms' bounding box
  double max_coordinate_m = 1e8;     ///< largest |x| or |y| of a Room (projected coordinates fit)

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

/// Builds a floorplan from a parsed MIF/MID. The MID's first column is each object's role
/// (case-insensitive), the second its name:
/// - Room: Region or Rect, the floor (outside every room is blocked);
/// - Wall, Obstacle: Region, Rect, RoundRect or Ellipse (areas) or Line, Pline (zero-width lines);
/// - Loading: Point, named "<name>-<pallet type>"; Unloading: Point (a truck); Dock: Point;
/// - Lane: Line or Pline, an explicit lane.
/// None and Text objects are ignored whatever their role. Region polygons written closed lose
/// their repeated last point. Throws ParseError (MIF file and the object's MIF line; line 0 for
/// what concerns the file as a whole) for: no MID, fewer than 2 columns, a row with fewer than 2
/// fields, an unknown role, a role with the wrong kind of object, a degenerate polygon, an empty
/// or duplicate (case-insensitive) station name, a Loading name without a pallet type, a station
/// outside every room or inside an obstacle, no Room, no Dock, coordinates not in metres, a Room
/// beyond limits, a vertex of any other object outside the Rooms' bounding box.
/// @throws std::invalid_argument if limits are invalid
Floorplan floorplanFromMif(const MifFile& mif, const FloorplanLimits& limits = FloorplanLimits());

/// readMif(mif_path) then floorplanFromMif().
Floorplan readFloorplan(const std::string& mif_path, const FloorplanLimits& limits = FloorplanLimits());

}  // namespace map_processing
