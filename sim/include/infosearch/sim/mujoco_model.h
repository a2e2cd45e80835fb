// Owns one mjModel loaded from an MJCF file. Read-only after loading, so any number of threads may share it,
// each with its own mjData (docs/ARCHITECTURE.md "Threads and determinism").
#pragma once

#include <filesystem>
#include <memory>
#include <string>

struct mjModel_;
typedef struct mjModel_ mjModel;

namespace infosearch::sim {

class MujocoModel {
public:
  // Throws MujocoError naming the path and MuJoCo's own message when the file cannot be loaded.
  static MujocoModel loadXml(const std::filesystem::path& path);

  const mjModel* get() const { return m_model.get(); }
  // Only for set-up before any mjData exists (e.g. offscreen buffer size for the renderer).
  mjModel* mutableModel() { return m_model.get(); }
  const std::filesystem::path& path() const { return m_path; }

private:
  struct Deleter {
    void operator()(mjModel* model) const;
  };
  MujocoModel(std::unique_ptr<mjModel, Deleter> model, std::filesystem::path path);

  std::unique_ptr<mjModel, Deleter> m_model;
  std::filesystem::path m_path;
};

}  // namespace infosearch::sim
