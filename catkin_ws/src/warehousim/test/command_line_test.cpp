#include <gtest/gtest.h>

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

}  // namespace
}  // namespace warehousim
