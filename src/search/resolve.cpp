#include "search/resolve.hpp"

#include <algorithm>
#include <cmath>

#include "arith/constants.hpp"
#include "arith/sincos.hpp"
#include "newton/interval_newton.hpp"
#include "search/ball_domain.hpp"
#include "search/cancel.hpp"
#include "search/cusps_for_every_robot.hpp"
#include "search/line_roots.hpp"
#include "search/node_continuation.hpp"
#include "systems/pair_system.hpp"

namespace thom {

std::size_t CaseReport::root_motion_boxes() const {
  std::size_t n = 0;
  const auto count = [&](const auto& boxes) {
    for (const auto& u : boxes) n += u.why == Undecided::RootMotion;
  };
  count(cusp_undecided), count(node_undecided), count(pair_undecided);
  return n;
}

void CaseCollector::add(const ItemResult& r) {
  if (r.kind == SearchKind::Cusp || r.kind == SearchKind::CuspContinuation) {
    cusps.insert(cusps.end(), r.cusps.begin(), r.cusps.end());
    cusp_undecided.insert(cusp_undecided.end(), r.cusp_undecided.begin(), r.cusp_undecided.end());
    cusp_stats += r.stats;
    cusp_seconds += r.seconds;
    ++cusp_items;
  } else {
    ball_roots.insert(ball_roots.end(), r.ball_roots.begin(), r.ball_roots.end());
    pair_roots.insert(pair_roots.end(), r.pair_roots.begin(), r.pair_roots.end());
    node_undecided.insert(node_undecided.end(), r.node_undecided.begin(), r.node_undecided.end());
    pair_undecided.insert(pair_undecided.end(), r.pair_undecided.begin(), r.pair_undecided.end());
    node_stats += r.stats;
    node_seconds += r.seconds;
    ++node_items;
  }
}

namespace {

template <int N>
bool box_less(const Box<N>& a, const Box<N>& b) {
  for (int i = 0; i < N; ++i) {
    if (lo(a(i)) != lo(b(i))) return lo(a(i)) < lo(b(i));
    if (hi(a(i)) != hi(b(i))) return hi(a(i)) < hi(b(i));
  }
  return false;
}

// b shifted by the multiple of 2π (per coordinate) that brings its midpoint nearest to
// the midpoint of `near`.
Box<2> align(const Box<2>& b, const Box<2>& near) {
  Box<2> r;
  for (int i = 0; i < 2; ++i) {
    const double k = std::round((mid(near(i)) - mid(b(i))) / kTwoPi);
    r(i) = b(i) + Interval(k) * two_pi_interval();
  }
  return r;
}

// The kernel direction u(φ) ∥ w for some φ of `phi`: cos φ·w2 − sin φ·w1 has strictly
// opposite signs at the two ends (intermediate value theorem).
bool kernel_angle_in(const Interval& phi, const IVector<2>& w) {
  const SinCos a = sincos_point(lo(phi)), b = sincos_point(hi(phi));
  const Interval ga = a.cos * w(1) - a.sin * w(0);
  const Interval gb = b.cos * w(1) - b.sin * w(0);
  return (certainly_positive(ga) && certainly_negative(gb)) ||
         (certainly_negative(ga) && certainly_positive(gb));
}

// A ball root with r ∋ 0 is the cusp c when c (in some lift) lies in the m-range of a box
// proved to hold a unique root and the kernel direction at c lies in its φ-range: then
// (c, 0, φ_c) is that root, so it has r = 0. For a parameter box the cusp moves; when its
// box sticks out of the ball root's uniqueness box, uniqueness is proved on their hull.
// Over a parameter box the cusp's tight box and its w are hulls over all parameters,
// looser than the motion of the root itself. Bisect the parameter box until on each
// piece the cusp of every parameter lies in the ball root's uniqueness box with its
// kernel direction: then, for every parameter, that unique ball root is the cusp.
// Pieces are evaluated on the system of an enclosing box (linear in the parameter
// deviations: cheap) and the system is rebuilt every few levels, which also shrinks its
// quadratic remainder.
constexpr int kParameterBisections = 12;
constexpr int kRebuildEvery = 3;

bool is_cusp_root_on(const BallRoot& b, const CuspRecord& c, const Parameters& q, const CuspSystem& base,
                     const SearchSettings& s, int depth) {
  throw_if_cancelled();  // up to 2^12 pieces: seconds over a wide box (cancel.hpp)
  const Box<2> m(b.unique(kM2), b.unique(kM3));
  const CuspSystem::OnSubBox sys(base, q);
  Box<2> t;
  try {
    t = align(tighten<2>(sys, c.unique, s.newton), m);
  } catch (const std::exception&) {
    return false;  // no enclosure on this piece
  }
  if (box_subset<2>(t, m) && kernel_angle_in(b.unique(kPhi), sys.read(t).w)) return true;
  int widest = -1;
  for (int i = 0; i < kParamCount; ++i)
    if (width(q[i]) > 0.0 && (widest < 0 || width(q[i]) > width(q[widest]))) widest = i;
  if (depth == 0 || widest < 0) return false;
  Parameters low = q, high = q;
  low[widest] = Interval(lo(q[widest]), mid(q[widest]), true);
  high[widest] = Interval(mid(q[widest]), hi(q[widest]), true);
  if ((depth - 1) % kRebuildEvery != 0)
    return is_cusp_root_on(b, c, low, base, s, depth - 1) && is_cusp_root_on(b, c, high, base, s, depth - 1);
  return is_cusp_root_on(b, c, low, CuspSystem(KinematicMap(low)), s, depth - 1) &&
         is_cusp_root_on(b, c, high, CuspSystem(KinematicMap(high)), s, depth - 1);
}

// `sys`: the systems the point searches ran on (the centre's, by continuation).
bool is_cusp_root(const BallRoot& b, const CuspRecord& c, const CaseSystems& sys, const SearchSettings& s) {
  const Box<2> m(b.unique(kM2), b.unique(kM3));
  const Box<2> t = align(c.tight, m);
  if (!box_overlaps<2>(t, m)) return false;
  const IVector<2> w = sys.cusp().read(t).w;
  if (box_subset<2>(t, m) && kernel_angle_in(b.unique(kPhi), w)) return true;
  if (is_cusp_root_on(b, c, sys.map.parameters(), sys.cusp(), s, kParameterBisections)) return true;
  // The kernel direction moves with the cusp too: widen φ until it brackets the
  // direction of w over the whole cusp box (all parameters), then prove uniqueness there.
  Box<4> grown = b.unique;
  grown(kM2) = hull(grown(kM2), t(0));
  grown(kM3) = hull(grown(kM3), t(1));
  const double phi_width = width(b.unique(kPhi));
  for (double factor : {3.0, 10.0, 30.0, 100.0}) {
    grown(kPhi) = b.unique(kPhi) + symmetric(factor * phi_width);
    if (!kernel_angle_in(grown(kPhi), w)) continue;
    Box<4> u;
    if (!prove_by_inflation<4>(sys.ball, grown, BallDomain::box(), s.newton, u)) return false;
    return box_subset<2>(t, Box<2>(u(kM2), u(kM3))) && contains_zero(u(kR)) && kernel_angle_in(u(kPhi), w);
  }
  return false;
}

bool same_node(const NodeRecord& a, const NodeRecord& b, const MapReadings& map) {
  // Put b's points in a's lifts, in either order, and prove a unique node in the hull.
  for (int swap = 0; swap < 2; ++swap) {
    const Box<2> b1 = align(swap ? b.second : b.first, a.first);
    const Box<2> b2 = align(swap ? b.first : b.second, a.second);
    if (!box_overlaps<2>(b1, a.first) || !box_overlaps<2>(b2, a.second)) continue;
    const Box<4> hull = box_hull<4>(PairSystem::join(a.first, a.second), PairSystem::join(b1, b2));
    const PairSystem sys(map);
    Box<4> u;
    const Box<4> limit = hull + Box<4>::Constant(symmetric(1e-6));
    if (prove_by_inflation<4>(sys, hull, limit, NewtonOperator::Krawczyk, u)) return true;
  }
  return false;
}

bool might_be_same_node(const NodeRecord& a, const NodeRecord& b) {
  for (int swap = 0; swap < 2; ++swap) {
    const Box<2>& b1 = swap ? b.second : b.first;
    const Box<2>& b2 = swap ? b.first : b.second;
    auto near = [](const Box<2>& x, const Box<2>& y) {
      return locate_mod_2pi(x(0), y(0)) != Where::Outside && locate_mod_2pi(x(1), y(1)) != Where::Outside;
    };
    if (near(b1, a.first) && near(b2, a.second)) return true;
  }
  return false;
}

// The continuation's undecided boxes (Undecided::Bifurcation: only the continuation
// searches report it) replaced by one over `whole`, when there are any.
template <int N>
bool one_for_all(std::vector<UndecidedBox<N>>& boxes, const Box<N>& whole) {
  const auto end = std::remove_if(boxes.begin(), boxes.end(),
                                  [](const UndecidedBox<N>& u) { return u.why == Undecided::Bifurcation; });
  if (end == boxes.end()) return false;
  boxes.erase(end, boxes.end());
  boxes.push_back({whole, Undecided::Bifurcation});
  return true;
}

}  // namespace

std::vector<CuspRecord> merge_cusps(std::vector<CuspRecord> raw,
                                    std::vector<UndecidedBox<2>>& undecided) {
  std::sort(raw.begin(), raw.end(),
            [](const CuspRecord& a, const CuspRecord& b) { return box_less<2>(a.tight, b.tight); });
  std::vector<CuspRecord> kept;
  for (const CuspRecord& c : raw) {
    bool merged = false;
    for (CuspRecord& k : kept) {
      // In the lift nearest to k: a J that covers the circle holds a root at its seam twice.
      const Box<2> unique = align(c.unique, k.unique), tight = align(c.tight, k.unique);
      if (!box_overlaps<2>(unique, k.unique)) continue;
      if (box_subset<2>(tight, k.unique) || box_subset<2>(k.tight, unique)) {
        merged = true;  // the same root; keep the first (deterministic) record
        break;
      }
      if (box_overlaps<2>(tight, k.tight)) {
        undecided.push_back({c.tight, Undecided::Degenerate});
        merged = true;
        break;
      }
    }
    if (!merged) kept.push_back(c);
  }
  return kept;
}

CaseReport CaseCollector::resolve(const CaseAnalysis& analysis) const {
  UpwardRounding up;
  CaseReport rep;
  const SearchSettings& s = analysis.settings();
  rep.cusps_searched = s.search_cusps && !analysis.skipped();
  rep.cusps_at_centre = analysis.by_continuation();
  rep.nodes_at_centre = analysis.by_continuation() && s.search_nodes;
  const CaseSystems& point = analysis.search_systems();
  rep.nodes_searched = s.search_nodes && !analysis.skipped();
  rep.straddling = analysis.skipped();
  if (given_up(s)) {  // the same report however far the search went
    rep.given_up = true;
    rep.cusps_at_centre = rep.nodes_at_centre = false;
    rep.cusp_seconds = cusp_seconds;
    rep.node_seconds = node_seconds;
    return rep;
  }
  rep.cusp_stats = cusp_stats;
  rep.node_stats = node_stats;
  rep.cusp_seconds = cusp_seconds;
  rep.node_seconds = node_seconds;
  rep.cusp_undecided = cusp_undecided;
  rep.node_undecided = node_undecided;
  rep.pair_undecided = pair_undecided;
  if (s.give_up_continuation && analysis.by_continuation()) {
    // Which continuation boxes were found before each item stopped depends on the cut of
    // the work, and so do the box counts; that one was found does not: one box over the
    // whole domain stands for them, and the counts of that search are not kept.
    const Box<2> j = analysis.domain().box();
    if (one_for_all(rep.cusp_undecided, j)) rep.cusp_stats = SearchStats();
    const bool ball = one_for_all(rep.node_undecided, BallDomain::box_covering(kBallCoverage));
    if (one_for_all(rep.pair_undecided, Box<4>(j(0), j(1), j(0), j(1))) || ball) rep.node_stats = SearchStats();
  }
  rep.cusps = merge_cusps(cusps, rep.cusp_undecided);
  // Bands set aside around internal-motion lines were not searched (internal_motion.hpp):
  // cusps there, and node pairs with a point there, are unknown.
  const InternalMotion& im = analysis.internal_motion();
  if (im.set_aside)
    for (const Interval& band : im.bands) {
      const Box<2> strip(s.theta2, band);
      if (s.search_cusps) rep.cusp_undecided.push_back({strip, Undecided::InternalMotion});
      if (s.search_nodes)
        rep.pair_undecided.push_back({PairSystem::join(strip, Box<2>(s.theta2, s.theta3)), Undecided::InternalMotion});
    }

  const JointDomain& dom = analysis.domain();
  std::vector<BallRoot> roots = ball_roots;
  std::sort(roots.begin(), roots.end(),
            [](const BallRoot& a, const BallRoot& b) { return box_less<4>(a.tight, b.tight); });
  std::vector<int> cusp_hits(rep.cusps.size(), 0);
  std::vector<NodeRecord> candidates;
  // A certified pair of distinct singular points with one image: a node if both points
  // are in J, outside the bands and not two points of one internal-motion line (those
  // have one image too, the line's: proved so, they are no node; line_roots.hpp).
  auto consider = [&](Box<2> plus, Box<2> minus, const BallRoot& root, bool by_pair) {
    const Box<4>& proof = root.tight;
    plus = JointDomain::reduce(plus);
    minus = JointDomain::reduce(minus);
    const Where wp = dom.locate(plus), wm = dom.locate(minus);
    if (wp == Where::Outside || wm == Where::Outside) return;
    const CuspSystem& sys = point.cusp();
    if (may_share_a_line(sys, plus, minus)) {
      if (!(by_pair ? pair_root_on_line(sys, root.unique) : ball_root_on_line(sys, root.unique)))
        (by_pair ? rep.pair_undecided : rep.node_undecided).push_back({proof, Undecided::InternalMotion});
      return;
    }
    const Where bp = dom.locate_band(plus), bm = dom.locate_band(minus);
    if (bp == Where::Inside || bm == Where::Inside) return;
    if (wp != Where::Inside || wm != Where::Inside || bp != Where::Outside || bm != Where::Outside) {
      (by_pair ? rep.pair_undecided : rep.node_undecided).push_back({proof, Undecided::Boundary});
      return;
    }
    NodeRecord n;
    const bool plus_first = mid(plus(0)) < mid(minus(0)) ||
                            (mid(plus(0)) == mid(minus(0)) && mid(plus(1)) < mid(minus(1)));
    n.first = plus_first ? plus : minus;
    n.second = plus_first ? minus : plus;
    n.ball = proof;
    n.proved_by_pair = by_pair;
    const auto ra = point.readings.read(n.first), rb = point.readings.read(n.second);
    for (int i = 0; i < 2; ++i)
      if (!intersect(ra.f(i), rb.f(i), n.workspace(i))) n.workspace(i) = hull(ra.f(i), rb.f(i));
    candidates.push_back(n);
  };
  for (const BallRoot& b : roots) {
    throw_if_cancelled();
    if (contains_zero(b.tight(kR))) {
      bool matched = false;
      for (std::size_t i = 0; i < rep.cusps.size() && !matched; ++i)
        if (is_cusp_root(b, rep.cusps[i], point, analysis.search_settings())) {
          matched = true;
          ++cusp_hits[i];
        }
      if (matched) continue;
      const Box<2> m(b.tight(kM2), b.tight(kM3));
      if (dom.locate(m) == Where::Outside || dom.locate_band(m) == Where::Inside) continue;
      rep.node_undecided.push_back({b.tight, Undecided::Degenerate});
      continue;
    }
    Box<2> plus, minus;
    pair_points(b.tight, plus, minus);
    consider(plus, minus, b, false);
  }
  std::vector<BallRoot> pairs = pair_roots;
  std::sort(pairs.begin(), pairs.end(),
            [](const BallRoot& a, const BallRoot& b) { return box_less<4>(a.tight, b.tight); });
  for (const BallRoot& p : pairs)
    consider(Box<2>(p.tight(0), p.tight(1)), Box<2>(p.tight(2), p.tight(3)), p, true);
  for (const int h : cusp_hits) rep.ball_roots_at_cusps += h > 0 ? 1 : 0;
  if (s.search_nodes)
    for (const int h : cusp_hits) rep.cusps_without_ball_root += h == 0 ? 1 : 0;

  std::sort(candidates.begin(), candidates.end(), [](const NodeRecord& a, const NodeRecord& b) {
    return box_less<2>(a.first, b.first);
  });
  for (const NodeRecord& n : candidates) {
    throw_if_cancelled();
    bool merged = false;
    for (const NodeRecord& k : rep.nodes) {
      if (!might_be_same_node(n, k)) continue;
      merged = true;
      if (!same_node(n, k, point.readings))
        (n.proved_by_pair ? rep.pair_undecided : rep.node_undecided).push_back({n.ball, Undecided::Degenerate});
      break;
    }
    if (!merged) rep.nodes.push_back(n);
  }
  // Continuation proved the count; where each of the centre's cusps can be enclosed for
  // every robot of the box, those boxes are reported instead of the centre's.
  if (rep.cusps_at_centre && rep.cusps_proved() && !rep.cusps.empty())
    if (auto every = cusps_for_every_robot(analysis.box_systems().cusp(), dom, s, rep.cusps)) {
      rep.cusps = std::move(*every);
      rep.cusps_at_centre = false;
    }
  return rep;
}

}  // namespace thom
