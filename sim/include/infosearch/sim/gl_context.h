// A software OpenGL context with no display, for MuJoCo's offscreen renderer.
//
// Two backends (docs/ARCHITECTURE.md "Rendering"): OSMesa for processes without Qt Gui, and Mesa EGL surfaceless for
// processes that have libEGL loaded (every process that links Qt Gui). MuJoCo 2.2.2's GL loader picks
// eglGetProcAddress as soon as libEGL is in the process, after which an OSMesa context cannot be used, so
// `Backend::Automatic` chooses EGL exactly when libEGL is already loaded.
//
// Thread rule: a context belongs to the thread that created it; makeCurrent() must be called from that thread.
#pragma once

#include <memory>
#include <string>

namespace infosearch::sim {

class GlContext {
public:
  enum class Backend { Automatic, OsMesa, EglSurfaceless };

  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread; throws std::runtime_error on failure.
  virtual void makeCurrent() = 0;
  virtual Backend backend() const = 0;

  // Creates a context; throws std::runtime_error with the backend's reason when it cannot.
  static std::unique_ptr<GlContext> create(Backend backend = Backend::Automatic);

  // The backend `Automatic` resolves to in this process right now.
  static Backend automaticBackend();
  static std::string name(Backend backend);

protected:
  GlContext() = default;
};

}  // namespace infosearch::sim
