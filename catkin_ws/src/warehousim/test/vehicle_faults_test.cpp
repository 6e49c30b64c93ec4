#include <gtest/gtest.h>

#include "warehousim/vehicle_faults.h"

namespace warehousim
{
namespace
{
TEST(VehicleFaultsTest, ParsesSlowPauseOfflineAndBreakEntries)
{
  const std::vector<VehicleFault> faults = parseFaults("agv_2:slow=0.5, agv_3:pause=150+100.5,", 4);
  ASSERT_EQ(faults.size(), 2u);
  EXPECT_EQ(faults[0].vehicle, 1u);
  EXPECT_DOUBLE_EQ(faults[0].speed_factor, 0.5);
  EXPECT_EQ(faults[0].pause_s, 0.0);
  EXPECT_EQ(faults[1].vehicle, 2u);
  EXPECT_DOUBLE_EQ(faults[1].pause_at, 150.0);
  EXPECT_DOUBLE_EQ(faults[1].pause_s, 100.5);
  EXPECT_TRUE(parseFaults("", 4).empty());
  const std::vector<VehicleFault> cut = parseFaults("agv_4:offline=20+30", 4);
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_DOUBLE_EQ(cut[0].offline_at, 20.0);
  EXPECT_DOUBLE_EQ(cut[0].offline_s, 30.0);
  EXPECT_EQ(cut[0].pause_s, 0.0);
  EXPECT_LT(cut[0].break_at, 0.0);
  const std::vector<VehicleFault> broken = parseFaults("agv_3:break=75.5", 4);
  ASSERT_EQ(broken.size(), 1u);
  EXPECT_EQ(broken[0].vehicle, 2u);
  EXPECT_DOUBLE_EQ(broken[0].break_at, 75.5);
  const std::vector<VehicleFault> restart = parseFaults("agv_1:restart=40+15", 4);
  ASSERT_EQ(restart.size(), 1u);
  EXPECT_DOUBLE_EQ(restart[0].restart_at, 40.0);
  EXPECT_DOUBLE_EQ(restart[0].restart_s, 15.0);
}

void expectRejected(const std::string& spec, const std::string& what)
{
  try
  {
    parseFaults(spec, 4);
    ADD_FAILURE() << spec << " was accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("faults: ", 0), 0u) << e.what();
  }
}

TEST(VehicleFaultsTest, BadEntriesNameWhatIsWrong)
{
  expectRejected("agv_5:slow=0.5", "no vehicle 'agv_5' among agv_1..agv_4");
  expectRejected("agv_0:slow=0.5", "no vehicle 'agv_0'");
  expectRejected("agv_01:slow=0.5", "no vehicle 'agv_01'");
  expectRejected("robot:slow=0.5", "no vehicle 'robot'");
  expectRejected("agv_1:slow=0", "(0, 1]");
  expectRejected("agv_1:slow=2", "(0, 1]");
  expectRejected("agv_1:slow=nan", "not a finite number");
  expectRejected("agv_1:slow=0.5x", "not a finite number");
  expectRejected("agv_1:pause=10", "pause=START+DURATION");
  expectRejected("agv_1:pause=10+0", "duration > 0");
  expectRejected("agv_1:pause=-1+5", "start must be >= 0");
  expectRejected("agv_1:pause=1e400+5", "not a finite number");
  expectRejected("agv_1:stop=5", "unknown kind 'stop'");
  expectRejected("agv_1:offline=5", "offline=START+DURATION");
  expectRejected("agv_1", "expected agv_N:slow=FACTOR");
  expectRejected("agv_1:break=-3", "start must be >= 0");
  expectRejected("agv_1:break=inf", "not a finite number");
  expectRejected("agv_1:break=10+5", "not a finite number");
  expectRejected("agv_1:restart=10", "restart=START+DURATION");
  expectRejected("agv_1:restart=10+0", "duration > 0");
}

}  // namespace
}  // namespace warehousim
