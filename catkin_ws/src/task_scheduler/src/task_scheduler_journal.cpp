// TaskSchedulerRos's journal, FleetLink's inputs and sends included (FleetLinkHost): written as the inputs come,
// replayed by a node that starts mid-run.
#include "task_scheduler/task_scheduler_ros.h"

#include <algorithm>
#include <stdexcept>

namespace task_scheduler
{
namespace
{
/// Refs for commands the process that died never sent (it died taking the input that sent them): no session
/// numbers that high. They last until the vehicle's new session, which sends everything under way again.
constexpr std::uint64_t kUnsentRef = std::uint64_t{1} << 62;

}  // namespace

void TaskSchedulerRos::startRun()
{
  std::vector<JournalRecord> records;
  if (!params_.journal_file.empty())
    records = readJournal(params_.journal_file);
  // The first record: when the run started, on which port, for which fleet and hall, and the status heard before
  // it.
  const std::string fleet = std::to_string(params_.vehicles) + "/" + params_.scheduler.supervisor + "/" +
                            std::to_string(graph_->nodes().size()) + "x" + std::to_string(graph_->arcs().size());
  if (!records.empty() && (records.front().kind != "start" || records.front().fields.size() < 4 ||
                           records.front().count(3) != records.front().fields.size() - 4))
    throw std::runtime_error(records.front().where + ": not the start of a task_scheduler journal");
  if (!records.empty() && records.front().text(2) != fleet)
    throw std::runtime_error(records.front().where +
                             ": the journal is of another run (vehicles/supervisor/nodes x arcs " +
                             records.front().text(2) + ", here " + fleet + "): remove it to start afresh");
  int port = params_.scheduler.port;
  if (!records.empty() && port == 0)
  {
    // The vehicles reconnect where they were connected.
    const std::uint64_t journaled = records.front().count(1);
    if (journaled == 0 || journaled > 65535)
      throw std::runtime_error(records.front().where + ": port " + std::to_string(journaled) + " is not a port");
    port = static_cast<int>(journaled);
  }
  link_ = std::make_unique<FleetLink>(
    *graph_, params_.scheduler, port, params_.fleet_key, params_.report_time_tolerance_s, *this,
    [this](int mission) { return deliverable_.count(mission) > 0; }, sync_, *this);
  if (!params_.journal_file.empty())
    journal_ = std::make_unique<JournalWriter>(params_.journal_file);
  if (records.empty())
  {
    std::vector<std::string> fields{std::to_string(link_->server().port()), fleet, std::to_string(deliverable_.size())};
    for (const int id : deliverable_)
      fields.push_back(std::to_string(id));
    const InputTime input = journalInput("start", std::move(fields));
    addFleet();
    return;
  }
  replay_.emplace(std::move(records));
  const std::size_t count = replay_->size();
  {
    const JournalRecord& start = replay_->take();
    InputTime input{input_time_};
    input_time_ = start.number(0);
    deliverable_.clear();
    for (std::size_t i = 4; i < start.fields.size(); ++i)
      deliverable_.insert(static_cast<int>(start.count(i)));
    addFleet();
  }
  while (!replay_->done())
    replayInput(replay_->take());
  replay_.reset();
  ROS_WARN_STREAM("task_scheduler: restarted from its journal "
                  << params_.journal_file << " (" << count << " records): " << events_.size()
                  << " pallet events, states revision " << sync_.revision());
  link_->sessionsLost();
}

TaskSchedulerRos::InputTime TaskSchedulerRos::journalInput(const std::string& kind, std::vector<std::string> fields)
{
  const double time = std::max(ros::Time::now().toSec(), input_time_floor_);
  if (journal_)
  {
    fields.insert(fields.begin(), journalNumber(time));
    journal_->write({kind, std::move(fields), ""});
  }
  input_time_ = time;
  return InputTime{input_time_};
}

// The two message records, written here beside their reading in replayInput.
std::vector<std::string> TaskSchedulerRos::journalFields(const warehouse_msgs::AssignmentArray& message)
{
  std::vector<std::string> fields{std::to_string(message.answers), std::to_string(message.assignments.size())};
  for (const warehouse_msgs::Assignment& a : message.assignments)
    fields.insert(fields.end(), {a.vehicle, std::to_string(a.mission.id), a.mission.input_station,
                                 a.mission.output_station, a.deliverable ? "1" : "0"});
  return fields;
}

std::vector<std::string> TaskSchedulerRos::journalFields(const warehouse_msgs::MissionStatus& message)
{
  std::vector<std::string> fields{std::to_string(message.answers), std::to_string(message.deliverable.size())};
  for (const std::uint32_t id : message.deliverable)
    fields.push_back(std::to_string(id));
  return fields;
}

void TaskSchedulerRos::replayInput(const JournalRecord& record)
{
  InputTime input{input_time_};
  input_time_ = record.number(0);
  input_time_floor_ = std::max(input_time_floor_, *input_time_);
  const std::string& kind = record.kind;
  if (kind == "assign")
  {
    warehouse_msgs::AssignmentArray message;
    message.answers = record.count(1);
    const std::uint64_t n = std::min<std::uint64_t>(record.count(2), record.fields.size());
    record.expectFields(3 + 5 * n);
    for (std::size_t k = 0; k < n; ++k)
    {
      const std::size_t f = 3 + 5 * k;
      warehouse_msgs::Assignment a;
      a.vehicle = record.text(f);
      a.mission.id = static_cast<std::uint32_t>(record.count(f + 1));
      a.mission.input_station = record.text(f + 2);
      a.mission.output_station = record.text(f + 3);
      a.deliverable = record.flag(f + 4);
      message.assignments.push_back(a);
    }
    takeAssignmentsMessage(message);
  }
  else if (kind == "status")
  {
    warehouse_msgs::MissionStatus message;
    message.answers = record.count(1);
    record.expectFields(3 + std::min<std::uint64_t>(record.count(2), record.fields.size()));
    for (std::size_t i = 3; i < record.fields.size(); ++i)
      message.deliverable.push_back(static_cast<std::uint32_t>(record.count(i)));
    takeStatus(message);
  }
  else if (!link_->replay(record))  // a "sent" here is one the replay did not make: other parameters or build
    throw std::runtime_error(record.where + ": '" + kind + "' does not follow from the inputs before it");
}

std::uint64_t TaskSchedulerRos::journalSent(std::uint64_t seq)
{
  if (replay_)
  {
    if (replay_->done())
    {
      // The process died taking the input that sent this: it was never on the wire.
      seq = kUnsentRef + ++unsent_;
      if (journal_)
        journal_->write({"sent", {std::to_string(seq)}, ""});
      return seq;
    }
    const JournalRecord& sent = replay_->take();
    if (sent.kind != "sent")
      throw std::runtime_error(sent.where + ": a command was sent here before, not '" + sent.kind +
                               "': the journal is of other parameters, or another build");
    sent.expectFields(1);
    return sent.count(0);
  }
  JournalRecord record{"sent", {std::to_string(seq)}, ""};
  if (deferring_)
    deferred_sends_.push_back(std::move(record));
  else if (journal_)
    journal_->write(record);
  return seq;
}

void TaskSchedulerRos::takeInput(const std::string& kind, std::vector<std::string> fields,
                                 const std::function<void()>& take)
{
  const InputTime input = journalInput(kind, std::move(fields));
  take();
}

void TaskSchedulerRos::takeCheck(const std::string& kind, const std::function<bool()>& check)
{
  const double time = std::max(ros::Time::now().toSec(), input_time_floor_);
  bool acted = false;
  {
    InputTime input{input_time_};
    input_time_ = time;
    deferring_ = true;
    acted = check();
    deferring_ = false;
  }
  // Whatever it did is journaled, so that a replay does it too.
  if (acted || !deferred_sends_.empty() || !deferred_events_.empty())
  {
    if (journal_)
    {
      journal_->write({kind, {journalNumber(time)}, ""});
      for (const JournalRecord& sent : deferred_sends_)
        journal_->write(sent);
    }
    for (const warehouse_msgs::PalletEvent& event : deferred_events_)
      events_pub_.publish(event);
  }
  deferred_sends_.clear();
  deferred_events_.clear();
}

std::uint64_t TaskSchedulerRos::takeSend(const std::function<std::uint64_t()>& send)
{
  // In a replay the process that died sent it: nothing goes on the wire.
  return journalSent(replay_ ? 0 : send());
}

}  // namespace task_scheduler
