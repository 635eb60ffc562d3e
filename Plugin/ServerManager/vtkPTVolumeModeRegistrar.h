/**
 * @class   vtkPTVolumeModeRegistrar
 * @brief   Adds a volume mapper to ParaView's unstructured-grid Volume
 *          representation under a mode name, on the processes that render.
 *
 * vtkSIUnstructuredGridVolumeRepresentationProxy registers its four mappers
 * ("Projected tetra", "Z sweep", "Bunyk ray cast", "Resample To Image") in
 * C++; the XML has no element that calls
 * vtkUnstructuredGridVolumeRepresentation::AddVolumeMapper(name, mapper).
 * This object does: once its ModeName, Mapper and Representation are all
 * set, it calls Representation->AddVolumeMapper(ModeName, Mapper).
 *
 * It is the VTK object of a proxy that lives on the render and data servers
 * only (processes="renderserver|dataserver"), like the mapper's proxy, so a
 * client that has not loaded the plugin never has to create either class
 * (vtkSIProxy aborts when it cannot create a proxy's VTK class). Its two
 * ProxyProperty values are set on the client by vtkSMPTVolumeModeDomain.
 * Volume representations always render on the servers
 * (vtkPVRenderView::SetRequiresDistributedRendering), so the client needs
 * neither.
 */
#ifndef vtkPTVolumeModeRegistrar_h
#define vtkPTVolumeModeRegistrar_h

#include "vtkObject.h"
#include "vtkPTServerManagerModule.h" // For export macro
#include "vtkWeakPointer.h"           // For vtkWeakPointer

#include <string> // For std::string

class vtkAbstractVolumeMapper;
class vtkUnstructuredGridVolumeRepresentation;

class VTKPTSERVERMANAGER_EXPORT vtkPTVolumeModeRegistrar : public vtkObject
{
public:
  static vtkPTVolumeModeRegistrar* New();
  vtkTypeMacro(vtkPTVolumeModeRegistrar, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The name listed in the representation's "SelectMapper".
  void SetModeName(const char* name);
  /// A vtkAbstractVolumeMapper (vtkObject in the signature: the wrapping
  /// then needs no rendering headers).
  void SetMapper(vtkObject* mapper);
  /// A vtkUnstructuredGridVolumeRepresentation.
  void SetRepresentation(vtkObject* representation);

  /// True once the mapper has been added to the representation.
  bool GetRegistered() const { return this->Registered; }

protected:
  vtkPTVolumeModeRegistrar();
  ~vtkPTVolumeModeRegistrar() override;

private:
  vtkPTVolumeModeRegistrar(const vtkPTVolumeModeRegistrar&) = delete;
  void operator=(const vtkPTVolumeModeRegistrar&) = delete;

  // Adds the mode to the representation once name, mapper and representation are all set.
  void AddModeWhenComplete();

  std::string ModeName;
  // The representation owns the mapper once registered, and both outlive
  // this object's use; weak pointers keep this object out of their lifetimes.
  vtkWeakPointer<vtkAbstractVolumeMapper> Mapper;
  vtkWeakPointer<vtkUnstructuredGridVolumeRepresentation> Representation;
  bool Registered = false;
};

#endif
