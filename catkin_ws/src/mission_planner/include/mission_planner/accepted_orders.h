#pragma once
/// The truck orders a planner accepted while running, kept in a file so that a planner started again mid-run (it
/// restarts from the order files) plans them too, numbered as before. One record per order, appended and flushed
/// as it is accepted: "order <source bytes> <xml bytes> <accepted s>\n", the source, the XML, "\n". Any text fits.
/// (A record without the time, as the first planners wrote them, reads with accepted_s 0.)
#include <string>
#include <vector>

namespace mission_planner
{
struct SubmittedOrder
{
  std::string source;       ///< names the order in errors: a file name, or who sent it
  std::string xml;          ///< an order file's text
  double accepted_s = 0.0;  ///< when the planner accepted it (its truck's announcement, for the order's latency)
};

/// Appends one record to path (created if missing). @throws std::runtime_error naming the file.
void appendAcceptedOrder(const std::string& path, const SubmittedOrder& order);

/// Every complete record of path, in order; none if the file does not exist. A last record cut short (the planner
/// died while writing it) is left out and said in *warning; anything else that is not a record is an error.
/// @throws std::runtime_error "path: what is wrong at byte N".
std::vector<SubmittedOrder> readAcceptedOrders(const std::string& path, std::string* warning);

}  // namespace mission_planner
