#pragma once
/// Reader of MapInfo Interchange Format files (.mif geometry with its .mid attribute table).
#include <array>
#include <cstddef>
#include <istream>
#include <string>
#include <vector>

#include "map_processing/geometry.h"

namespace map_processing
{
/// The MIF object keywords. Finer than GDAL's geometry types: Rect, RoundRect and Ellipse are
/// all polygons to GDAL, Arc is a line, Text is a point.
enum class MifKind
{
  None,
  Point,
  Line,
  Pline,
  Region,
  Rect,
  RoundRect,
  Ellipse,
  Arc,
  Text,
  Multipoint,
  Collection
};

/// Lower-case name of a kind: "none", "point", "line", "pline", "region", "rect", "roundrect",
/// "ellipse", "arc", "text", "multipoint" or "collection".
const char* kindName(MifKind kind);

/// One column of the attribute table, as declared after `Columns n`.
struct MifColumn
{
  std::string name;  ///< e.g. "Name"
  std::string type;  ///< as written, e.g. "Char(51)", "Logical", "Decimal(10,2)"
};

/// One object of the MIF's Data section with its MID row.
struct MifObject
{
  MifKind kind = MifKind::None;
  int line = 0;  ///< MIF line of the object keyword (1-based)
  /// Geometry, in map coordinates (Transform and unit conversion applied):
  /// point, text (centre of its box): one part of one point; line: one part of 2 points;
  /// pline: one part per section; region: one part per polygon, as written (closed or not);
  /// rect, roundrect: one part of the 4 corners (closing edge implied); ellipse: 32 points
  /// around it; arc: a polyline from its start angle counter-clockwise to its end angle;
  /// multipoint: one part of all its points; collection: the parts of its members in order;
  /// none: no parts.
  std::vector<Polyline> parts;
  bool multiple = false;            ///< Pline written as `Pline Multiple k` (GDAL: multiline)
  std::string text;                 ///< Text objects: the string as written, without quotes
  std::vector<std::string> fields;  ///< MID row, one string per field; empty without a MID
  int mid_line = 0;                 ///< MID line where the row starts; 0 without a MID

  /// Number of points over all parts.
  std::size_t pointCount() const;
};

/// A whole MIF/MID pair.
struct MifFile
{
  std::string mif_path;  ///< name used in messages
  std::string mid_path;  ///< empty when there was no MID
  int version = 0;
  std::string charset;
  char delimiter = '\t';
  std::string coordsys;   ///< the CoordSys clause as written (lines joined by a blank), empty if none
  int coordsys_line = 0;  ///< MIF line of CoordSys, 0 if none
  /// True when coordinates are metres: no CoordSys, or NonEarth with units m, cm, mm, km, in, ft,
  /// yd, mi or nmi (converted to metres). Earth and other systems keep their coordinates as
  /// given and set this false.
  bool metres = true;
  std::string units;  ///< NonEarth `Units` as written ("m"), empty otherwise
  bool has_bounds = false;
  Point2 bounds_min;  ///< CoordSys Bounds, converted like the coordinates (not transformed)
  Point2 bounds_max;
  /// Transform mx, my, dx, dy: a file coordinate x becomes mx * x + dx (before the unit
  /// conversion). A multiplier of 0 is taken as 1, as GDAL does.
  std::array<double, 4> transform{{1.0, 1.0, 0.0, 0.0}};
  int columns_line = 0;  ///< MIF line of Columns, 0 if none
  std::vector<MifColumn> columns;
  std::vector<MifObject> objects;  ///< in file order
};

/// Parses a MIF and, if mid is not null, its MID. Names are for messages only.
/// Throws ParseError (file:line, 1-based lines of the file concerned) on malformed input; never
/// allocates on a declared count before the data it announces has been read.
MifFile parseMif(std::istream& mif, const std::string& mif_name, std::istream* mid, const std::string& mid_name);

/// Reads X.mif and, if it exists, X.mid (or X.MID) beside it. Without a MID the objects have no
/// fields. Throws ParseError(path, 0, "cannot open") if the MIF cannot be read.
MifFile readMif(const std::string& mif_path);

/// One line per object, in file order: "<index> <kind> <points>" then, if the object has MID
/// fields, a blank and the fields joined by TAB. Line breaks, carriage returns and tabs inside a
/// field are written as the two characters "\n", "\r" and "\t".
std::string describeObjects(const MifFile& file);

}  // namespace map_processing
