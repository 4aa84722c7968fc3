// semta._semta: the library behind the `semta` command, as a Python module.
// semta/__init__.py and its submodules wrap it in the API users call
// (semta.run, semta.Session, semta.Scene, ...); nothing here is meant to be
// called directly.
#include "bindings.hpp"

NB_MODULE(_semta, m) {
  m.doc() = "semta's C++ library (the package semta wraps it; use semta.run, semta.Session, semta.Scene)";
  semta::python::bind_errors(m);
  semta::python::bind_scene(m);
  semta::python::bind_run(m);
  semta::python::bind_campaign(m);
}
