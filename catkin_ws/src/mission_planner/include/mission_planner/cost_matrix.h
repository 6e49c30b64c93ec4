#pragma once
/// Dense row-major cost matrix for assignment problems (rows: vehicles, columns: missions).
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mission_planner
{
class CostMatrix
{
public:
  /// Cost of a pair that must not be assigned.
  static constexpr double kForbidden = std::numeric_limits<double>::infinity();

  /// Empty 0 x 0 matrix.
  CostMatrix() = default;

  /// rows x cols matrix with every entry set to fill.
  CostMatrix(std::size_t rows, std::size_t cols, double fill = 0.0)
    : rows_(rows), cols_(cols), values_(rows * cols, fill)
  {
  }

  /// rows x cols matrix from row-major values; throws std::invalid_argument if values.size() != rows * cols.
  CostMatrix(std::size_t rows, std::size_t cols, std::vector<double> values)
    : rows_(rows), cols_(cols), values_(std::move(values))
  {
    if (values_.size() != rows_ * cols_)
      throw std::invalid_argument("CostMatrix: " + std::to_string(values_.size()) + " values for " +
                                  std::to_string(rows_) + " x " + std::to_string(cols_));
  }

  /// Matrix from a list of equally long rows; throws std::invalid_argument on a ragged row.
  static CostMatrix fromRows(const std::vector<std::vector<double>>& rows)
  {
    const std::size_t cols = rows.empty() ? 0 : rows.front().size();
    std::vector<double> values;
    values.reserve(rows.size() * cols);
    for (std::size_t r = 0; r < rows.size(); ++r)
    {
      if (rows[r].size() != cols)
        throw std::invalid_argument("CostMatrix: row " + std::to_string(r) + " has " + std::to_string(rows[r].size()) +
                                    " values, expected " + std::to_string(cols));
      values.insert(values.end(), rows[r].begin(), rows[r].end());
    }
    return CostMatrix(rows.size(), cols, std::move(values));
  }

  /// Number of rows.
  std::size_t rows() const { return rows_; }
  /// Number of columns.
  std::size_t cols() const { return cols_; }
  /// True if the matrix has no entries.
  bool empty() const { return values_.empty(); }

  /// Entry (r, c); unchecked, requires r < rows() and c < cols().
  double& operator()(std::size_t r, std::size_t c) { return values_[r * cols_ + c]; }
  /// Entry (r, c); unchecked, requires r < rows() and c < cols().
  double operator()(std::size_t r, std::size_t c) const { return values_[r * cols_ + c]; }

  /// All entries, row-major.
  const std::vector<double>& values() const { return values_; }

  /// The cols() x rows() transpose.
  CostMatrix transposed() const
  {
    CostMatrix t(cols_, rows_);
    for (std::size_t r = 0; r < rows_; ++r)
      for (std::size_t c = 0; c < cols_; ++c)
        t.values_[c * rows_ + r] = values_[r * cols_ + c];
    return t;
  }

private:
  std::size_t rows_ = 0;
  std::size_t cols_ = 0;
  std::vector<double> values_;
};

}  // namespace mission_planner
