#include "map_processing/mid_reader.h"

#include <cstddef>
#include <iterator>
#include <utility>

#include "map_processing/parse_error.h"

namespace map_processing
{
std::vector<MidRow> parseMid(std::istream& in, const std::string& name, char delimiter)
{
  enum class State
  {
    FieldStart,
    Unquoted,
    Quoted,
    AfterQuote
  };
  const auto blank = [delimiter](char c) { return (c == ' ' || c == '\t') && c != delimiter; };
  std::vector<MidRow> rows;
  MidRow row;
  std::string field;
  std::size_t keep = 0;  // quoted text is not trimmed
  int line = 1;
  int quote_line = 0;
  bool row_open = false;
  State state = State::FieldStart;
  const auto endField = [&]
  {
    while (field.size() > keep && blank(field.back()))
      field.pop_back();
    row.fields.push_back(std::move(field));
    field.clear();
    keep = 0;
    state = State::FieldStart;
  };
  const auto endRow = [&]
  {
    endField();
    rows.push_back(std::move(row));
    row = MidRow();
    row_open = false;
  };

  std::istreambuf_iterator<char> it(in);
  const std::istreambuf_iterator<char> end;
  while (it != end)
  {
    const char c = *it;
    ++it;
    if (c == '\r' && it != end && *it == '\n')
      continue;
    if (!row_open)
    {
      row_open = true;
      row.line = line;
    }
    switch (state)
    {
      case State::FieldStart:
        if (c == '"')
        {
          state = State::Quoted;
          quote_line = line;
        }
        else if (c == delimiter)
          endField();
        else if (c == '\n')
          endRow();
        else if (!blank(c))
        {
          field += c;
          state = State::Unquoted;
        }
        break;
      case State::Unquoted:
      case State::AfterQuote:
        if (c == delimiter)
          endField();
        else if (c == '\n')
          endRow();
        else if (c == '"' && state == State::AfterQuote)
          state = State::Quoted;
        else
          field += c;
        break;
      case State::Quoted:
        if (c == '"')
        {
          if (it != end && *it == '"')
          {
            field += '"';
            ++it;
          }
          else
          {
            state = State::AfterQuote;
            keep = field.size();
          }
        }
        else
          field += c;
        break;
    }
    if (c == '\n')
      ++line;
  }
  if (state == State::Quoted)
    throw ParseError(name, quote_line, "unterminated quoted field");
  if (row_open)
    endRow();
  return rows;
}

}  // namespace map_processing
