#include "mission_planner/cost_file.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <vector>

namespace mission_planner
{
namespace
{
bool isBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::string costCount(std::size_t n)
{
  return std::to_string(n) + (n == 1 ? " cost" : " costs");
}

double parseCost(const std::string& token, const std::string& name, std::size_t line, std::size_t column)
{
  const char* first = token.data();
  const char* last = token.data() + token.size();
  // std::from_chars takes no leading '+'; it is locale-independent, unlike strtod.
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+')
    ++first;
  double value = 0.0;
  const std::from_chars_result result = std::from_chars(first, last, value);
  if (result.ec == std::errc::result_out_of_range && result.ptr == last)
    throw CostFileError(name, line, column, "cost '" + token + "' is out of range");
  if (result.ec != std::errc() || result.ptr != last)
    throw CostFileError(name, line, column, "cannot parse '" + token + "' as a cost");
  if (std::isnan(value))
    throw CostFileError(name, line, column, "NaN is not a cost");
  if (value == -CostMatrix::kForbidden)
    throw CostFileError(name, line, column, "-inf is not a cost (inf forbids a pair)");
  return value;
}

}  // namespace

CostMatrix parseCostFile(std::istream& in, const std::string& name)
{
  std::vector<double> values;
  std::size_t cols = 0;
  std::size_t rows = 0;
  std::size_t first_row_line = 0;
  std::size_t line_number = 0;
  std::string line;
  std::string token;
  while (std::getline(in, line))
  {
    ++line_number;
    std::size_t pos = 0;
    while (pos < line.size() && isBlank(line[pos]))
      ++pos;
    if (pos == line.size() || line[pos] == '#')
      continue;

    std::size_t count = 0;
    std::size_t end_column = 1;
    while (pos < line.size())
    {
      const std::size_t start = pos;
      while (pos < line.size() && !isBlank(line[pos]))
        ++pos;
      token.assign(line, start, pos - start);
      values.push_back(parseCost(token, name, line_number, start + 1));
      ++count;
      end_column = pos + 1;
      while (pos < line.size() && isBlank(line[pos]))
        ++pos;
    }
    if (rows == 0)
    {
      cols = count;
      first_row_line = line_number;
    }
    else if (count != cols)
      throw CostFileError(name, line_number, end_column,
                          "row has " + costCount(count) + ", but the first row (line " +
                            std::to_string(first_row_line) + ") has " + std::to_string(cols));
    ++rows;
  }
  if (in.bad())
    throw CostFileError(name, line_number + 1, 1, "read error");
  if (rows == 0)
    throw CostFileError(name, 1, 1, "no cost rows");
  return CostMatrix(rows, cols, std::move(values));
}

CostMatrix readCostFile(const std::string& path)
{
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw CostFileError(path, 0, 0, "is a directory");
  std::ifstream in(path);
  if (!in)
    throw CostFileError(path, 0, 0, "cannot open for reading");
  return parseCostFile(in, path);
}

}  // namespace mission_planner
