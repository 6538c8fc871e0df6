// rnsim._rnsim: the extension module. Exceptions are the Python classes of rnsim/__init__.py
// (rnsim.Error and its subclasses), raised from C++ errors by one translator.
#include <chrono>

#include "bindings.hpp"

namespace rnsim_py {

void checkSize(const char* function, const char* arg, long size, long n) {
  if (size != n)
    throw py::value_error(std::string(function) + ": " + arg + " must have shape (" + std::to_string(n) + ",), got (" +
                          std::to_string(size) + ",)");
}

void SignalPoll::operator()() {
  const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  if (now - last_ < 0.05) return;
  last_ = now;
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

namespace {

// rnsim.<name> (defined in rnsim/__init__.py before this module is imported)
void raise(const char* name, const char* what) {
  py::object cls = py::module_::import("rnsim._errors").attr(name);
  PyErr_SetObject(cls.ptr(), py::str(what).ptr());
}

}  // namespace

}  // namespace rnsim_py

PYBIND11_MODULE(_rnsim, m) {
  using namespace rnsim_py;
  m.doc() = "rnsim: reactionless control of free-floating space robots (the C++ library's bindings)";
  m.attr("__version__") = RNSIM_VERSION_STRING;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const rnsim::PlanError& e) {
      raise("PlanError", e.what());
    } catch (const rnsim::ModelError& e) {
      raise("ModelError", e.what());
    } catch (const rnsim::ArgumentError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const rnsim::IntegrationError& e) {
      raise("SimulationError", e.what());
    } catch (const rnsim::ControlError& e) {
      raise("SimulationError", e.what());
    } catch (const rnsim::OutputError& e) {
      raise("OutputError", e.what());
    } catch (const rnsim::Error& e) {
      raise("Error", e.what());
    }
  });
  bindModel(m);
  bindAlgorithms(m);
  bindControl(m);
  bindSim(m);
  bindSpatial(m);
}
