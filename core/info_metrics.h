// Information-theoretic metrics: Shannon entropy and plug-in mutual information
// in bits, and sample entropy SampEn(m, r) in nats (Richman and Moorman 2000).
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <vector>

#include "core/serialize.h"

namespace volohm::core {

// Shannon entropy, in bits, of the distribution proportional to `counts`
// (non-negative; zeros contribute nothing). 0 for an all-zero vector.
double EntropyBits(const std::vector<double>& counts);

// Plug-in estimate of I(X;Y) in bits from a joint count table laid out
// row-major as joint[x * num_y + y]. 0 when the table is empty.
double MutualInformationBits(const std::vector<double>& joint, int num_x,
                             int num_y);

// I(X;Y) in bits of paired observations x[i], y[i] with 0 <= x < num_x, 0 <= y
// < num_y.
double MutualInformationBits(const std::vector<int>& x,
                             const std::vector<int>& y, int num_x, int num_y);

// The policy entropy of a behaviour: the plug-in conditional entropy H(A | S),
// in bits, of the (state, action) pairs of the last `window_episodes`
// episodes. It is high while a learner's choices in a state still vary from
// visit to visit (exploration, or greedy actions that keep changing), and
// falls as its policy settles. A window of zero pairs gives 0.
class PolicyEntropyWindow {
 public:
  PolicyEntropyWindow(int num_states, int num_actions, int window_episodes);
  void Add(int state, int action);
  // Closes the current episode, dropping the oldest one beyond the window.
  void EndEpisode();
  // Forgets every episode (at an Om event, so that the post-event trace sees
  // post-event behaviour only).
  void Clear();
  // Recomputes the entropy of the states whose counts changed since the last
  // call only (a learner's episode touches few), hence not const.
  double Bits();

 private:
  int num_actions_;
  int window_episodes_;
  std::vector<double> counts_;             // [state * num_actions + action]
  std::vector<double> state_counts_;       // [state]
  std::deque<std::vector<int>> episodes_;  // pair indices, oldest first
  double total_ = 0;
  // H(A | S = s) in bits as of the last Bits(), and whether s's counts have
  // changed since.
  std::vector<double> state_bits_;
  std::vector<uint8_t> stale_;
  std::vector<double> row_;  // scratch: one state's counts
};

enum class ToleranceRule {
  kAbsolute,      // tolerance = r
  kSdPopulation,  // tolerance = r * SD with divisor N (antropy, EntropyHub
                  // Python)
  kSdSample,      // tolerance = r * SD with divisor N - 1 (nolds, EntropyHub
                  // MATLAB)
};

// Their names in a config: sd-population, sd-sample, absolute.
const EnumNames<ToleranceRule>& ToleranceRuleNames();

enum class MatchComparison {
  kStrict,     // |x_i - x_j| < tolerance (PhysioNet sampen.c, nolds, antropy's
               // Numba path)
  kInclusive,  // |x_i - x_j| <= tolerance (EntropyHub, antropy's KD-tree path)
};
// Their names in a config: strict, inclusive.
const EnumNames<MatchComparison>& MatchComparisonNames();

inline constexpr int kMaxSampleEntropyM = 64;

struct SampleEntropyOptions {
  int m = 2;       // template length, >= 0
  double r = 0.2;  // tolerance factor, > 0 (see `tolerance`)
  ToleranceRule tolerance = ToleranceRule::kSdPopulation;
  MatchComparison comparison = MatchComparison::kStrict;

  // Throws InputError naming the field, its value and the rule.
  void Validate() const;
};

struct SampleEntropyResult {
  double value = 0;      // -ln(A / B); +inf when A == 0 < B; NaN when B == 0
  int64_t a = 0;         // pairs of (m+1)-templates within tolerance
  int64_t b = 0;         // pairs of m-templates within tolerance
  double tolerance = 0;  // the absolute tolerance used
  bool defined() const { return a > 0 && b > 0; }
};

// SampEn(m, r) with the Richman-Moorman convention: both counts use the same N
// - m template starts, self-matches are excluded, and the distance is
// Chebyshev. Integer-valued sequences whose tolerance admits only exact matches
// (actions, say) are counted in O(N log N) by sorting templates; any other
// sequence takes the exact O(N^2) pair count.
SampleEntropyResult SampleEntropy(const std::vector<double>& x,
                                  const SampleEntropyOptions& options);

// The longest window a SlidingSampleEntropy keeps (its ring is allocated
// whole).
inline constexpr int kMaxSampleEntropyWindow = 1 << 20;

// SampEn over the last `window` of a stream of integers (actions), kept up
// to date as values come and go: the exact-match counts are updated
// incrementally (a value's arrival completes one template, the oldest
// value's departure retires one), so Result() costs the window's standard
// deviation instead of a sort. It equals SampleEntropy of the window bit for
// bit; a window whose tolerance admits more than exact matches is handed to
// SampleEntropy itself.
class SlidingSampleEntropy {
 public:
  SlidingSampleEntropy(int window, const SampleEntropyOptions& options);
  void Push(int value);
  int size() const { return values_.size(); }
  SampleEntropyResult Result() const;

 private:
  // Adds (direction 1) or retires (-1) the (m+1)-template at `start` of the
  // window and its m-prefix, with the pairs they make.
  void Count(int start, int direction);
  // Templates of values in [0, kSmall) with m + 1 <= kSmallLength (actions)
  // are counted in flat arrays by their base-kSmall code; any other value
  // moves the counts into maps keyed by the template.
  static constexpr int kSmall = 16, kSmallLength = 4;
  void UseMaps();
  // The window's values, oldest first, contiguous: a ring of `capacity`
  // slots whose every value is written twice, at its slot and one capacity
  // on, so that any `capacity` values in a row lie side by side.
  class Values {
   public:
    explicit Values(int capacity)
        : capacity_(capacity), slots_(2 * static_cast<size_t>(capacity)) {}
    // Every step pushes: no division (a push finds size_ < capacity_, so the
    // slot is below 2 capacity_).
    void push_back(int value) {
      int slot = head_ + size_;
      if (slot >= capacity_) slot -= capacity_;
      slots_[slot] = slots_[slot + capacity_] = value;
      ++size_;
    }
    void pop_front() {
      if (++head_ == capacity_) head_ = 0;
      --size_;
    }
    int size() const { return size_; }
    const int* begin() const { return slots_.data() + head_; }
    const int* end() const { return begin() + size_; }
    int operator[](int i) const { return begin()[i]; }

   private:
    int capacity_;
    std::vector<int> slots_;
    int head_ = 0, size_ = 0;
  };
  int window_;
  SampleEntropyOptions options_;
  Values values_;  // one more than the window while a value comes in
  bool flat_;
  std::vector<int64_t> flat_long_, flat_short_;
  std::map<std::vector<int>, int64_t> long_counts_, short_counts_;
  int64_t a_ = 0, b_ = 0;
};

}  // namespace volohm::core
