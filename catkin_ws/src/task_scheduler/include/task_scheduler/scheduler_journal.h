#pragma once
/// The task scheduler's journal: every input that changes its state (assignments, mission status,
/// links up and down, reports taken in, faults, retirements for silence), in the order taken, with
/// the time it was taken at, and the seq the GoTo server gave each command sent. The scheduler is
/// deterministic for its inputs, so a new process that replays the journal into a fresh core
/// (TaskSchedulerRos) is the process that died, up to its last record: routes, grants, missions,
/// pallet events, lock-step counters. Text, one record per line, flushed as written: a process
/// killed mid-write leaves at most one torn last line, which reading drops (its input was never
/// acted on: a record is written before its input is).
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace task_scheduler
{
/// One record: a kind and its fields. Fields are any bytes (encoded on disk).
struct JournalRecord
{
  std::string kind;
  std::vector<std::string> fields;
  std::string where;  ///< read ones: "file:line", for errors

  /// Fields as numbers (nan and inf included), each @throws std::runtime_error naming where and which field when it is
  /// not one.
  double number(std::size_t i) const;
  std::uint64_t count(std::size_t i) const;
  /// A field 0 or 1, @throws std::runtime_error naming where and which field when it is neither.
  bool flag(std::size_t i) const;
  const std::string& text(std::size_t i) const;
  /// @throws std::runtime_error naming where unless the record has exactly n fields.
  void expectFields(std::size_t n) const;
};

/// "%.17g": read back as the very same double.
std::string journalNumber(double value);

/// Appends records to a journal file, each flushed to the OS as written (it survives the process
/// being killed; not a power cut, which ends the run anyway).
class JournalWriter
{
public:
  /// Opens path for appending (making its directory if need be); a torn last line (see readJournal) is cut
  /// off first.
  /// @throws std::runtime_error naming path if it cannot be opened
  explicit JournalWriter(const std::string& path);
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;
  /// @throws std::runtime_error naming the path if the write fails (disk full): a journal with a
  /// hole would replay into another state than the one lost, so the caller must not go on silently.
  void write(const JournalRecord& record);

private:
  std::string path_;
  std::FILE* file_ = nullptr;
};

/// The journal's complete records, oldest first; none if the file does not exist.
/// @throws std::runtime_error naming file:line for a record that is not well-formed
std::vector<JournalRecord> readJournal(const std::string& path);

/// Hands out a journal's records one after another, for a replay.
class JournalCursor
{
public:
  explicit JournalCursor(std::vector<JournalRecord> records) : records_(std::move(records)) {}
  bool done() const { return next_ >= records_.size(); }
  const JournalRecord& take() { return records_.at(next_++); }
  std::size_t size() const { return records_.size(); }

private:
  std::vector<JournalRecord> records_;
  std::size_t next_ = 0;
};

}  // namespace task_scheduler
