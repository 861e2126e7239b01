# Benchmarks: paraviz-bench, the program behind the paper's Figures 3-5 and the error-vs-time
# comparison, and its quick-mode CTest tests.
#
# paraviz-bench links the OSMesa sphere renderer (paraviz_render) and ParaView's bundled IceT
# core + MPI layer (never IceT's GL layer: ParaView's GL is GLX, the renderer's is OSMesa).

set(_paraviz_bench_sources
  "${CMAKE_CURRENT_SOURCE_DIR}/paraviz_bench.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/BenchOptions.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/BenchExperiment.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/BenchModel.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/IceTCompositor.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/BenchScene.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/ImageError.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/CostModel.cxx")

# ParaView's IceT core and MPI layer are optional parts of a ParaView build: no IceT, no bench.
if (NOT TARGET ParaView::vtkIceTCore OR NOT TARGET ParaView::vtkIceTMPI)
  message(STATUS "paraviz-bench: ParaView's IceT targets not found; the benchmark is not built")
else ()
  # IceT's headers: take them from ParaView::icet's include directories without linking that
  # interface target (it would pull in vtkIceTGL and with it VTK's OpenGL).
  get_target_property(_paraviz_icet_includes ParaView::icet INTERFACE_INCLUDE_DIRECTORIES)

  add_executable(paraviz_bench ${_paraviz_bench_sources})
  set_target_properties(paraviz_bench PROPERTIES OUTPUT_NAME paraviz-bench)
  target_include_directories(paraviz_bench PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}"
    ${_paraviz_icet_includes})
  target_link_libraries(paraviz_bench PRIVATE paraviz_core paraviz_render
    ParaView::vtkIceTCore ParaView::vtkIceTMPI MPI::MPI_CXX)
  target_compile_options(paraviz_bench PRIVATE -Wall -Wextra)

  if (PARAVIZ_BUILD_TESTING)
    # Quick mode on 4 ranks (a 2x2x1 grid): every compositor must reproduce the serial render
    # of all atoms exactly where it should (spheres inside their boxes: ParaViz, ZBuffer,
    # IceT-depth and IceT-ordered identical to the reference, zero differing pixels). A second
    # run with straddling spheres checks that the depth compositors stay exact while the
    # ordering compositors show (and the benchmark reports) their box-face error.
    add_test(NAME bench_quick_np4
      COMMAND ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS} -np 4 $<TARGET_FILE:paraviz_bench>
        --quick --check --csv "${CMAKE_CURRENT_BINARY_DIR}/bench_quick_np4.csv")
    add_test(NAME bench_quick_straddle_np4
      COMMAND ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS} -np 4 $<TARGET_FILE:paraviz_bench>
        --quick --straddle --check
        --csv "${CMAKE_CURRENT_BINARY_DIR}/bench_quick_straddle_np4.csv")
    # The check itself must bite: IceT-ordered given the back-to-front order has to fail it.
    add_test(NAME bench_check_detects_wrong_order_np4
      COMMAND ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS} -np 4 $<TARGET_FILE:paraviz_bench>
        --quick --check --frames 1 --compositors IceT-ordered --reverse-order)
    set_tests_properties(bench_check_detects_wrong_order_np4 PROPERTIES
      PASS_REGULAR_EXPRESSION "CHECK FAILED: IceT-ordered differs from the serial render")
    # Every exchange (tree, swap, Auto) with and without occlusion masks, one row each, on the
    # same sub-images at 3, 5 (primes: folding) and 8 ranks: each must give the serial render
    # exactly, and tree/swap rows must report the exchange they asked for.
    set(_paraviz_bench_exchange_tests)
    foreach (_np 3 5 8)
      add_test(NAME bench_exchanges_np${_np}
        COMMAND ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS} -np ${_np} $<TARGET_FILE:paraviz_bench>
          --quick --check --compositors ParaViz,ZBuffer --exchange tree,swap,auto --masks off,on
          --csv "${CMAKE_CURRENT_BINARY_DIR}/bench_exchanges_np${_np}.csv")
      list(APPEND _paraviz_bench_exchange_tests bench_exchanges_np${_np})
    endforeach ()
    set_tests_properties(bench_quick_np4 bench_quick_straddle_np4
      bench_check_detects_wrong_order_np4 ${_paraviz_bench_exchange_tests} PROPERTIES
      TIMEOUT 120 PROCESSORS 2 LABELS "bench;mpi")
  endif ()
endif ()
