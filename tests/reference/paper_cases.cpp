#include "paper_cases.hpp"

#include <stdexcept>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

namespace reference {
namespace {

using boost::property_tree::ptree;

JointPoint point_of(const ptree& array) {
  std::vector<Real> v;
  for (const auto& e : array) v.push_back(parse_real(e.second.data()));
  if (v.size() != 2) throw std::runtime_error("a joint point needs two angles");
  return {v[0], v[1]};
}

}  // namespace

std::vector<PaperCase> load_paper_cases(const std::string& json_path) {
  ptree root;
  boost::property_tree::read_json(json_path, root);
  std::vector<PaperCase> out;
  for (const auto& entry : root.get_child("cases")) {
    const ptree& c = entry.second;
    PaperCase pc;
    pc.name = c.get<std::string>("case");
    const ptree& par = c.get_child("parameters");
    Design& d = pc.design;
    d.d2 = par.get<std::string>("d2");
    d.d3 = par.get<std::string>("d3");
    d.d4 = par.get<std::string>("d4");
    d.r2 = par.get<std::string>("r2");
    d.r3 = par.get<std::string>("r3");
    d.beta2 = par.get<std::string>("beta2", "0");
    d.beta3 = par.get<std::string>("beta3", "0");
    for (const auto& cusp : c.get_child("cusps")) {
      const std::string t2 = cusp.second.get<std::string>("theta2");
      const std::string t3 = cusp.second.get<std::string>("theta3");
      pc.cusps.push_back({parse_real(t2), parse_real(t3)});
      pc.cusp_text.push_back(t2);
      pc.cusp_text.push_back(t3);
    }
    for (const auto& node : c.get_child("nodes"))
      pc.nodes.push_back({point_of(node.second.get_child("first")),
                          point_of(node.second.get_child("second"))});
    if (const auto lines = c.get_child_optional("internal_motion_lines"))
      for (const auto& l : *lines) pc.internal_motion_theta3.push_back(l.second.get<double>("theta3"));
    out.push_back(std::move(pc));
  }
  return out;
}

const PaperCase& find_case(const std::vector<PaperCase>& cases, const std::string& name) {
  for (const PaperCase& c : cases)
    if (c.name == name) return c;
  throw std::out_of_range("no reference case " + name);
}

}  // namespace reference
