#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "task_scheduler/scheduler_journal.h"

namespace task_scheduler
{
namespace
{
/// A journal file of its own per test and process (tests may run twice at once).
std::string journalPath(const std::string& name)
{
  const std::string path = "/tmp/scheduler_journal_test_" + std::to_string(::getpid()) + "_" + name;
  std::remove(path.c_str());
  return path;
}

std::string contents(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(SchedulerJournalTest, FieldsComeBackByteForByte)
{
  const std::string path = journalPath("fields");
  const std::string awkward[] = {"", " ", "a b", "100%", "line\nbreak", std::string("nul\0byte", 8), "%41", "\xff\x01"};
  {
    JournalWriter writer(path);
    writer.write({"odd", {std::begin(awkward), std::end(awkward)}, ""});
    writer.write({"plain", {"agv_1", "7"}, ""});
  }
  const std::vector<JournalRecord> records = readJournal(path);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].kind, "odd");
  ASSERT_EQ(records[0].fields.size(), std::size(awkward));
  for (std::size_t i = 0; i < std::size(awkward); ++i)
    EXPECT_EQ(records[0].fields[i], awkward[i]) << i;
  EXPECT_EQ(records[1].where, path + ":2");
  EXPECT_EQ(records[1].count(1), 7u);
  std::remove(path.c_str());
}

TEST(SchedulerJournalTest, NumbersComeBackExactly)
{
  // A replay must decide as the run did: times are read back to the last bit.
  const double values[] = {0.1 + 0.2, 1e-300, -1.0, 1.0 / 3.0, 123456.789012345678};
  const std::string path = journalPath("numbers");
  {
    JournalWriter writer(path);
    for (const double v : values)
      writer.write({"t", {journalNumber(v)}, ""});
    writer.write({"t", {journalNumber(std::nan(""))}, ""});
  }
  const std::vector<JournalRecord> records = readJournal(path);
  ASSERT_EQ(records.size(), std::size(values) + 1);
  for (std::size_t i = 0; i < std::size(values); ++i)
    EXPECT_EQ(records[i].number(0), values[i]);
  EXPECT_TRUE(std::isnan(records.back().number(0)));
  std::remove(path.c_str());
}

TEST(SchedulerJournalTest, ATornLastRecordIsDroppedAndCutOffBeforeAppending)
{
  // The process was killed while writing its last record: that input was never taken.
  const std::string path = journalPath("torn");
  std::ofstream(path) << "start 0 7373 0/tpg 0\narrived 1.5 agv_1 3 1.";
  ASSERT_EQ(readJournal(path).size(), 1u);
  {
    JournalWriter writer(path);
    writer.write({"connect", {"2", "agv_1", "1"}, ""});
  }
  EXPECT_EQ(contents(path), "start 0 7373 0/tpg 0\nconnect 2 agv_1 1\n");
  const std::vector<JournalRecord> records = readJournal(path);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[1].kind, "connect");
  std::remove(path.c_str());
}

TEST(SchedulerJournalTest, ItsDirectoryIsMadeIfNeeded)
{
  const std::string dir = journalPath("dir");
  const std::string path = dir + "/run/task_scheduler.journal";
  {
    JournalWriter writer(path);
    writer.write({"start", {"0"}, ""});
  }
  EXPECT_EQ(readJournal(path).size(), 1u);
  std::filesystem::remove_all(dir);
}

TEST(SchedulerJournalTest, ANoneExistentJournalIsEmpty)
{
  EXPECT_TRUE(readJournal(journalPath("absent")).empty());
}

TEST(SchedulerJournalTest, BadRecordsAreNamedByFileAndLine)
{
  const std::string path = journalPath("bad");
  std::ofstream(path) << "start 0 1 0/tpg 0\nsent 12%4\n";
  try
  {
    readJournal(path);
    FAIL() << "a malformed field was read";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find(path + ":2"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "sent -1 x 1.5.5\n";
  const JournalRecord record = readJournal(path).at(0);
  EXPECT_THROW(record.count(0), std::runtime_error) << "not a count";
  EXPECT_THROW(record.number(1), std::runtime_error);
  EXPECT_THROW(record.number(2), std::runtime_error);
  EXPECT_THROW(record.text(3), std::runtime_error) << "no such field";
  EXPECT_THROW(record.expectFields(2), std::runtime_error);
  try
  {
    record.count(0);
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find(path + ":1"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(SchedulerJournalTest, FlagsAreZeroOrOne)
{
  const JournalRecord record{"connect", {"0", "1", "2"}, "journal:3"};
  EXPECT_FALSE(record.flag(0));
  EXPECT_TRUE(record.flag(1));
  try
  {
    record.flag(2);
    FAIL() << "2 was read as a flag";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_EQ(std::string(e.what()), "journal:3: field 3 must be 0 or 1");
  }
}

}  // namespace
}  // namespace task_scheduler
