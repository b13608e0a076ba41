// Helpers shared by the VTK filter tests.
#pragma once

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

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

/// Updates `algorithm` and expects an error event whose text contains `text`; returns the
/// errors.
inline std::string ExpectUpdateError(vtkAlgorithm* algorithm, const std::string& text)
{
  EventCatcher events(algorithm);
  algorithm->Update();
  EXPECT_NE(events.errors.find(text), std::string::npos)
    << "no '" << text << "' in the errors: " << events.errors;
  return events.errors;
}

/// Updates `algorithm` and expects no error event.
inline void ExpectUpdateWithoutError(vtkAlgorithm* algorithm)
{
  EventCatcher events(algorithm);
  algorithm->Update();
  EXPECT_TRUE(events.errors.empty()) << events.errors;
}

/// Counts the ProgressEvents of an algorithm, checks that they never decrease and asks the
/// algorithm to stop at the first one past `abortAt`.
class ProgressWatch
{
public:
  explicit ProgressWatch(vtkAlgorithm* algorithm)
  {
    this->Command->SetCallback(&ProgressWatch::Callback);
    this->Command->SetClientData(this);
    algorithm->AddObserver(vtkCommand::ProgressEvent, this->Command);
  }
  ProgressWatch(const ProgressWatch&) = delete;
  ProgressWatch& operator=(const ProgressWatch&) = delete;
  void Reset(double abortAtProgress)
  {
    this->events = 0;
    this->values.clear();
    this->last = -1.0;
    this->highestBelowEnd = -1.0;
    this->increasing = true;
    this->abortAt = abortAtProgress;
  }
  int events = 0;
  std::vector<double> values; // every progress value, in order
  // highestBelowEnd: the filter's own progress; VTK 9.2+ pipelines report a final 1.0 even
  // after an abort (VTK 9.1 does not).
  double last = -1.0, highestBelowEnd = -1.0, abortAt = 2.0;
  bool increasing = true;

private:
  static void Callback(vtkObject* caller, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ProgressWatch*>(clientData);
    const double p = *static_cast<double*>(callData);
    self->increasing = self->increasing && p >= self->last;
    self->last = p;
    self->values.push_back(p);
    if (p < 1.0)
      self->highestBelowEnd = std::max(self->highestBelowEnd, p);
    ++self->events;
    if (p > self->abortAt)
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  }
  vtkNew<vtkCallbackCommand> Command;
};

/// The progress of a completed update: increasing, ending at 1, with at least one report of the
/// filter's own strictly between 0 and 1 (VTK's executive adds only 0 and 1).
inline void ExpectProgressToTheEnd(const ProgressWatch& watch)
{
  EXPECT_GE(watch.events, 2);
  EXPECT_TRUE(watch.increasing);
  EXPECT_DOUBLE_EQ(watch.last, 1.0);
  EXPECT_TRUE(std::any_of(
    watch.values.begin(), watch.values.end(), [](double p) { return p > 0.0 && p < 1.0; }));
}

/// Writes text (binary, as given) to a file of the temporary folder named after the process and
/// name, and returns its path.
inline std::string WriteTemp(const std::string& name, const std::string& text)
{
  const std::filesystem::path p = std::filesystem::temp_directory_path() /
    ("partaware_test_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

/// The benchmark folder named by PARTAWARE_PSB_DIR (set by ctest) when that folder exists, else
/// "". Where it exists, a test that needs one of its meshes fails when the mesh is missing.
inline std::string PsbDir()
{
  const char* d = std::getenv("PARTAWARE_PSB_DIR");
  return d && std::filesystem::is_directory(d) ? std::string(d) : std::string();
}

} // namespace test
} // namespace partaware
