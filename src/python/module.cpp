// The Python module `vereshchagin` (docs/python.md), and its allocation probe.
//
// The probe: tests/python preloads the counting allocator of tests/support/no_allocation.cpp into the
// interpreter (LD_PRELOAD, so that it replaces malloc and operator new for the whole process, as it
// does in the C++ test programs). At import the module looks that counter up by name; when it is
// there, every compute() the module makes (solve, solve_batch) reads it before and after, and
// vereshchagin._debug reports the allocations made inside compute. Without the preload the lookup
// finds nothing and each compute pays one predictable branch.

#include <dlfcn.h>

#include "common.hpp"
#include "vereshchagin/version.hpp"

namespace vereshchagin::python {

AllocationCounter g_allocation_counter = nullptr;
std::atomic<std::size_t> g_compute_allocations{0}, g_compute_calls{0};

namespace {

using CountsMalloc = bool (*)() noexcept;

// The mangled names of vereshchagin::test::allocationCount() and countsMalloc() (no_allocation.hpp).
constexpr const char* kAllocationCountSymbol = "_ZN12vereshchagin4test15allocationCountEv";
constexpr const char* kCountsMallocSymbol = "_ZN12vereshchagin4test12countsMallocEv";

void findAllocationCounter() {
  g_allocation_counter = reinterpret_cast<AllocationCounter>(dlsym(RTLD_DEFAULT, kAllocationCountSymbol));
}

}  // namespace

void bindDebug(py::module_& m) {
  findAllocationCounter();
  py::module_ d = m.def_submodule("_debug", "The allocation probe of tests/python (not API).");
  d.def("allocation_counter_loaded", [] { return g_allocation_counter != nullptr; },
        "True when tests/support/no_allocation.cpp was preloaded into the interpreter.");
  d.def("counts_malloc", [] {
    const auto f = reinterpret_cast<CountsMalloc>(dlsym(RTLD_DEFAULT, kCountsMallocSymbol));
    return f != nullptr && f();
  });
  d.def("compute_allocations", [] { return g_compute_allocations.load(); },
        "heap allocations made inside compute() since the last reset");
  d.def("compute_calls", [] { return g_compute_calls.load(); }, "compute() calls counted since the last reset");
  d.def("reset", [] {
    g_compute_allocations = 0;
    g_compute_calls = 0;
  });
  d.def(
      "count_allocations",
      [](const py::function& f) {
        if (g_allocation_counter == nullptr) throwValue("count_allocations: the allocation counter is not loaded");
        const std::size_t before = g_allocation_counter();
        f();
        return g_allocation_counter() - before;
      },
      py::arg("function"), "heap allocations made while calling function() (to show that the probe sees them)");
}

}  // namespace vereshchagin::python

PYBIND11_MODULE(vereshchagin, m) {
  using namespace vereshchagin::python;
  m.doc() =
      "vereshchagin: the Popov-Vereshchagin hybrid-dynamics solver, its singularity report and the robot model "
      "(docs/python.md).";
  m.attr("__version__") = VERESHCHAGIN_VERSION_STRING;
  bindModel(m);
  bindConstraints(m);
  bindSolver(m);
  bindDebug(m);
}
