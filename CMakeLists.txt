cmake_minimum_required(VERSION 3.13.4)

# Release is the default: deal.II's debug library is ten times slower.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING "Debug or Release" FORCE)
endif()

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

project(ifem CXX)

foreach(_feature MPI TRILINOS P4EST)
  if(NOT DEAL_II_WITH_${_feature})
    message(FATAL_ERROR "ifem needs deal.II configured with ${_feature}")
  endif()
endforeach()

file(GLOB_RECURSE IFEM_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/source/base/*.cc
  ${CMAKE_SOURCE_DIR}/source/io/*.cc
  ${CMAKE_SOURCE_DIR}/source/fluid/*.cc
  ${CMAKE_SOURCE_DIR}/source/solid/*.cc
  ${CMAKE_SOURCE_DIR}/source/lac/*.cc
  ${CMAKE_SOURCE_DIR}/source/coupling/*.cc
  ${CMAKE_SOURCE_DIR}/source/ifem/*.cc)

# MUMPS, called directly by lac::MumpsFactorisation (several right-hand sides per solve,
# entries of the inverse); Debian's libmumps-dev, which Trilinos's Amesos uses as well.
find_path(MUMPS_INCLUDE_DIR dmumps_c.h)
find_library(MUMPS_LIBRARY dmumps)
if(NOT MUMPS_INCLUDE_DIR OR NOT MUMPS_LIBRARY)
  message(FATAL_ERROR "ifem needs MUMPS (dmumps_c.h and libdmumps; Debian: libmumps-dev)")
endif()

# The application (source/app/): the command line, the scene file, the scenes; all but
# main() are the scene runner's library, which tutorial step-6 uses too.
file(GLOB IFEM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/app/*.cc)
list(REMOVE_ITEM IFEM_APP_SOURCES ${CMAKE_SOURCE_DIR}/source/app/main.cc)

# The library (the method's modules); its file is libifem.so, its target name differs from
# the application's.
add_library(ifem_lib SHARED ${IFEM_SOURCES})
set_target_properties(ifem_lib PROPERTIES OUTPUT_NAME ifem)
target_include_directories(ifem_lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_include_directories(ifem_lib PRIVATE ${MUMPS_INCLUDE_DIR})
target_link_libraries(ifem_lib ${MUMPS_LIBRARY})
deal_ii_setup_target(ifem_lib)

# The scene runner (libifem_app.so) and the application on it: `ifem scene.prm`.
add_library(ifem_app SHARED ${IFEM_APP_SOURCES})
target_link_libraries(ifem_app ifem_lib)
deal_ii_setup_target(ifem_app)
add_executable(ifem ${CMAKE_SOURCE_DIR}/source/app/main.cc)
target_link_libraries(ifem ifem_app)
deal_ii_setup_target(ifem)

# Benchmark programs (contrib/bench/*.cc), run by the scripts next to them.
add_executable(bench_coupling_cost ${CMAKE_SOURCE_DIR}/contrib/bench/coupling_cost.cc)
target_link_libraries(bench_coupling_cost ifem_lib)
deal_ii_setup_target(bench_coupling_cost)

# The same library and application against deal.II's debug library (assertions on), for
# the fast tests; built only when asked (contrib/setup.sh --tests).
option(IFEM_DEBUG_TESTS "Also build ifem_debug and run the fast tests with it" OFF)
if(IFEM_DEBUG_TESTS)
  add_library(ifem_lib_debug SHARED ${IFEM_SOURCES})
  set_target_properties(ifem_lib_debug PROPERTIES OUTPUT_NAME ifem.g)
  target_include_directories(ifem_lib_debug PUBLIC ${CMAKE_SOURCE_DIR}/include)
  target_include_directories(ifem_lib_debug PRIVATE ${MUMPS_INCLUDE_DIR})
  target_link_libraries(ifem_lib_debug ${MUMPS_LIBRARY})
  deal_ii_setup_target(ifem_lib_debug DEBUG)
  add_executable(ifem_debug ${IFEM_APP_SOURCES} ${CMAKE_SOURCE_DIR}/source/app/main.cc)
  target_link_libraries(ifem_debug ifem_lib_debug)
  deal_ii_setup_target(ifem_debug DEBUG)
endif()

enable_testing()
add_subdirectory(tests)

# The tutorial steps (examples/step-N), built against the library and run in ctest.
option(IFEM_EXAMPLES "Build the tutorial steps in examples/ and run them in ctest" ON)
if(IFEM_EXAMPLES)
  add_subdirectory(examples)
endif()

# The API reference and the tutorial pages: `make doc` (doxygen, from Debian; installed by
# `contrib/install-dependencies.sh --doc`), HTML in build/doc/html/index.html.
find_package(Doxygen QUIET)
find_package(Python3 COMPONENTS Interpreter QUIET)
if(DOXYGEN_FOUND AND Python3_FOUND)
  add_subdirectory(doc/doxygen)
else()
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND} -E echo
      "doc: doxygen (and python3) not found; run contrib/install-dependencies.sh --doc and cmake again"
    COMMAND ${CMAKE_COMMAND} -E false)
endif()
