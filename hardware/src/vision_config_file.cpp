#include "infosearch/hardware/vision_config_file.h"

#include "infosearch/hardware/calibration_error.h"

#include "infosearch/core/durable_file.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace infosearch::hardware {

namespace {

using nlohmann::json;

// Reads one document's fields, each error naming the file and the field.
class Reader {
public:
  explicit Reader(std::string source) : m_source(std::move(source)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& expected, const json& got) const {
    // Invalid UTF-8 is replaced, so that an error message never becomes a second error.
    std::string shown = got.dump(-1, ' ', false, json::error_handler_t::replace);
    if (shown.size() > 60) shown = shown.substr(0, 60) + "...";
    throw CalibrationError(m_source + ": field '" + field + "': expected " + expected + ", got " + shown);
  }

  void onlyFields(const json& object, const std::string& prefix, const std::set<std::string>& allowed) const {
    for (auto it = object.begin(); it != object.end(); ++it) {
      if (!allowed.count(it.key())) {
        throw CalibrationError(m_source + ": unknown field '" + prefix + it.key() + "'");
      }
    }
  }

  double number(const json& value, const std::string& field) const {
    if (!value.is_number() || !std::isfinite(value.get<double>())) fail(field, "a finite number", value);
    return value.get<double>();
  }

  std::vector<double> numbers(const json& value, const std::string& field, std::size_t n) const {
    const std::string expected = "an array of " + std::to_string(n) + " numbers";
    if (!value.is_array() || value.size() != n) fail(field, expected, value);
    std::vector<double> out;
    for (const json& v : value) {
      if (!v.is_number() || !std::isfinite(v.get<double>())) fail(field, expected, value);
      out.push_back(v.get<double>());
    }
    return out;
  }

  const json* optional(const json& object, const std::string& key) const {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  const json& required(const json& object, const std::string& key, const std::string& field) const {
    const json* value = optional(object, key);
    if (value == nullptr) throw CalibrationError(m_source + ": field '" + field + "' is missing");
    return *value;
  }

  cv::Scalar hsv(const json& value, const std::string& field) const {
    const std::vector<double> v = numbers(value, field, 3);
    if (v[0] < 0 || v[0] > 180 || v[1] < 0 || v[1] > 255 || v[2] < 0 || v[2] > 255) {
      fail(field, "[H, S, V] with H in [0, 180] and S, V in [0, 255] (OpenCV's HSV)", value);
    }
    return cv::Scalar(v[0], v[1], v[2]);
  }

  void tracker(const json& object, const std::string& name, BlobTrackerOptions& o, PuckSize* size,
               bool* sideCorrection = nullptr) const {
    if (!object.is_object()) fail(name, "an object", object);
    std::set<std::string> allowed = {"hsv_lower",     "hsv_upper",       "min_area_px",    "max_area_px",
                                     "min_circularity", "size_tolerance", "morphology_radius_px", "max_jump_px"};
    if (size != nullptr) allowed.insert({"radius_m", "height_m", "side_correction"});
    onlyFields(object, name + ".", allowed);
    const std::string p = name + ".";
    if (const json* v = optional(object, "hsv_lower")) o.colour.lower = hsv(*v, p + "hsv_lower");
    if (const json* v = optional(object, "hsv_upper")) o.colour.upper = hsv(*v, p + "hsv_upper");
    if (const json* v = optional(object, "min_area_px")) o.minArea = positive(*v, p + "min_area_px", true);
    if (const json* v = optional(object, "max_area_px")) o.maxArea = positive(*v, p + "max_area_px", false);
    if (o.maxArea <= o.minArea) fail(p + "max_area_px", "more than min_area_px", o.maxArea);
    if (const json* v = optional(object, "min_circularity")) {
      o.minCircularity = number(*v, p + "min_circularity");
      if (o.minCircularity < 0 || o.minCircularity > 1) fail(p + "min_circularity", "a number in [0, 1]", *v);
    }
    if (const json* v = optional(object, "size_tolerance")) {
      o.sizeTolerance = number(*v, p + "size_tolerance");
      if (o.sizeTolerance < 1) fail(p + "size_tolerance", "a number >= 1 (a ratio)", *v);
    }
    if (const json* v = optional(object, "morphology_radius_px")) {
      if (!v->is_number_integer() || v->get<long long>() < 0 || v->get<long long>() > 50) {
        fail(p + "morphology_radius_px", "an integer in [0, 50]", *v);
      }
      o.morphologyRadius = v->get<int>();
    }
    if (const json* v = optional(object, "max_jump_px")) o.maxJump = positive(*v, p + "max_jump_px", true);
    if (size != nullptr) {
      if (const json* v = optional(object, "radius_m")) size->radius = positive(*v, p + "radius_m", false);
      if (const json* v = optional(object, "height_m")) size->height = positive(*v, p + "height_m", true);
      if (const json* v = optional(object, "side_correction")) {
        if (!v->is_boolean()) fail(p + "side_correction", "true or false", *v);
        *sideCorrection = v->get<bool>();
      }
    }
  }

  double positive(const json& value, const std::string& field, bool zeroAllowed) const {
    const double v = number(value, field);
    if (v < 0 || (!zeroAllowed && v == 0)) fail(field, zeroAllowed ? "a number >= 0" : "a number > 0", value);
    return v;
  }

  const std::string& source() const { return m_source; }

private:
  std::string m_source;
};

json trackerToJson(const BlobTrackerOptions& o) {
  return {{"hsv_lower", {o.colour.lower[0], o.colour.lower[1], o.colour.lower[2]}},
          {"hsv_upper", {o.colour.upper[0], o.colour.upper[1], o.colour.upper[2]}},
          {"min_area_px", o.minArea},
          {"max_area_px", o.maxArea},
          {"min_circularity", o.minCircularity},
          {"size_tolerance", o.sizeTolerance},
          {"morphology_radius_px", o.morphologyRadius},
          {"max_jump_px", o.maxJump}};
}

}  // namespace

VisionConfig parseVisionConfig(const json& document, const std::string& source) {
  const Reader r(source);
  if (!document.is_object()) r.fail("(document)", "a JSON object", document);
  r.onlyFields(document, "", {"format", "version", "homography", "plane_height_m", "camera_position_m", "polar",
                              "points", "reprojection_error", "puck", "target", "not_moved_threshold_m"});
  const json& format = r.required(document, "format", "format");
  if (format != kCalibrationFormat) r.fail("format", std::string("\"") + kCalibrationFormat + "\"", format);
  const json& version = r.required(document, "version", "version");
  if (!version.is_number_integer() || version.get<long long>() != kCalibrationVersion) {
    r.fail("version", std::to_string(kCalibrationVersion), version);
  }

  const json& h = r.required(document, "homography", "homography");
  const std::string rows = "3 rows of 3 numbers (image pixel -> floor m)";
  if (!h.is_array() || h.size() != 3) r.fail("homography", rows, h);
  cv::Matx33d homography;
  for (int i = 0; i < 3; ++i) {
    if (!h[i].is_array() || h[i].size() != 3) r.fail("homography", rows, h);
    for (int j = 0; j < 3; ++j) {
      if (!h[i][j].is_number() || !std::isfinite(h[i][j].get<double>())) r.fail("homography", rows, h);
      homography(i, j) = h[i][j].get<double>();
    }
  }
  double planeHeight = 0.0;
  if (const json* v = r.optional(document, "plane_height_m")) planeHeight = r.number(*v, "plane_height_m");
  std::optional<cv::Point3d> camera;
  if (const json* v = r.optional(document, "camera_position_m")) {
    const std::vector<double> c = r.numbers(*v, "camera_position_m", 3);
    if (c[2] <= planeHeight) r.fail("camera_position_m", "a point above the calibration plane (z > plane_height_m)", *v);
    camera = cv::Point3d(c[0], c[1], c[2]);
  }
  PolarFrame polar;
  if (const json* p = r.optional(document, "polar")) {
    if (!p->is_object()) r.fail("polar", "an object {\"origin_m\": [x, y], \"axis\": [dx, dy]}", *p);
    r.onlyFields(*p, "polar.", {"origin_m", "axis"});
    const std::vector<double> o = r.numbers(r.required(*p, "origin_m", "polar.origin_m"), "polar.origin_m", 2);
    const json& axisJson = r.required(*p, "axis", "polar.axis");
    const std::vector<double> a = r.numbers(axisJson, "polar.axis", 2);
    if (a[0] == 0 && a[1] == 0) r.fail("polar.axis", "a non-zero direction", axisJson);
    polar = PolarFrame(cv::Point2d(o[0], o[1]), cv::Point2d(a[0], a[1]));
  }
  std::vector<Correspondence> points;
  if (const json* p = r.optional(document, "points")) {
    if (!p->is_array()) r.fail("points", "an array of {\"pixel\": [u, v], \"floor\": [x, y]}", *p);
    for (std::size_t i = 0; i < p->size(); ++i) {
      const std::string field = "points[" + std::to_string(i) + "]";
      const json& item = (*p)[i];
      if (!item.is_object()) r.fail(field, "an object {\"pixel\": [u, v], \"floor\": [x, y]}", item);
      r.onlyFields(item, field + ".", {"pixel", "floor"});
      const auto px = r.numbers(r.required(item, "pixel", field + ".pixel"), field + ".pixel", 2);
      const auto fl = r.numbers(r.required(item, "floor", field + ".floor"), field + ".floor", 2);
      points.push_back({cv::Point2d(px[0], px[1]), cv::Point2d(fl[0], fl[1])});
    }
  }
  std::optional<FloorCalibration> calibration;
  try {
    calibration.emplace(homography, planeHeight, polar, camera);
  } catch (const CalibrationError& error) {
    throw CalibrationError(source + ": field 'homography': " + error.what());
  }
  calibration->setPoints(std::move(points));
  VisionConfig config(*calibration);
  if (const json* v = r.optional(document, "puck")) r.tracker(*v, "puck", config.puck, &config.puckSize, &config.correctPuckSide);
  if (const json* v = r.optional(document, "target")) r.tracker(*v, "target", config.target, nullptr);
  if (const json* v = r.optional(document, "not_moved_threshold_m")) {
    config.notMovedThreshold = r.positive(*v, "not_moved_threshold_m", false);
  }
  return config;
}

VisionConfig loadVisionConfig(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CalibrationError(path + ": cannot open the calibration file");
  std::stringstream text;
  text << in.rdbuf();
  // A calibration file is a few levels deep; refusing deeper nesting keeps a hostile file from exhausting the stack.
  constexpr int kMaxDepth = 16;
  const json::parser_callback_t limitDepth = [&](int depth, json::parse_event_t event, json&) {
    if (depth >= kMaxDepth && (event == json::parse_event_t::object_start || event == json::parse_event_t::array_start)) {
      throw CalibrationError(path + ": not a calibration file: nested deeper than " + std::to_string(kMaxDepth) +
                             " levels");
    }
    return true;
  };
  json document;
  try {
    document = json::parse(text.str(), limitDepth);
  } catch (const json::exception& error) {  // parse_error, or out_of_range for a number like 1e400
    // nlohmann's message carries the byte position; it may quote a long token: keep it short, on one line.
    std::string what = error.what();
    if (what.size() > 200) what = what.substr(0, 200) + "...";
    for (char& c : what) {
      if (c == '\n' || c == '\r') c = ' ';
    }
    throw CalibrationError(path + ": not JSON: " + what);
  }
  return parseVisionConfig(document, path);
}

json visionConfigToJson(const VisionConfig& config) {
  const FloorCalibration& c = config.calibration;
  json h = json::array();
  for (int i = 0; i < 3; ++i) h.push_back({c.homography()(i, 0), c.homography()(i, 1), c.homography()(i, 2)});
  json doc = {{"format", kCalibrationFormat},
              {"version", kCalibrationVersion},
              {"homography", h},
              {"plane_height_m", c.planeHeight()},
              {"polar",
               {{"origin_m", {c.polar().origin().x, c.polar().origin().y}},
                {"axis", {c.polar().axis().x, c.polar().axis().y}}}}};
  if (c.camera()) doc["camera_position_m"] = {c.camera()->x, c.camera()->y, c.camera()->z};
  if (!c.points().empty()) {
    json points = json::array();
    for (const Correspondence& p : c.points()) {
      points.push_back({{"pixel", {p.pixel.x, p.pixel.y}}, {"floor", {p.floor.x, p.floor.y}}});
    }
    doc["points"] = points;
    const ReprojectionError& e = c.error();
    doc["reprojection_error"] = {{"rms_m", e.rmsMetres}, {"max_m", e.maxMetres}, {"worst_point", e.worstPoint + 1},
                                 {"rms_px", e.rmsPixels}, {"max_px", e.maxPixels}};
  }
  json puck = trackerToJson(config.puck);
  puck["radius_m"] = config.puckSize.radius;
  puck["height_m"] = config.puckSize.height;
  puck["side_correction"] = config.correctPuckSide;
  doc["puck"] = puck;
  doc["target"] = trackerToJson(config.target);
  doc["not_moved_threshold_m"] = config.notMovedThreshold;
  return doc;
}

void saveVisionConfig(const VisionConfig& config, const std::string& path) {
  try {
    core::writeFileDurably(path, visionConfigToJson(config).dump(2) + '\n');
  } catch (const core::DurableWriteError& e) {
    throw CalibrationError(path + ": cannot write the calibration file: " + e.reason().message());
  }
}

}  // namespace infosearch::hardware
