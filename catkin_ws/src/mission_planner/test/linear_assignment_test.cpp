#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "mission_planner/linear_assignment.h"

namespace mission_planner
{
namespace
{
constexpr double kF = CostMatrix::kForbidden;

/// Best (pairs, total) over all assignments, found by enumerating every injective partial map of the
/// smaller side into the larger one.
struct BruteForce
{
  std::size_t pairs = 0;
  double total = 0.0;
};

void enumerate(const CostMatrix& m, std::size_t row, std::vector<char>& col_used, std::size_t pairs, double total,
               BruteForce& best)
{
  if (row == m.rows())
  {
    if (pairs > best.pairs || (pairs == best.pairs && total < best.total))
      best = {pairs, total};
    return;
  }
  enumerate(m, row + 1, col_used, pairs, total, best);
  for (std::size_t c = 0; c < m.cols(); ++c)
  {
    if (col_used[c] || m(row, c) == kF)
      continue;
    col_used[c] = 1;
    enumerate(m, row + 1, col_used, pairs + 1, total + m(row, c), best);
    col_used[c] = 0;
  }
}

BruteForce bruteForce(const CostMatrix& costs)
{
  const CostMatrix m = costs.rows() > costs.cols() ? costs.transposed() : costs;
  std::vector<char> col_used(m.cols(), 0);
  BruteForce best;
  enumerate(m, 0, col_used, 0, 0.0, best);
  return best;
}

/// Checks that s is a well-formed assignment of costs that uses no forbidden pair.
void expectConsistent(const CostMatrix& costs, const AssignmentSolution& s)
{
  ASSERT_EQ(s.row_to_col.size(), costs.rows());
  ASSERT_EQ(s.col_to_row.size(), costs.cols());
  std::size_t pairs = 0;
  double total = 0.0;
  for (std::size_t r = 0; r < costs.rows(); ++r)
  {
    const int c = s.row_to_col[r];
    if (c < 0)
      continue;
    ASSERT_LT(static_cast<std::size_t>(c), costs.cols());
    EXPECT_EQ(s.col_to_row[c], static_cast<int>(r));
    EXPECT_NE(costs(r, c), kF) << "forbidden pair " << r << ":" << c;
    ++pairs;
    total += costs(r, c);
  }
  for (std::size_t c = 0; c < costs.cols(); ++c)
  {
    const int r = s.col_to_row[c];
    if (r >= 0)
    {
      EXPECT_EQ(s.row_to_col[r], static_cast<int>(c));
    }
  }
  EXPECT_EQ(s.assigned, pairs);
  EXPECT_EQ(s.total, total);
}

std::string describe(const CostMatrix& m)
{
  std::string out;
  for (std::size_t r = 0; r < m.rows(); ++r)
  {
    for (std::size_t c = 0; c < m.cols(); ++c)
      out += (m(r, c) == kF ? std::string("inf") : std::to_string(m(r, c))) + " ";
    out += "\n";
  }
  return out;
}

enum class Values
{
  SmallTies,
  MostlyZero,
  Large,
  Negative,
  Real,
  MixedMagnitude
};

double drawValue(Values kind, std::mt19937& rng)
{
  auto integer = [&rng](long lo, long hi)
  { return static_cast<double>(std::uniform_int_distribution<long>(lo, hi)(rng)); };
  switch (kind)
  {
    case Values::SmallTies:
      return integer(0, 3);
    case Values::MostlyZero:
      return integer(0, 5) == 0 ? 1.0 : 0.0;
    case Values::Large:
      return integer(0, 1000000000);
    case Values::Negative:
      return integer(-100, 100);
    case Values::Real:
      return std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
    case Values::MixedMagnitude:
      return integer(0, 1) ? 1e9 + integer(0, 2) : integer(-2, 2);
  }
  return 0.0;
}

/// Random rows x cols matrix: values of a random kind, random forbidden pairs and sometimes whole forbidden
/// rows or columns, so that often only a partial matching exists.
CostMatrix randomMatrix(std::size_t rows, std::size_t cols, std::mt19937& rng, Values* kind_out)
{
  const Values kind = static_cast<Values>(std::uniform_int_distribution<int>(0, 5)(rng));
  const double forbid_p[] = {0.0, 0.0, 0.15, 0.4, 0.7, 0.9};
  const double p = forbid_p[std::uniform_int_distribution<int>(0, 5)(rng)];
  std::bernoulli_distribution forbid(p);
  CostMatrix m(rows, cols);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c)
      m(r, c) = forbid(rng) ? kF : drawValue(kind, rng);
  std::bernoulli_distribution whole(0.2);
  if (rows > 0 && whole(rng))
  {
    const std::size_t r = std::uniform_int_distribution<std::size_t>(0, rows - 1)(rng);
    for (std::size_t c = 0; c < cols; ++c)
      m(r, c) = kF;
  }
  if (cols > 0 && whole(rng))
  {
    const std::size_t c = std::uniform_int_distribution<std::size_t>(0, cols - 1)(rng);
    for (std::size_t r = 0; r < rows; ++r)
      m(r, c) = kF;
  }
  *kind_out = kind;
  return m;
}

enum class Shape
{
  Wide,
  Tall,
  Square
};

void compareWithBruteForce(Shape shape, unsigned seed, int count)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> size(0, 7);
  for (int k = 0; k < count; ++k)
  {
    std::size_t rows = size(rng);
    std::size_t cols = size(rng);
    if (shape == Shape::Square)
      cols = rows;
    else if (rows == cols)
      continue;
    else if ((shape == Shape::Wide) != (rows < cols))
      std::swap(rows, cols);
    Values kind;
    const CostMatrix m = randomMatrix(rows, cols, rng, &kind);
    const BruteForce expected = bruteForce(m);
    const AssignmentSolution s = solveMunkres(m);
    SCOPED_TRACE("case " + std::to_string(k) + ", " + std::to_string(rows) + "x" + std::to_string(cols) + ":\n" +
                 describe(m));
    expectConsistent(m, s);
    ASSERT_EQ(s.assigned, expected.pairs);
    if (kind == Values::Real)
      ASSERT_NEAR(s.total, expected.total, 1e-12 * static_cast<double>(rows + cols));
    else
      ASSERT_EQ(s.total, expected.total);
  }
}

TEST(MunkresTest, EqualsBruteForceWhenRowsFewerThanColumns)
{
  compareWithBruteForce(Shape::Wide, 11, 4000);
}

TEST(MunkresTest, EqualsBruteForceWhenRowsMoreThanColumns)
{
  compareWithBruteForce(Shape::Tall, 12, 4000);
}

TEST(MunkresTest, EqualsBruteForceOnSquareMatrices)
{
  compareWithBruteForce(Shape::Square, 13, 3000);
}

/// Independent reference for sizes beyond brute force: the classic O(n^2 m) Hungarian algorithm in exact
/// 64-bit integers, with forbidden pairs replaced by a big M that exceeds any difference of finite totals.
BruteForce integerBigMReference(const CostMatrix& costs)
{
  const CostMatrix m = costs.rows() > costs.cols() ? costs.transposed() : costs;
  const int n = static_cast<int>(m.rows());
  const int w = static_cast<int>(m.cols());
  std::int64_t lo = 0;
  std::int64_t hi = 0;
  for (double c : m.values())
    if (c != kF)
    {
      lo = std::min(lo, static_cast<std::int64_t>(c));
      hi = std::max(hi, static_cast<std::int64_t>(c));
    }
  const std::int64_t big_m = static_cast<std::int64_t>(n) * (hi - lo + 1) + 1;
  auto a = [&](int i, int j)
  {
    const double c = m(i - 1, j - 1);
    return c == kF ? big_m : static_cast<std::int64_t>(c) - lo;
  };
  const std::int64_t inf = std::numeric_limits<std::int64_t>::max() / 4;
  std::vector<std::int64_t> u(n + 1, 0);
  std::vector<std::int64_t> v(w + 1, 0);
  std::vector<int> p(w + 1, 0);
  std::vector<int> way(w + 1, 0);
  for (int i = 1; i <= n; ++i)
  {
    p[0] = i;
    int j0 = 0;
    std::vector<std::int64_t> minv(w + 1, inf);
    std::vector<char> used(w + 1, 0);
    do
    {
      used[j0] = 1;
      const int i0 = p[j0];
      std::int64_t delta = inf;
      int j1 = 0;
      for (int j = 1; j <= w; ++j)
        if (!used[j])
        {
          const std::int64_t cur = a(i0, j) - u[i0] - v[j];
          if (cur < minv[j])
          {
            minv[j] = cur;
            way[j] = j0;
          }
          if (minv[j] < delta)
          {
            delta = minv[j];
            j1 = j;
          }
        }
      for (int j = 0; j <= w; ++j)
        if (used[j])
        {
          u[p[j]] += delta;
          v[j] -= delta;
        }
        else
          minv[j] -= delta;
      j0 = j1;
    } while (p[j0] != 0);
    do
    {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  BruteForce best;
  for (int j = 1; j <= w; ++j)
    if (p[j] != 0 && m(p[j] - 1, j - 1) != kF)
    {
      ++best.pairs;
      best.total += m(p[j] - 1, j - 1);
    }
  return best;
}

TEST(MunkresTest, EqualsIntegerReferenceOnLargerSparseMatrices)
{
  std::mt19937 rng(21);
  std::uniform_int_distribution<std::size_t> size(1, 60);
  const double densities[] = {0.0, 0.5, 0.9, 0.95, 0.98};
  for (int k = 0; k < 300; ++k)
  {
    const std::size_t rows = size(rng);
    const std::size_t cols = size(rng);
    std::bernoulli_distribution forbid(densities[k % 5]);
    std::uniform_int_distribution<long> value(-1000000, 1000000);
    CostMatrix m(rows, cols);
    // Every third matrix squeezes many rows into few columns, so rows compete for a partial matching.
    const std::size_t crowded = k % 3 == 0 ? cols / 4 + 1 : cols;
    for (std::size_t r = 0; r < rows; ++r)
      for (std::size_t c = 0; c < cols; ++c)
        m(r, c) = (forbid(rng) || (r % 2 == 0 && c >= crowded)) ? kF : static_cast<double>(value(rng));
    const BruteForce expected = integerBigMReference(m);
    const AssignmentSolution s = solveMunkres(m);
    SCOPED_TRACE("case " + std::to_string(k) + ", " + std::to_string(rows) + "x" + std::to_string(cols));
    expectConsistent(m, s);
    ASSERT_EQ(s.assigned, expected.pairs);
    ASSERT_EQ(s.total, expected.total);
  }
}

TEST(MunkresTest, PaperMatrixC0)
{
  // Rows: docks b, r, g, y; columns: loading stations m1..m5 (distances in the paper's Table).
  const CostMatrix c0 = CostMatrix::fromRows({{7806, 7663, 7663, 5796, 5796},
                                              {7805, 7662, 7662, 5795, 5795},
                                              {7407, 5825, 5825, 5797, 5797},
                                              {7410, 5827, 5827, 5800, 5800}});
  const AssignmentSolution s = solveMunkres(c0);
  expectConsistent(c0, s);
  EXPECT_EQ(s.total, 23243.0);
  EXPECT_EQ(s.assigned, 4u);
  // m4/m5 and m2/m3 are identical columns: b, r take m4, m5 and g, y take m2, m3, in either order.
  EXPECT_EQ(std::min(s.row_to_col[0], s.row_to_col[1]), 3);
  EXPECT_EQ(std::max(s.row_to_col[0], s.row_to_col[1]), 4);
  EXPECT_EQ(std::min(s.row_to_col[2], s.row_to_col[3]), 1);
  EXPECT_EQ(std::max(s.row_to_col[2], s.row_to_col[3]), 2);
  EXPECT_EQ(s.col_to_row[0], -1);
  // The assignment X printed in the paper costs 26692, so it is not the optimum.
  EXPECT_LT(s.total, 26692.0);

  const AssignmentSolution t = solveMunkres(c0.transposed());
  EXPECT_EQ(t.total, 23243.0);
  EXPECT_EQ(t.assigned, 4u);
}

TEST(MunkresTest, NewRowDisplacesCostlierRowWhenOnlyPartialMatchingExists)
{
  // Column 1 is forbidden for everyone, so one row must stay unassigned; skipping the row whose search
  // fails would keep the first row (cost 10) instead of the second (cost 1).
  const CostMatrix m = CostMatrix::fromRows({{10, kF}, {1, kF}});
  const AssignmentSolution s = solveMunkres(m);
  expectConsistent(m, s);
  EXPECT_EQ(s.assigned, 1u);
  EXPECT_EQ(s.total, 1.0);
  EXPECT_EQ(s.row_to_col, (std::vector<int>{-1, 0}));

  const CostMatrix chain = CostMatrix::fromRows({{5, 1, kF}, {1, kF, kF}, {kF, 9, kF}});
  const AssignmentSolution t = solveMunkres(chain);
  expectConsistent(chain, t);
  EXPECT_EQ(t.assigned, 2u);
  EXPECT_EQ(t.total, 2.0);
  EXPECT_EQ(t.row_to_col, (std::vector<int>{1, 0, -1}));
}

TEST(MunkresTest, EmptyMatrices)
{
  for (const auto& shape : {std::make_pair(0, 0), std::make_pair(0, 3), std::make_pair(3, 0)})
  {
    const CostMatrix m(shape.first, shape.second);
    const AssignmentSolution s = solveMunkres(m);
    EXPECT_EQ(s.assigned, 0u);
    EXPECT_EQ(s.total, 0.0);
    EXPECT_EQ(s.row_to_col, std::vector<int>(shape.first, -1));
    EXPECT_EQ(s.col_to_row, std::vector<int>(shape.second, -1));
  }
}

TEST(MunkresTest, AllForbiddenAssignsNothing)
{
  const CostMatrix m(3, 4, kF);
  const AssignmentSolution s = solveMunkres(m);
  expectConsistent(m, s);
  EXPECT_EQ(s.assigned, 0u);
  EXPECT_EQ(s.row_to_col, std::vector<int>(3, -1));
}

TEST(MunkresTest, NegativeCosts)
{
  const CostMatrix m = CostMatrix::fromRows({{-5, -1}, {-4, -10}, {0, 3}});
  const AssignmentSolution s = solveMunkres(m);
  expectConsistent(m, s);
  EXPECT_EQ(s.total, -15.0);
  EXPECT_EQ(s.row_to_col, (std::vector<int>{0, 1, -1}));
}

TEST(MunkresTest, ForbiddenPairsKeepPrecisionOfHugeCosts)
{
  // A big-M substitute for the forbidden pairs would overflow or round away the small costs here.
  const CostMatrix huge = CostMatrix::fromRows({{1e300, kF, 3}, {-1e300, 1, kF}, {kF, 2, 1e300}});
  const BruteForce expected = bruteForce(huge);
  const AssignmentSolution s = solveMunkres(huge);
  expectConsistent(huge, s);
  EXPECT_EQ(s.assigned, expected.pairs);
  EXPECT_EQ(s.total, expected.total);

  const double b = 1e15;
  const CostMatrix fine = CostMatrix::fromRows({{b + 1, b, kF, 1}, {b, kF, b + 3, kF}, {kF, b + 2, b, kF}});
  const BruteForce expected_fine = bruteForce(fine);
  const AssignmentSolution t = solveMunkres(fine);
  expectConsistent(fine, t);
  EXPECT_EQ(t.assigned, 3u);
  EXPECT_EQ(t.total, expected_fine.total);
}

TEST(MunkresTest, RejectsNanAndMinusInfinityNamingTheEntry)
{
  CostMatrix m(3, 4, 1.0);
  m(1, 2) = std::numeric_limits<double>::quiet_NaN();
  try
  {
    solveMunkres(m);
    FAIL() << "NaN accepted";
  }
  catch (const std::invalid_argument& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("row 1, column 2"), std::string::npos) << what;
    EXPECT_NE(what.find("NaN"), std::string::npos) << what;
  }
  m(1, 2) = -kF;
  EXPECT_THROW(solveMunkres(m), std::invalid_argument);
  EXPECT_THROW(solveGreedy(m), std::invalid_argument);
  m(1, 2) = kF;
  EXPECT_NO_THROW(solveMunkres(m));
}

TEST(GreedyTest, TakesCheapestPairFirstEvenWhenSuboptimal)
{
  const CostMatrix m = CostMatrix::fromRows({{1, 2}, {2, 100}});
  const AssignmentSolution g = solveGreedy(m);
  expectConsistent(m, g);
  EXPECT_EQ(g.row_to_col, (std::vector<int>{0, 1}));
  EXPECT_EQ(g.total, 101.0);
  EXPECT_EQ(solveMunkres(m).total, 4.0);
}

TEST(GreedyTest, BreaksTiesByRowThenColumn)
{
  const AssignmentSolution g = solveGreedy(CostMatrix(2, 3, 0.0));
  EXPECT_EQ(g.row_to_col, (std::vector<int>{0, 1}));
  EXPECT_EQ(g.col_to_row, (std::vector<int>{0, 1, -1}));

  const AssignmentSolution h = solveGreedy(CostMatrix::fromRows({{5, 2, 2}, {2, 5, 5}, {2, 2, 5}}));
  EXPECT_EQ(h.row_to_col, (std::vector<int>{1, 0, 2}));
  EXPECT_EQ(h.total, 9.0);
}

TEST(GreedyTest, SkipsForbiddenPairsAndMayLeaveRowsUnassigned)
{
  const CostMatrix m = CostMatrix::fromRows({{0, 1}, {2, kF}});
  const AssignmentSolution g = solveGreedy(m);
  expectConsistent(m, g);
  EXPECT_EQ(g.assigned, 1u);
  EXPECT_EQ(g.row_to_col, (std::vector<int>{0, -1}));
  const AssignmentSolution s = solveMunkres(m);
  EXPECT_EQ(s.assigned, 2u);
  EXPECT_EQ(s.total, 3.0);

  const CostMatrix tall = CostMatrix::fromRows({{kF, 4}, {3, kF}, {1, 1}});
  const AssignmentSolution t = solveGreedy(tall);
  expectConsistent(tall, t);
  EXPECT_EQ(t.row_to_col, (std::vector<int>{1, -1, 0}));
  EXPECT_EQ(t.total, 5.0);
  EXPECT_EQ(solveMunkres(tall).total, 4.0);
}

TEST(GreedyTest, IsMaximalAndNeverBeatsMunkres)
{
  std::mt19937 rng(31);
  std::uniform_int_distribution<std::size_t> size(0, 7);
  for (int k = 0; k < 500; ++k)
  {
    Values kind;
    const CostMatrix m = randomMatrix(size(rng), size(rng), rng, &kind);
    const AssignmentSolution g = solveGreedy(m);
    const AssignmentSolution s = solveMunkres(m);
    SCOPED_TRACE(describe(m));
    expectConsistent(m, g);
    for (std::size_t r = 0; r < m.rows(); ++r)
      for (std::size_t c = 0; c < m.cols(); ++c)
        EXPECT_FALSE(g.row_to_col[r] < 0 && g.col_to_row[c] < 0 && m(r, c) != kF) << "pair " << r << ":" << c;
    EXPECT_GE(s.assigned, g.assigned);
    if (s.assigned == g.assigned)
    {
      EXPECT_LE(s.total, g.total + 1e-9);
    }
  }
}

}  // namespace
}  // namespace mission_planner
