#include "mission_planner/linear_assignment.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace mission_planner
{
namespace
{
constexpr double kInf = std::numeric_limits<double>::infinity();

void validateCosts(const CostMatrix& costs, const char* caller)
{
  const std::vector<double>& values = costs.values();
  for (std::size_t k = 0; k < values.size(); ++k)
  {
    const double c = values[k];
    if (c - c == 0.0 || c == kInf)  // finite, or forbidden
      continue;
    const std::size_t row = k / costs.cols();
    const std::size_t col = k % costs.cols();
    throw std::invalid_argument(std::string(caller) + ": cost at row " + std::to_string(row) + ", column " +
                                std::to_string(col) + " is " + (std::isnan(c) ? "NaN" : "-inf") +
                                " (only finite costs and +inf for a forbidden pair are allowed)");
  }
  if (costs.rows() > static_cast<std::size_t>(INT_MAX) || costs.cols() > static_cast<std::size_t>(INT_MAX))
    throw std::invalid_argument(std::string(caller) + ": matrix too large");
}

AssignmentSolution makeSolution(const CostMatrix& costs, std::vector<int> row_to_col)
{
  AssignmentSolution s;
  s.row_to_col = std::move(row_to_col);
  s.col_to_row.assign(costs.cols(), -1);
  for (std::size_t r = 0; r < s.row_to_col.size(); ++r)
  {
    const int c = s.row_to_col[r];
    if (c < 0)
      continue;
    s.col_to_row[c] = static_cast<int>(r);
    s.total += costs(r, c);
    ++s.assigned;
  }
  return s;
}

/// Path length in the problem extended by one private "unassigned" column per row of cost (1, 0): `level`
/// counts rows left unassigned, `value` sums finite costs. Compared lexicographically, so leaving fewer
/// rows unassigned always wins, without a big-M constant that would swamp the finite costs' precision.
struct LexCost
{
  std::int64_t level;
  double value;
};

LexCost operator+(LexCost a, LexCost b)
{
  return {a.level + b.level, a.value + b.value};
}
LexCost operator-(LexCost a, LexCost b)
{
  return {a.level - b.level, a.value - b.value};
}
bool operator<(LexCost a, LexCost b)
{
  return a.level < b.level || (a.level == b.level && a.value < b.value);
}
bool operator==(LexCost a, LexCost b)
{
  return a.level == b.level && a.value == b.value;
}

template <typename Value>
struct PathCost;

/// Plain costs: exact when every row can be assigned, which always holds without forbidden pairs.
template <>
struct PathCost<double>
{
  static constexpr bool kCanLeaveUnassigned = false;
  static double zero() { return 0.0; }
  static double infinite() { return kInf; }
  static double unassigned() { return kInf; }
  // A forbidden cost is +inf and so never shortens a distance: no test needed in the inner loop.
  static bool allowed(double) { return true; }
  static double reduced(double base, double cost, double v) { return base + cost - v; }
};

template <>
struct PathCost<LexCost>
{
  static constexpr bool kCanLeaveUnassigned = true;
  static LexCost zero() { return {0, 0.0}; }
  static LexCost infinite() { return {std::numeric_limits<std::int64_t>::max(), kInf}; }
  static LexCost unassigned() { return {1, 0.0}; }
  static bool allowed(double cost) { return cost != kInf; }
  static LexCost reduced(LexCost base, double cost, LexCost v)
  {
    return {base.level - v.level, base.value + cost - v.value};
  }
};

/// Shortest augmenting paths on an nr x nc row-major problem with nr <= nc, one search per row, keeping
/// reduced costs non-negative with potentials u (rows) and v (columns, 0 while free). Fills col4row (-1 =
/// unassigned). With Value = double returns false as soon as a row has no augmenting path; LexCost then
/// also offers each reached row its private unassigned column, so a new row may displace a worse one.
template <typename Value>
bool augmentRows(const double* cost, int nr, int nc, std::vector<int>& col4row)
{
  using Cost = PathCost<Value>;
  const Value inf = Cost::infinite();
  std::vector<Value> u(nr, Cost::zero());
  std::vector<Value> v(nc, Cost::zero());
  std::vector<Value> sp(nc, inf);
  std::vector<int> path(nc, -1);
  std::vector<int> row4col(nc, -1);
  std::vector<int> remaining(nc);
  std::vector<int> rows_seen;
  std::vector<int> cols_seen;
  rows_seen.reserve(nr);
  cols_seen.reserve(nc);
  col4row.assign(nr, -1);

  for (int cur = 0; cur < nr; ++cur)
  {
    Value min_val = Cost::zero();
    int i = cur;
    int sink = -1;
    int drop_row = -1;
    Value best_unassigned = inf;
    int best_unassigned_row = -1;
    int num_remaining = nc;
    for (int it = 0; it < nc; ++it)
      remaining[it] = nc - 1 - it;
    std::fill(sp.begin(), sp.end(), inf);
    rows_seen.clear();
    cols_seen.clear();

    while (true)
    {
      rows_seen.push_back(i);
      if constexpr (Cost::kCanLeaveUnassigned)
      {
        // Every reached row's own unassigned column is free, with potential 0.
        const Value d = min_val + Cost::unassigned() - u[i];
        if (d < best_unassigned)
        {
          best_unassigned = d;
          best_unassigned_row = i;
        }
      }
      const Value base = min_val - u[i];
      const double* row = cost + static_cast<std::size_t>(i) * static_cast<std::size_t>(nc);
      int index = -1;
      Value lowest = inf;
      for (int it = 0; it < num_remaining; ++it)
      {
        const int j = remaining[it];
        const double c = row[j];
        if (Cost::allowed(c))
        {
          const Value r = Cost::reduced(base, c, v[j]);
          if (r < sp[j])
          {
            path[j] = i;
            sp[j] = r;
          }
        }
        // On ties prefer a free column: it ends the search.
        if (sp[j] < lowest || (sp[j] == lowest && row4col[j] == -1))
        {
          lowest = sp[j];
          index = it;
        }
      }
      if constexpr (Cost::kCanLeaveUnassigned)
      {
        if (best_unassigned < lowest || (best_unassigned == lowest && row4col[remaining[index]] != -1))
        {
          min_val = best_unassigned;
          drop_row = best_unassigned_row;
          break;
        }
      }
      if (lowest == inf)
        return false;
      min_val = lowest;
      const int j = remaining[index];
      cols_seen.push_back(j);
      remaining[index] = remaining[--num_remaining];
      if (row4col[j] == -1)
      {
        sink = j;
        break;
      }
      i = row4col[j];
    }

    u[cur] = u[cur] + min_val;
    for (const int r : rows_seen)
      if (r != cur)
        u[r] = u[r] + (min_val - sp[col4row[r]]);
    for (const int j : cols_seen)
      v[j] = v[j] - (min_val - sp[j]);

    int j = sink;
    if (sink < 0)
    {
      if (drop_row == cur)
        continue;
      j = col4row[drop_row];
      col4row[drop_row] = -1;
    }
    while (true)
    {
      const int r = path[j];
      row4col[j] = r;
      std::swap(col4row[r], j);
      if (r == cur)
        break;
    }
  }
  return true;
}

}  // namespace

AssignmentSolution solveMunkres(const CostMatrix& costs)
{
  validateCosts(costs, "solveMunkres");
  const bool transpose = costs.rows() > costs.cols();
  const CostMatrix transposed = transpose ? costs.transposed() : CostMatrix();
  const CostMatrix& small_rows = transpose ? transposed : costs;
  const int nr = static_cast<int>(small_rows.rows());
  const int nc = static_cast<int>(small_rows.cols());

  std::vector<int> col4row;
  if (nr > 0 && !augmentRows<double>(small_rows.values().data(), nr, nc, col4row))
    augmentRows<LexCost>(small_rows.values().data(), nr, nc, col4row);

  std::vector<int> row_to_col(costs.rows(), -1);
  for (int r = 0; r < nr; ++r)
  {
    if (col4row[r] < 0)
      continue;
    if (transpose)
      row_to_col[col4row[r]] = r;
    else
      row_to_col[r] = col4row[r];
  }
  return makeSolution(costs, std::move(row_to_col));
}

AssignmentSolution solveGreedy(const CostMatrix& costs)
{
  validateCosts(costs, "solveGreedy");
  struct Pair
  {
    double cost;
    int row;
    int col;
  };
  std::vector<Pair> pairs;
  pairs.reserve(costs.values().size());
  for (std::size_t r = 0; r < costs.rows(); ++r)
    for (std::size_t c = 0; c < costs.cols(); ++c)
      if (costs(r, c) != kInf)
        pairs.push_back({costs(r, c), static_cast<int>(r), static_cast<int>(c)});
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& a, const Pair& b)
            {
              if (a.cost != b.cost)
                return a.cost < b.cost;
              return a.row != b.row ? a.row < b.row : a.col < b.col;
            });

  std::vector<int> row_to_col(costs.rows(), -1);
  std::vector<char> col_taken(costs.cols(), 0);
  const std::size_t max_pairs = std::min(costs.rows(), costs.cols());
  std::size_t assigned = 0;
  for (const Pair& p : pairs)
  {
    if (assigned == max_pairs)
      break;
    if (row_to_col[p.row] >= 0 || col_taken[p.col])
      continue;
    row_to_col[p.row] = p.col;
    col_taken[p.col] = 1;
    ++assigned;
  }
  return makeSolution(costs, std::move(row_to_col));
}

}  // namespace mission_planner
