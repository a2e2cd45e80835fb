// `export`: a function over the parameter grid, or the learning curves, as CSV, or drawn exactly as the GUI draws
// them (a heat-map panel, the learning-curve chart) into a PNG or SVG. The drawing runs on Qt's offscreen platform
// (main() creates the QApplication for this verb), with the GUI's own PanelContent and widgets.
#include "cli_error.h"
#include "cli_verbs.h"
#include "session_access.h"
#include "verb_parser.h"

#include "infosearch/core/grid_slice.h"
#include "infosearch/core/snapshot.h"
#include "infosearch/widgets/heatmap_view.h"
#include "infosearch/widgets/learning_curve_chart.h"
#include "infosearch/widgets/panel_content.h"
#include "infosearch/widgets/widget_export.h"

#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTextStream>
#include <QtCharts/QChart>

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>

namespace infosearch::app {

namespace {

constexpr int kMaxSide = 4096;    // --size W and H
constexpr int kMaxPixels = 8192;  // W·scale and H·scale

QString functionNames() {
  QStringList names;
  for (core::GridFunction function : core::kGridFunctions) names << QString::fromStdString(core::toString(function));
  return names.join(" | ");
}

core::GridFunction functionOf(const QString& what) {
  try {
    return core::gridFunctionFromString(what.toStdString());
  } catch (const std::invalid_argument&) {
    throw UsageError("--what expects " + functionNames().toStdString() + ", got '" + what.toStdString() + "'");
  }
}

void openOutput(QFile& file) {
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) {
    throw UsageError("cannot write " + file.fileName().toStdString() + ": " + file.errorString().toStdString());
  }
}

bool hasSuffix(const QString& path, const char* suffix) {
  return QFileInfo(path).suffix().compare(suffix, Qt::CaseInsensitive) == 0;
}

struct ImageOptions {
  QSize size{640, 520};
  int scale = 1;
};

ImageOptions imageOptions(const VerbParser& verb) {
  ImageOptions out;
  const QString size = verb.value("size");
  const QRegularExpressionMatch match = QRegularExpression("^(\\d{1,5})[xX](\\d{1,5})$").match(size);
  if (!match.hasMatch())
    throw UsageError("--size expects WxH in pixels (e.g. 640x520), got '" + size.toStdString() + "'");
  out.size = QSize(match.captured(1).toInt(), match.captured(2).toInt());
  if (out.size.width() < 64 || out.size.height() < 64 || out.size.width() > kMaxSide || out.size.height() > kMaxSide) {
    throw UsageError("--size expects W and H in [64, " + std::to_string(kMaxSide) + "], got '" + size.toStdString() +
                     "'");
  }
  const QString scale = verb.value("scale");
  if (scale != "1" && scale != "2" && scale != "4") {
    throw UsageError("--scale expects 1 | 2 | 4, got '" + scale.toStdString() + "'");
  }
  out.scale = scale.toInt();
  if (out.size.width() * out.scale > kMaxPixels || out.size.height() * out.scale > kMaxPixels) {
    throw UsageError("--size " + size.toStdString() + " at --scale " + scale.toStdString() + " exceeds " +
                     std::to_string(kMaxPixels) + " pixels a side");
  }
  return out;
}

// Widget rendering needs a QApplication (main() makes one for `export`); fail clearly rather than crash.
void requireWidgets() {
  if (qobject_cast<QApplication*>(QCoreApplication::instance()) == nullptr) {
    throw std::runtime_error("drawing images needs a QApplication");
  }
}

// Writes the widget to the requested PNG and/or SVG; savePng/saveSvg report unwritable files as runtime_error.
void saveImages(QWidget& widget, const ImageOptions& options, const QString& png, const QString& svg,
                const QString& title, QTextStream& out, const QString& what) {
  widget.resize(options.size);
  widget.ensurePolished();
  try {
    if (!png.isEmpty()) {
      widgets::savePng(widget, png, options.scale);
      out << "export: " << what << " -> " << png << " (" << options.size.width() * options.scale << 'x'
          << options.size.height() * options.scale << " PNG)\n";
    }
    if (!svg.isEmpty()) {
      widgets::saveSvg(widget, svg, title);
      out << "export: " << what << " -> " << svg << " (SVG)\n";
    }
  } catch (const std::runtime_error& error) {
    throw UsageError(error.what());
  }
}

// "1,3" → x = 1, y = 3 (a 1-D space takes a single "0").
void applyDims(const core::ParameterSpace& space, const QString& text, core::SliceSpec& spec) {
  const QStringList parts = text.split(',');
  const auto fail = [&](const std::string& why) { throw UsageError("--dims " + text.toStdString() + ": " + why); };
  const std::size_t dims = space.dimensions();
  const std::size_t wanted = dims == 1 ? 1 : 2;
  if (static_cast<std::size_t>(parts.size()) != wanted) {
    fail(dims == 1 ? "the space has one dimension, give 0" : "expected two dimension indices X,Y");
  }
  std::vector<std::size_t> picked;
  for (const QString& part : parts) {
    bool ok = false;
    const int d = part.trimmed().toInt(&ok);
    if (!ok || d < 0 || static_cast<std::size_t>(d) >= dims) {
      fail(QString("'%1' is not a dimension index in [0, %2]").arg(part.trimmed()).arg(dims - 1).toStdString());
    }
    picked.push_back(static_cast<std::size_t>(d));
  }
  spec.xDim = picked[0];
  spec.yDim = dims == 1 ? 0 : picked[1];
  if (dims > 1 && spec.xDim == spec.yDim) fail("x and y must be different dimensions");
}

std::size_t dimensionOf(const core::ParameterSpace& space, const QString& name, const std::string& item) {
  bool isIndex = false;
  const int index = name.toInt(&isIndex);
  if (isIndex) {
    if (index < 0 || static_cast<std::size_t>(index) >= space.dimensions()) {
      throw UsageError("--fix " + item + ": no dimension " + name.toStdString() + " (the space has dimensions 0.." +
                       std::to_string(space.dimensions() - 1) + ")");
    }
    return static_cast<std::size_t>(index);
  }
  QStringList names;
  for (std::size_t d = 0; d < space.dimensions(); ++d) {
    const QString candidate = QString::fromStdString(space.dimension(d).name);
    if (candidate == name) return d;
    names << candidate;
  }
  throw UsageError("--fix " + item + ": unknown dimension '" + name.toStdString() +
                   "' (dimensions: " + names.join(", ").toStdString() + ")");
}

// `dim=value` items, repeated or comma separated: the cut of a non-displayed dimension at the grid value nearest to
// `value` (a parameter value in the dimension's unit, within its range).
void applyFixes(const core::ParameterSpace& space, const QStringList& values, core::SliceSpec& spec) {
  for (const QString& value : values) {
    for (const QString& rawItem : value.split(',', Qt::SkipEmptyParts)) {
      const QString item = rawItem.trimmed();
      const std::string itemText = item.toStdString();
      const qsizetype eq = item.indexOf('=');
      if (eq <= 0 || eq == item.size() - 1) throw UsageError("--fix expects dim=value, got '" + itemText + "'");
      const std::size_t d = dimensionOf(space, item.left(eq).trimmed(), itemText);
      const core::Dimension& dim = space.dimension(d);
      bool ok = false;
      const double x = item.mid(eq + 1).trimmed().toDouble(&ok);
      if (!ok || !std::isfinite(x)) throw UsageError("--fix " + itemText + ": the value is not a number");
      if ((d == spec.xDim || d == spec.yDim) && space.dimensions() > 1) {
        throw UsageError("--fix " + itemText + ": dimension " + std::to_string(d) + " (" + dim.name +
                         ") is displayed; fix only the others (see --dims)");
      }
      const double lo = std::min(dim.lo, dim.hi);
      const double hi = std::max(dim.lo, dim.hi);
      const double slack = std::abs(dim.step()) / 2.0 + 1e-9 * std::max(1.0, hi - lo);
      if (x < lo - slack || x > hi + slack) {
        throw UsageError("--fix " + itemText + ": outside " + dim.name + "'s range [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "]");
      }
      const int i = dim.count <= 1 ? 0 : static_cast<int>(std::lround((x - dim.lo) / dim.step()));
      spec.fixed[d] = std::clamp(i, 0, dim.count - 1);
    }
  }
}

core::SliceSpec sliceSpecOf(const core::ParameterSpace& space, VerbParser& verb) {
  core::SliceSpec spec = core::defaultSliceSpec(space);
  if (verb.isSet("dims")) applyDims(space, verb.value("dims"), spec);
  const QString mode = verb.value("mode");
  if (mode == "slice") {
    spec.mode = core::SliceMode::Cut;
  } else if (mode == "max") {
    spec.mode = core::SliceMode::Max;
  } else if (mode == "mean") {
    spec.mode = core::SliceMode::Mean;
  } else {
    throw UsageError("--mode expects slice | max | mean, got '" + mode.toStdString() + "'");
  }
  const QStringList fixes = verb.parser().values("fix");
  if (!fixes.isEmpty() && spec.mode != core::SliceMode::Cut) {
    throw UsageError("--fix applies to --mode slice only (max and mean run over every other dimension)");
  }
  applyFixes(space, fixes, spec);
  try {
    core::validateSliceSpec(space, spec);
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
  return spec;
}

void writeCsv(const core::Snapshot& snapshot, const QString& what, std::span<const double> values,
              const QString& path) {
  const core::ParameterSpace& space = *snapshot.space;
  QFile file(path);
  openOutput(file);
  QTextStream csv(&file);
  csv.setRealNumberPrecision(17);
  csv << "index";
  for (const auto& dimension : space.allDimensions()) csv << ',' << QString::fromStdString(dimension.name);
  csv << ',' << what << '\n';
  for (std::size_t i = 0; i < space.size(); ++i) {
    csv << i;
    for (std::size_t d = 0; d < space.dimensions(); ++d) csv << ',' << space.value(i, d);
    // A strategy without penalisation has none to export: leave the column empty rather than invent zeros.
    csv << ',';
    if (!values.empty()) csv << values[i];
    csv << '\n';
  }
  QTextStream(stdout) << "export: " << what << " over " << space.size() << " grid points after trial "
                      << snapshot.trials.size() << " -> " << path << '\n';
}

int exportFunction(const core::Session& session, VerbParser& verb) {
  const QString what = verb.requiredValue("what");
  const bool images = verb.isSet("png") || verb.isSet("svg");
  std::optional<std::size_t> upTo;
  if (auto k = verb.optionalInteger("at-trial", 0)) upTo = static_cast<std::size_t>(*k);
  const core::GridFunction function = functionOf(what);
  // Check every output and option before the (possibly long) replay.
  const QString csvPath = images && !verb.isSet("csv") ? QString() : verb.requiredValue("csv");
  const QString png = verb.value("png");
  const QString svg = verb.value("svg");
  for (const QString& path : {csvPath, png, svg}) {
    if (!path.isEmpty()) refuseSessionFile(session, path);
  }
  const ImageOptions options = images ? imageOptions(verb) : ImageOptions{};
  const core::SliceSpec spec = sliceSpecOf(session.config().space, verb);

  const core::SnapshotPtr snapshot = replaySession(session, upTo)->snapshot();
  if (!csvPath.isEmpty()) writeCsv(*snapshot, what, snapshot->field(function), csvPath);
  if (!images) return kExitOk;

  requireWidgets();
  const PanelContent content = PanelContent::compute(*snapshot, function, spec, std::nullopt, {});
  widgets::HeatmapView view;
  view.setImage(content.image, content.lo, content.hi, content.x, content.y, content.title, content.valueName,
                content.values);
  view.setMarkers(content.markers);
  QTextStream out(stdout);
  saveImages(view, options, png, svg, content.title, out,
             what + " after trial " + QString::number(snapshot->trials.size()));
  return kExitOk;
}

void exportCurvesCsv(const core::Session& session, const QString& path) {
  QFile file(path);
  openOutput(file);
  QTextStream csv(&file);
  csv.setRealNumberPrecision(10);
  csv << "trial,mean_error,std_error,failed,tests,successes,failures\n";
  const auto& trials = session.loggedTrials();
  for (const core::EvaluationSummary& summary : session.loggedEvaluations()) {
    std::size_t counted = 0;
    std::size_t successes = 0;
    std::size_t failures = 0;
    for (const auto& record : trials) {
      if (counted >= summary.trial) break;
      if (record.outcome.isUnknown()) continue;
      ++counted;
      successes += record.outcome.isSuccess() ? 1 : 0;
      failures += record.outcome.isFailure() ? 1 : 0;
    }
    csv << summary.trial << ',' << summary.meanError << ',' << summary.stdError << ',' << summary.failed << ','
        << summary.rows.size() << ',' << successes << ',' << failures << '\n';
  }
  QTextStream(stdout) << "export: " << session.loggedEvaluations().size() << " evaluations -> " << path << '\n';
}

void exportCurvesImage(const core::Session& session, const VerbParser& verb, const QString& path) {
  const ImageOptions options = imageOptions(verb);
  requireWidgets();
  const QString name = QFileInfo(QString::fromStdString(session.directory().string())).fileName();
  const QString label = name + " · " + QString::fromStdString(core::toString(session.config().learner.strategy)) +
                        " · " + QString::fromStdString(session.config().environment);
  widgets::LearningCurveChart chart;
  chart.addRun(label, session.loggedEvaluations());
  chart.chart()->setTitle("learning curves · " + name);
  QTextStream out(stdout);
  const QString what = QString::number(session.loggedEvaluations().size()) + " evaluations";
  if (hasSuffix(path, "png")) {
    saveImages(chart, options, path, {}, "learning curves · " + label, out, what);
  } else {
    saveImages(chart, options, {}, path, "learning curves · " + label, out, what);
  }
}

int exportCurves(const core::Session& session, const VerbParser& verb) {
  const QString path = verb.value("curves");
  refuseSessionFile(session, path);
  if (hasSuffix(path, "png") || hasSuffix(path, "svg")) {
    exportCurvesImage(session, verb, path);
  } else {
    exportCurvesCsv(session, path);
  }
  return kExitOk;
}

}  // namespace

int runExport(const QStringList& args) {
  VerbParser verb("export",
                  "Export a function over the parameter grid or the learning curves: as CSV, or drawn as the GUI "
                  "draws them into a PNG or SVG.",
                  "DIR");
  verb.addValue("what", functionNames() + ".", "NAME");
  verb.addValue("at-trial", "The function as it was after the first K logged trials.", "K");
  verb.addValue("csv", "Output CSV: one row per grid point (index, parameter values, value).", "FILE");
  verb.addValue("png", "Output PNG of the function's heat-map panel (a 2-D slice, see --dims, --fix, --mode).", "FILE");
  verb.addValue("svg", "Output SVG of the function's heat-map panel.", "FILE");
  verb.addValue("dims", "The panel's x,y dimension indices (default 0,1).", "X,Y");
  verb.addValue("fix",
                "Cut a non-displayed dimension (index or name) at the grid value nearest to a parameter value; "
                "repeatable or comma separated (default: the middle value).",
                "DIM=VALUE");
  verb.addValue("mode", "slice (a cut, default) | max | mean over the non-displayed dimensions.", "MODE", "slice");
  verb.addValue("size", "Image size in pixels before --scale (default 640x520).", "WxH", "640x520");
  verb.addValue("scale", "Pixel density of a PNG: 1 | 2 | 4 (default 1).", "N", "1");
  verb.addValue("curves",
                "Output the learning curves: FILE.png or FILE.svg draws the chart, any other name writes CSV (one "
                "row per evaluation).",
                "FILE");
  if (!verb.parse(args)) return kExitOk;
  core::Session session = openSession(verb.singlePositional("session directory"));
  if (verb.isSet("curves")) return exportCurves(session, verb);
  if (!verb.isSet("what")) throw UsageError("give --what NAME with --csv, --png or --svg FILE, or --curves FILE");
  return exportFunction(session, verb);
}

}  // namespace infosearch::app
