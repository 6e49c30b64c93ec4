#include "task_scheduler/route_markers.h"

#include <array>

namespace task_scheduler
{
namespace
{
std_msgs::ColorRGBA colour(std::size_t vehicle, float alpha)
{
  // Eight distinguishable hues; a larger fleet repeats them.
  static const std::array<std::array<float, 3>, 8> palette = {{{0.90f, 0.10f, 0.10f},
                                                               {0.10f, 0.45f, 0.90f},
                                                               {0.10f, 0.70f, 0.20f},
                                                               {0.95f, 0.60f, 0.05f},
                                                               {0.60f, 0.20f, 0.80f},
                                                               {0.05f, 0.75f, 0.75f},
                                                               {0.85f, 0.30f, 0.60f},
                                                               {0.45f, 0.45f, 0.45f}}};
  const auto& rgb = palette[vehicle % palette.size()];
  std_msgs::ColorRGBA c;
  c.r = rgb[0];
  c.g = rgb[1];
  c.b = rgb[2];
  c.a = alpha;
  return c;
}

visualization_msgs::Marker arcsMarker(const map_processing::LaneGraph& graph, const std::vector<std::uint32_t>& arcs,
                                      const std::string& ns, int id, double width, const std_msgs::ColorRGBA& c,
                                      const std_msgs::Header& header)
{
  visualization_msgs::Marker m;
  m.header = header;
  m.ns = ns;
  m.id = id;
  m.type = visualization_msgs::Marker::LINE_LIST;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = width;
  m.color = c;
  for (std::uint32_t a : arcs)
  {
    if (a >= graph.arcs().size())
      continue;  // a state from another graph: draw what can be drawn
    const map_processing::Polyline& points = graph.arc(a).points;
    for (std::size_t i = 1; i < points.size(); ++i)
      for (const map_processing::Point2& p : {points[i - 1], points[i]})
      {
        geometry_msgs::Point q;
        q.x = p.x;
        q.y = p.y;
        q.z = 0.05;
        m.points.push_back(q);
      }
  }
  return m;
}

}  // namespace

visualization_msgs::MarkerArray routeMarkers(const map_processing::LaneGraph& graph,
                                             const warehouse_msgs::VehicleStateArray& states)
{
  visualization_msgs::MarkerArray markers;
  visualization_msgs::Marker clear;
  clear.header = states.header;
  clear.header.frame_id = "map";
  clear.action = visualization_msgs::Marker::DELETEALL;
  markers.markers.push_back(clear);
  std_msgs::Header header = clear.header;
  for (std::size_t v = 0; v < states.vehicles.size(); ++v)
  {
    const warehouse_msgs::VehicleState& s = states.vehicles[v];
    const int id = static_cast<int>(v);
    markers.markers.push_back(arcsMarker(graph, s.route_arcs, "route", id, 0.08, colour(v, 0.5f), header));
    markers.markers.push_back(arcsMarker(graph, s.granted_arcs, "granted", id, 0.25, colour(v, 0.9f), header));
  }
  return markers;
}

}  // namespace task_scheduler
