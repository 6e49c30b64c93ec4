// readStrictly against a real parameter server: values of the node's private namespace, their types, keys nobody
// reads (nested ones by their first name), and the full names in the errors.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include "warehouse_params/ros_source.h"

namespace demo
{
struct Demo
{
  double speed = 0.5;
  int seed = 1;
  std::string name = "x";
};

template <typename P, typename Visit, warehouse_params::IsParams<P, Demo> = 0>
void visitFields(P& p, Visit&& visit)
{
  visit("speed", p.speed);
  visit("seed", p.seed);
  visit("name", p.name);
}

}  // namespace demo

namespace
{
std::string problemOf(const ros::NodeHandle& nh, demo::Demo& d, std::initializer_list<const char*> also = {})
{
  try
  {
    warehouse_params::readStrictly(nh, d, also);
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
  return "";
}

TEST(RosSourceTest, ReadsThePrivateNamespaceStrictly)
{
  ros::NodeHandle nh("~case_ok");
  nh.setParam("speed", 2);  // an int is a number
  nh.setParam("name", std::string("y"));
  nh.setParam("bound_port", 7373);
  demo::Demo d;
  EXPECT_EQ(problemOf(nh, d, {"bound_port"}), "");
  EXPECT_EQ(d.speed, 2.0);
  EXPECT_EQ(d.seed, 1);
  EXPECT_EQ(d.name, "y");
}

TEST(RosSourceTest, WrongTypesAndUnknownKeysAreNamedInFull)
{
  ros::NodeHandle typed("~case_type");
  typed.setParam("seed", std::string("one"));
  demo::Demo d;
  EXPECT_EQ(problemOf(typed, d), typed.resolveName("seed") + ": must be a whole number");
  ros::NodeHandle misspelt("~case_key");
  misspelt.setParam("sped", 1.0);
  const std::string problem = problemOf(misspelt, d);
  EXPECT_EQ(problem.rfind(misspelt.resolveName("sped") + ": no such parameter", 0), 0u) << problem;
  ros::NodeHandle nested("~case_nested");
  nested.setParam("group/inner", 1);
  EXPECT_EQ(problemOf(nested, d).rfind(nested.resolveName("group") + ": no such parameter", 0), 0u);
  EXPECT_EQ(problemOf(nested, d, {"group"}), "") << "a known group's inner keys are its own business";
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "ros_source_rostest");
  return RUN_ALL_TESTS();
}
