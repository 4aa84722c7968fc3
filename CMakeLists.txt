cmake_minimum_required(VERSION 3.25)
project(semta VERSION 0.1.0 LANGUAGES C CXX)

# semta: OpenCL radar simulation and processing engine.
# Targets: library `semta`, program `semta`, `semta_tests`, `semta_bench`.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# ccache (scripts/setup.sh installs it) makes rebuilds of a fresh clone cheap.
find_program(SEMTA_CCACHE ccache)
if(SEMTA_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SEMTA_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${SEMTA_CCACHE})
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(SEMTA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SEMTA_BUILD_TESTS "Build semta_tests" ON)
option(SEMTA_BUILD_BENCH "Build semta_bench" ON)
option(SEMTA_FUZZ "Build the libFuzzer targets (clang++; preset fuzz)" OFF)

if(SEMTA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies: Debian packages, installed by scripts/setup.sh.
find_package(OpenCL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(clFFT REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3 fftw3f)
find_library(FFTW3F_THREADS_LIB fftw3f_threads REQUIRED)
find_library(FFTW3_THREADS_LIB fftw3_threads REQUIRED)
find_path(VKFFT_INCLUDE_DIR vkFFT.h REQUIRED)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
# Post-processing server (host/server): HTTP, SQLite, SHA-256 content hashes;
# the dashboard's charts come from libjs-chart.js, read at run time.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_file(SEMTA_CHARTJS chart.umd.js chart.min.js PATHS /usr/share/javascript/chart.js NO_DEFAULT_PATH)
if(NOT SEMTA_CHARTJS)
  set(SEMTA_CHARTJS /usr/share/javascript/chart.js/chart.min.js)
endif()

include(cmake/EmbedFiles.cmake)

# Kernel sources, their shared headers, the Random123 headers the kernels
# include, and the built-in default scene are embedded in the binary so the
# program runs from any folder (SEMTA_KERNEL_DIR overrides kernels/ at run time).
file(GLOB SEMTA_KERNEL_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/kernels/*.cl ${CMAKE_SOURCE_DIR}/kernels/*.h)
set(SEMTA_R123_FILES
  ${RANDOM123_INCLUDE_DIR}/Random123/philox.h
  ${RANDOM123_INCLUDE_DIR}/Random123/array.h
  ${RANDOM123_INCLUDE_DIR}/Random123/features/compilerfeatures.h
  ${RANDOM123_INCLUDE_DIR}/Random123/features/openclfeatures.h
  ${RANDOM123_INCLUDE_DIR}/Random123/features/sse.h)
file(GLOB SEMTA_CURVE_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenarios/curves/*.csv)
# The figures' Python package (semta plot runs it as python3 -m semta.plot).
file(GLOB SEMTA_FIGURE_PACKAGE_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/semta/plot/*.py)
semta_embed_files(
  OUTPUT ${CMAKE_BINARY_DIR}/generated/embedded_files.cpp
  ENTRIES
    ${SEMTA_KERNEL_FILES}
    ${SEMTA_R123_FILES}
    ${CMAKE_SOURCE_DIR}/scenarios/default.toml
    ${CMAKE_SOURCE_DIR}/python/semta/__init__.py
    ${SEMTA_FIGURE_PACKAGE_FILES}
    ${SEMTA_CURVE_FILES}
    ${CMAKE_SOURCE_DIR}/host/server/dashboard.html
  BASES ${CMAKE_SOURCE_DIR}/kernels ${RANDOM123_INCLUDE_DIR} ${CMAKE_SOURCE_DIR})

file(GLOB_RECURSE SEMTA_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/host/*.cpp)
list(FILTER SEMTA_LIB_SOURCES EXCLUDE REGEX ".*/host/cli/.*")

add_library(semta STATIC ${SEMTA_LIB_SOURCES} ${CMAKE_BINARY_DIR}/generated/embedded_files.cpp)
# Unity builds of the library and the program: the heavy headers (Eigen,
# nlohmann-json, cpp-httplib, CLI11) are parsed once per batch instead of once
# per file, about a third of the compile CPU (bench/README.md, "Build").
# SEMTA_UNITY_BUILD=OFF compiles file by file (clangd, finding a collision).
option(SEMTA_UNITY_BUILD "Compile the library and the program in batches of sources" ON)
if(SEMTA_UNITY_BUILD)
  set_target_properties(semta PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
  # Files of their own: fftw_host_plan's pimpl holds types of an anonymous
  # namespace; cpp-httplib brings <resolv.h>, whose `_res` macro breaks
  # Eigen's headers in any later file of the same batch.
  set_source_files_properties(${CMAKE_SOURCE_DIR}/host/cl/fft/fftw_host_plan.cpp
    ${CMAKE_SOURCE_DIR}/host/server/http_listener.cpp ${CMAKE_SOURCE_DIR}/host/server/post_client.cpp
    ${CMAKE_SOURCE_DIR}/host/server/post_server.cpp ${CMAKE_SOURCE_DIR}/host/server/upload_request.cpp
    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
target_include_directories(semta PUBLIC ${CMAKE_SOURCE_DIR}/host ${CMAKE_SOURCE_DIR}/kernels
  PRIVATE ${VKFFT_INCLUDE_DIR})
target_include_directories(semta SYSTEM PUBLIC ${RANDOM123_INCLUDE_DIR} ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(semta PUBLIC CL_TARGET_OPENCL_VERSION=120)
target_compile_options(semta PRIVATE -Wall -Wextra -Wpedantic -Wno-restrict)
target_link_libraries(semta PUBLIC OpenCL::OpenCL Eigen3::Eigen tomlplusplus::tomlplusplus
  nlohmann_json::nlohmann_json clFFT ${HDF5_C_LIBRARIES} PkgConfig::FFTW3
  ${FFTW3F_THREADS_LIB} ${FFTW3_THREADS_LIB} Threads::Threads)
target_link_libraries(semta PUBLIC PkgConfig::HTTPLIB SQLite::SQLite3 OpenSSL::Crypto)
target_compile_definitions(semta PUBLIC SEMTA_CHARTJS="${SEMTA_CHARTJS}")

# MPI campaigns (mpirun -n P semta campaign ...) when OpenMPI is installed; optional.
# Only host/campaign/mpi_ranks.cpp sees MPI's headers and the define.
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  set_source_files_properties(${CMAKE_SOURCE_DIR}/host/campaign/mpi_ranks.cpp PROPERTIES
    COMPILE_DEFINITIONS "SEMTA_HAVE_MPI=1;OMPI_SKIP_MPICXX=1;MPICH_SKIP_MPICXX=1" INCLUDE_DIRECTORIES "${MPI_C_INCLUDE_DIRS}")
  target_link_libraries(semta PUBLIC ${MPI_C_LIBRARIES})
endif()

file(GLOB SEMTA_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/host/cli/*.cpp)
add_executable(semta_cli ${SEMTA_CLI_SOURCES})
set_target_properties(semta_cli PROPERTIES OUTPUT_NAME semta)
if(SEMTA_UNITY_BUILD)
  set_target_properties(semta_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
endif()
target_compile_options(semta_cli PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(semta_cli PRIVATE semta CLI11::CLI11)

# The Python package (python/semta): the nanobind extension semta._semta over
# this same library, built when nanobind is installed (pip install nanobind, or
# `pip install .`, which builds it with scikit-build-core: pyproject.toml). The
# library is then position-independent so that the extension can link it;
# -fno-semantic-interposition keeps the inlining (and so the arithmetic) of a
# non-PIC build.
option(SEMTA_BUILD_PYTHON "Build the Python extension semta._semta (needs nanobind)" ON)
if(SEMTA_SANITIZE OR SEMTA_FUZZ)
  set(SEMTA_BUILD_PYTHON OFF)  # a sanitized extension does not load into an unsanitized python3
endif()
if(SEMTA_BUILD_PYTHON)
  # The python3 on PATH: the one scripts/setup.sh installs the packages into
  # (scikit-build-core names its own interpreter).
  if(NOT DEFINED Python_EXECUTABLE AND NOT SKBUILD)
    find_program(SEMTA_PYTHON3 python3)
    if(SEMTA_PYTHON3)
      set(Python_EXECUTABLE ${SEMTA_PYTHON3})
    endif()
  endif()
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module QUIET)
  if(Python_FOUND)
    execute_process(COMMAND ${Python_EXECUTABLE} -m nanobind --cmake_dir
      OUTPUT_VARIABLE SEMTA_NANOBIND_DIR OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(SEMTA_NANOBIND_DIR)
      list(APPEND CMAKE_PREFIX_PATH ${SEMTA_NANOBIND_DIR})
    endif()
    find_package(nanobind CONFIG QUIET)
  endif()
  if(NOT nanobind_FOUND)
    message(STATUS "Python headers (python3-dev) or nanobind not found: the Python extension is left out "
                   "(scripts/setup.sh test installs both)")
    set(SEMTA_BUILD_PYTHON OFF)
  endif()
endif()
if(SEMTA_BUILD_PYTHON)
  set_target_properties(semta PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(semta PRIVATE -fno-semantic-interposition)
  include(python/src/python.cmake)
endif()

enable_testing()
# The tests' and benchmarks' frameworks come with `scripts/setup.sh test`; a
# machine that only runs semta (scripts/run.sh) builds the program without them.
if(SEMTA_BUILD_TESTS)
  find_package(GTest QUIET)
  if(NOT GTest_FOUND)
    message(STATUS "GoogleTest not found: semta_tests is left out (scripts/setup.sh test installs it)")
    set(SEMTA_BUILD_TESTS OFF)
  endif()
endif()
if(SEMTA_BUILD_TESTS)
  file(GLOB_RECURSE SEMTA_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
  list(FILTER SEMTA_TEST_SOURCES EXCLUDE REGEX ".*/tests/fuzz/.*_fuzzer\\.cpp")  # libFuzzer mains (SEMTA_FUZZ)
  list(FILTER SEMTA_TEST_SOURCES EXCLUDE REGEX ".*/tests/oracle/.*")  # semta_track_oracle's own main
  add_executable(semta_tests ${SEMTA_TEST_SOURCES})
  target_include_directories(semta_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  # Paths go into one file only, so the other test objects are the same in any checkout.
  set_source_files_properties(${CMAKE_SOURCE_DIR}/tests/support/paths.cpp PROPERTIES COMPILE_DEFINITIONS
    "SEMTA_BINARY=\"$<TARGET_FILE:semta_cli>\";SEMTA_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
  target_link_libraries(semta_tests PRIVATE semta GTest::gtest GTest::gmock)
  add_dependencies(semta_tests semta_cli)
  # One ctest entry per label: the suites are named Unit*, Kernel*, System*, Stability*.
  foreach(label unit kernel system stability)
    string(SUBSTRING ${label} 0 1 first)
    string(TOUPPER ${first} first)
    string(SUBSTRING ${label} 1 -1 rest)
    add_test(NAME ${label} COMMAND semta_tests --gtest_filter=${first}${rest}*
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(${label} PROPERTIES LABELS ${label} TIMEOUT 1500)
  endforeach()
  add_test(NAME figures COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/system/test_outputs.py $<TARGET_FILE:semta_cli>)
  set_tests_properties(figures PROPERTIES LABELS system TIMEOUT 900)
  # SigMF both ways with the reference Python package; 77: sigmf not installed.
  add_test(NAME sigmf_interop COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/system/sigmf_interop.py $<TARGET_FILE:semta_cli>)
  set_tests_properties(sigmf_interop PROPERTIES LABELS system TIMEOUT 600 SKIP_RETURN_CODE 77)
  add_test(NAME tracking_metrics_vs_stonesoup COMMAND python3
           ${CMAKE_SOURCE_DIR}/tests/system/tracking_metrics_vs_stonesoup.py $<TARGET_FILE:semta_cli>)
  set_tests_properties(tracking_metrics_vs_stonesoup PROPERTIES LABELS system TIMEOUT 600 SKIP_RETURN_CODE 77)
  # The tracking building blocks against the field's references, through a
  # JSON filter (tests/oracle): the assignment solver against scipy's
  # linear_sum_assignment, GOSPA, OSPA and SIAP against Stone Soup's metric
  # generators, JPDA against Stone Soup's; 77: scipy or stonesoup not installed.
  add_executable(semta_track_oracle ${CMAKE_SOURCE_DIR}/tests/oracle/track_oracle.cpp)
  target_include_directories(semta_track_oracle PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_options(semta_track_oracle PRIVATE -Wall -Wextra -Wpedantic)
  target_link_libraries(semta_track_oracle PRIVATE semta)
  add_dependencies(semta_tests semta_track_oracle)
  add_test(NAME assignment_vs_scipy COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/unit/assignment_vs_scipy.py
           $<TARGET_FILE:semta_track_oracle>)
  set_tests_properties(assignment_vs_scipy PROPERTIES LABELS unit TIMEOUT 300 SKIP_RETURN_CODE 77)
  add_test(NAME metrics_vs_stonesoup COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/unit/metrics_vs_stonesoup.py
           $<TARGET_FILE:semta_track_oracle>)
  set_tests_properties(metrics_vs_stonesoup PROPERTIES LABELS unit TIMEOUT 600 SKIP_RETURN_CODE 77)
  add_test(NAME jpda_vs_stonesoup COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/unit/jpda_vs_stonesoup.py
           $<TARGET_FILE:semta_track_oracle>)
  set_tests_properties(jpda_vs_stonesoup PROPERTIES LABELS unit TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()

if(SEMTA_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(NOT benchmark_FOUND)
    message(STATUS "Google Benchmark not found: semta_bench is left out (scripts/setup.sh test installs it)")
    set(SEMTA_BUILD_BENCH OFF)
  endif()
endif()
if(SEMTA_BUILD_BENCH)
  file(GLOB SEMTA_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  add_executable(semta_bench ${SEMTA_BENCH_SOURCES})
  target_include_directories(semta_bench PRIVATE ${VKFFT_INCLUDE_DIR} ${CMAKE_SOURCE_DIR})
  target_link_libraries(semta_bench PRIVATE semta benchmark::benchmark)
endif()

# libFuzzer targets (tests/fuzz/*_fuzzer.cpp) for the scene parser, the
# SigMF metadata reader and the campaign file parser, over the few sources they reach, with ASan + UBSan.
# cmake --preset fuzz && cmake --build --preset fuzz (tests/fuzz/README.md).
if(SEMTA_FUZZ)
  file(GLOB SEMTA_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/host/core/*.cpp ${CMAKE_SOURCE_DIR}/host/scenario/*.cpp)
  list(APPEND SEMTA_FUZZ_SOURCES ${CMAKE_SOURCE_DIR}/host/sim/radar_parameters.cpp
    ${CMAKE_SOURCE_DIR}/host/sim/monopulse_slope.cpp ${CMAKE_SOURCE_DIR}/host/sim/array.cpp
    ${CMAKE_SOURCE_DIR}/host/dsp/adc_model.cpp
    ${CMAKE_SOURCE_DIR}/host/io/sigmf_reader.cpp ${CMAKE_SOURCE_DIR}/host/io/sigmf_scene.cpp
    ${CMAKE_SOURCE_DIR}/host/campaign/campaign_file.cpp
    ${CMAKE_SOURCE_DIR}/host/io/sigmf_writer.cpp ${CMAKE_SOURCE_DIR}/host/io/atomic_file.cpp
    ${CMAKE_BINARY_DIR}/generated/embedded_files.cpp)
  # The preset builds -O2 with line tables only (a sanitizer report names file and line).
  set(SEMTA_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_library(semta_fuzz_core STATIC ${SEMTA_FUZZ_SOURCES})
  target_include_directories(semta_fuzz_core PUBLIC ${CMAKE_SOURCE_DIR}/host ${CMAKE_SOURCE_DIR}/kernels ${CMAKE_SOURCE_DIR}/tests)
  target_include_directories(semta_fuzz_core SYSTEM PUBLIC ${RANDOM123_INCLUDE_DIR})
  target_compile_definitions(semta_fuzz_core PUBLIC CL_TARGET_OPENCL_VERSION=120)
  target_compile_options(semta_fuzz_core PUBLIC ${SEMTA_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
  target_link_libraries(semta_fuzz_core PUBLIC OpenCL::OpenCL Eigen3::Eigen tomlplusplus::tomlplusplus
    nlohmann_json::nlohmann_json)
  foreach(target scene sigmf_meta campaign)
    add_executable(${target}_fuzzer ${CMAKE_SOURCE_DIR}/tests/fuzz/${target}_fuzzer.cpp)
    target_link_libraries(${target}_fuzzer PRIVATE semta_fuzz_core)
    target_link_options(${target}_fuzzer PRIVATE ${SEMTA_FUZZ_FLAGS} -fsanitize=fuzzer)
  endforeach()
  # The server's upload parser: httplib's request and multipart parsing (the
  # system library, not instrumented) in front of the parts and tables it checks.
  add_executable(upload_fuzzer ${CMAKE_SOURCE_DIR}/tests/fuzz/upload_fuzzer.cpp
    ${CMAKE_SOURCE_DIR}/host/server/unit_upload.cpp ${CMAKE_SOURCE_DIR}/host/server/upload_request.cpp
    ${CMAKE_SOURCE_DIR}/host/server/content_hash.cpp ${CMAKE_SOURCE_DIR}/host/io/csv.cpp
    ${CMAKE_SOURCE_DIR}/host/track/track.cpp ${CMAKE_SOURCE_DIR}/host/sim/geometry.cpp
    ${CMAKE_SOURCE_DIR}/host/sim/trajectory.cpp ${CMAKE_SOURCE_DIR}/host/sim/truth.cpp
    ${CMAKE_SOURCE_DIR}/host/sim/radar_equation.cpp ${CMAKE_SOURCE_DIR}/host/sim/rcs_model.cpp
    ${CMAKE_SOURCE_DIR}/host/sim/frame_clock.cpp)
  target_compile_options(upload_fuzzer PRIVATE ${SEMTA_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
  target_link_libraries(upload_fuzzer PRIVATE semta_fuzz_core PkgConfig::HTTPLIB OpenSSL::Crypto)
  target_link_options(upload_fuzzer PRIVATE ${SEMTA_FUZZ_FLAGS} -fsanitize=fuzzer)
endif()
