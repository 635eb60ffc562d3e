// ptrender's images and image files (see ptImageOutput.h).

#include "ptImageOutput.h"

#include "ptDiagnostics.h"
#include "ptScene.h" // For ptrender::Error

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

namespace ptrender
{

vtkSmartPointer<vtkImageData> GridImage(int width, int height, int spacing)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* pixels = static_cast<unsigned char*>(image->GetScalarPointer());
  const int offset = spacing / 2;
  for (int y = 0; y < height; ++y)
  {
    // rows counted from the top of the image, as in the PNG
    const bool row = ((height - 1 - y) % spacing) == offset;
    for (int x = 0; x < width; ++x)
    {
      const unsigned char v = (row || (x % spacing) == offset) ? 255 : 0;
      unsigned char* p = pixels + 3 * (static_cast<size_t>(y) * width + x);
      p[0] = p[1] = p[2] = v;
    }
  }
  return image;
}

std::vector<float> CompositeOverBackground(
  vtkImageData* volume, const double background[3], vtkImageData* grid)
{
  int dims[3];
  volume->GetDimensions(dims);
  const int width = dims[0], height = dims[1];
  const float* in = static_cast<const float*>(volume->GetScalarPointer());
  const unsigned char* under =
    grid ? static_cast<const unsigned char*>(grid->GetScalarPointer()) : nullptr;
  std::vector<float> pixels(static_cast<size_t>(width) * height * 4);
  for (int y = 0; y < height; ++y)
  {
    const size_t row = static_cast<size_t>(y) * width; // bottom first, as in VTK
    float* out = pixels.data() + static_cast<size_t>(height - 1 - y) * width * 4;
    for (int x = 0; x < width; ++x)
    {
      const float* c = in + 4 * (row + x);
      const float transmitted = 1.0f - c[3];
      for (int k = 0; k < 3; ++k)
      {
        const double b = under ? under[3 * (row + x) + k] / 255.0 : background[k];
        out[4 * x + k] = c[k] + transmitted * static_cast<float>(b);
      }
      out[4 * x + 3] = c[3];
    }
  }
  return pixels;
}

vtkSmartPointer<vtkImageData> RGBImage(vtkFloatArray* rgba, int width, int height)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(image->GetScalarPointer());
  const float* in = rgba->GetPointer(0);
  for (int y = 0; y < height; ++y)
  {
    const float* src = in + 4 * static_cast<size_t>(height - 1 - y) * width; // VTK: bottom first
    unsigned char* dst = out + 3 * static_cast<size_t>(y) * width;
    for (int x = 0; x < width; ++x)
    {
      for (int k = 0; k < 3; ++k)
      {
        const double v = std::min(1.0, std::max(0.0, static_cast<double>(src[4 * x + k])));
        dst[3 * x + k] = static_cast<unsigned char>(std::lround(255.0 * v));
      }
    }
  }
  return image;
}

void WritePNG(const std::string& path, vtkImageData* image, Diagnostics& diagnostics)
{
  vtkNew<vtkPNGWriter> writer;
  diagnostics.Observe(writer);
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  diagnostics.Check(1, path + ": ");
  if (writer->GetErrorCode() != 0)
  {
    throw Error(1, path + ": cannot write the PNG");
  }
}

void WriteNpy(const std::string& path, const std::vector<float>& data, int width, int height)
{
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" +
    std::to_string(height) + ", " + std::to_string(width) + ", 4), }";
  const size_t preamble = 10; // magic (6) + version (2) + header length (2)
  header.append((64 - (preamble + header.size() + 1) % 64) % 64, ' ');
  header += '\n';
  std::string bytes("\x93NUMPY\x01\x00", 8);
  bytes += static_cast<char>(header.size() & 0xff);
  bytes += static_cast<char>((header.size() >> 8) & 0xff);
  bytes += header;
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  const uint16_t probe = 1;
  const bool little = *reinterpret_cast<const unsigned char*>(&probe) == 1;
  if (little)
  {
    out.write(reinterpret_cast<const char*>(data.data()),
      static_cast<std::streamsize>(data.size() * sizeof(float)));
  }
  else
  {
    for (float f : data)
    {
      char b[4];
      std::memcpy(b, &f, 4);
      std::reverse(b, b + 4);
      out.write(b, 4);
    }
  }
  out.flush();
  if (!out)
  {
    throw Error(1, path + ": cannot write (" + std::strerror(errno) + ")");
  }
}

} // namespace ptrender
