#include "warehouse_status/status_report.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_warehouse.h"

namespace warehouse_status
{
namespace
{
WarehouseState deliveredOne()
{
  WarehouseState s;
  s.applyGraph(testGraph(), "test");
  s.applyMissionStatus(allPending(), 0.0);
  s.applyVehicleState(at("agv_1", 0, VehicleMode::Idle), 0.0);
  s.applyVehicleState(at("agv_1", 3, VehicleMode::Lifting, 1.0, 2.0), 40.0);
  s.applyPalletEvent(pallet(PalletKind::Delivered, 0, "agv_1"), 40.0);
  return s;
}

TEST(StatusReportTest, ProgressLineSaysPalletsTimeAndFactor)
{
  const WarehouseState s = deliveredOne();
  EXPECT_EQ(progressLine(s, 20.0, 10.0), "progress: 1/2 pallets delivered, sim 40.0 s, real-time factor 2.0");
  EXPECT_EQ(progressLine(s, 20.0, 0.0), "progress: 1/2 pallets delivered, sim 40.0 s, real-time factor -");
}

TEST(StatusReportTest, YamlHoldsTheMetricsAndTheTrucks)
{
  const WarehouseState s = deliveredOne();
  const YAML::Node report = YAML::Load(reportYaml(s));
  EXPECT_EQ(report["map"].as<std::string>(), "test");
  EXPECT_DOUBLE_EQ(report["metrics"]["time_s"].as<double>(), 40.0);
  EXPECT_DOUBLE_EQ(report["metrics"]["distance_m"].as<double>(), 4.0);
  EXPECT_EQ(report["metrics"]["pallets"].as<int>(), 1);
  EXPECT_EQ(report["metrics"]["pallets_ordered"].as<int>(), 2);
  EXPECT_DOUBLE_EQ(report["metrics"]["waiting_pct"].as<double>(), 5.0);
  EXPECT_FALSE(report["metrics"]["complete"].as<bool>());
  EXPECT_EQ(report["trucks"]["Truck-1"]["loading"].as<std::string>(), "A");
  EXPECT_EQ(report["trucks"]["Truck-1"]["pallets"][0]["vehicle"].as<std::string>(), "agv_1");
  EXPECT_DOUBLE_EQ(report["vehicles"]["agv_1"]["idle_s"].as<double>(), 1.0);
}

TEST(StatusReportTest, MarkdownHasTheRow)
{
  const std::string md = reportMarkdown(deliveredOne());
  EXPECT_NE(md.find("| 4.0 | 40.0 | 1/2 | 2.50 | 5.00 | 0 | 0 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Truck-1 | A |"), std::string::npos) << md;
}

TEST(StatusReportTest, TheTrucksVisitsAndALifelongRunsRatesAreInTheReport)
{
  WarehouseState s;
  s.setLifelong(120.0, 20.0);
  s.applyGraph(testGraph(), "test");
  s.applyPlan({allPending().missions_pending[0]}, {{"Truck-1", "truck1.xml"}});
  s.applyOrder("Truck-1", {"stream:1@30s", 30.0, {1}});
  s.applyVehicleState(at("agv_1", 0, VehicleMode::Idle), 0.0);
  s.applyPalletEvent(pallet(PalletKind::Delivered, 0, "agv_1"), 40.0);
  s.applyVehicleState(at("agv_1", 3, VehicleMode::Lifting, 1.0, 2.0), 60.0);
  const YAML::Node report = YAML::Load(reportYaml(s));
  const YAML::Node visits = report["trucks"]["Truck-1"]["visits"];
  ASSERT_EQ(visits.size(), 2u);
  EXPECT_EQ(visits[0]["order"].as<std::string>(), "truck1.xml");
  EXPECT_EQ(visits[0]["state"].as<std::string>(), "left");
  EXPECT_DOUBLE_EQ(visits[0]["left_s"].as<double>(), 40.0);
  EXPECT_EQ(visits[1]["order"].as<std::string>(), "stream:1@30s");
  EXPECT_EQ(visits[1]["state"].as<std::string>(), "loading");
  EXPECT_DOUBLE_EQ(visits[1]["announced_s"].as<double>(), 30.0);
  EXPECT_EQ(visits[1]["loaded"].as<int>(), 0);
  EXPECT_FALSE(visits[1]["left_s"]);
  EXPECT_DOUBLE_EQ(report["lifelong"]["window_s"].as<double>(), 40.0);
  EXPECT_DOUBLE_EQ(report["lifelong"]["throughput_per_h"].as<double>(), 90.0);
  EXPECT_EQ(report["lifelong"]["orders"].as<int>(), 1);
  EXPECT_EQ(report["lifelong"]["orders_open"].as<int>(), 1);
  const std::string md = reportMarkdown(s);
  EXPECT_NE(md.find("| Truck-1 | stream:1@30s | loading | 30.0 | 0/1 |  |"), std::string::npos) << md;
  EXPECT_NE(md.find("Lifelong: throughput_per_h=90.0"), std::string::npos) << md;
  EXPECT_NE(progressLine(s, 1.0, 1.0).find(", 90.0 pallets/h, 1 of 1 orders open"), std::string::npos);
}

TEST(StatusReportTest, WriteReportWritesBothFilesOrNamesTheProblem)
{
  const std::string dir = ::testing::TempDir() + "/warehouse_status_report_test_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  EXPECT_EQ(writeReport(deliveredOne(), dir + "/nested", "run"), "");
  EXPECT_TRUE(std::filesystem::exists(dir + "/nested/run.yaml"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/nested/run.md"));
  std::ofstream(dir + "/file") << "x";
  const std::string error = writeReport(deliveredOne(), dir + "/file/below", "run");
  EXPECT_NE(error.find(dir + "/file/below"), std::string::npos) << error;
}

}  // namespace
}  // namespace warehouse_status
