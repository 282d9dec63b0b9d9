// FrozenLake for Python: `FrozenLakeCore` steps one lake with the uniform
// draws of the caller's numpy generator (so that a Python environment follows
// Gymnasium's random stream exactly), `VecFrozenLakeCore` steps n lakes in
// one call, each with its own seeded stream, on numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/check.h"
#include "core/frozen_lake_map.h"
#include "core/rng.h"
#include "learning/frozen_lake.h"
#include "python/bindings/bindings.h"

namespace volohm::python {
namespace {

namespace py = pybind11;
using learning::FrozenLake;

// A lake from rows of S/F/H/G (Gymnasium's `desc`).
FrozenLake MakeLake(const std::vector<std::string>& desc, bool slippery,
                    double success_rate,
                    const std::array<double, 3>& reward_schedule) {
  std::string text;
  for (const std::string& row : desc) text += row + "\n";
  learning::FrozenLakeOptions options;
  options.slippery = slippery;
  options.success_rate = success_rate;
  options.reward_schedule = reward_schedule;
  return FrozenLake(core::ParseFrozenLakeMap(text, "desc"), options);
}

std::vector<std::string> Desc(const FrozenLake& lake) {
  std::vector<std::string> rows;
  for (int r = 0; r < lake.map().rows(); ++r) {
    std::string row;
    for (int c = 0; c < lake.map().cols(); ++c) {
      row += static_cast<char>(lake.map().at({r, c}));
    }
    rows.push_back(row);
  }
  return rows;
}

// n lakes stepped together, with Gymnasium's vector autoreset mode
// NEXT_STEP: the step after an episode ends resets that lake (its action is
// ignored, its reward 0) and returns the first observation.
class VecFrozenLake {
 public:
  VecFrozenLake(int n, const std::vector<std::string>& desc, bool slippery,
                double success_rate,
                const std::array<double, 3>& reward_schedule,
                int max_episode_steps)
      : max_episode_steps_(max_episode_steps) {
    VOLOHM_THROW_UNLESS(n >= 1, "num_envs = " << n << ", expected >= 1");
    VOLOHM_THROW_UNLESS(
        max_episode_steps >= 1,
        "max_episode_steps = " << max_episode_steps << ", expected >= 1");
    lakes_.reserve(n);
    for (int i = 0; i < n; ++i) {
      lakes_.push_back(MakeLake(desc, slippery, success_rate, reward_schedule));
    }
    rngs_.assign(n, core::Rng(0));
    ended_.assign(n, 0);
  }

  int size() const { return static_cast<int>(lakes_.size()); }

  // One stream per lake, from the caller's seeds.
  void Seed(const std::vector<uint64_t>& seeds) {
    VOLOHM_THROW_UNLESS(seeds.size() == lakes_.size(),
                        "seed: got " << seeds.size() << " seeds for "
                                     << lakes_.size() << " environments");
    for (size_t i = 0; i < seeds.size(); ++i) rngs_[i] = core::Rng(seeds[i]);
  }

  py::array_t<int64_t> Reset() {
    py::array_t<int64_t> obs(size());
    auto o = obs.mutable_unchecked<1>();
    for (int i = 0; i < size(); ++i) {
      o(i) = lakes_[i].ResetWithDraw(rngs_[i].Uniform01());
      ended_[i] = 0;
    }
    return obs;
  }

  py::tuple Step(const py::array& actions) {
    VOLOHM_THROW_UNLESS(
        actions.dtype().kind() == 'i' || actions.dtype().kind() == 'u',
        "actions must be integers, got an array of dtype "
            << std::string(py::str(actions.dtype())));
    VOLOHM_THROW_UNLESS(actions.ndim() == 1 && actions.shape(0) == size(),
                        "actions must have shape (" << size() << ",)");
    const auto a = actions.cast<py::array_t<int64_t>>().unchecked<1>();
    for (int i = 0; i < size(); ++i) {
      VOLOHM_THROW_UNLESS(a(i) >= 0 && a(i) < FrozenLake::kNumActions,
                          "actions[" << i << "] = " << a(i)
                                     << " is out of range; expected 0 (left), "
                                        "1 (down), 2 (right) or 3 (up)");
    }
    py::array_t<int64_t> obs(size());
    py::array_t<double> rewards(size());
    py::array_t<bool> terminated(size()), truncated(size());
    auto o = obs.mutable_unchecked<1>();
    auto r = rewards.mutable_unchecked<1>();
    auto te = terminated.mutable_unchecked<1>();
    auto tr = truncated.mutable_unchecked<1>();
    for (int i = 0; i < size(); ++i) {
      FrozenLake& lake = lakes_[i];
      if (ended_[i]) {
        o(i) = lake.ResetWithDraw(rngs_[i].Uniform01());
        r(i) = 0;
        te(i) = tr(i) = ended_[i] = 0;
        continue;
      }
      const FrozenLake::Transition& t =
          lake.StepWithDraw(static_cast<int>(a(i)), rngs_[i].Uniform01());
      o(i) = t.next_state;
      r(i) = t.reward;
      te(i) = t.terminated;
      tr(i) = lake.steps() >= max_episode_steps_;  // as TimeLimit does
      ended_[i] = te(i) || tr(i);
    }
    return py::make_tuple(obs, rewards, terminated, truncated);
  }

  void SetHoles(const std::vector<int>& cells) {
    for (FrozenLake& lake : lakes_) lake.SetHoles(cells);
  }
  const FrozenLake& lake(int i) const { return lakes_.at(i); }

 private:
  int max_episode_steps_;
  std::vector<FrozenLake> lakes_;
  std::vector<core::Rng> rngs_;
  std::vector<uint8_t> ended_;
};

}  // namespace

void BindFrozenLake(py::module_& m) {
  py::class_<FrozenLake>(m, "FrozenLakeCore")
      .def(py::init(&MakeLake), py::arg("desc"), py::arg("slippery"),
           py::arg("success_rate"), py::arg("reward_schedule"))
      .def("reset", &FrozenLake::ResetWithDraw, py::arg("u"),
           "Gymnasium's reset with the uniform draw u: the start state")
      .def(
          "step",
          [](FrozenLake& lake, int action, double u) {
            const FrozenLake::Transition& t = lake.StepWithDraw(action, u);
            return py::make_tuple(t.next_state, t.reward, t.terminated,
                                  t.probability);
          },
          py::arg("action"), py::arg("u"),
          "Gymnasium's step with the uniform draw u: (state, reward, "
          "terminated, probability)")
      .def("set_holes", &FrozenLake::SetHoles, py::arg("cells"))
      .def_property_readonly("state", &FrozenLake::state)
      .def_property_readonly("n_states", &FrozenLake::NumStates)
      .def_property_readonly("desc", &Desc);

  py::class_<VecFrozenLake>(m, "VecFrozenLakeCore")
      .def(py::init<int, const std::vector<std::string>&, bool, double,
                    const std::array<double, 3>&, int>(),
           py::arg("num_envs"), py::arg("desc"), py::arg("slippery"),
           py::arg("success_rate"), py::arg("reward_schedule"),
           py::arg("max_episode_steps"))
      .def("seed", &VecFrozenLake::Seed, py::arg("seeds"))
      .def("reset", &VecFrozenLake::Reset)
      .def("step", &VecFrozenLake::Step, py::arg("actions"))
      .def("set_holes", &VecFrozenLake::SetHoles, py::arg("cells"))
      .def_property_readonly("num_envs", &VecFrozenLake::size)
      .def_property_readonly("n_states", [](const VecFrozenLake& v) {
        return v.lake(0).NumStates();
      });
}

}  // namespace volohm::python
