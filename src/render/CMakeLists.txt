# paraviz_render: the headless OSMesa sphere renderer, image I/O, the synthetic MD scene, and
# the option table and MPI setup of the MPI programs (ProgramOptions.h).
# Never link this into the ParaView plugin (ParaView renders through GLX; two GL stacks collide).
find_package(ZLIB REQUIRED)

add_library(paraviz_render STATIC
  Ghosts.cxx
  ImageIO.cxx
  ProgramOptions.cxx
  Scene.cxx
  SphereInstances.cxx
  SphereRenderer.cxx)
target_include_directories(paraviz_render PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
  PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
# The impostor shaders are GLSL files (shaders/), compiled in as string constants: CMake reads
# them into SphereRendererShaders.h (and configures again when one changes).
set(_paraviz_shaders shaders/SphereImpostor.vert.glsl shaders/SphereImpostor.frag.glsl)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_paraviz_shaders})
file(READ shaders/SphereImpostor.vert.glsl PARAVIZ_SPHERE_VERTEX_SHADER)
file(READ shaders/SphereImpostor.frag.glsl PARAVIZ_SPHERE_FRAGMENT_SHADER)
configure_file(shaders/SphereRendererShaders.h.in
  "${CMAKE_CURRENT_BINARY_DIR}/SphereRendererShaders.h" @ONLY)
target_link_libraries(paraviz_render PUBLIC paraviz_core PRIVATE PkgConfig::OSMesa ZLIB::ZLIB)
target_compile_options(paraviz_render PRIVATE -Wall -Wextra)
add_library(ParaViz::render ALIAS paraviz_render)

# The core demo: render + composite (ParaViz and Z-buffer) the same sub-images under MPI.
add_executable(paraviz-demo paraviz-demo.cxx)
target_link_libraries(paraviz-demo PRIVATE paraviz_render MPI::MPI_CXX)
target_compile_options(paraviz-demo PRIVATE -Wall -Wextra)
