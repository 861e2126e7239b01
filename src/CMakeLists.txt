# paraviz_core: decomposition, visibility rank, reduction schedule, sub-image integration, the
# compositors and their exchanges, where the boxes come from (Layout), per-frame statistics, the
# points' all-to-all (PointTransport), and in spheres/ what the sphere mappers share (the
# occlusion test of sphere impostors, SphereCulling; the local origin, LocalOrigin). MPI only,
# no VTK, no GL.
add_library(paraviz_core STATIC
  Balance.cxx
  BisectionExchange.cxx
  Camera.cxx
  CompositeMessage.cxx
  Compositor.cxx
  CoverageMask.cxx
  DirectExchange.cxx
  Decomposition.cxx
  FrameStats.cxx
  GhostRule.cxx
  IdleWait.cxx
  Layout.cxx
  PixelSide.cxx
  PointTransport.cxx
  ReductionSchedule.cxx
  SubImage.cxx
  SwapExchange.cxx
  SwapSchedule.cxx
  VisibilityRank.cxx
  spheres/LocalOrigin.cxx
  spheres/SphereCullRounds.cxx
  spheres/SphereCulling.cxx)
target_include_directories(paraviz_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/spheres")
target_link_libraries(paraviz_core PUBLIC MPI::MPI_CXX)
target_compile_options(paraviz_core PRIVATE -Wall -Wextra)
add_library(ParaViz::core ALIAS paraviz_core)

# The atom readers' text handling, VTK-free (src/io/CMakeLists.txt).
add_subdirectory(io)

# The command line of the in situ driver, VTK-free (src/insitu/CMakeLists.txt).
add_subdirectory(insitu)

# The headless sphere renderer and demo programs (src/render/CMakeLists.txt; OSMesa).
if (NOT PARAVIZ_CORE_ONLY)
  add_subdirectory(render)
endif ()
