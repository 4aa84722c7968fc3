#pragma once
// The pieces of the extension semta._semta (python/semta is the package a
// user sees; this module is its thin C++ side). Each bind_* registers one
// group of functions and classes on the module.
#include <nanobind/nanobind.h>

namespace semta::python {

void bind_errors(nanobind::module_& m);
void bind_scene(nanobind::module_& m);
void bind_run(nanobind::module_& m);
void bind_campaign(nanobind::module_& m);

}  // namespace semta::python
