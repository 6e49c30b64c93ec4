#include "map_processing/mif_lexer.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>
#include <utility>

namespace map_processing
{
namespace detail
{
std::string toLower(std::string s)
{
  for (char& c : s)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool isLetter(char c)
{
  return std::isalpha(static_cast<unsigned char>(c)) != 0;
}

bool isMifBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::string trim(const std::string& s)
{
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && isMifBlank(s[b]))
    ++b;
  while (e > b && isMifBlank(s[e - 1]))
    --e;
  return s.substr(b, e - b);
}

std::optional<double> toDouble(const std::string& text)
{
  const char* begin = text.data();
  const char* end = begin + text.size();
  // from_chars takes no '+' but some writers put one; it is also locale-independent, unlike strtod.
  if (begin != end && *begin == '+')
  {
    ++begin;
    if (begin != end && (*begin == '+' || *begin == '-'))
      return std::nullopt;
  }
  double value = 0.0;
  const auto result = std::from_chars(begin, end, value);
  if (result.ec != std::errc() || result.ptr != end || !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::optional<long long> toInteger(const std::string& text)
{
  long long value = 0;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end || text.empty())
    return std::nullopt;
  return value;
}

std::optional<double> numberOf(const MifToken& token)
{
  return token.type == MifTokenType::Word ? toDouble(token.text) : std::nullopt;
}

std::optional<long long> integerOf(const MifToken& token)
{
  return token.type == MifTokenType::Word ? toInteger(token.text) : std::nullopt;
}

bool isWord(const MifToken& token, const char* lower_word)
{
  return token.type == MifTokenType::Word && toLower(token.text) == lower_word;
}

bool startsWithLetter(const MifToken& token)
{
  return token.type == MifTokenType::Word && !token.text.empty() && isLetter(token.text[0]);
}

namespace
{
bool isWordChar(char c)
{
  return !isMifBlank(c) && c != ',' && c != '(' && c != ')' && c != '"';
}

}  // namespace

std::vector<MifToken> tokenize(const std::string& raw, int line)
{
  std::vector<MifToken> tokens;
  std::size_t i = 0;
  while (i < raw.size())
  {
    const char c = raw[i];
    if (isMifBlank(c))
    {
      ++i;
      continue;
    }
    MifToken token;
    token.line = line;
    token.column = i;
    token.first = tokens.empty();
    if (c == ',' || c == '(' || c == ')')
    {
      token.type = c == ',' ? MifTokenType::Comma : (c == '(' ? MifTokenType::Open : MifTokenType::Close);
      token.text = std::string(1, c);
      ++i;
    }
    else if (c == '"')
    {
      // An unterminated string runs to the end of the line: style clauses are read liberally.
      token.type = MifTokenType::String;
      ++i;
      while (i < raw.size())
      {
        if (raw[i] == '"')
        {
          if (i + 1 < raw.size() && raw[i + 1] == '"')
          {
            token.text += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        token.text += raw[i++];
      }
    }
    else
    {
      while (i < raw.size() && isWordChar(raw[i]))
        token.text += raw[i++];
    }
    tokens.push_back(std::move(token));
  }
  return tokens;
}

}  // namespace detail

const MifToken* MifLexer::peek()
{
  while (pos_ >= tokens_.size())
  {
    if (!loadLine())
      return nullptr;
  }
  return &tokens_[pos_];
}

MifToken MifLexer::take()
{
  if (!peek())
    return MifToken{MifTokenType::Word, "", line_, 0, true};
  return tokens_[pos_++];
}

std::vector<MifToken> MifLexer::takeLine()
{
  std::vector<MifToken> rest = peekLine();
  skipLine();
  return rest;
}

std::vector<MifToken> MifLexer::peekLine()
{
  if (!peek())
    return {};
  return std::vector<MifToken>(tokens_.begin() + static_cast<std::ptrdiff_t>(pos_), tokens_.end());
}

bool MifLexer::loadLine()
{
  if (!std::getline(in_, raw_))
    return false;
  ++line_;
  if (!raw_.empty() && raw_.back() == '\r')
    raw_.pop_back();
  if (line_ == 1 && raw_.compare(0, 3, "\xEF\xBB\xBF") == 0)
    raw_.erase(0, 3);
  tokens_ = detail::tokenize(raw_, line_);
  pos_ = 0;
  return true;
}

}  // namespace map_processing
