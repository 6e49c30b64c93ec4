#include "map_processing/well_formed.h"

#include <algorithm>
#include <deque>
#include <limits>
#include <stdexcept>

namespace map_processing
{
WellFormedness checkWellFormed(const EndpointGraph& graph)
{
  const std::size_t n = graph.next.size();
  for (const std::vector<std::size_t>& next : graph.next)
    for (std::size_t v : next)
      if (v >= n)
        throw std::invalid_argument("checkWellFormed: a move leads to vertex " + std::to_string(v) + " of " +
                                    std::to_string(n));
  std::vector<std::vector<std::size_t>> hosted(n);  // per vertex, the endpoints on it
  for (std::size_t e = 0; e < graph.endpoint_vertex.size(); ++e)
  {
    if (graph.endpoint_vertex[e] >= n)
      throw std::invalid_argument("checkWellFormed: endpoint " + std::to_string(e) + " is on vertex " +
                                  std::to_string(graph.endpoint_vertex[e]) + " of " + std::to_string(n));
    hosted[graph.endpoint_vertex[e]].push_back(e);
  }

  WellFormedness result;
  constexpr std::size_t kFar = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> passed(n), pred(n);
  for (std::size_t from = 0; from < graph.endpoint_vertex.size(); ++from)
  {
    // 0-1 search: entering a vertex with endpoints costs one, so passed[v] counts the endpoint vertices
    // on the cheapest way to v, v included.
    const std::size_t source = graph.endpoint_vertex[from];
    std::fill(passed.begin(), passed.end(), kFar);
    std::fill(pred.begin(), pred.end(), kFar);
    std::deque<std::size_t> open{source};
    passed[source] = 0;
    while (!open.empty())
    {
      const std::size_t u = open.front();
      open.pop_front();
      for (std::size_t v : graph.next[u])
      {
        const std::size_t cost = hosted[v].empty() ? 0 : 1;
        if (passed[u] + cost >= passed[v])
          continue;
        passed[v] = passed[u] + cost;
        pred[v] = u;
        if (cost == 0)
          open.push_front(v);
        else
          open.push_back(v);
      }
    }
    for (std::size_t to = 0; to < graph.endpoint_vertex.size(); ++to)
    {
      if (to == from)
        continue;
      const std::size_t target = graph.endpoint_vertex[to];
      WellFormedBreak broken{from, to, {}};
      // Endpoints sharing a vertex with either end are in the way whatever the route.
      for (std::size_t vertex : {source, target})
        for (std::size_t e : hosted[vertex])
          if (e != from && e != to)
            broken.through.push_back(e);
      if (target != source && passed[target] == kFar)
      {
        broken.through.clear();
        result.breaks.push_back(broken);
        continue;
      }
      if (target != source)
        for (std::size_t v = pred[target]; v != source && v != kFar; v = pred[v])
          broken.through.insert(broken.through.end(), hosted[v].begin(), hosted[v].end());
      if (broken.through.empty())
        continue;
      std::sort(broken.through.begin(), broken.through.end());
      broken.through.erase(std::unique(broken.through.begin(), broken.through.end()), broken.through.end());
      result.offenders.insert(result.offenders.end(), broken.through.begin(), broken.through.end());
      result.breaks.push_back(std::move(broken));
    }
  }
  std::sort(result.offenders.begin(), result.offenders.end());
  result.offenders.erase(std::unique(result.offenders.begin(), result.offenders.end()), result.offenders.end());
  return result;
}

bool isEndpoint(const LaneNode& node)
{
  return node.kind == NodeKind::Loading || node.kind == NodeKind::Unloading || node.kind == NodeKind::Dock;
}

EndpointGraph endpointGraph(const LaneGraph& graph, std::vector<NodeId>* endpoint_nodes)
{
  EndpointGraph out;
  out.next.resize(graph.nodes().size());
  for (const LaneNode& node : graph.nodes())
  {
    for (ArcId arc : graph.outArcs(node.id))
      out.next[node.id].push_back(graph.otherEnd(arc, node.id));
    if (isEndpoint(node))
    {
      out.endpoint_vertex.push_back(node.id);
      if (endpoint_nodes)
        endpoint_nodes->push_back(node.id);
    }
  }
  return out;
}

WellFormedReport describe(const WellFormedness& result, const std::function<std::string(std::size_t)>& name,
                          std::size_t max_details)
{
  WellFormedReport report;
  if (result.wellFormed())
  {
    report.line = "well_formed=yes";
    return report;
  }
  const auto names = [&name](const std::vector<std::size_t>& endpoints)
  {
    std::string text;
    for (std::size_t k = 0; k < endpoints.size(); ++k)
      text += (k ? "," : "") + name(endpoints[k]);
    return text;
  };
  report.line = "well_formed=no offenders=" + (result.offenders.empty() ? "none" : names(result.offenders));
  for (std::size_t k = 0; k < result.breaks.size() && report.details.size() < max_details; ++k)
  {
    const WellFormedBreak& b = result.breaks[k];
    report.details.push_back(name(b.from) + " -> " + name(b.to) +
                             (b.through.empty() ? " is unreachable" : " passes " + names(b.through)));
  }
  if (result.breaks.size() > max_details)
    report.details.push_back("... " + std::to_string(result.breaks.size() - max_details) + " more pairs");
  return report;
}

WellFormedReport wellFormedReport(const LaneGraph& graph, std::size_t max_details)
{
  std::vector<NodeId> endpoints;
  const EndpointGraph endpoint_graph = endpointGraph(graph, &endpoints);
  return describe(
    checkWellFormed(endpoint_graph), [&](std::size_t e) { return graph.node(endpoints[e]).name; }, max_details);
}

}  // namespace map_processing
