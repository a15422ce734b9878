// VTK readers report failure through ErrorEvent, not exceptions; this observer
// keeps the first message so that the caller can turn it into an InputError that
// names the file.
#pragma once

#include <vtkCommand.h>

#include <string>

namespace mpsvof {

class VtkErrorCatcher : public vtkCommand {
 public:
  static VtkErrorCatcher* New() { return new VtkErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override {
    if (message.empty() && data) message = static_cast<const char*>(data);
    failed = true;
  }
  bool failed = false;
  std::string message;
};

}  // namespace mpsvof
