#include "search/pair_test.hpp"

namespace thom {
namespace {

// The singular part of a box and an enclosure of its image; false when there is none.
bool singular_image(const SingularCover& cover, const MapReadings& map, const Box<2>& box, Box<2>& image,
                    const Deviations* deviation) {
  const SingularCover::Query q = cover.query(box);
  if (!q.touches) return false;
  image = q.image;
  if (std::max(width(box(0)), width(box(1))) > 4.0 * cover.leaf_size()) return true;
  Interval sigma;
  IVector<2> f;
  map.sigma_and_image(box, sigma, f, deviation);
  if (!contains_zero(sigma)) return false;
  return box_intersect<2>(image, f, image);
}

}  // namespace

bool pair_excluded(const SingularCover& cover, const MapReadings& map, const Box<2>& a, const Box<2>& b,
                   const Deviations* deviation) {
  Box<2> fa, fb;
  if (!singular_image(cover, map, a, fa, deviation) || !singular_image(cover, map, b, fb, deviation)) return true;
  return !box_overlaps<2>(fa, fb);
}

}  // namespace thom
