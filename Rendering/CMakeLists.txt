set(classes
  vtkPTBuiltInScene
  vtkPTReferenceRenderer
  vtkPTVolumeMapper)

# The paper's algorithm as plain functions and small classes (no OpenGL, no
# pipeline), each unit tested on its own; the mapper composes them. They are
# exported, and their headers installed beside the classes' (not wrapped:
# they are not VTK classes), for the unit tests and for code built on them.
set(sources
  ptCamera.cxx
  ptCoveringPolygon.cxx
  ptIsosurfaces.cxx
  ptMarchingTetrahedron.cxx
  ptPixelCentres.cxx
  ptPointGradients.cxx
  ptRayIntegration.cxx
  ptReferenceRenderer.cxx
  ptShading.cxx
  ptTetraClassification.cxx
  ptTetraGeometry.cxx
  ptThickPoint.cxx
  ptTransferFunction.cxx
  ptViewTransform.cxx)
set(headers
  ptCamera.h
  ptCoveringPolygon.h
  ptIsosurfaces.h
  ptMarchingTetrahedron.h
  ptPixelCentres.h
  ptPointGradients.h
  ptRayIntegration.h
  ptReferenceRenderer.h
  ptShading.h
  ptTetraClassification.h
  ptTetraGeometry.h
  ptThickPoint.h
  ptTransferFunction.h
  ptViewTransform.h)

# The mapper's own parts, internal to it (not installed, not wrapped): the
# frame's state, the input caches, and one class per OpenGL pass.
set(private_sources
  ptABuffer.cxx
  ptAtomicCounter.cxx
  ptCellPass.cxx
  ptClassicPass.cxx
  ptEarlyRayTermination.cxx
  ptExactPass.cxx
  ptFrameState.cxx
  ptGLError.cxx
  ptIntensityPass.cxx
  ptIntensityResolve.cxx
  ptMeshCache.cxx
  ptOrderCheck.cxx
  ptRenderTarget.cxx)
set(private_headers
  ptABuffer.h
  ptAtomicCounter.h
  ptCellPass.h
  ptClassicPass.h
  ptEarlyRayTermination.h
  ptExactPass.h
  ptFrameState.h
  ptGLError.h
  ptIntensityPass.h
  ptIntensityResolve.h
  ptMeshCache.h
  ptOrderCheck.h
  ptRenderTarget.h)

# Shaders live in glsl/ and are embedded at build time as C strings.
set(shader_files
  glsl/ptTrianglesVS.glsl
  glsl/ptTrianglesFS.glsl
  glsl/ptCompositeFS.glsl
  glsl/ptDepthReduceFS.glsl
  glsl/ptExactVS.glsl
  glsl/ptExactFS.glsl
  glsl/ptABufferDec.glsl
  glsl/ptABufferFS.glsl
  glsl/ptABufferResolveCS.glsl
  glsl/ptOrderCheckFS.glsl
  glsl/ptEarlyRayTerminationFS.glsl
  glsl/ptFullScreenVS.glsl
  glsl/ptCellRayFS.glsl
  glsl/ptIntensityFS.glsl
  glsl/ptIntensityResolveFS.glsl
  glsl/ptShadingFS.glsl
  glsl/ptIsosurfacesFS.glsl)
set(shader_sources)
set(shader_headers)
foreach (shader_file IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${shader_file}"
    EXPORT_SYMBOL "VTKPTRENDERING_NO_EXPORT"
    EXPORT_HEADER "vtkPTRenderingModule.h"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

vtk_module_add_module(PT::Rendering
  CLASSES         ${classes}
  SOURCES         ${sources} ${private_sources} ${shader_sources}
  PRIVATE_HEADERS ${headers} ${private_headers} ${shader_headers})
vtk_module_install_headers(FILES ${headers})
