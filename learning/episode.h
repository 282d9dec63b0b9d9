// One episode of an agent in a tabular environment. Templated on the
// environment so that a final class (FrozenLake) is stepped without virtual
// calls.
#pragma once

#include "core/rng.h"
#include "learning/agent.h"
#include "learning/environment.h"

namespace volohm::learning {

// Runs one episode and returns its outcome. `on_step(state, action)` sees every
// decision.
template <typename Env, typename OnStep>
EpisodeOutcome RunEpisode(Env& env, Agent& agent, core::Rng& rng,
                          OnStep&& on_step) {
  agent.BeginEpisode(rng);
  int state = env.Reset(rng);
  EpisodeOutcome outcome;
  while (true) {
    const int action = agent.Act(state, rng);
    const StepResult step = env.Step(action, rng);
    agent.Learn(state, action, step.reward, step.state, step.terminated, rng);
    on_step(state, action);
    outcome.episode_return += step.reward;
    ++outcome.steps;
    state = step.state;
    if (step.terminated || step.truncated) break;
  }
  agent.EndEpisode(outcome);
  return outcome;
}

template <typename Env>
EpisodeOutcome RunEpisode(Env& env, Agent& agent, core::Rng& rng) {
  return RunEpisode(env, agent, rng, [](int, int) {});
}

}  // namespace volohm::learning
