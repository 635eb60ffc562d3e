set(classes
  vtkPTBinaryStarSource
  vtkPTCellCentroidSort
  vtkPTGridBarsSource
  vtkPTMPVOSort
  vtkPTTetrahedralize)

# Plain (non-VTK-object) algorithm code: unit tested without a pipeline.
# The exported ones' headers are installed (not wrapped: not VTK classes);
# ptCheckerboard.h and ptCellSplitter.h are vtkPTTetrahedralize's own.
set(exported_headers
  ptFaceAdjacency.h
  ptMPVOOrdering.h
  ptTetrahedralMesh.h
  ptViewpoint.h)
set(sources
  ptFaceAdjacency.cxx
  ptMPVOOrdering.cxx
  ptTetrahedralMesh.cxx
  ptViewpoint.cxx)

vtk_module_add_module(PT::Filters
  CLASSES         ${classes}
  SOURCES         ${sources}
  PRIVATE_HEADERS ptCellSplitter.h ptCheckerboard.h ${exported_headers})
vtk_module_install_headers(FILES ${exported_headers})
