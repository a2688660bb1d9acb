#include "record_compare.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>

namespace thom::samples {
namespace {

using Path = std::string;

void same(double a, double b, const Path& at) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)) << at << ": " << a << " vs " << b;
}
void same(const Interval& a, const Interval& b, const Path& at) {
  same(lo(a), lo(b), at + ".lo");
  same(hi(a), hi(b), at + ".hi");
}
template <int N>
void same(const Box<N>& a, const Box<N>& b, const Path& at) {
  for (int i = 0; i < N; ++i) same(a(i), b(i), at + "[" + std::to_string(i) + "]");
}

// Sizes first; elements only when the sizes agree.
template <class T, class F>
void same_list(const std::vector<T>& a, const std::vector<T>& b, const Path& at, F each) {
  ASSERT_EQ(a.size(), b.size()) << at << ".size()";
  for (std::size_t i = 0; i < a.size(); ++i) each(a[i], b[i], at + "[" + std::to_string(i) + "]");
}

void same(const SearchStats& a, const SearchStats& b, const Path& at) {
  EXPECT_EQ(a.boxes, b.boxes) << at;
  EXPECT_EQ(a.newton_calls, b.newton_calls) << at;
  EXPECT_EQ(a.bisections, b.bisections) << at;
  EXPECT_EQ(a.excluded, b.excluded) << at;
  EXPECT_EQ(a.solutions, b.solutions) << at;
  EXPECT_EQ(a.indeterminate, b.indeterminate) << at;
}

void same_cusp(const CuspRecord& a, const CuspRecord& b, const Path& at) {
  same<2>(a.unique, b.unique, at + ".unique");
  same<2>(a.tight, b.tight, at + ".tight");
  same<2>(a.workspace, b.workspace, at + ".workspace");
}
void same_node(const NodeRecord& a, const NodeRecord& b, const Path& at) {
  same<2>(a.first, b.first, at + ".first");
  same<2>(a.second, b.second, at + ".second");
  same<2>(a.workspace, b.workspace, at + ".workspace");
  same<4>(a.ball, b.ball, at + ".ball");
  EXPECT_EQ(a.proved_by_pair, b.proved_by_pair) << at << ".proved_by_pair";
}
void same_ball_root(const BallRoot& a, const BallRoot& b, const Path& at) {
  same<4>(a.unique, b.unique, at + ".unique");
  same<4>(a.tight, b.tight, at + ".tight");
}
template <int N>
void same_undecided(const UndecidedBox<N>& a, const UndecidedBox<N>& b, const Path& at) {
  same<N>(a.box, b.box, at + ".box");
  EXPECT_EQ(static_cast<int>(a.why), static_cast<int>(b.why)) << at << ".why";
}
void same_interval(const Interval& a, const Interval& b, const Path& at) { same(a, b, at); }
void same_box2(const Box<2>& a, const Box<2>& b, const Path& at) { same<2>(a, b, at); }

void same_collector(const CaseCollector& a, const CaseCollector& b, const Path& at) {
  same_list(a.cusps, b.cusps, at + ".cusps", same_cusp);
  same_list(a.cusp_undecided, b.cusp_undecided, at + ".cusp_undecided", same_undecided<2>);
  same_list(a.ball_roots, b.ball_roots, at + ".ball_roots", same_ball_root);
  same_list(a.node_undecided, b.node_undecided, at + ".node_undecided", same_undecided<4>);
  same_list(a.pair_roots, b.pair_roots, at + ".pair_roots", same_ball_root);
  same_list(a.pair_undecided, b.pair_undecided, at + ".pair_undecided", same_undecided<4>);
  same(a.cusp_stats, b.cusp_stats, at + ".cusp_stats");
  same(a.node_stats, b.node_stats, at + ".node_stats");
  same(a.cusp_seconds, b.cusp_seconds, at + ".cusp_seconds");
  same(a.node_seconds, b.node_seconds, at + ".node_seconds");
  EXPECT_EQ(a.cusp_items, b.cusp_items) << at;
  EXPECT_EQ(a.node_items, b.node_items) << at;
}

void same_report(const CaseReport& a, const CaseReport& b, const Path& at) {
  same_list(a.cusps, b.cusps, at + ".cusps", same_cusp);
  same_list(a.nodes, b.nodes, at + ".nodes", same_node);
  same_list(a.cusp_undecided, b.cusp_undecided, at + ".cusp_undecided", same_undecided<2>);
  same_list(a.node_undecided, b.node_undecided, at + ".node_undecided", same_undecided<4>);
  same_list(a.pair_undecided, b.pair_undecided, at + ".pair_undecided", same_undecided<4>);
  same(a.cusp_stats, b.cusp_stats, at + ".cusp_stats");
  same(a.node_stats, b.node_stats, at + ".node_stats");
  same(a.cusp_seconds, b.cusp_seconds, at + ".cusp_seconds");
  same(a.node_seconds, b.node_seconds, at + ".node_seconds");
  EXPECT_EQ(a.ball_roots_at_cusps, b.ball_roots_at_cusps) << at;
  EXPECT_EQ(a.cusps_without_ball_root, b.cusps_without_ball_root) << at;
  EXPECT_EQ(a.cusps_searched, b.cusps_searched) << at;
  EXPECT_EQ(a.nodes_searched, b.nodes_searched) << at;
  EXPECT_EQ(a.cusps_at_centre, b.cusps_at_centre) << at;
  EXPECT_EQ(a.nodes_at_centre, b.nodes_at_centre) << at;
  EXPECT_EQ(a.given_up, b.given_up) << at;
}

void same_cell(const CellState& a, const CellState& b, const Path& at) {
  for (int p = 0; p < 7; ++p) same(a.params[p], b.params[p], at + ".params." + std::string(Parameters::kNames[p]));
  EXPECT_EQ(a.parent, b.parent) << at;
  EXPECT_EQ(a.depth, b.depth) << at;
  EXPECT_EQ(static_cast<int>(a.status), static_cast<int>(b.status)) << at;
  EXPECT_EQ(a.complete, b.complete) << at;
  EXPECT_EQ(a.retried, b.retried) << at;
  same_collector(a.collected, b.collected, at + ".collected");
  same_report(a.report, b.report, at + ".report");
  same_list(a.internal_motion.lines, b.internal_motion.lines, at + ".internal_motion.lines", same_interval);
  same_list(a.internal_motion.bands, b.internal_motion.bands, at + ".internal_motion.bands", same_interval);
  same_list(a.singular_set, b.singular_set, at + ".singular_set", same_box2);
  same(a.seconds, b.seconds, at + ".seconds");
  EXPECT_EQ(static_cast<int>(a.role), static_cast<int>(b.role)) << at;
  EXPECT_EQ(a.verifies, b.verifies) << at;
  EXPECT_EQ(a.sample, b.sample) << at;
}

void same_verified(const VerifyRecord& a, const VerifyRecord& b, const Path& at) {
  for (int p = 0; p < 7; ++p) same(a.design[p], b.design[p], at + ".design." + std::string(Parameters::kNames[p]));
  EXPECT_EQ(a.cell, b.cell) << at;
  EXPECT_EQ(a.sample, b.sample) << at;
  EXPECT_EQ(a.cusps, b.cusps) << at;
  EXPECT_EQ(a.nodes, b.nodes) << at;
  EXPECT_EQ(static_cast<int>(a.verdict), static_cast<int>(b.verdict)) << at;
  same(a.seconds, b.seconds, at + ".seconds");
}

void same_item(const WorkItem& a, const WorkItem& b, const Path& at) {
  EXPECT_EQ(a.id, b.id) << at;
  EXPECT_EQ(a.cell, b.cell) << at;
  EXPECT_EQ(static_cast<int>(a.kind), static_cast<int>(b.kind)) << at;
  same_list(a.boxes, b.boxes, at + ".boxes", [](const FlatBox& x, const FlatBox& y, const Path& p) {
    for (int i = 0; i < 8; ++i) same(x[i], y[i], p + "[" + std::to_string(i) + "]");
  });
}

void same_rank(const RankBalance& a, const RankBalance& b, const Path& at) {
  EXPECT_EQ(a.boxes, b.boxes) << at;
  EXPECT_EQ(a.items, b.items) << at;
  same(a.busy_seconds, b.busy_seconds, at + ".busy_seconds");
  same(a.idle_seconds, b.idle_seconds, at + ".idle_seconds");
}

}  // namespace

void expect_same_record(const RunRecord& e, const RunRecord& a) {
  EXPECT_EQ(e.version, a.version);
  EXPECT_EQ(e.config_path, a.config_path);
  EXPECT_EQ(e.config_text, a.config_text);
  EXPECT_EQ(e.ranks, a.ranks);
  EXPECT_EQ(e.status, a.status);
  same(e.wall_seconds, a.wall_seconds, "wall_seconds");
  EXPECT_EQ(e.is_sweep, a.is_sweep);
  EXPECT_EQ(e.sweep_parameters, a.sweep_parameters);
  same_list(e.cells, a.cells, "cells", same_cell);
  same_list(e.verified, a.verified, "verified", same_verified);
  same_list(e.balance.ranks, a.balance.ranks, "balance.ranks", same_rank);
  EXPECT_EQ(e.balance.requests, a.balance.requests);
  EXPECT_EQ(e.balance.donations, a.balance.donations);
  EXPECT_EQ(e.balance.donated_boxes, a.balance.donated_boxes);
  EXPECT_EQ(e.next_item_id, a.next_item_id);
  same_list(e.outstanding, a.outstanding, "outstanding", same_item);
}

}  // namespace thom::samples
