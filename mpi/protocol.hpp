// Messages between the master (rank 0) and the workers.
//
//   worker → master: Hello (at start: ready for work), Result (item done: also a request
//                    for more), Donation (answer to DonateAsk), Progress (every few s).
//   master → worker: Item, DonateAsk (give up half of your pending boxes), Stop.
//
// Every DonateAsk gets exactly one Donation back, possibly empty (the worker was idle
// or had too little left), so the master knows when nothing is in flight.
#pragma once

#include <string>
#include <vector>

#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>

#include "io/run_record.hpp"
#include "mpi/serialization.hpp"

namespace thom::protocol {

enum Tag : int { kHello = 1, kItem, kResult, kDonateAsk, kDonation, kProgress, kStop };

struct Hello {
  int pid = 0;
  std::string host;
  template <class Ar>
  void serialize(Ar& ar, unsigned) { ar & pid & host; }
};

struct Item {
  WorkItem item;
  Parameters params;  // the item's parameter box (sweep cell)
  CellRole role = CellRole::Sweep;  // a verification design is searched with its own settings
  template <class Ar>
  void serialize(Ar& ar, unsigned) { ar & item & params & role; }
};

struct Donation {
  ItemResult partial;           // conclusions of the item so far
  std::vector<FlatBox> given;   // boxes for another worker (empty: nothing donated)
  std::vector<FlatBox> kept;    // boxes this worker continues with
  template <class Ar>
  void serialize(Ar& ar, unsigned) { ar & partial & given & kept; }
};

struct Progress {
  std::uint64_t boxes = 0;    // boxes processed in the current item so far
  std::uint64_t pending = 0;  // boxes on its stack
  template <class Ar>
  void serialize(Ar& ar, unsigned) { ar & boxes & pending; }
};

}  // namespace thom::protocol
