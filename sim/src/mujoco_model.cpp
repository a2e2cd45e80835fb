#include "infosearch/sim/mujoco_model.h"

#include "infosearch/sim/mujoco_error.h"

#include <mujoco/mujoco.h>

#include <array>

namespace infosearch::sim {

void MujocoModel::Deleter::operator()(mjModel* model) const { mj_deleteModel(model); }

MujocoModel::MujocoModel(std::unique_ptr<mjModel, Deleter> model, std::filesystem::path path)
    : m_model(std::move(model)), m_path(std::move(path)) {}

MujocoModel MujocoModel::loadXml(const std::filesystem::path& path) {
  installMujocoErrorHandlers();
  std::array<char, 1024> error{};
  mjModel* model = mj_loadXML(path.c_str(), nullptr, error.data(), static_cast<int>(error.size()));
  if (model == nullptr) {
    // MuJoCo's message spans lines; one line reads better in a log or a CLI error.
    std::string message = error[0] != '\0' ? std::string(error.data()) : std::string("unknown error");
    for (char& c : message) c = (c == '\n' || c == '\r') ? ' ' : c;
    while (!message.empty() && message.back() == ' ') message.pop_back();
    throw MujocoError("cannot load MuJoCo model " + path.string() + ": " + message);
  }
  return MujocoModel(std::unique_ptr<mjModel, Deleter>(model), path);
}

}  // namespace infosearch::sim
