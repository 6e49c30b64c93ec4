#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "task_scheduler/report_clock.h"

namespace task_scheduler
{
namespace
{
TEST(ReportClockTest, TakesTimesNearTheSchedulersClock)
{
  ReportClock clock(600.0);
  EXPECT_EQ(clock.check("agv_1", -1.0, 0.0), "") << "a report without a time";
  EXPECT_EQ(clock.check("agv_1", 12.5, 0.0), "") << "a simulator's time may lead /clock";
  clock.take("agv_1", 12.5);
  EXPECT_EQ(clock.latest(), 12.5);
  EXPECT_EQ(clock.check("agv_2", 3.0, 10.0), "") << "each vehicle's own order only";
}

TEST(ReportClockTest, RefusesTimesFarFromTheSchedulersClock)
{
  // The finding: "1 ARRIVED goto=999 node=0 time=1e10" made the scheduler die in ros::Time.
  ReportClock clock(600.0);
  const std::string far = clock.check("agv_1", 1e10, 100.0);
  EXPECT_NE(far.find("time=10000000000 s is further than report_time_tolerance_s (600 s)"), std::string::npos) << far;
  EXPECT_NE(clock.check("agv_1", 700.5, 100.0), "");
  EXPECT_EQ(clock.check("agv_1", 700.0, 100.0), "");
  EXPECT_NE(clock.check("agv_1", 1000.0, 1700.5), "") << "nor far behind";
  EXPECT_NE(clock.check("agv_1", std::numeric_limits<double>::infinity(), 0.0), "");
  EXPECT_NE(clock.check("agv_1", std::nan(""), 0.0), "");
}

TEST(ReportClockTest, AVehiclesTimesNeverGoBack)
{
  ReportClock clock(600.0);
  clock.take("agv_1", 50.0);
  EXPECT_EQ(clock.check("agv_1", 50.0, 50.0), "") << "several reports of one instant";
  const std::string back = clock.check("agv_1", 49.95, 50.0);
  EXPECT_NE(back.find("before the previous report of agv_1 (50 s)"), std::string::npos) << back;
  // A new session: the vehicle may have restarted with its clock.
  clock.forget("agv_1");
  EXPECT_EQ(clock.check("agv_1", 49.95, 50.0), "");
  EXPECT_EQ(clock.latest(), 50.0) << "the latest time stays: the scheduler's time never goes back";
}

TEST(ReportClockTest, InvalidToleranceThrows)
{
  EXPECT_THROW(ReportClock(0.0), std::invalid_argument);
  EXPECT_THROW(ReportClock(std::nan("")), std::invalid_argument);
  EXPECT_THROW(ReportClock(1e9), std::invalid_argument);
}

}  // namespace
}  // namespace task_scheduler
