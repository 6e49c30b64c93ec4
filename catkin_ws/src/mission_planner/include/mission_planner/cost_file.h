#pragma once
/// Reading a cost matrix from text: one row per vehicle, whitespace-separated costs, `inf` forbids a pair.
#include <cstddef>
#include <istream>
#include <stdexcept>
#include <string>

#include "mission_planner/cost_matrix.h"

namespace mission_planner
{
/// Bad cost file, located: what() is "name:line:column: what is wrong" (1-based; 0:0 when the file itself
/// cannot be read).
class CostFileError : public std::runtime_error
{
public:
  CostFileError(const std::string& name, std::size_t line, std::size_t column, const std::string& message)
    : std::runtime_error(name + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message),
      line_(line),
      column_(column),
      message_(message)
  {
  }
  /// 1-based line, 0 if the file could not be read.
  std::size_t line() const { return line_; }
  /// 1-based character column, 0 if the file could not be read.
  std::size_t column() const { return column_; }
  /// What is wrong, without the location.
  const std::string& message() const { return message_; }

private:
  std::size_t line_;
  std::size_t column_;
  std::string message_;
};

/// Parses a cost matrix. Each non-blank line not starting with '#' (after leading whitespace) is one row of
/// whitespace-separated costs; `inf` in any letter case (optionally `+inf`) is CostMatrix::kForbidden. All rows
/// must have the same number of costs and there must be at least one.
///
/// Throws CostFileError for an unparsable or out-of-range number, NaN, -inf, a ragged row (located at the end
/// of that row), no rows at all, or a read error; `name` is used only in messages.
CostMatrix parseCostFile(std::istream& in, const std::string& name);

/// Opens and parses the file at path; throws CostFileError (at 0:0 if it cannot be opened).
CostMatrix readCostFile(const std::string& path);

}  // namespace mission_planner
