#pragma once
/// Parameters of task_scheduler, with their defaults (config/default.yaml mirrors them).
#include <string>

namespace task_scheduler
{
struct SchedulerParams
{
  std::string supervisor = "modified_banker";  ///< safety test: banker, modified_banker or lookahead
  int k_routes = 5;                            ///< alternative routes tried (k shortest), >= 1
  std::string address = "127.0.0.1";           ///< GoTo server address (loopback by default)
  int port = 7373;                             ///< GoTo server TCP port, 1..65535; 0: a free one (~bound_port)
  double heartbeat_timeout_s = 3.0;            ///< a vehicle silent this long is treated as stopped
  int max_line_bytes = 4096;                   ///< longest GoTo message accepted

  /// Empty if valid, else "field: what is wrong".
  std::string validate() const;
};

}  // namespace task_scheduler
