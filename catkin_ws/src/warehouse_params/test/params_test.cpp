// Parameters declared once: the strict reader over a map of values, the yaml check and flat files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <variant>

#include "warehouse_params/config_check.h"
#include "warehouse_params/strict_reader.h"

namespace demo
{
struct DemoParams
{
  double speed = 0.5;
  int seed = 1;
  std::size_t count = 3;
  bool enabled = false;
  std::string name = "a b";

  std::string validate() const { return speed > 0.0 ? "" : "speed: must be > 0, got " + std::to_string(speed); }
};

template <typename P, typename Visit, warehouse_params::IsParams<P, DemoParams> = 0>
void visitFields(P& p, Visit&& visit)
{
  visit("speed", p.speed);
  visit("seed", p.seed);
  visit("count", p.count);
  visit("enabled", p.enabled);
  visit("name", p.name);
}

}  // namespace demo

namespace warehouse_params
{
namespace
{
/// Parameters as a node's namespace would hold them, with ROS's conversions (an int is a number too).
struct MapSource
{
  std::map<std::string, std::variant<bool, int, double, std::string>> values;

  bool has(const std::string& name) const { return values.count(name) > 0; }
  template <typename T>
  bool get(const std::string& name, T& out) const
  {
    const auto& v = values.at(name);
    if (const T* exact = std::get_if<T>(&v))
    {
      out = *exact;
      return true;
    }
    if constexpr (std::is_same_v<T, double>)
      if (const int* whole = std::get_if<int>(&v))
      {
        out = *whole;
        return true;
      }
    return false;
  }
  std::string fullName(const std::string& name) const { return "/node/" + name; }
  std::vector<std::string> keys() const
  {
    std::vector<std::string> out;
    for (const auto& [k, v] : values)
      out.push_back(k);
    return out;
  }
};

std::string read(const MapSource& source, demo::DemoParams& p, std::initializer_list<const char*> also = {})
{
  StrictReader<MapSource> reader(source);
  visitFields(p, reader);
  reader.also(also);
  return reader.problem();
}

std::string writeFile(const std::string& name, const std::string& text)
{
  const std::string path = ::testing::TempDir() + "params_test_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(StrictReaderTest, ReadsWhatIsSetAndKeepsTheDefaultsOfTheRest)
{
  MapSource source;
  source.values = {{"speed", 2}, {"count", 5}, {"enabled", true}, {"name", std::string("x")}, {"node_only", 1}};
  demo::DemoParams p;
  EXPECT_EQ(read(source, p, {"node_only"}), "");
  EXPECT_EQ(p.speed, 2.0) << "an int is a number";
  EXPECT_EQ(p.seed, 1);
  EXPECT_EQ(p.count, 5u);
  EXPECT_TRUE(p.enabled);
  EXPECT_EQ(p.name, "x");
}

TEST(StrictReaderTest, AWrongTypeOrAnUnknownKeyIsNamedInFull)
{
  demo::DemoParams p;
  MapSource source;
  source.values = {{"speed", std::string("fast")}};
  EXPECT_EQ(read(source, p), "/node/speed: must be a number");
  source.values = {{"seed", 1.5}};
  EXPECT_EQ(read(source, p), "/node/seed: must be a whole number");
  source.values = {{"count", -1}};
  EXPECT_EQ(read(source, p), "/node/count: must be a whole number >= 0");
  source.values = {{"enabled", 1}};
  EXPECT_EQ(read(source, p), "/node/enabled: must be true or false");
  source.values = {{"sped", 1.0}};
  const std::string problem = read(source, p);
  EXPECT_EQ(problem.rfind("/node/sped: no such parameter", 0), 0u) << problem;
  EXPECT_NE(problem.find("known: count, enabled, name, seed, speed"), std::string::npos) << problem;
}

TEST(ConfigCheckTest, AgreeingFileAndEveryKindOfDrift)
{
  const demo::DemoParams defaults;
  EXPECT_EQ(configMismatches(writeFile("ok.yaml",
                                       "# all\nspeed: 0.5\nseed: 1  # s\ncount: 3\nenabled: false\n"
                                       "name: \"a b\"\nheadless: true\n"),
                             defaults, {"headless"}),
            std::vector<std::string>{});
  const std::string path =
    writeFile("drift.yaml", "speed: 0.6\nseed: 1.5\ncount: 3\nenabled: false\nname: a b\nturn_threshold: 0.1\n");
  EXPECT_EQ(configMismatches(path, defaults),
            (std::vector<std::string>{path + ":1: speed is \"0.6\", its default is another",
                                      path + ":2: seed: \"1.5\" is not a whole number",
                                      path + ":6: turn_threshold is set, but no field reads it"}));
  const std::string exponent = writeFile("exp.yaml", "speed: 5.0e-1\nseed: 1\ncount: 3e0\nenabled: false\nname: a b\n");
  EXPECT_EQ(configMismatches(exponent, defaults),
            std::vector<std::string>{exponent + ":3: count: \"3e0\" is a string to rosparam (YAML 1.1), not a number"});
  EXPECT_TRUE(yamlNumber("1.0e+8"));
  EXPECT_TRUE(yamlNumber("-2"));
  EXPECT_TRUE(yamlNumber(".5"));
  EXPECT_FALSE(yamlNumber("1.0e8"));
  EXPECT_FALSE(yamlNumber("1e8"));
  EXPECT_FALSE(yamlNumber("fast"));
  EXPECT_EQ(configMismatches(writeFile("short.yaml", "speed: 0.5\nseed: 1\ncount: 3\nenabled: false\n"), defaults),
            std::vector<std::string>{"name is a field but not in " + ::testing::TempDir() + "params_test_" +
                                     std::to_string(::getpid()) + "_short.yaml"});
}

TEST(ConfigCheckTest, ARefusalMustNameItsField)
{
  const demo::DemoParams valid;
  EXPECT_EQ(refusalMismatch(
              valid, [](auto& p) { p.speed = 0.0; }, "speed"),
            "");
  EXPECT_EQ(refusalMismatch(
              valid, [](auto& p) { p.speed = 0.0; }, "spee"),
            "expected an error naming spee, got 'speed: must be > 0, got 0.000000'");
  EXPECT_EQ(refusalMismatch(
              valid, [](auto& p) { p.seed = -1; }, "seed"),
            "expected an error naming seed, got ''");
}

TEST(FlatYamlTest, FieldsSetByNameAndBadLinesNamed)
{
  demo::DemoParams p;
  setField(p, "speed", "1.25");
  setField(p, "enabled", "true");
  EXPECT_EQ(p.speed, 1.25);
  EXPECT_TRUE(p.enabled);
  EXPECT_THROW(setField(p, "sped", "1"), std::invalid_argument);
  EXPECT_THROW(setField(p, "count", "-2"), std::invalid_argument);
  EXPECT_THROW(setField(p, "speed", "1.0x"), std::invalid_argument);
  const std::string bad = writeFile("bad.yaml", "speed: 1\nno colon here\n");
  try
  {
    readParamsFile(bad);
    FAIL() << "a line without a colon";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_EQ(std::string(e.what()), bad + ":2: not `name: value`");
  }
  EXPECT_THROW(readParamsFile("/no/such/file.yaml"), std::invalid_argument);
}

}  // namespace
}  // namespace warehouse_params
