#include "learning/sutton_barto.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "core/check.h"
#include "core/rng.h"
#include "core/text_table.h"
#include "learning/maze_env.h"

namespace volohm::learning {
namespace {

std::vector<std::string> Maze(const std::string& wall) {
  return {".........", ".........", ".........",
          wall,        ".........", "........."};
}

AgentConfig MazeAgentConfig(int planning_steps, double kappa) {
  AgentConfig config;
  config.learner.alpha = 1.0;
  config.learner.gamma = 0.95;
  config.fixed.epsilon = 0.1;
  config.dyna_epsilon = 0.1;
  config.dyna.planning_steps = planning_steps;
  config.dyna.kappa = kappa;
  config.volitional.trigger = VolitionalTrigger::kOmEvent;
  config.volitional.spike = 1.0;
  config.volitional.floor = 0.1;
  config.volitional.factor = 0.95;
  return config;
}

}  // namespace

std::vector<SuttonBartoMaze> SuttonBartoMazes() {
  SuttonBartoMaze blocking;
  blocking.name = "blocking";
  blocking.before = Maze("########.");
  blocking.after = Maze(".########");
  blocking.start = {5, 3};
  blocking.goal = {0, 8};
  blocking.change_step = 1000;
  blocking.total_steps = 3000;
  blocking.agent = MazeAgentConfig(10, 1e-4);
  SuttonBartoMaze shortcut;
  shortcut.name = "shortcut";
  shortcut.before = Maze(".########");
  shortcut.after = Maze(".#######.");
  shortcut.start = {5, 3};
  shortcut.goal = {0, 8};
  shortcut.change_step = 3000;
  shortcut.total_steps = 6000;
  shortcut.agent = MazeAgentConfig(50, 1e-3);
  return {blocking, shortcut};
}

std::string SuttonBartoDefaultAgents() {
  return "fixed,dyna-q,dyna-q-plus,volitional";
}

std::vector<int> RunMazeStepwise(const SuttonBartoMaze& maze,
                                 const std::string& agent_name, uint64_t seed) {
  MazeEnv env(maze.before, maze.start, maze.goal);
  Agent agent =
      MakeAgent(agent_name, env.NumStates(), env.NumActions(), maze.agent);
  core::Rng rng(seed);
  std::vector<int> cumulative;
  cumulative.reserve(maze.total_steps);
  int total = 0;
  EpisodeOutcome episode;
  agent.BeginEpisode(rng);
  int state = env.Reset(rng);
  for (int step = 0; step < maze.total_steps; ++step) {
    if (step == maze.change_step) {
      env.SetWalls(maze.after);
      agent.OnOmEvent();
    }
    const int action = agent.Act(state, rng);
    const StepResult r = env.Step(action, rng);
    agent.Learn(state, action, r.reward, r.state, r.terminated, rng);
    total += static_cast<int>(r.reward);
    episode.episode_return += r.reward;
    ++episode.steps;
    cumulative.push_back(total);
    state = r.state;
    if (r.terminated) {
      agent.EndEpisode(episode);
      episode = {};
      agent.BeginEpisode(rng);
      state = env.Reset(rng);
    }
  }
  return cumulative;
}

}  // namespace volohm::learning
