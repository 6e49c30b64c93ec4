#include "map_processing/graph_export.h"

#include <yaml-cpp/yaml.h>

#include <sstream>

namespace map_processing
{
const char* nodeKindName(NodeKind kind)
{
  switch (kind)
  {
    case NodeKind::Loading:
      return "loading";
    case NodeKind::Unloading:
      return "unloading";
    case NodeKind::Dock:
      return "dock";
    case NodeKind::Intersection:
      break;
  }
  return "intersection";
}

void writeYaml(const LaneGraph& graph, std::ostream& out)
{
  YAML::Emitter yaml;
  yaml << YAML::BeginMap << YAML::Key << "nodes" << YAML::Value << YAML::BeginSeq;
  for (const LaneNode& node : graph.nodes())
  {
    yaml << YAML::Flow << YAML::BeginMap << YAML::Key << "id" << YAML::Value << node.id << YAML::Key << "x"
         << YAML::Value << node.position.x << YAML::Key << "y" << YAML::Value << node.position.y << YAML::Key << "kind"
         << YAML::Value << nodeKindName(node.kind) << YAML::Key << "name" << YAML::Value << node.name;
    if (!node.pallet_type.empty())
      yaml << YAML::Key << "pallet_type" << YAML::Value << node.pallet_type;
    yaml << YAML::EndMap;
  }
  yaml << YAML::EndSeq << YAML::Key << "arcs" << YAML::Value << YAML::BeginSeq;
  for (const LaneArc& arc : graph.arcs())
  {
    yaml << YAML::BeginMap << YAML::Key << "id" << YAML::Value << arc.id << YAML::Key << "from" << YAML::Value
         << arc.from << YAML::Key << "to" << YAML::Value << arc.to << YAML::Key << "length" << YAML::Value << arc.length
         << YAML::Key << "capacity" << YAML::Value << arc.capacity << YAML::Key << "oneway" << YAML::Value << arc.oneway
         << YAML::Key << "points" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const Point2& p : arc.points)
      yaml << YAML::Flow << YAML::BeginSeq << p.x << p.y << YAML::EndSeq;
    yaml << YAML::EndSeq << YAML::EndMap;
  }
  yaml << YAML::EndSeq << YAML::EndMap;
  out << yaml.c_str() << "\n";
}

void writeDot(const LaneGraph& graph, std::ostream& out)
{
  // 72 points per inch and one inch per metre keep the drawing to scale under neato -n2.
  out << "graph lanes {\n  node [shape=circle, width=0.2, fontsize=8];\n";
  for (const LaneNode& node : graph.nodes())
  {
    out << "  n" << node.id << " [pos=\"" << node.position.x * 72 << "," << node.position.y * 72 << "!\"";
    if (node.kind != NodeKind::Intersection)
      out << ", shape=box, label=\"" << node.name << "\"";
    else
      out << ", label=\"" << node.id << "\"";
    out << "];\n";
  }
  for (const LaneArc& arc : graph.arcs())
  {
    out << "  n" << arc.from << " -- n" << arc.to << " [label=\"" << arc.id << " (" << arc.capacity << ")\"";
    if (arc.oneway)
      out << ", dir=forward";
    out << "];\n";
  }
  out << "}\n";
}

std::string summaryLine(const LaneGraph& graph)
{
  std::ostringstream line;
  line << "nodes=" << graph.nodes().size() << " arcs=" << graph.arcs().size()
       << " loading=" << graph.stations(NodeKind::Loading).size()
       << " unloading=" << graph.stations(NodeKind::Unloading).size()
       << " docks=" << graph.stations(NodeKind::Dock).size() << " components=" << graph.components();
  return line.str();
}

}  // namespace map_processing
