# paraviz_core, MPI only, no VTK, no GL: decomposition, visibility rank, where the boxes come
# from (Layout), per-frame statistics, the ghost rule, the points' all-to-all (PointTransport),
# huge-page advice for large arrays (HugePages);
# in composite/ the compositing (sub-images and their integration, messages, coverage masks,
# reduction schedules, one file per exchange: TreeExchange, SwapExchange, DirectExchange,
# BisectionExchange; Compositor.cxx validates, chooses and dispatches); in spheres/ what the
# sphere mappers share (the occlusion test of sphere impostors, SphereCulling; LocalOrigin;
# colours through distinct values, DistinctValues.h, header-only).
add_library(paraviz_core STATIC
  Balance.cxx
  Camera.cxx
  Decomposition.cxx
  FrameStats.cxx
  GhostRule.cxx
  HugePages.cxx
  Layout.cxx
  PixelSide.cxx
  PointTransport.cxx
  VisibilityRank.cxx
  composite/BisectionExchange.cxx
  composite/CompositeMessage.cxx
  composite/CompositeTypes.cxx
  composite/Compositor.cxx
  composite/CoverageMask.cxx
  composite/DirectExchange.cxx
  composite/HiddenBoxes.cxx
  composite/IdleWait.cxx
  composite/ReductionSchedule.cxx
  composite/SubImage.cxx
  composite/SwapExchange.cxx
  composite/SwapSchedule.cxx
  composite/TreeExchange.cxx
  spheres/LocalOrigin.cxx
  spheres/SphereCullRounds.cxx
  spheres/SphereCulling.cxx)
target_include_directories(paraviz_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/composite"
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
