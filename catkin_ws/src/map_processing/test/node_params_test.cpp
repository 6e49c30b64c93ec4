// The node's parameters are declared once (MapNodeParams' visitFields): config/default.yaml holds every one with
// its default, and nothing else.
#include <gtest/gtest.h>
#include <warehouse_params/config_check.h>

#include "map_processing/map_processing_ros.h"

namespace map_processing
{
namespace
{
TEST(NodeParamsTest, TheConfigFileHoldsEveryFieldWithItsDefaultAndNothingElse)
{
  EXPECT_EQ(warehouse_params::configMismatches(MAP_PROCESSING_CONFIG, MapNodeParams()), std::vector<std::string>{});
}

}  // namespace
}  // namespace map_processing
