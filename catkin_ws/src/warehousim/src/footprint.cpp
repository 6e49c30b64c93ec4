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

bool overlap(const Footprint& a, const Footprint& b)
{
  return map_processing::rectanglesOverlap(rectangleOf(a), rectangleOf(b));
}

}  // namespace warehousim
