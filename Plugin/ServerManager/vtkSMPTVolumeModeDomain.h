/**
 * @class   vtkSMPTVolumeModeDomain
 * @brief   Client side of a volume rendering mode added by XML: lists the
 *          mode in "SelectMapper" and connects the mapper to the volume
 *          representation through a vtkPTVolumeModeRegistrar.
 *
 * An XML Extension can add elements to a proxy but cannot edit the ones it
 * already has, and when a property name is defined twice the first
 * definition wins. This domain, on a helper property that the Extension
 * adds after its subproxies, does the two edits a new mode needs:
 *
 * @code{.xml}
 * <Property name="PTVolumeMapperRegistration" is_internal="1" panel_visibility="never">
 *   <PTVolumeModeDomain name="volume_mode" property="SelectMapper"
 *                       mode="Projected Tetrahedra (Shirley-Tuchman)"
 *                       registrar="PTVolumeModeRegistrar"
 *                       mapper="PTVolumeMapper"
 *                       representation="VolumeRepresentation" />
 * </Property>
 * @endcode
 *
 * When the proxy reads that element:
 *  - `mode` is appended to the vtkSMStringListDomain of `property` (which
 *    may be an exposed property of a subproxy), unless it is there already;
 *  - the subproxy `registrar` (a vtkPTVolumeModeRegistrar proxy) gets the
 *    subproxies `mapper` and `representation` as the values of its
 *    ProxyProperties "Mapper" and "Representation", and `mode` as its
 *    "ModeName"; pushed with the proxy's first update, they make the
 *    registrar call AddVolumeMapper on every process that renders.
 * Only the client needs this class; the registrar and the mapper exist on
 * the servers only. The domain itself accepts every value.
 */
#ifndef vtkSMPTVolumeModeDomain_h
#define vtkSMPTVolumeModeDomain_h

#include "vtkPTServerManagerModule.h" // For export macro
#include "vtkSMDomain.h"

#include <string> // For std::string

class vtkSMProxy;

class VTKPTSERVERMANAGER_EXPORT vtkSMPTVolumeModeDomain : public vtkSMDomain
{
public:
  static vtkSMPTVolumeModeDomain* New();
  vtkTypeMacro(vtkSMPTVolumeModeDomain, vtkSMDomain);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The mode's name, as listed in the target property.
  const char* GetMode() const { return this->Mode.c_str(); }

protected:
  vtkSMPTVolumeModeDomain();
  ~vtkSMPTVolumeModeDomain() override;

  int ReadXMLAttributes(vtkSMProperty* prop, vtkPVXMLElement* element) override;

private:
  vtkSMPTVolumeModeDomain(const vtkSMPTVolumeModeDomain&) = delete;
  void operator=(const vtkSMPTVolumeModeDomain&) = delete;

  bool ExtendList(vtkSMProxy* proxy, const char* target);
  bool ConnectRegistrar(vtkSMProxy* proxy, vtkPVXMLElement* element);

  std::string Mode;
};

#endif
