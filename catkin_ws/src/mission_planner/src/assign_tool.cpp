// assign_tool: solves one assignment problem from a cost file and prints the pairs.
//   assign_tool --costs FILE [--method munkres|greedy]
// prints "total=<sum> assignment=<row>:<col>,..." (0-based, rows ascending) and exits 0; bad input exits 2
// with "FILE:LINE:COLUMN: what is wrong" on stderr.
#include <boost/program_options.hpp>

#include <iostream>
#include <limits>
#include <string>

#include "mission_planner/cost_file.h"
#include "mission_planner/linear_assignment.h"

namespace po = boost::program_options;
using namespace mission_planner;

namespace
{
constexpr int kBadInput = 2;

void printSolution(const AssignmentSolution& s)
{
  // max_digits10 round-trips any double, so integer totals print exactly (e.g. 23243, not 2.324e+04).
  std::cout.precision(std::numeric_limits<double>::max_digits10);
  std::cout << std::defaultfloat << "total=" << s.total << " assignment=";
  const char* separator = "";
  for (std::size_t r = 0; r < s.row_to_col.size(); ++r)
  {
    if (s.row_to_col[r] < 0)
      continue;
    std::cout << separator << r << ":" << s.row_to_col[r];
    separator = ",";
  }
  std::cout << "\n";
}

}  // namespace

int main(int argc, char** argv)
{
  std::string costs_path;
  std::string method;
  po::options_description options("assign_tool options");
  options.add_options()("help,h", "show this help")(
    "costs", po::value<std::string>(&costs_path)->required(),
    "cost file: one row per vehicle of whitespace-separated costs, inf forbids a pair")(
    "method", po::value<std::string>(&method)->default_value("munkres"), "munkres (optimal) or greedy");
  try
  {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, options), vm);
    if (vm.count("help"))
    {
      std::cout << options << "\n";
      return 0;
    }
    po::notify(vm);
  }
  catch (const po::error& e)
  {
    std::cerr << "assign_tool: " << e.what() << "\n" << options << "\n";
    return kBadInput;
  }
  if (method != "munkres" && method != "greedy")
  {
    std::cerr << "assign_tool: unknown method '" << method << "' (munkres, greedy)\n";
    return kBadInput;
  }

  try
  {
    const CostMatrix costs = readCostFile(costs_path);
    printSolution(method == "munkres" ? solveMunkres(costs) : solveGreedy(costs));
  }
  catch (const CostFileError& e)
  {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
  return 0;
}
