// SPDX-License-Identifier: BSD-3-Clause
// Test support for MRNav's VTK tests: an error-event counter (so a test can ask for exactly one
// clear error) and a check that reports what failed and counts it.
#ifndef MRNavTesting_h
#define MRNavTesting_h

#include "vtkCommand.h"

#include <iostream>
#include <string>

class MRNavErrorCounter : public vtkCommand
{
public:
  static MRNavErrorCounter* New() { return new MRNavErrorCounter; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    ++this->Count;
    this->Message = data ? static_cast<const char*>(data) : "";
  }
  int Count = 0;
  std::string Message;
};

/// Failed checks so far; a test returns EXIT_FAILURE when this is not zero.
inline int& MRNavFailures()
{
  static int failures = 0;
  return failures;
}

inline void MRNavCheck(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++MRNavFailures();
  }
}

#endif
