// Boost.Serialization of the math layer's and the driver's plain data, for MPI messages.
// Non-intrusive: src/ and mpi/driver/ know nothing of it.
//
// Every field travels. A struct that grows a field must grow here too, or the field would
// silently not reach the master (a cell's report resolved on a worker loses it): the
// static_asserts below count the fields of every struct serialized field by field (as
// aggregate initialisation sees them) and stop the build when a count changes. A size
// check would not do: a bool added to CaseReport fell into padding, was never sent, and
// a given-up cell reached the master as a proved one.
#pragma once

#include <boost/serialization/array.hpp>
#include <boost/serialization/level.hpp>
#include <boost/serialization/tracking.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>

#include "model/parameters.hpp"
#include "mpi/driver/work_units.hpp"
#include "search/work.hpp"

namespace thom::serialization_check {
// Converts to anything: T{AnyField{}, …} compiles with exactly as many as T has fields.
struct AnyField {
  template <class U>
  operator U() const;  // NOLINT: implicit on purpose; never defined (unevaluated only)
};
template <class T, class... A>
constexpr std::size_t field_count() {
  if constexpr (requires { T{A{}..., AnyField{}}; }) return field_count<T, A..., AnyField>();
  else return sizeof...(A);
}
template <class T, std::size_t N>
constexpr bool fields_are() { return field_count<T>() == N; }
// Parameters travel through operator[], which lists every field.
static_assert(fields_are<CuspRecord, 3>(), "CuspRecord changed: update mpi/serialization.hpp");
static_assert(fields_are<BallRoot, 2>(), "BallRoot changed: update mpi/serialization.hpp");
static_assert(fields_are<UndecidedBox<2>, 2>() && fields_are<UndecidedBox<4>, 2>(),
              "UndecidedBox changed: update mpi/serialization.hpp");
static_assert(fields_are<SearchStats, 6>(), "SearchStats changed: update mpi/serialization.hpp");
static_assert(fields_are<PavingBox, 4>(), "PavingBox changed: update mpi/serialization.hpp");
static_assert(fields_are<WorkItem, 4>(), "WorkItem changed: update mpi/serialization.hpp");
static_assert(fields_are<ItemResult, 12>(), "ItemResult changed: update mpi/serialization.hpp");
static_assert(fields_are<NodeRecord, 5>(), "NodeRecord changed: update mpi/serialization.hpp");
static_assert(fields_are<CaseReport, 17>(), "CaseReport changed: update mpi/serialization.hpp");
static_assert(fields_are<InternalMotion, 4>(), "InternalMotion changed: update mpi/serialization.hpp");
static_assert(fields_are<CellResolution, 3>(), "CellResolution changed: update mpi/serialization.hpp");
static_assert(fields_are<Unit, 4>(), "Unit changed: update mpi/serialization.hpp");  // `items` stays home
static_assert(fields_are<ItemOutcome, 2>(), "ItemOutcome changed: update mpi/serialization.hpp");
static_assert(fields_are<CellOutcome, 9>(), "CellOutcome changed: update mpi/serialization.hpp");
}  // namespace thom::serialization_check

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
  for (int i = 0; i < thom::kParamCount; ++i) ar & p[i];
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

static_assert(sizeof(thom::FlatBox) == 2 * thom::kFlatDims * sizeof(double), "FlatBox is 2 kFlatDims contiguous doubles");
// Boxes travel as one array of doubles (one copy, not one call per bound): a batch of
// merged items holds thousands.
template <class Ar>
void serialize_boxes(Ar& ar, std::vector<thom::FlatBox>& boxes) {
  std::uint64_t n = boxes.size();
  ar & n;
  if (Ar::is_loading::value) boxes.resize(n);
  if (n > 0) ar & make_array(reinterpret_cast<double*>(boxes.data()), n * std::tuple_size_v<thom::FlatBox>);
}

template <class Ar>
void serialize(Ar& ar, thom::PavingBox& b, unsigned) {
  ar & b.box & b.kind & b.det_sign & b.pairs;
}

template <class Ar>
void serialize(Ar& ar, thom::WorkItem& w, unsigned) {
  ar & w.id & w.cell & w.kind;
  serialize_boxes(ar, w.boxes);
}

template <class Ar>
void serialize(Ar& ar, thom::ItemResult& r, unsigned) {
  ar & r.id & r.cell & r.kind & r.cusps & r.cusp_undecided & r.ball_roots & r.pair_roots &
      r.node_undecided & r.pair_undecided &
      r.stats & r.seconds & r.paving;
}

template <class Ar>
void serialize(Ar& ar, thom::NodeRecord& n, unsigned) {
  ar & n.first & n.second & n.workspace & n.ball & n.proved_by_pair;
}

template <class Ar>
void serialize(Ar& ar, thom::CaseReport& r, unsigned) {
  ar & r.cusps & r.nodes & r.cusp_undecided & r.node_undecided & r.pair_undecided & r.cusp_stats & r.node_stats &
      r.cusp_seconds & r.node_seconds & r.ball_roots_at_cusps & r.cusps_without_ball_root & r.cusps_searched &
      r.nodes_searched & r.cusps_at_centre & r.nodes_at_centre & r.given_up & r.straddling;
}

template <class Ar>
void serialize(Ar& ar, thom::InternalMotion& m, unsigned) {
  ar & m.lines & m.bands & m.set_aside & m.proved;
}

template <class Ar>
void serialize(Ar& ar, thom::CellResolution& r, unsigned) {
  ar & r.report & r.internal_motion & r.singular_set;
}

template <class Ar>
void serialize(Ar& ar, thom::Unit& u, unsigned) {
  ar & u.kind & u.cell & u.item;  // not u.items: the master keeps it (Sent)
}

template <class Ar>
void serialize(Ar& ar, thom::ItemOutcome& o, unsigned) {
  ar & o.result;
  serialize_boxes(ar, o.rest);
}

template <class Ar>
void save(Ar& ar, const thom::CellOutcome& o, unsigned) {
  const bool cut = o.cut.has_value();
  ar << o.cell << o.done << o.resolution << o.finished << cut;
  if (cut) ar << *o.cut;
  ar << o.unstarted << o.items << o.boxes << o.seconds;
}
template <class Ar>
void load(Ar& ar, thom::CellOutcome& o, unsigned) {
  bool cut = false;
  ar >> o.cell >> o.done >> o.resolution >> o.finished >> cut;
  o.cut.reset();
  if (cut) ar >> o.cut.emplace();
  ar >> o.unstarted >> o.items >> o.boxes >> o.seconds;
}
template <class Ar>
void serialize(Ar& ar, thom::CellOutcome& o, unsigned v) {
  split_free(ar, o, v);
}

}  // namespace boost::serialization

// Plain values: no class information and no object tracking in the archives (each costs
// a lookup per object; a batch carries thousands).
#define THOM_PLAIN_SERIALIZABLE(T)                                      \
  BOOST_CLASS_IMPLEMENTATION(T, boost::serialization::object_serializable) \
  BOOST_CLASS_TRACKING(T, boost::serialization::track_never)
THOM_PLAIN_SERIALIZABLE(thom::Interval)
THOM_PLAIN_SERIALIZABLE(thom::Box<2>)
THOM_PLAIN_SERIALIZABLE(thom::Box<4>)
THOM_PLAIN_SERIALIZABLE(thom::Parameters)
THOM_PLAIN_SERIALIZABLE(thom::CuspRecord)
THOM_PLAIN_SERIALIZABLE(thom::BallRoot)
THOM_PLAIN_SERIALIZABLE(thom::UndecidedBox<2>)
THOM_PLAIN_SERIALIZABLE(thom::UndecidedBox<4>)
THOM_PLAIN_SERIALIZABLE(thom::SearchStats)
THOM_PLAIN_SERIALIZABLE(thom::WorkItem)
THOM_PLAIN_SERIALIZABLE(thom::ItemResult)
THOM_PLAIN_SERIALIZABLE(thom::NodeRecord)
THOM_PLAIN_SERIALIZABLE(thom::CaseReport)
THOM_PLAIN_SERIALIZABLE(thom::InternalMotion)
THOM_PLAIN_SERIALIZABLE(thom::CellResolution)
THOM_PLAIN_SERIALIZABLE(thom::Unit)
THOM_PLAIN_SERIALIZABLE(thom::ItemOutcome)
THOM_PLAIN_SERIALIZABLE(thom::CellOutcome)
