#include "map_processing/floorplan_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

#include "map_processing/mif_lexer.h"
#include "map_processing/parse_error.h"

namespace map_processing
{
namespace
{
using detail::toLower;
using detail::trim;

double signedArea(const Polygon& polygon)
{
  double twice = 0.0;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
    twice += cross(polygon[j], polygon[i]);
  return 0.5 * twice;
}

bool samePoint(Point2 a, Point2 b)
{
  return a.x == b.x && a.y == b.y;
}

std::string number(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string pointText(Point2 p)
{
  return "(" + number(p.x) + ", " + number(p.y) + ")";
}

/// An axis-aligned box, grown point by point.
struct Box
{
  Point2 min{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Point2 max{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};

  void add(Point2 p)
  {
    min = {std::min(min.x, p.x), std::min(min.y, p.y)};
    max = {std::max(max.x, p.x), std::max(max.y, p.y)};
  }
  bool contains(Point2 p) const { return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y; }
  std::string text() const
  {
    return "x in [" + number(min.x) + ", " + number(max.x) + "], y in [" + number(min.y) + ", " + number(max.y) + "]";
  }
};

/// Builds a floorplan object by object; errors name the MIF file.
class FloorplanBuilder
{
public:
  FloorplanBuilder(const MifFile& mif, const FloorplanLimits& limits) : mif_(mif), limits_(limits)
  {
    plan_.source = mif.mif_path;
  }

  Floorplan build()
  {
    if (!mif_.metres)
      fail(mif_.coordsys_line, "coordinates are not in metres (" + mif_.coordsys + ")");
    if (mif_.mid_path.empty())
      fail(0, "no MID file: the floorplan needs each object's role and name");
    if (mif_.columns.size() < 2)
      fail(mif_.columns_line,
           "the MID needs at least 2 columns (role, name), Columns declares " + std::to_string(mif_.columns.size()));
    for (const MifObject& object : mif_.objects)
      addObject(object);
    if (plan_.rooms.empty())
      fail(0, "no Room");
    checkRooms();
    for (const MifObject& object : mif_.objects)
      checkInsideRooms(object);
    for (const Station& station : plan_.stations)
      checkPosition(station);
    if (std::none_of(plan_.stations.begin(), plan_.stations.end(),
                     [](const Station& s) { return s.kind == StationKind::Dock; }))
      fail(0, "no Dock");
    return plan_;
  }

private:
  [[noreturn]] void fail(int line, const std::string& what) const { throw ParseError(mif_.mif_path, line, what); }

  void addObject(const MifObject& object)
  {
    // Labels: whatever their role says, they are not part of the map.
    if (object.kind == MifKind::None || object.kind == MifKind::Text)
      return;
    if (object.fields.size() < 2)
      fail(object.line,
           "the MID row (" + mif_.mid_path + ":" + std::to_string(object.mid_line) + ") needs a role and a name");
    const std::string role = toLower(trim(object.fields[0]));
    const std::string name = trim(object.fields[1]);
    const MifKind kind = object.kind;
    const auto wrongKind = [&](const char* allowed)
    { fail(object.line, "a " + trim(object.fields[0]) + " must be " + allowed + ", not a " + kindName(kind)); };
    if (role == "room")
    {
      if (kind != MifKind::Region && kind != MifKind::Rect)
        wrongKind("a region or a rect");
      addPolygons(object, plan_.rooms);
      room_lines_.resize(plan_.rooms.size(), object.line);
    }
    else if (role == "wall" || role == "obstacle")
    {
      if (kind == MifKind::Region || kind == MifKind::Rect || kind == MifKind::RoundRect || kind == MifKind::Ellipse)
        addPolygons(object, plan_.obstacles);
      else if (kind == MifKind::Line || kind == MifKind::Pline)
        plan_.wall_lines.insert(plan_.wall_lines.end(), object.parts.begin(), object.parts.end());
      else
        wrongKind("a region, rect, roundrect, ellipse, line or pline");
    }
    else if (role == "lane")
    {
      if (kind != MifKind::Line && kind != MifKind::Pline)
        wrongKind("a line or a pline");
      plan_.lanes.insert(plan_.lanes.end(), object.parts.begin(), object.parts.end());
    }
    else if (role == "loading" || role == "unloading" || role == "dock")
    {
      if (kind != MifKind::Point)
        wrongKind("a point");
      addStation(object, role, name);
    }
    else
    {
      fail(object.line, "unknown role '" + trim(object.fields[0]) +
                          "' (expected Room, Wall, Obstacle, Loading, Unloading, Dock or Lane)");
    }
  }

  void addPolygons(const MifObject& object, std::vector<Polygon>& out) const
  {
    for (Polygon polygon : object.parts)
    {
      // The closing edge is implied in a Polygon, so a repeated first point goes.
      while (polygon.size() > 1 && samePoint(polygon.front(), polygon.back()))
        polygon.pop_back();
      if (polygon.size() < 3 || signedArea(polygon) == 0.0)
        fail(object.line, std::string("degenerate ") + kindName(object.kind) + ": a polygon without area");
      out.push_back(std::move(polygon));
    }
  }

  void addStation(const MifObject& object, const std::string& role, const std::string& name)
  {
    Station station;
    station.kind =
      role == "loading" ? StationKind::Loading : (role == "unloading" ? StationKind::Unloading : StationKind::Dock);
    station.name = name;
    station.position = object.parts.at(0).at(0);
    station.line = object.line;
    if (name.empty())
      fail(object.line, "empty station name");
    if (station.kind == StationKind::Loading)
    {
      const std::size_t dash = name.rfind('-');
      if (dash == std::string::npos || dash + 1 == name.size())
        fail(object.line, "Loading name '" + name + "' has no pallet type (expected e.g. 'Loading-A')");
      station.pallet_type = name.substr(dash + 1);
    }
    const auto inserted = names_.emplace(toLower(name), object.line);
    if (!inserted.second)
      fail(object.line,
           "duplicate station name '" + name + "' (first at line " + std::to_string(inserted.first->second) + ")");
    plan_.stations.push_back(station);
  }

  void checkPosition(const Station& station) const
  {
    const Point2 p = station.position;
    if (std::none_of(plan_.rooms.begin(), plan_.rooms.end(), [&](const Polygon& r) { return insidePolygon(p, r); }))
      fail(station.line, "station '" + station.name + "' is outside every Room");
    if (std::any_of(plan_.obstacles.begin(), plan_.obstacles.end(),
                    [&](const Polygon& o) { return insidePolygon(p, o); }))
      fail(station.line, "station '" + station.name + "' is inside an obstacle");
  }

  /// The Rooms within limits_: what the raster covers, so how much memory it takes.
  void checkRooms()
  {
    for (std::size_t r = 0; r < plan_.rooms.size(); ++r)
      for (const Point2& p : plan_.rooms[r])
      {
        if (!(std::fabs(p.x) <= limits_.max_coordinate_m && std::fabs(p.y) <= limits_.max_coordinate_m))
          fail(room_lines_[r], "Room vertex " + pointText(p) + " is beyond max_coordinate_m (" +
                                 number(limits_.max_coordinate_m) + " m)");
        rooms_box_.add(p);
      }
    const double size = std::max(rooms_box_.max.x - rooms_box_.min.x, rooms_box_.max.y - rooms_box_.min.y);
    if (!(size <= limits_.max_room_size_m))
    {
      // Name the Room that stretches the box most.
      std::size_t widest = 0;
      double widest_size = -1.0;
      for (std::size_t r = 0; r < plan_.rooms.size(); ++r)
      {
        Box box;
        for (const Point2& p : plan_.rooms[r])
          box.add(p);
        const double room_size = std::max(box.max.x - box.min.x, box.max.y - box.min.y);
        if (room_size > widest_size)
        {
          widest = r;
          widest_size = room_size;
        }
      }
      fail(room_lines_[widest], "the Rooms span " + number(size) + " m (" + rooms_box_.text() +
                                  "), more than max_room_size_m (" + number(limits_.max_room_size_m) + " m)");
    }
  }

  /// Walls, obstacles and lanes lie where the floor is: outside the Rooms' bounding box nothing is
  /// free space, and a number there (1e300) would only overflow the raster's indices. (Stations
  /// must even lie inside a Room: checkPosition.)
  void checkInsideRooms(const MifObject& object) const
  {
    if (object.kind == MifKind::None || object.kind == MifKind::Text)
      return;
    const std::string role = toLower(trim(object.fields[0]));
    if (role != "wall" && role != "obstacle" && role != "lane")
      return;
    for (const Polyline& part : object.parts)
      for (const Point2& p : part)
        if (!rooms_box_.contains(p))
          fail(object.line, trim(object.fields[0]) + " '" + trim(object.fields[1]) + "': vertex " + pointText(p) +
                              " lies outside the Rooms (" + rooms_box_.text() + ")");
  }

  const MifFile& mif_;
  FloorplanLimits limits_;
  Floorplan plan_;
  std::vector<int> room_lines_;  ///< MIF line of each room
  Box rooms_box_;
  std::map<std::string, int> names_;  ///< lower-case station name -> MIF line
};

}  // namespace

std::string FloorplanLimits::validate() const
{
  if (!(max_room_size_m > 0.0) || !std::isfinite(max_room_size_m))
    return "max_room_size_m: must be a positive finite number of metres";
  if (!(max_coordinate_m > 0.0) || !std::isfinite(max_coordinate_m))
    return "max_coordinate_m: must be a positive finite number of metres";
  return "";
}

Floorplan floorplanFromMif(const MifFile& mif, const FloorplanLimits& limits)
{
  const std::string invalid = limits.validate();
  if (!invalid.empty())
    throw std::invalid_argument("floorplan limits: " + invalid);
  return FloorplanBuilder(mif, limits).build();
}

Floorplan readFloorplan(const std::string& mif_path, const FloorplanLimits& limits)
{
  return floorplanFromMif(readMif(mif_path), limits);
}

}  // namespace map_processing
