#pragma once
/// Tokeniser of MIF text: line reading, tokens with their locations, number parsing.
#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <vector>

namespace map_processing
{
/// What a MIF token is.
enum class MifTokenType
{
  Word,    ///< a run of characters other than blanks, ',', '(', ')' and '"'
  String,  ///< a quoted string, without its quotes, "" read as one quote
  Open,    ///< '('
  Close,   ///< ')'
  Comma    ///< ','
};

/// One token of a MIF with where it was found.
struct MifToken
{
  MifTokenType type = MifTokenType::Word;
  std::string text;
  int line = 0;            ///< 1-based line number
  std::size_t column = 0;  ///< offset in the raw line
  bool first = false;      ///< first token of its line
};

/// Tokens of a MIF, read one line at a time; blank lines yield no tokens. A trailing carriage
/// return and a UTF-8 byte order mark on the first line are dropped.
class MifLexer
{
public:
  /// Reads from in, which must outlive the lexer.
  explicit MifLexer(std::istream& in) : in_(in) {}

  /// Next token, loading lines as needed; nullptr at the end of the file.
  const MifToken* peek();

  /// Consumes the next token; an empty word at the end of the file.
  MifToken take();

  /// The tokens left on the current line, or all of the next non-blank line if it is used up.
  std::vector<MifToken> takeLine();

  /// Like takeLine() without consuming.
  std::vector<MifToken> peekLine();

  /// Drops what is left of the current line.
  void skipLine() { pos_ = tokens_.size(); }

  /// Raw text of the line the last token came from.
  const std::string& rawLine() const { return raw_; }

  /// Number of the last line read, 0 before any.
  int lineNumber() const { return line_; }

private:
  bool loadLine();

  std::istream& in_;
  std::string raw_;
  std::vector<MifToken> tokens_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

namespace detail
{
/// s with ASCII letters in lower case.
std::string toLower(std::string s);

/// True for an ASCII letter.
bool isLetter(char c);

/// True for the characters MIF takes as blanks: space, tab, CR, VT and FF.
bool isMifBlank(char c);

/// s without leading and trailing MIF blanks.
std::string trim(const std::string& s);

/// The whole of text as a finite number (a leading '+' allowed, locale-independent); nullopt otherwise.
std::optional<double> toDouble(const std::string& text);

/// The whole of text as a decimal integer; nullopt otherwise.
std::optional<long long> toInteger(const std::string& text);

/// A word token read as a number by toDouble(); nullopt for other tokens.
std::optional<double> numberOf(const MifToken& token);

/// A word token read as an integer by toInteger(); nullopt for other tokens.
std::optional<long long> integerOf(const MifToken& token);

/// True for a word token that, in lower case, is lower_word.
bool isWord(const MifToken& token, const char* lower_word);

/// True for a word token starting with a letter: a keyword rather than data.
bool startsWithLetter(const MifToken& token);

/// The tokens of one raw line; line is stored in each token.
std::vector<MifToken> tokenize(const std::string& raw, int line);

}  // namespace detail
}  // namespace map_processing
