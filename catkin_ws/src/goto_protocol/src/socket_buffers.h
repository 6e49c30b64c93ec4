#pragma once
/// What both ends of a GoTo connection keep beside their socket, and how both run Asio's handlers: private to
/// server.cpp and client.cpp.
#include <array>
#include <boost/asio/io_context.hpp>
#include <cstddef>
#include <string>

namespace goto_protocol
{
/// A connection's read buffer and its output: queued, then handed to one async_write at a time.
struct SocketBuffers
{
  static constexpr std::size_t kReadBytes = 8192;

  std::array<char, kReadBytes> read_buffer{};
  std::string pending;  ///< queued output, not yet handed to the socket
  std::string writing;  ///< output handed to async_write
  bool write_in_flight = false;

  /// Output not yet written: what the line limit of a peer that does not read is counted on.
  std::size_t unwrittenBytes() const { return pending.size() + writing.size(); }
  /// Moves the queued output to `writing` for the next async_write and marks it in flight; false (and nothing
  /// changes) while a write is in flight or when nothing is queued.
  bool beginWrite()
  {
    if (write_in_flight || pending.empty())
      return false;
    writing.swap(pending);
    pending.clear();
    write_in_flight = true;
    return true;
  }
};

/// Runs the handlers that are ready, at most a bounded number: a peer that floods must not keep poll() from
/// returning.
inline void runReadyHandlers(boost::asio::io_context& io)
{
  constexpr int kMaxHandlersPerPoll = 1000;
  if (io.stopped())
    io.restart();
  for (int i = 0; i < kMaxHandlersPerPoll && io.poll_one() > 0; ++i)
  {
  }
}

}  // namespace goto_protocol
