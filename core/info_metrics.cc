#include "core/info_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/check.h"

namespace volohm::core {

const EnumNames<ToleranceRule>& ToleranceRuleNames() {
  static const auto* names = new EnumNames<ToleranceRule>{
      {"sd-population", ToleranceRule::kSdPopulation},
      {"sd-sample", ToleranceRule::kSdSample},
      {"absolute", ToleranceRule::kAbsolute}};
  return *names;
}

const EnumNames<MatchComparison>& MatchComparisonNames() {
  static const auto* names = new EnumNames<MatchComparison>{
      {"strict", MatchComparison::kStrict},
      {"inclusive", MatchComparison::kInclusive}};
  return *names;
}

double EntropyBits(const std::vector<double>& counts) {
  double total = 0;
  for (const double c : counts) {
    VOLOHM_THROW_UNLESS(
        c >= 0 && std::isfinite(c),
        "entropy count " << c << " is invalid; expected a finite count >= 0");
    total += c;
  }
  if (total <= 0) return 0;
  double h = 0;
  for (const double c : counts) {
    if (c > 0) h -= (c / total) * std::log2(c / total);
  }
  return h;
}

double MutualInformationBits(const std::vector<double>& joint, int num_x,
                             int num_y) {
  VOLOHM_THROW_UNLESS(num_x > 0 && num_y > 0 &&
                          joint.size() == static_cast<size_t>(num_x) * num_y,
                      "joint table of " << joint.size()
                                        << " entries does not match " << num_x
                                        << "x" << num_y);
  std::vector<double> px(num_x, 0.0), py(num_y, 0.0);
  double total = 0;
  for (int x = 0; x < num_x; ++x) {
    for (int y = 0; y < num_y; ++y) {
      const double c = joint[x * num_y + y];
      VOLOHM_THROW_UNLESS(
          c >= 0 && std::isfinite(c),
          "joint count " << c << " is invalid; expected a finite count >= 0");
      px[x] += c;
      py[y] += c;
      total += c;
    }
  }
  if (total <= 0) return 0;
  double mi = 0;
  for (int x = 0; x < num_x; ++x) {
    for (int y = 0; y < num_y; ++y) {
      const double c = joint[x * num_y + y];
      if (c > 0) mi += (c / total) * std::log2(c * total / (px[x] * py[y]));
    }
  }
  return std::max(0.0, mi);
}

double MutualInformationBits(const std::vector<int>& x,
                             const std::vector<int>& y, int num_x, int num_y) {
  VOLOHM_THROW_UNLESS(x.size() == y.size(), "paired observations have "
                                                << x.size() << " and "
                                                << y.size()
                                                << " values; expected equal");
  std::vector<double> joint(static_cast<size_t>(num_x) * num_y, 0.0);
  for (size_t i = 0; i < x.size(); ++i) {
    VOLOHM_THROW_UNLESS(x[i] >= 0 && x[i] < num_x && y[i] >= 0 && y[i] < num_y,
                        "observation (" << x[i] << ", " << y[i]
                                        << ") lies outside [0, " << num_x
                                        << ") x [0, " << num_y << ")");
    joint[static_cast<size_t>(x[i]) * num_y + y[i]] += 1;
  }
  return MutualInformationBits(joint, num_x, num_y);
}

void SampleEntropyOptions::Validate() const {
  // Templates of m + 1 points are compared pairwise: m is a small embedding
  // dimension (2 is usual), never near the series' length.
  VOLOHM_THROW_UNLESS(m >= 0 && m <= kMaxSampleEntropyM,
                      "sampen m = " << m << " is invalid; expected 0 to "
                                    << kMaxSampleEntropyM);
  VOLOHM_THROW_UNLESS(
      std::isfinite(r) && r > 0,
      "sampen r = " << r << " is invalid; expected a finite r > 0");
}

namespace {

// The population SD divides by n, the sample SD by n - 1.
enum class SdDivisor { kPopulation, kSample };

// Of any range of numbers, in its order (a window's deque of actions gives
// the bits its copy as doubles would).
template <typename Range>
double StandardDeviationWithDivisor(const Range& x, SdDivisor divisor) {
  const double n = static_cast<double>(x.size());
  if (x.size() < 2) return 0;
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / n;
  double ss = 0;
  for (const auto value : x) {
    const double v = static_cast<double>(value);
    ss += (v - mean) * (v - mean);
  }
  return std::sqrt(ss / (divisor == SdDivisor::kSample ? n - 1 : n));
}

bool AllIntegers(const std::vector<double>& x) {
  return std::all_of(x.begin(), x.end(),
                     [](double v) { return std::floor(v) == v; });
}

// Pairs within runs of equal elements of a sorted range of n, where
// same_as_previous(t) tells whether element t equals element t - 1: a run of
// length k adds k(k-1)/2.
template <typename SameAsPrevious>
int64_t PairsInRuns(int n, SameAsPrevious same_as_previous) {
  int64_t pairs = 0, run = 1;
  for (int t = 1; t < n; ++t) {
    if (same_as_previous(t)) {
      ++run;
    } else {
      pairs += run * (run - 1) / 2;
      run = 1;
    }
  }
  return pairs + run * (run - 1) / 2;
}

// Exact-match counting. Each (m+1)-template is encoded as a base-k number of
// the ranks of its values (k distinct values); sorting the codes makes equal
// templates, and equal m-prefixes (code / k), contiguous. Returns false when
// the codes would not fit in 64 bits.
bool CountExactMatchesEncoded(const std::vector<double>& x, int m, int64_t& a,
                              int64_t& b) {
  std::vector<double> distinct(x);
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  const auto k = static_cast<uint64_t>(distinct.size());
  uint64_t limit = 1;
  for (int j = 0; j <= m; ++j) {
    if (limit > (uint64_t{1} << 62) / k) return false;
    limit *= k;
  }
  std::vector<uint64_t> rank(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    rank[i] = std::lower_bound(distinct.begin(), distinct.end(), x[i]) -
              distinct.begin();
  }
  const int n_templates = static_cast<int>(x.size()) - m;
  std::vector<uint64_t> codes(n_templates);
  for (int i = 0; i < n_templates; ++i) {
    uint64_t code = 0;
    for (int j = 0; j <= m; ++j) code = code * k + rank[i + j];
    codes[i] = code;
  }
  std::sort(codes.begin(), codes.end());
  a = PairsInRuns(n_templates, [&](int t) { return codes[t] == codes[t - 1]; });
  b = PairsInRuns(n_templates,
                  [&](int t) { return codes[t] / k == codes[t - 1] / k; });
  return true;
}

// Exact-match counting for any alphabet: sort template starts
// lexicographically.
void CountExactMatches(const std::vector<double>& x, int m, int64_t& a,
                       int64_t& b) {
  if (CountExactMatchesEncoded(x, m, a, b)) return;
  const int n_templates = static_cast<int>(x.size()) - m;
  std::vector<int> starts(n_templates);
  std::iota(starts.begin(), starts.end(), 0);
  std::sort(starts.begin(), starts.end(), [&](int i, int j) {
    for (int k = 0; k <= m; ++k) {
      if (x[i + k] != x[j + k]) return x[i + k] < x[j + k];
    }
    return i < j;
  });
  const auto same_prefix = [&](int t, int length) {
    for (int k = 0; k < length; ++k) {
      if (x[starts[t - 1] + k] != x[starts[t] + k]) return false;
    }
    return true;
  };
  b = PairsInRuns(n_templates, [&](int t) { return same_prefix(t, m); });
  a = PairsInRuns(n_templates, [&](int t) { return same_prefix(t, m + 1); });
}

template <typename Within>
void CountPairs(const std::vector<double>& x, int m, Within within, int64_t& a,
                int64_t& b) {
  const int n_templates = static_cast<int>(x.size()) - m;
  a = 0;
  b = 0;
  for (int i = 0; i < n_templates; ++i) {
    for (int j = i + 1; j < n_templates; ++j) {
      int k = 0;
      while (k < m && within(x[i + k] - x[j + k])) ++k;
      if (k < m) continue;
      ++b;
      if (within(x[i + m] - x[j + m])) ++a;
    }
  }
}

}  // namespace

namespace {

// The absolute tolerance `options` gives for `x`.
template <typename Range>
double SampEnTolerance(const Range& x, const SampleEntropyOptions& options) {
  switch (options.tolerance) {
    case ToleranceRule::kSdPopulation:
      return options.r *
             StandardDeviationWithDivisor(x, SdDivisor::kPopulation);
    case ToleranceRule::kSdSample:
      return options.r * StandardDeviationWithDivisor(x, SdDivisor::kSample);
    default:
      return options.r;
  }
}

// Whether tolerance `t` admits only exact matches of integer values.
bool ExactMatchesOnlyOfIntegers(double t, const SampleEntropyOptions& options) {
  const bool strict = options.comparison == MatchComparison::kStrict;
  const bool exact_only = strict ? t <= 1.0 : t < 1.0;
  return exact_only && (strict ? t > 0 : t >= 0);
}

// Whether tolerance `t` admits only exact matches of `x`'s values.
bool ExactMatchesOnly(const std::vector<double>& x, double t,
                      const SampleEntropyOptions& options) {
  return ExactMatchesOnlyOfIntegers(t, options) && AllIntegers(x);
}

// -ln(A / B) of the counts, +inf or NaN where that is undefined.
void SetValue(SampleEntropyResult& result) {
  if (result.b == 0) {
    result.value = std::numeric_limits<double>::quiet_NaN();
  } else if (result.a == 0) {
    result.value = std::numeric_limits<double>::infinity();
  } else {
    result.value = -std::log(static_cast<double>(result.a) /
                             static_cast<double>(result.b));
  }
}

}  // namespace

SampleEntropyResult SampleEntropy(const std::vector<double>& x,
                                  const SampleEntropyOptions& options) {
  options.Validate();
  for (const double v : x) {
    VOLOHM_THROW_UNLESS(std::isfinite(v),
                        "sampen input value " << v << " is not finite");
  }
  SampleEntropyResult result;
  result.tolerance = SampEnTolerance(x, options);
  if (static_cast<int>(x.size()) > options.m + 1) {
    const double t = result.tolerance;
    if (ExactMatchesOnly(x, t, options)) {
      CountExactMatches(x, options.m, result.a, result.b);
    } else if (options.comparison == MatchComparison::kStrict) {
      CountPairs(
          x, options.m, [t](double d) { return std::fabs(d) < t; }, result.a,
          result.b);
    } else {
      CountPairs(
          x, options.m, [t](double d) { return std::fabs(d) <= t; }, result.a,
          result.b);
    }
  }
  SetValue(result);
  return result;
}

namespace {

int CheckedWindow(int window) {
  VOLOHM_THROW_UNLESS(window >= 1 && window <= kMaxSampleEntropyWindow,
                      "sampen window = " << window << ", expected 1 to "
                                         << kMaxSampleEntropyWindow);
  return window;
}

}  // namespace

SlidingSampleEntropy::SlidingSampleEntropy(int window,
                                           const SampleEntropyOptions& options)
    : window_(CheckedWindow(window)),
      options_(options),
      values_(window_ + 1),
      flat_(options.m + 1 <= kSmallLength) {
  options_.Validate();
  if (flat_) {
    int codes = 1;
    for (int k = 0; k < options_.m; ++k) codes *= kSmall;
    flat_short_.assign(codes, 0);
    flat_long_.assign(static_cast<size_t>(codes) * kSmall, 0);
  }
}

void SlidingSampleEntropy::UseMaps() {
  // Recount what the window holds, template by template, into the maps.
  flat_ = false;
  flat_long_.clear();
  flat_short_.clear();
  a_ = b_ = 0;
  for (int start = 0; start + options_.m + 1 <= size(); ++start) {
    Count(start, 1);
  }
}

void SlidingSampleEntropy::Push(int value) {
  if (flat_ && (value < 0 || value >= kSmall)) {
    values_.push_back(value);  // not counted yet: UseMaps counts the window
    if (size() > window_) values_.pop_front();
    UseMaps();
    return;
  }
  values_.push_back(value);
  const int n = size(), m = options_.m;
  // The template whose (m+1)-th value just came is complete: it counts.
  if (n >= m + 1) Count(n - m - 1, 1);
  if (n > window_) {
    // The oldest value's template (counted once the window held m + 1
    // values) leaves with it.
    if (n >= m + 1) Count(0, -1);
    values_.pop_front();
  }
}

void SlidingSampleEntropy::Count(int start, int direction) {
  if (flat_) {
    size_t code = 0;
    for (int k = 0; k < options_.m; ++k)
      code = code * kSmall + values_[start + k];
    int64_t& short_count = flat_short_[code];
    int64_t& long_count =
        flat_long_[code * kSmall + values_[start + options_.m]];
    if (direction > 0) {
      b_ += short_count++;
      a_ += long_count++;
    } else {
      b_ -= --short_count;
      a_ -= --long_count;
    }
    return;
  }
  std::vector<int> key(values_.begin() + start,
                       values_.begin() + start + options_.m + 1);
  const auto count = [direction](std::map<std::vector<int>, int64_t>& counts,
                                 const std::vector<int>& k, int64_t& pairs) {
    int64_t& c = counts[k];
    if (direction > 0) {
      pairs += c++;
    } else {
      pairs -= --c;
      if (c == 0) counts.erase(k);
    }
  };
  count(long_counts_, key, a_);
  key.pop_back();
  count(short_counts_, key, b_);
}

SampleEntropyResult SlidingSampleEntropy::Result() const {
  // The window's values are integers: read in place unless a tolerance that
  // admits near matches needs the whole count.
  SampleEntropyResult result;
  result.tolerance = SampEnTolerance(values_, options_);
  if (size() > options_.m + 1) {
    if (!ExactMatchesOnlyOfIntegers(result.tolerance, options_)) {
      return SampleEntropy(std::vector<double>(values_.begin(), values_.end()),
                           options_);
    }
    // The window's N - m templates are exactly those counted.
    result.a = a_;
    result.b = b_;
  }
  SetValue(result);
  return result;
}

PolicyEntropyWindow::PolicyEntropyWindow(int num_states, int num_actions,
                                         int window_episodes)
    : num_actions_(num_actions),
      window_episodes_(window_episodes),
      counts_(static_cast<size_t>(num_states) * num_actions, 0.0),
      state_counts_(num_states, 0.0),
      episodes_(1),
      state_bits_(num_states, 0.0),
      stale_(num_states, 1) {
  VOLOHM_THROW_UNLESS(num_states > 0 && num_actions > 0,
                      "policy entropy: needs states and actions, got "
                          << num_states << " x " << num_actions);
  VOLOHM_THROW_UNLESS(window_episodes > 0,
                      "policy entropy: the window must be > 0 episodes, got "
                          << window_episodes);
}

void PolicyEntropyWindow::Add(int state, int action) {
  VOLOHM_DEMAND(state >= 0 && state < static_cast<int>(state_counts_.size()));
  VOLOHM_DEMAND(action >= 0 && action < num_actions_);
  const int pair = state * num_actions_ + action;
  counts_[pair] += 1;
  state_counts_[state] += 1;
  stale_[state] = 1;
  total_ += 1;
  episodes_.back().push_back(pair);
}

void PolicyEntropyWindow::EndEpisode() {
  // The episode that leaves lends its storage to the next one.
  std::vector<int> next;
  while (static_cast<int>(episodes_.size()) > window_episodes_) {
    for (const int pair : episodes_.front()) {
      counts_[pair] -= 1;
      state_counts_[pair / num_actions_] -= 1;
      stale_[pair / num_actions_] = 1;
      total_ -= 1;
    }
    next = std::move(episodes_.front());
    episodes_.pop_front();
  }
  next.clear();
  episodes_.push_back(std::move(next));
}

void PolicyEntropyWindow::Clear() {
  std::fill(counts_.begin(), counts_.end(), 0.0);
  std::fill(state_counts_.begin(), state_counts_.end(), 0.0);
  std::fill(stale_.begin(), stale_.end(), 1);
  episodes_.assign(1, {});
  total_ = 0;
}

double PolicyEntropyWindow::Bits() {
  if (total_ <= 0) return 0;
  double bits = 0;
  for (size_t s = 0; s < state_counts_.size(); ++s) {
    if (state_counts_[s] <= 0) continue;
    if (stale_[s]) {
      row_.assign(counts_.begin() + s * num_actions_,
                  counts_.begin() + (s + 1) * num_actions_);
      state_bits_[s] = EntropyBits(row_);
      stale_[s] = 0;
    }
    bits += state_counts_[s] / total_ * state_bits_[s];
  }
  return bits;
}

}  // namespace volohm::core
