/// libFuzzer harness of the scheduler side of a GoTo session (goto_protocol/README.md).
/// Input: lines; the first byte of each is a command, the rest its bytes:
///   byte % 8 = 0..2 receive the rest and a '\n', 3 a HELLO proven with the vehicle's key (agv_1 or
///   agv_2 by the rest's length; resuming its session if the rest starts with an odd byte), 4 receive
///   the rest without '\n' (a partial line), 5 tick, 6 the scheduler sends a GOTO, 7 the connection
///   drops and a new one opens (each with its own nonce);
///   (byte / 8) % 4 picks the time step taken first: 0, 0.2, 1 or 4 s (' ' is "receive, now").
/// The session must never crash or throw, and everything it writes must be a valid line.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>

#include "goto_protocol/auth.h"
#include "goto_protocol/session.h"

namespace ts = goto_protocol;

namespace
{
struct Harness
{
  ts::GotoSessionConfig config;
  std::map<std::string, ts::GotoStream> streams;   // what outlives connections, as the server keeps it
  std::map<std::string, std::uint64_t> last_data;  // highest data seq handed over, per vehicle
  std::unique_ptr<ts::GotoSession> session;
  double now = 0.0;
  ts::GotoKey fleet_key{};  // all zero bytes but one: any fixed key will do
  std::string nonce;
  int connections = 0;

  void connect()
  {
    if (session)
      session->close("fuzz: connection dropped");
    fleet_key[0] = 1;
    // Deterministic nonces (the fuzzer must replay an input exactly), one per connection.
    const std::string count = std::to_string(++connections);
    nonce = std::string(32 - count.size(), '0') + count;
    // A small unacknowledged window so that the limit is reached within a short input.
    session = std::make_unique<ts::GotoSession>(
      config, fleet_key, nonce,
      [this](const ts::HelloMessage& hello, std::string& refusal) -> ts::GotoStream*
      {
        if (hello.vehicle != "agv_1" && hello.vehicle != "agv_2")
        {
          refusal = "unknown vehicle " + hello.vehicle;
          return nullptr;
        }
        return &streams.try_emplace(hello.vehicle, 8, config.max_line_bytes, "f").first->second;
      },
      now);
  }

  /// Every line written must parse, within the limit, with a seq that fits its type.
  void checkOutput()
  {
    const std::string output = session->takeOutput();
    std::size_t pos = 0;
    while (pos < output.size())
    {
      const std::size_t end = output.find('\n', pos);
      if (end == std::string::npos)
        std::abort();  // an unterminated line
      const ts::ParseResult parsed = ts::parseLine(output.substr(pos, end - pos + 1), config.max_line_bytes);
      if (!parsed.ok || !ts::checkSeq(parsed.message).empty())
        std::abort();
      pos = end + 1;
    }
  }

  void checkEvents()
  {
    for (const ts::GotoEvent& event : session->takeEvents())
    {
      const std::string& vehicle = session->vehicle();
      if (event.kind == ts::GotoEvent::Kind::Established && !event.resumed)
        last_data[vehicle] = 0;  // a fresh session numbers from 1 again
      if (event.kind != ts::GotoEvent::Kind::Data)
        continue;
      // Data is handed over once, in order: never a duplicate, never before a HELLO named the vehicle.
      if (vehicle.empty() || event.seq <= last_data[vehicle])
        std::abort();
      last_data[vehicle] = event.seq;
      if (event.seq % 3 == 0)
        session->reject(event.seq, "fuzz: refused by the owner");
    }
  }

  /// What a vehicle with its key would answer to this connection's CHALLENGE.
  std::string provenHello(const std::string& rest) const
  {
    ts::HelloMessage hello;
    hello.vehicle = rest.size() % 2 == 0 ? "agv_1" : "agv_2";
    hello.resume = !rest.empty() && (static_cast<unsigned char>(rest[0]) & 1) != 0;
    if (hello.resume)
    {
      const auto it = streams.find(hello.vehicle);
      hello.session = it != streams.end() && !it->second.sessionId().empty() ? it->second.sessionId() : "f-1";
      hello.last_seq = rest.size();
    }
    ts::GotoMessage message = ts::toMessage(hello);
    const std::string* session_id = message.find("session");
    const std::string* last_seq = message.find("last_seq");
    message.set("proof",
                ts::helloProof(ts::deriveVehicleKey(fleet_key, hello.vehicle), nonce, hello.vehicle,
                               session_id != nullptr ? *session_id : "", last_seq != nullptr ? *last_seq : ""));
    return ts::encode(message);
  }

  void command(const std::string& line)
  {
    static const double kSteps[4] = {0.0, 0.2, 1.0, 4.0};
    const auto c = static_cast<unsigned char>(line[0]);
    now += kSteps[(c / 8) % 4];
    const std::string rest = line.substr(1);
    switch (c % 8)
    {
      case 3:
        session->receive(provenHello(rest), now);
        break;
      case 4:
        session->receive(rest, now);
        break;
      case 5:
        session->tick(now);
        break;
      case 6:
      {
        ts::MoveCommand move;
        move.node = static_cast<ts::GotoNodeId>(rest.size());
        move.path = {{0.0, 0.0}, {1.0, static_cast<double>(rest.size())}};
        move.x = 1.0;
        move.y = static_cast<double>(rest.size());
        std::string error;
        (void)session->send(ts::toMessage(move), now, &error);
        break;
      }
      case 7:
        connect();
        break;
      default:
        session->receive(rest + "\n", now);
    }
    checkEvents();
    checkOutput();
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string input(reinterpret_cast<const char*>(data), size);
  Harness harness;
  harness.connect();
  std::size_t pos = 0;
  while (pos < input.size())
  {
    const std::size_t end = std::min(input.find('\n', pos), input.size());
    if (end > pos)
      harness.command(input.substr(pos, end - pos));
    pos = end + 1;
  }
  harness.session->close("fuzz: end of input");
  harness.checkOutput();
  return 0;
}
