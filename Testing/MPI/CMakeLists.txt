# MPI tests of the compositors: render with OSMesa on every rank, composite, compare with a serial
# render (pixel-identical, see TestCompositeParity.cxx). Each test runs at an explicit rank count
# (in its name) through ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS} -np N.
if (NOT TARGET paraviz_render)
  return ()
endif ()

add_executable(TestCompositeParity TestCompositeParity.cxx)
target_link_libraries(TestCompositeParity PRIVATE paraviz_render paraviz_core MPI::MPI_CXX)
target_compile_options(TestCompositeParity PRIVATE -Wall -Wextra)

# paraviz_add_mpi_test(<prefix> <target> <np> <grid> <suffix> [extra args...]): test
# <prefix>_np<np>_<grid>[_suffix] running <target> --grid <grid> on <np> ranks.
function (paraviz_add_mpi_test prefix target np grid suffix)
  set(name "${prefix}_np${np}_${grid}")
  if (suffix)
    set(name "${name}_${suffix}")
  endif ()
  add_test(NAME "${name}"
    COMMAND ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS} -np ${np}
      $<TARGET_FILE:${target}> --grid ${grid} ${ARGN})
  # One llvmpipe thread per rank: the ranks already oversubscribe the cores.
  set_tests_properties("${name}" PROPERTIES
    ENVIRONMENT "LP_NUM_THREADS=1"
    PROCESSORS ${np}
    TIMEOUT 300
    LABELS "MPI")
endfunction ()

# paraviz_add_mpi_parity_test(<np> <grid> [extra args...]): test mpi_parity_np<np>_<grid>[_suffix]
function (paraviz_add_mpi_parity_test np grid suffix)
  paraviz_add_mpi_test(mpi_parity TestCompositeParity ${np} ${grid} "${suffix}" ${ARGN})
endfunction ()

paraviz_add_mpi_parity_test(1 auto "")
paraviz_add_mpi_parity_test(2 auto "")
paraviz_add_mpi_parity_test(2 1x2x1 "permuted" --permute)
paraviz_add_mpi_parity_test(3 auto "root_last" --root last)
paraviz_add_mpi_parity_test(3 1x1x3 "")
paraviz_add_mpi_parity_test(5 1x1x5 "")
paraviz_add_mpi_parity_test(6 3x2x1 "")
paraviz_add_mpi_parity_test(6 1x2x3 "permuted" --permute)
paraviz_add_mpi_parity_test(7 1x1x7 "")
paraviz_add_mpi_parity_test(7 auto "permuted_root3" --permute --root 3)
paraviz_add_mpi_parity_test(8 auto "")
paraviz_add_mpi_parity_test(8 2x4x1 "root_last" --root last)
paraviz_add_mpi_parity_test(12 3x2x2 "")
paraviz_add_mpi_parity_test(12 2x2x3 "permuted" --permute)
paraviz_add_mpi_parity_test(12 2x3x2 "root5" --root 5)
# Every box takes part in the exchange even when its sub-image is empty (Table 2 as written).
paraviz_add_mpi_parity_test(5 auto "noskip" --no-skip-empty)
paraviz_add_mpi_parity_test(8 2x2x2 "noskip_permuted" --no-skip-empty --permute --root 2)

# Spheres that straddle box faces: ghosts + box clip must composite by visibility rank to exactly
# the serial render (both span encodings), while the approximate mode must not (see the source).
add_executable(TestExactStraddle TestExactStraddle.cxx)
target_link_libraries(TestExactStraddle PRIVATE paraviz_render paraviz_core MPI::MPI_CXX)
target_compile_options(TestExactStraddle PRIVATE -Wall -Wextra)
paraviz_add_mpi_test(mpi_exact TestExactStraddle 1 auto "")
paraviz_add_mpi_test(mpi_exact TestExactStraddle 2 auto "")
paraviz_add_mpi_test(mpi_exact TestExactStraddle 2 1x1x2 "permuted" --permute)
paraviz_add_mpi_test(mpi_exact TestExactStraddle 3 auto "")
paraviz_add_mpi_test(mpi_exact TestExactStraddle 3 1x3x1 "")
paraviz_add_mpi_test(mpi_exact TestExactStraddle 6 auto "")
paraviz_add_mpi_test(mpi_exact TestExactStraddle 6 1x2x3 "permuted" --permute)
paraviz_add_mpi_test(mpi_exact TestExactStraddle 8 auto "")
paraviz_add_mpi_test(mpi_exact TestExactStraddle 8 4x1x2 "")
paraviz_add_mpi_test(mpi_exact TestExactStraddle 12 auto "")
paraviz_add_mpi_test(mpi_exact TestExactStraddle 12 2x3x2 "permuted" --permute)

# The core demo end to end (small): exits non-zero unless both composited images equal the serial
# render (--check); also writes its PNG and CSV.
if (TARGET paraviz-demo)
  add_test(NAME mpi_demo_np4
    COMMAND ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS} -np 4 $<TARGET_FILE:paraviz-demo>
      --atoms-per-rank 3000 --width 256 --height 192 --frames 3 --check
      --out "${CMAKE_CURRENT_BINARY_DIR}/mpi_demo_np4.png"
      --csv "${CMAKE_CURRENT_BINARY_DIR}/mpi_demo_np4.csv")
  set_tests_properties(mpi_demo_np4 PROPERTIES ENVIRONMENT "LP_NUM_THREADS=1" PROCESSORS 4
    TIMEOUT 300 LABELS "MPI")
endif ()

# Serial tests of the renderer, the scene generator and the image I/O (no launcher needed).
add_executable(TestRenderer TestRenderer.cxx)
target_link_libraries(TestRenderer PRIVATE paraviz_render paraviz_core)
target_compile_options(TestRenderer PRIVATE -Wall -Wextra)
add_test(NAME render_sphere_renderer
  COMMAND $<TARGET_FILE:TestRenderer> "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(render_sphere_renderer PROPERTIES ENVIRONMENT "LP_NUM_THREADS=1" TIMEOUT 120)
