# ParaViz data tests: the readers' VTK-free text handling (GoogleTest), the LAMMPS / XYZ readers
# and the partition filter as MPI programs at several rank counts, and the pvbatch demo at small
# size.

# src/io/AtomText (no VTK, no MPI): line reader, line index, tokens, numbers, element table.
find_package(ZLIB REQUIRED) # the tests write gzip files
add_executable(paraviz_atomtext_tests TestAtomText.cxx TestLineScan.cxx TestLAMMPSDump.cxx
  TestXYZIndex.cxx TestReadAhead.cxx)
target_link_libraries(paraviz_atomtext_tests PRIVATE paraviz_atomtext ZLIB::ZLIB GTest::gtest
  GTest::gtest_main)
gtest_discover_tests(paraviz_atomtext_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "data")

# One table of covalent radii: the readers' (src/io/Elements.cxx) and paraviz.md's must agree.
add_executable(PrintElementRadii PrintElementRadii.cxx)
target_link_libraries(PrintElementRadii PRIVATE paraviz_atomtext)
find_program(PARAVIZ_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if (NOT PARAVIZ_PYTHON3)
  find_program(PARAVIZ_PYTHON3 NAMES python3)
endif ()
if (PARAVIZ_PYTHON3)
  add_test(NAME paraviz_element_radii
    COMMAND "${PARAVIZ_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/check_element_radii.py"
      $<TARGET_FILE:PrintElementRadii> "${PROJECT_SOURCE_DIR}/Plugin/paraviz/md.py")
  set_tests_properties(paraviz_element_radii PROPERTIES TIMEOUT 60 LABELS "data"
    PASS_REGULAR_EXPRESSION "element radii \\(92 elements\\): passed")
endif ()
#
# They link the ParaViz I/O module (VTKModule/IO, target ParaViz::IO, built by the plugin build in
# cmake/ParaVizPlugin.cmake). Skipped with a message when the plugin is not built.
if (NOT TARGET ParaViz::IO)
  message(STATUS "ParaViz data tests skipped: the plugin (ParaViz::IO) is not built")
  return ()
endif ()

set(_paraviz_data_mpiexec ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS})

foreach (_paraviz_test IN ITEMS TestParaVizPartition TestParaVizReaders TestParaVizReadMemory)
  add_executable(${_paraviz_test} ${_paraviz_test}.cxx ParaVizDataTestUtilities.h
    ParaVizReadMemory.h)
  target_include_directories(${_paraviz_test} PRIVATE
    "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${_paraviz_test} PRIVATE
    ParaViz::IO ParaViz::Common VTK::ParallelMPI VTK::mpi VTK::CommonDataModel ZLIB::ZLIB
    paraviz_atomtext)
endforeach ()

# The arrays whose ranges take one pass (VTKModule/Common/vtkParaVizRangeArrays.h) against VTK's.
add_executable(paraviz_range_array_tests TestParaVizRangeArrays.cxx)
target_link_libraries(paraviz_range_array_tests PRIVATE ParaViz::Common VTK::CommonDataModel
  GTest::gtest GTest::gtest_main)
gtest_discover_tests(paraviz_range_array_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "data")
# Not a test: the same ranges timed side by side (a table; docs/benchmarks.md).
add_executable(MeasureArrayRanges MeasureArrayRanges.cxx)
target_link_libraries(MeasureArrayRanges PRIVATE ParaViz::Common VTK::CommonDataModel)

# Not a test: one parallel read measured per rank (times, byte counters, peak memory).
add_executable(MeasureParaVizRead MeasureParaVizRead.cxx ParaVizReadMemory.h)
target_link_libraries(MeasureParaVizRead PRIVATE
  ParaViz::IO VTK::ParallelMPI VTK::CommonDataModel VTK::CommonSystem)

# Partition: every atom on exactly one rank, inside its box, arrays intact, metadata right.
foreach (_np IN ITEMS 1 2 3 4 6)
  add_test(NAME paraviz_partition_np${_np}
    COMMAND ${_paraviz_data_mpiexec} -np ${_np} $<TARGET_FILE:TestParaVizPartition>)
  set_tests_properties(paraviz_partition_np${_np} PROPERTIES
    PROCESSORS ${_np} TIMEOUT 120 LABELS "data;mpi"
    PASS_REGULAR_EXPRESSION "TestParaVizPartition on ${_np} rank\\(s\\).*: passed")
endforeach ()

# Readers: the test writes its own files (prefixed by the rank count) into its working directory.
# 16 ranks (oversubscribed): the bytes each rank reads.
foreach (_np IN ITEMS 1 2 3 4 16)
  add_test(NAME paraviz_readers_np${_np}
    COMMAND ${_paraviz_data_mpiexec} -np ${_np} $<TARGET_FILE:TestParaVizReaders>
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(paraviz_readers_np${_np} PROPERTIES
    PROCESSORS ${_np} TIMEOUT 120 LABELS "data;mpi"
    PASS_REGULAR_EXPRESSION "TestParaVizReaders on ${_np} rank\\(s\\): passed")
endforeach ()

# One rank that Open MPI does not bind to a core: ReadAhead's Automatic has a CPU for the
# read-ahead wherever the machine has 2 (the bound runs above leave it off).
add_test(NAME paraviz_readers_np1_unbound
  COMMAND ${_paraviz_data_mpiexec} --bind-to none -np 1 $<TARGET_FILE:TestParaVizReaders>
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/unbound")
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/unbound")
set_tests_properties(paraviz_readers_np1_unbound PROPERTIES
  PROCESSORS 2 TIMEOUT 120 LABELS "data;mpi"
  PASS_REGULAR_EXPRESSION "TestParaVizReaders on 1 rank\\(s\\): passed")

# Memory: the peak of a parallel read of 800,000 atoms (written by the test into its working
# directory, ~46 MB, deleted after) at most 2x the atoms' own arrays on every rank (issue 11).
foreach (_np IN ITEMS 2 4)
  add_test(NAME paraviz_read_memory_np${_np}
    COMMAND ${_paraviz_data_mpiexec} -np ${_np} $<TARGET_FILE:TestParaVizReadMemory> 800000
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(paraviz_read_memory_np${_np} PROPERTIES
    PROCESSORS ${_np} TIMEOUT 120 LABELS "data;mpi"
    PASS_REGULAR_EXPRESSION "TestParaVizReadMemory on ${_np} rank\\(s\\), 800000 atoms: passed")
endforeach ()
# One rank: the parsed arrays are the output (no copy), at most 1.3x (TestParaVizReadMemory.cxx).
add_test(NAME paraviz_read_memory_np1
  COMMAND ${_paraviz_data_mpiexec} -np 1 $<TARGET_FILE:TestParaVizReadMemory> 800000 1.3
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(paraviz_read_memory_np1 PROPERTIES
  PROCESSORS 1 TIMEOUT 120 LABELS "data;mpi"
  PASS_REGULAR_EXPRESSION "TestParaVizReadMemory on 1 rank\\(s\\), 800000 atoms: passed")

# The sample-data generator must reproduce the committed samples' shape (atom counts, columns).
if (PARAVIZ_PYTHON3)
  add_test(NAME paraviz_data_generator
    COMMAND "${PARAVIZ_PYTHON3}" "${PROJECT_SOURCE_DIR}/Data/generate_alumina.py" --check
      --out-dir "${CMAKE_CURRENT_BINARY_DIR}/generator")
  set_tests_properties(paraviz_data_generator PROPERTIES TIMEOUT 120 LABELS "data"
    PASS_REGULAR_EXPRESSION "generator check: passed")
endif ()

find_program(PARAVIZ_PVBATCH NAMES pvbatch)
find_program(PARAVIZ_XVFB NAMES Xvfb)

# The reader / partition proxies (Plugin/ParaVizData.xml) and paraviz.md under pvbatch.
if (PARAVIZ_PVBATCH AND PARAVIZ_XVFB AND PARAVIZ_PLUGIN_DIR)
  string(REPLACE ";" " " _paraviz_data_flags "${PARAVIZ_MPIEXEC_FLAGS}")
  foreach (_np IN ITEMS 1 3)
    add_test(NAME paraviz_data_pvbatch_np${_np}
      COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_pvbatch.sh" ${_np}
        "${CMAKE_CURRENT_SOURCE_DIR}/test_data_pvbatch.py" --plugin-dir "${PARAVIZ_PLUGIN_DIR}"
        --data-dir "${PROJECT_SOURCE_DIR}/Data"
        --work "${CMAKE_CURRENT_BINARY_DIR}/pvbatch_np${_np}")
    set_tests_properties(paraviz_data_pvbatch_np${_np} PROPERTIES
      PROCESSORS ${_np} TIMEOUT 300 LABELS "data;pvbatch"
      ENVIRONMENT "PARAVIZ_MPIEXEC=${PARAVIZ_MPIEXEC};PARAVIZ_MPIEXEC_FLAGS=${_paraviz_data_flags}"
      PASS_REGULAR_EXPRESSION "data pvbatch test on ${_np} ranks: passed")
  endforeach ()
endif ()

# The demo (scripts/run-demo.sh) at small size: pvbatch on 4 ranks, the alumina sample, the image
# and the composite-time table. Needs pvbatch, Xvfb and the built plugin.
if (PARAVIZ_PVBATCH AND PARAVIZ_XVFB)
  add_test(NAME paraviz_demo_small_np4
    COMMAND "${PROJECT_SOURCE_DIR}/scripts/run-demo.sh" --small
      --build-dir "${CMAKE_BINARY_DIR}" --out-dir "${CMAKE_CURRENT_BINARY_DIR}/demo")
  set_tests_properties(paraviz_demo_small_np4 PROPERTIES
    PROCESSORS 4 TIMEOUT 300 LABELS "data;demo;pvbatch"
    PASS_REGULAR_EXPRESSION "demo: passed")
endif ()
