#include "cli_verbs.h"

#include "infosearch/sim/mujoco_model.h"
#include "infosearch/sim/offscreen_renderer.h"

#include <mujoco/mujoco.h>

#include <QTextStream>

#include <memory>
#include <set>

namespace infosearch::app {

int runDemo(const QStringList& args) {
  QTextStream out(stdout);
  QString resources = INFOSEARCH_RESOURCE_DIR;
  const int at = static_cast<int>(args.indexOf("--resources"));
  if (at >= 0 && at + 1 < args.size()) resources = args.at(at + 1);
  const QString path = resources + "/models/smoke.xml";
  try {
    out << "demo: loading MuJoCo model " << path << "\n";
    sim::MujocoModel model = sim::MujocoModel::loadXml(path.toStdString());
    std::unique_ptr<mjData, decltype(&mj_deleteData)> data(mj_makeData(model.get()), mj_deleteData);
    const int ball = mj_name2id(model.get(), mjOBJ_BODY, "ball");
    out << "demo: simulating 0.4 s of free fall (" << 400 << " steps)\n";
    mj_forward(model.get(), data.get());
    const double z0 = data->xpos[3 * ball + 2];
    for (int i = 0; i < 400; ++i) mj_step(model.get(), data.get());
    mj_forward(model.get(), data.get());
    out << "demo: ball height " << z0 << " m -> " << data->xpos[3 * ball + 2] << " m\n";
    sim::OffscreenRenderer renderer(model.mutableModel(), 320, 240);
    const auto image = renderer.render(data.get(), mj_name2id(model.get(), mjOBJ_CAMERA, "top"), 320, 240);
    std::set<int> colours;
    for (size_t i = 0; i + 2 < image.pixels.size(); i += 3) {
      colours.insert(image.pixels[i] << 16 | image.pixels[i + 1] << 8 | image.pixels[i + 2]);
    }
    out << "demo: rendered a 320x240 frame offscreen with "
        << QString::fromStdString(sim::GlContext::name(renderer.backend())) << " (" << colours.size()
        << " distinct colours)\n";
    out << "demo: done\n";
    return 0;
  } catch (const std::exception& error) {
    QTextStream(stderr) << "demo: " << error.what() << "\n";
    return 1;
  }
}

}  // namespace infosearch::app
