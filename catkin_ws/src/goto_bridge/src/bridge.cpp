#include "goto_bridge/bridge.h"

#include <cmath>
#include <stdexcept>

namespace goto_bridge
{
namespace
{
using goto_protocol::GotoPoint;

double distance(const GotoPoint& a, const GotoPoint& b)
{
  return std::hypot(b.x - a.x, b.y - a.y);
}

goto_protocol::GotoClientOptions clientOptions(const BridgeParams& params)
{
  const std::string problem = params.validate();
  if (!problem.empty())
    throw std::invalid_argument("goto_bridge: " + problem);
  goto_protocol::GotoClientOptions options = params.link;
  try
  {
    options.key = goto_protocol::loadVehicleKey(params.key_file, params.fleet_key_file, options.vehicle_id);
  }
  catch (const std::exception& e)
  {
    throw std::invalid_argument("goto_bridge: " + std::string(params.key_file.empty() ? "fleet_key_file" : "key_file") +
                                ": " + e.what());
  }
  return options;
}

}  // namespace

Bridge::Bridge(const BridgeParams& params, VehicleInterface& vehicle, BridgeLog log)
  : params_(params), vehicle_(vehicle), log_(log)
{
  const goto_protocol::GotoClientOptions options = clientOptions(params);
  goto_protocol::GotoClientHandler& handler = *this;
  client_ = std::make_unique<goto_protocol::GotoClient>(options, handler);
}

Bridge::~Bridge() = default;

bool Bridge::connected() const
{
  return client_->connected();
}

void Bridge::poll(double now)
{
  if (!started_)
  {
    if (!vehicle_.ready())
      return;
    started_ = true;
    log(0, "vehicle ready: connecting to the scheduler");
  }
  client_->poll(now);
  step(now);
}

void Bridge::log(int level, const std::string& text) const
{
  if (log_)
    log_(level, text);
}

void Bridge::onConnected(bool resumed)
{
  log(0, resumed ? "session resumed" : "new session");
  // A new session voids the old one's commands: stop and forget them (protocol section 5).
  if (!resumed)
    dropCommands();
  pose_now_ = true;
}

void Bridge::onDisconnected(const std::string& reason)
{
  log(1, "link lost (" + reason + "): finishing the commands we have, then waiting");
}

void Bridge::onRefused(const std::string& reason)
{
  log(1, "refused by the scheduler: " + reason);
}

void Bridge::onGoto(std::uint64_t seq, const goto_protocol::MoveCommand& command)
{
  Command c;
  c.seq = seq;
  c.move = command;
  queue_.push_back(std::move(c));
}

void Bridge::onLift(std::uint64_t seq, const goto_protocol::LiftCommand& command)
{
  Command c;
  c.seq = seq;
  c.is_lift = true;
  c.up = command.up;
  queue_.push_back(std::move(c));
}

void Bridge::onPeerError(std::uint64_t ref, const std::string& reason)
{
  log(1, "scheduler reports an error about our message " + std::to_string(ref) + ": " + reason);
}

void Bridge::onNotice(const std::string& text)
{
  log(0, text);
}

void Bridge::dropCommands()
{
  if (path_active_)
    vehicle_.stopPath();
  queue_.clear();
  legs_.clear();
  points_.clear();
  path_active_ = false;
  chain_open_ = false;
  // A lift cannot be taken back; its result is no longer reported.
  lift_active_ = false;
}

void Bridge::arrive(const Leg& leg)
{
  goto_protocol::ArrivedReport report;
  report.goto_seq = leg.seq;
  report.node = leg.node;
  std::string error;
  if (client_->sendArrived(report, &error) == 0)
    log(1, "ARRIVED for GOTO " + std::to_string(leg.seq) + " not sent: " + error);
}

void Bridge::fault(const std::string& failure)
{
  goto_protocol::FaultReport report;
  const std::size_t colon = failure.find(':');
  const std::string code = colon == std::string::npos ? "" : failure.substr(0, colon);
  if (goto_protocol::isGotoToken(code))
  {
    report.code = code;
    report.text = failure.substr(colon + 1);
    if (!report.text.empty() && report.text.front() == ' ')
      report.text.erase(0, 1);
  }
  else
  {
    report.code = "internal";
    report.text = failure;
  }
  if (report.text.size() > goto_protocol::kGotoMaxTextBytes)
    report.text.resize(goto_protocol::kGotoMaxTextBytes);
  log(1, "fault " + report.code + ": " + report.text);
  std::string error;
  if (client_->sendFault(report, &error) == 0)
    log(1, "FAULT not sent: " + error);
}

void Bridge::appendChain()
{
  while (chain_open_ && !queue_.empty() && !queue_.front().is_lift)
  {
    const Command command = std::move(queue_.front());
    queue_.pop_front();
    for (const GotoPoint& p : command.move.path)
    {
      // The path continues from the previous end: the junction point is not repeated.
      if (!points_.empty() && distance(points_.back(), p) < 1e-6)
        continue;
      s_.push_back(points_.empty() ? 0.0 : s_.back() + distance(points_.back(), p));
      points_.push_back(p);
    }
    Leg leg;
    leg.seq = command.seq;
    leg.node = command.move.node;
    leg.end_s = s_.empty() ? 0.0 : s_.back();
    legs_.push_back(leg);
    final_yaw_ = command.move.yaw;
    precise_ = command.move.stop;
    chain_open_ = !command.move.stop && std::isnan(command.move.yaw);
  }
}

void Bridge::sendPath()
{
  vehicle_.followPath(points_, final_yaw_, precise_);
  path_active_ = true;
}

void Bridge::checkPath()
{
  switch (vehicle_.pathState())
  {
    case RequestState::Active:
    {
      // GOTOs whose end the vehicle has driven past (all but the last: that one ends with the stop).
      const double progress = vehicle_.pathProgress();
      while (legs_.size() > 1 && progress >= legs_.front().end_s - params_.arrive_margin_m)
      {
        arrive(legs_.front());
        legs_.pop_front();
      }
      if (!chain_open_ || queue_.empty() || queue_.front().is_lift)
        return;
      // More GOTOs to chain on: resend the rest of the path from where the vehicle is, extended.
      const double cut = std::max(0.0, std::min(progress, s_.back()));
      std::size_t first = 1;
      while (first < s_.size() && s_[first] <= cut)
        ++first;
      std::vector<GotoPoint> rest;
      std::vector<double> rest_s;
      if (first < s_.size())
      {
        const GotoPoint& a = points_[first - 1];
        const GotoPoint& b = points_[first];
        const double t = (cut - s_[first - 1]) / std::max(1e-9, s_[first] - s_[first - 1]);
        rest.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
      }
      else
        rest.push_back(points_.back());
      rest_s.push_back(0.0);
      for (std::size_t i = first; i < s_.size(); ++i)
      {
        rest.push_back(points_[i]);
        rest_s.push_back(s_[i] - cut);
      }
      for (Leg& leg : legs_)
        leg.end_s = std::max(0.0, leg.end_s - cut);
      points_ = std::move(rest);
      s_ = std::move(rest_s);
      appendChain();
      sendPath();
      return;
    }
    case RequestState::Succeeded:
      while (!legs_.empty())
      {
        arrive(legs_.front());
        legs_.pop_front();
      }
      path_active_ = false;
      return;
    case RequestState::Failed:
    {
      // The vehicle stopped: the commands not finished get no ARRIVED (protocol section 7).
      const std::string failure = vehicle_.pathFailure();
      path_active_ = false;
      dropCommands();
      fault(failure.empty() ? "internal: path failed" : failure);
      return;
    }
    case RequestState::Idle:
      return;  // not started yet
  }
}

void Bridge::checkLift()
{
  const RequestState state = vehicle_.liftState();
  if (state != RequestState::Succeeded && state != RequestState::Failed)
    return;
  lift_active_ = false;
  goto_protocol::LiftedReport report;
  report.lift_seq = lift_seq_;
  report.ok = state == RequestState::Succeeded;
  if (!report.ok)
  {
    report.reason = vehicle_.liftFailure();
    if (report.reason.size() > goto_protocol::kGotoMaxTextBytes)
      report.reason.resize(goto_protocol::kGotoMaxTextBytes);
  }
  std::string error;
  if (client_->sendLifted(report, &error) == 0)
    log(1, "LIFTED for LIFT " + std::to_string(lift_seq_) + " not sent: " + error);
}

void Bridge::step(double now)
{
  if (path_active_)
    checkPath();
  if (lift_active_)
    checkLift();
  if (!path_active_ && !lift_active_ && !queue_.empty())
  {
    if (queue_.front().is_lift)
    {
      lift_seq_ = queue_.front().seq;
      const bool up = queue_.front().up;
      queue_.pop_front();
      lift_active_ = true;
      vehicle_.lift(up);
    }
    else
    {
      points_.clear();
      s_.clear();
      legs_.clear();
      chain_open_ = true;
      appendChain();
      sendPath();
    }
  }
  if (client_->connected() && (pose_now_ || now >= next_pose_))
  {
    goto_protocol::PoseReport pose;
    if (vehicle_.pose(pose))
    {
      client_->sendPose(pose);
      pose_now_ = false;
      next_pose_ = now + params_.pose_period_s;
    }
  }
}

}  // namespace goto_bridge
