#pragma once
/// Rectangular linear assignment: optimal (Munkres problem, shortest augmenting paths) and greedy.
#include <cstddef>
#include <vector>

#include "mission_planner/cost_matrix.h"

namespace mission_planner
{
/// A set of (row, column) pairs, each row and each column in at most one pair.
struct AssignmentSolution
{
  std::vector<int> row_to_col;  ///< column assigned to each row, -1 = unassigned
  std::vector<int> col_to_row;  ///< row assigned to each column, -1 = unassigned
  double total = 0;             ///< sum of the costs of the assigned pairs
  std::size_t assigned = 0;     ///< number of assigned pairs
};

/// Exact minimum-cost rectangular assignment.
///
/// Assigns as many pairs as possible without using a forbidden pair (CostMatrix::kForbidden), which is
/// min(rows, cols) when no pair is forbidden, and among all assignments of that size returns one of minimum
/// total cost. Finite costs may be negative. Forbidden pairs are never turned into large finite costs, so the
/// result is as precise as the finite costs allow.
///
/// Shortest augmenting paths with dual potentials (Jonker-Volgenant, as in Crouse 2016), always augmenting
/// from the smaller side: O(n^2 m) for n = min(rows, cols), m = max(rows, cols).
///
/// Throws std::invalid_argument naming the row and column of a NaN or -infinity cost.
AssignmentSolution solveMunkres(const CostMatrix& costs);

/// Greedy baseline: repeatedly assigns the cheapest remaining allowed pair whose row and column are both
/// free (ties broken by lower row, then lower column). Neither the total nor the number of pairs is
/// optimal in general.
///
/// Throws std::invalid_argument naming the row and column of a NaN or -infinity cost.
AssignmentSolution solveGreedy(const CostMatrix& costs);

}  // namespace mission_planner
