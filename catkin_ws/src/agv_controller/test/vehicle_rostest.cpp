// End to end under roslaunch: the scheduler's GotoServer (here) drives one vehicle through goto_bridge
// and agv_controller over a kinematic driver: GOTOs along a corner to a station, a lift, and back.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <thread>

#include <task_scheduler/goto_server.h>

namespace
{
double steadyNow()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

class Scheduler : public task_scheduler::GotoServerHandler
{
public:
  bool knownVehicle(const std::string& vehicle) override { return vehicle == "agv_1"; }
  std::string onArrived(const std::string&, const task_scheduler::ArrivedReport& r) override
  {
    reports.push_back("ARRIVED " + std::to_string(r.goto_seq));
    return "";
  }
  std::string onLifted(const std::string&, const task_scheduler::LiftedReport& r) override
  {
    reports.push_back("LIFTED " + std::to_string(r.lift_seq) + (r.ok ? " ok" : " failed: " + r.reason));
    return "";
  }
  void onFault(const std::string&, const task_scheduler::FaultReport& r) override
  {
    reports.push_back("FAULT " + r.code + " " + r.text);
  }
  void onPose(const std::string&, const task_scheduler::PoseReport& p) override
  {
    pose = p;
    ++poses;
  }
  std::vector<std::string> reports;
  task_scheduler::PoseReport pose;
  int poses = 0;
};

bool runUntil(task_scheduler::GotoServer& server, const std::function<bool()>& done, double timeout_s)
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

task_scheduler::MoveCommand go(task_scheduler::GotoNodeId node, std::vector<task_scheduler::GotoPoint> path, bool stop,
                               double yaw)
{
  task_scheduler::MoveCommand c;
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
  task_scheduler::SchedulerParams params;
  params.port = 0;  // a free port: this test may run beside another on the same host
  Scheduler scheduler;
  // The fleet key the bridge's launch file gave it (the local one, created under $ROS_HOME).
  std::string fleet_key_file;
  ASSERT_TRUE(ros::param::get("/agv_1/goto_bridge/fleet_key_file", fleet_key_file));
  task_scheduler::GotoServer server(params, task_scheduler::loadKeyFile(fleet_key_file), scheduler);
  // Where the bridge (port 0) finds it, as task_scheduler publishes its own.
  pnh.setParam("bound_port", static_cast<int>(server.port()));
  ASSERT_TRUE(runUntil(
    server, [&] { return server.connected("agv_1") && scheduler.poses > 0; }, 60.0))
    << "the bridge did not connect, or the controller never localised";

  // Two arcs through a corner (one path, no stop at node 1), a station stop with a heading, a pick.
  server.send("agv_1", go(1, {{0.0, 0.0}, {1.5, 0.0}}, false, std::nan("")));
  server.send("agv_1", go(2, {{1.5, 0.0}, {1.5, 1.0}}, true, M_PI / 2));
  task_scheduler::LiftCommand up;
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

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "vehicle_rostest");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
