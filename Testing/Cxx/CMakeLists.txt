# Unit tests of the ParaViz core: pure functions, no MPI launcher needed.
add_executable(paraviz_core_tests
  TestDecomposition.cxx
  TestVisibilityRank.cxx
  TestReductionSchedule.cxx
  TestSubImage.cxx)
target_link_libraries(paraviz_core_tests PRIVATE paraviz_core GTest::gtest GTest::gtest_main)
gtest_discover_tests(paraviz_core_tests DISCOVERY_TIMEOUT 60)
