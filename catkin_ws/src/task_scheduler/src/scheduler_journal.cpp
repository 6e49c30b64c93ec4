#include "task_scheduler/scheduler_journal.h"

#include "goto_protocol/message.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace task_scheduler
{
namespace
{
/// The GoTo wire's percent-encoding (printable bytes other than '%' stand for themselves); an empty field is
/// "%" alone, so that every field is at least one character and fields split on single spaces.
std::string encodeField(const std::string& field)
{
  return field.empty() ? "%" : goto_protocol::percentEncode(field);
}

bool decodeField(const std::string& token, std::string& field)
{
  if (token == "%")
  {
    field.clear();
    return true;
  }
  return goto_protocol::percentDecode(token, field);
}

[[noreturn]] void fail(const JournalRecord& record, const std::string& what)
{
  throw std::runtime_error(record.where + ": journal record '" + record.kind + "': " + what);
}

}  // namespace

void JournalRecord::expectFields(std::size_t n) const
{
  if (fields.size() != n)
    fail(*this, std::to_string(fields.size()) + " fields, expected " + std::to_string(n));
}

const std::string& JournalRecord::text(std::size_t i) const
{
  if (i >= fields.size())
    fail(*this, "no field " + std::to_string(i + 1));
  return fields[i];
}

double JournalRecord::number(std::size_t i) const
{
  const std::string& field = text(i);
  char* end = nullptr;
  // What "%.17g" wrote comes back exactly (nan and inf too).
  const double value = std::strtod(field.c_str(), &end);
  if (end == field.c_str() || *end != '\0')
    fail(*this, "field " + std::to_string(i + 1) + " '" + field + "' is not a number");
  return value;
}

std::uint64_t JournalRecord::count(std::size_t i) const
{
  const std::string& field = text(i);
  char* end = nullptr;
  errno = 0;
  const unsigned long long value = std::strtoull(field.c_str(), &end, 10);
  if (field.empty() || field[0] == '-' || end == field.c_str() || *end != '\0' || errno == ERANGE)
    fail(*this, "field " + std::to_string(i + 1) + " '" + field + "' is not a count");
  return value;
}

bool JournalRecord::flag(std::size_t i) const
{
  const std::uint64_t value = count(i);
  if (value > 1)
    throw std::runtime_error(where + ": field " + std::to_string(i + 1) + " must be 0 or 1");
  return value == 1;
}

std::string journalNumber(double value)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

JournalWriter::JournalWriter(const std::string& path) : path_(path)
{
  // Its directory may not be there yet (a ROS log directory before the node has logged anything).
  std::error_code ignored;
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty())
    std::filesystem::create_directories(parent, ignored);
  // A torn last line is cut off, so that what is appended starts a line of its own.
  std::ifstream in(path, std::ios::binary);
  if (in)
  {
    const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!content.empty() && content.back() != '\n')
    {
      const std::size_t keep = content.rfind('\n') == std::string::npos ? 0 : content.rfind('\n') + 1;
      if (::truncate(path.c_str(), static_cast<off_t>(keep)) != 0)
        throw std::runtime_error(path + ": cannot cut off the torn last record: " + std::strerror(errno));
    }
  }
  file_ = std::fopen(path.c_str(), "a");
  if (file_ == nullptr)
    throw std::runtime_error(path + ": cannot open the journal for writing: " + std::strerror(errno));
}

JournalWriter::~JournalWriter()
{
  if (file_ != nullptr)
    std::fclose(file_);
}

void JournalWriter::write(const JournalRecord& record)
{
  std::string line = encodeField(record.kind);
  for (const std::string& field : record.fields)
    line += ' ' + encodeField(field);
  line += '\n';
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
    throw std::runtime_error(path_ + ": cannot write the journal: " + std::strerror(errno));
}

std::vector<JournalRecord> readJournal(const std::string& path)
{
  std::vector<JournalRecord> records;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return records;
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t start = 0;
  std::size_t line_number = 0;
  // A last line without its newline is torn (the process died writing it): its input was never taken.
  for (std::size_t end = content.find('\n'); end != std::string::npos; end = content.find('\n', start))
  {
    ++line_number;
    std::istringstream tokens(content.substr(start, end - start));
    start = end + 1;
    JournalRecord record;
    record.where = path + ":" + std::to_string(line_number);
    std::string token;
    bool first = true;
    while (tokens >> token)
    {
      std::string field;
      if (!decodeField(token, field))
        fail(record, "malformed field '" + token + "'");
      if (first)
        record.kind = field;
      else
        record.fields.push_back(field);
      first = false;
    }
    if (record.kind.empty())
      fail(record, "empty line");
    records.push_back(std::move(record));
  }
  return records;
}

}  // namespace task_scheduler
