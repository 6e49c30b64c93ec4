#include "map_processing/movingai.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "map_processing/floorplan_reader.h"
#include "map_processing/mif_reader.h"
#include "map_processing/parse_error.h"

namespace map_processing
{
namespace
{
std::vector<std::string> lines(const std::string& text)
{
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
  {
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    out.push_back(line);
  }
  return out;
}

/// "height 21" -> 21; throws naming the line.
int headerNumber(const std::vector<std::string>& text, std::size_t& at, const std::string& key, const std::string& file)
{
  const int line = static_cast<int>(at) + 1;
  if (at >= text.size())
    throw ParseError(file, line, "expected '" + key + " N', found the end of the file");
  std::istringstream in(text[at]);
  std::string word, rest;
  long value = 0;
  if (!(in >> word) || word != key || !(in >> value) || (in >> rest))
    throw ParseError(file, line, "expected '" + key + " N', found '" + text[at] + "'");
  if (value < 1 || value > 100000)
    throw ParseError(file, line, key + " must be in 1..100000, not " + std::to_string(value));
  ++at;
  return static_cast<int>(value);
}

std::string printable(char c)
{
  if (c >= 32 && c < 127)
    return std::string("'") + c + "'";
  char code[16];
  std::snprintf(code, sizeof code, "byte 0x%02x", static_cast<unsigned char>(c));
  return code;
}

std::string fixed(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

bool isPickup(char m)
{
  return m == 'p' || m == 's' || m == 'a';
}
bool isDelivery(char m)
{
  return m == 'd' || m == 's' || m == 'a';
}

}  // namespace

bool GridMap::free(int r, int c) const
{
  if (r < 0 || c < 0 || r >= height || c >= width)
    return false;
  const char t = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
  return t == '.' || t == 'G' || t == 'S';
}

GridMap readMovingAiMap(const std::string& text, const std::string& file, long max_cells)
{
  const std::vector<std::string> in = lines(text);
  std::size_t at = 0;
  if (at < in.size() && in[at].rfind("type", 0) == 0)
    ++at;  // "type octile": the MovingAI header's first line, about diagonal moves we do not take
  GridMap map;
  map.height = headerNumber(in, at, "height", file);
  map.width = headerNumber(in, at, "width", file);
  if (static_cast<long>(map.height) * map.width > max_cells)
    throw ParseError(file, static_cast<int>(at),
                     std::to_string(map.width) + " x " + std::to_string(map.height) + " cells: more than " +
                       std::to_string(max_cells));
  if (at >= in.size() || in[at] != "map")
    throw ParseError(file, static_cast<int>(at) + 1, "expected 'map'");
  ++at;
  for (int r = 0; r < map.height; ++r, ++at)
  {
    const int line = static_cast<int>(at) + 1;
    if (at >= in.size())
      throw ParseError(file, line,
                       "the map has " + std::to_string(r) + " rows, its header says " + std::to_string(map.height));
    const std::string& row = in[at];
    if (static_cast<int>(row.size()) != map.width)
      throw ParseError(
        file, line, "a row of " + std::to_string(row.size()) + " cells, the header says " + std::to_string(map.width));
    for (std::size_t c = 0; c < row.size(); ++c)
      if (std::string(".G@OTSW").find(row[c]) == std::string::npos)
        throw ParseError(file, line,
                         "column " + std::to_string(c + 1) + ": " + printable(row[c]) +
                           " is not a MovingAI terrain (. G S free, @ O T W blocked)");
    map.rows.push_back(row);
  }
  for (; at < in.size(); ++at)
    if (!in[at].empty())
      throw ParseError(file, static_cast<int>(at) + 1, "more rows than the header's " + std::to_string(map.height));
  return map;
}

std::vector<std::string> readTaskMarks(const std::string& text, const std::string& file, const GridMap& map)
{
  std::vector<std::string> in = lines(text);
  while (!in.empty() && in.back().empty())
    in.pop_back();
  if (static_cast<int>(in.size()) != map.height)
    throw ParseError(file, static_cast<int>(in.size()),
                     std::to_string(in.size()) + " rows, the map has " + std::to_string(map.height));
  for (int r = 0; r < map.height; ++r)
  {
    std::string& row = in[static_cast<std::size_t>(r)];
    if (static_cast<int>(row.size()) != map.width)
      throw ParseError(file, r + 1,
                       "a row of " + std::to_string(row.size()) + " cells, the map has " + std::to_string(map.width));
    for (int c = 0; c < map.width; ++c)
    {
      char& m = row[static_cast<std::size_t>(c)];
      const std::string where = "column " + std::to_string(c + 1) + ": ";
      if (m == '@')
        m = 'T';
      if (std::string(".Tpdsea").find(m) == std::string::npos)
        throw ParseError(file, r + 1, where + printable(m) + " is not a task mark (T @ . p d s e a)");
      if ((m == 'T') != !map.free(r, c))
        throw ParseError(file, r + 1,
                         where + (m == 'T' ? "blocked here, free in the map" : "free here, blocked in the map"));
    }
  }
  return in;
}

std::vector<std::string> defaultTaskMarks(const GridMap& map)
{
  std::vector<std::string> marks(static_cast<std::size_t>(map.height),
                                 std::string(static_cast<std::size_t>(map.width), '.'));
  int first = map.width, last = -1;
  for (int r = 0; r < map.height; ++r)
    for (int c = 0; c < map.width; ++c)
      if (map.free(r, c))
      {
        first = std::min(first, c);
        last = std::max(last, c);
      }
  for (int r = 0; r < map.height; ++r)
    for (int c = 0; c < map.width; ++c)
    {
      char& m = marks[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      if (!map.free(r, c))
      {
        m = 'T';
        continue;
      }
      const bool shelf_face = (r > 0 && !map.free(r - 1, c)) || (r + 1 < map.height && !map.free(r + 1, c)) ||
                              (c > 0 && !map.free(r, c - 1)) || (c + 1 < map.width && !map.free(r, c + 1));
      if (shelf_face)
        m = 's';
      else if (c == first || c == last)
        m = 'e';
    }
  return marks;
}

GridFloorplan gridFloorplan(const GridMap& map, const std::vector<std::string>& marks, double cell_m)
{
  if (!(cell_m > 0.0) || !(cell_m < 1000.0))
    throw std::invalid_argument("cell size must be in (0, 1000) m, not " + std::to_string(cell_m));
  GridFloorplan out;
  const double width = map.width * cell_m, height = map.height * cell_m;
  std::ostringstream mif, mid;
  mif << "Version 300\nCharset \"Neutral\"\nDelimiter \",\"\nCoordSys NonEarth Units \"m\"\nColumns 2\n"
         "  Role Char(16)\n  Name Char(32)\nData\n";
  mif << "Region 1\n  4\n0 0\n"
      << fixed(width) << " 0\n"
      << fixed(width) << " " << fixed(height) << "\n0 " << fixed(height) << "\n";
  mid << "\"Room\",\"Grid\"\n";
  const auto x = [&](double c) { return fixed((c + 0.5) * cell_m); };
  const auto y = [&](double r) { return fixed((map.height - r - 0.5) * cell_m); };
  // Blocked cells: each run in a row one rectangle.
  for (int r = 0; r < map.height; ++r)
    for (int c = 0; c < map.width;)
    {
      if (map.free(r, c))
      {
        ++c;
        continue;
      }
      int end = c;
      while (end < map.width && !map.free(r, end))
        ++end;
      mif << "Rect " << fixed(c * cell_m) << " " << fixed((map.height - r - 1) * cell_m) << " " << fixed(end * cell_m)
          << " " << fixed((map.height - r) * cell_m) << "\n";
      mid << "\"Obstacle\",\"r" << r << " c" << c << "-" << end - 1 << "\"\n";
      c = end;
    }
  // Lanes through the free runs of every row and every column; a cell on none cannot be reached.
  std::vector<std::vector<char>> on_lane(static_cast<std::size_t>(map.height),
                                         std::vector<char>(static_cast<std::size_t>(map.width), 0));
  for (int axis = 0; axis < 2; ++axis)
  {
    const int lines_count = axis == 0 ? map.height : map.width, length = axis == 0 ? map.width : map.height;
    for (int k = 0; k < lines_count; ++k)
      for (int i = 0; i < length;)
      {
        const auto freeAt = [&](int j) { return axis == 0 ? map.free(k, j) : map.free(j, k); };
        if (!freeAt(i))
        {
          ++i;
          continue;
        }
        int end = i;
        while (end < length && freeAt(end))
          ++end;
        if (end - i >= 2)
        {
          if (axis == 0)
            mif << "Line " << x(i) << " " << y(k) << " " << x(end - 1) << " " << y(k) << "\n";
          else
            mif << "Line " << x(k) << " " << y(i) << " " << x(k) << " " << y(end - 1) << "\n";
          mid << "\"Lane\",\"" << (axis == 0 ? "row " : "column ") << k << "\"\n";
          for (int j = i; j < end; ++j)
            (axis == 0 ? on_lane[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)]
                       : on_lane[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)]) = 1;
        }
        i = end;
      }
  }
  for (int r = 0; r < map.height; ++r)
    for (int c = 0; c < map.width; ++c)
    {
      const char m = marks[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      if (m == '.' || m == 'T')
        continue;
      if (!on_lane[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)])
      {
        ++out.cells_left_out;
        continue;
      }
      const bool both = isPickup(m) && isDelivery(m);
      out.both_split += both;
      std::string role, name;
      if (isPickup(m) && (!both || (r + c) % 2 == 0))
      {
        role = "Loading";
        name = "Loading-P" + std::to_string(++out.loading);
      }
      else if (isDelivery(m))
      {
        role = "Unloading";
        name = "D" + std::to_string(++out.unloading);
      }
      else
      {
        role = "Dock";
        name = "Dock-" + std::to_string(++out.docks);
      }
      mif << "Point " << x(c) << " " << y(r) << "\n";
      mid << "\"" << role << "\",\"" << name << "\"\n";
    }
  if (out.loading == 0 || out.unloading == 0 || out.docks == 0)
    throw std::invalid_argument("the grid's marks give " + std::to_string(out.loading) + " pickup, " +
                                std::to_string(out.unloading) + " delivery and " + std::to_string(out.docks) +
                                " endpoint cells on lanes: a floorplan needs at least one of each");
  out.mif = mif.str();
  out.mid = mid.str();
  return out;
}

Floorplan toFloorplan(const GridFloorplan& plan, const std::string& name)
{
  std::istringstream mif(plan.mif), mid(plan.mid);
  return floorplanFromMif(parseMif(mif, name + ".mif", &mid, name + ".mid"));
}

}  // namespace map_processing
