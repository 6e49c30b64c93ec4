#include "map_processing/map_render.h"

#include <cairo.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <stdexcept>

namespace map_processing
{
namespace
{
struct Bounds
{
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = std::numeric_limits<double>::infinity();
  double max_x = -std::numeric_limits<double>::infinity();
  double max_y = -std::numeric_limits<double>::infinity();
  void add(Point2 p)
  {
    min_x = std::min(min_x, p.x);
    min_y = std::min(min_y, p.y);
    max_x = std::max(max_x, p.x);
    max_y = std::max(max_y, p.y);
  }
};

void tracePolygon(cairo_t* cr, const Polygon& polygon)
{
  for (std::size_t i = 0; i < polygon.size(); ++i)
  {
    if (i == 0)
      cairo_move_to(cr, polygon[i].x, polygon[i].y);
    else
      cairo_line_to(cr, polygon[i].x, polygon[i].y);
  }
  cairo_close_path(cr);
}

void tracePolyline(cairo_t* cr, const Polyline& line)
{
  for (std::size_t i = 0; i < line.size(); ++i)
  {
    if (i == 0)
      cairo_move_to(cr, line[i].x, line[i].y);
    else
      cairo_line_to(cr, line[i].x, line[i].y);
  }
}

void setStationColour(cairo_t* cr, NodeKind kind)
{
  switch (kind)
  {
    case NodeKind::Loading:
      cairo_set_source_rgb(cr, 0.1, 0.6, 0.1);
      break;
    case NodeKind::Unloading:
      cairo_set_source_rgb(cr, 0.8, 0.1, 0.1);
      break;
    case NodeKind::Dock:
      cairo_set_source_rgb(cr, 0.1, 0.3, 0.9);
      break;
    case NodeKind::Intersection:
      cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
      break;
  }
}

}  // namespace

void renderPng(const Floorplan& plan, const LaneGraph& graph, const std::string& path, double pixels_per_metre)
{
  Bounds bounds;
  for (const Polygon& room : plan.rooms)
    for (const Point2& p : room)
      bounds.add(p);
  for (const LaneNode& node : graph.nodes())
    bounds.add(node.position);
  if (!(bounds.max_x > bounds.min_x) || !(bounds.max_y > bounds.min_y))
    throw std::runtime_error(path + ": nothing to draw");
  const double margin = 1.0;
  const double label_room = 4.0;  // station names are written to the right of their node
  const int width = static_cast<int>((bounds.max_x - bounds.min_x + 2 * margin + label_room) * pixels_per_metre);
  const int height = static_cast<int>((bounds.max_y - bounds.min_y + 2 * margin) * pixels_per_metre);

  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
    cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height), cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> context(cairo_create(surface.get()), cairo_destroy);
  cairo_t* cr = context.get();

  cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);  // outside the floor is blocked
  cairo_paint(cr);
  // Map frame: metres, y up.
  cairo_translate(cr, 0.0, height);
  cairo_scale(cr, pixels_per_metre, -pixels_per_metre);
  cairo_translate(cr, margin - bounds.min_x, margin - bounds.min_y);
  const double px = 1.0 / pixels_per_metre;

  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  for (const Polygon& room : plan.rooms)
    tracePolygon(cr, room);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
  for (const Polygon& obstacle : plan.obstacles)
    tracePolygon(cr, obstacle);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
  cairo_set_line_width(cr, 3 * px);
  for (const Polyline& wall : plan.wall_lines)
  {
    tracePolyline(cr, wall);
    cairo_stroke(cr);
  }

  for (const LaneArc& arc : graph.arcs())
  {
    cairo_set_source_rgb(cr, arc.oneway ? 0.9 : 0.95, arc.oneway ? 0.5 : 0.7, 0.1);
    cairo_set_line_width(cr, (1.5 + std::min(arc.capacity, 6u)) * px);
    tracePolyline(cr, arc.points);
    cairo_stroke(cr);
  }
  for (const LaneNode& node : graph.nodes())
  {
    setStationColour(cr, node.kind);
    const double radius = (node.kind == NodeKind::Intersection ? 3.0 : 5.0) * px;
    cairo_arc(cr, node.position.x, node.position.y, radius, 0.0, 6.2832);
    cairo_fill(cr);
  }

  // Labels in device space, so text is upright and its size is in pixels.
  cairo_identity_matrix(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, std::max(9.0, 0.55 * pixels_per_metre));
  for (const LaneNode& node : graph.nodes())
  {
    if (node.kind == NodeKind::Intersection)
      continue;
    const double x = (node.position.x - bounds.min_x + margin) * pixels_per_metre;
    const double y = height - (node.position.y - bounds.min_y + margin) * pixels_per_metre;
    setStationColour(cr, node.kind);
    cairo_move_to(cr, x + 6, y - 6);
    cairo_show_text(cr, node.name.c_str());
  }

  if (cairo_surface_write_to_png(surface.get(), path.c_str()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(path + ": cannot write PNG");
}

}  // namespace map_processing
