#pragma once
/// Reader of the rows of a MID, the attribute table beside a MIF.
#include <istream>
#include <string>
#include <vector>

namespace map_processing
{
/// One row of a MID.
struct MidRow
{
  std::vector<std::string> fields;  ///< one string per field, unquoted
  int line = 0;                     ///< MID line where the row starts (1-based)
};

/// Splits a MID into rows of fields separated by delimiter. A field may be quoted ("" is a quote)
/// and then hold delimiters and line breaks; unquoted text around it is kept, and blanks (space,
/// tab, unless it is the delimiter) around a field are dropped, except inside quotes. CRLF is read
/// as LF; a last row needs no line break. Throws ParseError(name, line) on an unterminated quote.
std::vector<MidRow> parseMid(std::istream& in, const std::string& name, char delimiter);

}  // namespace map_processing
