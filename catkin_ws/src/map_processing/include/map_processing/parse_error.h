#pragma once
#include <stdexcept>
#include <string>

namespace map_processing
{
/// Bad input, located: what() is "file:line: what is wrong".
class ParseError : public std::runtime_error
{
public:
  ParseError(const std::string& file, int line, const std::string& what)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + what), file_(file), line_(line)
  {
  }
  const std::string& file() const { return file_; }
  int line() const { return line_; }

private:
  std::string file_;
  int line_;
};

}  // namespace map_processing
