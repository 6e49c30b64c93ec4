#include "task_scheduler/conflict_zones.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "map_processing/well_formed.h"
#include "task_scheduler/footprint_shapes.h"

namespace task_scheduler
{
namespace
{
using map_processing::ArcId;
using map_processing::kNoNode;
using map_processing::LaneArc;
using map_processing::LaneGraph;
using map_processing::NodeId;
using map_processing::Point2;

/// A resource while the layout is worked out: a node group (its root node) or graph.nodes().size() + arc id.
using Key = std::uint32_t;
constexpr Key kNoKey = std::numeric_limits<Key>::max();
constexpr ArcId kNoArc = std::numeric_limits<ArcId>::max();
constexpr double kChunk = 0.05;  ///< m: resolution of the holds
constexpr int kMaxRounds = 2000;

/// A few resource keys.
struct Keys
{
  std::array<Key, 4> keys{};
  std::uint8_t size = 0;

  void add(Key k)
  {
    if (k == kNoKey || has(k))
      return;
    if (size == keys.size())
      throw std::logic_error("conflict zones: more than four resources in one place");
    keys[size++] = k;
  }
  bool has(Key k) const { return std::find(keys.begin(), keys.begin() + size, k) != keys.begin() + size; }
  bool meets(const Keys& other) const
  {
    for (std::uint8_t i = 0; i < size; ++i)
      if (other.has(keys[i]))
        return true;
    return false;
  }
  /// Whether every key is in other (and there is one).
  bool within(const Keys& other) const
  {
    if (size == 0)
      return false;
    for (std::uint8_t i = 0; i < size; ++i)
      if (!other.has(keys[i]))
        return false;
    return true;
  }
};

enum class Kind : std::uint8_t
{
  Rest,      ///< standing at a node
  Turn,      ///< turning at a node and leaving by an arc (the arc's first stretch is a Stretch piece)
  TurnBack,  ///< turning at a through node to leave by the arc it came by: may be forbidden
  Stretch,   ///< on an arc within its hold of one end
  Middle,    ///< on an arc between its holds
  Inner,     ///< on an arc inside a cluster
  Spur       ///< on an endpoint's spur that belongs to the endpoint
};

/// Somewhere a vehicle may be, with what it holds there.
struct Piece
{
  Kind kind = Kind::Rest;
  NodeId node = kNoNode;  ///< Rest, Turn, TurnBack: the node; Stretch: its end; Spur: the endpoint
  ArcId arc = kNoArc;     ///< Turn: the arc it leaves by; travel pieces: the arc
  Keys held;              ///< resources held meanwhile (never more than are)
  Keys branch;            ///< a leaf branch it leaves or enters: not checked against pieces within it
  Keys next;              ///< Middle: the resources it asks for next (its ends)
  Key owner = kNoKey;     ///< the node resource that merges on a conflict (none for Middle)
  /// Whether a vehicle may stand here for long, waiting: at a node, or queued between an arc's holds.
  bool standing() const { return kind == Kind::Rest || kind == Kind::Middle; }
  /// Whether it drives here (and its bumper stops it short of whatever stands close ahead).
  bool moving() const { return kind >= Kind::Stretch; }
};

/// One shape of a piece.
struct Element
{
  Shape coarse;             ///< the shape, or a bound of it if fine is not empty
  std::vector<Shape> fine;  ///< the shapes a coarse bound stands for
  std::uint32_t piece = 0;
  bool vertex = false;  ///< travel pieces: a turn at a bend of the arc, at s_lo
  /// Travel pieces: the shape stretched at both ends by the bumper's reach beyond the clearance.
  Shape bumper;
  double s_lo = 0.0, s_hi = 0.0;  ///< travel pieces: the stretch covered, arc length from arc.from
  Point2 a, b;                    ///< travel pieces: its ends
  Bounds box{};
};

std::string metres(double value)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << value;
  return out.str();
}

class Solver
{
public:
  Solver(const LaneGraph& graph, const ArcSpacing& spacing, const ResourcePartition* fixed)
    : graph_(graph), spacing_(spacing), n_(static_cast<Key>(graph.nodes().size()))
  {
    const std::size_t nodes = graph.nodes().size(), arcs = graph.arcs().size();
    parent_.resize(nodes);
    size_.assign(nodes, 1);
    for (NodeId n = 0; n < nodes; ++n)
      parent_[n] = n;
    incident_.resize(nodes);
    for (const LaneArc& arc : graph.arcs())
    {
      if (arc.from == arc.to)
        continue;
      incident_[arc.from].push_back(arc.id);
      incident_[arc.to].push_back(arc.id);
    }
    spur_.assign(arcs, 0);
    hold_[0].assign(arcs, 0.0);
    hold_[1].assign(arcs, 0.0);
    turn_back_.assign(nodes, 1);
    if (fixed)
    {
      if (fixed->group.size() != nodes || fixed->arc_owner.size() != arcs)
        throw std::invalid_argument("layoutZones: the partition does not fit the graph");
      fixed_ = true;
      for (NodeId n = 0; n < nodes; ++n)
      {
        if (fixed->group[n] >= nodes)
          throw std::invalid_argument("layoutZones: partition group " + std::to_string(fixed->group[n]) +
                                      " is no node");
        unite(n, fixed->group[n]);
      }
      owner_ = fixed->arc_owner;
      for (const LaneArc& arc : graph.arcs())
        if (owner_[arc.id] != kNoNode && owner_[arc.id] != arc.from && owner_[arc.id] != arc.to)
          throw std::invalid_argument("layoutZones: arc " + std::to_string(arc.id) + " is owned by a node not its end");
    }
  }

  ZoneLayout run()
  {
    for (int round = 0; round < kMaxRounds; ++round)
    {
      if (resolveShortArcs())
        continue;
      buildPieces();
      if (!resolveConflicts())
        return layout();
    }
    throw std::logic_error("conflict zones: no layout after " + std::to_string(kMaxRounds) + " rounds");
  }

private:
  enum class Mode : std::uint8_t
  {
    Own,
    Inside,
    Spur
  };

  NodeId find(NodeId n)
  {
    while (parent_[n] != n)
    {
      parent_[n] = parent_[parent_[n]];
      n = parent_[n];
    }
    return n;
  }
  void unite(NodeId a, NodeId b)
  {
    a = find(a);
    b = find(b);
    if (a == b)
      return;
    if (a > b)
      std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }

  /// The node of degree one at an end of the arc, if it has exactly one (its spur).
  NodeId leafOf(const LaneArc& arc) const
  {
    const bool from = incident_[arc.from].size() == 1, to = incident_[arc.to].size() == 1;
    if (from == to)
      return kNoNode;
    return from ? arc.from : arc.to;
  }
  Mode mode(const LaneArc& arc)
  {
    if (fixed_)
      return owner_[arc.id] == kNoNode ? Mode::Own : find(arc.from) == find(arc.to) ? Mode::Inside : Mode::Spur;
    if (find(arc.from) == find(arc.to))
      return Mode::Inside;
    return spur_[arc.id] ? Mode::Spur : Mode::Own;
  }
  NodeId spurEnd(const LaneArc& arc) const { return fixed_ ? owner_[arc.id] : leafOf(arc); }
  Key arcKey(ArcId a) const { return n_ + a; }
  Key resourceOf(const LaneArc& arc)
  {
    switch (mode(arc))
    {
      case Mode::Own:
        return arcKey(arc.id);
      case Mode::Inside:
        return find(arc.from);
      case Mode::Spur:
        break;
    }
    return find(spurEnd(arc));
  }
  /// The leaf branch an arc leads into: the arc and the leaf, while the leaf is a resource of its own.
  Keys branchOf(const LaneArc& arc)
  {
    Keys keys;
    const NodeId leaf = leafOf(arc);
    if (leaf == kNoNode || size_[find(leaf)] != 1 || mode(arc) == Mode::Inside)
      return keys;
    keys.add(resourceOf(arc));
    keys.add(find(leaf));
    return keys;
  }

  /// Direction of the arc's first segment leaving node n.
  double headingAt(const LaneArc& arc, NodeId n) const
  {
    const auto& p = arc.points;
    if (arc.from == n)
    {
      for (std::size_t k = 1; k < p.size(); ++k)
        if (map_processing::distance(p[k], p[0]) > 1e-9)
          return headingOf(p[k] - p[0]);
    }
    else
      for (std::size_t k = p.size() - 1; k-- > 0;)
        if (map_processing::distance(p[k], p.back()) > 1e-9)
          return headingOf(p[k] - p.back());
    return 0.0;
  }

  std::uint32_t addPiece(const Piece& piece)
  {
    pieces_.push_back(piece);
    piece_elements_.emplace_back();
    return static_cast<std::uint32_t>(pieces_.size() - 1);
  }
  void addElement(Element e)
  {
    e.box = bounds(e.coarse);
    piece_elements_[e.piece].push_back(static_cast<std::uint32_t>(elements_.size()));
    elements_.push_back(std::move(e));
  }
  /// A turn as an element: the disk of the half-diagonal bounding the sampled footprints.
  void addTurn(std::uint32_t piece, Point2 at, double from, double to, const Element& base = Element())
  {
    std::vector<Shape> shapes = turnShapes(at, from, to, spacing_.vehicle_length, spacing_.vehicle_width);
    Element e = base;
    e.piece = piece;
    e.coarse = {at, {1.0, 0.0}, 0.0, 0.0, 0.5 * std::hypot(spacing_.vehicle_length, spacing_.vehicle_width)};
    if (shapes.size() > 1)
      e.fine = std::move(shapes);
    addElement(std::move(e));
  }

  void buildNodePieces(NodeId n)
  {
    const map_processing::LaneNode& node = graph_.node(n);
    const Key here = find(n);
    const bool free_turns = map_processing::isEndpoint(node) || incident_[n].size() <= 1;
    // Headings it may stand at: along every arc it may arrive by, and a dock's as the vehicle is put there.
    struct Arrival
    {
      double heading;  ///< travel direction on arrival
      ArcId arc;       ///< kNoArc for the initial heading
    };
    std::vector<Arrival> arrivals;
    for (ArcId a : incident_[n])
    {
      const LaneArc& arc = graph_.arc(a);
      if (!arc.oneway || arc.to == n)
        arrivals.push_back({headingAt(arc, n) + M_PI, a});
    }
    if (node.kind == map_processing::NodeKind::Dock || incident_[n].empty())
    {
      double initial = 0.0;
      if (!graph_.outArcs(n).empty())
        initial = headingOf(graph_.node(graph_.otherEnd(graph_.outArcs(n).front(), n)).position - node.position);
      arrivals.push_back({initial, kNoArc});
    }
    for (const Arrival& arrival : arrivals)
    {
      Piece rest;
      rest.kind = Kind::Rest;
      rest.node = n;
      rest.held.add(here);
      rest.owner = here;
      if (arrival.arc != kNoArc)
        rest.branch = branchOf(graph_.arc(arrival.arc));
      Element e;
      e.piece = addPiece(rest);
      e.coarse = footprintAt(node.position, arrival.heading, spacing_.vehicle_length, spacing_.vehicle_width);
      addElement(std::move(e));
    }
    for (ArcId b : graph_.outArcs(n))
    {
      const LaneArc& out = graph_.arc(b);
      Keys held;
      held.add(here);
      switch (mode(out))
      {
        case Mode::Own:
          held.add(arcKey(b));
          break;
        case Mode::Inside:
          break;
        case Mode::Spur:
          held.add(find(spurEnd(out)));
          held.add(find(graph_.otherEnd(b, n)));
          break;
      }
      const double leave = headingAt(out, n);
      for (const Arrival& arrival : arrivals)
      {
        Piece turn;
        turn.kind = arrival.arc == b && !free_turns ? Kind::TurnBack : Kind::Turn;
        if (turn.kind == Kind::TurnBack && !turn_back_[n])
          continue;
        turn.node = n;
        turn.arc = b;
        turn.held = held;
        turn.owner = here;
        if (arrival.arc != kNoArc)
          turn.branch = branchOf(graph_.arc(arrival.arc));
        const Keys into = branchOf(out);
        for (std::uint8_t k = 0; k < into.size; ++k)
          turn.branch.add(into.keys[k]);
        addTurn(addPiece(turn), node.position, arrival.heading, leave);
      }
    }
  }

  Point2 pointAt(const LaneArc& arc, double s) const
  {
    double walked = 0.0;
    for (std::size_t k = 1; k < arc.points.size(); ++k)
    {
      const double seg = map_processing::distance(arc.points[k - 1], arc.points[k]);
      if (s <= walked + seg || k + 1 == arc.points.size())
      {
        const double t = seg > 0.0 ? std::clamp((s - walked) / seg, 0.0, 1.0) : 0.0;
        return arc.points[k - 1] + t * (arc.points[k] - arc.points[k - 1]);
      }
      walked += seg;
    }
    return arc.points.front();
  }

  Shape withBumper(Shape travel) const
  {
    travel.half_length += std::max(0.0, spacing_.gap - spacing_.clearance);
    return travel;
  }

  /// The elements of travel along arc between arc lengths s0 and s1 (from arc.from).
  void addTravel(std::uint32_t piece, const LaneArc& arc, double s0, double s1)
  {
    double walked = 0.0;
    for (std::size_t k = 1; k < arc.points.size(); ++k)
    {
      const Point2 p = arc.points[k - 1], q = arc.points[k];
      const double seg = map_processing::distance(p, q);
      const double lo = std::max(s0, walked), hi = std::min(s1, walked + seg);
      if (hi > lo + 1e-9 && seg > 1e-12)
      {
        Element e;
        e.piece = piece;
        e.s_lo = lo;
        e.s_hi = hi;
        e.a = p + ((lo - walked) / seg) * (q - p);
        e.b = p + ((hi - walked) / seg) * (q - p);
        e.coarse = travelShape(e.a, e.b, spacing_.vehicle_length, spacing_.vehicle_width);
        e.bumper = withBumper(e.coarse);
        addElement(std::move(e));
      }
      walked += seg;
      // The bend at the segment's end, where the vehicle turns in place.
      if (k + 1 < arc.points.size() && walked >= s0 - 1e-9 && walked <= s1 + 1e-9)
      {
        const double in = headingOf(q - p), out = headingOf(arc.points[k + 1] - q);
        if (std::fabs(angleBetween(in, out)) > 1e-6)
        {
          Element e;
          e.vertex = true;
          e.s_lo = e.s_hi = walked;
          e.a = e.b = q;
          e.bumper = {q, {1.0, 0.0}, 0.0, 0.0, 0.0};
          addTurn(piece, q, in, out, e);
        }
      }
    }
  }

  void buildArcPieces(const LaneArc& arc)
  {
    Piece piece;
    piece.arc = arc.id;
    piece.branch = branchOf(arc);
    const double length = arc.length;
    switch (mode(arc))
    {
      case Mode::Own:
      {
        const double h0 = std::min(hold_[0][arc.id], length), h1 = std::min(hold_[1][arc.id], length);
        for (int end = 0; end < 2; ++end)
        {
          const NodeId node = end == 0 ? arc.from : arc.to;
          Piece stretch = piece;
          stretch.kind = Kind::Stretch;
          stretch.node = node;
          stretch.held.add(find(node));
          stretch.held.add(arcKey(arc.id));
          stretch.owner = find(node);
          if (end == 0)
            addTravel(addPiece(stretch), arc, 0.0, h0);
          else
            addTravel(addPiece(stretch), arc, length - h1, length);
        }
        if (h0 < length - h1)
        {
          Piece middle = piece;
          middle.kind = Kind::Middle;
          middle.held.add(arcKey(arc.id));
          middle.next.add(find(arc.from));
          middle.next.add(find(arc.to));
          addTravel(addPiece(middle), arc, h0, length - h1);
        }
        break;
      }
      case Mode::Inside:
        piece.kind = Kind::Inner;
        piece.held.add(find(arc.from));
        piece.owner = find(arc.from);
        addTravel(addPiece(piece), arc, 0.0, length);
        break;
      case Mode::Spur:
      {
        const NodeId leaf = spurEnd(arc);
        piece.kind = Kind::Spur;
        piece.node = leaf;
        piece.held.add(find(leaf));
        piece.held.add(find(leaf == arc.from ? arc.to : arc.from));
        piece.owner = find(leaf);
        addTravel(addPiece(piece), arc, 0.0, length);
        break;
      }
    }
  }

  void buildPieces()
  {
    pieces_.clear();
    piece_elements_.clear();
    elements_.clear();
    for (NodeId n = 0; n < graph_.nodes().size(); ++n)
      buildNodePieces(n);
    for (const LaneArc& arc : graph_.arcs())
      if (arc.from != arc.to)
        buildArcPieces(arc);
  }

  /// Distance between two elements, exact below c.
  double distance(const Element& x, const Element& y, double c) const
  {
    double d = shapeDistance(x.coarse, y.coarse);
    if (d >= c || (x.fine.empty() && y.fine.empty()))
      return d;
    const std::vector<Shape> one_x{x.coarse}, one_y{y.coarse};
    const std::vector<Shape>& xs = x.fine.empty() ? one_x : x.fine;
    const std::vector<Shape>& ys = y.fine.empty() ? one_y : y.fine;
    d = std::numeric_limits<double>::infinity();
    for (const Shape& s : xs)
    {
      if (shapeDistance(s, y.coarse) >= c)
        continue;
      for (const Shape& t : ys)
      {
        d = std::min(d, shapeDistance(s, t));
        if (d < c)
          return d;
      }
    }
    return std::isfinite(d) ? d : c;
  }

  /// How close two elements of pieces that must be kept apart come, counting a driving vehicle's bumper against
  /// one that stands (the simulators stop a vehicle short of one standing close ahead in its direction, and that
  /// must not hold up one waiting for it). Not against what it holds or asks for next: those it waits for anyway.
  /// Where either drives, less the tracking allowance: every caller holds the result to the clearance alone.
  double pairDistance(const Element& x, const Element& y) const
  {
    const double allowance = pieces_[x.piece].moving() || pieces_[y.piece].moving() ? spacing_.tracking : 0.0;
    const double c = spacing_.clearance + allowance;
    double d = distance(x, y, c);
    for (const auto& [mover, still] : {std::pair{&x, &y}, std::pair{&y, &x}})
    {
      if (d < c)
        break;
      const Piece& m = pieces_[mover->piece];
      const Piece& s = pieces_[still->piece];
      if (!m.moving() || mover->vertex || !s.standing() || s.held.meets(m.next))
        continue;
      Element reach = *mover;
      reach.coarse = mover->bumper;
      d = std::min(d, distance(reach, *still, c));
    }
    return d - allowance;
  }

  /// Whether two pieces must be kept apart at all.
  bool mustCheck(const Piece& p, const Piece& q) const
  {
    return !p.held.meets(q.held) && !q.held.within(p.branch) && !p.held.within(q.branch);
  }

  /// Every pair of elements of pieces that must be kept apart and are closer than the clearance.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> conflicts()
  {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> found;
    if (elements_.empty())
      return found;
    const double c = spacing_.clearance;
    Bounds all = elements_.front().box;
    for (const Element& e : elements_)
    {
      all.min_x = std::min(all.min_x, e.box.min_x);
      all.min_y = std::min(all.min_y, e.box.min_y);
      all.max_x = std::max(all.max_x, e.box.max_x);
      all.max_y = std::max(all.max_y, e.box.max_y);
    }
    // A uniform grid of cells a metre wide, each listing the elements whose bounds reach into it.
    // Coarser on very large maps, to bound the grid's size.
    const double cell_size = std::max(1.0, std::sqrt((all.max_x - all.min_x) * (all.max_y - all.min_y) / 4e6));
    const auto col = [&](double x) { return static_cast<long>(std::floor((x - all.min_x) / cell_size)); };
    const auto row = [&](double y) { return static_cast<long>(std::floor((y - all.min_y) / cell_size)); };
    const long cols = col(all.max_x + c) + 1, rows = row(all.max_y + c) + 1;
    std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(cols * rows));
    std::vector<std::uint32_t> stamp(elements_.size(), std::numeric_limits<std::uint32_t>::max());
    for (std::uint32_t i = 0; i < elements_.size(); ++i)
    {
      const Element& x = elements_[i];
      const long c0 = col(x.box.min_x), c1 = col(x.box.max_x + c), r0 = row(x.box.min_y), r1 = row(x.box.max_y + c);
      for (long r = r0; r <= r1; ++r)
        for (long k = c0; k <= c1; ++k)
        {
          std::vector<std::uint32_t>& cell = cells[static_cast<std::size_t>(r * cols + k)];
          for (std::uint32_t j : cell)
          {
            if (stamp[j] == i)
              continue;
            stamp[j] = i;
            const Element& y = elements_[j];
            if (x.piece == y.piece || !mustCheck(pieces_[x.piece], pieces_[y.piece]))
              continue;
            if (x.box.min_x > y.box.max_x + c || y.box.min_x > x.box.max_x + c || x.box.min_y > y.box.max_y + c ||
                y.box.min_y > x.box.max_y + c)
              continue;
            if (pairDistance(x, y) < c)
              found.emplace_back(j, i);
          }
          cell.push_back(i);
        }
    }
    return found;
  }

  /// Grows the holds of a middle element's arc until none of it comes closer to `other` than the clearance:
  /// at the end `other` holds, else at the end nearer each conflicting stretch.
  void growHold(const Element& m, const Element& other)
  {
    const Piece& piece = pieces_[m.piece];
    const Piece& o = pieces_[other.piece];
    const LaneArc& arc = graph_.arc(piece.arc);
    // Whether driving the part of m between fractions t0 and t1 comes too close.
    const auto close = [&](double t0, double t1)
    {
      Element part;
      part.piece = m.piece;
      part.coarse =
        travelShape(m.a + t0 * (m.b - m.a), m.a + t1 * (m.b - m.a), spacing_.vehicle_length, spacing_.vehicle_width);
      part.bumper = withBumper(part.coarse);
      return pairDistance(part, other) < spacing_.clearance;
    };
    // The hold at an end that takes in the part of m too close to other: all of it when `all`, else (growing from
    // arc.to) up to the conflict nearest that end; a later round grows it on if the rest is still too close.
    const auto needAt = [&](int end, bool all)
    {
      if (m.vertex)
        return (end == 0 ? m.s_hi : arc.length - m.s_lo) + 1e-6;
      // The conflicting chunk farthest from the end, then its edge to the millimetre.
      const double span = m.s_hi - m.s_lo;
      const int chunks = std::max(1, static_cast<int>(std::ceil(span / kChunk - 1e-9)));
      int far = -1;
      for (int k = 0; k < chunks && (end == 0 || all || far < 0); ++k)
      {
        const int at = end == 0 ? k : chunks - 1 - k;
        if (close(static_cast<double>(at) / chunks, static_cast<double>(at + 1) / chunks))
          far = at;
      }
      if (far < 0)  // missed by rounding: all of it
        far = end == 0 ? chunks - 1 : 0;
      double lo = static_cast<double>(far) / chunks, hi = static_cast<double>(far + 1) / chunks;
      for (int i = 0; i < 6; ++i)
      {
        const double mid = 0.5 * (lo + hi);
        if (end == 0)
          (close(mid, hi) ? lo : hi) = mid;
        else
          (close(lo, mid) ? hi : lo) = mid;
      }
      return (end == 0 ? m.s_lo + hi * span : arc.length - (m.s_lo + lo * span)) + 1e-6;
    };
    // The end to grow: the one the other holds, or shares an arc with, else the nearer.
    const bool at_from = o.held.has(find(arc.from)), at_to = o.held.has(find(arc.to));
    int end = at_from ? 0 : 1;
    if (at_from == at_to)
    {
      const Point2 there = other.coarse.centre;
      end = map_processing::distance(there, graph_.node(arc.from).position) <=
                map_processing::distance(there, graph_.node(arc.to).position)
              ? 0
              : 1;
      if (o.arc != kNoArc && o.arc != arc.id)
      {
        const LaneArc& next = graph_.arc(o.arc);
        const bool shares_from = next.from == arc.from || next.to == arc.from;
        const bool shares_to = next.from == arc.to || next.to == arc.to;
        if (shares_from != shares_to)
          end = shares_from ? 0 : 1;
        else if (shares_from)
          // Parallel lanes (a wide aisle's two directions) meet at both ends, and a long straight piece's centre
          // says nothing about where: grow the end that needs less, the end they come together at. The other
          // lane grows the same end, and the two then share its node.
          end = needAt(0, true) <= needAt(1, true) ? 0 : 1;
      }
    }
    double& hold = hold_[end][arc.id];
    const double wanted = std::min(needAt(end, false), arc.length);
    if (wanted > hold + 1e-9)
    {
      hold = wanted;
      changed_ = true;
    }
  }

  void forbidTurnBack(NodeId n)
  {
    if (fixed_ || !turn_back_[n])
      return;
    turn_back_[n] = 0;
    changed_ = true;
  }

  /// An endpoint's spin or spur stretch against its own junction: let the spur belong to the endpoint, so that
  /// it turns and drives the spur holding the junction too.
  bool spurInstead(const Piece& p, const Piece& q)
  {
    if (fixed_ || (p.kind != Kind::Turn && p.kind != Kind::Stretch) || p.arc == kNoArc)
      return false;
    const LaneArc& arc = graph_.arc(p.arc);
    const NodeId leaf = leafOf(arc);
    if (leaf == kNoNode || p.node != leaf || mode(arc) != Mode::Own)
      return false;
    if (!q.held.has(find(graph_.otherEnd(arc.id, leaf))))
      return false;
    spur_[arc.id] = 1;
    changed_ = true;
    return true;
  }

  /// Resolves this round's conflicts: holds, turns and spurs first; merges only when nothing else changed.
  bool resolveConflicts()
  {
    changed_ = false;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> merges;
    for (const auto& [i, j] : conflicts())
    {
      const Element& x = elements_[i];
      const Element& y = elements_[j];
      const Piece& p = pieces_[x.piece];
      const Piece& q = pieces_[y.piece];
      if (p.kind == Kind::Middle || q.kind == Kind::Middle)
      {
        for (const auto& [m, other] : {std::pair{&x, &y}, std::pair{&y, &x}})
        {
          const Piece& mp = pieces_[m->piece];
          const Piece& op = pieces_[other->piece];
          if (mp.kind != Kind::Middle)
            continue;
          const LaneArc& arc = graph_.arc(mp.arc);
          if (op.kind == Kind::TurnBack && op.node != arc.from && op.node != arc.to)
            forbidTurnBack(op.node);
          else
            growHold(*m, *other);
        }
        continue;
      }
      if (fixed_)
        continue;  // only holds can change
      if (p.kind == Kind::TurnBack || q.kind == Kind::TurnBack)
      {
        if (p.kind == Kind::TurnBack)
          forbidTurnBack(p.node);
        if (q.kind == Kind::TurnBack)
          forbidTurnBack(q.node);
        continue;
      }
      if (spurInstead(p, q) || spurInstead(q, p))
        continue;
      merges.emplace_back(i, j);
    }
    if (changed_)
      return true;
    for (const auto& [i, j] : merges)
      merge(pieces_[elements_[i].piece], pieces_[elements_[j].piece], elements_[i].piece, elements_[j].piece);
    return changed_;
  }

  /// Arcs with no room between their holds: an endpoint's spur joins the endpoint, others their ends' cluster.
  bool resolveShortArcs()
  {
    if (fixed_)
      return false;
    bool changed = false;
    for (const LaneArc& arc : graph_.arcs())
    {
      if (arc.from == arc.to || mode(arc) != Mode::Own || hold_[0][arc.id] + hold_[1][arc.id] < arc.length - 1e-9)
        continue;
      changed = true;
      if (leafOf(arc) != kNoNode)
        spur_[arc.id] = 1;
      else
      {
        noteCramped(find(arc.from), find(arc.to), arc.from, arc.to, hold_[0][arc.id] + hold_[1][arc.id] - arc.length,
                    nullptr);
        unite(arc.from, arc.to);
      }
    }
    return changed;
  }

  void merge(const Piece& p, const Piece& q, std::uint32_t pi, std::uint32_t qi)
  {
    if (p.owner == kNoKey || q.owner == kNoKey)
      return;
    const NodeId a = find(static_cast<NodeId>(p.owner)), b = find(static_cast<NodeId>(q.owner));
    if (a == b)
      return;
    const NodeId at_p = p.node != kNoNode ? p.node : a, at_q = q.node != kNoNode ? q.node : b;
    const std::pair<std::uint32_t, std::uint32_t> pair{pi, qi};
    noteCramped(a, b, at_p, at_q, -1.0, &pair);
    unite(a, b);
    changed_ = true;
  }

  /// The endpoints of groups a and b that are about to share a resource with something else: a note each.
  void noteCramped(NodeId a, NodeId b, NodeId at_a, NodeId at_b, double missing,
                   const std::pair<std::uint32_t, std::uint32_t>* pieces)
  {
    for (NodeId n = 0; n < graph_.nodes().size(); ++n)
    {
      const NodeId g = find(n);
      if ((g != a && g != b) || !map_processing::isEndpoint(graph_.node(n)))
        continue;
      if (std::any_of(cramped_.begin(), cramped_.end(), [n](const CrampedEndpoint& c) { return c.endpoint == n; }))
        continue;
      CrampedEndpoint c;
      c.endpoint = n;
      const bool side_a = g == a;
      c.with = side_a ? at_b : at_a;
      if (c.with == n || find(c.with) == g)
        c.with = side_a ? b : a;
      if (pieces)
        missing =
          roomMissing(n, side_a ? pieces->first : pieces->second, side_a ? pieces->second : pieces->first, c.with);
      c.missing_m = missing;
      const map_processing::LaneNode& other = graph_.node(c.with);
      c.text = graph_.node(n).name + " (node " + std::to_string(n) + ") shares a resource with node " +
               std::to_string(c.with) +
               (map_processing::isEndpoint(other) ? " (" + other.name + ")" : std::string(", a junction")) +
               (missing >= 0.0 ? ": " + metres(missing) + " m short of room for its own" : "");
      cramped_.push_back(c);
    }
  }

  /// How far the endpoint's piece would have to move away (along its spur, or from `from`) to clear the other
  /// piece: 0.01 m steps up to 3 m, -1 beyond.
  double roomMissing(NodeId endpoint, std::uint32_t own, std::uint32_t other, NodeId from) const
  {
    Point2 away = graph_.node(endpoint).position - graph_.node(from).position;
    if (incident_[endpoint].size() == 1)
    {
      const LaneArc& spur = graph_.arc(incident_[endpoint].front());
      away = graph_.node(endpoint).position - graph_.node(graph_.otherEnd(spur.id, endpoint)).position;
    }
    const double length = map_processing::norm(away);
    away = length > 1e-9 ? (1.0 / length) * away : Point2{1.0, 0.0};
    for (int step = 0; step <= 300; ++step)
    {
      const Point2 shift = (0.01 * step) * away;
      bool clear = true;
      for (std::uint32_t e : piece_elements_[own])
      {
        Element moved = elements_[e];
        moved.coarse.centre = moved.coarse.centre + shift;
        moved.bumper.centre = moved.bumper.centre + shift;
        for (Shape& s : moved.fine)
          s.centre = s.centre + shift;
        for (std::uint32_t f : piece_elements_[other])
          clear = clear && pairDistance(moved, elements_[f]) >= spacing_.clearance;
      }
      if (clear)
        return 0.01 * step;
    }
    return -1.0;
  }

  ZoneLayout layout()
  {
    ZoneLayout out;
    for (NodeId n = 0; n < graph_.nodes().size(); ++n)
      out.partition.group.push_back(find(n));
    for (const LaneArc& arc : graph_.arcs())
    {
      const Mode m = arc.from == arc.to ? Mode::Own : mode(arc);
      out.partition.arc_owner.push_back(m == Mode::Own ? kNoNode : m == Mode::Inside ? arc.from : spurEnd(arc));
    }
    out.hold_from = hold_[0];
    out.hold_to = hold_[1];
    out.turn_back = turn_back_;
    out.cramped = cramped_;
    std::sort(out.cramped.begin(), out.cramped.end(),
              [](const CrampedEndpoint& x, const CrampedEndpoint& y) { return x.endpoint < y.endpoint; });
    return out;
  }

  const LaneGraph& graph_;
  ArcSpacing spacing_;
  Key n_;
  bool fixed_ = false;
  std::vector<NodeId> owner_;  ///< fixed: the partition's arc owners
  std::vector<NodeId> parent_;
  std::vector<std::size_t> size_;
  std::vector<std::vector<ArcId>> incident_;
  std::vector<char> spur_;
  std::array<std::vector<double>, 2> hold_;
  std::vector<char> turn_back_;
  std::vector<CrampedEndpoint> cramped_;
  bool changed_ = false;

  std::vector<Piece> pieces_;
  std::vector<std::vector<std::uint32_t>> piece_elements_;
  std::vector<Element> elements_;
};

}  // namespace

ZoneLayout layoutZones(const LaneGraph& graph, const ArcSpacing& spacing, const ResourcePartition* fixed)
{
  if (!(spacing.vehicle_length > 0.0) || !(spacing.vehicle_width > 0.0) || !(spacing.clearance >= 0.0) ||
      !(spacing.tracking >= 0.0))
    throw std::invalid_argument(
      "layoutZones: vehicle length and width must be positive, the clearance and tracking allowance not negative");
  return Solver(graph, spacing, fixed).run();
}

}  // namespace task_scheduler
