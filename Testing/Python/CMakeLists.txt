# ParaViz plugin tests: pvbatch under MPI at several rank counts, client-server (pvserver +
# pvpython), the paraview GUI, the no-migration and fallback checks, and the
# vtkParaVizRenderManager C++ MPI test. Every test runs under its own Xvfb
# (paraviz_test_driver.py -> xvfb_run.py) with --disable-xdisplay-test, and asserts that remote
# rendering / compositing really happened.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(PARAVIZ_PVBATCH NAMES pvbatch)
find_program(PARAVIZ_PVPYTHON NAMES pvpython)
find_program(PARAVIZ_PARAVIEW NAMES paraview)

set(_dir "${CMAKE_CURRENT_SOURCE_DIR}")
set(_driver "${Python3_EXECUTABLE}" "${_dir}/paraviz_test_driver.py")
set(_mpi ${PARAVIZ_MPIEXEC} ${PARAVIZ_MPIEXEC_FLAGS})
# Oversubscribed ranks (7 on 2 cores) that busy-poll in MPI starve the ranks that render: let
# Open MPI yield the core while waiting. The top-level CMakeLists.txt may already put it in
# PARAVIZ_MPIEXEC_FLAGS; Open MPI refuses a command line that lists an MCA parameter twice
# ("MCA parameters can only be listed once"), which failed every MPI test here.
execute_process(COMMAND ${PARAVIZ_MPIEXEC} --version OUTPUT_VARIABLE _mpi_version ERROR_QUIET)
if (_mpi_version MATCHES "Open MPI|OpenRTE" AND NOT "mpi_yield_when_idle" IN_LIST _mpi)
  list(APPEND _mpi --mca mpi_yield_when_idle 1)
endif ()
# LP_NUM_THREADS=1: Mesa's llvmpipe would start one render thread per core in every rank, which
# only adds contention when 7 ranks share 2 cores.
set(_env "PARAVIZ_PLUGIN_DIR=${PARAVIZ_PLUGIN_DIR}" "LP_NUM_THREADS=1")

function (paraviz_python_test name ranks)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "${_env}"
    PROCESSORS ${ranks}
    TIMEOUT 400
    LABELS "paraviz;plugin"
    PASS_REGULAR_EXPRESSION "driver: PASSED"
    FAIL_REGULAR_EXPRESSION "driver: FAILED")
endfunction ()

# One pvbatch test per rank count: paraviz_<prefix>_np<n> runs Testing/Python/<script> (with
# ARGS) under mpirun on n ranks and passes when it prints "<word> test passed on <n> rank(s)".
function (paraviz_pvbatch_tests prefix script word)
  cmake_parse_arguments(PARSE_ARGV 3 _t "" "" "RANKS;ARGS")
  foreach (n IN LISTS _t_RANKS)
    paraviz_python_test(paraviz_${prefix}_np${n} ${n}
      ${_driver} --expect "${word} test passed on ${n} rank(s)" --
      ${_mpi} -np ${n} -x PARAVIZ_PLUGIN_DIR -x LP_NUM_THREADS
      "${PARAVIZ_PVBATCH}" --disable-xdisplay-test "${_dir}/${script}" ${_t_ARGS})
  endforeach ()
endfunction ()

# One vocabulary: the core's statistics keys and compositor names against the Python parser
# (Plugin/paraviz) and the view's XML; fails when one side changes alone. Plain Python 3.
add_test(NAME paraviz_statistics_keys
  COMMAND "${Python3_EXECUTABLE}" "${_dir}/test_vocabulary.py"
          $<TARGET_FILE:paraviz_vocabulary> "${CMAKE_CURRENT_SOURCE_DIR}/../../Plugin")
set_tests_properties(paraviz_statistics_keys PROPERTIES
  TIMEOUT 60 PASS_REGULAR_EXPRESSION "vocabulary: PASSED" FAIL_REGULAR_EXPRESSION "vocabulary: FAILED")

if (NOT PARAVIZ_PVBATCH OR NOT PARAVIZ_PVPYTHON)
  message(WARNING "pvbatch/pvpython not found: the ParaViz plugin tests are not registered.")
  return ()
endif ()

# Parity: ParaViz, ZBuffer and IceT images of partitioned spheres against a serial render, for
# four cameras (outside, inside, on a cut plane, parallel projection) and 3D Glyphs.
foreach (n IN ITEMS 1 2 3 4 6 7)
  paraviz_python_test(paraviz_pvbatch_parity_np${n} ${n}
    ${_driver} -- ${_mpi} -np ${n} -x PARAVIZ_PLUGIN_DIR -x LP_NUM_THREADS
    "${PARAVIZ_PVBATCH}" --disable-xdisplay-test "${_dir}/test_pvbatch_parity.py")
endforeach ()

# A molecular-dynamics user's path at a prime rank count (5x1x1): a triclinic LAMMPS dump with
# scaled coordinates in an unusual column order and two timesteps, atoms in the lower 45% of x
# (empty upper ranks), through the ParaViz LAMMPS reader; all three compositors against a serial
# render for cameras outside, inside, parallel and far, the second timestep and a resize.
paraviz_python_test(paraviz_pvbatch_md_np5 5
  ${_driver} --expect "md test passed" -- ${_mpi} -np 5 -x PARAVIZ_PLUGIN_DIR -x LP_NUM_THREADS
  "${PARAVIZ_PVBATCH}" --disable-xdisplay-test "${_dir}/test_pvbatch_md.py")

# No data migration: per-rank point counts before and after rendering (pvbatch --symmetric).
paraviz_python_test(paraviz_pvbatch_nomigration_np3 3
  ${_driver} -- ${_mpi} -np 3 -x PARAVIZ_PLUGIN_DIR -x LP_NUM_THREADS
  "${PARAVIZ_PVBATCH}" --symmetric --disable-xdisplay-test "${_dir}/test_pvbatch_nomigration.py")

# Fallback: data that is not spatially partitioned warns exactly once and renders correctly.
# The plugin comes from PV_PLUGIN_PATH here (passed to every rank).
paraviz_python_test(paraviz_pvbatch_fallback_np3 3
  ${_driver} --expect-count "not spatially partitioned one box per rank" 1
  --expect-count "no compositor can order the ranks' layers" 1
  --expect "plugin loaded from PV_PLUGIN_PATH" --
  ${_mpi} -np 3 -x PARAVIZ_PLUGIN_DIR -x LP_NUM_THREADS -x PV_PLUGIN_PATH
  "${PARAVIZ_PVBATCH}" --disable-xdisplay-test "${_dir}/test_pvbatch_fallback.py" --autoload)
set_property(TEST paraviz_pvbatch_fallback_np3 APPEND PROPERTY ENVIRONMENT
  "PV_PLUGIN_PATH=${PARAVIZ_PLUGIN_DIR}")

# Client-server: pvserver -np 3 and a pvpython client.
string(REPLACE ";" " " _mpiflags "${PARAVIZ_MPIEXEC_FLAGS}")
find_program(PARAVIZ_PVSERVER NAMES pvserver)
paraviz_python_test(paraviz_client_server_np3 3
  ${_driver} -- "${PARAVIZ_PVPYTHON}" "${_dir}/test_client_server.py" --np 3
  --mpiexec "${PARAVIZ_MPIEXEC}" "--mpiflags=${_mpiflags}" --pvserver "${PARAVIZ_PVSERVER}")

# What a GUI user gets with no choices (the proxies the client uses, through paraview.simple):
# a dump shown in a ParaViz Render View is ParaViz Spheres by radius coloured by type, the
# panel's Compositor and FrameStatistics, the statistics after each render; pvbatch and
# client-server (pvserver -np 3).
paraviz_python_test(paraviz_gui_defaults_np3 3
  ${_driver} --expect "gui defaults test passed" -- ${_mpi} -np 3 -x PARAVIZ_PLUGIN_DIR
  -x LP_NUM_THREADS "${PARAVIZ_PVBATCH}" --disable-xdisplay-test "${_dir}/test_gui_defaults.py")
paraviz_python_test(paraviz_gui_defaults_client_server_np3 3
  ${_driver} --expect "gui defaults test passed" -- "${PARAVIZ_PVPYTHON}"
  "${_dir}/test_gui_defaults.py" --server 3 --mpiexec "${PARAVIZ_MPIEXEC}" "--mpiflags=${_mpiflags}"
  --pvserver "${PARAVIZ_PVSERVER}")

# *.xyz: the ParaViz XYZ reader (AtomXYZReader) is offered first and picked by OpenDataFile for
# XYZ text, and not offered for PLOT3D files (pvpython, and in the GUI client's own reader
# factory); a state file of its old name ParaVizXYZReader still loads.
paraviz_python_test(paraviz_xyz_reader_choice 1
  ${_driver} --expect "xyz reader choice: passed" --
  "${PARAVIZ_PVPYTHON}" "${_dir}/test_xyz_reader_choice.py")

# GUI: the paraview client loads the plugin, creates the view, selects the compositor, saves.
if (PARAVIZ_PARAVIEW)
  paraviz_python_test(paraviz_gui_np1 1
    ${_driver} -- "${PARAVIZ_PVPYTHON}" "${_dir}/test_gui.py" "${PARAVIZ_PARAVIEW}")
  # The user's clicks in the paraview client connected to pvserver -np 3 (open, TypeElements,
  # Apply, convert the view, representation, colouring, screenshot) against pvbatch -np 3's
  # image of the same file and camera.
  paraviz_python_test(paraviz_gui_workflow_np3 3
    ${_driver} --expect "gui workflow test passed" -- "${PARAVIZ_PVPYTHON}"
    "${_dir}/test_gui_workflow.py" --paraview "${PARAVIZ_PARAVIEW}" --pvbatch "${PARAVIZ_PVBATCH}"
    --pvserver "${PARAVIZ_PVSERVER}" --mpiexec "${PARAVIZ_MPIEXEC}" "--mpiflags=${_mpiflags}")
  set_tests_properties(paraviz_gui_workflow_np3 PROPERTIES TIMEOUT 600)
  paraviz_python_test(paraviz_gui_xyz_np1 1
    ${_driver} --expect "gui xyz reader choice: passed" --
    "${PARAVIZ_PVPYTHON}" "${_dir}/test_xyz_reader_choice.py" --gui "${PARAVIZ_PARAVIEW}")
  # File > Open of *.xyz as clicked (QtTesting events: Open, the file, OK in the reader chooser,
  # File > Save State): XYZ text opens with the ParaViz XYZ reader, PLOT3D files with P3DReader.
  paraviz_python_test(paraviz_gui_xyz_open_np1 1
    ${_driver} --expect "gui xyz open test passed" --
    "${Python3_EXECUTABLE}" "${_dir}/test_gui_xyz_open.py" --paraview "${PARAVIZ_PARAVIEW}")
else ()
  message(STATUS "paraview (GUI) not found: the GUI tests are not registered.")
endif ()

# vtkParaVizRenderManager in a plain VTK MPI program (also the C++ example of docs/plugin.md).
add_executable(TestParaVizRenderManager Cxx/TestParaVizRenderManager.cxx)
target_link_libraries(TestParaVizRenderManager PRIVATE
  ParaViz::Rendering ParaViz::Common
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources VTK::IOImage VTK::ParallelMPI
  VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS TestParaVizRenderManager MODULES VTK::RenderingOpenGL2)
paraviz_python_test(paraviz_render_manager_np4 4
  ${_driver} -- ${_mpi} -np 4 $<TARGET_FILE:TestParaVizRenderManager> ParaViz)
paraviz_python_test(paraviz_render_manager_zbuffer_np3 3
  ${_driver} -- ${_mpi} -np 3 $<TARGET_FILE:TestParaVizRenderManager> ZBuffer)

# vtkParaVizSphereMapper's occlusion culling in a plain VTK window: the same image as without
# culling (0 differing pixels) for several cameras, the far origin and a clip region, fewer than
# half of a dense system's spheres drawn; no culling for translucent spheres; specular on/off.
add_executable(TestParaVizSphereCulling Cxx/TestParaVizSphereCulling.cxx)
target_link_libraries(TestParaVizSphereCulling PRIVATE
  ParaViz::Rendering VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::RenderingCore
  VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS TestParaVizSphereCulling MODULES VTK::RenderingOpenGL2)
paraviz_python_test(paraviz_sphere_culling_np1 1
  ${_driver} --expect "sphere culling test: passed" -- $<TARGET_FILE:TestParaVizSphereCulling>)

# Hardware selection in the ParaViz Render View at 2 and 3 ranks, every Compositor, Point Gaussian
# and ParaViz Spheres, against a numpy ray cast (rank 0's first-hit atoms; IceT mode found none
# before the selection passes were composited by the core's ZBuffer compositor).
foreach (_np 2 3)
  paraviz_python_test(paraviz_pvbatch_select_np${_np} ${_np}
    ${_driver} --expect "select test passed" -- ${_mpi} -np ${_np} -x PARAVIZ_PLUGIN_DIR
    -x LP_NUM_THREADS "${PARAVIZ_PVBATCH}" --disable-xdisplay-test "${_dir}/test_pvbatch_select.py")
endforeach ()

# paraviz.md.show_atoms(color_by=None) (solid color) on a dump with only x y z columns.
paraviz_python_test(paraviz_pvbatch_solid_np2 2
  ${_driver} --expect "solid color test passed" -- ${_mpi} -np 2 -x PARAVIZ_PLUGIN_DIR
  -x LP_NUM_THREADS "${PARAVIZ_PVBATCH}" --disable-xdisplay-test "${_dir}/test_pvbatch_solid.py")

# The "ParaViz Spheres" representation (ray-cast sphere impostors): the intersection curve and
# written depth of two spheres in the stock Render View (Point Gaussian as the control that must
# fail), then for N > 1 the ParaViz Render View in ParaViz, ZBuffer and IceT modes against the
# stock view with every atom on rank 0 (0 differing pixels), for spheres inside their boxes and
# for straddling spheres with ghost atoms (box clip), and the refusal of bad radii.
foreach (n IN ITEMS 1 2 4)
  paraviz_python_test(paraviz_pvbatch_spheres_np${n} ${n}
    ${_driver} --expect "spheres test passed"
    --expect "4 of 10 radii in point array 'radius' are zero, negative, NaN or infinite" --
    ${_mpi} -np ${n} -x PARAVIZ_PLUGIN_DIR -x LP_NUM_THREADS
    "${PARAVIZ_PVBATCH}" --disable-xdisplay-test "${_dir}/test_pvbatch_spheres.py")
  set_tests_properties(paraviz_pvbatch_spheres_np${n} PROPERTIES TIMEOUT 600)
endforeach ()
# What a frame leaves out: a camera that sees one box (the other ranks read nothing back), a far
# camera (only the projected rectangles are read back), and the Exchange / OcclusionMasks
# properties (Swap with masks, Auto), each against a serial render.
paraviz_python_test(paraviz_pvbatch_viewrect_np4 4
  ${_driver} --expect "viewrect test passed" -- ${_mpi} -np 4 -x PARAVIZ_PLUGIN_DIR
  -x LP_NUM_THREADS "${PARAVIZ_PVBATCH}" --disable-xdisplay-test
  "${_dir}/test_pvbatch_viewrect.py")
# Far from the origin: the same glass at the origin and shifted by 1e6 A and 1e9 A renders the
# same image (at most 0.05% of the pixels differ) with ParaViz Spheres, in the ParaViz view on 2
# ranks (ParaViz compositing, same rank order) and in the stock Render View on 1 rank; with
# --far-camera also from 1e4 system sizes away through a narrow view angle (at most 1%, the
# documented limit of float view-space depth there).
paraviz_python_test(paraviz_pvbatch_far_np2 2
  ${_driver} --expect "far from the origin test passed" -- ${_mpi} -np 2 -x PARAVIZ_PLUGIN_DIR
  -x LP_NUM_THREADS "${PARAVIZ_PVBATCH}" --disable-xdisplay-test "${_dir}/test_pvbatch_far.py"
  --far-camera)
paraviz_python_test(paraviz_pvbatch_far_stock_np1 1
  ${_driver} --expect "far from the origin test passed" -- "${PARAVIZ_PVBATCH}"
  --disable-xdisplay-test "${_dir}/test_pvbatch_far.py" --view stock --far-camera)
# The same with Point Gaussian (vtkParaVizPointGaussianMapper's local origin), plus an opacity
# array and (stock view) hardware selection against the origin's.
paraviz_python_test(paraviz_pvbatch_far_gaussian_np2 2
  ${_driver} --expect "far from the origin test passed" -- ${_mpi} -np 2 -x PARAVIZ_PLUGIN_DIR
  -x LP_NUM_THREADS "${PARAVIZ_PVBATCH}" --disable-xdisplay-test "${_dir}/test_pvbatch_far.py"
  --representation "Point Gaussian" --far-camera)
paraviz_python_test(paraviz_pvbatch_far_gaussian_stock_np1 1
  ${_driver} --expect "far from the origin test passed" -- "${PARAVIZ_PVBATCH}"
  --disable-xdisplay-test "${_dir}/test_pvbatch_far.py" --view stock
  --representation "Point Gaussian" --far-camera)

# Exact parity on data nobody tuned: a LAMMPS dump of random atoms whose spheres straddle every
# cut face, through the ParaViz LAMMPS reader, a radius Calculator and the ParaViz Partition
# (ghost atoms), drawn with ParaViz Spheres in the ParaViz Render View, against the one-rank
# render of the same representation: 0 differing pixels for nine cameras (outside, inside a
# box, on a cut plane, along each axis, parallel), the ghost statistics, no re-execution on
# camera moves. One pvbatch run per rank count (7 and 8 oversubscribe), and client-server.
paraviz_pvbatch_tests(pvbatch_exact test_pvbatch_exact.py exact RANKS 2 3 4 6 7 8)
# A triclinic cell cut into parallelepipeds (its fractional coordinates), exact: a LAMMPS dump
# tilted by xy, xz and yz read by the ParaViz LAMMPS reader, ParaViz Spheres clipped to the tilted
# faces, against the one-rank render for nine cameras (along each edge, the eye on a tilted cut).
paraviz_pvbatch_tests(pvbatch_triclinic test_pvbatch_triclinic.py triclinic RANKS 2 3 4 6 7 8)
# Damaged inputs in the ParaViz view (issue 20): a step that fails to read is drawn empty with its
# error in the statistics (input_error), not as the step before; one bad radius (-0.5, infinite)
# draws nothing on any rank, as on one rank (before: only the box holding it went blank).
paraviz_pvbatch_tests(pvbatch_inputs test_pvbatch_inputs.py inputs RANKS 1 4 8)
# Translucent ParaViz Spheres (opacity 0.2, 0.5, 0.8, per-atom opacity from the colour map, a
# translucent layer over an opaque core; the IceT and ZBuffer modes hand translucent scenes to the
# ParaViz compositor) blended in visibility order against the one-rank render: at most 0.01% of
# the pixels more than 24/255 off; at one rank also against the stock Render View.
paraviz_pvbatch_tests(pvbatch_translucent test_pvbatch_translucent.py translucent RANKS 1 2 4 6 7 8)
# Hidden-box skipping (issue 22 item 2): at 2x2x2 boxes the far corner rank is hidden over an
# orbit (and 7 of 8 with the eye in a gap inside box 0), draws nothing, and every image equals the image with
# SkipHiddenBoxes off pixel for pixel; a wrong guess (gaps) draws late; translucent hides nothing.
paraviz_pvbatch_tests(pvbatch_hidden test_pvbatch_hidden.py hidden RANKS 8)

# Balanced and kept decompositions, exact: a nanoparticle in vacuum partitioned by Bisection
# (k-d tree, equal atoms per rank) and Slabs, and ParaView's Redistribute DataSet kept in place
# (Balance Keep), against the one-rank render for eight cameras (eyes on the first split
# included); the IceT fallback never triggers, layout= names the layout, Bisection's busiest
# rank holds at most 1% more than the mean.
paraviz_pvbatch_tests(pvbatch_balance test_pvbatch_balance.py balance RANKS 2 3 4 6 7 8)
paraviz_python_test(paraviz_client_server_translucent_np3 3
  ${_driver} --expect "translucent test passed on 3 rank(s)" --
  "${PARAVIZ_PVPYTHON}" "${_dir}/test_pvbatch_translucent.py" --server-np 3
  --mpiexec "${PARAVIZ_MPIEXEC}" "--mpiflags=${_mpiflags}" --pvserver "${PARAVIZ_PVSERVER}")
paraviz_python_test(paraviz_client_server_exact_np3 3
  ${_driver} --expect "exact test passed on 3 rank(s)" --
  "${PARAVIZ_PVPYTHON}" "${_dir}/test_pvbatch_exact.py" --server-np 3
  --mpiexec "${PARAVIZ_MPIEXEC}" "--mpiflags=${_mpiflags}" --pvserver "${PARAVIZ_PVSERVER}")
