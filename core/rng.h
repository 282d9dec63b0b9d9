// The one random number generator of the project: xoshiro256** (Blackman and
// Vigna, 2018), seeded through splitmix64. It is passed explicitly (house style
// 7); nothing here is global.
#pragma once

#include <cstdint>
#include <string_view>

namespace volohm::core {

class Rng {
 public:
  explicit Rng(uint64_t seed);

  // Uniform over all 64-bit values.
  uint64_t NextU64() {
    const uint64_t result = RotateLeft(state_[1] * 5, 7) * 9;
    const uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = RotateLeft(state_[3], 45);
    return result;
  }

  // Uniform on [0, 1), with 53 random bits.
  double Uniform01() {
    return static_cast<double>(NextU64() >> 11) * 0x1.0p-53;
  }

  // Uniform on [low, high).
  double Uniform(double low, double high) {
    return low + (high - low) * Uniform01();
  }

  // Uniform over {0, ..., n - 1}; n > 0. Lemire's multiply-shift, without
  // modulo bias.
  uint32_t UniformInt(uint32_t n) {
    uint64_t product = (NextU64() >> 32) * n;
    if (static_cast<uint32_t>(product) < n) return UniformIntSlow(n, product);
    return static_cast<uint32_t>(product >> 32);
  }

  // True with probability p (p <= 0 never, p >= 1 always).
  bool Bernoulli(double p) { return Uniform01() < p; }

  // A standard normal deviate (Marsaglia's polar method).
  double Normal();

 private:
  // The rejection step of UniformInt, rarely taken.
  uint32_t UniformIntSlow(uint32_t n, uint64_t product);
  static uint64_t RotateLeft(uint64_t x, int k) {
    return (x << k) | (x >> (64 - k));
  }
  uint64_t state_[4];
};

// One step of splitmix64: a bijective 64-bit mixer.
uint64_t SplitMix64(uint64_t x);

// The seed of one trial, derived from (base seed, experiment, agent, trial).
// Independent of the order in which trials run and of the thread count.
uint64_t DeriveSeed(uint64_t base_seed, std::string_view experiment,
                    std::string_view agent, uint64_t trial);

}  // namespace volohm::core
