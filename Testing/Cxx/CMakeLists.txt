# Unit tests of the ParaViz core: pure functions, no MPI launcher needed.
add_executable(paraviz_core_tests
  TestBalance.cxx
  TestHugePages.cxx
  TestBisection.cxx
  TestParallelepiped.cxx
  TestDecomposition.cxx
  TestDistinctValues.cxx
  TestHiddenBoxes.cxx
  TestLayout.cxx
  TestLocalOrigin.cxx
  TestVisibilityRank.cxx
  TestReductionSchedule.cxx
  TestSphereCulling.cxx
  TestSubImage.cxx)
target_link_libraries(paraviz_core_tests PRIVATE paraviz_core GTest::gtest GTest::gtest_main)
gtest_discover_tests(paraviz_core_tests DISCOVERY_TIMEOUT 60)

# The in situ driver's command line and input split (VTK-free, src/insitu).
add_executable(paraviz_insitu_options_tests TestInSituOptions.cxx)
target_link_libraries(paraviz_insitu_options_tests PRIVATE paraviz_insitu_options GTest::gtest
  GTest::gtest_main)
gtest_discover_tests(paraviz_insitu_options_tests DISCOVERY_TIMEOUT 60)

# paraviz_core_mpi_test(<name> <np> <target> <timeout> <pass regex> [args...]): one MPI test of
# the core: <target> with [args...] on <np> ranks (also its PROCESSORS), passed when its output
# matches <pass regex>.
function (paraviz_core_mpi_test name np target timeout pass)
  add_test(NAME "${name}"
    COMMAND ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS} -np ${np} $<TARGET_FILE:${target}> ${ARGN})
  set_tests_properties("${name}" PROPERTIES
    PROCESSORS ${np} TIMEOUT ${timeout} PASS_REGULAR_EXPRESSION "${pass}")
endfunction ()

# paraviz_core_grid_mpi_tests(<prefix> <target> <np,px,py,pz>...): per case the test
# <prefix>_np<np>_<px>x<py>x<pz>, <target> on np ranks with the grid px py pz ("PASSED").
function (paraviz_core_grid_mpi_tests prefix target)
  foreach (_case IN LISTS ARGN)
    string(REPLACE "," ";" _c "${_case}")
    list(GET _c 0 _np)
    list(GET _c 1 _px)
    list(GET _c 2 _py)
    list(GET _c 3 _pz)
    paraviz_core_mpi_test(${prefix}_np${_np}_${_px}x${_py}x${_pz} ${_np} ${target} 300 "PASSED"
      ${_px} ${_py} ${_pz})
  endforeach ()
endfunction ()

# The compositors over MPI with a CPU ray caster (no GL): pixel-identical to a serial cast.
# Each test names its rank count and grid; the rank counts cover 1, primes, odd and even.
add_executable(paraviz_compositor_mpi_test TestCompositorMPI.cxx)
target_link_libraries(paraviz_compositor_mpi_test PRIVATE paraviz_core)
paraviz_core_grid_mpi_tests(core_composite paraviz_compositor_mpi_test "1,1,1,1" "2,2,1,1"
  "3,3,1,1" "5,5,1,1" "6,3,2,1" "7,1,1,7" "8,2,2,2" "12,2,2,3" "12,3,2,2" "6,1,2,3")

# The same over random bisection (k-d tree) layouts, every exchange, at 2 to 8 ranks.
foreach (_np IN ITEMS 2 3 4 5 7 8)
  paraviz_core_mpi_test(core_composite_bisection_np${_np} ${_np} paraviz_compositor_mpi_test 300
    "PASSED" bisection)
endforeach ()

# layout::Resolve over MPI (GoogleTest with its own MPI main) at one, two and three ranks.
add_executable(paraviz_layout_mpi_test TestLayoutMPI.cxx)
target_link_libraries(paraviz_layout_mpi_test PRIVATE paraviz_core GTest::gtest)
foreach (_np IN ITEMS 1 2 3)
  paraviz_core_mpi_test(core_layout_resolve_np${_np} ${_np} paraviz_layout_mpi_test 120
    "layout MPI test: all ranks passed")
endforeach ()

# PointTransport (the point exchange's all-to-all, in rounds) at one to five ranks.
add_executable(paraviz_point_transport_mpi_test TestPointTransportMPI.cxx)
target_link_libraries(paraviz_point_transport_mpi_test PRIVATE paraviz_core GTest::gtest)
foreach (_np IN ITEMS 1 2 3 5)
  paraviz_core_mpi_test(core_point_transport_np${_np} ${_np} paraviz_point_transport_mpi_test 120
    "point transport MPI test: all ranks passed")
endforeach ()

# The hidden-box test (HiddenBoxes.h): answers against the pixels at 1 to 8 ranks (primes too).
add_executable(paraviz_hidden_boxes_mpi_test TestHiddenBoxesMPI.cxx)
target_link_libraries(paraviz_hidden_boxes_mpi_test PRIVATE paraviz_core GTest::gtest)
foreach (_np IN ITEMS 1 2 3 5 8)
  paraviz_core_mpi_test(core_hidden_boxes_np${_np} ${_np} paraviz_hidden_boxes_mpi_test 120
    "hidden boxes MPI test: all ranks passed")
endforeach ()

# The core's statistics keys and compositor names, printed for the vocabulary test
# (Testing/Python/test_vocabulary.py, registered in Testing/Python/CMakeLists.txt).
add_executable(paraviz_vocabulary PrintVocabulary.cxx)
target_link_libraries(paraviz_vocabulary PRIVATE paraviz_core)

# The swap exchange and occlusion-aware sending: the schedule and the coverage masks as pure
# functions, then over MPI (pixel-identical to a serial cast, exact byte/pixel counts).
add_executable(paraviz_exchange_tests TestSwapSchedule.cxx)
target_link_libraries(paraviz_exchange_tests PRIVATE paraviz_core GTest::gtest GTest::gtest_main)
gtest_discover_tests(paraviz_exchange_tests DISCOVERY_TIMEOUT 60)
add_executable(paraviz_exchange_mpi_test TestExchangeMPI.cxx)
target_link_libraries(paraviz_exchange_mpi_test PRIVATE paraviz_core)
paraviz_core_grid_mpi_tests(core_exchange paraviz_exchange_mpi_test "1,1,1,1" "2,2,1,1" "3,1,1,3"
  "5,5,1,1" "6,2,3,1" "7,1,7,1" "8,2,2,2" "12,3,2,2" "12,2,3,2" "16,4,2,2")
