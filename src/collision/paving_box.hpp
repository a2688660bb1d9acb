// A box of the collision paving as the searches report it (plain data: MPI messages,
// checkpoints and the result file carry it).
#pragma once

#include <array>
#include <cstdint>

#include "arith/box.hpp"

namespace thom {

enum class PavingClass : std::int8_t {
  Free = 0,       // no pair collides at any joint point of the box
  Colliding = 1,  // some pair collides at every joint point of the box
  Undecided = 2,  // neither proved at the paving precision
};

struct PavingBox {
  Box<3> box;  // (θ1, θ2, θ3); θ1 = [0, 0] when θ1 drops out (2-D paving)
  PavingClass kind = PavingClass::Undecided;
  std::int8_t det_sign = 0;  // +1 / −1: det Df has this sign on the whole box; 0: may vanish
  // Colliding: the pairs proved colliding on the box; undecided: the pairs neither proved
  // free nor colliding. Bit p of word p / 64 stands for pair p.
  std::array<std::uint64_t, 2> pairs{};
};

}  // namespace thom
