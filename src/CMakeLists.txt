# paraviz_core: decomposition, visibility rank, reduction schedule, sub-image integration,
# the two compositors, where the boxes come from (Layout), per-frame statistics and the
# occlusion test of sphere impostors (SphereCulling). MPI only, no VTK, no GL.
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
  LocalOrigin.cxx
  PixelSide.cxx
  PointTransport.cxx
  ReductionSchedule.cxx
  SphereCulling.cxx
  SubImage.cxx
  SwapExchange.cxx
  SwapSchedule.cxx
  VisibilityRank.cxx)
target_include_directories(paraviz_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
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
