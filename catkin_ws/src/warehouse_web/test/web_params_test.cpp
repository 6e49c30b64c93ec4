#include <gtest/gtest.h>
#include <warehouse_params/config_check.h>

#include "warehouse_web/web_params.h"

namespace warehouse_web
{
namespace
{
TEST(WebParamsTest, TheConfigFileHoldsEveryFieldWithItsDefault)
{
  EXPECT_EQ(warehouse_params::configMismatches(WAREHOUSE_WEB_CONFIG, WebParams()), std::vector<std::string>());
  EXPECT_EQ(WebParams().validate(), "");
}

TEST(WebParamsTest, EachInvalidValueIsRefusedByItsField)
{
  const auto refused = [](auto change, const std::string& field)
  {
    WebParams params;
    change(params);
    EXPECT_EQ(params.validate().rfind(field + ":", 0), 0u) << params.validate();
  };
  refused([](WebParams& p) { p.address = "my host"; }, "address");
  refused([](WebParams& p) { p.address = "300.1.1.1"; }, "address");
  refused([](WebParams& p) { p.port = -1; }, "port");
  refused([](WebParams& p) { p.port = 70000; }, "port");
  refused([](WebParams& p) { p.rate_hz = 0.0; }, "rate_hz");
  refused([](WebParams& p) { p.rate_hz = 1000.0; }, "rate_hz");
  refused([](WebParams& p) { p.max_body_bytes = 10; }, "max_body_bytes");
  refused([](WebParams& p) { p.max_clients = 0; }, "max_clients");
  refused([](WebParams& p) { p.alarm_limit = 0; }, "alarm_limit");
  refused([](WebParams& p) { p.service_wait_s = 0.0; }, "service_wait_s");
  refused([](WebParams& p) { p.token = "a b"; }, "token");
  refused([](WebParams& p) { p.token = "x&y"; }, "token");
}

TEST(WebParamsTest, LoopbackIsTheOnlyAddressWithoutAToken)
{
  WebParams params;
  for (const char* address : {"127.0.0.1", "127.0.1.1", "::1", "localhost"})
  {
    params.address = address;
    EXPECT_TRUE(params.loopback()) << address;
  }
  for (const char* address : {"0.0.0.0", "::", "10.0.0.2", "192.168.1.5"})
  {
    params.address = address;
    EXPECT_FALSE(params.loopback()) << address;
  }
}

}  // namespace
}  // namespace warehouse_web
