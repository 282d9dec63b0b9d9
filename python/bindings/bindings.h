// The pieces of the `volohm._volohm` extension, one function per file.
#pragma once

#include <pybind11/pybind11.h>

namespace volohm::python {

// FrozenLake as Gymnasium steps it, and a batch of them (python/volohm/
// frozen_lake.py wraps both in the Gymnasium API).
void BindFrozenLake(pybind11::module_& m);
// volohm's exploration rules for learners written in Python.
void BindRules(pybind11::module_& m);
// The subgoal navigation environment of any scenario.
void BindNavigation(pybind11::module_& m);
// replicate, navigate and compare, returning their summaries.
void BindExperiments(pybind11::module_& m);

}  // namespace volohm::python
