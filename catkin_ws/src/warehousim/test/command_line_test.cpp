#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "warehousim/command_line.h"

namespace warehousim
{
namespace
{
CommandLine parse(std::vector<const char*> args)
{
  args.insert(args.begin(), {"warehousim", "--map", "m.mif", "--orders", "o"});
  return parseCommandLine(static_cast<int>(args.size()), args.data());
}

std::string errorOf(std::vector<const char*> args)
{
  try
  {
    parse(std::move(args));
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
  return "no error";
}

TEST(CommandLineTest, ReadsTheOptions)
{
  const CommandLine cli = parse({"--vehicles", "3", "--speed", "0.75", "--runs", "2", "--supervisor", "lookahead"});
  EXPECT_EQ(cli.map, "m.mif");
  EXPECT_EQ(cli.orders, "o");
  EXPECT_EQ(cli.config.vehicles, 3u);
  EXPECT_DOUBLE_EQ(cli.config.sim.speed, 0.75);
  EXPECT_EQ(cli.runs, 2);
  EXPECT_EQ(cli.config.scheduler.supervisor, "lookahead");
}

TEST(CommandLineTest, BadValuesAreNamed)
{
  // Issue 13, finding 6: --vehicles -1 went into a size_t (18446744073709551615 vehicles), and
  // --speed inf was accepted.
  EXPECT_EQ(errorOf({"--vehicles", "-1"}), "warehousim: --vehicles must be >= 0 (0: one per dock), not -1");
  EXPECT_EQ(errorOf({"--speed", "inf"}), "warehousim: --speed: must be a positive finite number of m/s");
  EXPECT_EQ(errorOf({"--speed", "nan"}), "warehousim: --speed: must be a positive finite number of m/s");
  EXPECT_EQ(errorOf({"--speed", "-0.5"}), "warehousim: --speed: must be a positive finite number of m/s");
  EXPECT_EQ(errorOf({"--runs", "0"}), "warehousim: --runs must be >= 1, not 0");
  EXPECT_EQ(errorOf({"--tpg-orders", "0"}), "warehousim: scheduler parameter tpg_orders: must be >= 1");
  EXPECT_EQ(errorOf({"--tpg-slack", "inf"}), "warehousim: scheduler parameter tpg_slack_s: must be >= 0 and finite");
  EXPECT_NE(errorOf({"--vehicles", "many"}).find("vehicles"), std::string::npos);
  EXPECT_NE(errorOf({"--bogus"}).find("bogus"), std::string::npos);
  const char* no_orders[] = {"warehousim", "--map", "m.mif"};
  EXPECT_THROW(parseCommandLine(3, no_orders), std::invalid_argument);
  const char* help[] = {"warehousim", "--help"};
  EXPECT_TRUE(parseCommandLine(2, help).help);
}

TEST(CommandLineTest, ALifelongStream)
{
  const CommandLine cli = parse({"--stream", "120", "--duration", "7200"});
  EXPECT_DOUBLE_EQ(cli.stream.pallets_per_hour, 120.0);
  EXPECT_DOUBLE_EQ(cli.config.duration_s, 7200.0);
  EXPECT_DOUBLE_EQ(cli.config.warmup_s, 1200.0);  // a sixth by default
  EXPECT_GE(cli.config.max_time_s, 7200.0);
  EXPECT_DOUBLE_EQ(parse({"--stream", "60", "--duration", "3600", "--warmup", "300"}).config.warmup_s, 300.0);
  // No orders at the start: a stream alone.
  const char* alone[] = {"warehousim", "--map", "m.mif", "--stream", "60", "--duration", "3600"};
  EXPECT_TRUE(parseCommandLine(7, alone).orders.empty());
  const char* neither[] = {"warehousim", "--map", "m.mif"};
  EXPECT_THROW(parseCommandLine(3, neither), std::invalid_argument);
  EXPECT_NE(errorOf({"--stream", "60"}).find("--stream and --duration go together"), std::string::npos);
  EXPECT_NE(errorOf({"--duration", "60"}).find("--stream and --duration go together"), std::string::npos);
  EXPECT_NE(errorOf({"--stream", "0", "--duration", "60"}).find("--stream: pallets_per_hour"), std::string::npos);
  EXPECT_NE(errorOf({"--stream", "60", "--duration", "600", "--warmup", "600"}).find("--warmup"), std::string::npos);
  EXPECT_EQ(parse({}).config.duration_s, 0.0);  // a batch run as before
}

TEST(CommandLineTest, AMapdTaskStreamAndTheGridComparableMode)
{
  const CommandLine cli = parse({"--mapd", "500", "--task-rate", "10", "--cell", "3", "--grid-comparable"});
  EXPECT_EQ(cli.mapd.tasks, 500);
  EXPECT_DOUBLE_EQ(cli.mapd.per_step, 10.0);
  EXPECT_DOUBLE_EQ(cli.mapd.step_s, 6.0);  // a 3 m cell at 0.5 m/s
  EXPECT_EQ(cli.config.duration_s, 0.0);   // until every task is delivered
  EXPECT_TRUE(cli.grid_comparable);
  EXPECT_EQ(cli.config.sim.lift_up_s, 0.0);
  EXPECT_EQ(cli.config.sim.lift_down_s, 0.0);
  EXPECT_EQ(cli.config.sim.production_delay_s, 0.0);
  EXPECT_GE(cli.config.sim.yaw_rate, 1000.0);
  EXPECT_EQ(cli.config.planner.release, "unordered");  // MAPD tasks have no loading order
  EXPECT_EQ(parse({"--mapd", "5", "--release", "on_pickup"}).config.planner.release, "on_pickup");
  // Without --grid-comparable the vehicles turn and lift as everywhere.
  const CommandLine physical = parse({"--mapd", "50"});
  EXPECT_DOUBLE_EQ(physical.config.sim.lift_up_s, SimParams().lift_up_s);
  EXPECT_DOUBLE_EQ(physical.mapd.step_s, 3.0);  // the default 1.5 m cell
  const char* alone[] = {"warehousim", "--map", "m.mif", "--mapd", "10"};
  EXPECT_TRUE(parseCommandLine(5, alone).orders.empty());
  EXPECT_NE(errorOf({"--mapd", "0"}).find("--mapd: tasks"), std::string::npos);
  EXPECT_NE(errorOf({"--mapd", "10", "--task-rate", "0"}).find("--mapd: per_step"), std::string::npos);
  EXPECT_NE(errorOf({"--mapd", "10", "--cell", "-1"}).find("--cell"), std::string::npos);
  EXPECT_NE(errorOf({"--grid-comparable"}).find("go with --mapd"), std::string::npos);
  EXPECT_NE(errorOf({"--mapd", "10", "--stream", "60", "--duration", "60"}).find("exclude each other"),
            std::string::npos);
  warehouse_model::RunMetrics m;
  m.pallets = 500;
  m.time_s = 1800.0;
  EXPECT_EQ(mapdLine(m, cli.mapd), "tasks=500 makespan_s=1800.0 steps=300.0 tasks_per_step=1.667");
}

TEST(CommandLineTest, ParamsFromAFileThenSetThenSpeed)
{
  // config/ode_calibrated.yaml's kind of file, a --set after it, and --speed winning over both.
  const std::string file = testing::TempDir() + "warehousim_params.yaml";
  {
    std::ofstream out(file);
    out << "# a profile\naccel: 0.5  # m/s^2\nspeed: 0.4\nfaults: \"agv_1:slow=0.5\"\n";
  }
  CommandLine cli = parse({"--params", file.c_str(), "--set", "yaw_accel=2", "--set", "accel=0.25"});
  EXPECT_DOUBLE_EQ(cli.config.sim.accel, 0.25);
  EXPECT_DOUBLE_EQ(cli.config.sim.yaw_accel, 2.0);
  EXPECT_DOUBLE_EQ(cli.config.sim.speed, 0.4);
  EXPECT_EQ(cli.config.sim.faults, "agv_1:slow=0.5");
  cli = parse({"--params", file.c_str(), "--speed", "0.3"});
  EXPECT_DOUBLE_EQ(cli.config.sim.speed, 0.3);
  EXPECT_EQ(errorOf({"--set", "accel"}), "warehousim: --set accel: not NAME=VALUE");
  EXPECT_EQ(errorOf({"--set", "acel=1"}), "warehousim: acel: no such parameter");
  EXPECT_EQ(errorOf({"--set", "accel=fast"}), "warehousim: accel: \"fast\" is not a number");
  EXPECT_EQ(errorOf({"--set", "seed=1.5"}), "warehousim: seed: \"1.5\" is not a whole number");
  EXPECT_EQ(errorOf({"--set", "accel=-1"}),
            "warehousim: --accel: must be a finite number >= 0 (0: full speed at once)");
  {
    std::ofstream out(file);
    out << "accel: 0.5\nthis is not a setting\n";
  }
  EXPECT_EQ(errorOf({"--params", file.c_str()}), "warehousim: " + file + ":2: not `name: value`");
  {
    std::ofstream out(file);
    out << "accel: 0.5\nbend_speed: 0.9\n";
  }
  EXPECT_EQ(errorOf({"--params", file.c_str()}),
            "warehousim: " + file + ": bend_speed: must be a finite number in [0, speed] (0: no slowing)");
  EXPECT_EQ(errorOf({"--params", "/nonexistent.yaml"}), "warehousim: /nonexistent.yaml: cannot be read");
}

}  // namespace
}  // namespace warehousim
