#include <gtest/gtest.h>

#include "warehouse_web/live_state.h"

namespace warehouse_web
{
namespace
{
nlohmann::json vehicle(const std::string& name, const std::string& state, const std::string& fault = "")
{
  return {{"name", name}, {"state", state}, {"x", 1.0}, {"y", 2.0}, {"fault", fault}};
}

std::vector<std::string> kinds(const nlohmann::json& alarms)
{
  std::vector<std::string> out;
  for (const nlohmann::json& alarm : alarms)
    out.push_back(alarm["kind"]);
  return out;
}

TEST(AlarmLogTest, AVehicleGoingDownOrOfflineAndComingBackRaisesOneAlarmEach)
{
  AlarmLog log(100);
  log.vehicleState(1.0, "agv_1", "idle", "");
  log.vehicleState(2.0, "agv_1", "moving", "");
  EXPECT_EQ(log.size(), 0u);
  log.vehicleState(3.0, "agv_1", "offline", "");
  log.vehicleState(4.0, "agv_1", "offline", "");  // still: no second alarm
  log.vehicleState(5.0, "agv_1", "waiting", "");
  log.vehicleState(6.0, "agv_1", "fault", "trapped at node 12");
  EXPECT_EQ(kinds(log.json()), (std::vector<std::string>{"offline", "online", "fault"}));
  EXPECT_EQ(log.json()[2]["text"], "agv_1 broke down: trapped at node 12");
  EXPECT_EQ(log.json()[0]["time_s"], 3.0);
  EXPECT_EQ(log.json()[0]["vehicle"], "agv_1");
}

TEST(AlarmLogTest, TheFleetConnectingAtTheStartIsNoAlarm)
{
  AlarmLog log(100);
  log.vehicleState(0.0, "agv_2", "offline", "");
  log.vehicleState(1.0, "agv_2", "idle", "");
  log.vehicleState(0.0, "agv_3", "idle", "");
  EXPECT_EQ(log.size(), 0u);
  log.vehicleState(2.0, "agv_2", "offline", "");
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log.json()[0]["text"], "agv_2 lost its link");
}

TEST(AlarmLogTest, AnUndeliverableMissionIsReportedOnceAndOnlyTheLatestAlarmsAreKept)
{
  AlarmLog log(3);
  log.undeliverable(1.0, 7, "cut off");
  log.undeliverable(2.0, 7, "cut off");
  EXPECT_EQ(log.size(), 1u);
  EXPECT_EQ(log.json()[0]["text"], "the pallet of mission 7 is undeliverable: cut off");
  for (int k = 0; k < 5; ++k)
    log.add({10.0 + k, "collision", "agv_1", "c" + std::to_string(k)});
  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(log.json()[0]["text"], "c2");  // oldest first, the oldest dropped
  EXPECT_EQ(log.json()[2]["text"], "c4");
}

TEST(LiveStateTest, AFrameHoldsEverythingWithEachVehiclesServiceAndANewSeq)
{
  LiveState state(10);
  const std::uint64_t r0 = state.revision();
  state.setVehicles(5.0, nlohmann::json::array({vehicle("agv_1", "moving"), vehicle("agv_2", "idle")}));
  EXPECT_NE(state.revision(), r0);
  state.setOutOfService({"agv_2"});
  state.setStatus({{"stations", nlohmann::json::array({{{"name", "Loading-A"}}})}, {"metrics", {{"pallets", 3}}}});
  const nlohmann::json first = nlohmann::json::parse(state.stateJson());
  const nlohmann::json second = nlohmann::json::parse(state.stateJson());
  EXPECT_EQ(first["type"], "state");
  EXPECT_EQ(second["seq"].get<int>(), first["seq"].get<int>() + 1);
  EXPECT_EQ(first["time_s"], 5.0);
  EXPECT_EQ(first["vehicles"][0]["in_service"], true);
  EXPECT_EQ(first["vehicles"][1]["in_service"], false);
  EXPECT_EQ(first["stations"][0]["name"], "Loading-A");
  EXPECT_EQ(first["trucks"], nlohmann::json::array());  // absent parts are empty, never missing
  EXPECT_EQ(first["missions"], nlohmann::json::object());
  EXPECT_EQ(first["metrics"]["pallets"], 3);
  EXPECT_EQ(first["alarms"], nlohmann::json::array());
}

TEST(LiveStateTest, AnAlarmQuotingBytesThatAreNotUtf8StillMakesAFrame)
{
  LiveState state(10);
  state.alarm({1.0, "refused", "", "truck order web-1 refused: web-1:1: unknown truck '\xc3('"});
  const nlohmann::json frame = nlohmann::json::parse(state.stateJson());
  EXPECT_EQ(frame["alarms"][0]["kind"], "refused");
}

TEST(LiveStateTest, TheRevisionMovesOnlyWithAChange)
{
  LiveState state(10);
  state.setOutOfService({"agv_1"});
  const std::uint64_t before = state.revision();
  state.setOutOfService({"agv_1"});
  state.setTime(0.0);
  state.setUndeliverable(1.0, {});
  state.stateJson();
  EXPECT_EQ(state.revision(), before);
  state.setUndeliverable(1.0, {{3, "why"}});
  EXPECT_NE(state.revision(), before);
}

TEST(LiveStateTest, TheMapDocumentCountsItsRevisionsAndIsCompleteBeforeAnyMessage)
{
  LiveState state(10);
  nlohmann::json empty = nlohmann::json::parse(state.mapJson());
  EXPECT_EQ(empty["map_revision"], 0);
  EXPECT_EQ(empty["nodes"], nlohmann::json::array());
  EXPECT_EQ(empty["arcs"], nlohmann::json::array());
  EXPECT_TRUE(empty["floor"].is_null());
  state.setGraph({{"map_name", "hall"}, {"nodes", nlohmann::json::array()}, {"arcs", nlohmann::json::array()}});
  state.setFloor({{"resolution", 0.1}});
  const nlohmann::json map = nlohmann::json::parse(state.mapJson());
  EXPECT_EQ(map["map_revision"], 2);
  EXPECT_EQ(map["map_name"], "hall");
  EXPECT_EQ(map["floor"]["resolution"], 0.1);
  EXPECT_EQ(nlohmann::json::parse(state.stateJson())["map_revision"], 2);
}

}  // namespace
}  // namespace warehouse_web
