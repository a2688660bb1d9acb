// Messages between the master (rank 0) and the workers; mpi/PROTOCOL.md describes the
// protocol (batches, prefetch, budget cuts, donations, checkpoints, termination, worker
// death).
//
//   worker → master: Hello (at start: ready for work), Results (the outcomes of units
//                    run, in the order the units were sent), Donation (answer to
//                    DonateAsk), Progress (every few seconds of a long unit).
//   master → worker: Work (a batch of units), DonateAsk (give up half of your pending
//                    boxes), Stop.
//
// Every DonateAsk gets exactly one Donation back, possibly empty, so the master knows
// when nothing is in flight; a worker sends the outcomes it holds before a Donation, so
// a Donation always concerns the oldest unit the master has no outcome for.
#pragma once

#include <string>
#include <vector>

#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>

#include "io/run_record.hpp"
#include "mpi/driver/work_units.hpp"
#include "mpi/serialization.hpp"

namespace thom::protocol {

enum Tag : int { kHello = 1, kWork, kResults, kDonateAsk, kDonation, kProgress, kStop };

struct Hello {
  int pid = 0;
  std::string host;
  template <class Ar>
  void serialize(Ar& ar, unsigned) { ar & pid & host; }
};

/// A unit of work with what a worker needs to build its cell's analysis.
struct UnitOrder {
  Unit unit;
  Parameters params;                // the cell's parameter box
  CellRole role = CellRole::Sweep;  // a verification design is searched with its own settings
  int depth = 0;                    // the cell's refinement depth (leaf_precision at the last)
  bool retried = false;             // a leaf searched again (retry_precision)
  template <class Ar>
  void serialize(Ar& ar, unsigned) { ar & unit & params & role & depth & retried; }
};

/// A batch: the worker runs the units in order.
struct Work {
  std::vector<UnitOrder> units;
  template <class Ar>
  void serialize(Ar& ar, unsigned) { ar & units; }
};

/// What came of one unit: an item's outcome (its rest non-empty when cut at the budget)
/// or a whole cell's.
struct Outcome {
  Unit::Kind kind = Unit::Kind::Item;
  ItemOutcome item;
  CellOutcome cell;
  template <class Ar>
  void serialize(Ar& ar, unsigned) {
    ar & kind;
    if (kind == Unit::Kind::Item) ar & item;
    else ar & cell;
  }
};

struct Results {
  std::vector<Outcome> outcomes;
  template <class Ar>
  void serialize(Ar& ar, unsigned) { ar & outcomes; }
};

struct Donation {
  ItemResult partial;           // conclusions of the item so far
  std::vector<FlatBox> given;   // boxes for another worker (empty: nothing donated)
  std::vector<FlatBox> kept;    // boxes this worker continues with
  template <class Ar>
  void serialize(Ar& ar, unsigned) {
    ar & partial;
    boost::serialization::serialize_boxes(ar, given);
    boost::serialization::serialize_boxes(ar, kept);
  }
};

struct Progress {
  std::uint64_t boxes = 0;    // boxes processed in the current unit so far
  std::uint64_t pending = 0;  // boxes on its stack
  template <class Ar>
  void serialize(Ar& ar, unsigned) { ar & boxes & pending; }
};

}  // namespace thom::protocol

THOM_PLAIN_SERIALIZABLE(thom::protocol::Hello)
THOM_PLAIN_SERIALIZABLE(thom::protocol::UnitOrder)
THOM_PLAIN_SERIALIZABLE(thom::protocol::Work)
THOM_PLAIN_SERIALIZABLE(thom::protocol::Outcome)
THOM_PLAIN_SERIALIZABLE(thom::protocol::Results)
THOM_PLAIN_SERIALIZABLE(thom::protocol::Donation)
THOM_PLAIN_SERIALIZABLE(thom::protocol::Progress)
