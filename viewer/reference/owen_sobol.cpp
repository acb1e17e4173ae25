#include "viewer/reference/owen_sobol.h"

namespace wedge::viewer {

namespace {

std::uint32_t reverse_bits(std::uint32_t x) {
  x = (x << 16) | (x >> 16);
  x = ((x & 0x00ff00ffu) << 8) | ((x & 0xff00ff00u) >> 8);
  x = ((x & 0x0f0f0f0fu) << 4) | ((x & 0xf0f0f0f0u) >> 4);
  x = ((x & 0x33333333u) << 2) | ((x & 0xccccccccu) >> 2);
  x = ((x & 0x55555555u) << 1) | ((x & 0xaaaaaaaau) >> 1);
  return x;
}

// Sobol's second dimension: the direction numbers of the primitive polynomial x + 1,
// v_0 = 2^31 and v_j = v_(j-1) xor (v_(j-1) >> 1), xored over the index's set bits.
std::uint32_t sobol_second(std::uint32_t index) {
  std::uint32_t x = 0;
  for (std::uint32_t v = 1u << 31; index != 0; index >>= 1, v ^= v >> 1)
    if (index & 1u) x ^= v;
  return x;
}

// Burley's hash, a permutation of the bit-reversed value that only ever changes a bit
// from the bits below it: on the reversed value, Owen's nested uniform scramble.
std::uint32_t laine_karras_permutation(std::uint32_t x, std::uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

std::uint32_t nested_uniform_scramble(std::uint32_t x, std::uint32_t seed) {
  return reverse_bits(laine_karras_permutation(reverse_bits(x), seed));
}

// A 32-bit hash (the PCG output permutation) to derive each dimension's seed.
std::uint32_t hash(std::uint32_t x) {
  x = x * 747796405u + 2891336453u;
  x = ((x >> ((x >> 28u) + 4u)) ^ x) * 277803737u;
  return (x >> 22u) ^ x;
}

double unit(std::uint32_t bits) { return double(bits) * (1.0 / 4294967296.0); }

}  // namespace

OwenSobol::OwenSobol(std::uint32_t seed)
    : first_seed_(hash(seed)), second_seed_(hash(seed ^ 0x9e3779b9u)) {}

std::pair<double, double> OwenSobol::operator()(std::uint32_t index) const {
  const std::uint32_t first = reverse_bits(index);  // Sobol's first dimension: van der Corput
  return {unit(nested_uniform_scramble(first, first_seed_)),
          unit(nested_uniform_scramble(sobol_second(index), second_seed_))};
}

}  // namespace wedge::viewer
