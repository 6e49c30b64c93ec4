#include "warehouse_web/live_state.h"

#include "warehouse_web/json_text.h"

namespace warehouse_web
{
void AlarmLog::add(Alarm alarm)
{
  alarms_.push_back(std::move(alarm));
  while (alarms_.size() > limit_)
    alarms_.pop_front();
}

void AlarmLog::vehicleState(double time_s, const std::string& vehicle, const std::string& state,
                            const std::string& fault)
{
  // Until a vehicle has been online once, offline is its start (the fleet connecting), no alarm.
  std::string& before = states_[vehicle];
  if (state == before || (before.empty() && state == "offline"))
    return;
  const std::string was = std::exchange(before, state);
  if (state == "fault")
    add({time_s, "fault", vehicle, vehicle + " broke down" + (fault.empty() ? "" : ": " + fault)});
  else if (state == "offline")
    add({time_s, "offline", vehicle, vehicle + " lost its link"});
  else if (was == "offline")
    add({time_s, "online", vehicle, vehicle + " is back online"});
}

void AlarmLog::undeliverable(double time_s, std::int64_t mission, const std::string& reason)
{
  if (undeliverable_.insert(mission).second)
    add({time_s, "undeliverable", "",
         "the pallet of mission " + std::to_string(mission) + " is undeliverable" +
           (reason.empty() ? "" : ": " + reason)});
}

nlohmann::json AlarmLog::json() const
{
  nlohmann::json out = nlohmann::json::array();
  for (const Alarm& alarm : alarms_)
    out.push_back({{"time_s", alarm.time_s}, {"kind", alarm.kind}, {"vehicle", alarm.vehicle}, {"text", alarm.text}});
  return out;
}

void LiveState::setGraph(nlohmann::json graph)
{
  std::lock_guard<std::mutex> lock(mutex_);
  graph_ = std::move(graph);
  ++map_revision_;
  ++revision_;
}

void LiveState::setFloor(nlohmann::json floor)
{
  std::lock_guard<std::mutex> lock(mutex_);
  floor_ = std::move(floor);
  ++map_revision_;
  ++revision_;
}

void LiveState::setVehicles(double time_s, nlohmann::json vehicles)
{
  std::lock_guard<std::mutex> lock(mutex_);
  for (const nlohmann::json& vehicle : vehicles)
    alarms_.vehicleState(time_s, vehicle.value("name", ""), vehicle.value("state", ""), vehicle.value("fault", ""));
  vehicles_ = std::move(vehicles);
  time_s_ = std::max(time_s_, time_s);
  ++revision_;
}

void LiveState::setStatus(nlohmann::json status)
{
  std::lock_guard<std::mutex> lock(mutex_);
  status_ = std::move(status);
  ++revision_;
}

void LiveState::setOutOfService(std::set<std::string> vehicles)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (vehicles == out_of_service_)
    return;
  out_of_service_ = std::move(vehicles);
  ++revision_;
}

void LiveState::setUndeliverable(double time_s, const std::map<std::int64_t, std::string>& missions)
{
  std::lock_guard<std::mutex> lock(mutex_);
  const std::size_t before = alarms_.size();
  for (const auto& [mission, reason] : missions)
    alarms_.undeliverable(time_s, mission, reason);
  if (alarms_.size() != before)
    ++revision_;
}

void LiveState::alarm(Alarm alarm)
{
  std::lock_guard<std::mutex> lock(mutex_);
  alarms_.add(std::move(alarm));
  ++revision_;
}

void LiveState::setTime(double time_s)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (time_s > time_s_)
  {
    time_s_ = time_s;
    ++revision_;
  }
}

std::string LiveState::mapJson() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  nlohmann::json map = graph_;
  map["map_revision"] = map_revision_;
  map["floor"] = floor_;
  for (const char* key : {"nodes", "arcs"})
    if (!map.contains(key))
      map[key] = nlohmann::json::array();
  return jsonText(map);
}

std::string LiveState::stateJson()
{
  std::lock_guard<std::mutex> lock(mutex_);
  nlohmann::json state = {{"type", "state"}, {"seq", ++seq_}, {"map_revision", map_revision_}, {"time_s", time_s_}};
  state["vehicles"] = vehicles_;
  for (nlohmann::json& vehicle : state["vehicles"])
    vehicle["in_service"] = out_of_service_.count(vehicle.value("name", "")) == 0;
  for (const char* key : {"stations", "trucks"})
    state[key] = status_.contains(key) ? status_[key] : nlohmann::json::array();
  for (const char* key : {"missions", "metrics"})
    state[key] = status_.contains(key) ? status_[key] : nlohmann::json::object();
  state["alarms"] = alarms_.json();
  return jsonText(state);
}

std::uint64_t LiveState::revision() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return revision_;
}

}  // namespace warehouse_web
