#include "ptInput.h"

#include "ptDeclaredSizes.h"

#include "vtkAppendFilter.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#ifdef PTRENDER_HAVE_EXODUS
#include "vtkExodusIIReader.h"
#endif
#include "vtkGenericDataObjectReader.h"
#include "vtkImageData.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRectilinearGrid.h"
#include "vtkStructuredGrid.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLGenericDataObjectReader.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace ptrender
{
namespace
{
[[noreturn]] void Fail(const std::string& path, const std::string& what)
{
  throw Error(2, path + ": " + what);
}

bool OneOf(const std::string& ext, std::initializer_list<const char*> list)
{
  return std::any_of(list.begin(), list.end(), [&](const char* e) { return ext == e; });
}

/// Leaves of a composite data set, merged into one unstructured grid.
vtkSmartPointer<vtkDataSet> Merge(vtkCompositeDataSet* composite, const std::string& path)
{
  std::vector<vtkDataSet*> leaves;
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(composite->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* leaf = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
    if (leaf && leaf->GetNumberOfCells() > 0 && !vtkPolyData::SafeDownCast(leaf))
    {
      leaves.push_back(leaf);
    }
  }
  if (leaves.empty())
  {
    Fail(path, "no volumetric blocks (only empty or polygonal ones)");
  }
  if (leaves.size() == 1)
  {
    return leaves[0];
  }
  vtkNew<vtkAppendFilter> append;
  append->MergePointsOn();
  for (auto* leaf : leaves)
  {
    append->AddInputData(leaf);
  }
  append->Update();
  return append->GetOutput();
}

std::string ArrayNames(vtkFieldData* fd)
{
  std::string names;
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    if (!fd->GetArray(i))
    {
      continue; // not a vtkDataArray
    }
    const char* name = fd->GetArrayName(i);
    names += (names.empty() ? "" : ", ") + std::string(name && *name ? name : "(unnamed)");
  }
  return names.empty() ? "none" : names;
}

/// The first numeric array that is not an id attribute, or -1.
int FirstUsableArray(vtkDataSetAttributes* attributes)
{
  for (int i = 0; i < attributes->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* array = attributes->GetArray(i);
    if (array && array != attributes->GetGlobalIds() && array != attributes->GetPedigreeIds())
    {
      return i;
    }
  }
  return -1;
}

int IndexOf(vtkDataSetAttributes* attributes, vtkDataArray* array)
{
  for (int i = 0; i < attributes->GetNumberOfArrays(); ++i)
  {
    if (attributes->GetArray(i) == array)
    {
      return i;
    }
  }
  return -1;
}

bool Choose(vtkDataSetAttributes* attributes, const std::string& name, bool cell, ScalarChoice& c)
{
  int index = -1;
  if (!name.empty())
  {
    attributes->GetArray(name.c_str(), index);
  }
  else if (attributes->GetScalars())
  {
    index = IndexOf(attributes, attributes->GetScalars());
  }
  else
  {
    index = FirstUsableArray(attributes);
  }
  if (index < 0 || !attributes->GetArray(index))
  {
    return false;
  }
  c.Array = attributes->GetArray(index);
  c.ArrayIndex = index;
  c.CellData = cell;
  c.ActiveScalars = c.Array == attributes->GetScalars();
  c.Name = c.Array->GetName() ? c.Array->GetName() : "";
  return true;
}
} // namespace

vtkSmartPointer<vtkDataSet> ReadDataSet(
  const std::string& path, void (*observe)(vtkAlgorithm*, void*), void* clientData)
{
  if (!vtksys::SystemTools::FileExists(path, /*isFile=*/true))
  {
    Fail(path, vtksys::SystemTools::FileIsDirectory(path) ? "is a directory, not a data file"
                                                           : "no such file");
  }
  const std::string ext =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(path));

  vtkSmartPointer<vtkDataObject> output;
  if (OneOf(ext, { ".vtu", ".vti", ".vts", ".vtr", ".vtp", ".vtm", ".vtpd", ".vtpc", ".pvtu",
                   ".pvti", ".pvts", ".pvtr", ".pvtp" }))
  {
    CheckXMLDeclaredSizes(path);
    vtkNew<vtkXMLGenericDataObjectReader> reader;
    reader->SetFileName(path.c_str());
    observe(reader, clientData);
    reader->Update();
    output = reader->GetOutputDataObject(0);
  }
  else if (ext == ".vtk")
  {
    CheckLegacyDeclaredSizes(path);
    vtkNew<vtkGenericDataObjectReader> reader;
    reader->SetFileName(path.c_str());
    observe(reader, clientData);
    reader->Update();
    output = reader->GetOutput();
  }
  else if (OneOf(ext, { ".ex2", ".exo", ".exii", ".e", ".g" }))
  {
#ifndef PTRENDER_HAVE_EXODUS
    Fail(path, "Exodus II files need VTK::IOExodus, which this build of ptrender lacks");
#else
    // Exodus II files are NetCDF ("CDF" 1, 2 or 5) or HDF5. Checked here
    // because the Exodus library prints its own diagnostics on other files.
    char magic[8] = { 0 };
    {
      std::ifstream in(path, std::ios::binary);
      in.read(magic, sizeof(magic));
    }
    const bool netcdf = std::memcmp(magic, "CDF", 3) == 0;
    const bool hdf5 = std::memcmp(magic, "\x89HDF\r\n\x1a\n", 8) == 0;
    vtkNew<vtkExodusIIReader> reader;
    if (!(netcdf || hdf5) || !reader->CanReadFile(path.c_str()))
    {
      Fail(path, "not an Exodus II file (NetCDF or HDF5)");
    }
    reader->SetFileName(path.c_str());
    observe(reader, clientData);
    reader->UpdateInformation();
    reader->SetAllArrayStatus(vtkExodusIIReader::NODAL, 1);
    reader->SetAllArrayStatus(vtkExodusIIReader::ELEM_BLOCK, 1);
    reader->Update();
    output = reader->GetOutputDataObject(0);
#endif
  }
  else if (OneOf(ext, { ".mha", ".mhd" }))
  {
    vtkNew<vtkMetaImageReader> reader;
    reader->SetFileName(path.c_str());
    observe(reader, clientData);
    reader->Update();
    output = reader->GetOutputDataObject(0);
  }
  else if (OneOf(ext, { ".nrrd", ".nhdr" }))
  {
    vtkNew<vtkNrrdReader> reader;
    reader->SetFileName(path.c_str());
    observe(reader, clientData);
    reader->Update();
    output = reader->GetOutputDataObject(0);
  }
  else
  {
    Fail(path,
      "unknown file type '" + ext +
        "' (known: .vtu .vti .vts .vtr .vtm .pvtu .pvti .pvts .pvtr .vtk .ex2 .exo .e .g .mha .mhd "
        ".nrrd .nhdr)");
  }

  if (!output || std::strcmp(output->GetClassName(), "vtkDataObject") == 0)
  {
    Fail(path, ext == ".vtk" ? "could not be read (not a legacy VTK data file?)"
                             : "could not be read (not a VTK file of this type?)");
  }
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(output))
  {
    return Merge(composite, path);
  }
  if (vtkPolyData::SafeDownCast(output))
  {
    Fail(path, "is polygonal data (vtkPolyData), not a volume: ptrender needs 3-D cells");
  }
  auto* data = vtkDataSet::SafeDownCast(output);
  if (!data)
  {
    Fail(path, std::string("is a ") + output->GetClassName() + ", not a data set with 3-D cells");
  }
  return data;
}

std::string DescribeDataSet(vtkDataSet* data)
{
  std::ostringstream s;
  s << data->GetClassName();
  int dims[3] = { 0, 0, 0 };
  if (auto* image = vtkImageData::SafeDownCast(data))
  {
    image->GetDimensions(dims);
  }
  else if (auto* rect = vtkRectilinearGrid::SafeDownCast(data))
  {
    rect->GetDimensions(dims);
  }
  else if (auto* grid = vtkStructuredGrid::SafeDownCast(data))
  {
    grid->GetDimensions(dims);
  }
  if (dims[0] > 0)
  {
    s << " " << dims[0] << "x" << dims[1] << "x" << dims[2];
  }
  s << ", " << data->GetNumberOfPoints() << " points, " << data->GetNumberOfCells() << " cells";
  return s.str();
}

ScalarChoice ChooseScalars(vtkDataSet* data, const std::string& name, const std::string& where)
{
  ScalarChoice choice;
  if (Choose(data->GetPointData(), name, false, choice) ||
    Choose(data->GetCellData(), name, true, choice))
  {
    return choice;
  }
  const std::string arrays = "point arrays: " + ArrayNames(data->GetPointData()) +
    "; cell arrays: " + ArrayNames(data->GetCellData());
  if (name.empty())
  {
    Fail(where, "has no scalar array to render (" + arrays + ")");
  }
  Fail(where, "no array '" + name + "' (" + arrays + ")");
}

} // namespace ptrender
