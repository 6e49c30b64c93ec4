#include "warehousim/footprint.h"

#include <map_processing/rectangle.h>

namespace warehousim
{
namespace
{
map_processing::Rectangle rectangleOf(const Footprint& f)
{
  return map_processing::rectangleAt(f.pose.position(), f.pose.yaw, f.length, f.width);
}

}  // namespace

double reach(const Footprint& f)
{
  return 0.5 * (f.length + f.width);
}

bool overlap(const Footprint& a, const Footprint& b)
{
  const map_processing::Point2 d = a.pose.position() - b.pose.position();
  const double r = reach(a) + reach(b);
  if (map_processing::dot(d, d) >= r * r)
    return false;  // the cheap test first: it runs for every pair of vehicles at every step
  return map_processing::rectanglesOverlap(rectangleOf(a), rectangleOf(b));
}

}  // namespace warehousim
