#include "osmesa_library.h"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace infosearch::sim {

namespace {

constexpr const char* kOsMesaFileName = "libOSMesa.so.8";
constexpr const char* kOsMesaPackage = "libosmesa6";

template <typename F>
F osmesaSymbol(void* library, const char* name) {
  void* address = dlsym(library, name);
  if (address == nullptr) {
    throw std::runtime_error(std::string("OSMesa: ") + kOsMesaFileName + " has no " + name + " (package " +
                             kOsMesaPackage + ")");
  }
  return reinterpret_cast<F>(address);
}

OsMesaLibrary loadOsMesa() {
  // Never closed: MuJoCo keeps the GL function pointers it resolved through the library.
  void* library = dlopen(kOsMesaFileName, RTLD_NOW | RTLD_GLOBAL);
  if (library == nullptr) {
    const char* reason = dlerror();
    throw std::runtime_error(std::string("OSMesa: cannot open ") + kOsMesaFileName + " (install the " + kOsMesaPackage +
                             " package): " + (reason != nullptr ? reason : "unknown dlopen error"));
  }
  OsMesaLibrary api;
  api.createContextExt = osmesaSymbol<decltype(api.createContextExt)>(library, "OSMesaCreateContextExt");
  api.makeCurrent = osmesaSymbol<decltype(api.makeCurrent)>(library, "OSMesaMakeCurrent");
  api.destroyContext = osmesaSymbol<decltype(api.destroyContext)>(library, "OSMesaDestroyContext");
  return api;
}

}  // namespace

const OsMesaLibrary& OsMesaLibrary::get() {
  // A function-local static is initialised once even when threads race; an initialiser that throws is retried.
  static const OsMesaLibrary loaded = loadOsMesa();
  return loaded;
}

}  // namespace infosearch::sim
