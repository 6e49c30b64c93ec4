#include "task_scheduler/fleet_link.h"

#include <exception>
#include <utility>

namespace task_scheduler
{
namespace
{
goto_protocol::GotoServerOptions serverOptions(const SchedulerParams& params, int port)
{
  goto_protocol::GotoServerOptions options;
  options.address = params.address;
  options.port = port;
  options.heartbeat_timeout_s = params.heartbeat_timeout_s;
  options.max_line_bytes = static_cast<std::size_t>(std::max(0, params.max_line_bytes));
  options.max_connections = static_cast<std::size_t>(std::max(1, params.max_connections));
  return options;
}

}  // namespace

FleetLink::FleetLink(const map_processing::LaneGraph& graph, const SchedulerParams& params, int port,
                     const goto_protocol::GotoKey& fleet_key, double report_time_tolerance_s,
                     SchedulerListener& listener, std::function<bool(int)> may_deliver, PlannerSync& sync,
                     FleetLinkHost& host)
  : graph_(graph),
    sync_(sync),
    host_(host),
    clock_(report_time_tolerance_s),
    scheduler_(graph, params, *this, listener, std::move(may_deliver)),
    server_(fleet_key, *this, serverOptions(params, port))
{
}

bool FleetLink::poll(double steady_now)
{
  const std::uint64_t taken = inputs_taken_;
  server_.poll(steady_now);
  // A vehicle silent past breakdown_timeout_s (or trapped by those) is retired on the host's time, poked or not.
  const bool retired = checkSilence();
  return retired || inputs_taken_ != taken;
}

std::uint64_t FleetLink::reports(const std::string& vehicle) const
{
  const auto it = reports_.find(vehicle);
  return it == reports_.end() ? 0 : it->second;
}

void FleetLink::guarded(const std::string& what, const std::function<void()>& call)
{
  try
  {
    call();
  }
  catch (const std::exception& e)
  {
    host_.log(FleetLinkHost::Level::Error, what + ": " + e.what());
  }
}

bool FleetLink::knownVehicle(const std::string& vehicle)
{
  const std::vector<std::string> ids = scheduler_.vehicles();
  return std::find(ids.begin(), ids.end(), vehicle) != ids.end();
}

// Each input's record is written here beside its reading in replay().
void FleetLink::onConnected(const std::string& vehicle, bool resumed)
{
  host_.takeInput("connect", {vehicle, resumed ? "1" : "0"}, [&] { takeConnected(vehicle, resumed); });
}

void FleetLink::takeConnected(const std::string& vehicle, bool resumed)
{
  ++inputs_taken_;
  host_.log(FleetLinkHost::Level::Info, vehicle + (resumed ? " resumed its session" : " connected"));
  sync_.changed();
  if (!resumed)
    clock_.forget(vehicle);  // it may have restarted, and its clock with it
  guarded("connect of " + vehicle, [&] { scheduler_.reconnect(vehicle, resumed, now()); });
}

void FleetLink::onDisconnected(const std::string& vehicle, const std::string& reason)
{
  host_.takeInput("disconnect", {vehicle, reason}, [&] { takeDisconnected(vehicle, reason); });
}

void FleetLink::takeDisconnected(const std::string& vehicle, const std::string& reason)
{
  // It stops where it is and keeps what it holds; the rest of the fleet drives around it safely.
  ++inputs_taken_;
  host_.log(FleetLinkHost::Level::Warning, vehicle + " is offline: " + reason);
  sync_.changed();
  guarded("disconnect of " + vehicle, [&] { scheduler_.setOnline(vehicle, false, now()); });
}

std::string FleetLink::checkReport(const std::string& vehicle, const std::string& what, std::uint64_t ref, bool lift,
                                   double time)
{
  std::string refusal;
  if (!scheduler_.awaitsReport(vehicle, ref, lift))
    refusal =
      what + " " + std::to_string(ref) + " is not under way for " + vehicle + " (never sent, or reported already)";
  else
    refusal = clock_.check(vehicle, time, host_.time());
  if (!refusal.empty())
    host_.log(FleetLinkHost::Level::Warning, "report of " + vehicle + " refused: " + refusal);
  return refusal;
}

void FleetLink::takeReport(const std::string& vehicle, double time)
{
  ++inputs_taken_;
  ++reports_[vehicle];
  clock_.take(vehicle, time);
}

std::string FleetLink::onArrived(const std::string& vehicle, const goto_protocol::ArrivedReport& report)
{
  const std::string refusal = checkReport(vehicle, "ARRIVED: GOTO", report.goto_seq, false, report.time);
  if (refusal.empty())
    host_.takeInput("arrived", {vehicle, std::to_string(report.goto_seq), journalNumber(report.time)},
                    [&] { takeArrived(vehicle, report); });
  return refusal;
}

void FleetLink::takeArrived(const std::string& vehicle, const goto_protocol::ArrivedReport& report)
{
  takeReport(vehicle, report.time);
  guarded("arrival report of " + vehicle, [&] { scheduler_.onArrived(vehicle, report.goto_seq, now()); });
}

std::string FleetLink::onLifted(const std::string& vehicle, const goto_protocol::LiftedReport& report)
{
  const std::string refusal = checkReport(vehicle, "LIFTED: LIFT", report.lift_seq, true, report.time);
  if (refusal.empty())
    host_.takeInput(
      "lifted",
      {vehicle, std::to_string(report.lift_seq), report.ok ? "1" : "0", journalNumber(report.time), report.reason},
      [&] { takeLifted(vehicle, report); });
  return refusal;
}

void FleetLink::takeLifted(const std::string& vehicle, const goto_protocol::LiftedReport& report)
{
  takeReport(vehicle, report.time);
  guarded("lift report of " + vehicle,
          [&] { scheduler_.onLifted(vehicle, report.lift_seq, report.ok, report.reason, now()); });
}

void FleetLink::onFault(const std::string& vehicle, const goto_protocol::FaultReport& report)
{
  host_.takeInput("fault", {vehicle, report.code, report.text}, [&] { takeFault(vehicle, report); });
}

void FleetLink::takeFault(const std::string& vehicle, const goto_protocol::FaultReport& report)
{
  ++inputs_taken_;
  host_.log(FleetLinkHost::Level::Error, vehicle + " reports fault " + report.code + ": " + report.text +
                                           "; it is retired: its missions go to the others");
  // It stopped and dropped its commands (goto_protocol/README.md section 7): taken as broken down for good.
  const std::string reason = "FAULT " + report.code + (report.text.empty() ? "" : ": " + report.text);
  guarded("fault of " + vehicle, [&] { scheduler_.retire(vehicle, reason, now()); });
}

void FleetLink::onNotice(const std::string& peer, const std::string& text)
{
  // An impostor, or a vehicle with the wrong key: worth an operator's attention (peer: its address).
  const std::size_t failed = text.find("authentication failed");
  if (failed != std::string::npos)
    host_.log(FleetLinkHost::Level::Warning, "GoTo HELLO from " + peer + " refused, " + text.substr(failed));
  else
    host_.log(FleetLinkHost::Level::Info, peer + ": " + text);
}

bool FleetLink::checkSilence()
{
  // It runs on every poll: the host journals it only when it did something.
  bool retired = false;
  host_.takeCheck("silence",
                  [&]
                  {
                    guarded("the breakdown check", [&] { retired = scheduler_.checkSilence(now()); });
                    return retired;
                  });
  return retired;
}

bool FleetLink::replay(const JournalRecord& record)
{
  const std::string& kind = record.kind;
  if (kind == "connect")
  {
    record.expectFields(3);
    takeConnected(record.text(1), record.flag(2));
  }
  else if (kind == "disconnect")
  {
    record.expectFields(3);
    takeDisconnected(record.text(1), record.text(2));
  }
  else if (kind == "arrived")
  {
    record.expectFields(4);
    takeArrived(record.text(1), goto_protocol::ArrivedReport{record.count(2), 0, record.number(3)});
  }
  else if (kind == "lifted")
  {
    record.expectFields(6);
    takeLifted(record.text(1),
               goto_protocol::LiftedReport{record.count(2), record.flag(3), record.text(5), record.number(4)});
  }
  else if (kind == "fault")
  {
    record.expectFields(4);
    takeFault(record.text(1), goto_protocol::FaultReport{record.text(2), record.text(3)});
  }
  else if (kind == "silence")
  {
    record.expectFields(1);
    guarded("the breakdown check", [&] { scheduler_.checkSilence(now()); });
  }
  else
    return false;
  return true;
}

void FleetLink::sessionsLost()
{
  for (const VehicleReport& report : scheduler_.reports(now()))
    if (!report.broken && report.activity != Activity::Offline)
      onDisconnected(report.id, "the task scheduler restarted: its session is gone");
}

std::uint64_t FleetLink::sendGoto(const GotoCommand& command)
{
  return host_.takeSend(
    [&]
    {
      goto_protocol::MoveCommand move;
      move.node = command.node;
      for (const map_processing::Point2& p : command.path)
        move.path.push_back({p.x, p.y});
      if (move.path.empty())
        move.path.push_back({graph_.node(command.node).position.x, graph_.node(command.node).position.y});
      move.x = move.path.back().x;
      move.y = move.path.back().y;
      move.stop = command.stop;
      std::string error;
      const std::uint64_t seq = server_.send(command.vehicle, move, &error);
      if (seq == 0)
        host_.log(FleetLinkHost::Level::Error, "GOTO for " + command.vehicle + " not sent: " + error);
      return seq;
    });
}

std::uint64_t FleetLink::sendLift(const std::string& vehicle, bool up)
{
  return host_.takeSend(
    [&]
    {
      goto_protocol::LiftCommand lift;
      lift.up = up;
      std::string error;
      const std::uint64_t seq = server_.send(vehicle, lift, &error);
      if (seq == 0)
        host_.log(FleetLinkHost::Level::Error, "LIFT for " + vehicle + " not sent: " + error);
      return seq;
    });
}

}  // namespace task_scheduler
