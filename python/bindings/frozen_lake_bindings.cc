// FrozenLake for Python: `FrozenLakeCore` steps one lake with the uniform
// draws of the caller's numpy generator (so that a Python environment follows
// Gymnasium's random stream exactly), `VecFrozenLakeCore` steps n lakes in
// one call (learning::VecFrozenLake) on numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/check.h"
#include "core/frozen_lake_map.h"
#include "core/rng.h"
#include "learning/frozen_lake.h"
#include "learning/vec_frozen_lake.h"
#include "python/bindings/bindings.h"

namespace volohm::python {
namespace {

namespace py = pybind11;
using learning::FrozenLake;

// Rows of S/F/H/G (Gymnasium's `desc`) as a map.
core::TileMap ParseDesc(const std::vector<std::string>& desc) {
  std::string text;
  for (const std::string& row : desc) text += row + "\n";
  return core::ParseFrozenLakeMap(text, "desc");
}

learning::FrozenLakeOptions LakeOptions(
    bool slippery, double success_rate,
    const std::array<double, 3>& reward_schedule, int max_episode_steps) {
  learning::FrozenLakeOptions o;
  o.slippery = slippery;
  o.success_rate = success_rate;
  o.reward_schedule = reward_schedule;
  o.max_episode_steps = max_episode_steps;
  return o;
}

// One lake; the step cap is the Python layer's (Gymnasium's TimeLimit).
FrozenLake MakeLake(const std::vector<std::string>& desc, bool slippery,
                    double success_rate,
                    const std::array<double, 3>& reward_schedule) {
  return FrozenLake(
      ParseDesc(desc),
      LakeOptions(slippery, success_rate, reward_schedule,
                  learning::FrozenLakeOptions().max_episode_steps));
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

// learning::VecFrozenLake on numpy arrays: new output arrays every step (a
// caller may keep them).
class VecFrozenLakeArrays {
 public:
  VecFrozenLakeArrays(int n, const std::vector<std::string>& desc,
                      bool slippery, double success_rate,
                      const std::array<double, 3>& reward_schedule,
                      int max_episode_steps)
      : lakes_(n, ParseDesc(desc),
               LakeOptions(slippery, success_rate, reward_schedule,
                           max_episode_steps)) {}

  learning::VecFrozenLake& lakes() { return lakes_; }

  py::array_t<int64_t> Reset() {
    py::array_t<int64_t> obs(lakes_.size());
    lakes_.Reset(obs.mutable_data());
    return obs;
  }

  py::tuple Step(const py::array& actions) {
    const int n = lakes_.size();
    const py::array_t<int64_t> a = IntegerActions(actions, n);
    py::array_t<int64_t> obs(n);
    py::array_t<double> rewards(n);
    py::array_t<bool> terminated(n), truncated(n);
    lakes_.Step(a.data(), obs.mutable_data(), rewards.mutable_data(),
                terminated.mutable_data(), truncated.mutable_data());
    return py::make_tuple(obs, rewards, terminated, truncated);
  }

 private:
  learning::VecFrozenLake lakes_;
};

// The same batch stepped from C++ alone, for the Python speed script's
// same-run ratio: `steps` steps of n slippery 4x4 lakes with seeded random
// actions drawn beforehand, into reused buffers. Seconds.
double TimeVecFrozenLake(int n, int steps, uint64_t seed) {
  VOLOHM_THROW_UNLESS(steps >= 1 && static_cast<int64_t>(n) * steps <= 1e9,
                      "time_vec_frozen_lake: steps = "
                          << steps << " for " << n
                          << " lakes; expected >= 1 and at most 1e9 in all");
  learning::FrozenLakeOptions options;
  options.slippery = true;
  learning::VecFrozenLake lakes(n, core::NamedFrozenLakeMap("4x4"), options);
  std::vector<uint64_t> seeds(n);
  for (int i = 0; i < n; ++i) seeds[i] = seed + i;
  lakes.Seed(seeds);
  core::Rng rng(seed);
  std::vector<int64_t> actions(static_cast<size_t>(n) * steps);
  for (int64_t& a : actions) a = rng.UniformInt(4);
  std::vector<int64_t> obs(n);
  std::vector<double> rewards(n);
  std::unique_ptr<bool[]> terminated(new bool[n]), truncated(new bool[n]);
  lakes.Reset(obs.data());
  const auto start = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) {
    lakes.Step(&actions[static_cast<size_t>(s) * n], obs.data(), rewards.data(),
               terminated.get(), truncated.get());
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
      .count();
}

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

  py::class_<VecFrozenLakeArrays>(m, "VecFrozenLakeCore")
      .def(py::init<int, const std::vector<std::string>&, bool, double,
                    const std::array<double, 3>&, int>(),
           py::arg("num_envs"), py::arg("desc"), py::arg("slippery"),
           py::arg("success_rate"), py::arg("reward_schedule"),
           py::arg("max_episode_steps"))
      .def(
          "seed",
          [](VecFrozenLakeArrays& v, const std::vector<uint64_t>& seeds) {
            v.lakes().Seed(seeds);
          },
          py::arg("seeds"))
      .def("reset", &VecFrozenLakeArrays::Reset)
      .def("step", &VecFrozenLakeArrays::Step, py::arg("actions"))
      .def(
          "set_holes",
          [](VecFrozenLakeArrays& v, const std::vector<int>& cells) {
            v.lakes().SetHoles(cells);
          },
          py::arg("cells"))
      .def_property_readonly(
          "num_envs", [](VecFrozenLakeArrays& v) { return v.lakes().size(); });
  m.def("time_vec_frozen_lake", &TimeVecFrozenLake, py::arg("num_envs"),
        py::arg("steps"), py::arg("seed") = 0,
        "seconds for `steps` steps of num_envs slippery 4x4 lakes, stepped "
        "from C++ alone");
}

}  // namespace volohm::python
