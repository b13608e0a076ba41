// Helpers shared by the VTK filter tests.
#pragma once

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include <cstdlib>
#include <string>

namespace partaware
{
namespace test
{

/// Catches the ErrorEvent / WarningEvent of an algorithm (so VTK does not print them) and keeps
/// their texts.
class EventCatcher
{
public:
  explicit EventCatcher(vtkObject* object)
    : Object(object)
  {
    this->Command->SetCallback(&EventCatcher::Callback);
    this->Command->SetClientData(this);
    this->Tags[0] = object->AddObserver(vtkCommand::ErrorEvent, this->Command);
    this->Tags[1] = object->AddObserver(vtkCommand::WarningEvent, this->Command);
  }
  ~EventCatcher()
  {
    this->Object->RemoveObserver(this->Tags[0]);
    this->Object->RemoveObserver(this->Tags[1]);
  }
  EventCatcher(const EventCatcher&) = delete;
  EventCatcher& operator=(const EventCatcher&) = delete;
  std::string errors, warnings;
  bool HasError() const { return !errors.empty(); }
  bool HasWarning() const { return !warnings.empty(); }

private:
  static void Callback(vtkObject*, unsigned long event, void* clientData, void* callData)
  {
    auto* self = static_cast<EventCatcher*>(clientData);
    (event == vtkCommand::ErrorEvent ? self->errors : self->warnings) +=
      static_cast<const char*>(callData);
  }
  vtkObject* Object;
  unsigned long Tags[2];
  vtkNew<vtkCallbackCommand> Command;
};

/// The benchmark folder from the environment (set by ctest), or "" when absent.
inline std::string PsbDir()
{
  const char* d = std::getenv("PARTAWARE_PSB_DIR");
  return d ? std::string(d) : std::string();
}

} // namespace test
} // namespace partaware
