#include "warehouse_web/web_params.h"

#include <boost/asio/ip/address.hpp>

#include <cmath>

namespace warehouse_web
{
std::string WebParams::validate() const
{
  boost::system::error_code error;
  if (address != "localhost")
    boost::asio::ip::make_address(address, error);
  if (error)
    return "address: \"" + address + "\" is not an IP address (e.g. 127.0.0.1, 0.0.0.0, ::1)";
  if (port < 0 || port > 65535)
    return "port: must be 0 (a free one) to 65535";
  if (!(rate_hz > 0.0 && rate_hz <= 60.0))
    return "rate_hz: must be > 0 and <= 60";
  if (max_body_bytes < 1024 || max_body_bytes > 16 * 1024 * 1024)
    return "max_body_bytes: must be 1024 to 16777216";
  if (max_clients < 1 || max_clients > 1024)
    return "max_clients: must be 1 to 1024";
  if (alarm_limit < 1 || alarm_limit > 10000)
    return "alarm_limit: must be 1 to 10000";
  if (!(service_wait_s > 0.0) || !std::isfinite(service_wait_s))
    return "service_wait_s: must be a finite number > 0";
  for (const char c : token)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
      return "token: only letters, digits, '-', '_' and '.' (it travels in URLs)";
  return "";
}

bool WebParams::loopback() const
{
  if (address == "localhost")
    return true;
  boost::system::error_code error;
  const boost::asio::ip::address ip = boost::asio::ip::make_address(address, error);
  return !error && ip.is_loopback();
}

}  // namespace warehouse_web
