// semta's typed exceptions as Python's: a bad scene (ConfigError) is
// semta.SceneError, a ValueError that parses the key, file and line out of
// the one-line message the loader writes (semta/_errors.py); other bad input
// (a flag, a device, a recording) is ValueError; an interrupted run is
// KeyboardInterrupt; anything else RuntimeError with the library's message.
#include <nanobind/nanobind.h>

#include "bindings.hpp"
#include "core/errors.hpp"

namespace nb = nanobind;

namespace semta::python {

void bind_errors(nb::module_& m) {
  (void)m;
  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      // SceneError lives in Python (it parses the message); importing it here
      // cannot fail inside the package, but a bare ValueError is the fallback.
      try {
        nb::object cls = nb::module_::import_("semta._errors").attr("SceneError");
        nb::object err = cls(e.what());
        PyErr_SetObject(cls.ptr(), err.ptr());
      } catch (const nb::python_error&) {
        PyErr_SetString(PyExc_ValueError, e.what());
      }
    } catch (const Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const Error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
}

}  // namespace semta::python
