# The exact CPU reference renderer (ptReferenceRenderer, vtkPTReferenceRenderer)
# against analytic and independently computed images; no OpenGL.
foreach (test IN ITEMS
    TestReferenceSingleTetra    # 1 and 6: one tetrahedron, closed form, perspective and parallel
    TestReferenceCubeSplits     # 2: cube in 5 and in 6 tetrahedra, linear field: same image
    TestReferenceSlab           # 3: slab with a field along the view, against RK4, both models
    TestReferenceInside         # 4: camera inside the mesh, segments from the near plane
    TestReferenceTwoBodies      # 5: two separated bodies along the rays, in order
    TestReferenceRobustness     # shared faces, edges, vertices; binning against brute force
    TestReferenceOpaqueLayer    # opaque geometry: per-pixel depth limits and background
    TestReferenceWrapper        # vtkPTReferenceRenderer: errors, orientation
    TestReferenceProgress       # vtkPTReferenceRenderer: progress events, abort
    TestReferenceTransferNodes  # 10,000 control points: pieces a segment, opaque stop
    TestReferenceIsosurfaces)   # embedded isosurfaces: closed form and RK4 on a slab, crossings, NaN
  pt_add_cxx_test(NAME ${test} SOURCES ${test}.cxx LABELS "reference;unit")
endforeach ()

# The built-in scene at 512 x 512: prints the render time (not asserted).
pt_add_cxx_test(NAME TestReferenceBuiltInScene SOURCES TestReferenceBuiltInScene.cxx
  LABELS "reference;timing")
