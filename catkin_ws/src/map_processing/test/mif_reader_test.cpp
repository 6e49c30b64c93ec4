#include "map_processing/mif_reader.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "map_processing/parse_error.h"

#ifndef MAP_PROCESSING_TEST_DATA
#define MAP_PROCESSING_TEST_DATA "test/data"
#endif

namespace map_processing
{
namespace
{
/// Two header lines: the first object of a body is on line 3.
const std::string kHead = "Version 300\nData\n";

MifFile parse(const std::string& mif)
{
  std::istringstream in(mif);
  return parseMif(in, "t.mif", nullptr, "");
}

MifFile parse(const std::string& mif, const std::string& mid)
{
  std::istringstream in(mif);
  std::istringstream mid_in(mid);
  return parseMif(in, "t.mif", &mid_in, "t.mid");
}

/// The ParseError message of parsing, or "no error".
std::string errorOf(const std::string& mif, const std::string* mid = nullptr)
{
  try
  {
    if (mid)
      parse(mif, *mid);
    else
      parse(mif);
  }
  catch (const ParseError& e)
  {
    return e.what();
  }
  return "no error";
}

std::string errorOf(const std::string& mif, const std::string& mid)
{
  return errorOf(mif, &mid);
}

/// Checks a message starts with "file:line: " and holds a phrase.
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

/// GDAL's (OGR's) geometry type for an object: coarser than ours.
std::string gdalKind(const MifObject& object)
{
  switch (object.kind)
  {
    case MifKind::None:
      return "none";
    case MifKind::Point:
    case MifKind::Text:
      return "point";
    case MifKind::Line:
    case MifKind::Arc:
      return "line";
    case MifKind::Pline:
      return object.multiple ? "multiline" : "line";
    case MifKind::Region:
      return object.parts.size() == 1 ? "polygon" : "multipolygon";
    case MifKind::Rect:
    case MifKind::RoundRect:
    case MifKind::Ellipse:
      return "polygon";
    case MifKind::Multipoint:
      return "multipoint";
    case MifKind::Collection:
      return "collection";
  }
  return "?";
}

std::vector<std::string> kinds(const MifFile& file, bool coarse)
{
  std::vector<std::string> out;
  for (const MifObject& object : file.objects)
    out.push_back(coarse ? gdalKind(object) : kindName(object.kind));
  return out;
}

std::string corpus(const std::string& name)
{
  return std::string(MAP_PROCESSING_TEST_DATA) + "/mif-corpus/" + name;
}

// --- Header ---

TEST(MifReader, KindNames)
{
  const std::vector<MifKind> all = {MifKind::None,   MifKind::Point, MifKind::Line,       MifKind::Pline,
                                    MifKind::Region, MifKind::Rect,  MifKind::RoundRect,  MifKind::Ellipse,
                                    MifKind::Arc,    MifKind::Text,  MifKind::Multipoint, MifKind::Collection};
  std::string names;
  for (MifKind kind : all)
    names += std::string(kindName(kind)) + " ";
  EXPECT_EQ(names, "none point line pline region rect roundrect ellipse arc text multipoint collection ");
}

TEST(MifReader, HeaderKeywordsAnyCaseLeadingBlanksAndBlankLines)
{
  const MifFile file = parse(
    "  VERSION 450\n"
    "\n"
    "charset \"WindowsLatin1\"\n"
    "\tDeLiMiTeR \";\"\n"
    "UNIQUE 1\n"
    "index 1,2\n"
    "Columns 4\n"
    "  Name Char(51)\n"
    "  Price Decimal(10,2)\n"
    "\n"
    "  Awesome Logical\n"
    "  \"Count\" Integer\n"
    "  data  \n"
    "\n"
    "  point 1 2\n");
  EXPECT_EQ(file.version, 450);
  EXPECT_EQ(file.charset, "WindowsLatin1");
  EXPECT_EQ(file.delimiter, ';');
  EXPECT_EQ(file.columns_line, 7);
  ASSERT_EQ(file.columns.size(), 4u);
  EXPECT_EQ(file.columns[0].name, "Name");
  EXPECT_EQ(file.columns[0].type, "Char(51)");
  EXPECT_EQ(file.columns[1].name, "Price");
  EXPECT_EQ(file.columns[1].type, "Decimal(10,2)");
  EXPECT_EQ(file.columns[2].name, "Awesome");
  EXPECT_EQ(file.columns[2].type, "Logical");
  EXPECT_EQ(file.columns[3].name, "Count");
  ASSERT_EQ(file.objects.size(), 1u);
  EXPECT_EQ(file.objects[0].kind, MifKind::Point);
  EXPECT_EQ(file.objects[0].line, 15);
}

TEST(MifReader, DefaultsWithoutCoordSys)
{
  const MifFile file = parse(kHead);
  EXPECT_EQ(file.delimiter, '\t');
  EXPECT_TRUE(file.metres);
  EXPECT_TRUE(file.coordsys.empty());
  EXPECT_EQ(file.coordsys_line, 0);
  EXPECT_FALSE(file.has_bounds);
  EXPECT_TRUE(file.objects.empty());
  EXPECT_TRUE(file.mid_path.empty());
}

TEST(MifReader, CoordSysNonEarthMetresSpanningLines)
{
  const MifFile file = parse(
    "Version 300\n"
    "CoordSys NonEarth\n"
    "  Units \"m\"\n"
    "  Bounds (-10, -5) (100, 50)\n"
    "Columns 0\n"
    "Data\n"
    "Point 3 4\n");
  EXPECT_TRUE(file.metres);
  EXPECT_EQ(file.units, "m");
  EXPECT_EQ(file.coordsys_line, 2);
  EXPECT_EQ(file.coordsys, "CoordSys NonEarth Units \"m\" Bounds (-10, -5) (100, 50)");
  EXPECT_TRUE(file.has_bounds);
  expectPoint(file.bounds_min, -10, -5);
  expectPoint(file.bounds_max, 100, 50);
  ASSERT_EQ(file.objects.size(), 1u);
  expectPoint(file.objects[0].parts[0][0], 3, 4);
}

TEST(MifReader, CoordSysOtherLengthUnitsAreConverted)
{
  const MifFile cm = parse("CoordSys NonEarth Units \"cm\" Bounds (0, 0) (1000, 500)\nData\nPoint 150 250\n");
  EXPECT_TRUE(cm.metres);
  EXPECT_EQ(cm.units, "cm");
  expectPoint(cm.objects[0].parts[0][0], 1.5, 2.5);
  expectPoint(cm.bounds_max, 10, 5);
  const MifFile ft = parse("CoordSys NonEarth Units \"ft\"\nData\nLine 0 0 10 1\n");
  EXPECT_TRUE(ft.metres);
  expectPoint(ft.objects[0].parts[0][1], 3.048, 0.3048);
  const MifFile mm = parse("CoordSys NonEarth Units \"mm\"\nData\nPoint 1000 2\n");
  expectPoint(mm.objects[0].parts[0][0], 1, 0.002);
  const MifFile in = parse("CoordSys NonEarth Units \"in\"\nData\nPoint 100 0\n");
  expectPoint(in.objects[0].parts[0][0], 2.54, 0);
}

TEST(MifReader, CoordSysEarthOrUnknownUnitsKeepCoordinates)
{
  const MifFile earth = parse(
    "CoordSys Earth Projection 8, 12, \"m\", 153, 0, 0.9996, 500000, 10000000\n"
    "  Bounds (-7745874.38492, 1999.40969607) (8745874.38492, 19998000.5903)\n"
    "Data\n"
    "Point 482281.14 6738543.72\n");
  EXPECT_FALSE(earth.metres);
  EXPECT_TRUE(earth.has_bounds);
  expectPoint(earth.objects[0].parts[0][0], 482281.14, 6738543.72);
  const MifFile latlong = parse("CoordSys Earth Projection 1, 104\nData\nPoint 2.5 48.1\n");
  EXPECT_FALSE(latlong.metres);
  expectPoint(latlong.objects[0].parts[0][0], 2.5, 48.1);
  const MifFile chains = parse("CoordSys NonEarth Units \"ch\"\nData\nPoint 1 2\n");
  EXPECT_FALSE(chains.metres);
  EXPECT_EQ(chains.units, "ch");
  expectPoint(chains.objects[0].parts[0][0], 1, 2);
}

TEST(MifReader, TransformAppliesToEveryCoordinate)
{
  const MifFile file = parse(
    "Version 300\n"
    "Transform 2, 3, 10, 20\n"
    "Data\n"
    "Point 1 1\n"
    "Rect 0 0 1 1\n"
    "Text \"t\"\n  0 0 2 2\n");
  EXPECT_DOUBLE_EQ(file.transform[0], 2);
  EXPECT_DOUBLE_EQ(file.transform[3], 20);
  expectPoint(file.objects[0].parts[0][0], 12, 23);
  expectPoint(file.objects[1].parts[0][0], 10, 20);
  expectPoint(file.objects[1].parts[0][2], 12, 23);
  expectPoint(file.objects[2].parts[0][0], 12, 23);
  // A zero multiplier is "unset", as in GDAL.
  const MifFile zero = parse("Transform 0 0 1 1\nData\nPoint 1 1\n");
  expectPoint(zero.objects[0].parts[0][0], 2, 2);
}

// --- Objects ---

TEST(MifReader, PointLineAndCommaSeparatedCoordinates)
{
  const MifFile file = parse(kHead +
                             "Point 1.5 -2\n"
                             "Point 3, 4\n"
                             "Point 5,6\n"
                             "Line 0 0 1e1 2.5E-1\n"
                             "Line 1, 2, 3, 4\n"
                             "Point +7 8\n");
  ASSERT_EQ(file.objects.size(), 6u);
  expectPoint(file.objects[0].parts[0][0], 1.5, -2);
  expectPoint(file.objects[1].parts[0][0], 3, 4);
  expectPoint(file.objects[2].parts[0][0], 5, 6);
  ASSERT_EQ(file.objects[3].parts.size(), 1u);
  ASSERT_EQ(file.objects[3].parts[0].size(), 2u);
  expectPoint(file.objects[3].parts[0][1], 10, 0.25);
  expectPoint(file.objects[4].parts[0][0], 1, 2);
  expectPoint(file.objects[4].parts[0][1], 3, 4);
  expectPoint(file.objects[5].parts[0][0], 7, 8);
  EXPECT_EQ(file.objects[3].line, 6);
  EXPECT_EQ(file.objects[3].pointCount(), 2u);
}

TEST(MifReader, PlineCountOnSameOrNextLineAndMultiple)
{
  const MifFile file = parse(kHead +
                             "Pline 3\n"           // 3
                             "0 0\n1 0\n1 1\n"     // 4-6
                             "    Pen (1,2,0)\n"   // 7
                             "Pline\n"             // 8
                             "  2\n"               // 9
                             "  5, 5\n  6,6\n"     // 10-11
                             "  Smooth\n"          // 12
                             "PLINE MULTIPLE 2\n"  // 13
                             "  2\n  0 1\n  2 3\n"
                             "  3\n  3 4\n  5 6\n  7 8\n"
                             "  Pen(1,2,3)\n"
                             "  Smooth\n");
  ASSERT_EQ(file.objects.size(), 3u);
  const MifObject& a = file.objects[0];
  EXPECT_EQ(a.kind, MifKind::Pline);
  EXPECT_FALSE(a.multiple);
  ASSERT_EQ(a.parts.size(), 1u);
  ASSERT_EQ(a.parts[0].size(), 3u);
  expectPoint(a.parts[0][2], 1, 1);
  const MifObject& b = file.objects[1];
  EXPECT_EQ(b.line, 8);
  ASSERT_EQ(b.parts.size(), 1u);
  expectPoint(b.parts[0][1], 6, 6);
  const MifObject& c = file.objects[2];
  EXPECT_EQ(c.line, 13);
  EXPECT_TRUE(c.multiple);
  ASSERT_EQ(c.parts.size(), 2u);
  EXPECT_EQ(c.parts[0].size(), 2u);
  EXPECT_EQ(c.parts[1].size(), 3u);
  expectPoint(c.parts[1][2], 7, 8);
  EXPECT_EQ(c.pointCount(), 5u);
}

TEST(MifReader, RegionWithSeveralPolygonsClosedOrNot)
{
  const MifFile file = parse(kHead +
                             "Region 3\n"
                             "  5\n0 0\n4 0\n4 4\n0 4\n0 0\n"  // closed
                             "  3\n10 10\n11 10\n11 11\n"      // not closed
                             "  4 1 1, 2 1, 2 2, 1 1\n"        // points on the count's line
                             "    Pen (1,2,0)\n"
                             "    Brush (2,16777215,16777215)\n"
                             "    Center 2 2\n"
                             "Region 0\n");
  ASSERT_EQ(file.objects.size(), 2u);
  const MifObject& region = file.objects[0];
  EXPECT_EQ(region.kind, MifKind::Region);
  ASSERT_EQ(region.parts.size(), 3u);
  EXPECT_EQ(region.parts[0].size(), 5u);  // as written, closing point kept
  EXPECT_EQ(region.parts[1].size(), 3u);
  EXPECT_EQ(region.parts[2].size(), 4u);
  expectPoint(region.parts[2][1], 2, 1);
  EXPECT_EQ(region.pointCount(), 12u);
  EXPECT_TRUE(file.objects[1].parts.empty());
}

TEST(MifReader, RectRoundRectEllipse)
{
  const MifFile file = parse(kHead +
                             "Rect 4 3 0 1\n"
                             "RoundRect 0 0 2 2\n  0.5\n"
                             "RoundRect 0 0 2 2 0.5\n"
                             "Ellipse 0 0 4 2\n"
                             "  Pen (1,2,0)\n  Brush (1,0)\n");
  ASSERT_EQ(file.objects.size(), 4u);
  const Polyline& rect = file.objects[0].parts.at(0);
  ASSERT_EQ(rect.size(), 4u);
  expectPoint(rect[0], 0, 1);
  expectPoint(rect[1], 4, 1);
  expectPoint(rect[2], 4, 3);
  expectPoint(rect[3], 0, 3);
  EXPECT_EQ(file.objects[1].kind, MifKind::RoundRect);
  EXPECT_EQ(file.objects[1].parts.at(0).size(), 4u);
  EXPECT_EQ(file.objects[2].parts.at(0).size(), 4u);
  const Polyline& ellipse = file.objects[3].parts.at(0);
  ASSERT_EQ(ellipse.size(), 32u);
  for (const Point2& p : ellipse)
    EXPECT_NEAR((p.x - 2) * (p.x - 2) / 4 + (p.y - 1) * (p.y - 1), 1.0, 1e-9);
  expectPoint(ellipse[0], 4, 1);
  expectPoint(ellipse[8], 2, 2);
}

TEST(MifReader, ArcAnglesOnTheSameOrNextLine)
{
  const MifFile file = parse(kHead +
                             "Arc 0 0 2 2\n  0 90\n  Pen (1,2,0)\n"
                             "Arc 0 0 2 2 270 90\n"
                             "Arc -1 -1 1 1 0 360\n");
  ASSERT_EQ(file.objects.size(), 3u);
  const Polyline& quarter = file.objects[0].parts.at(0);
  ASSERT_GE(quarter.size(), 3u);
  expectPoint(quarter.front(), 2, 1);
  expectPoint(quarter.back(), 1, 2);
  for (const Point2& p : quarter)
  {
    EXPECT_NEAR(distance(p, {1, 1}), 1.0, 1e-9);
    EXPECT_GE(p.x, 1 - 1e-9);
    EXPECT_GE(p.y, 1 - 1e-9);
  }
  // 270 -> 90 runs counter-clockwise through 0: the right half.
  const Polyline& half = file.objects[1].parts.at(0);
  expectPoint(half.front(), 1, 0);
  expectPoint(half.back(), 1, 2);
  for (const Point2& p : half)
    EXPECT_GE(p.x, 1 - 1e-9);
  const Polyline& full = file.objects[2].parts.at(0);
  expectPoint(full.front(), 1, 0);
  expectPoint(full.back(), 1, 0);
  EXPECT_NEAR(polylineLength(full), 2 * std::acos(-1.0), 0.05);
}

TEST(MifReader, TextStringOnTheSameOrNextLineWithClauses)
{
  const MifFile file = parse(kHead +
                             "Text \"Hall A, \"\"north\"\"\"\n"
                             "  0 0 4 2\n"
                             "  Font (\"Arial\",0,0,0)\n"
                             "  Spacing 1.5\n"
                             "  Justify Center\n"
                             "  Angle 30.0\n"
                             "  Label Line Arrow 10.0 20.0\n"
                             "Text\n"
                             "  \"second\"\n"
                             "  10 10 12 14\n"
                             "Text \"third\" 1 1 3 3\n");
  ASSERT_EQ(file.objects.size(), 3u);
  EXPECT_EQ(file.objects[0].kind, MifKind::Text);
  EXPECT_EQ(file.objects[0].text, "Hall A, \"north\"");
  ASSERT_EQ(file.objects[0].parts.size(), 1u);
  ASSERT_EQ(file.objects[0].parts[0].size(), 1u);
  expectPoint(file.objects[0].parts[0][0], 2, 1);
  EXPECT_EQ(file.objects[1].text, "second");
  EXPECT_EQ(file.objects[1].line, 10);
  expectPoint(file.objects[1].parts[0][0], 11, 12);
  expectPoint(file.objects[2].parts[0][0], 2, 2);
}

TEST(MifReader, MultipointPointsOnTheSameLines)
{
  const MifFile file = parse(kHead +
                             "Multipoint 4 0 0 1 1\n"
                             "  2 2 3, 3\n"
                             "  Symbol (35,0,12)\n"
                             "MULTIPOINT 0\n");
  ASSERT_EQ(file.objects.size(), 2u);
  ASSERT_EQ(file.objects[0].parts.size(), 1u);
  ASSERT_EQ(file.objects[0].parts[0].size(), 4u);
  expectPoint(file.objects[0].parts[0][3], 3, 3);
  EXPECT_EQ(file.objects[1].pointCount(), 0u);
}

TEST(MifReader, CollectionHoldsTheMembersParts)
{
  const MifFile file = parse(kHead +
                             "Collection 4\n"
                             "  Region 2\n    3\n0 0\n1 0\n1 1\n    3\n5 5\n6 5\n6 6\n"
                             "    Pen (1,2,0)\n    Brush (2,0)\n"
                             "  Pline 2\n0 0\n9 9\n"
                             "    Pen (1,2,0)\n"
                             "  Line 1 1 2 2\n"
                             "  Multipoint 2\n    7 7\n    8 8\n"
                             "    Symbol (35,0,12)\n"
                             "Point 1 1\n");
  ASSERT_EQ(file.objects.size(), 2u);
  const MifObject& c = file.objects[0];
  EXPECT_EQ(c.kind, MifKind::Collection);
  ASSERT_EQ(c.parts.size(), 5u);
  EXPECT_EQ(c.parts[0].size(), 3u);
  EXPECT_EQ(c.parts[1].size(), 3u);
  EXPECT_EQ(c.parts[2].size(), 2u);
  EXPECT_EQ(c.parts[3].size(), 2u);
  expectPoint(c.parts[4][1], 8, 8);
  EXPECT_EQ(c.pointCount(), 12u);
  EXPECT_EQ(file.objects[1].kind, MifKind::Point);
  EXPECT_EQ(file.objects[1].line, 24);
}

TEST(MifReader, StyleClausesWithStringsAndUnknownWordsAreSkipped)
{
  const MifFile file = parse(kHead +
                             "Point 2 3\n"
                             "  Symbol(\"bla, (x)\",0,1,2)\n"
                             "Point 4 5 Symbol (99,1,2,\"foo\",1,30.0)\n"
                             "Point 6 7\n"
                             "  Symbol (\"Map Symbols\",0,12,\"Point, Line\")\n"
                             "  FutureClause 1 2 3\n"
                             "  Pen (1,2,\"unterminated\n"
                             "none\n"
                             "NONE\n");
  ASSERT_EQ(file.objects.size(), 5u);
  expectPoint(file.objects[1].parts[0][0], 4, 5);
  EXPECT_EQ(file.objects[3].kind, MifKind::None);
  EXPECT_EQ(file.objects[3].line, 10);
  EXPECT_TRUE(file.objects[4].parts.empty());
}

TEST(MifReader, ObjectKeywordsAnyCaseWithLeadingBlanks)
{
  const MifFile file = parse(
    "version 300\ndata\n"
    "   pOiNt 1 2\n"
    "\tpline mUlTiPlE 1\n 2\n 0 0\n 1 1\n"
    "  REGION 1\n 3\n 0 0\n 1 0\n 0 1\n"
    "  rect 0 0 1 1\n  roundRECT 0 0 1 1 0.1\n  ELLIPSE 0 0 1 1\n  aRc 0 0 1 1 0 90\n"
    "  tExT \"x\" 0 0 1 1\n  MultiPoint 1 0 0\n  coLLection 1\n  multipoint 1 0 0\n  NoNe\n");
  EXPECT_EQ(kinds(file, false), (std::vector<std::string>{"point", "pline", "region", "rect", "roundrect", "ellipse",
                                                          "arc", "text", "multipoint", "collection", "none"}));
}

TEST(MifReader, CrLfLineEndsAndByteOrderMark)
{
  const MifFile file =
    parse("\xEF\xBB\xBFVersion 300\r\nDelimiter \",\"\r\nData\r\nPline 2\r\n0 0\r\n1 1\r\n", "\"a\",b\r\n");
  ASSERT_EQ(file.objects.size(), 1u);
  EXPECT_EQ(file.objects[0].parts[0].size(), 2u);
  EXPECT_EQ(file.objects[0].fields, (std::vector<std::string>{"a", "b"}));
}

// --- MID ---

TEST(MifReader, MidQuotedDelimitersEscapesAndTrimming)
{
  const std::string mif =
    "Version 300\nDelimiter \",\"\nColumns 3\n a Char(9)\n b Char(9)\n c Integer\nData\n"
    "None\nNone\nNone\nNone\nNone\n";
  const std::string mid =
    "\"a,b\",  plain  , \" kept \"\n"  // 1
    "\"say \"\"hi\"\"\",\"\",3\n"      // 2
    "\"two\nlines\",x,\"\"\"\"\n"      // 3-4
    ",,\n"                             // 5: empty fields
    "last,,";                          // 6: no final line break
  const MifFile file = parse(mif, mid);
  ASSERT_EQ(file.objects.size(), 5u);
  EXPECT_EQ(file.mid_path, "t.mid");
  EXPECT_EQ(file.objects[0].fields, (std::vector<std::string>{"a,b", "plain", " kept "}));
  EXPECT_EQ(file.objects[1].fields, (std::vector<std::string>{"say \"hi\"", "", "3"}));
  EXPECT_EQ(file.objects[2].fields, (std::vector<std::string>{"two\nlines", "x", "\""}));
  EXPECT_EQ(file.objects[3].fields, (std::vector<std::string>{"", "", ""}));
  EXPECT_EQ(file.objects[4].fields, (std::vector<std::string>{"last", "", ""}));
  EXPECT_EQ(file.objects[0].mid_line, 1);
  EXPECT_EQ(file.objects[1].mid_line, 2);
  EXPECT_EQ(file.objects[2].mid_line, 3);
  EXPECT_EQ(file.objects[3].mid_line, 5);
  EXPECT_EQ(file.objects[4].mid_line, 6);
}

TEST(MifReader, MidDefaultTabDelimiterKeepsBlanksApart)
{
  const MifFile file = parse("Version 300\nColumns 3\n a Char(9)\n b Char(9)\n c Char(9)\nData\nNone\nNone\n",
                             "Room\t Hall 1 \t\"x\ty\"\n\t\t\n");
  EXPECT_EQ(file.objects[0].fields, (std::vector<std::string>{"Room", "Hall 1", "x\ty"}));
  EXPECT_EQ(file.objects[1].fields, (std::vector<std::string>{"", "", ""}));
}

TEST(MifReader, NoMidMeansNoFields)
{
  const MifFile file = parse("Version 300\nColumns 2\n a Char(9)\n b Char(9)\nData\nPoint 1 2\n");
  ASSERT_EQ(file.objects.size(), 1u);
  EXPECT_TRUE(file.objects[0].fields.empty());
  EXPECT_EQ(file.objects[0].mid_line, 0);
}

TEST(MifReader, DescribeObjects)
{
  const MifFile file = parse(
    "Version 300\nDelimiter \",\"\nColumns 2\n a Char(9)\n b Char(9)\nData\n"
    "Point 1 2\nPline 3\n0 0\n1 1\n2 2\nNone\n",
    "Dock,\"Dock\n1\"\nLane,\"a\tb\"\n,x\n");
  EXPECT_EQ(describeObjects(file), "0 point 1 Dock\tDock\\n1\n1 pline 3 Lane\ta\\tb\n2 none 0 \tx\n");
  EXPECT_EQ(describeObjects(parse(kHead + "Rect 0 0 1 1\n")), "0 rect 4\n");
}

// --- Errors ---

TEST(MifReaderErrors, UnparsableNumbers)
{
  expectError(errorOf(kHead + "Point 1 x\n"), "t.mif:3", "unparsable number 'x'");
  expectError(errorOf(kHead + "Point 1 2\nPline 2\n0 0\n1 1.2.3\n"), "t.mif:6", "unparsable number '1.2.3'");
  expectError(errorOf(kHead + "Point 1 1e999\n"), "t.mif:3", "unparsable number '1e999'");
  expectError(errorOf(kHead + "Point 1 nan\n"), "t.mif:3", "unparsable number 'nan'");
  expectError(errorOf(kHead + "Pline 2.5\n0 0\n1 1\n"), "t.mif:3", "unparsable point count '2.5'");
  expectError(errorOf(kHead + "Pline 99999999999999999999\n0 0\n1 1\n"), "t.mif:3", "unparsable point count");
  expectError(errorOf(kHead + "Region 1\n  3x\n"), "t.mif:4", "unparsable point count '3x'");
  expectError(errorOf(kHead + "Point \"1\" 2\n"), "t.mif:3", "unparsable number '1'");
  expectError(errorOf("Version three\nData\n"), "t.mif:1", "unparsable number 'three'");
  expectError(errorOf("Transform 1 1 0 zero\nData\n"), "t.mif:1", "unparsable number 'zero'");
  expectError(errorOf("CoordSys NonEarth Units \"m\" Bounds (0, 0) (1, x)\nData\n"), "t.mif:1",
              "unparsable number 'x' in Bounds");
}

TEST(MifReaderErrors, UnknownObjectKeyword)
{
  expectError(errorOf(kHead + "Polygon 3\n0 0\n1 0\n1 1\n"), "t.mif:3", "unknown object keyword 'Polygon'");
  // After an object, an unknown word could be a style clause; the numbers after it tell.
  expectError(errorOf(kHead + "Point 0 0\n  Symbol (1,2,3)\nPolygon 2\n0 0\n1 1\n"), "t.mif:5",
              "unknown object keyword 'Polygon'");
  expectError(errorOf(kHead + "42 1\n"), "t.mif:3", "unknown object keyword '42'");
}

TEST(MifReaderErrors, FewerPointsThanDeclared)
{
  expectError(errorOf(kHead + "Pline 3\n0 0\n1 1\nPoint 5 5\n"), "t.mif:3",
              "pline declares 3 points but only 2 follow");
  expectError(errorOf(kHead + "Pline\n  3\n0 0\n1 1\n"), "t.mif:4", "pline declares 3 points but only 2 follow");
  expectError(errorOf(kHead + "Pline 3\n0 0\n1 1\n2\n"), "t.mif:3", "only 2 follow");
  expectError(errorOf(kHead + "Region 1\n 4\n0 0\n1 0\n1 1\n  Pen (1,2,3)\n"), "t.mif:4",
              "region declares 4 points but only 3 follow");
  expectError(errorOf(kHead + "Region 2\n 3\n0 0\n1 0\n1 1\n"), "t.mif:3",
              "region declares 2 polygons but only 1 follow");
  expectError(errorOf(kHead + "Pline Multiple 3\n 2\n0 0\n1 1\n 2\n0 0\n1 1\n"), "t.mif:3",
              "pline declares 3 sections but only 2 follow");
  expectError(errorOf(kHead + "Multipoint 3 0 0 1 1\n"), "t.mif:3", "multipoint declares 3 points but only 2 follow");
  expectError(errorOf(kHead + "Collection 2\n  Line 0 0 1 1\nPoint 1 1\n"), "t.mif:3",
              "collection declares 2 members but only 1 follow");
  expectError(errorOf(kHead + "Collection 2\n  Line 0 0 1 1\n"), "t.mif:3",
              "collection declares 2 members but only 1 follow");
}

TEST(MifReaderErrors, MissingCoordinatesOfFixedShapes)
{
  expectError(errorOf(kHead + "Point 1\n"), "t.mif:3", "point: missing coordinates");
  expectError(errorOf(kHead + "Line 0 0 1\n  Pen (1,2,3)\n"), "t.mif:3", "line: missing coordinates");
  expectError(errorOf(kHead + "Rect 0 0 1\n"), "t.mif:3", "rect: missing corner coordinates");
  expectError(errorOf(kHead + "RoundRect 0 0 1 1\nPoint 1 1\n"), "t.mif:3", "roundrect: missing corner radius");
  expectError(errorOf(kHead + "Arc 0 0 1 1\n 90\n"), "t.mif:3", "arc: missing end angle");
  expectError(errorOf(kHead + "Text \"x\"\n  Font (\"Arial\",0,0,0)\n"), "t.mif:3", "text: missing text box");
  expectError(errorOf(kHead + "Pline\n"), "t.mif:3", "pline: missing point count");
  expectError(errorOf(kHead + "Collection\n"), "t.mif:3", "collection: missing member count");
}

TEST(MifReaderErrors, MorePointsThanDeclaredOrStrayGeometry)
{
  expectError(errorOf(kHead + "Pline 2\n0 0\n1 1\n2 2\n"), "t.mif:6", "more points than declared");
  expectError(errorOf(kHead + "Line 0 0 1 1 5\n"), "t.mif:3", "unexpected '5' after the line geometry");
  expectError(errorOf(kHead + "Point 0 0 Point 1 1\n"), "t.mif:3", "unexpected 'Point'");
  expectError(errorOf(kHead + "Collection 1 Line 0 0 1 1\n"), "t.mif:3", "after the collection's member count");
  expectError(errorOf(kHead + "Collection 1\n  Point 0 0\n"), "t.mif:3",
              "only 0 follow (the point at line 4 cannot be one");
}

TEST(MifReaderErrors, NegativeAndTooSmallCounts)
{
  expectError(errorOf(kHead + "Pline -1\n"), "t.mif:3", "negative point count -1");
  expectError(errorOf(kHead + "Region -2\n"), "t.mif:3", "negative polygon count -2");
  expectError(errorOf(kHead + "Region 1\n -3\n"), "t.mif:4", "negative point count -3");
  expectError(errorOf(kHead + "Multipoint -1\n"), "t.mif:3", "negative point count -1");
  expectError(errorOf(kHead + "Pline Multiple -1\n"), "t.mif:3", "negative section count -1");
  expectError(errorOf(kHead + "Collection -1\n"), "t.mif:3", "negative member count -1");
  expectError(errorOf("Version 300\nColumns -1\nData\n"), "t.mif:2", "negative column count -1");
  expectError(errorOf(kHead + "Pline 1\n0 0\n"), "t.mif:3", "pline needs at least 2 points");
  expectError(errorOf(kHead + "Region 1\n 1\n0 0\n"), "t.mif:4", "region polygon needs at least 2 points");
}

TEST(MifReaderErrors, HeaderErrors)
{
  expectError(errorOf("Version 300\nColumns 0\n"), "t.mif:2", "missing Data");
  expectError(errorOf(""), "t.mif:1", "missing Data");
  expectError(errorOf("Version 300\n\nPoint 1 2\n"), "t.mif:3", "missing Data before the first object");
  expectError(errorOf("Version 300\nProjection 3\nData\n"), "t.mif:2", "unknown header keyword 'Projection'");
  expectError(errorOf("Delimiter \";;\"\nData\n"), "t.mif:1", "Delimiter must be one character");
  expectError(errorOf("Transform 1 1 0\nData\n"), "t.mif:1", "Transform needs 4 numbers");
  expectError(errorOf("Data extra\n"), "t.mif:1", "unexpected 'extra' after Data");
}

TEST(MifReaderErrors, ColumnsCountNotMatchingColumnLines)
{
  expectError(errorOf("Version 300\nColumns 3\n  Name Char(10)\n  Kind Char(10)\nData\n"), "t.mif:2",
              "Columns declares 3 but 2 column lines follow");
  expectError(errorOf("Version 300\nColumns 1\n  Name Char(10)\n  Kind Char(10)\nData\n"), "t.mif:2",
              "Columns declares 1 but column lines go on at line 4");
  expectError(errorOf("Version 300\nColumns 2\n  Name Char(10)\n"), "t.mif:2",
              "Columns declares 2 but 1 column lines follow");
  expectError(errorOf("Version 300\nColumns 1\n  Name Blob\nData\n"), "t.mif:3", "bad column definition 'Name Blob'");
}

TEST(MifReaderErrors, MidRowCountMismatch)
{
  const std::string mif = "Version 300\nDelimiter \",\"\nColumns 1\n a Char(9)\nData\nPoint 1 1\nPoint 2 2\n";
  expectError(errorOf(mif, "a\nb\nc\n"), "t.mid:3", "3 MID rows for 2 MIF objects");
  expectError(errorOf(mif, "\"a\nstill a\"\n"), "t.mif:7",
              "object without a row in t.mid (1 MID rows for 2 MIF objects)");
  expectError(errorOf(mif, ""), "t.mif:6", "0 MID rows for 2 MIF objects");
  expectError(errorOf(mif, "a\n\"b\n\nc\n"), "t.mid:2", "unterminated quoted field");
}

TEST(MifReaderErrors, MidRowsHaveTheDeclaredColumns)
{
  // Issue 13, finding 6: an extra MID column was accepted silently (its fields would be read under
  // the wrong columns); a short row alike. A blank line is one empty field, right for one column.
  const std::string mif =
    "Version 300\nDelimiter \",\"\nColumns 2\n a Char(9)\n b Char(9)\nData\nPoint 1 1\nPoint 2 2\n";
  expectError(errorOf(mif, "Dock,D1\nDock,D2,extra\n"), "t.mid:2",
              "row has 3 fields, but Columns (t.mif:3) declares 2");
  expectError(errorOf(mif, "Dock\nDock,D2\n"), "t.mid:1", "row has 1 fields, but Columns (t.mif:3) declares 2");
  EXPECT_EQ(parse(mif, "Dock,D1\n\"D,2\",x\n").objects[1].fields, (std::vector<std::string>{"D,2", "x"}));
  const std::string one = "Version 300\nColumns 1\n a Char(9)\nData\nNone\n";
  EXPECT_EQ(parse(one, "\n").objects[0].fields, (std::vector<std::string>{""}));
}

TEST(MifReaderErrors, ANonNumberAmongPointsIsNamedAtItsLine)
{
  // Issue 13, finding 6: a nan vertex at the start of a line was taken for the end of the points
  // and reported at the count's line; it is named at its own.
  expectError(errorOf(kHead + "Region 1\n  4\n0 0\nnan 0\n1 1\n0 1\n"), "t.mif:6",
              "unparsable number 'nan' (point 2 of the region at line 3)");
  expectError(errorOf(kHead + "Pline 3\n0 0\n1 1\ninf 2\n"), "t.mif:6",
              "unparsable number 'inf' (point 3 of the pline");
  expectError(errorOf(kHead + "Region 1\n  4\n0 0\n1 nan\n1 1\n0 1\n"), "t.mif:6", "unparsable number 'nan'");
  // A keyword there still ends the points: too few of them, at the count's line.
  expectError(errorOf(kHead + "Region 1\n 4\n0 0\n1 0\n1 1\n  Pen (1,2,3)\n"), "t.mif:4",
              "region declares 4 points but only 3 follow");
}

TEST(MifReaderErrors, HugeDeclaredCountsFailFastWithoutAllocating)
{
  const auto start = std::chrono::steady_clock::now();
  expectError(errorOf(kHead + "Pline 1000000000\n0 0\n1 1\n"), "t.mif:3",
              "pline declares 1000000000 points but only 2 follow");
  expectError(errorOf(kHead + "Pline\n 2000000000\n0 0\n1 1\n"), "t.mif:4", "declares 2000000000 points");
  expectError(errorOf(kHead + "Pline Multiple 1000000000\n 2\n0 0\n1 1\n"), "t.mif:3",
              "declares 1000000000 sections but only 1 follow");
  expectError(errorOf(kHead + "Region 1000000000\n 3\n0 0\n1 0\n1 1\n"), "t.mif:3",
              "declares 1000000000 polygons but only 1 follow");
  expectError(errorOf(kHead + "Region 1\n 9223372036854775807\n0 0\n1 0\n1 1\n"), "t.mif:4",
              "declares 9223372036854775807 points but only 3 follow");
  expectError(errorOf(kHead + "Multipoint 1000000000 0 0\n"), "t.mif:3",
              "declares 1000000000 points but only 1 follow");
  expectError(errorOf(kHead + "Collection 1000000000\n Line 0 0 1 1\n"), "t.mif:3",
              "declares 1000000000 members but only 1 follow");
  expectError(errorOf("Version 300\nColumns 1000000000\n a Char(1)\nData\n"), "t.mif:2",
              "Columns declares 1000000000 but 1 column lines follow");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

// --- The GDAL corpus ---

TEST(MifCorpus, AllGeomsAgreesWithGdal)
{
  const MifFile file = readMif(corpus("all_geoms.mif"));
  EXPECT_TRUE(file.mid_path.empty());
  EXPECT_EQ(file.version, 300);
  EXPECT_EQ(file.charset, "Neutral");
  EXPECT_EQ(file.delimiter, ',');
  EXPECT_TRUE(file.columns.empty());
  EXPECT_EQ(kinds(file, true), (std::vector<std::string>{"point", "point", "point", "line", "line", "line", "multiline",
                                                         "polygon", "polygon", "polygon", "line", "line", "point",
                                                         "multipoint", "polygon", "collection"}));
  EXPECT_EQ(kinds(file, false),
            (std::vector<std::string>{"point", "point", "point", "line", "pline", "pline", "pline", "rect", "roundrect",
                                      "ellipse", "arc", "arc", "text", "multipoint", "region", "collection"}));
  const std::vector<int> lines = {7, 9, 12, 15, 17, 22, 26, 36, 40, 44, 48, 52, 54, 62, 66, 73};
  for (std::size_t i = 0; i < lines.size() && i < file.objects.size(); ++i)
    EXPECT_EQ(file.objects[i].line, lines[i]) << "object " << i;
  ASSERT_EQ(file.objects.size(), 16u);
  expectPoint(file.objects[2].parts[0][0], 4, 5);
  expectPoint(file.objects[4].parts[0][1], 2, 3);
  ASSERT_EQ(file.objects[6].parts.size(), 2u);
  expectPoint(file.objects[6].parts[1][1], 5, 6);
  expectPoint(file.objects[12].parts[0][0], 1, 2);
  EXPECT_EQ(file.objects[12].text, "text");
  // Collection: region (4 points), line (2), multipoint (2).
  ASSERT_EQ(file.objects[15].parts.size(), 3u);
  EXPECT_EQ(file.objects[15].parts[0].size(), 4u);
  EXPECT_EQ(file.objects[15].parts[1].size(), 2u);
  EXPECT_EQ(file.objects[15].parts[2].size(), 2u);
}

TEST(MifCorpus, MultilineMidAgreesWithGdal)
{
  const MifFile file = readMif(corpus("multilinemid.mif"));
  EXPECT_EQ(file.mid_path, corpus("multilinemid.mid"));
  EXPECT_EQ(file.version, 410);
  EXPECT_EQ(file.charset, "WindowsLatin1");
  EXPECT_FALSE(file.metres);
  EXPECT_TRUE(file.has_bounds);
  EXPECT_EQ(file.coordsys_line, 5);
  ASSERT_EQ(file.columns.size(), 3u);
  EXPECT_EQ(file.columns[2].name, "Awesome");
  EXPECT_EQ(file.columns[2].type, "Logical");
  EXPECT_EQ(kinds(file, true), (std::vector<std::string>{"line", "line"}));
  EXPECT_EQ(kinds(file, false), (std::vector<std::string>{"pline", "pline"}));
  ASSERT_EQ(file.objects.size(), 2u);
  EXPECT_EQ(file.objects[0].fields, (std::vector<std::string>{"NAME1", "MULTI\n\nLINE", "F"}));
  EXPECT_EQ(file.objects[1].fields, (std::vector<std::string>{"NAME2", "MULTI\nLINE2", "F"}));
  EXPECT_EQ(file.objects[0].mid_line, 1);
  EXPECT_EQ(file.objects[1].mid_line, 4);
  expectPoint(file.objects[1].parts[0][2], 483276.11, 6738551.17);
  EXPECT_EQ(describeObjects(file), "0 pline 3 NAME1\tMULTI\\n\\nLINE\tF\n1 pline 3 NAME2\tMULTI\\nLINE2\tF\n");
}

TEST(MifCorpus, SingleFieldAgreesWithGdal)
{
  const MifFile file = readMif(corpus("single_field.mif"));
  EXPECT_EQ(kinds(file, true), (std::vector<std::string>{"none", "none", "none"}));
  ASSERT_EQ(file.objects.size(), 3u);
  EXPECT_EQ(file.objects[0].fields, (std::vector<std::string>{"1"}));
  EXPECT_EQ(file.objects[1].fields, (std::vector<std::string>{""}));
  EXPECT_EQ(file.objects[2].fields, (std::vector<std::string>{"3"}));
  EXPECT_EQ(describeObjects(file), "0 none 0 1\n1 none 0 \n2 none 0 3\n");
}

// --- Files ---

class MifFiles : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("mif_reader_test_" + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const
  {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  std::filesystem::path dir_;
};

TEST_F(MifFiles, UnreadableFile)
{
  try
  {
    readMif((dir_ / "missing.mif").string());
    FAIL() << "no error";
  }
  catch (const ParseError& e)
  {
    EXPECT_EQ(std::string(e.what()), (dir_ / "missing.mif").string() + ":0: cannot open");
    EXPECT_EQ(e.line(), 0);
  }
  EXPECT_THROW(readMif(dir_.string()), ParseError);
}

TEST_F(MifFiles, UpperCaseMidAndMissingMid)
{
  const std::string mif = write("a.mif", "Version 300\nColumns 1\n a Char(9)\nData\nPoint 1 1\n");
  EXPECT_TRUE(readMif(mif).mid_path.empty());
  const std::string mid = write("a.MID", "hello\n");
  const MifFile file = readMif(mif);
  EXPECT_EQ(file.mid_path, mid);
  EXPECT_EQ(file.objects.at(0).fields, (std::vector<std::string>{"hello"}));
  write("b.MIF", "Version 300\nColumns 1\n a Char(9)\nData\nNone\n");
  write("b.MID", "upper\n");
  EXPECT_EQ(readMif((dir_ / "b.MIF").string()).objects.at(0).fields.at(0), "upper");
}

TEST_F(MifFiles, MidErrorsNameTheMidFile)
{
  const std::string mif = write("c.mif", "Version 300\nColumns 1\n a Char(9)\nData\nNone\n");
  const std::string mid = write("c.mid", "one\ntwo\n");
  try
  {
    readMif(mif);
    FAIL() << "no error";
  }
  catch (const ParseError& e)
  {
    EXPECT_EQ(e.file(), mid);
    EXPECT_EQ(e.line(), 2);
  }
}

// --- Robustness ---

TEST(MifReaderRobustness, MutatedCorpusOnlyEverThrowsParseError)
{
  std::ifstream in(corpus("all_geoms.mif"), std::ios::binary);
  const std::string original((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(original.empty());
  const std::string alphabet = "0123456789 -+.,()\"\n\tePLRxX";
  std::mt19937 random(12345);
  int parsed = 0;
  for (int round = 0; round < 3000; ++round)
  {
    std::string text = original;
    const int edits = 1 + static_cast<int>(random() % 4);
    for (int e = 0; e < edits; ++e)
    {
      const std::size_t at = random() % text.size();
      switch (random() % 3)
      {
        case 0:
          text[at] = alphabet[random() % alphabet.size()];
          break;
        case 1:
          text.erase(at, 1 + random() % 8);
          break;
        default:
          text.insert(at, 1, alphabet[random() % alphabet.size()]);
      }
      if (text.empty())
        text = "x";
    }
    std::istringstream mif(text);
    std::istringstream mid(text);
    try
    {
      const MifFile file = parseMif(mif, "m.mif", round % 2 ? &mid : nullptr, "m.mid");
      describeObjects(file);
      ++parsed;
    }
    catch (const ParseError&)
    {
    }
  }
  EXPECT_GT(parsed, 0);
}

TEST(MifReaderRobustness, TwoParsesDoNotShareState)
{
  const MifFile a = parse("Transform 2 2 0 0\nDelimiter \",\"\nCoordSys NonEarth Units \"cm\"\nData\nPoint 1 1\n");
  const MifFile b = parse(kHead + "Point 1 1\n");
  expectPoint(a.objects[0].parts[0][0], 0.02, 0.02);
  expectPoint(b.objects[0].parts[0][0], 1, 1);
  EXPECT_EQ(b.delimiter, '\t');
}

}  // namespace
}  // namespace map_processing
