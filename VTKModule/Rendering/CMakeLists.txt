# ParaViz::Rendering: the ParaViz Render View (vtkParaVizRenderView), its
# vtkPVSynchronizedRenderer (vtkParaVizSynchronizedRenderer) owning the ParaViz
# vtkSynchronizedRenderers (vtkParaVizImageCompositor), the render manager for plain VTK MPI
# programs, the view's server-manager proxy (vtkSMParaVizRenderViewProxy: publishes each
# frame's record), the statistics information object and the "ParaViz Spheres" representation
# (vtkParaVizSphereRepresentation and its ray-cast vtkParaVizSphereMapper), and the Point Gaussian
# mapper override whose bounds include the splats (vtkParaVizPointGaussianMapper). What the core needs from VTK objects is in
# vtkParaVizCoreAdapters (the layout logic itself is the core's, src/Layout.h).
# The impostor shaders are GLSL files (shaders/), compiled in as C strings the VTK way
# (vtk_encode_string: shaders/<name>.glsl -> <name>.{h,cxx} in the build tree).
include("${VTK_DIR}/vtkEncodeString.cmake")
set(_paraviz_shader_sources)
foreach (_shader IN ITEMS vtkParaVizSphereImpostorGS vtkParaVizSphereClipDec
    vtkParaVizSphereHitAndClip)
  vtk_encode_string(INPUT "shaders/${_shader}.glsl" NAME "${_shader}"
    SOURCE_OUTPUT _source)
  list(APPEND _paraviz_shader_sources "${_source}")
endforeach ()

vtk_module_add_module(ParaViz::Rendering
  CLASSES
    vtkPVParaVizStatisticsInformation
    vtkParaVizImageCompositor
    vtkParaVizPointGaussianMapper
    vtkParaVizRenderManager
    vtkParaVizRenderView
    vtkParaVizSphereMapper
    vtkParaVizSphereRepresentation
    vtkParaVizSynchronizedRenderer
    vtkSMParaVizRenderViewProxy
  SOURCES vtkParaVizCoreAdapters.cxx vtkParaVizImageCompositorPaste.cxx
    vtkParaVizSphereImpostorMapper.cxx ${_paraviz_shader_sources}
  PRIVATE_HEADERS vtkParaVizCoreAdapters.h vtkParaVizImageCompositorInternals.h
    vtkParaVizSphereImpostorMapper.h)
