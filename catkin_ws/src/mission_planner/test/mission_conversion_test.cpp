// Missions to and from their message, without a master.
#include "mission_planner/mission_conversion.h"

#include <gtest/gtest.h>

namespace mission_planner
{
namespace
{
TEST(MissionConversionTest, RoundTripKeepsEveryField)
{
  Mission m;
  m.id = 7;
  m.pallet_type = "C";
  m.truck = "Truck-2";
  m.stop = 3;
  m.group = 1;
  const warehouse_msgs::Mission message = toMessage(m);
  EXPECT_EQ(message.input_station, "Loading-C");
  EXPECT_EQ(message.output_station, "Truck-2");
  const Mission back = fromMessage(message);
  EXPECT_EQ(back.id, m.id);
  EXPECT_EQ(back.pallet_type, m.pallet_type);
  EXPECT_EQ(back.truck, m.truck);
  EXPECT_EQ(back.stop, m.stop);
  EXPECT_EQ(back.group, m.group);
}

}  // namespace
}  // namespace mission_planner
