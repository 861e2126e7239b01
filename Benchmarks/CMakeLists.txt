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
  "${CMAKE_CURRENT_SOURCE_DIR}/BenchRenderCost.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/IceTCompositor.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/BenchScene.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/ImageError.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/CostModel.cxx")

# paraviz-plan-bench: a rank's part of the hidden-box test's plan against the whole plan, up to
# 13,824 ranks' rectangles; core only. Its quick run is a test: the plans must be the same.
add_executable(paraviz_plan_bench "${CMAKE_CURRENT_SOURCE_DIR}/PlanHiddenBench.cxx")
set_target_properties(paraviz_plan_bench PROPERTIES OUTPUT_NAME paraviz-plan-bench)
target_link_libraries(paraviz_plan_bench PRIVATE paraviz_core)
target_compile_options(paraviz_plan_bench PRIVATE -Wall -Wextra)
if (PARAVIZ_BUILD_TESTING)
  add_test(NAME bench_plan_hidden_quick COMMAND $<TARGET_FILE:paraviz_plan_bench> --max-k 8
    --repeat 1)
  set_tests_properties(bench_plan_hidden_quick PROPERTIES TIMEOUT 60 LABELS "bench"
    PASS_REGULAR_EXPRESSION "\\| 8x8x8 \\| 512 \\| inside \\| [0-9]+ \\| [^|]+ \\| [^|]+ \\| [^|]+ \\| [^|]+ \\| yes \\|")
endif ()

# paraviz-sprite-bench: small spheres on llvmpipe as geometry-shader triangles against point
# sprites (issue 22, item 4; docs/benchmarks.md). OSMesa only; a program, not a test.
add_executable(paraviz_sprite_bench "${CMAKE_CURRENT_SOURCE_DIR}/SpriteBench.cxx")
set_target_properties(paraviz_sprite_bench PROPERTIES OUTPUT_NAME paraviz-sprite-bench)
target_link_libraries(paraviz_sprite_bench PRIVATE PkgConfig::OSMesa)
target_compile_options(paraviz_sprite_bench PRIVATE -Wall -Wextra)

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
    # Every exchange (tree, swap, direct, Auto) with and without occlusion masks, one row each
    # (direct: one row, its scan is its masks), on the
    # same sub-images at 3, 5 (primes: folding) and 8 ranks: each must give the serial render
    # exactly, and tree/swap rows must report the exchange they asked for.
    set(_paraviz_bench_exchange_tests)
    foreach (_np 3 5 8)
      add_test(NAME bench_exchanges_np${_np}
        COMMAND ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS} -np ${_np} $<TARGET_FILE:paraviz_bench>
          --quick --check --compositors ParaViz,ZBuffer --exchange tree,swap,direct,auto --masks off,on
          --csv "${CMAKE_CURRENT_BINARY_DIR}/bench_exchanges_np${_np}.csv")
      list(APPEND _paraviz_bench_exchange_tests bench_exchanges_np${_np})
    endforeach ()
    set_tests_properties(bench_quick_np4 bench_quick_straddle_np4
      bench_check_detects_wrong_order_np4 ${_paraviz_bench_exchange_tests} PROPERTIES
      TIMEOUT 120 PROCESSORS 2 LABELS "bench;mpi")

    # Exact mode (the default: ghosts + owned-region clip) with straddling spheres: 0 differing
    # pixels for every compositor in every frame, both span encodings, at 2, 3, 6, 8 and 12
    # ranks (grids 2x1x1, 3x1x1, 3x2x1, 2x2x2, 3x2x2). Smaller frames than --quick keep 12 ranks
    # on two cores short.
    set(_paraviz_bench_exact_tests)
    foreach (_np 2 3 6 8 12)
      foreach (_encoding span runs)
        set(_name bench_straddle_exact_${_encoding}_np${_np})
        add_test(NAME ${_name}
          COMMAND ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS} -np ${_np}
            $<TARGET_FILE:paraviz_bench> --quick --straddle --check --encoding ${_encoding}
            --exchange tree,swap,direct --atoms-per-rank 2000 --width 192 --height 144)
        list(APPEND _paraviz_bench_exact_tests ${_name})
      endforeach ()
    endforeach ()
    # The negative control: the same command in the paper's mode must show the box-face error
    # (--check then requires ParaViz and IceT-ordered to differ from the serial render).
    add_test(NAME bench_straddle_approximate_differs_np4
      COMMAND ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS} -np 4 $<TARGET_FILE:paraviz_bench>
        --quick --straddle --check --approximate --atoms-per-rank 2000 --width 192 --height 144)
    # A count that is not a cube (3000 = 14.42^3: 29 sites along the two boxes of an axis, so the
    # uniform cuts would fall on lattice planes): the in-box scene must have no straddling
    # sphere and the straddling scene many (--check fails otherwise), both exact.
    add_test(NAME bench_noncube_inbox_np8
      COMMAND ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS} -np 8 $<TARGET_FILE:paraviz_bench>
        --quick --check --atoms-per-rank 3000 --width 192 --height 144)
    add_test(NAME bench_noncube_straddle_np8
      COMMAND ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS} -np 8 $<TARGET_FILE:paraviz_bench>
        --quick --straddle --check --atoms-per-rank 3000 --width 192 --height 144)
    # --render-cost (exact against approximate frame time, side by side) with straddling
    # spheres: every exact composite equals the serial render and every approximate one shows
    # the box-face error (--check), ranks rendering at once (2) and in turn (4, direct exchange).
    add_test(NAME bench_render_cost_exact_np2
      COMMAND ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS} -np 2 $<TARGET_FILE:paraviz_bench>
        --quick --straddle --check --render-cost --repeat 2 --atoms-per-rank 2000 --width 192
        --height 144)
    add_test(NAME bench_render_cost_exact_np4
      COMMAND ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS} -np 4 $<TARGET_FILE:paraviz_bench>
        --quick --straddle --check --render-cost --repeat 2 --render-in-turn --exchange direct
        --atoms-per-rank 2000 --width 192 --height 144)
    list(APPEND _paraviz_bench_exact_tests bench_render_cost_exact_np2
      bench_render_cost_exact_np4)
    set_tests_properties(${_paraviz_bench_exact_tests} bench_straddle_approximate_differs_np4
      bench_noncube_inbox_np8 bench_noncube_straddle_np8 PROPERTIES
      ENVIRONMENT "LP_NUM_THREADS=1" TIMEOUT 300 PROCESSORS 2 LABELS "bench;mpi")
    # paraviz-demo, exact by default: both composited images equal the serial render with
    # straddling spheres (--check: 0 differing pixels).
    if (TARGET paraviz-demo)
      add_test(NAME bench_demo_straddle_exact_np4
        COMMAND ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS} -np 4 $<TARGET_FILE:paraviz-demo>
          --straddle --check --atoms-per-rank 3000 --width 192 --height 144 --frames 3 --out "")
      # ... and its --approximate must not (the negative control: the check reports FAILED).
      add_test(NAME bench_demo_straddle_approximate_differs_np4
        COMMAND ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS} -np 4 $<TARGET_FILE:paraviz-demo>
          --straddle --check --approximate --atoms-per-rank 3000 --width 192 --height 144
          --frames 3 --out "")
      set_tests_properties(bench_demo_straddle_approximate_differs_np4 PROPERTIES
        PASS_REGULAR_EXPRESSION "check: FAILED")
      set_tests_properties(bench_demo_straddle_exact_np4
        bench_demo_straddle_approximate_differs_np4 PROPERTIES
        ENVIRONMENT "LP_NUM_THREADS=1" TIMEOUT 300 PROCESSORS 2 LABELS "bench;mpi")
    endif ()
  endif ()
endif ()
