#pragma once
/// What the page shows, kept up to date from the warehouse's messages (as JSON already: message_json.h makes it),
/// and the alarms raised from their changes. Thread-safe: the node's callbacks write, the server's threads read.
/// ROS-free.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <set>
#include <string>

namespace warehouse_web
{
struct Alarm
{
  double time_s = 0.0;
  std::string kind;  ///< fault, offline, online, refused, undeliverable, collision, service
  std::string vehicle;
  std::string text;
};

/// The latest alarms, at most limit, and what raising them needs to remember (each vehicle's last state, the
/// undeliverable missions reported already).
class AlarmLog
{
public:
  explicit AlarmLog(std::size_t limit) : limit_(limit) {}
  void add(Alarm alarm);
  /// A vehicle's state as the scheduler reports it: an alarm when it turns fault or offline, and when it comes back.
  void vehicleState(double time_s, const std::string& vehicle, const std::string& state, const std::string& fault);
  /// A mission the planner reports undeliverable: one alarm per mission, however often it is reported.
  void undeliverable(double time_s, std::int64_t mission, const std::string& reason);
  nlohmann::json json() const;
  std::size_t size() const { return alarms_.size(); }

private:
  std::size_t limit_;
  std::deque<Alarm> alarms_;
  std::map<std::string, std::string> states_;
  std::set<std::int64_t> undeliverable_;
};

class LiveState
{
public:
  explicit LiveState(std::size_t alarm_limit) : alarms_(alarm_limit) {}

  /// The lane graph's part of the map document (map_name, bounds, nodes, arcs, vehicle).
  void setGraph(nlohmann::json graph);
  /// The floor's occupied runs (message_json.h's floorJson).
  void setFloor(nlohmann::json floor);
  /// The vehicles as the scheduler sees them (vehiclesJson); raises their state alarms.
  void setVehicles(double time_s, nlohmann::json vehicles);
  /// Stations, trucks, missions and metrics (statusJson).
  void setStatus(nlohmann::json status);
  /// The vehicles the planner keeps out of service.
  void setOutOfService(std::set<std::string> vehicles);
  /// Missions reported undeliverable (id, reason): alarms for the new ones.
  void setUndeliverable(double time_s, const std::map<std::int64_t, std::string>& missions);
  void alarm(Alarm alarm);
  void setTime(double time_s);

  std::string mapJson() const;
  /// One state frame (a fresh seq each call).
  std::string stateJson();
  /// Changes with every change of what stateJson shows.
  std::uint64_t revision() const;

private:
  mutable std::mutex mutex_;
  nlohmann::json graph_ = nlohmann::json::object(), floor_ = nullptr;
  nlohmann::json vehicles_ = nlohmann::json::array();
  nlohmann::json status_ = nlohmann::json::object();
  std::set<std::string> out_of_service_;
  AlarmLog alarms_;
  double time_s_ = 0.0;
  std::uint64_t map_revision_ = 0, revision_ = 0, seq_ = 0;
};

}  // namespace warehouse_web
