#include "core/rng.h"

#include <cmath>

#include "core/check.h"

namespace volohm::core {

uint64_t SplitMix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

Rng::Rng(uint64_t seed) {
  uint64_t x = seed;
  for (uint64_t& word : state_) {
    x = SplitMix64(x);
    word = x;
  }
}

uint32_t Rng::UniformIntSlow(uint32_t n, uint64_t product) {
  VOLOHM_DEMAND(n > 0);
  const uint32_t threshold = static_cast<uint32_t>(-n) % n;
  while (static_cast<uint32_t>(product) < threshold)
    product = (NextU64() >> 32) * n;
  return static_cast<uint32_t>(product >> 32);
}

double Rng::Normal() {
  double u, v, s;
  do {
    u = Uniform(-1.0, 1.0);
    v = Uniform(-1.0, 1.0);
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  return u * std::sqrt(-2.0 * std::log(s) / s);
}

namespace {
// FNV-1a over the bytes of a name, so that seeds depend on names, not on list
// positions.
uint64_t HashName(std::string_view name) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}
}  // namespace

uint64_t DeriveSeed(uint64_t base_seed, std::string_view experiment,
                    std::string_view agent, uint64_t trial) {
  uint64_t h = SplitMix64(base_seed);
  h = SplitMix64(h ^ HashName(experiment));
  h = SplitMix64(h ^ HashName(agent));
  return SplitMix64(h ^ trial);
}

}  // namespace volohm::core
