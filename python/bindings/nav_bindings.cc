// The subgoal navigation environment of any scenario for Python:
// `NavEnvCore` is one robot (navigation::SubgoalNavEnv over its own
// NavWorld): states are the abstract cells, actions the neighbours, and each
// step reports what the map saw (Om events, the belief's changed cells) and
// what went wrong (hazards, collisions).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/data_dir.h"
#include "core/parallel.h"
#include "core/rng.h"
#include "navigation/nav_world.h"
#include "navigation/scenario.h"
#include "navigation/subgoal_nav_env.h"
#include "python/bindings/bindings.h"

namespace volohm::python {
namespace {

namespace py = pybind11;
using navigation::SubgoalOutcome;

const char* StateName(mapping::CellState state) {
  switch (state) {
    case mapping::CellState::kFree:
      return "free";
    case mapping::CellState::kBlocked:
      return "blocked";
    default:
      return "unknown";
  }
}

class NavEnvCore {
 public:
  // `events_at_episode`: the scenario's events happen at the reset that
  // starts that episode (counted from a seeded reset); 0: when asked.
  NavEnvCore(const std::string& scenario, const std::string& data_dir,
             const navigation::SubgoalNavOptions& rewards,
             int events_at_episode)
      : scenario_(navigation::ResolveScenario(
            scenario, data_dir.empty() ? core::DefaultDataDir() : data_dir)),
        rewards_(rewards),
        events_at_episode_(events_at_episode) {
    rewards_.Validate();
    VOLOHM_THROW_UNLESS(events_at_episode >= 0,
                        "events_at_episode = " << events_at_episode
                                               << ", expected >= 1 (or none)");
  }

  // A new world (an empty belief, the scenario's truth) when `seed` is
  // given or none exists yet; the scenario's events when `apply_events`
  // asks or the episode count reaches `events_at_episode`; then the robot at
  // the start, and a scan (its Om events: TakeResetEvents).
  int Reset(std::optional<uint64_t> seed, bool apply_events = false) {
    VOLOHM_THROW_UNLESS(
        !apply_events || !world_ || seed || !world_->events_applied(),
        "the scenario's events were applied already");
    if (seed || !world_) {
      env_.reset();
      world_ = std::make_unique<navigation::NavWorld>(
          scenario_,
          core::DeriveSeed(seed.value_or(0), "python", "nav_env", 0));
      env_ = std::make_unique<navigation::SubgoalNavEnv>(*world_, rewards_);
      log_seen_ = 0;
      episodes_ = 0;
    }
    ++episodes_;
    if ((apply_events || episodes_ == events_at_episode_) &&
        !world_->events_applied()) {
      world_->ApplyEvents();
    }
    const int state = env_->Reset(rng_);
    reset_events_ = env_->TakeEvents();
    return state;
  }
  // The Om events the last reset's scan confirmed.
  py::list TakeResetEvents() {
    py::list events = Events(reset_events_);
    reset_events_.clear();
    return events;
  }

  // One step, without Python: what the vector environment collects.
  struct Stepped {
    learning::StepResult result;
    SubgoalOutcome outcome = SubgoalOutcome::kReached;
    bool collision = false;
    std::vector<mapping::OmEvent> events;
  };
  Stepped StepCore(int action) {
    VOLOHM_THROW_UNLESS(env_, "step() before reset(): call reset() first");
    VOLOHM_THROW_UNLESS(
        action >= 0 && action < env_->NumActions(),
        "action " << action << " is out of range; expected 0-"
                  << env_->NumActions() - 1 << " (left, down, right, up"
                  << (env_->NumActions() == 8 ? ", diagonals" : "") << ")");
    const long collisions = world_->collisions();
    Stepped s;
    s.result = env_->Step(action, rng_);
    s.outcome = env_->last_outcome();
    s.collision = world_->collisions() > collisions;
    s.events = env_->TakeEvents();
    return s;
  }

  // (state, reward, terminated, truncated, info).
  py::tuple Step(int action) {
    const Stepped s = StepCore(action);
    py::dict info;
    info["outcome"] = navigation::SubgoalOutcomeName(s.outcome);
    info["hazard"] = navigation::IsHazard(s.outcome);
    info["collision"] = s.collision;
    info["om_events"] = Events(s.events);
    info["belief_changes"] = Changes();
    info["time"] = world_->time();
    return py::make_tuple(s.result.state, s.result.reward, s.result.terminated,
                          s.result.truncated, info);
  }

  // The belief's abstract cells as an RGB image, `scale` pixels a cell:
  // unknown beige, free white, blocked blue-grey; start green, goal magenta,
  // the robot blue.
  py::array_t<uint8_t> Render(int scale) const {
    VOLOHM_THROW_UNLESS(world_, "render() before reset()");
    VOLOHM_THROW_UNLESS(scale >= 1 && scale <= 64,
                        "scale = " << scale << ", expected 1-64");
    const auto& cells = world_->abstraction().cells();
    const int rows = cells.rows(), cols = cells.cols();
    py::array_t<uint8_t> image({rows * scale, cols * scale, 3});
    auto px = image.mutable_unchecked<3>();
    const auto robot = world_->CellAt(world_->position());
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        const core::Cell cell{r, c};
        std::array<uint8_t, 3> rgb = {240, 228, 200};
        if (cells.at(cell) == mapping::CellState::kFree) rgb = {252, 252, 252};
        if (cells.at(cell) == mapping::CellState::kBlocked) {
          rgb = {130, 150, 190};
        }
        if (cell == scenario_.start) rgb = {0, 160, 0};
        if (cell == world_->goal()) rgb = {200, 0, 200};
        if (robot && cell == *robot) rgb = {31, 119, 180};
        for (int y = 0; y < scale; ++y) {
          for (int x = 0; x < scale; ++x) {
            for (int k = 0; k < 3; ++k) {
              px(r * scale + y, c * scale + x, k) = rgb[k];
            }
          }
        }
      }
    }
    return image;
  }

  int n_states() const { return scenario_.rows * scenario_.cols; }
  int n_actions() const { return scenario_.eight_connected ? 8 : 4; }
  int rows() const { return scenario_.rows; }
  int cols() const { return scenario_.cols; }
  int max_steps() const { return scenario_.max_steps; }
  bool events_applied() const { return world_ && world_->events_applied(); }

 private:
  // The Om events confirmed since the last step: per event, its cells as
  // (row, col, "blocked" or "free").
  static py::list Events(const std::vector<mapping::OmEvent>& confirmed) {
    py::list events;
    for (const mapping::OmEvent& e : confirmed) {
      py::list cells;
      for (const mapping::CellChange& c : e.cells) {
        cells.append(py::make_tuple(c.cell.row, c.cell.col,
                                    c.blocked ? "blocked" : "free"));
      }
      events.append(cells);
    }
    return events;
  }
  // The belief's abstract cells that took a new state since the last call.
  py::list Changes() {
    py::list changes;
    const auto& log = world_->belief_log();
    for (; log_seen_ < log.size(); ++log_seen_) {
      const navigation::BeliefCellChange& c = log[log_seen_];
      changes.append(
          py::make_tuple(c.cell.row, c.cell.col, StateName(c.state)));
    }
    return changes;
  }

  navigation::NavScenario scenario_;
  navigation::SubgoalNavOptions rewards_;
  int events_at_episode_;
  int episodes_ = 0;
  std::vector<mapping::OmEvent> reset_events_;
  core::Rng rng_{0};  // SubgoalNavEnv draws none
  std::unique_ptr<navigation::NavWorld> world_;
  std::unique_ptr<navigation::SubgoalNavEnv> env_;
  size_t log_seen_ = 0;
};

// n robots in one scenario stepped in one call, on up to `threads` threads
// (each robot is its own world: the results do not depend on the count),
// with Gymnasium's vector autoreset NEXT_STEP.
class VecNavEnvCore {
 public:
  VecNavEnvCore(int n, const std::string& scenario, const std::string& data_dir,
                const navigation::SubgoalNavOptions& rewards,
                int events_at_episode, int threads)
      : threads_(threads) {
    VOLOHM_THROW_UNLESS(n >= 1, "num_envs = " << n << ", expected >= 1");
    VOLOHM_THROW_UNLESS(threads >= 1,
                        "threads = " << threads << ", expected >= 1");
    for (int i = 0; i < n; ++i) {
      envs_.push_back(std::make_unique<NavEnvCore>(scenario, data_dir, rewards,
                                                   events_at_episode));
    }
    ended_.assign(n, 0);
  }
  int size() const { return static_cast<int>(envs_.size()); }
  NavEnvCore& env(int i) { return *envs_.at(i); }

  py::array_t<int64_t> Reset(const std::vector<uint64_t>& seeds) {
    VOLOHM_THROW_UNLESS(seeds.empty() || seeds.size() == envs_.size(),
                        "seed: got " << seeds.size() << " seeds for "
                                     << envs_.size() << " environments");
    py::array_t<int64_t> obs(size());
    int64_t* o = obs.mutable_data();
    {
      py::gil_scoped_release release;
      core::ParallelFor(size(), threads_, [&](int i) {
        o[i] = envs_[i]->Reset(seeds.empty() ? std::optional<uint64_t>()
                                             : seeds[i]);
        ended_[i] = 0;
      });
    }
    return obs;
  }

  // (obs, rewards, terminated, truncated, outcome codes, hazard, collision,
  // om_event): outcome -1 for a robot reset by autoreset.
  py::tuple Step(const py::array& actions) {
    const int n = size();
    const py::array_t<int64_t> a = IntegerActions(actions, n);
    const int64_t* act = a.data();
    for (int i = 0; i < n; ++i) {  // all checked before any robot moves
      VOLOHM_THROW_UNLESS(
          ended_[i] || (act[i] >= 0 && act[i] < envs_[i]->n_actions()),
          "actions[" << i << "] = " << act[i] << " is out of range; expected 0-"
                     << envs_[i]->n_actions() - 1);
    }
    py::array_t<int64_t> obs(n);
    py::array_t<double> rewards(n);
    py::array_t<bool> terminated(n), truncated(n), hazard(n), collision(n),
        om_event(n);
    py::array_t<int8_t> outcome(n);
    int64_t* o = obs.mutable_data();
    double* r = rewards.mutable_data();
    bool *te = terminated.mutable_data(), *tr = truncated.mutable_data(),
         *hz = hazard.mutable_data(), *co = collision.mutable_data(),
         *om = om_event.mutable_data();
    int8_t* oc = outcome.mutable_data();
    {
      py::gil_scoped_release release;
      core::ParallelFor(n, threads_, [&](int i) {
        if (ended_[i]) {
          o[i] = envs_[i]->Reset(std::nullopt);
          r[i] = 0;
          te[i] = tr[i] = hz[i] = co[i] = om[i] = false;
          oc[i] = -1;
          ended_[i] = 0;
          return;
        }
        const NavEnvCore::Stepped s =
            envs_[i]->StepCore(static_cast<int>(act[i]));
        o[i] = s.result.state;
        r[i] = s.result.reward;
        te[i] = s.result.terminated;
        tr[i] = s.result.truncated;
        hz[i] = navigation::IsHazard(s.outcome);
        co[i] = s.collision;
        om[i] = !s.events.empty();
        oc[i] = static_cast<int8_t>(s.outcome);
        ended_[i] = te[i] || tr[i];
      });
    }
    return py::make_tuple(obs, rewards, terminated, truncated, outcome, hazard,
                          collision, om_event);
  }

 private:
  int threads_;
  std::vector<std::unique_ptr<NavEnvCore>> envs_;
  std::vector<uint8_t> ended_;
};

}  // namespace

void BindNavigation(py::module_& m) {
  py::class_<navigation::SubgoalNavOptions>(m, "NavRewards")
      .def(py::init<>())
      .def_readwrite("goal", &navigation::SubgoalNavOptions::goal_reward)
      .def_readwrite("hazard", &navigation::SubgoalNavOptions::hazard_reward)
      .def_readwrite("step", &navigation::SubgoalNavOptions::step_reward);
  py::class_<NavEnvCore>(m, "NavEnvCore")
      .def(py::init<const std::string&, const std::string&,
                    const navigation::SubgoalNavOptions&, int>(),
           py::arg("scenario"), py::arg("data_dir"), py::arg("rewards"),
           py::arg("events_at_episode"))
      .def("reset", &NavEnvCore::Reset, py::arg("seed") = py::none(),
           py::arg("apply_events") = false)
      .def("take_reset_events", &NavEnvCore::TakeResetEvents)
      .def("step", &NavEnvCore::Step, py::arg("action"))
      .def("render", &NavEnvCore::Render, py::arg("scale") = 16)
      .def_property_readonly("n_states", &NavEnvCore::n_states)
      .def_property_readonly("n_actions", &NavEnvCore::n_actions)
      .def_property_readonly("rows", &NavEnvCore::rows)
      .def_property_readonly("cols", &NavEnvCore::cols)
      .def_property_readonly("max_steps", &NavEnvCore::max_steps)
      .def_property_readonly("events_applied", &NavEnvCore::events_applied);
  py::class_<VecNavEnvCore>(m, "VecNavEnvCore")
      .def(py::init<int, const std::string&, const std::string&,
                    const navigation::SubgoalNavOptions&, int, int>(),
           py::arg("num_envs"), py::arg("scenario"), py::arg("data_dir"),
           py::arg("rewards"), py::arg("events_at_episode"), py::arg("threads"))
      .def("reset", &VecNavEnvCore::Reset, py::arg("seeds"))
      .def("step", &VecNavEnvCore::Step, py::arg("actions"))
      .def(
          "env",
          [](VecNavEnvCore& v, int i) -> NavEnvCore& { return v.env(i); },
          py::return_value_policy::reference_internal)
      .def_property_readonly("num_envs", &VecNavEnvCore::size);
  py::list names;
  for (const SubgoalOutcome o :
       {SubgoalOutcome::kReached, SubgoalOutcome::kGoal,
        SubgoalOutcome::kOffGrid, SubgoalOutcome::kKnownBlocked,
        SubgoalOutcome::kInfeasible, SubgoalOutcome::kCollision}) {
    names.append(navigation::SubgoalOutcomeName(o));
  }
  m.attr("nav_outcome_names") = names;
}

}  // namespace volohm::python
