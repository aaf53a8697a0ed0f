cmake_minimum_required(VERSION 3.25)
project(evovox VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(EVOVOX_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(EVOVOX_NATIVE "Optimise for this CPU (-march=native)" ON)
option(EVOVOX_TESTS "Build the tests" ON)
option(EVOVOX_BENCH "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra -Werror)
# sqrt as a plain instruction (no errno branch) and if-conversion of divisions, so the link loop
# vectorises; neither changes a result.
add_compile_options(-fno-math-errno -fno-trapping-math)
# The link stage's floating type (src/physics/real.h; docs/engine.md, "Precision").
set(EVOVOX_PRECISION "float" CACHE STRING "Precision of the link stage: float or double")
set_property(CACHE EVOVOX_PRECISION PROPERTY STRINGS float double)
if(EVOVOX_PRECISION STREQUAL "float")
  add_compile_definitions(EVOVOX_PRECISION_FLOAT=1)
elseif(NOT EVOVOX_PRECISION STREQUAL "double")
  message(FATAL_ERROR "EVOVOX_PRECISION must be float or double, got '${EVOVOX_PRECISION}'")
endif()
# Fused multiply-adds where the compiler sees fit ("fast") change roundings with the optimisation
# level and the instruction set; "off" keeps every build (Release, -O1 sanitizer, any -march)
# computing the same bits (docs/engine.md, "Determinism").
set(EVOVOX_FP_CONTRACT "fast" CACHE STRING "-ffp-contract= value: off (identical across builds) or fast")
add_compile_options(-ffp-contract=${EVOVOX_FP_CONTRACT})
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
if(EVOVOX_NATIVE)
  add_compile_options(-march=native)
endif()
if(EVOVOX_FP_CONTRACT STREQUAL "off" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  # GCC 12's vectoriser still fuses alternating a*b-c, a*b+c lanes (into vfmaddsub) under
  # -ffp-contract=off; with no FMA instructions to use (AVX-512 has its own), nothing is fused.
  add_compile_options(-mno-fma -mno-avx512f)
endif()
if(EVOVOX_SANITIZE)
  # -O1: quick to build, and the sanitizers still see every access (CI builds this tree too).
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The Python module (python/, docs/python.md), built for Debian's interpreter by default: numpy and
# pybind11 come from Debian packages (scripts/setup.sh), which a python3 earlier on PATH (pyenv) does
# not see. Off under the sanitizers: a sanitized extension needs libasan preloaded into an
# unsanitized interpreter, whose own allocations LeakSanitizer then reports; the library code under
# the module is the code the sanitized C++ tests run.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for and tested with")
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 CONFIG QUIET)
set(evovox_python_found OFF)
if(Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND AND NOT EVOVOX_SANITIZE)
  set(evovox_python_found ON)
endif()
option(EVOVOX_PYTHON "Build the Python module evovox (needs pybind11-dev, python3-dev, python3-numpy)" ${evovox_python_found})
if(EVOVOX_PYTHON)
  if(NOT (Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND))
    message(FATAL_ERROR "EVOVOX_PYTHON is ON but Python 3 with numpy, or pybind11, was not found "
                        "(bash scripts/setup.sh, or -DEVOVOX_PYTHON=OFF)")
  endif()
  # The module links the static libraries into a shared object. Calls within a library stay direct
  # (-fno-semantic-interposition: nothing interposes them), so the engine runs as fast as without
  # (docs/python.md, "Speed").
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

find_package(PkgConfig REQUIRED)
find_package(pugixml REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

# One library per module folder under src/.
function(evovox_module name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(evovox_${name} STATIC ${sources})
  target_include_directories(evovox_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(evovox_${name} PUBLIC ${ARGN})
endfunction()

evovox_module(base PkgConfig::TOMLPP)
# The build's record (src/base/build_info.h): the version, the build type and fp-contract here; the
# git commit from cmake/build_commit.cmake, run at every build and rewriting its file only when the
# commit (or the tree's dirtiness) changed.
set(evovox_build_commit_cpp ${CMAKE_BINARY_DIR}/generated/build_commit.cpp)
add_custom_target(evovox_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${evovox_build_commit_cpp}
          -P ${CMAKE_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${evovox_build_commit_cpp} VERBATIM)
set_source_files_properties(${evovox_build_commit_cpp} PROPERTIES GENERATED ON SKIP_UNITY_BUILD_INCLUSION ON)
target_sources(evovox_base PRIVATE ${evovox_build_commit_cpp})
add_dependencies(evovox_base evovox_build_commit)
target_compile_definitions(evovox_base PRIVATE EVOVOX_VERSION="${PROJECT_VERSION}"
                           EVOVOX_BUILD_TYPE="${CMAKE_BUILD_TYPE}" EVOVOX_FP_CONTRACT="${EVOVOX_FP_CONTRACT}")
evovox_module(physics evovox_base)
evovox_module(develop evovox_base evovox_physics)
evovox_module(io evovox_base evovox_physics evovox_develop pugixml::pugixml ZLIB::ZLIB nlohmann_json::nlohmann_json)
evovox_module(task evovox_physics evovox_develop evovox_io nlohmann_json::nlohmann_json)
find_package(Threads REQUIRED)
evovox_module(exec evovox_base Threads::Threads)
# The MPI evaluation backend (src/exec/mpi_{backend,dispatcher,worker}.cpp, docs/cluster.md) only when MPI is found;
# without it src/exec/mpi_stub.cpp makes every run threaded. Only MPI's C API is used.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX)
option(EVOVOX_MPI "Build the MPI evaluation backend (mpirun evovox evolve)" ${MPI_CXX_FOUND})
if(EVOVOX_MPI)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "EVOVOX_MPI is ON but no MPI was found (install libopenmpi-dev, or -DEVOVOX_MPI=OFF)")
  endif()
  target_link_libraries(evovox_exec PUBLIC MPI::MPI_CXX)
  target_compile_definitions(evovox_exec PRIVATE EVOVOX_HAVE_MPI=1)
  # Its queue's types live in an anonymous namespace and are members of the dispatcher's state,
  # which GCC rejects (-Wsubobject-linkage) once the file is merged into a unity source.
  set_source_files_properties(src/exec/mpi_dispatcher.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
evovox_module(evolve evovox_base evovox_exec)
evovox_module(experiment evovox_evolve evovox_exec evovox_task evovox_develop evovox_io nlohmann_json::nlohmann_json)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# The report's statistics take the t and normal distributions from Boost.Math (headers only).
find_package(Boost 1.74 REQUIRED)
evovox_module(report evovox_io evovox_develop evovox_task evovox_exec evovox_experiment PkgConfig::CAIRO Boost::headers)
# The replay's player script is viewer/replay.mjs (a file the browser test and editors see as
# JavaScript), compiled into the report library.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/viewer/replay.mjs)
file(READ ${CMAKE_SOURCE_DIR}/viewer/replay.mjs EVOVOX_REPLAY_PLAYER)
if(EVOVOX_REPLAY_PLAYER MATCHES "\\)JS\"")
  message(FATAL_ERROR "viewer/replay.mjs must not contain )JS\" (the raw string's end)")
endif()
configure_file(${CMAKE_SOURCE_DIR}/src/report/replay_player.cpp.in
               ${CMAKE_BINARY_DIR}/generated/replay_player.cpp @ONLY)
target_sources(evovox_report PRIVATE ${CMAKE_BINARY_DIR}/generated/replay_player.cpp)

file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/evovox/*.cpp)
# The benchmark scene is compiled in, so `evovox bench` runs from any folder.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/blob110.vxa)
file(READ ${CMAKE_SOURCE_DIR}/bench/blob110.vxa EVOVOX_BLOB110_VXA)
configure_file(${CMAKE_SOURCE_DIR}/apps/evovox/bench_blob110.cpp.in
               ${CMAKE_BINARY_DIR}/generated/bench_blob110.cpp @ONLY)
add_executable(evovox ${app_sources} ${CMAKE_BINARY_DIR}/generated/bench_blob110.cpp)
target_include_directories(evovox PRIVATE ${CMAKE_SOURCE_DIR}/apps/evovox)
target_link_libraries(evovox PRIVATE evovox_experiment evovox_report CLI11::CLI11)
# `cmake --install build --prefix ~/.local` (scripts/install.sh) puts the program in ~/.local/bin.
install(TARGETS evovox RUNTIME DESTINATION bin)

if(EVOVOX_PYTHON)
  # python/*.cpp into build/python/evovox.cpython-*.so: `PYTHONPATH=build/python python3 -c "import evovox"`.
  file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/*.cpp)
  pybind11_add_module(evovox_python ${python_sources})
  set_target_properties(evovox_python PROPERTIES OUTPUT_NAME evovox LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
  target_compile_definitions(evovox_python PRIVATE EVOVOX_VERSION="${PROJECT_VERSION}")
  target_link_libraries(evovox_python PRIVATE evovox_experiment evovox_report Python3::NumPy)
  # Installed into the prefix's site-packages: PYTHONPATH=PREFIX/lib/python3.X/site-packages.
  set(EVOVOX_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
      CACHE STRING "Where cmake --install puts the Python module, under the prefix")
  install(TARGETS evovox_python LIBRARY DESTINATION ${EVOVOX_PYTHON_INSTALL_DIR})
endif()

if(EVOVOX_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # One test program per module folder under tests/, linked with that module alone (and what it
  # links), so a test that reaches above its layer does not build. tests/cli tests the program:
  # its commands, their outputs (read back with any library) and the docs.
  set(evovox_test_links_cli evovox_experiment evovox_report)
  foreach(module base physics develop io task exec evolve experiment report cli)
    file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/${module}/*.cpp)
    if(test_sources)
      add_executable(test_${module} ${test_sources})
      target_include_directories(test_${module} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
      if(DEFINED evovox_test_links_${module})
        target_link_libraries(test_${module} PRIVATE ${evovox_test_links_${module}} GTest::gtest_main)
      else()
        target_link_libraries(test_${module} PRIVATE evovox_${module} GTest::gtest_main)
      endif()
      target_compile_definitions(test_${module} PRIVATE
        EVOVOX_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
        EVOVOX_BINARY="$<TARGET_FILE:evovox>"
        EVOVOX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
      add_dependencies(test_${module} evovox)
      gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${module})
    endif()
  endforeach()
  # The readers' mutation fuzzer (tests/fuzz/, docs/reliability.md, "Input"): a plain program
  # that .ci/run runs for a bounded time under AddressSanitizer and UBSan.
  add_executable(evovox_fuzz ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_readers.cpp)
  target_link_libraries(evovox_fuzz PRIVATE evovox_experiment evovox_report)
  # The Python tests and examples (python/tests/, examples/, docs/python.md), against the module and
  # the program of this build; the examples at a tiny scale.
  if(EVOVOX_PYTHON)
    set(evovox_python_env PYTHONPATH=${CMAKE_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg
        EVOVOX_BINARY=$<TARGET_FILE:evovox> EVOVOX_SOURCE_DIR=${CMAKE_SOURCE_DIR})
    add_test(NAME python.pytest COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/python/tests)
    # Run as programs (their #!/usr/bin/python3 and executable bit) when the module is built for that
    # interpreter, as the README runs them; through the interpreter otherwise.
    set(evovox_example_runner ${Python3_EXECUTABLE})
    if(Python3_EXECUTABLE STREQUAL "/usr/bin/python3")
      set(evovox_example_runner "")
    endif()
    add_test(NAME python.example_deap_ga COMMAND ${evovox_example_runner} ${CMAKE_SOURCE_DIR}/examples/deap_ga.py
             --population 4 --generations 1 --duration 0.2 --threads 2)
    add_test(NAME python.example_plot_trajectory COMMAND ${evovox_example_runner} ${CMAKE_SOURCE_DIR}/examples/plot_trajectory.py
             --seed 1 --duration 0.2 --out ${CMAKE_BINARY_DIR}/python/trajectory.png)
    set_tests_properties(python.pytest python.example_deap_ga python.example_plot_trajectory PROPERTIES
                         ENVIRONMENT "${evovox_python_env}" TIMEOUT 600)
  endif()
  # scripts/install.sh (both README commands run it) into a prefix of the build tree: the program
  # lands in PREFIX/bin, where PATH finds it.
  add_test(NAME install.puts_the_program_in_prefix_bin
           COMMAND bash -c "rm -rf \"$1\" && bash \"$2/scripts/install.sh\" \"$3\" \"$1\" && \"$1/bin/evovox\" --version"
                   install.sh ${CMAKE_BINARY_DIR}/install-test ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  # scripts/viewer_install.sh (scripts/setup.sh's npm step) against a stand-in npm: offline set-up.
  add_test(NAME scripts.viewer_install_runs_npm_only_when_needed
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/scripts/test_viewer_install.sh)
  # scripts/compare_algorithms.sh (docs/algorithms.md) at a tiny scale.
  add_test(NAME scripts.compare_algorithms_runs_every_pairing
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/scripts/test_compare_algorithms.sh ${CMAKE_BINARY_DIR})
  # Every tracked C++ file is formatted as .clang-format says (scripts/check_format.sh; clang-format
  # comes with scripts/setup.sh).
  add_test(NAME scripts.sources_follow_clang_format COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check_format.sh)
  # The MPI tests (tests/experiment/test_mpi.cpp) run the program under this mpirun; without MPI they
  # compile to nothing.
  if(EVOVOX_MPI AND TARGET test_experiment AND MPIEXEC_EXECUTABLE)
    target_compile_definitions(test_experiment PRIVATE EVOVOX_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endif()
endif()

if(EVOVOX_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  if(bench_sources)
    add_executable(evovox_microbench ${bench_sources})
    target_link_libraries(evovox_microbench PRIVATE evovox_experiment benchmark::benchmark)
    target_compile_definitions(evovox_microbench PRIVATE EVOVOX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endif()
endif()

# AFP against NSGA-II on ZDT1 (bench/nsga2/, docs/evolve.md): a comparison program, off by
# default because pagmo (libpagmo-dev) pulls in Boost; scripts/afp_vs_nsga2.sh turns it on.
option(EVOVOX_PAGMO "Build the AFP vs NSGA-II comparison (needs libpagmo-dev)" OFF)
if(EVOVOX_PAGMO)
  find_package(Pagmo REQUIRED)
  add_executable(afp_vs_nsga2 bench/nsga2/afp_vs_nsga2.cpp)
  target_include_directories(afp_vs_nsga2 PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/tests/evolve)
  target_link_libraries(afp_vs_nsga2 PRIVATE evovox_evolve Pagmo::pagmo)
endif()
