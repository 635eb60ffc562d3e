"""Projected Tetrahedra (Shirley & Tuchman 1990) for VTK.

The wrapped classes (vtkPTVolumeMapper, vtkPTReferenceRenderer,
vtkPTTetrahedralize, vtkPTBuiltInScene, ...) are imported here. Pure-Python
modules beside them, imported on demand (compare and images need numpy):
  projectedtetra.scene    scene files (tf.json, camera.json) <-> vtkVolumeProperty,
                          vtkCamera; reading and tetrahedralizing meshes
  projectedtetra.compare  RMSE, PSNR and largest error of two images, 8-bit
                          rounding, compositing a premultiplied image over a background
  projectedtetra.images   VTK images <-> numpy (row 0 at the top): a window's
                          colour and depth, the reference's image, PNG files
"""
from .vtkPTFilters import *  # noqa: F401,F403
from .vtkPTRendering import *  # noqa: F401,F403
