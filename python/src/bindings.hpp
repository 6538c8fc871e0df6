// Shared declarations of the pybind11 bindings (rnsim._rnsim). Thin layer: every function
// here converts arguments, checks shapes and calls the C++ library.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "rnsim/rnsim.hpp"

namespace rnsim_py {

namespace py = pybind11;

void bindModel(py::module_& m);
void bindAlgorithms(py::module_& m);
void bindControl(py::module_& m);
void bindSim(py::module_& m);
void bindSpatial(py::module_& m);
void bindSpatialSim(py::module_& m);
void bindSpatialLaws(py::module_& m);

/// What Python sees as rnsim.Law: a shared law (pybind11 holders cannot be of const types).
struct LawHandle {
  std::shared_ptr<const rnsim::RateLaw> law;
};

/// A task frame from Python's 'inertial' or 'A' (ValueError otherwise); both backends' laws.
inline rnsim::TaskFrame frameFrom(const std::string& f) {
  if (f == "inertial") return rnsim::TaskFrame::Inertial;
  if (f == "A") return rnsim::TaskFrame::A;
  throw py::value_error("frame must be 'inertial' or 'A', got '" + f + "'");
}

/// ValueError unless @p v has @p n entries: "FUNCTION: ARG must have shape (N,), got (M,)".
void checkSize(const char* function, const char* arg, long size, long n);
/// Polls Python's signal handlers (Ctrl-C) from C++ code that runs without the GIL; throws
/// py::error_already_set (KeyboardInterrupt) if one raised. At most every 50 ms.
class SignalPoll {
 public:
  void operator()();

 private:
  double last_ = 0;
};

}  // namespace rnsim_py
