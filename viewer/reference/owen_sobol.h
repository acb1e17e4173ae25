// The reference's light samples: the first two dimensions of Sobol's sequence (a
// (0, 2)-sequence in base 2: its first 2^m points are a (0, m, 2)-net, one point in every
// dyadic box of area 2^-m), each pixel's copy Owen-scrambled by a hash (Burley, "Practical
// Hash-based Owen Scrambling", JCGT 9(4), 2020, after Laine and Karras 2011). Every point
// is uniform over the square, so the estimate is unbiased at any count; the points are
// stratified at every count, not only at squares as a jittered grid is, so the error falls
// with the count (a grid of 22 x 24 strata for 512 rays left 16 empty and gave a larger
// error than 16 x 16 for 256).
#pragma once

#include <cstdint>
#include <utility>

namespace wedge::viewer {

/// One pixel's scrambled sequence: its two dimensions' scramble seeds, hashed once from
/// the pixel's seed.
class OwenSobol {
 public:
  /// The sequence of the pixel whose scramble is `seed`.
  explicit OwenSobol(std::uint32_t seed);
  /// Sample `index`, in [0, 1)^2.
  std::pair<double, double> operator()(std::uint32_t index) const;

 private:
  std::uint32_t first_seed_, second_seed_;
};

}  // namespace wedge::viewer
