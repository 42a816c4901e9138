# Google Benchmark suite (Debian libbenchmark-dev): `cmake --preset bench && cmake --build --preset bench`,
# then benchmarks/run_benchmarks.sh runs both programs and draws docs/figures/ (see docs/benchmarks.md).
#
#   vereshchagin_bench_chains  generated chains: every policy x n x m at the tip, constraints spread over
#                              intermediate links, FK/RNEA/CRBA/ABA, and KDL on the same chains
#   vereshchagin_bench_kuka    robots/kuka_lwr.urdf, regular poses and the stretched singularity,
#                              repeated (medians), with KDL in the same run (needs vereshchagin::urdf)
#   vereshchagin_bench_floating the KUKA on a free-flyer against the same arm behind six one-DoF joints, and
#                              the biped (robots/biped.urdf) floating and fixed, both soles held
#   vereshchagin_profile_kuka  a plain driver (no Google Benchmark) for valgrind --tool=callgrind / perf
#
# KDL (liborocos-kdl-dev) is optional: when find_package(orocos_kdl) succeeds, its rows are compiled
# into the same programs, so that every ratio comes from one run. kdl_parser is not used (its catkin
# package config breaks configuration here): the KDL chains are built from our models in code.

find_package(benchmark REQUIRED)
# Off in the bench-native preset: Debian's KDL is built for the baseline ISA, and its classes inlined into
# -march=native code crash (ChainHdSolver_Vereshchagin's destructor frees a bad pointer).
option(VERESHCHAGIN_BENCH_WITH_KDL "Compile the KDL rows into the benchmarks when orocos_kdl is found" ON)
if(VERESHCHAGIN_BENCH_WITH_KDL)
  find_package(orocos_kdl QUIET)
endif()
if(orocos_kdl_FOUND)
  find_path(VERESHCHAGIN_KDL_INCLUDE_DIR kdl/chainhdsolver_vereshchagin.hpp HINTS ${orocos_kdl_INCLUDE_DIRS})
  mark_as_advanced(VERESHCHAGIN_KDL_INCLUDE_DIR)
endif()
if(orocos_kdl_FOUND AND VERESHCHAGIN_KDL_INCLUDE_DIR)
  message(STATUS "Benchmarks: KDL rows enabled (orocos_kdl ${orocos_kdl_VERSION})")
  set(VERESHCHAGIN_BENCH_KDL ON)
else()
  message(STATUS "Benchmarks: KDL rows skipped (orocos_kdl not found)")
  set(VERESHCHAGIN_BENCH_KDL OFF)
endif()

function(vereshchagin_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE vereshchagin::vereshchagin ${ARG_LIBRARIES})
  target_compile_definitions(${name} PRIVATE VERESHCHAGIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(VERESHCHAGIN_BENCH_KDL)
    target_compile_definitions(${name} PRIVATE VERESHCHAGIN_BENCH_HAVE_KDL=1)
    target_include_directories(${name} SYSTEM PRIVATE ${VERESHCHAGIN_KDL_INCLUDE_DIR} ${orocos_kdl_INCLUDE_DIRS})
    target_link_libraries(${name} PRIVATE ${orocos_kdl_LIBRARIES})
  endif()
  vereshchagin_target_warnings(${name})
endfunction()

vereshchagin_add_benchmark(vereshchagin_bench_chains SOURCES bench_chains.cpp LIBRARIES benchmark::benchmark)

if(TARGET vereshchagin::urdf)
  vereshchagin_add_benchmark(vereshchagin_bench_kuka SOURCES bench_kuka.cpp
                             LIBRARIES vereshchagin::urdf benchmark::benchmark)
  vereshchagin_add_benchmark(vereshchagin_bench_floating SOURCES bench_floating.cpp
                             LIBRARIES vereshchagin::urdf benchmark::benchmark)
  vereshchagin_add_benchmark(vereshchagin_profile_kuka SOURCES profile_kuka.cpp LIBRARIES vereshchagin::urdf)
  # Line-level debug information for callgrind_annotate / perf report; the code is the same -O3 code.
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(vereshchagin_profile_kuka PRIVATE -g)
  endif()
else()
  message(STATUS "Benchmarks: the KUKA LWR programs need vereshchagin::urdf (VERESHCHAGIN_WITH_URDF=ON)")
endif()
