// The interface of a tabular episodic environment (house style 2).
#pragma once

#include "core/rng.h"

namespace volohm::learning {

struct StepResult {
  int state = 0;
  double reward = 0;
  bool terminated = false;  // reached an absorbing state (goal or hazard)
  bool truncated = false;   // hit the step cap without terminating
};

class Environment {
 public:
  virtual ~Environment() = default;
  // Starts an episode and returns the initial state.
  virtual int Reset(core::Rng& rng) = 0;
  virtual StepResult Step(int action, core::Rng& rng) = 0;
  virtual int NumActions() const = 0;
  virtual int NumStates() const = 0;
};

}  // namespace volohm::learning
