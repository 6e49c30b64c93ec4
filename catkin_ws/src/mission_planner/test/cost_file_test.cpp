#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "mission_planner/cost_file.h"

namespace mission_planner
{
namespace
{
CostMatrix parse(const std::string& text)
{
  std::istringstream in(text);
  return parseCostFile(in, "costs.txt");
}

/// The error parsing text raises, or "" if it parses.
std::string errorOf(const std::string& text)
{
  try
  {
    parse(text);
  }
  catch (const CostFileError& e)
  {
    return e.what();
  }
  return "";
}

TEST(CostFileTest, ParsesRowsSkippingCommentsAndBlankLines)
{
  const CostMatrix m = parse("# dock b, r\n\n  7806 7663\t5796\n   \n\t# still a comment\n7805 -2.5 +1e3\n");
  ASSERT_EQ(m.rows(), 2u);
  ASSERT_EQ(m.cols(), 3u);
  EXPECT_EQ(m(0, 0), 7806.0);
  EXPECT_EQ(m(0, 2), 5796.0);
  EXPECT_EQ(m(1, 1), -2.5);
  EXPECT_EQ(m(1, 2), 1000.0);
}

TEST(CostFileTest, InfInAnyCaseForbidsAPair)
{
  const CostMatrix m = parse("inf INF\nInf +inf\n");
  for (double c : m.values())
    EXPECT_EQ(c, CostMatrix::kForbidden);
}

TEST(CostFileTest, AcceptsWindowsLineEndingsAndNoFinalNewline)
{
  const CostMatrix m = parse("1 2\r\n3 4");
  ASSERT_EQ(m.rows(), 2u);
  EXPECT_EQ(m(1, 1), 4.0);
}

TEST(CostFileTest, UnparsableNumberIsLocatedAtItsColumn)
{
  EXPECT_EQ(errorOf("1 2 3\n4  x5 6\n"), "costs.txt:2:4: cannot parse 'x5' as a cost");
  EXPECT_EQ(errorOf("1 2,5\n"), "costs.txt:1:3: cannot parse '2,5' as a cost");
  EXPECT_EQ(errorOf("1 2 # trailing comment\n"), "costs.txt:1:5: cannot parse '#' as a cost");
  EXPECT_EQ(errorOf("\t12e\n"), "costs.txt:1:2: cannot parse '12e' as a cost");
}

TEST(CostFileTest, RejectsNanAndMinusInfinity)
{
  EXPECT_EQ(errorOf("1 nan\n"), "costs.txt:1:3: NaN is not a cost");
  EXPECT_EQ(errorOf("1 2\n3 NaN\n"), "costs.txt:2:3: NaN is not a cost");
  EXPECT_EQ(errorOf("-inf 2\n"), "costs.txt:1:1: -inf is not a cost (inf forbids a pair)");
  EXPECT_EQ(errorOf("1e999\n"), "costs.txt:1:1: cost '1e999' is out of range");
}

TEST(CostFileTest, RaggedRowIsLocatedAtItsEnd)
{
  EXPECT_EQ(errorOf("1 2 3\n# c\n4 5\n"), "costs.txt:3:4: row has 2 costs, but the first row (line 1) has 3");
  EXPECT_EQ(errorOf("1 2\n3 4 5  \n"), "costs.txt:2:6: row has 3 costs, but the first row (line 1) has 2");
}

TEST(CostFileTest, EmptyFileIsRejected)
{
  EXPECT_EQ(errorOf(""), "costs.txt:1:1: no cost rows");
  EXPECT_EQ(errorOf("# only a comment\n\n"), "costs.txt:1:1: no cost rows");
}

TEST(CostFileTest, ErrorCarriesItsLocation)
{
  try
  {
    parse("1 2\n3 ?\n");
    FAIL() << "no error";
  }
  catch (const CostFileError& e)
  {
    EXPECT_EQ(e.line(), 2u);
    EXPECT_EQ(e.column(), 3u);
    EXPECT_EQ(e.message(), "cannot parse '?' as a cost");
  }
}

TEST(CostFileTest, UnreadableFileIsRejected)
{
  EXPECT_THROW(readCostFile("/nonexistent/costs.txt"), CostFileError);
  try
  {
    readCostFile("/");
    FAIL() << "directory accepted";
  }
  catch (const CostFileError& e)
  {
    EXPECT_EQ(std::string(e.what()), "/:0:0: is a directory");
  }
}

}  // namespace
}  // namespace mission_planner
