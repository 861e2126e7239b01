# In situ tests (label insitu): paraviz-lammps runs Testing/InSitu/in.insitu with the shipped
# Catalyst script at 1, 2, 3, 4, 6 and 8 ranks (default LAMMPS grids, `map cart` putting box b on
# another rank than b, a one-off `balance` and a moving `fix balance`, and a recursive bisection
# that falls back to IceT); every output image must
# equal a serial render of LAMMPS's own dump of the same step (no pixel off by more than 24/255)
# and the ranks must hand Catalyst exactly LAMMPS's atoms (run_insitu.py, check_insitu.py).
set(_dir "${CMAKE_CURRENT_SOURCE_DIR}")
set(_driver "${Python3_EXECUTABLE}" "${_dir}/../Python/paraviz_test_driver.py")
set(_mpi ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS})
list(JOIN _mpi " " _mpi_line)

function (paraviz_insitu_test name ranks)
  add_test(NAME ${name}
    COMMAND ${_driver} --expect "insitu: PASSED" ${PARAVIZ_INSITU_EXPECT} -- "${Python3_EXECUTABLE}"
      "${_dir}/run_insitu.py" --np ${ranks} --mpi "${_mpi_line}"
      --driver $<TARGET_FILE:paraviz-lammps> --pvbatch "${PARAVIZ_PVBATCH}"
      --plugin-dir "${PARAVIZ_PLUGIN_DIR}" --work "${CMAKE_CURRENT_BINARY_DIR}/${name}" ${ARGN})
  set_tests_properties(${name} PROPERTIES
    PROCESSORS ${ranks}
    TIMEOUT 400
    LABELS "insitu;plugin"
    PASS_REGULAR_EXPRESSION "driver: PASSED"
    FAIL_REGULAR_EXPRESSION "driver: FAILED")
endfunction ()

paraviz_insitu_test(paraviz_insitu_np1 1)
paraviz_insitu_test(paraviz_insitu_np2 2)
paraviz_insitu_test(paraviz_insitu_np3 3)
# Also against LAMMPS's own lmp on the same input: the same trajectory byte for byte.
find_program(PARAVIZ_LMP NAMES lmp)
if (PARAVIZ_LMP)
  paraviz_insitu_test(paraviz_insitu_np4_balance 4 --var balance yes --lmp "${PARAVIZ_LMP}")
else ()
  paraviz_insitu_test(paraviz_insitu_np4_balance 4 --var balance yes)
endif ()
paraviz_insitu_test(paraviz_insitu_np6_xyz_balance 6 --var map xyz --var balance yes)
paraviz_insitu_test(paraviz_insitu_np8_fix_balance 8 --var fixbalance yes)
# Axis-aligned: the camera looks along +y, so the x and z cut planes of the 2x2x2 grid are seen
# edge-on (every straddling sphere on them is cut by a face in view).
paraviz_insitu_test(paraviz_insitu_np8_edge_on 8 --camera 0,0,1)
# The same steps as a label / next / jump SELF loop of three runs (the rest of the input runs as a
# file, so SELF is the file LAMMPS reads).
paraviz_insitu_test(paraviz_insitu_np2_loop 2 --var loop yes)
# comm_style tiled with a recursive bisection (balance rcb) at 3 and 5 ranks: sub-domains that
# are no grid but a bisection, composited by visibility order (layout=bisection in every frame),
# exact, no IceT fallback.
set(PARAVIZ_INSITU_EXPECT --expect-count "Compositing with IceT instead" 0)
paraviz_insitu_test(paraviz_insitu_np3_tiled 3 --var tiled yes --layout bisection)
paraviz_insitu_test(paraviz_insitu_np5_tiled 5 --var tiled yes --layout bisection)
# A triclinic box (xy = 2): LAMMPS cuts it in lamda coordinates, ParaViz composites the
# parallelepipeds (layout 3x1x1-cell, 2x2x1-cell) by visibility order, exact, no fallback.
paraviz_insitu_test(paraviz_insitu_np3_triclinic 3 --var triclinic yes --var px 3
  --var py 1 --var pz 1 --layout 3x1x1-cell)
paraviz_insitu_test(paraviz_insitu_np4_triclinic 4 --var triclinic yes --var px 2
  --var py 2 --var pz 1 --layout 2x2x1-cell)
unset(PARAVIZ_INSITU_EXPECT)

# A test script of Testing/InSitu run by INTERPRETER with the common arguments at RANKS ranks,
# passing when its output says "EXPECT: PASSED".
function (paraviz_insitu_script_test name ranks interpreter script expect)
  add_test(NAME ${name}
    COMMAND ${_driver} --expect "${expect}: PASSED" -- "${interpreter}" "${_dir}/${script}"
      --np ${ranks} --mpi "${_mpi_line}" --driver $<TARGET_FILE:paraviz-lammps>
      --plugin-dir "${PARAVIZ_PLUGIN_DIR}" --work "${CMAKE_CURRENT_BINARY_DIR}/${name}")
  set_tests_properties(${name} PROPERTIES
    PROCESSORS ${ranks} TIMEOUT 900 LABELS "insitu;plugin"
    PASS_REGULAR_EXPRESSION "driver: PASSED" FAIL_REGULAR_EXPRESSION "driver: FAILED")
endfunction ()

# Bad input at 3 ranks: -every 0, missing files, a LAMMPS error, a broken Catalyst script, no
# DISPLAY. Each ends with a non-zero status and its message on every rank, none hangs.
paraviz_insitu_script_test(paraviz_insitu_errors_np3 3 "${Python3_EXECUTABLE}"
  test_insitu_errors.py "insitu errors")

# Catalyst Live, the visualization side made by hand in pvpython (the GUI's Catalyst > Connect):
# the running simulation's pipeline appears there, and Live does not stall the simulation.
find_program(PARAVIZ_PVPYTHON_INSITU NAMES pvpython)
if (PARAVIZ_PVPYTHON_INSITU)
  paraviz_insitu_script_test(paraviz_insitu_live_np2 2 "${PARAVIZ_PVPYTHON_INSITU}"
    test_insitu_live.py "insitu live")
endif ()
