// Boost.Serialization of the math layer's plain data, for MPI messages. Non-intrusive:
// src/ knows nothing of it.
#pragma once

#include <boost/serialization/array.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>

#include "search/work.hpp"
#include "model/parameters.hpp"

namespace boost::serialization {

template <class Ar>
void save(Ar& ar, const thom::Interval& x, unsigned) {
  const double l = x.lower(), h = x.upper();
  ar << l << h;
}
template <class Ar>
void load(Ar& ar, thom::Interval& x, unsigned) {
  double l, h;
  ar >> l >> h;
  x = thom::Interval(l, h, true);
}
template <class Ar>
void serialize(Ar& ar, thom::Interval& x, unsigned v) {
  split_free(ar, x, v);
}

template <class Ar, int N>
void serialize(Ar& ar, thom::Box<N>& b, unsigned) {
  for (int i = 0; i < N; ++i) ar & b(i);
}

template <class Ar>
void serialize(Ar& ar, thom::Parameters& p, unsigned) {
  for (int i = 0; i < 7; ++i) ar & p[i];
}

template <class Ar>
void serialize(Ar& ar, thom::CuspRecord& c, unsigned) {
  ar & c.unique & c.tight & c.workspace;
}

template <class Ar>
void serialize(Ar& ar, thom::BallRoot& b, unsigned) {
  ar & b.unique & b.tight;
}

template <class Ar, int N>
void serialize(Ar& ar, thom::UndecidedBox<N>& u, unsigned) {
  ar & u.box & u.why;
}

template <class Ar>
void serialize(Ar& ar, thom::SearchStats& s, unsigned) {
  ar & s.boxes & s.newton_calls & s.bisections & s.excluded & s.solutions & s.indeterminate;
}

template <class Ar>
void serialize(Ar& ar, thom::PavingBox& b, unsigned) {
  ar & b.box & b.kind & b.det_sign & b.pairs;
}

template <class Ar>
void serialize(Ar& ar, thom::WorkItem& w, unsigned) {
  ar & w.id & w.cell & w.kind & w.boxes;
}

template <class Ar>
void serialize(Ar& ar, thom::ItemResult& r, unsigned) {
  ar & r.id & r.cell & r.kind & r.cusps & r.cusp_undecided & r.ball_roots & r.pair_roots &
      r.node_undecided & r.pair_undecided &
      r.stats & r.seconds & r.paving;
}

}  // namespace boost::serialization
