cmake_minimum_required(VERSION 3.16)
# C is needed: VTK::mpi links MPI::MPI_C.
project(ParaViz VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

option(PARAVIZ_BUILD_PLUGIN "Build the ParaView plugin (needs paraview-dev)" ON)
option(PARAVIZ_BUILD_TESTING "Build the tests" ON)
# The VTK-free core alone (src/: compositing, decomposition, layout, statistics, sphere culling,
# the readers' text handling, the in situ options) and its tests, with MPI, zlib and GoogleTest
# only: what a simulation code that embeds the core builds. No ParaView, no OSMesa, no plugin,
# no headless renderer, no benchmarks.
option(PARAVIZ_CORE_ONLY "Build and test only the VTK-free core (MPI, zlib, GoogleTest)" OFF)
if (PARAVIZ_CORE_ONLY)
  set(PARAVIZ_BUILD_PLUGIN OFF)
endif ()

find_package(MPI REQUIRED COMPONENTS C CXX)
if (NOT PARAVIZ_CORE_ONLY)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)

  # ParaView 5.11 (with its VTK and IceT). Ask for components: without them the config looks
  # for the Qt5 development packages, which the plugin does not need.
  find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager
    RemotingViews VTKExtensionsCore)
endif ()

# MPI launcher for the MPI tests (oversubscribed: CI machines have 2 cores).
set(PARAVIZ_MPIEXEC "${MPIEXEC_EXECUTABLE}")
set(PARAVIZ_MPIEXEC_FLAGS --oversubscribe)
execute_process(COMMAND id -u OUTPUT_VARIABLE _paraviz_uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if (_paraviz_uid STREQUAL "0")
  list(APPEND PARAVIZ_MPIEXEC_FLAGS --allow-run-as-root)
endif ()
# Open MPI busy-polls while a rank waits; with more ranks than cores that starves the ranks that
# have work. Yielding when idle made the oversubscribed 6- and 7-rank pvbatch tests 4-7x faster.
execute_process(COMMAND "${MPIEXEC_EXECUTABLE}" --version OUTPUT_VARIABLE _paraviz_mpi_version
  ERROR_QUIET)
if (_paraviz_mpi_version MATCHES "Open MPI|OpenRTE")
  list(APPEND PARAVIZ_MPIEXEC_FLAGS --mca mpi_yield_when_idle 1)
endif ()

# The algorithm core (no VTK) and the OSMesa sphere renderer.
add_subdirectory(src)

# The VTK module and the ParaView plugin (cmake/ParaVizPlugin.cmake).
if (PARAVIZ_BUILD_PLUGIN)
  include(cmake/ParaVizPlugin.cmake)
endif ()

# In situ: paraviz-lammps, LAMMPS through Catalyst (InSitu/CMakeLists.txt; needs the plugin).
set(PARAVIZ_HAVE_INSITU OFF)
if (PARAVIZ_BUILD_PLUGIN)
  add_subdirectory(InSitu)
endif ()

# Tests are registered from Benchmarks/ and Testing/: enable them before either is added.
if (PARAVIZ_BUILD_TESTING)
  enable_testing()
endif ()

# Benchmarks (programs that print tables; their quick mode is a test).
if (NOT PARAVIZ_CORE_ONLY)
  add_subdirectory(Benchmarks)
endif ()

if (PARAVIZ_BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
