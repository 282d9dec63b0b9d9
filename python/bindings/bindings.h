// The pieces of the `volohm._volohm` extension, one function per file.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>

namespace volohm::python {

// A vector environment's actions as a contiguous int64 array of shape (n,);
// throws InputError for another dtype or shape (a float array is refused,
// not rounded).
pybind11::array_t<int64_t> IntegerActions(const pybind11::array& actions,
                                          int n);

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
