// thom_random_designs: the seeded random 3R designs of random_designs.hpp (distribution
// documented there and in the README), as a list or as one thom config file each.
//
// usage: thom_random_designs [--family orthogonal|general|mixed] [--seed S] [--count N]
//                            [--first K] [--configs DIR] [--joints torus|paper]
//                            [--cusp-precision P] [--node-precision P] [--nodes yes|no]
// Without --configs: one line per design on stdout,
//   TAG FAMILY SEED INDEX d2 d3 d4 r2 r3 beta2 beta3
// With --configs DIR: DIR/TAG.cfg per design ([manipulator] and [search]) and the list.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "random_designs.hpp"

namespace {

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "thom_random_designs: " << why << "\n"
            << "usage: thom_random_designs [--family orthogonal|general|mixed] [--seed S] [--count N]\n"
               "         [--first K] [--configs DIR] [--joints torus|paper] [--cusp-precision P]\n"
               "         [--node-precision P] [--nodes yes|no]\n";
  std::exit(2);
}

std::uint64_t whole(const std::string& key, const std::string& v) {
  char* end = nullptr;
  const unsigned long long x = std::strtoull(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || v[0] == '-') usage(key + ": expected a whole number, got '" + v + "'");
  return x;
}

const char* const kPi = "3.14159265358979323846264338327950288";

}  // namespace

int main(int argc, char** argv) {
  using namespace random_designs;
  Family family = Family::Mixed;
  std::uint64_t seed = 1, count = 1000, first = 0;
  std::string configs, joints = "torus", cusp_precision = "1e-4", node_precision = "1e-10", nodes = "yes";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") usage("random 3R designs");
    if (i + 1 >= argc) usage("missing value after " + a);
    const std::string v = argv[++i];
    try {
      if (a == "--family") family = family_of(v);
      else if (a == "--seed") seed = whole(a, v);
      else if (a == "--count") count = whole(a, v);
      else if (a == "--first") first = whole(a, v);
      else if (a == "--configs") configs = v;
      else if (a == "--joints") joints = v;
      else if (a == "--cusp-precision") cusp_precision = v;
      else if (a == "--node-precision") node_precision = v;
      else if (a == "--nodes") nodes = v;
      else usage("unknown option " + a);
    } catch (const std::invalid_argument& e) {
      usage(e.what());
    }
  }
  if (joints != "torus" && joints != "paper") usage("--joints: torus or paper");
  if (nodes != "yes" && nodes != "no") usage("--nodes: yes or no");
  if (!configs.empty()) std::filesystem::create_directories(configs);
  for (std::uint64_t i = first; i < first + count; ++i) {
    const RandomDesign d = draw_design(family, seed, i);
    std::cout << d.tag() << ' ' << name_of(d.family) << ' ' << d.seed << ' ' << d.index << ' ' << d.d2 << ' '
              << d.d3 << ' ' << d.d4 << ' ' << d.r2 << ' ' << d.r3 << ' ' << d.beta2 << ' ' << d.beta3 << '\n';
    if (configs.empty()) continue;
    const std::string path = configs + "/" + d.tag() + ".cfg";
    std::ofstream out(path);
    out << "# Random design " << d.tag() << " (family " << name_of(d.family) << ", seed " << d.seed
        << ", index " << d.index << "), written by thom_random_designs\n"
        << "[manipulator]\nd2 = " << d.d2 << "\nd3 = " << d.d3 << "\nd4 = " << d.d4 << "\nr2 = " << d.r2
        << "\nr3 = " << d.r3 << "\nbeta2 = " << d.beta2 << "\nbeta3 = " << d.beta3 << "\n\n[search]\n";
    if (joints == "torus")
      out << "theta2 = [-" << kPi << ", " << kPi << "]\ntheta3 = [-" << kPi << ", " << kPi << "]\n";
    else
      out << "theta2 = [-3.1415, 3.1415]\ntheta3 = [-3.1415, 3.1415]\n";
    out << "cusp_precision = " << cusp_precision << "\nnode_precision = " << node_precision
        << "\nnodes = " << nodes << "\n";
    if (!out) {
      std::cerr << "thom_random_designs: cannot write " << path << "\n";
      return 1;
    }
  }
  return 0;
}
