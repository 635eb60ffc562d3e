/**
 * @file ptImageOutput.h
 * @brief ptrender's images: the grid background, compositing over the
 * background in float, and the files (RGB PNG for --output, NumPy .npy for
 * --raw).
 *
 * Images in VTK order (vtkImageData) have row 0 at the bottom; the float
 * pixel vectors written to .npy have row 0 at the top, as in the PNG.
 */
#ifndef ptImageOutput_h
#define ptImageOutput_h

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkFloatArray;
class vtkImageData;

namespace ptrender
{
class Diagnostics;

/// The paper's background (section 3): white 1-pixel lines every `spacing` pixels on black (8-bit RGB).
vtkSmartPointer<vtkImageData> GridImage(int width, int height, int spacing);

/**
 * The mapper's volume image (vtkPTVolumeMapper::GetLastVolumeImage:
 * premultiplied RGBA, rows bottom first) composited over the background in
 * float, as README.md's exact image has it: RGB = C + (1 - A) *
 * background, where the background is `grid` pixel by pixel when given
 * (8-bit RGB, rows bottom first) and the flat `background` otherwise; A
 * stays the volume's opacity. Rows top first.
 */
std::vector<float> CompositeOverBackground(
  vtkImageData* volume, const double background[3], vtkImageData* grid);

/// A float RGBA image (rows top first, RGB in [0, 1], clamped) as 8-bit RGB, rows bottom first.
vtkSmartPointer<vtkImageData> RGBImage(vtkFloatArray* rgba, int width, int height);

/**
 * Writes `image` (8-bit RGB) as a PNG through vtkPNGWriter. Throws
 * Error(1, "<path>: ...") with the writer's error, or when it could not write.
 */
void WritePNG(const std::string& path, vtkImageData* image, Diagnostics& diagnostics);

/// NumPy .npy v1.0: float32 little endian, shape (H, W, 4), C order. Throws Error(1, ...).
void WriteNpy(const std::string& path, const std::vector<float>& data, int width, int height);

} // namespace ptrender

#endif
