#include "vtkSMPTVolumeModeDomain.h"

#include "vtkObjectFactory.h"
#include "vtkPVXMLElement.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMStringListDomain.h"

#include <algorithm>
#include <vector>

namespace
{
// vtkSMStringListDomain::SetStrings is protected (the domain normally fills
// itself from XML or from an information property). A pointer to it, formed
// in the scope of a derived class, may be applied to any such domain;
// nothing of this type is ever instantiated.
struct StringListAccess : public vtkSMStringListDomain
{
  static void Set(vtkSMStringListDomain* domain, const std::vector<std::string>& strings)
  {
    using Setter = void (vtkSMStringListDomain::*)(const std::vector<std::string>&);
    Setter setter = &StringListAccess::SetStrings;
    (domain->*setter)(strings);
  }
};

// vtkSMProxy::GetSubProxy(name) is protected; the same access, for the
// subproxies that the proxy's own XML names.
struct SubProxyAccess : public vtkSMProxy
{
  static vtkSMProxy* Get(vtkSMProxy* proxy, const char* name)
  {
    using Getter = vtkSMProxy* (vtkSMProxy::*)(const char*);
    Getter getter = &SubProxyAccess::GetSubProxy;
    return (proxy->*getter)(name);
  }
};

const char* NameOf(vtkSMProxy* proxy)
{
  return proxy && proxy->GetXMLName() ? proxy->GetXMLName() : "?";
}
}

vtkStandardNewMacro(vtkSMPTVolumeModeDomain);

vtkSMPTVolumeModeDomain::vtkSMPTVolumeModeDomain() = default;
vtkSMPTVolumeModeDomain::~vtkSMPTVolumeModeDomain() = default;

int vtkSMPTVolumeModeDomain::ReadXMLAttributes(vtkSMProperty* prop, vtkPVXMLElement* element)
{
  if (!this->Superclass::ReadXMLAttributes(prop, element))
  {
    return 0;
  }
  const char* target = element->GetAttribute("property");
  const char* mode = element->GetAttribute("mode");
  if (!target || !*target || !mode || !*mode)
  {
    vtkErrorMacro("PTVolumeModeDomain needs the attributes 'property' and 'mode'.");
    return 0;
  }
  this->Mode = mode;
  vtkSMProxy* proxy = prop ? prop->GetParent() : nullptr;
  return this->ExtendList(proxy, target) && this->ConnectRegistrar(proxy, element) ? 1 : 0;
}

bool vtkSMPTVolumeModeDomain::ExtendList(vtkSMProxy* proxy, const char* target)
{
  vtkSMProperty* targetProp = proxy ? proxy->GetProperty(target) : nullptr;
  auto* list = targetProp ? targetProp->FindDomain<vtkSMStringListDomain>() : nullptr;
  if (!list)
  {
    vtkErrorMacro("Cannot list mode '" << this->Mode << "' in property '" << target
                                       << "' of proxy '" << NameOf(proxy)
                                       << "': no such property, or it has no StringListDomain.");
    return false;
  }
  std::vector<std::string> strings;
  for (unsigned int i = 0; i < list->GetNumberOfStrings(); ++i)
  {
    strings.emplace_back(list->GetString(i));
  }
  if (std::find(strings.begin(), strings.end(), this->Mode) == strings.end())
  {
    strings.push_back(this->Mode);
    StringListAccess::Set(list, strings);
  }
  return true;
}

bool vtkSMPTVolumeModeDomain::ConnectRegistrar(vtkSMProxy* proxy, vtkPVXMLElement* element)
{
  const char* names[3] = { element->GetAttribute("registrar"), element->GetAttribute("mapper"),
    element->GetAttribute("representation") };
  vtkSMProxy* subproxies[3] = { nullptr, nullptr, nullptr };
  for (int i = 0; i < 3; ++i)
  {
    subproxies[i] = (proxy && names[i]) ? SubProxyAccess::Get(proxy, names[i]) : nullptr;
    if (!subproxies[i])
    {
      static const char* const attributes[3] = { "registrar", "mapper", "representation" };
      vtkErrorMacro("PTVolumeModeDomain: attribute '"
        << attributes[i] << "' must name a subproxy of '" << NameOf(proxy) << "' (got '"
        << (names[i] ? names[i] : "") << "').");
      return false;
    }
  }
  vtkSMProxy* registrar = subproxies[0];
  for (const char* property : { "ModeName", "Mapper", "Representation" })
  {
    if (!registrar->GetProperty(property))
    {
      vtkErrorMacro("PTVolumeModeDomain: subproxy '" << names[0]
                                                     << "' is not a registrar: no property '"
                                                     << property << "'.");
      return false;
    }
  }
  vtkSMPropertyHelper(registrar, "ModeName").Set(this->Mode.c_str());
  vtkSMPropertyHelper(registrar, "Mapper").Set(subproxies[1]);
  vtkSMPropertyHelper(registrar, "Representation").Set(subproxies[2]);
  return true;
}

void vtkSMPTVolumeModeDomain::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << this->Mode << "\n";
}
