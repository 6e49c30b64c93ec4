#pragma once
/// JSON as text for the page. Strings come from outside (an order's XML quoted in a refusal, a target's bytes, a
/// vehicle's fault text): bytes that are not UTF-8 become U+FFFD rather than an exception that would end the server.
#include <nlohmann/json.hpp>

#include <string>

namespace warehouse_web
{
inline std::string jsonText(const nlohmann::json& value)
{
  return value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace warehouse_web
