#include "goto_protocol/message.h"

#include "goto_protocol/auth.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>

namespace goto_protocol
{
namespace
{
constexpr std::size_t kMaxTypeBytes = 32;
constexpr std::size_t kMaxKeyBytes = 32;
constexpr std::size_t kMaxQuotedBytes = 32;
/// The protocol's longest number (goto_protocol/README.md section 2), what parseNumber reads.
constexpr std::size_t kMaxNumberBytes = 64;

bool isUpper(char c)
{
  return c >= 'A' && c <= 'Z';
}
bool isLower(char c)
{
  return c >= 'a' && c <= 'z';
}
bool isDigit(char c)
{
  return c >= '0' && c <= '9';
}
/// Printable ASCII other than space: what a token may hold.
bool isWireChar(char c)
{
  return c > 0x20 && c < 0x7F;
}

bool isType(std::string_view text)
{
  if (text.empty() || text.size() > kMaxTypeBytes || !isUpper(text[0]))
    return false;
  for (char c : text)
    if (!isUpper(c) && !isDigit(c) && c != '_')
      return false;
  return true;
}

bool isKey(std::string_view text)
{
  if (text.empty() || text.size() > kMaxKeyBytes || !isLower(text[0]))
    return false;
  for (char c : text)
    if (!isLower(c) && !isDigit(c) && c != '_')
      return false;
  return true;
}

bool isWireValue(std::string_view text)
{
  if (text.empty())
    return false;
  for (char c : text)
    if (!isWireChar(c))
      return false;
  return true;
}

bool parseUnsignedView(std::string_view text, std::uint64_t& value)
{
  if (text.empty() || text.size() > 20)
    return false;
  for (char c : text)
    if (!isDigit(c))
      return false;
  std::uint64_t parsed = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), parsed);
  if (ec != std::errc() || end != text.data() + text.size())
    return false;  // out of range
  value = parsed;
  return true;
}

bool parseNumberView(std::string_view text, double& value)
{
  // from_chars, unlike strtod, ignores the locale and reads no leading whitespace or hex.
  if (text.empty() || text.size() > kMaxNumberBytes)
    return false;
  double parsed = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), parsed);
  if (ec != std::errc() || end != text.data() + text.size() || std::isinf(parsed))
    return false;
  value = parsed;
  return true;
}

/// text for an error message: cut, and safe to put in a line once percent-encoded.
std::string quote(std::string_view text)
{
  if (text.size() <= kMaxQuotedBytes)
    return "'" + std::string(text) + "'";
  return "'" + std::string(text.substr(0, kMaxQuotedBytes)) + "...'";
}

std::string hexByte(unsigned char c)
{
  const char* digits = "0123456789ABCDEF";
  return std::string{digits[c >> 4], digits[c & 0xF]};
}

int hexValue(char c)
{
  if (isDigit(c))
    return c - '0';
  if (c >= 'A' && c <= 'F')
    return c - 'A' + 10;
  if (c >= 'a' && c <= 'f')
    return c - 'a' + 10;
  return -1;
}

/// A free text as a wire value: cut to kGotoMaxTextBytes, encoded; required texts are never empty.
std::string textValue(const std::string& text, bool required)
{
  const std::string cut = text.substr(0, kGotoMaxTextBytes);
  if (cut.empty() && required)
    return "unspecified";
  return percentEncode(cut);
}

void setOptionalText(GotoMessage& message, const std::string& key, const std::string& text)
{
  if (!text.empty())
    message.set(key, textValue(text, false));
}

/// Times go with microseconds, so a simulator's virtual time survives the trip unchanged.
void setOptionalTime(GotoMessage& message, double time)
{
  if (time >= 0.0)
    message.set("time", formatNumber(time, 6));
}

std::string flag(bool value)
{
  return value ? "1" : "0";
}

/// "" if message has the expected type, else the error.
std::string expectType(const GotoMessage& message, const char* type)
{
  if (message.type != type)
    return std::string("expected ") + type + ", got " + quote(message.type);
  // "5 HELLO ..." is no HELLO: link messages are unnumbered, whatever else the line says.
  return isLinkType(message.type) ? checkSeq(message) : "";
}

}  // namespace

const std::string* GotoMessage::find(const std::string& key) const
{
  for (const auto& field : fields)
    if (field.first == key)
      return &field.second;
  return nullptr;
}

GotoMessage& GotoMessage::set(const std::string& key, const std::string& value)
{
  for (auto& field : fields)
    if (field.first == key)
    {
      field.second = value;
      return *this;
    }
  fields.emplace_back(key, value);
  return *this;
}

std::string encode(const GotoMessage& message)
{
  std::string line = std::to_string(message.seq);
  line += ' ';
  line += message.type;
  for (const auto& field : message.fields)
  {
    line += ' ';
    line += field.first;
    line += '=';
    line += field.second;
  }
  line += '\n';
  return line;
}

std::string checkMessage(const GotoMessage& message)
{
  if (!isType(message.type))
    return "bad message type " + quote(message.type);
  for (std::size_t i = 0; i < message.fields.size(); ++i)
  {
    const auto& field = message.fields[i];
    if (!isKey(field.first))
      return "bad key " + quote(field.first);
    if (!isWireValue(field.second))
      return "bad value for '" + field.first + "' (empty, or a space or non-printable byte)";
    for (std::size_t j = 0; j < i; ++j)
      if (message.fields[j].first == field.first)
        return "duplicate key '" + field.first + "'";
  }
  return "";
}

ParseResult parseLine(const std::string& line, std::size_t max_bytes)
{
  ParseResult result;
  std::string_view text(line);
  if (!text.empty() && text.back() == '\n')
    text.remove_suffix(1);
  // The limit counts the newline the line had on the wire, and a '\r' before it.
  if (text.size() + 1 > max_bytes)
  {
    result.error =
      "line of " + std::to_string(text.size() + 1) + " bytes is longer than the limit of " + std::to_string(max_bytes);
    return result;
  }
  if (!text.empty() && text.back() == '\r')
    text.remove_suffix(1);
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c > 0x7E)
    {
      result.error = "byte 0x" + hexByte(c) + " at column " + std::to_string(i + 1) + " is not printable ASCII";
      return result;
    }
  }

  // Tokens are separated by runs of spaces; leading and trailing spaces are tolerated.
  std::vector<std::string_view> tokens;
  std::size_t pos = 0;
  while (pos < text.size())
  {
    if (text[pos] == ' ')
    {
      ++pos;
      continue;
    }
    const std::size_t end = std::min(text.find(' ', pos), text.size());
    tokens.push_back(text.substr(pos, end - pos));
    pos = end;
  }
  if (tokens.empty())
  {
    result.error = "empty line";
    return result;
  }
  if (!parseUnsignedView(tokens[0], result.message.seq))
  {
    result.error = "bad sequence number " + quote(tokens[0]);
    return result;
  }
  result.has_seq = true;
  if (tokens.size() < 2)
  {
    result.error = "missing message type";
    return result;
  }
  if (!isType(tokens[1]))
  {
    result.error = "bad message type " + quote(tokens[1]);
    return result;
  }
  result.message.type = std::string(tokens[1]);
  for (std::size_t i = 2; i < tokens.size(); ++i)
  {
    const std::string_view token = tokens[i];
    const std::size_t equals = token.find('=');
    if (equals == std::string_view::npos)
    {
      result.error = "field " + quote(token) + " is not key=value";
      return result;
    }
    const std::string_view key = token.substr(0, equals);
    const std::string_view value = token.substr(equals + 1);
    if (!isKey(key))
    {
      result.error = "bad key " + quote(key);
      return result;
    }
    if (value.empty())
    {
      result.error = "empty value for '" + std::string(key) + "'";
      return result;
    }
    if (result.message.find(std::string(key)) != nullptr)
    {
      result.error = "duplicate key '" + std::string(key) + "'";
      return result;
    }
    result.message.fields.emplace_back(std::string(key), std::string(value));
  }
  result.ok = true;
  return result;
}

bool isLinkType(const std::string& type)
{
  return type == "CHALLENGE" || type == "HELLO" || type == "WELCOME" || type == "REFUSED" || type == "ACK" ||
         type == "HEARTBEAT" || type == "ERROR";
}

std::string checkSeq(const GotoMessage& message)
{
  if (message.type == "ERROR")
    return "";
  if (isLinkType(message.type) && message.seq != 0)
    return message.type + " is a link message: its seq must be 0, not " + std::to_string(message.seq);
  if (!isLinkType(message.type) && message.seq == 0)
    return message.type + " needs a sequence number";
  return "";
}

bool parseUnsigned(const std::string& text, std::uint64_t& value)
{
  return parseUnsignedView(text, value);
}

bool parseNumber(const std::string& text, double& value)
{
  return parseNumberView(text, value);
}

std::string formatNumber(double value, int decimals)
{
  if (std::isnan(value))
    return "nan";
  if (std::isinf(value))
    return value > 0 ? "inf" : "-inf";
  char buffer[400];  // DBL_MAX in fixed notation is 309 digits
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::fixed, decimals);
  if (ec != std::errc())
    return "nan";
  std::string text(buffer, end);
  if (text.size() > kMaxNumberBytes)
  {
    // From about 1e61 on, the fixed form is longer than any receiver reads (found by the GoTo codec
    // fuzzer: x=-9.99e63 was accepted but re-encoded to 65 characters). The shortest exponent form
    // reads back exactly; decimals mean nothing at that size.
    const auto [short_end, short_ec] =
      std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::scientific);
    return short_ec == std::errc() ? std::string(buffer, short_end) : "nan";
  }
  if (text.find('.') != std::string::npos)
  {
    while (text.back() == '0')
      text.pop_back();
    if (text.back() == '.')
      text.pop_back();
  }
  if (text == "-0")
    text = "0";
  return text;
}

bool parsePolyline(const std::string& text, std::vector<GotoPoint>& points)
{
  std::vector<GotoPoint> parsed;
  const std::string_view all(text);
  std::size_t pos = 0;
  while (true)
  {
    const std::size_t end = std::min(all.find(';', pos), all.size());
    const std::string_view point = all.substr(pos, end - pos);
    const std::size_t comma = point.find(',');
    if (comma == std::string_view::npos)
      return false;
    GotoPoint p;
    if (!parseNumberView(point.substr(0, comma), p.x) || !parseNumberView(point.substr(comma + 1), p.y) ||
        std::isnan(p.x) || std::isnan(p.y))
      return false;
    parsed.push_back(p);
    if (end == all.size())
      break;
    pos = end + 1;
  }
  points = std::move(parsed);
  return true;
}

std::string formatPolyline(const std::vector<GotoPoint>& points, int decimals)
{
  std::string text;
  for (const GotoPoint& p : points)
  {
    if (!text.empty())
      text += ';';
    text += formatNumber(p.x, decimals);
    text += ',';
    text += formatNumber(p.y, decimals);
  }
  return text;
}

std::string percentEncode(const std::string& text)
{
  std::string encoded;
  encoded.reserve(text.size());
  for (char c : text)
  {
    if (c == '%' || !isWireChar(c))
      encoded += "%" + hexByte(static_cast<unsigned char>(c));
    else
      encoded += c;
  }
  return encoded;
}

bool percentDecode(const std::string& text, std::string& decoded)
{
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    if (text[i] != '%')
    {
      out += text[i];
      continue;
    }
    if (i + 2 >= text.size())
      return false;
    const int high = hexValue(text[i + 1]);
    const int low = hexValue(text[i + 2]);
    if (high < 0 || low < 0)
      return false;
    out += static_cast<char>(high * 16 + low);
    i += 2;
  }
  decoded = std::move(out);
  return true;
}

bool isGotoToken(const std::string& text)
{
  if (text.empty() || text.size() > kGotoMaxTokenBytes)
    return false;
  for (char c : text)
    if (!isUpper(c) && !isLower(c) && !isDigit(c) && c != '_' && c != '.' && c != '-')
      return false;
  return true;
}

// ---- GotoFieldReader

const std::string* GotoFieldReader::get(const std::string& key, bool required)
{
  if (!ok())
    return nullptr;
  const std::string* value = message_.find(key);
  if (value == nullptr && required)
    error_ = message_.type + ": missing key '" + key + "'";
  return value;
}

bool GotoFieldReader::fail(const std::string& key, const std::string& value, const std::string& what)
{
  error_ = message_.type + ": bad value for '" + key + "': " + quote(value) + " is not " + what;
  return false;
}

bool GotoFieldReader::readUnsigned(const std::string& key, std::uint64_t& value, bool required)
{
  const std::string* text = get(key, required);
  if (text == nullptr)
    return ok();
  return parseUnsigned(*text, value) || fail(key, *text, "an unsigned integer");
}

bool GotoFieldReader::readNode(const std::string& key, GotoNodeId& value, bool required)
{
  const std::string* text = get(key, required);
  if (text == nullptr)
    return ok();
  std::uint64_t wide = 0;
  if (!parseUnsigned(*text, wide) || wide > std::numeric_limits<GotoNodeId>::max())
    return fail(key, *text, "a node id");
  value = static_cast<GotoNodeId>(wide);
  return true;
}

bool GotoFieldReader::readNumber(const std::string& key, double& value, bool allow_nan, bool required)
{
  const std::string* text = get(key, required);
  if (text == nullptr)
    return ok();
  double parsed = 0.0;
  if (!parseNumber(*text, parsed) || (std::isnan(parsed) && !allow_nan))
    return fail(key, *text, allow_nan ? "a finite number or nan" : "a finite number");
  value = parsed;
  return true;
}

bool GotoFieldReader::readTime(const std::string& key, double& value)
{
  const std::string* text = get(key, false);
  if (text == nullptr)
    return ok();
  double parsed = 0.0;
  if (!parseNumber(*text, parsed) || !(parsed >= 0.0))
    return fail(key, *text, "a finite number >= 0");
  value = parsed;
  return true;
}

bool GotoFieldReader::readBool(const std::string& key, bool& value, bool required)
{
  const std::string* text = get(key, required);
  if (text == nullptr)
    return ok();
  if (*text != "1" && *text != "0")
    return fail(key, *text, "1 or 0");
  value = *text == "1";
  return true;
}

bool GotoFieldReader::readToken(const std::string& key, std::string& value, bool required)
{
  const std::string* text = get(key, required);
  if (text == nullptr)
    return ok();
  if (!isGotoToken(*text))
    return fail(key, *text, "an id of 1..64 letters, digits, '_', '.', '-'");
  value = *text;
  return true;
}

bool GotoFieldReader::readText(const std::string& key, std::string& value, bool required)
{
  const std::string* text = get(key, required);
  if (text == nullptr)
    return ok();
  std::string decoded;
  if (!percentDecode(*text, decoded))
    return fail(key, *text, "percent-encoded text");
  value = std::move(decoded);
  return true;
}

bool GotoFieldReader::readHex(const std::string& key, std::string& value, std::size_t digits, bool required)
{
  const std::string* text = get(key, required);
  if (text == nullptr)
    return ok();
  if (!isHexDigits(*text, digits))
    return fail(key, *text, std::to_string(digits) + " hex digits");
  value = *text;
  return true;
}

bool GotoFieldReader::readPolyline(const std::string& key, std::vector<GotoPoint>& points, bool required)
{
  const std::string* text = get(key, required);
  if (text == nullptr)
    return ok();
  return parsePolyline(*text, points) || fail(key, *text, "a polyline x1,y1;x2,y2;...");
}

// ---- Typed messages

GotoMessage toMessage(const ChallengeMessage& challenge)
{
  GotoMessage message{0, "CHALLENGE", {}};
  message.set("version", std::to_string(challenge.version)).set("nonce", challenge.nonce);
  return message;
}

GotoMessage toMessage(const HelloMessage& hello)
{
  GotoMessage message{0, "HELLO", {}};
  message.set("version", std::to_string(hello.version)).set("vehicle", hello.vehicle);
  if (hello.resume)
  {
    if (!hello.session.empty())
      message.set("session", hello.session);
    message.set("last_seq", std::to_string(hello.last_seq));
  }
  if (!hello.proof.empty())
    message.set("proof", hello.proof);
  return message;
}

GotoMessage toMessage(const WelcomeMessage& welcome)
{
  GotoMessage message{0, "WELCOME", {}};
  message.set("version", std::to_string(welcome.version)).set("session", welcome.session);
  if (welcome.resume)
    message.set("resume", std::to_string(welcome.last_seq));
  return message;
}

GotoMessage toMessage(const RefusedMessage& refused)
{
  GotoMessage message{0, "REFUSED", {}};
  message.set("reason", textValue(refused.reason, true));
  return message;
}

GotoMessage toMessage(const MoveCommand& command)
{
  GotoMessage message{0, "GOTO", {}};
  message.set("node", std::to_string(command.node))
    .set("x", formatNumber(command.x, 3))
    .set("y", formatNumber(command.y, 3))
    .set("yaw", formatNumber(command.yaw, 4))
    .set("path", formatPolyline(command.path, 3));
  if (command.stop)
    message.set("stop", "1");
  return message;
}

GotoMessage toMessage(const LiftCommand& command)
{
  GotoMessage message{0, "LIFT", {}};
  message.set("up", flag(command.up));
  return message;
}

GotoMessage toMessage(const ArrivedReport& report)
{
  GotoMessage message{0, "ARRIVED", {}};
  message.set("goto", std::to_string(report.goto_seq)).set("node", std::to_string(report.node));
  setOptionalTime(message, report.time);
  return message;
}

GotoMessage toMessage(const LiftedReport& report)
{
  GotoMessage message{0, "LIFTED", {}};
  message.set("lift", std::to_string(report.lift_seq)).set("ok", flag(report.ok));
  setOptionalText(message, "reason", report.reason);
  setOptionalTime(message, report.time);
  return message;
}

GotoMessage toMessage(const PoseReport& report)
{
  GotoMessage message{0, "POSE", {}};
  message.set("x", formatNumber(report.x, 3))
    .set("y", formatNumber(report.y, 3))
    .set("yaw", formatNumber(report.yaw, 4));
  return message;
}

GotoMessage toMessage(const FaultReport& report)
{
  GotoMessage message{0, "FAULT", {}};
  message.set("code", report.code);
  setOptionalText(message, "text", report.text);
  return message;
}

GotoMessage toMessage(const AckMessage& ack)
{
  GotoMessage message{0, "ACK", {}};
  message.set("ack", std::to_string(ack.ack));
  return message;
}

GotoMessage toMessage(const ErrorMessage& error)
{
  GotoMessage message{0, "ERROR", {}};
  message.set("ref", std::to_string(error.ref)).set("reason", textValue(error.reason, true));
  return message;
}

GotoMessage makeHeartbeat()
{
  return GotoMessage{0, "HEARTBEAT", {}};
}

std::string fromMessage(const GotoMessage& message, ChallengeMessage& challenge)
{
  const std::string wrong = expectType(message, "CHALLENGE");
  if (!wrong.empty())
    return wrong;
  ChallengeMessage parsed;
  GotoFieldReader reader(message);
  reader.readUnsigned("version", parsed.version);
  reader.readHex("nonce", parsed.nonce, 2 * kGotoNonceBytes);
  if (reader.ok())
    challenge = parsed;
  return reader.error();
}

std::string fromMessage(const GotoMessage& message, HelloMessage& hello)
{
  const std::string wrong = expectType(message, "HELLO");
  if (!wrong.empty())
    return wrong;
  HelloMessage parsed;
  GotoFieldReader reader(message);
  reader.readUnsigned("version", parsed.version);
  reader.readToken("vehicle", parsed.vehicle);
  reader.readToken("session", parsed.session, false);
  parsed.resume = message.find("last_seq") != nullptr;
  reader.readUnsigned("last_seq", parsed.last_seq, false);
  // Optional here, so that a HELLO without one is refused for what it is, not as malformed.
  reader.readHex("proof", parsed.proof, kGotoProofDigits, false);
  if (reader.ok())
    hello = parsed;
  return reader.error();
}

std::string fromMessage(const GotoMessage& message, WelcomeMessage& welcome)
{
  const std::string wrong = expectType(message, "WELCOME");
  if (!wrong.empty())
    return wrong;
  WelcomeMessage parsed;
  GotoFieldReader reader(message);
  reader.readUnsigned("version", parsed.version);
  reader.readToken("session", parsed.session);
  parsed.resume = message.find("resume") != nullptr;
  reader.readUnsigned("resume", parsed.last_seq, false);
  if (reader.ok())
    welcome = parsed;
  return reader.error();
}

std::string fromMessage(const GotoMessage& message, RefusedMessage& refused)
{
  const std::string wrong = expectType(message, "REFUSED");
  if (!wrong.empty())
    return wrong;
  RefusedMessage parsed;
  GotoFieldReader reader(message);
  reader.readText("reason", parsed.reason, true);
  if (reader.ok())
    refused = parsed;
  return reader.error();
}

std::string fromMessage(const GotoMessage& message, MoveCommand& command)
{
  const std::string wrong = expectType(message, "GOTO");
  if (!wrong.empty())
    return wrong;
  MoveCommand parsed;
  GotoFieldReader reader(message);
  reader.readNode("node", parsed.node);
  reader.readNumber("x", parsed.x);
  reader.readNumber("y", parsed.y);
  reader.readNumber("yaw", parsed.yaw, true);
  reader.readPolyline("path", parsed.path);
  reader.readBool("stop", parsed.stop, false);
  if (reader.ok())
    command = parsed;
  return reader.error();
}

std::string fromMessage(const GotoMessage& message, LiftCommand& command)
{
  const std::string wrong = expectType(message, "LIFT");
  if (!wrong.empty())
    return wrong;
  LiftCommand parsed;
  GotoFieldReader reader(message);
  reader.readBool("up", parsed.up);
  if (reader.ok())
    command = parsed;
  return reader.error();
}

std::string fromMessage(const GotoMessage& message, ArrivedReport& report)
{
  const std::string wrong = expectType(message, "ARRIVED");
  if (!wrong.empty())
    return wrong;
  ArrivedReport parsed;
  GotoFieldReader reader(message);
  reader.readUnsigned("goto", parsed.goto_seq);
  reader.readNode("node", parsed.node);
  reader.readTime("time", parsed.time);
  if (reader.ok())
    report = parsed;
  return reader.error();
}

std::string fromMessage(const GotoMessage& message, LiftedReport& report)
{
  const std::string wrong = expectType(message, "LIFTED");
  if (!wrong.empty())
    return wrong;
  LiftedReport parsed;
  GotoFieldReader reader(message);
  reader.readUnsigned("lift", parsed.lift_seq);
  reader.readBool("ok", parsed.ok);
  reader.readText("reason", parsed.reason);
  reader.readTime("time", parsed.time);
  if (reader.ok())
    report = parsed;
  return reader.error();
}

std::string fromMessage(const GotoMessage& message, PoseReport& report)
{
  const std::string wrong = expectType(message, "POSE");
  if (!wrong.empty())
    return wrong;
  PoseReport parsed;
  GotoFieldReader reader(message);
  reader.readNumber("x", parsed.x);
  reader.readNumber("y", parsed.y);
  reader.readNumber("yaw", parsed.yaw);
  if (reader.ok())
    report = parsed;
  return reader.error();
}

std::string fromMessage(const GotoMessage& message, FaultReport& report)
{
  const std::string wrong = expectType(message, "FAULT");
  if (!wrong.empty())
    return wrong;
  FaultReport parsed;
  GotoFieldReader reader(message);
  reader.readToken("code", parsed.code);
  reader.readText("text", parsed.text);
  if (reader.ok())
    report = parsed;
  return reader.error();
}

std::string fromMessage(const GotoMessage& message, AckMessage& ack)
{
  const std::string wrong = expectType(message, "ACK");
  if (!wrong.empty())
    return wrong;
  AckMessage parsed;
  GotoFieldReader reader(message);
  reader.readUnsigned("ack", parsed.ack);
  if (reader.ok())
    ack = parsed;
  return reader.error();
}

std::string fromMessage(const GotoMessage& message, ErrorMessage& error)
{
  const std::string wrong = expectType(message, "ERROR");
  if (!wrong.empty())
    return wrong;
  ErrorMessage parsed;
  GotoFieldReader reader(message);
  reader.readUnsigned("ref", parsed.ref);
  reader.readText("reason", parsed.reason, true);
  if (reader.ok())
    error = parsed;
  return reader.error();
}

namespace
{
/// Decodes message as T into payload; "" or the error.
template <typename T>
std::string decodeAs(const GotoMessage& message, GotoPayload& payload)
{
  T typed;
  const std::string error = fromMessage(message, typed);
  if (error.empty())
    payload = typed;
  return error;
}

}  // namespace

std::string decodeFromVehicle(const GotoMessage& message, GotoPayload& payload)
{
  if (message.type == "ARRIVED")
    return decodeAs<ArrivedReport>(message, payload);
  if (message.type == "LIFTED")
    return decodeAs<LiftedReport>(message, payload);
  if (message.type == "POSE")
    return decodeAs<PoseReport>(message, payload);
  if (message.type == "FAULT")
    return decodeAs<FaultReport>(message, payload);
  return "unknown message type " + quote(message.type) + " from a vehicle";
}

std::string decodeFromScheduler(const GotoMessage& message, GotoPayload& payload)
{
  if (message.type == "GOTO")
    return decodeAs<MoveCommand>(message, payload);
  if (message.type == "LIFT")
    return decodeAs<LiftCommand>(message, payload);
  return "unknown message type " + quote(message.type) + " from the scheduler";
}

}  // namespace goto_protocol
