// map_tool: a floorplan's lane graph from the command line (see the package README).
#include <boost/program_options.hpp>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "map_processing/floorplan_reader.h"
#include "map_processing/graph_export.h"
#include "map_processing/lane_builder.h"
#include "map_processing/map_render.h"
#include "map_processing/mif_reader.h"
#include "map_processing/movingai.h"
#include "map_processing/parse_error.h"
#include "map_processing/well_formed.h"

namespace po = boost::program_options;
using namespace map_processing;

namespace
{
constexpr int kBadInput = 2;

template <typename Write>
void writeFile(const std::string& path, Write write)
{
  std::ofstream out(path);
  if (!out)
    throw std::runtime_error(path + ": cannot open for writing");
  write(out);
  if (!out)
    throw std::runtime_error(path + ": write failed");
}

/// The paper's C0 layout: one row per dock, one column per loading station, each cell the
/// shortest distance dock -> loading station -> truck (metres).
void printCosts(const LaneGraph& graph, const std::string& truck_name)
{
  const NodeId truck = graph.findStation(truck_name);
  if (truck == kNoNode)
    throw std::runtime_error("no unloading station named " + truck_name);
  const std::vector<double> to_truck = graph.distancesFrom(truck);
  std::cout << "costs to " << truck_name << " (m)";
  const std::vector<NodeId> loadings = graph.stations(NodeKind::Loading);
  for (NodeId loading : loadings)
    std::cout << "\t" << graph.node(loading).name;
  std::cout << "\n" << std::fixed << std::setprecision(2);
  for (NodeId dock : graph.stations(NodeKind::Dock))
  {
    const std::vector<double> from_dock = graph.distancesFrom(dock);
    std::cout << graph.node(dock).name;
    for (NodeId loading : loadings)
      std::cout << "\t" << from_dock[loading] + to_truck[loading];
    std::cout << "\n";
  }
}

std::string readText(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error(path + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// --movingai: the grid map (and its task marks) as a floorplan STEM.mif/.mid; returns STEM.mif.
std::string importMovingAi(const std::string& map_file, const std::string& pd_file, double cell_m,
                           const std::string& stem)
{
  const GridMap grid = readMovingAiMap(readText(map_file), map_file);
  const std::vector<std::string> marks =
    pd_file.empty() ? defaultTaskMarks(grid) : readTaskMarks(readText(pd_file), pd_file, grid);
  const GridFloorplan plan = gridFloorplan(grid, marks, cell_m);
  writeFile(stem + ".mif", [&](std::ostream& out) { out << plan.mif; });
  writeFile(stem + ".mid", [&](std::ostream& out) { out << plan.mid; });
  std::cout << "movingai: " << map_file << ": " << grid.width << " x " << grid.height << " cells of " << cell_m
            << " m: " << plan.loading << " pickup (Loading-P*), " << plan.unloading << " delivery (D*), " << plan.docks
            << " endpoint (Dock-*) cells";
  if (plan.both_split > 0)
    std::cout << "; " << plan.both_split << " pickup-and-delivery cells split between the two";
  if (plan.cells_left_out > 0)
    std::cout << "; " << plan.cells_left_out << " marked cells on no lane left out";
  std::cout << " -> " << stem << ".mif/.mid\n";
  return stem + ".mif";
}

}  // namespace

int main(int argc, char** argv)
{
  GraphParams params;
  FloorplanLimits limits;
  std::string map, yaml, dot, png, objects, costs, movingai, pd, out;
  double cell_m = 1.5;
  bool single_lane = false, roadmaps = false;
  po::options_description options("map_tool MAP.mif [--yaml OUT] [--dot OUT] [--png OUT] | --objects FILE.mif");
  options.add_options()("help,h", "this help")("map", po::value(&map), "floorplan (.mif with its .mid)")(
    "yaml", po::value(&yaml), "write the graph as YAML")("dot", po::value(&dot), "write the graph as Graphviz DOT")(
    "png", po::value(&png), "draw floor, obstacles, lanes and stations")(
    "objects", po::value(&objects), "list every object of any MIF/MID file and exit")(
    "costs", po::value(&costs), "print dock -> loading -> this truck distances (the paper's C0)")(
    "margin", po::value(&params.safety_margin)->default_value(params.safety_margin), "safety margin (m)")(
    "resolution", po::value(&params.resolution)->default_value(params.resolution), "clearance grid cell (m)")(
    "load-length", po::value(&params.load_length)->default_value(params.load_length),
    "m, the load the vehicles carry, along them (1.2: a EUR pallet); lanes keep the larger of vehicle and load clear")(
    "load-width", po::value(&params.load_width)->default_value(params.load_width), "m, across the vehicle (0.8)")(
    "single-lane", po::bool_switch(&single_lane),
    "the paper's network: one two-way lane per aisle, however wide, no roadmap in open areas")(
    "roadmaps", po::bool_switch(&roadmaps), "open areas as lattices of lanes (open_area_roadmaps)")(
    "max-room-size", po::value(&limits.max_room_size_m)->default_value(limits.max_room_size_m),
    "largest width or height of the Rooms (m)")("movingai", po::value(&movingai),
                                                "a MovingAI grid map (.map) to import as a floorplan (with --out)")(
    "pd", po::value(&pd),
    "with --movingai: pibt2's task marks (.map.pd: p pickup, d delivery, s both, e endpoint, a all)")(
    "cell", po::value(&cell_m)->default_value(cell_m), "with --movingai: m per grid cell")(
    "out", po::value(&out), "with --movingai: the floorplan to write, OUT.mif and OUT.mid");
  po::positional_options_description positional;
  positional.add("map", 1);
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
    if (!objects.empty())
    {
      std::cout << describeObjects(readMif(objects));
      return 0;
    }
    if (!movingai.empty())
    {
      if (out.empty() || !map.empty())
        throw std::invalid_argument("--movingai takes --out STEM (the floorplan to write) and no MAP.mif");
      map = importMovingAi(movingai, pd, cell_m, out);
    }
    else if (!pd.empty() || !out.empty())
      throw std::invalid_argument("--pd and --out go with --movingai");
    if (map.empty())
    {
      std::cerr << "map_tool: no map given\n" << options << "\n";
      return kBadInput;
    }
    if (single_lane && roadmaps)
      throw std::invalid_argument("--single-lane and --roadmaps exclude each other");
    if (single_lane)
      params.useSingleLanes();
    if (roadmaps)
      params.open_area_roadmaps = true;
    std::string invalid = params.validate();
    if (invalid.empty())
      invalid = limits.validate();
    if (!invalid.empty())
      throw std::invalid_argument("parameter " + invalid);

    const Floorplan plan = readFloorplan(map, limits);
    const LaneBuildResult built = buildLaneGraphWithGrid(plan, params);
    for (const std::string& warning : built.warnings)
      std::cerr << "map_tool: warning: " << warning << "\n";
    std::cout << summaryLine(built.graph) << "\n";
    const WellFormedReport well_formed = wellFormedReport(built.graph);
    std::cout << well_formed.line << "\n";
    for (const std::string& detail : well_formed.details)
      std::cout << "  " << detail << "\n";
    if (!yaml.empty())
      writeFile(yaml, [&](std::ostream& out) { writeYaml(built.graph, out); });
    if (!dot.empty())
      writeFile(dot, [&](std::ostream& out) { writeDot(built.graph, out); });
    if (!png.empty())
      renderPng(plan, built.graph, png);
    if (!costs.empty())
      printCosts(built.graph, costs);
    return 0;
  }
  catch (const po::error& e)
  {
    std::cerr << "map_tool: " << e.what() << "\n";
  }
  catch (const std::exception& e)  // ParseError and GraphBuildError carry file:line or the station
  {
    std::cerr << e.what() << "\n";
  }
  return kBadInput;
}
