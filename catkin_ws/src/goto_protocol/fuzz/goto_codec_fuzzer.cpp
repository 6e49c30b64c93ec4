/// libFuzzer harness of the GoTo codec: every '\n'-separated line of the input is parsed; what
/// parses must re-encode to a line that parses to the same message, and what decodes to a typed
/// message must encode to one its receiver accepts. The codec promises never to throw, so any
/// exception, sanitizer report or broken round trip is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "goto_protocol/message.h"

namespace ts = goto_protocol;

namespace
{
bool sameMessage(const ts::GotoMessage& a, const ts::GotoMessage& b)
{
  return a.seq == b.seq && a.type == b.type && a.fields == b.fields;
}

/// typed came from a message: its own message must encode, parse and decode again.
template <typename T>
void checkTyped(const T& typed, std::uint64_t seq)
{
  ts::GotoMessage message = ts::toMessage(typed);
  message.seq = seq;
  // Numbers are re-formatted (and can grow: 1e300 has 301 digits), so the line limit is not checked.
  const ts::ParseResult again = ts::parseLine(ts::encode(message), static_cast<std::size_t>(-1));
  T decoded;
  if (!again.ok || !ts::fromMessage(again.message, decoded).empty())
    std::abort();
}

template <typename T>
void tryLink(const ts::GotoMessage& message)
{
  T typed;
  if (ts::fromMessage(message, typed).empty())
    checkTyped(typed, message.seq);
}

void checkLine(const std::string& line)
{
  const ts::ParseResult parsed = ts::parseLine(line);
  if (!parsed.ok)
    return;
  if (!ts::checkMessage(parsed.message).empty())
    std::abort();  // parseLine accepted what checkMessage says would not encode to a valid line
  const std::string encoded = ts::encode(parsed.message);
  const ts::ParseResult again = ts::parseLine(encoded);
  if (!again.ok || !sameMessage(parsed.message, again.message))
    std::abort();
  (void)ts::checkSeq(parsed.message);

  tryLink<ts::HelloMessage>(parsed.message);
  tryLink<ts::WelcomeMessage>(parsed.message);
  tryLink<ts::RefusedMessage>(parsed.message);
  tryLink<ts::AckMessage>(parsed.message);
  tryLink<ts::ErrorMessage>(parsed.message);
  ts::GotoPayload payload;
  const auto visit = [&](const auto& typed) { checkTyped(typed, parsed.message.seq); };
  if (ts::decodeFromVehicle(parsed.message, payload).empty())
    std::visit(visit, payload);
  if (ts::decodeFromScheduler(parsed.message, payload).empty())
    std::visit(visit, payload);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::size_t pos = 0;
  while (pos <= input.size())
  {
    const std::size_t end = std::min(input.find('\n', pos), input.size());
    checkLine(input.substr(pos, end - pos));
    pos = end + 1;
  }
  return 0;
}
