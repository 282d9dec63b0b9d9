#include "learning/local_volitional_rule.h"

#include <algorithm>

#include "core/check.h"

namespace volohm::learning {

LocalVolitionalRule::LocalVolitionalRule(int num_states,
                                         const VolitionalOptions& options)
    : inner_(options), floor_(options.floor), near_(num_states, true) {}

void LocalVolitionalRule::SpikeEverywhere() {
  std::fill(near_.begin(), near_.end(), true);
  triggers_seen_ = inner_.triggers();
}

void LocalVolitionalRule::OnOmEvent() {
  inner_.OnOmEvent();
  if (inner_.triggers() > triggers_seen_) SpikeEverywhere();
}

void LocalVolitionalRule::OnOmEventAt(const std::vector<int>& states) {
  inner_.OnOmEvent();
  if (inner_.triggers() == triggers_seen_) return;  // refractory: no spike
  triggers_seen_ = inner_.triggers();
  std::fill(near_.begin(), near_.end(), false);
  for (int s : states) {
    VOLOHM_DEMAND(s >= 0 && s < static_cast<int>(near_.size()));
    near_[s] = true;
  }
}

}  // namespace volohm::learning
