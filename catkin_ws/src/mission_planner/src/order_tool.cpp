// order_tool: the loading groups of a scenario's truck orders, validated against a map.
#include <map_processing/floorplan_reader.h>
#include <map_processing/lane_builder.h>

#include <boost/program_options.hpp>
#include <iostream>

#include "mission_planner/mission.h"
#include "mission_planner/truck_order.h"

namespace po = boost::program_options;

int main(int argc, char** argv)
{
  std::string map, directory;
  po::options_description options("order_tool --map MAP.mif DIR");
  options.add_options()("help,h", "this help")("map", po::value(&map), "floorplan the orders must fit")(
    "dir", po::value(&directory), "scenario directory: one truck order XML file per truck");
  po::positional_options_description positional;
  positional.add("dir", 1);
  try
  {
    po::variables_map vm;
    po::store(po::command_line_parser(argc, argv).options(options).positional(positional).run(), vm);
    po::notify(vm);
    if (vm.count("help"))
    {
      std::cout << options << "\n";
      return 0;
    }
    if (map.empty() || directory.empty())
    {
      std::cerr << "order_tool: need --map MAP.mif and a scenario directory\n" << options << "\n";
      return 2;
    }
    const std::vector<mission_planner::TruckOrder> orders = mission_planner::readScenario(directory);
    const map_processing::LaneGraph graph =
      map_processing::buildLaneGraph(map_processing::readFloorplan(map), map_processing::GraphParams());
    mission_planner::validateAgainstMap(orders, graph);
    const mission_planner::MissionPlan plan = mission_planner::makeMissions(orders);
    for (const mission_planner::TruckOrder& order : orders)
      std::cout << mission_planner::loadingGroupsLine(plan, order.truck) << "\n";
    return 0;
  }
  catch (const std::exception& e)  // OrderError and ParseError carry file:line
  {
    std::cerr << e.what() << "\n";
  }
  return 2;
}
