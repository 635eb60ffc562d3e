#include "vtkPTVolumeModeRegistrar.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkObjectFactory.h"
#include "vtkUnstructuredGridVolumeRepresentation.h"

vtkStandardNewMacro(vtkPTVolumeModeRegistrar);

vtkPTVolumeModeRegistrar::vtkPTVolumeModeRegistrar() = default;
vtkPTVolumeModeRegistrar::~vtkPTVolumeModeRegistrar() = default;

void vtkPTVolumeModeRegistrar::SetModeName(const char* name)
{
  this->ModeName = name ? name : "";
  this->AddModeWhenComplete();
}

void vtkPTVolumeModeRegistrar::SetMapper(vtkObject* mapper)
{
  this->Mapper = vtkAbstractVolumeMapper::SafeDownCast(mapper);
  if (mapper && !this->Mapper)
  {
    vtkErrorMacro("SetMapper: a " << mapper->GetClassName()
                                  << " is not a vtkAbstractVolumeMapper.");
  }
  this->AddModeWhenComplete();
}

void vtkPTVolumeModeRegistrar::SetRepresentation(vtkObject* representation)
{
  this->Representation = vtkUnstructuredGridVolumeRepresentation::SafeDownCast(representation);
  if (representation && !this->Representation)
  {
    vtkErrorMacro("SetRepresentation: a " << representation->GetClassName()
                                          << " is not a vtkUnstructuredGridVolumeRepresentation.");
  }
  this->AddModeWhenComplete();
}

void vtkPTVolumeModeRegistrar::AddModeWhenComplete()
{
  if (this->ModeName.empty() || !this->Mapper || !this->Representation)
  {
    return;
  }
  // Adding again under the same name replaces the entry: harmless.
  this->Representation->AddVolumeMapper(this->ModeName.c_str(), this->Mapper);
  this->Registered = true;
}

void vtkPTVolumeModeRegistrar::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ModeName: " << this->ModeName << "\n";
  os << indent << "Mapper: " << this->Mapper.GetPointer() << "\n";
  os << indent << "Representation: " << this->Representation.GetPointer() << "\n";
  os << indent << "Registered: " << this->Registered << "\n";
}
