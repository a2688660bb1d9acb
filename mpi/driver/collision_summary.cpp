#include "mpi/driver/collision_summary.hpp"

#include <cstdio>

namespace thom {
namespace {

std::string fmt(const char* f, double a, double b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

std::string access_text(const Accessibility& a) {
  switch (a.verdict) {
    case Access::Free: return "collision-free";
    case Access::Colliding: return "colliding";
    case Access::Undecided: return "collision undecided";
    case Access::PartlyFree: {
      std::string s = "free for theta1 in";
      for (std::size_t i = 0; i < a.free_theta1.size(); ++i)
        s += (i ? " u" : "") + fmt(" [%.4f, %.4f]", lo(a.free_theta1[i]), hi(a.free_theta1[i]));
      return s;
    }
  }
  return "";
}

const char* verdict_word(PostureVerdict v) {
  switch (v) {
    case PostureVerdict::Yes: return "yes";
    case PostureVerdict::No: return "no";
    case PostureVerdict::Undecided: return "undecided";
    case PostureVerdict::NotAnalysed: break;
  }
  return "not analysed";
}

std::string box3(const Box<3>& b, int dimension) {
  std::string s = "(";
  for (int i = dimension == 3 ? 0 : 1; i < 3; ++i) s += (i > (dimension == 3 ? 0 : 1) ? ", " : "") + fmt("%.12f", mid(b(i)), 0);
  return s + ")";
}

std::string u_list(const std::vector<Interval>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt("u in [%.6f, %.6f]", lo(v[i]), hi(v[i]));
  return s;
}

}  // namespace

std::string cusp_access_tag(const CellState& c, std::size_t cusp) {
  if (!c.collision.analysed || cusp >= c.collision.cusps.size()) return "";
  return "   [" + access_text(c.collision.cusps[cusp]) + "]";
}

std::string node_access_tag(const CellState& c, std::size_t node) {
  if (!c.collision.analysed || node >= c.collision.nodes.size()) return "";
  const auto& n = c.collision.nodes[node];
  return "   [" + access_text(n[0]) + " & " + access_text(n[1]) + "]";
}

std::string posture_tag(const CellState& c) {
  if (!c.collision.analysed) return "";
  return std::string("; posture change avoiding singularities and collisions: ") + verdict_word(c.collision.posture.verdict);
}

void print_collision(std::ostream& out, const CellState& c) {
  const CollisionReport& r = c.collision;
  if (!r.analysed) return;
  std::size_t aspects = 0;
  for (const ComponentInfo& k : r.components) aspects += k.boxes > 0 ? 1 : 0;
  out << "collision: " << (r.dimension == 3 ? "3-D paving over (theta1, theta2, theta3)"
                                            : "2-D paving over (theta2, theta3) (theta1 drops out)")
      << ": " << r.free.size() << " free boxes (" << aspects << " collision-free aspects), " << r.colliding.size()
      << " colliding, " << r.undecided.size() << " undecided"
      << fmt("   [%.3f s, %.0f boxes", r.seconds, static_cast<double>(r.stats.boxes))
      << fmt("; analysis %.3f s]\n", r.analysis_seconds, 0);
  const PostureReport& p = r.posture;
  out << "  posture change without a singularity or a collision: " << verdict_word(p.verdict) << " (" << p.reason << ")\n";
  if (p.verdict == PostureVerdict::Yes) {
    out << "    x  = " << box3(p.first, r.dimension) << "\n";
    out << "    x' = " << box3(p.second, r.dimension) << "   (proved unique in a box of width "
        << fmt("%.1e)\n", std::max({width(p.second(1)), width(p.second(2)), r.dimension == 3 ? width(p.second(0)) : 0.0}), 0);
    out << "    tip = " << fmt("(%.10f, %.10f, ", mid(p.tip[0]), mid(p.tip[1])) << fmt("%.10f)", mid(p.tip[2]), 0)
        << fmt("   rho^2 = %.10f, z = %+.10f", mid(p.workspace(0)), mid(p.workspace(1))) << "\n";
    out << "    joined by " << p.chain.size() << " free boxes with det Df " << (p.det_sign > 0 ? "> 0" : "< 0")
        << " (component " << p.component << ")\n";
  }
  for (const PathReport& q : r.paths) {
    out << "  path " << q.name << ": ";
    if (q.collision == 0) out << "collision-free (proved)";
    else if (q.collision == 1) out << "colliding (proved), first at " << u_list({q.first_collision});
    else out << "collision undecided from " << u_list({q.first_collision});
    out << "; ";
    if (q.singular == 0) out << "singularity-free (det Df " << (q.det_sign > 0 ? "> 0" : "< 0") << ")";
    else if (q.singular == 1) out << "crosses the singular set at " << u_list(q.crossings);
    else out << "may meet the singular set at " << u_list(q.may_vanish);
    if (q.singular == 1 && !q.may_vanish.empty()) out << "; may also meet it at " << u_list(q.may_vanish);
    out << "\n";
  }
}

}  // namespace thom
