// End to end under roslaunch: goto_protocol's GotoServer (here, as the scheduler) drives one vehicle through
// goto_bridge and agv_controller over a kinematic driver: GOTOs along a corner to a station, a lift, and back.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <thread>

#include <goto_protocol/server.h>

namespace
{
double steadyNow()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

class Scheduler : public goto_protocol::GotoServerHandler
{
public:
  bool knownVehicle(const std::string& vehicle) override { return vehicle == "agv_1"; }
  std::string onArrived(const std::string&, const goto_protocol::ArrivedReport& r) override
  {
    reports.push_back("ARRIVED " + std::to_string(r.goto_seq));
    return "";
  }
  std::string onLifted(const std::string&, const goto_protocol::LiftedReport& r) override
  {
    reports.push_back("LIFTED " + std::to_string(r.lift_seq) + (r.ok ? " ok" : " failed: " + r.reason));
    return "";
  }
  void onFault(const std::string&, const goto_protocol::FaultReport& r) override
  {
    reports.push_back("FAULT " + r.code + " " + r.text);
  }
  void onPose(const std::string&, const goto_protocol::PoseReport& p) override
  {
    pose = p;
    ++poses;
  }
  std::vector<std::string> reports;
  goto_protocol::PoseReport pose;
  int poses = 0;
};

bool runUntil(goto_protocol::GotoServer& server, const std::function<bool()>& done, double timeout_s)
{
  const double end = steadyNow() + timeout_s;
  while (steadyNow() < end && ros::ok())
  {
    server.poll(steadyNow());
    if (done())
      return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

goto_protocol::MoveCommand go(goto_protocol::GotoNodeId node, std::vector<goto_protocol::GotoPoint> path, bool stop,
                              double yaw)
{
  goto_protocol::MoveCommand c;
  c.node = node;
  c.path = std::move(path);
  c.x = c.path.back().x;
  c.y = c.path.back().y;
  c.stop = stop;
  c.yaw = yaw;
  return c;
}

TEST(VehicleRostest, DrivesGotosAndLiftsOverTheStack)
{
  ros::NodeHandle pnh("~");
  goto_protocol::GotoServerOptions options;
  options.port = 0;  // a free port: this test may run beside another on the same host
  Scheduler scheduler;
  // The fleet key the bridge's launch file gave it (the local one, created under $ROS_HOME).
  std::string fleet_key_file;
  ASSERT_TRUE(ros::param::get("/agv_1/goto_bridge/fleet_key_file", fleet_key_file));
  goto_protocol::GotoServer server(goto_protocol::loadKeyFile(fleet_key_file), scheduler, options);
  // Where the bridge (port 0) finds it, as task_scheduler publishes its own.
  pnh.setParam("bound_port", static_cast<int>(server.port()));
  ASSERT_TRUE(runUntil(
    server, [&] { return server.connected("agv_1") && scheduler.poses > 0; }, 60.0))
    << "the bridge did not connect, or the controller never localised";

  // Two arcs through a corner (one path, no stop at node 1), a station stop with a heading, a pick.
  server.send("agv_1", go(1, {{0.0, 0.0}, {1.5, 0.0}}, false, std::nan("")));
  server.send("agv_1", go(2, {{1.5, 0.0}, {1.5, 1.0}}, true, M_PI / 2));
  goto_protocol::LiftCommand up;
  server.send("agv_1", up);
  ASSERT_TRUE(runUntil(
    server, [&] { return scheduler.reports.size() >= 3; }, 60.0));
  EXPECT_EQ(scheduler.reports, (std::vector<std::string>{"ARRIVED 1", "ARRIVED 2", "LIFTED 3 ok"}));
  // The pose reports come from the controller's estimate: at the station.
  runUntil(
    server, [] { return false; }, 1.0);
  EXPECT_NEAR(scheduler.pose.x, 1.5, 0.05);
  EXPECT_NEAR(scheduler.pose.y, 1.0, 0.05);
  EXPECT_NEAR(scheduler.pose.yaw, M_PI / 2, 0.1);
  std::vector<double> truth;
  if (ros::param::get("/agv_1/kinematic_driver/truth", truth) && truth.size() == 3)
  {
    std::cout << "[ figures  ] station stop under ROS: true position error "
              << std::hypot(truth[0] - 1.5, truth[1] - 1.0) << " m\n";
    EXPECT_LT(std::hypot(truth[0] - 1.5, truth[1] - 1.0), 0.05);
  }
}

TEST(VehicleRostest, PublishesMapToOdomAndServesMoveBase)
{
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  EXPECT_TRUE(buffer.canTransform("map", "agv_1/odom", ros::Time(0), ros::Duration(10.0)));

  // A client written for the navigation stack drives the vehicle too.
  actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction> client("/agv_1/move_base", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(30.0)));
  move_base_msgs::MoveBaseGoal goal;
  goal.target_pose.header.frame_id = "map";
  goal.target_pose.pose.position.x = 1.0;
  goal.target_pose.pose.position.y = 1.0;
  goal.target_pose.pose.orientation.z = 1.0;  // yaw pi
  goal.target_pose.pose.orientation.w = 0.0;
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(60.0)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::SUCCEEDED);
  std::vector<double> truth;
  ros::Duration(0.5).sleep();
  if (ros::param::get("/agv_1/kinematic_driver/truth", truth) && truth.size() == 3)
  {
    EXPECT_LT(std::hypot(truth[0] - 1.0, truth[1] - 1.0), 0.05);
    EXPECT_LT(std::abs(std::remainder(truth[2] - M_PI, 2 * M_PI)), 0.1);
  }
}

/// Whether segment a-b meets the box [x0, x1] x [y0, y1] (sampled at 1 mm).
bool crossesBox(const geometry_msgs::Point& a, const geometry_msgs::Point& b, double x0, double y0, double x1,
                double y1)
{
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  for (double s = 0.0; s <= length; s += 0.001)
  {
    const double t = length > 0.0 ? s / length : 0.0;
    const double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
    if (x >= x0 && x <= x1 && y >= y0 && y <= y1)
      return true;
  }
  return false;
}

TEST(VehicleRostest, MoveBaseGoesRoundARackAndRefusesGoalsItCannotReach)
{
  // The finding: move_base drove a straight line, so a goal behind a rack drove into the rack. The map
  // (test/grid_publisher.py) has a rack at x 2.5-2.8 m from y = -2 m up to y = 2 m, with a 0.4 m margin.
  actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction> client("/agv_1/move_base", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(30.0)));
  nav_msgs::Path plan;
  ros::NodeHandle nh;
  const ros::Subscriber plan_sub =
    nh.subscribe<nav_msgs::Path>("/agv_1/move_base/plan", 1, [&](const nav_msgs::PathConstPtr& p) { plan = *p; });
  move_base_msgs::MoveBaseGoal goal;
  goal.target_pose.header.frame_id = "map";
  goal.target_pose.pose.position.x = 4.0;
  goal.target_pose.pose.position.y = 0.0;
  goal.target_pose.pose.orientation.w = 1.0;
  // The map is latched but may not be in yet: a goal refused for want of it is sent again.
  for (int attempt = 0; attempt < 20; ++attempt)
  {
    client.sendGoal(goal);
    ASSERT_TRUE(client.waitForResult(ros::Duration(90.0)));
    if (client.getState().getText().find("no map") == std::string::npos)
      break;
    ros::Duration(0.5).sleep();
  }
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::SUCCEEDED) << client.getState().getText();
  ros::Duration(0.5).sleep();
  ASSERT_GE(plan.poses.size(), 3u) << "round the rack, not straight through it";
  for (std::size_t k = 0; k + 1 < plan.poses.size(); ++k)
  {
    EXPECT_FALSE(crossesBox(plan.poses[k].pose.position, plan.poses[k + 1].pose.position, 2.1, -2.4, 3.2, 2.4))
      << "leg " << k << " meets the rack or its margin";
  }
  std::vector<double> truth;
  if (ros::param::get("/agv_1/kinematic_driver/truth", truth) && truth.size() == 3)
  {
    EXPECT_LT(std::hypot(truth[0] - 4.0, truth[1]), 0.05);
  }

  // Into the rack, and outside the map: refused at once with the reason.
  goal.target_pose.pose.position.x = 2.6;
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_NE(client.getState().getText().find("is in an obstacle"), std::string::npos) << client.getState().getText();
  goal.target_pose.pose.position.x = 40.0;
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_NE(client.getState().getText().find("outside the map"), std::string::npos) << client.getState().getText();
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "vehicle_rostest");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
