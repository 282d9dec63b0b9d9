// Sutton and Barto's blocking
// and shortcut mazes (2nd ed., examples 8.2 and 8.3, figures 8.4 and 8.5),
// run step-wise as in the book: one long run of steps, the agent back at
// the start after each goal, cumulative reward (goals reached) counted per
// step. The blocking maze's gap moves from the right end of the wall to the
// left after 1000 of 3000 steps; the shortcut maze opens a second gap at the
// right end after 3000 of 6000. At the change every agent is told of an Om
// event (as a world model would report it): only the volitional rule reacts.
//
// Settings (the book does not give them for these figures): alpha 1 (the
// mazes are deterministic), gamma 0.95, epsilon 0.1, Dyna n = 10 and
// kappa = 1e-4 in the blocking maze, n = 50 and kappa = 1e-3 in the
// shortcut maze; volitional: spike 1, floor 0.1, x0.95 per episode.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/grid.h"
#include "learning/agent_factory.h"

namespace volohm::learning {

struct SuttonBartoMaze {
  std::string name;  // "blocking", "shortcut"
  std::vector<std::string> before, after;
  core::Cell start, goal;
  int change_step = 0;
  int total_steps = 0;
  AgentConfig agent;
};

std::vector<SuttonBartoMaze> SuttonBartoMazes();
// fixed (Q-learning with epsilon 0.1), dyna-q, dyna-q-plus, volitional.
std::string SuttonBartoDefaultAgents();

// Cumulative reward after each of the maze's steps.
std::vector<int> RunMazeStepwise(const SuttonBartoMaze& maze,
                                 const std::string& agent, uint64_t seed);

}  // namespace volohm::learning
