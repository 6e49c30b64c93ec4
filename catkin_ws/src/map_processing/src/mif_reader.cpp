#include "map_processing/mif_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>
#include <system_error>
#include <utility>

#include "map_processing/mid_reader.h"
#include "map_processing/mif_lexer.h"
#include "map_processing/parse_error.h"

namespace map_processing
{
namespace
{
using detail::integerOf;
using detail::isWord;
using detail::numberOf;
using detail::startsWithLetter;
using detail::toLower;
using detail::trim;

constexpr int kEllipsePoints = 32;
constexpr double kArcStepDegrees = 360.0 / kEllipsePoints;
constexpr double kPi = 3.14159265358979323846;

/// The value paired with word, compared in lower case, in table; fallback if none is.
template <typename Value, std::size_t N>
Value lookUp(const std::pair<const char*, Value> (&table)[N], const std::string& word, Value fallback)
{
  const std::string lower = toLower(word);
  for (const auto& entry : table)
  {
    if (lower == entry.first)
      return entry.second;
  }
  return fallback;
}

/// True when word, in lower case, is one of words.
template <std::size_t N>
bool isOneOf(const std::string& word, const char* const (&words)[N])
{
  const std::string lower = toLower(word);
  return std::any_of(std::begin(words), std::end(words), [&](const char* w) { return lower == w; });
}

enum class HeaderKey
{
  Version,
  Charset,
  Delimiter,
  Unique,
  Index,
  CoordSys,
  Transform,
  Columns,
  Data,
  Unknown
};

HeaderKey headerKey(const MifToken& token)
{
  if (token.type != MifTokenType::Word)
    return HeaderKey::Unknown;
  constexpr std::pair<const char*, HeaderKey> keys[] = {
    {"version", HeaderKey::Version},     {"charset", HeaderKey::Charset}, {"delimiter", HeaderKey::Delimiter},
    {"unique", HeaderKey::Unique},       {"index", HeaderKey::Index},     {"coordsys", HeaderKey::CoordSys},
    {"transform", HeaderKey::Transform}, {"columns", HeaderKey::Columns}, {"data", HeaderKey::Data}};
  return lookUp(keys, token.text, HeaderKey::Unknown);
}

std::optional<MifKind> objectKind(const MifToken& token)
{
  if (token.type != MifTokenType::Word)
    return std::nullopt;
  const std::string word = toLower(token.text);
  constexpr MifKind kinds[] = {MifKind::None,   MifKind::Point, MifKind::Line,       MifKind::Pline,
                               MifKind::Region, MifKind::Rect,  MifKind::RoundRect,  MifKind::Ellipse,
                               MifKind::Arc,    MifKind::Text,  MifKind::Multipoint, MifKind::Collection};
  for (MifKind kind : kinds)
  {
    if (word == kindName(kind))
      return kind;
  }
  return std::nullopt;
}

bool headerKeyword(const MifToken& token)
{
  return headerKey(token) != HeaderKey::Unknown;
}

bool isClauseKeyword(const std::string& text)
{
  constexpr const char* clauses[] = {"pen",  "brush",   "symbol",  "center", "smooth",
                                     "font", "spacing", "justify", "angle",  "label"};
  return isOneOf(text, clauses);
}

bool isColumnType(const MifToken& token)
{
  constexpr const char* types[] = {"char",  "integer", "smallint", "largeint", "decimal",
                                   "float", "date",    "datetime", "time",     "logical"};
  return token.type == MifTokenType::Word && isOneOf(token.text, types);
}

bool isColumnLine(const std::vector<MifToken>& tokens)
{
  return tokens.size() >= 2 && (tokens[0].type == MifTokenType::Word || tokens[0].type == MifTokenType::String) &&
         isColumnType(tokens[1]);
}

/// Metres per unit for the NonEarth units that convert by a factor; 0 for others.
double metresPerUnit(const std::string& units)
{
  constexpr std::pair<const char*, double> table[] = {
    {"m", 1.0},     {"cm", 0.01},   {"mm", 0.001},    {"km", 1000.0},  {"in", 0.0254},
    {"ft", 0.3048}, {"yd", 0.9144}, {"mi", 1609.344}, {"nmi", 1852.0}, {"survey ft", 1200.0 / 3937.0}};
  return lookUp(table, units, 0.0);
}

/// Reads the header and the Data section of one MIF into a MifFile.
class MifParser
{
public:
  MifParser(std::istream& in, const std::string& name, MifFile& file) : lexer_(in), name_(name), file_(file) {}

  void parseHeader()
  {
    bool seen_columns = false;
    while (const MifToken* next = lexer_.peek())
    {
      const HeaderKey key = headerKey(*next);
      const std::vector<MifToken> tokens = lexer_.takeLine();
      const MifToken& head = tokens.front();
      switch (key)
      {
        case HeaderKey::Version:
          file_.version = static_cast<int>(integerArgument(tokens, "version", 1000000));
          break;
        case HeaderKey::Charset:
          file_.charset = stringArgument(tokens);
          break;
        case HeaderKey::Delimiter:
        {
          const std::string delimiter = stringArgument(tokens);
          if (delimiter.size() != 1 || delimiter[0] == '"')
            fail(head.line, "Delimiter must be one character other than '\"', got \"" + delimiter + "\"");
          file_.delimiter = delimiter[0];
          break;
        }
        case HeaderKey::Unique:
        case HeaderKey::Index:
          break;
        case HeaderKey::CoordSys:
          parseCoordSys(tokens);
          break;
        case HeaderKey::Transform:
          parseTransform(tokens);
          break;
        case HeaderKey::Columns:
          if (seen_columns)
            fail(head.line, "Columns given twice");
          seen_columns = true;
          parseColumns(tokens);
          break;
        case HeaderKey::Data:
          if (tokens.size() > 1)
            fail(head.line, "unexpected '" + tokens[1].text + "' after Data");
          return;
        case HeaderKey::Unknown:
          if (objectKind(head))
            fail(head.line, "missing Data before the first object");
          fail(head.line, "unknown header keyword '" + head.text + "'");
      }
    }
    fail(std::max(1, lexer_.lineNumber()), "missing Data");
  }

  void parseObjects()
  {
    while (const MifToken* next = lexer_.peek())
    {
      const std::optional<MifKind> kind = objectKind(*next);
      if (!kind)
        fail(next->line, "unknown object keyword '" + next->text + "'");
      file_.objects.push_back(parseObject(*kind));
    }
  }

private:
  [[noreturn]] void fail(int line, const std::string& what) const { throw ParseError(name_, line, what); }

  // --- Header ---

  std::string stringArgument(const std::vector<MifToken>& tokens) const
  {
    if (tokens.size() != 2 || (tokens[1].type != MifTokenType::String && tokens[1].type != MifTokenType::Word))
      fail(tokens[0].line, tokens[0].text + " needs one quoted string");
    return tokens[1].text;
  }

  long long integerArgument(const std::vector<MifToken>& tokens, const char* what, long long max) const
  {
    if (tokens.size() != 2)
      fail(tokens[0].line, tokens[0].text + " needs one number");
    // Taken from the text whatever the token type, so a quoted number is accepted too.
    const std::optional<long long> value = detail::toInteger(tokens[1].text);
    if (!value)
      fail(tokens[1].line, "unparsable number '" + tokens[1].text + "'");
    if (*value < 0)
      fail(tokens[1].line, std::string("negative ") + what + " " + tokens[1].text);
    if (*value > max)
      fail(tokens[1].line, std::string(what) + " out of range: " + tokens[1].text);
    return *value;
  }

  /// Up to limit numbers from tokens[from] on, commas (and parentheses if skip_parens) skipped;
  /// anything else that is not a number fails with where appended to the message.
  std::vector<double> numberList(const std::vector<MifToken>& tokens, std::size_t from, std::size_t limit,
                                 bool skip_parens, const std::string& where) const
  {
    std::vector<double> numbers;
    for (std::size_t i = from; i < tokens.size() && numbers.size() < limit; ++i)
    {
      const MifToken& t = tokens[i];
      if (t.type == MifTokenType::Comma ||
          (skip_parens && (t.type == MifTokenType::Open || t.type == MifTokenType::Close)))
        continue;
      const std::optional<double> value = numberOf(t);
      if (!value)
        fail(t.line, "unparsable number '" + t.text + "'" + where);
      numbers.push_back(*value);
    }
    return numbers;
  }

  void parseCoordSys(std::vector<MifToken> tokens)
  {
    const int line = tokens.front().line;
    if (file_.coordsys_line != 0)
      fail(line, "CoordSys given twice");
    file_.coordsys_line = line;
    std::string text = trim(lexer_.rawLine());
    // The clause may go on over the next lines, up to the next header keyword.
    while (const MifToken* next = lexer_.peek())
    {
      if (headerKey(*next) != HeaderKey::Unknown || objectKind(*next))
        break;
      const std::vector<MifToken> more = lexer_.takeLine();
      tokens.insert(tokens.end(), more.begin(), more.end());
      text += ' ' + trim(lexer_.rawLine());
    }
    file_.coordsys = text;

    const auto is = [&](std::size_t i, const char* word) { return i < tokens.size() && isWord(tokens[i], word); };
    file_.metres = false;
    if (is(1, "nonearth"))
    {
      for (std::size_t i = 2; i + 1 < tokens.size(); ++i)
      {
        if (is(i, "units") && (tokens[i + 1].type == MifTokenType::String || tokens[i + 1].type == MifTokenType::Word))
        {
          file_.units = tokens[i + 1].text;
          const double scale = metresPerUnit(file_.units);
          if (scale > 0.0)
          {
            unit_scale_ = scale;
            file_.metres = true;
          }
          break;
        }
      }
    }
    for (std::size_t i = 1; i < tokens.size(); ++i)
    {
      if (!is(i, "bounds"))
        continue;
      const std::vector<double> numbers = numberList(tokens, i + 1, 4, true, " in Bounds");
      if (numbers.size() != 4)
        fail(tokens[i].line, "Bounds needs 4 numbers");
      file_.has_bounds = true;
      file_.bounds_min = {unit_scale_ * std::min(numbers[0], numbers[2]),
                          unit_scale_ * std::min(numbers[1], numbers[3])};
      file_.bounds_max = {unit_scale_ * std::max(numbers[0], numbers[2]),
                          unit_scale_ * std::max(numbers[1], numbers[3])};
      break;
    }
  }

  void parseTransform(const std::vector<MifToken>& tokens)
  {
    // One more than needed, so that a fifth number is reported as a wrong count.
    const std::vector<double> numbers = numberList(tokens, 1, 5, false, "");
    if (numbers.size() != 4)
      fail(tokens[0].line, "Transform needs 4 numbers (mx, my, dx, dy)");
    // As GDAL does: a zero multiplier means "unset".
    file_.transform = {numbers[0] == 0.0 ? 1.0 : numbers[0], numbers[1] == 0.0 ? 1.0 : numbers[1], numbers[2],
                       numbers[3]};
  }

  void parseColumns(const std::vector<MifToken>& tokens)
  {
    const int line = tokens.front().line;
    const long long declared = integerArgument(tokens, "column count", std::numeric_limits<int>::max());
    file_.columns_line = line;
    for (long long i = 0; i < declared; ++i)
    {
      const std::vector<MifToken> column = lexer_.peekLine();
      if (column.empty() || (!isColumnLine(column) && headerKey(column.front()) != HeaderKey::Unknown))
        fail(line,
             "Columns declares " + std::to_string(declared) + " but " + std::to_string(i) + " column lines follow");
      lexer_.takeLine();
      if (!isColumnLine(column))
        fail(column.front().line, "bad column definition '" + trim(lexer_.rawLine()) + "'");
      file_.columns.push_back({column[0].text, trim(lexer_.rawLine().substr(column[1].column))});
    }
    const std::vector<MifToken> next = lexer_.peekLine();
    if (isColumnLine(next))
      fail(line, "Columns declares " + std::to_string(declared) + " but column lines go on at line " +
                   std::to_string(next.front().line));
  }

  // --- Objects ---

  std::string kindOf(const MifObject& object) const { return kindName(object.kind); }

  /// True when the next token cannot be part of a geometry: end of file, or a word starting a
  /// line (the next clause or object).
  bool dataEnded()
  {
    const MifToken* next = lexer_.peek();
    return !next || (next->first && startsWithLetter(*next));
  }

  /// The next number, commas skipped; nullopt when the data ended.
  std::optional<double> readNumber()
  {
    while (const MifToken* next = lexer_.peek())
    {
      if (next->type != MifTokenType::Comma)
        break;
      lexer_.take();
    }
    if (dataEnded())
      return std::nullopt;
    const MifToken token = lexer_.take();
    const std::optional<double> value = numberOf(token);
    if (!value)
      fail(token.line, "unparsable number '" + token.text + "'");
    return value;
  }

  double needNumber(const MifObject& object, const char* what)
  {
    const std::optional<double> value = readNumber();
    if (!value)
      fail(object.line, kindOf(object) + ": missing " + what);
    return *value;
  }

  /// Four numbers: two corners of a box.
  std::array<double, 4> needBox(const MifObject& object, const char* what)
  {
    std::array<double, 4> box{};
    for (double& v : box)
      v = needNumber(object, what);
    return box;
  }

  /// An x y pair, mapped.
  Point2 needPoint(const MifObject& object)
  {
    const double x = needNumber(object, "coordinates");
    const double y = needNumber(object, "coordinates");
    return mapPoint(x, y, object.line);
  }

  Point2 mapPoint(double x, double y, int line) const
  {
    const Point2 p{unit_scale_ * (file_.transform[0] * x + file_.transform[2]),
                   unit_scale_ * (file_.transform[1] * y + file_.transform[3])};
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      fail(line, "coordinate out of range");
    return p;
  }

  /// A count token; nullopt when the data ended.
  std::optional<MifToken> readCountToken()
  {
    if (dataEnded())
      return std::nullopt;
    return lexer_.take();
  }

  long long countValue(const MifToken& token, const char* what) const
  {
    const std::optional<long long> value = integerOf(token);
    if (!value)
      fail(token.line, std::string("unparsable ") + what + " '" + token.text + "'");
    if (*value < 0)
      fail(token.line, std::string("negative ") + what + " " + token.text);
    return *value;
  }

  long long needCount(const MifObject& object, const char* what, MifToken& token)
  {
    std::optional<MifToken> t = readCountToken();
    if (!t)
      fail(object.line, kindOf(object) + ": missing " + what);
    token = *t;
    return countValue(token, what);
  }

  /// Reads count points; the data running out first is an error at the count's line.
  Polyline readPoints(const MifObject& object, long long count, const MifToken& count_token)
  {
    Polyline points;
    for (long long i = 0; i < count; ++i)
    {
      const std::optional<double> x = readNumber();
      const std::optional<double> y = x ? readNumber() : std::nullopt;
      if (!y)
      {
        // A word where a coordinate should be ('nan', 'inf' at the start of a line) is no keyword:
        // it is named at its own line, not taken for the end of the points.
        const MifToken* next = lexer_.peek();
        if (next && startsWithLetter(*next) && !objectKind(*next) && !isClauseKeyword(next->text) &&
            !headerKeyword(*next))
          fail(next->line, "unparsable number '" + next->text + "' (point " + std::to_string(i + 1) + " of the " +
                             kindOf(object) + " at line " + std::to_string(object.line) + ")");
        fail(count_token.line, kindOf(object) + " declares " + std::to_string(count) + " points but only " +
                                 std::to_string(i) + " follow");
      }
      points.push_back(mapPoint(*x, *y, count_token.line));
    }
    return points;
  }

  /// Like readPoints(), for a part that needs at least 2 points; part names it in messages.
  Polyline readLinePart(const MifObject& object, long long count, const MifToken& count_token, const std::string& part)
  {
    if (count < 2)
      fail(count_token.line, part + " needs at least 2 points, declares " + count_token.text);
    return readPoints(object, count, count_token);
  }

  /// `declared` parts, each a point count and its points: pline sections, region polygons.
  void readParts(MifObject& object, long long declared, const MifToken& count_token, const char* part)
  {
    for (long long i = 0; i < declared; ++i)
    {
      const std::optional<MifToken> points_token = readCountToken();
      if (!points_token)
        fail(count_token.line, kindOf(object) + " declares " + std::to_string(declared) + " " + part + "s but only " +
                                 std::to_string(i) + " follow");
      const long long count = countValue(*points_token, "point count");
      object.parts.push_back(readLinePart(object, count, *points_token, kindOf(object) + " " + part));
    }
  }

  MifObject parseObject(MifKind kind)
  {
    const MifToken head = lexer_.take();
    MifObject object;
    object.kind = kind;
    object.line = head.line;
    switch (kind)
    {
      case MifKind::None:
        break;
      case MifKind::Point:
        object.parts.push_back({needPoint(object)});
        break;
      case MifKind::Line:
      {
        const Point2 from = needPoint(object);
        const Point2 to = needPoint(object);
        object.parts.push_back({from, to});
        break;
      }
      case MifKind::Pline:
        parsePline(object);
        break;
      case MifKind::Region:
      {
        MifToken count_token;
        const long long polygons = needCount(object, "polygon count", count_token);
        readParts(object, polygons, count_token, "polygon");
        break;
      }
      case MifKind::Rect:
      case MifKind::RoundRect:
      case MifKind::Ellipse:
      case MifKind::Arc:
        parseBoxed(object);
        break;
      case MifKind::Text:
        parseText(object);
        break;
      case MifKind::Multipoint:
      {
        MifToken count_token;
        const long long count = needCount(object, "point count", count_token);
        object.parts.push_back(readPoints(object, count, count_token));
        break;
      }
      case MifKind::Collection:
        parseCollection(object);
        break;
    }
    skipClauses(object);
    return object;
  }

  void parsePline(MifObject& object)
  {
    const MifToken* next = lexer_.peek();
    if (next && !next->first && isWord(*next, "multiple"))
    {
      lexer_.take();
      object.multiple = true;
    }
    MifToken count_token;
    if (object.multiple)
    {
      const long long sections = needCount(object, "section count", count_token);
      readParts(object, sections, count_token, "section");
      return;
    }
    const long long count = needCount(object, "point count", count_token);
    object.parts.push_back(readLinePart(object, count, count_token, kindOf(object)));
  }

  /// Rect, RoundRect, Ellipse and Arc: a bounding box, then a radius or angles for some.
  void parseBoxed(MifObject& object)
  {
    const std::array<double, 4> box = needBox(object, "corner coordinates");
    const double x1 = std::min(box[0], box[2]);
    const double x2 = std::max(box[0], box[2]);
    const double y1 = std::min(box[1], box[3]);
    const double y2 = std::max(box[1], box[3]);
    const double cx = 0.5 * (x1 + x2);
    const double cy = 0.5 * (y1 + y2);
    const double rx = 0.5 * (x2 - x1);
    const double ry = 0.5 * (y2 - y1);
    const auto onEllipse = [&](double a) { return Point2{cx + rx * std::cos(a), cy + ry * std::sin(a)}; };
    // Shapes are made in file coordinates and then mapped point by point, so a Transform that
    // mirrors an axis mirrors them too.
    Polyline raw;
    if (object.kind == MifKind::Rect || object.kind == MifKind::RoundRect)
    {
      if (object.kind == MifKind::RoundRect)
        needNumber(object, "corner radius");
      raw = {{x1, y1}, {x2, y1}, {x2, y2}, {x1, y2}};
    }
    else if (object.kind == MifKind::Ellipse)
    {
      for (int i = 0; i < kEllipsePoints; ++i)
        raw.push_back(onEllipse(2.0 * kPi * i / kEllipsePoints));
    }
    else
    {
      double start = std::fmod(needNumber(object, "start angle"), 360.0);
      double end = std::fmod(needNumber(object, "end angle"), 360.0);
      if (start < 0.0)
        start += 360.0;
      if (end < 0.0)
        end += 360.0;
      double sweep = end - start;
      if (sweep <= 0.0)
        sweep += 360.0;  // "0 360" is the whole ellipse
      const int segments = std::max(1, static_cast<int>(std::ceil(sweep / kArcStepDegrees - 1e-9)));
      for (int i = 0; i <= segments; ++i)
        raw.push_back(onEllipse((start + sweep * i / segments) * kPi / 180.0));
    }
    Polyline part;
    for (const Point2& p : raw)
      part.push_back(mapPoint(p.x, p.y, object.line));
    object.parts.push_back(part);
  }

  void parseText(MifObject& object)
  {
    const MifToken* next = lexer_.peek();
    if (next && next->type == MifTokenType::String)
    {
      object.text = lexer_.take().text;
    }
    else if (next && next->type == MifTokenType::Word && !dataEnded() && !detail::toDouble(next->text))
    {
      object.text = lexer_.take().text;  // unquoted, as GDAL also accepts
    }
    const std::array<double, 4> box = needBox(object, "text box coordinates");
    object.parts.push_back({mapPoint(0.5 * (box[0] + box[2]), 0.5 * (box[1] + box[3]), object.line)});
  }

  void parseCollection(MifObject& object)
  {
    MifToken count_token;
    const long long members = needCount(object, "member count", count_token);
    const MifToken* next = lexer_.peek();
    if (next && !next->first)
      fail(next->line, "unexpected '" + next->text + "' after the collection's member count");
    for (long long i = 0; i < members; ++i)
    {
      next = lexer_.peek();
      const std::optional<MifKind> kind = next ? objectKind(*next) : std::nullopt;
      const bool allowed = kind && (*kind == MifKind::Region || *kind == MifKind::Line || *kind == MifKind::Pline ||
                                    *kind == MifKind::Multipoint);
      if (!allowed)
        fail(count_token.line,
             "collection declares " + std::to_string(members) + " members but only " + std::to_string(i) + " follow" +
               (kind ? " (the " + std::string(kindName(*kind)) + " at line " + std::to_string(next->line) +
                         " cannot be one: only region, line, pline and multipoint)"
                     : std::string()));
      MifObject member = parseObject(*kind);
      for (Polyline& part : member.parts)
        object.parts.push_back(std::move(part));
    }
  }

  /// Skips the style clauses after an object, up to the next object keyword or the end of the file.
  void skipClauses(const MifObject& object)
  {
    const MifToken* next = lexer_.peek();
    if (next && !next->first)
    {
      if (!startsWithLetter(*next) || objectKind(*next))
        fail(next->line, "unexpected '" + next->text + "' after the " + kindOf(object) + " geometry");
      lexer_.skipLine();
    }
    std::optional<MifToken> unknown;
    while ((next = lexer_.peek()))
    {
      if (startsWithLetter(*next))
      {
        if (objectKind(*next))
          return;
        if (!unknown && !isClauseKeyword(next->text))
          unknown = *next;
        lexer_.skipLine();
        continue;
      }
      // A line of numbers here is geometry nothing declared: an unknown object or extra points.
      if (unknown)
        fail(unknown->line, "unknown object keyword '" + unknown->text + "'");
      fail(next->line, "unexpected '" + next->text + "' after the " + kindOf(object) + " at line " +
                         std::to_string(object.line) + " (more points than declared?)");
    }
  }

  MifLexer lexer_;
  const std::string& name_;
  MifFile& file_;
  double unit_scale_ = 1.0;
};

std::string escapeField(const std::string& field)
{
  std::string out;
  for (char c : field)
  {
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if (c == '\t')
      out += "\\t";
    else
      out += c;
  }
  return out;
}

}  // namespace

const char* kindName(MifKind kind)
{
  switch (kind)
  {
    case MifKind::None:
      return "none";
    case MifKind::Point:
      return "point";
    case MifKind::Line:
      return "line";
    case MifKind::Pline:
      return "pline";
    case MifKind::Region:
      return "region";
    case MifKind::Rect:
      return "rect";
    case MifKind::RoundRect:
      return "roundrect";
    case MifKind::Ellipse:
      return "ellipse";
    case MifKind::Arc:
      return "arc";
    case MifKind::Text:
      return "text";
    case MifKind::Multipoint:
      return "multipoint";
    case MifKind::Collection:
      return "collection";
  }
  return "unknown";
}

std::size_t MifObject::pointCount() const
{
  std::size_t count = 0;
  for (const Polyline& part : parts)
    count += part.size();
  return count;
}

MifFile parseMif(std::istream& mif, const std::string& mif_name, std::istream* mid, const std::string& mid_name)
{
  MifFile file;
  file.mif_path = mif_name;
  MifParser parser(mif, mif_name, file);
  parser.parseHeader();
  parser.parseObjects();
  if (!mid)
    return file;

  file.mid_path = mid_name;
  std::vector<MidRow> rows = parseMid(*mid, mid_name, file.delimiter);
  const std::string counts =
    std::to_string(rows.size()) + " MID rows for " + std::to_string(file.objects.size()) + " MIF objects";
  if (rows.size() > file.objects.size())
    throw ParseError(mid_name, rows[file.objects.size()].line, "row without a MIF object (" + counts + ")");
  if (rows.size() < file.objects.size())
    throw ParseError(mif_name, file.objects[rows.size()].line,
                     "object without a row in " + mid_name + " (" + counts + ")");
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    // A row wider or narrower than the table: its fields would be read under the wrong columns.
    if (file.columns_line != 0 && rows[i].fields.size() != file.columns.size())
      throw ParseError(mid_name, rows[i].line,
                       "row has " + std::to_string(rows[i].fields.size()) + " fields, but Columns (" + mif_name + ":" +
                         std::to_string(file.columns_line) + ") declares " + std::to_string(file.columns.size()));
    file.objects[i].fields = std::move(rows[i].fields);
    file.objects[i].mid_line = rows[i].line;
  }
  return file;
}

MifFile readMif(const std::string& mif_path)
{
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::is_directory(mif_path, error))
    throw ParseError(mif_path, 0, "cannot open");
  std::ifstream mif(mif_path, std::ios::binary);
  if (!mif)
    throw ParseError(mif_path, 0, "cannot open");

  const fs::path path(mif_path);
  const std::string extension = path.extension().string();
  std::vector<fs::path> candidates;
  if (toLower(extension) == ".mif")
  {
    const bool upper = extension == ".MIF";
    candidates.push_back(fs::path(path).replace_extension(upper ? ".MID" : ".mid"));
    candidates.push_back(fs::path(path).replace_extension(upper ? ".mid" : ".MID"));
  }
  else
  {
    candidates.push_back(fs::path(mif_path + ".mid"));
    candidates.push_back(fs::path(mif_path + ".MID"));
  }
  for (const fs::path& candidate : candidates)
  {
    if (!fs::is_regular_file(candidate, error))
      continue;
    std::ifstream mid(candidate, std::ios::binary);
    if (!mid)
      throw ParseError(candidate.string(), 0, "cannot open");
    return parseMif(mif, mif_path, &mid, candidate.string());
  }
  return parseMif(mif, mif_path, nullptr, "");
}

std::string describeObjects(const MifFile& file)
{
  std::ostringstream out;
  for (std::size_t i = 0; i < file.objects.size(); ++i)
  {
    const MifObject& object = file.objects[i];
    out << i << ' ' << kindName(object.kind) << ' ' << object.pointCount();
    if (!object.fields.empty())
    {
      out << ' ';
      for (std::size_t f = 0; f < object.fields.size(); ++f)
        out << (f ? "\t" : "") << escapeField(object.fields[f]);
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace map_processing
