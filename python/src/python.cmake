# semta._semta: the nanobind extension of the Python package, over the
# library `semta` (included by CMakeLists.txt when nanobind is found).
#
# In the build tree the module and its stub land in <build>/python/semta/,
# a folder that semta/__init__.py adds to the package's path, so the tests
# run the sources of python/semta with the extension just built
# (PYTHONPATH=<build>/python:python). `pip install .` (scikit-build-core,
# pyproject.toml) installs the module and stub into the wheel's semta/.
file(GLOB SEMTA_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/src/*.cpp)
nanobind_add_module(semta_python NB_STATIC ${SEMTA_PYTHON_SOURCES})
set_target_properties(semta_python PROPERTIES OUTPUT_NAME _semta
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/semta)
target_compile_options(semta_python PRIVATE -Wall -Wextra)
target_link_libraries(semta_python PRIVATE semta)

# Type stubs (editors complete semta._semta), made by importing the module built.
nanobind_add_stub(semta_python_stub
  MODULE semta._semta
  OUTPUT ${CMAKE_BINARY_DIR}/python/semta/_semta.pyi
  PYTHON_PATH ${CMAKE_BINARY_DIR}/python
  DEPENDS semta_python)

if(SKBUILD)
  install(TARGETS semta_python LIBRARY DESTINATION semta COMPONENT python)
  install(FILES ${CMAKE_BINARY_DIR}/python/semta/_semta.pyi DESTINATION semta COMPONENT python)
endif()

# ctest label `python`: pytest of tests/python against the module built here;
# SEMTA_BINARY is the CLI the bit-identity tests compare with.
if(SEMTA_BUILD_TESTS)
  add_test(NAME python COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(python PROPERTIES LABELS python TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python:${CMAKE_SOURCE_DIR}/python;SEMTA_BINARY=$<TARGET_FILE:semta_cli>;SEMTA_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endif()
