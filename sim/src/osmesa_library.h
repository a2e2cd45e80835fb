// The OSMesa entry points, resolved from libOSMesa.so.8 the first time a process makes an OSMesa context.
//
// libOSMesa (and with it libLLVM) is never linked: most processes never render, and loading it costs every process
// start the dynamic loader's relocations of LLVM (docs/ARCHITECTURE.md "Rendering"). It is opened with RTLD_GLOBAL
// because MuJoCo's GL loader finds OSMesaGetProcAddress by looking the name up in the process's global scope.
#pragma once

#include <GL/osmesa.h>

namespace infosearch::sim {

struct OsMesaLibrary {
  decltype(&OSMesaCreateContextExt) createContextExt = nullptr;
  decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
  decltype(&OSMesaDestroyContext) destroyContext = nullptr;

  // Opens the library once per process (thread-safe) and returns its entry points; throws std::runtime_error naming
  // the library and its package when it cannot be opened or lacks a symbol (a later call tries again).
  static const OsMesaLibrary& get();
};

}  // namespace infosearch::sim
