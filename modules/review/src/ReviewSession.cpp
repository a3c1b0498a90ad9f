#include "flowlens/review/ReviewSession.h"

#include <cmath>
#include <fstream>

#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/PatientSlice.h"

namespace flowlens::review {
namespace {

constexpr const char* kFormat = "FlowLens review session";

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& why) {
  throw InputError(source + ": session key '" + key + "' " + why);
}

std::array<double, 3> vector3(const nlohmann::json& j, const char* key, const std::string& source) {
  const auto& v = j.at(key);
  if (!v.is_array() || v.size() != 3) fail(source, key, "needs 3 numbers");
  std::array<double, 3> out{};
  for (int a = 0; a < 3; ++a) {
    if (!v[a].is_number() || !std::isfinite(v[a].get<double>()))
      fail(source, key, "needs finite numbers");
    out[a] = v[a].get<double>();
  }
  return out;
}

nlohmann::json selectionJson(const ReviewSession& s) {
  nlohmann::json brush = nullptr;
  if (s.brush)
    brush = {{"frame", s.brush->frame},
             {"x_attribute", attributeName(s.brush->x)},
             {"y_attribute", attributeName(s.brush->y)},
             {"x_range", {s.brush->xLow, s.brush->xHigh}},
             {"y_range", {s.brush->yLow, s.brush->yHigh}}};
  return {{"vortex_track", s.selectedTrack}, {"brush", brush}};
}

void readSelection(const nlohmann::json& j, const std::string& source, ReviewSession& s) {
  if (!j.is_object() || !j.contains("vortex_track") || !j.at("vortex_track").is_number_integer() ||
      j.at("vortex_track").get<long long>() < 0 || j.at("vortex_track").get<long long>() > 1000000)
    fail(source, "selection.vortex_track", "must be a track number (0: none)");
  s.selectedTrack = j.at("vortex_track").get<int>();
  if (!j.contains("brush") || j.at("brush").is_null()) return;
  const auto& b = j.at("brush");
  try {
    BrushedBox box;
    box.frame = b.at("frame").get<std::size_t>();
    box.x = parseAttributeName(b.at("x_attribute").get<std::string>());
    box.y = parseAttributeName(b.at("y_attribute").get<std::string>());
    const auto xr = b.at("x_range").get<std::array<double, 2>>();
    const auto yr = b.at("y_range").get<std::array<double, 2>>();
    box.xLow = xr[0];
    box.xHigh = xr[1];
    box.yLow = yr[0];
    box.yHigh = yr[1];
    s.brush = box;
  } catch (const nlohmann::json::exception&) {
    fail(source, "selection.brush",
         "needs frame, x_attribute, y_attribute, x_range and y_range (two numbers each)");
  } catch (const InputError& e) {
    fail(source, "selection.brush", e.what());
  }
}

nlohmann::json planesJson(const std::vector<pipeline::MeasurementPlaneParameters>& planes) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& plane : planes) out.push_back(toJson(plane));
  return out;
}

void readPlanes(const nlohmann::json& j, const std::string& source, ReviewSession& s) {
  if (j.contains("measurement_plane") && !j.at("measurement_plane").is_null()) {  // version 1
    try {
      s.planes.push_back(pipeline::planeFromJson(j.at("measurement_plane"), 0));
    } catch (const InputError& e) {
      fail(source, "measurement_plane", e.what());
    }
    s.selectedPlane = 0;
  }
  if (j.contains("planes")) {
    if (!j.at("planes").is_array()) fail(source, "planes", "must be a list of planes");
    for (std::size_t i = 0; i < j.at("planes").size(); ++i) {
      try {
        s.planes.push_back(pipeline::planeFromJson(j.at("planes")[i], i));
      } catch (const InputError& e) {
        fail(source, "planes", e.what());
      }
    }
  }
  if (j.contains("selected_plane")) {
    const auto& selected = j.at("selected_plane");
    if (!selected.is_number_integer() || selected.get<long long>() < -1 ||
        selected.get<long long>() >= static_cast<long long>(s.planes.size()))
      fail(source, "selected_plane", "must be a plane's index (from 0) or -1");
    s.selectedPlane = selected.get<int>();
  }
  auto& carried = s.parameters.quantification.planes;
  s.planes.insert(s.planes.end(), carried.begin(), carried.end());
  carried.clear();
}

constexpr SliceOrientation kSliceOrientations[] = {
    SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal};

nlohmann::json sliceWindowsJson(const ReviewSession& s) {
  nlohmann::json windows = nlohmann::json::object();
  for (std::size_t i = 0; i < 3; ++i)
    windows[sliceOrientationName(kSliceOrientations[i])] =
        s.sliceWindows[i] ? nlohmann::json(*s.sliceWindows[i]) : nlohmann::json(nullptr);
  return windows;
}

// A window as a session holds it: [low, high] with low below high, or null (automatic).
std::optional<std::array<double, 2>> sliceWindowFromJson(const nlohmann::json& w,
                                                         const std::string& source,
                                                         const std::string& key) {
  if (w.is_null()) return std::nullopt;
  if (!w.is_array() || w.size() != 2 || !w[0].is_number() || !w[1].is_number() ||
      !std::isfinite(w[0].get<double>()) || !std::isfinite(w[1].get<double>()) ||
      !(w[1].get<double>() > w[0].get<double>()))
    fail(source, key, "must be [low, high] with low below high, or null");
  return std::array<double, 2>{w[0].get<double>(), w[1].get<double>()};
}

void readSliceWindows(const nlohmann::json& j, int version, const std::string& source,
                      ReviewSession& s) {
  if (version == 2 && j.contains("slice_window")) {  // one window for the three views
    const auto window = sliceWindowFromJson(j.at("slice_window"), source, "slice_window");
    s.sliceWindows.fill(window);
    s.linkedSliceWindows = true;
  }
  if (j.contains("slice_windows")) {
    const auto& w = j.at("slice_windows");
    if (!w.is_object()) fail(source, "slice_windows", "must be an object");
    for (const auto& [key, value] : w.items()) {
      std::size_t i = 0;
      while (i < 3 && sliceOrientationName(kSliceOrientations[i]) != key) ++i;
      if (i == 3) fail(source, "slice_windows." + key, "is not a slice view");
      s.sliceWindows[i] = sliceWindowFromJson(value, source, "slice_windows." + key);
    }
  }
  if (j.contains("linked_slice_windows")) {
    if (!j.at("linked_slice_windows").is_boolean())
      fail(source, "linked_slice_windows", "must be true or false");
    s.linkedSliceWindows = j.at("linked_slice_windows").get<bool>();
  }
}

}  // namespace

nlohmann::json toJson(const ReviewSession& s) {
  const auto& c = s.cursorLps;
  return {{"format", kFormat},
          {"version", ReviewSession::kVersion},
          {"input", s.input},
          {"parameters", toJson(s.parameters)},
          {"frame", s.frame},
          {"cursor_lps_mm", {c[0], c[1], c[2]}},
          {"slice_quantity", s.sliceQuantity},
          {"slice_overlay", s.sliceOverlay},
          {"slice_windows", sliceWindowsJson(s)},
          {"linked_slice_windows", s.linkedSliceWindows},
          {"planes", planesJson(s.planes)},
          {"selected_plane", s.selectedPlane},
          {"selection", selectionJson(s)},
          {"cutaways", toJson(s.cutaways)},
          {"camera",
           {{"target_lps_mm", s.cameraTargetLps},
            {"eye_direction_lps", s.cameraEyeDirection},
            {"up_lps", s.cameraUp},
            {"distance_mm", s.cameraDistanceMm}}},
          {"window_layout", s.windowLayout}};
}

ReviewSession sessionFromJson(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) throw InputError(source + ": a session must be a JSON object");
  if (j.value("format", std::string()) != kFormat)
    fail(source, "format", std::string("must be \"") + kFormat + "\"");
  const int version = j.value("version", 0);
  if (version < 1 || version > ReviewSession::kVersion)
    fail(source, "version", "must be 1 to " + std::to_string(ReviewSession::kVersion));
  for (const char* key : {"input", "parameters", "frame", "cursor_lps_mm", "slice_quantity",
                          "camera", "window_layout"})
    if (!j.contains(key)) fail(source, key, "is missing");
  // The keys of older versions that this one holds otherwise.
  const std::string oldKey = version == 1   ? "measurement_plane"
                             : version == 2 ? "slice_window"
                                            : "";
  for (const auto& [key, value] : j.items())
    if (key != "format" && key != "version" && key != oldKey &&
        !toJson(ReviewSession{}).contains(key))
      fail(source, key, "is not a session key");
  ReviewSession s;
  if (!j.at("input").is_string()) fail(source, "input", "must be text");
  s.input = j.at("input").get<std::string>();
  s.parameters = pipeline::parametersFromJson(j.at("parameters"), source + " (parameters)");
  if (!j.at("frame").is_number_integer() || j.at("frame").get<long long>() < 0 ||
      j.at("frame").get<long long>() > 100000)
    fail(source, "frame", "must be a frame number");
  s.frame = j.at("frame").get<int>();
  const auto c = vector3(j, "cursor_lps_mm", source);
  s.cursorLps = Eigen::Vector3d(c[0], c[1], c[2]);
  if (!j.at("slice_quantity").is_string()) fail(source, "slice_quantity", "must be text");
  s.sliceQuantity = j.at("slice_quantity").get<std::string>();
  if (j.contains("slice_overlay")) {  // absent from sessions before it was saved
    if (!j.at("slice_overlay").is_string()) fail(source, "slice_overlay", "must be text");
    s.sliceOverlay = j.at("slice_overlay").get<std::string>();
  }
  readSliceWindows(j, version, source, s);
  if (j.contains("selection")) readSelection(j.at("selection"), source, s);
  readPlanes(j, source, s);
  if (j.contains("cutaways")) {
    try {
      s.cutaways = sessionCutawaysFromJson(j.at("cutaways"));
    } catch (const InputError& e) {
      fail(source, "cutaways", e.what());
    }
  }
  const auto& camera = j.at("camera");
  if (!camera.is_object()) fail(source, "camera", "must be an object");
  for (const char* key : {"target_lps_mm", "eye_direction_lps", "up_lps", "distance_mm"})
    if (!camera.contains(key)) fail(source, std::string("camera.") + key, "is missing");
  s.cameraTargetLps = vector3(camera, "target_lps_mm", source);
  s.cameraEyeDirection = vector3(camera, "eye_direction_lps", source);
  s.cameraUp = vector3(camera, "up_lps", source);
  const auto& distance = camera.at("distance_mm");
  if (!distance.is_number() || !(distance.get<double>() > 0.0) ||
      !std::isfinite(distance.get<double>()))
    fail(source, "camera.distance_mm", "must be a positive number");
  s.cameraDistanceMm = distance.get<double>();
  if (!j.at("window_layout").is_string()) fail(source, "window_layout", "must be text");
  s.windowLayout = j.at("window_layout").get<std::string>();
  return s;
}

std::filesystem::path sessionFileName(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  const std::string extension = kSessionExtension;
  if (name.size() > extension.size() &&
      name.compare(name.size() - extension.size(), extension.size(), extension) == 0)
    return file;
  std::filesystem::path named = file;
  const std::string stem = file.extension() == ".json" ? file.stem().string() : name;
  named.replace_filename(stem + extension);
  return named;
}

void writeSession(const ReviewSession& session, const std::filesystem::path& file) {
  writeTextFileAtomically(file, toJson(session).dump(2) + "\n");
}

ReviewSession readSession(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError("session " + file.string() + " is not a readable file");
  std::ifstream in(file);
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) throw InputError("session " + file.string() + " is not valid JSON");
  return sessionFromJson(j, file.string());
}

render::Camera sessionCamera(const ReviewSession& s) {
  render::Camera camera;
  camera.targetLps = glm::vec3(s.cameraTargetLps[0], s.cameraTargetLps[1], s.cameraTargetLps[2]);
  camera.eyeDirection =
      glm::vec3(s.cameraEyeDirection[0], s.cameraEyeDirection[1], s.cameraEyeDirection[2]);
  camera.up = glm::vec3(s.cameraUp[0], s.cameraUp[1], s.cameraUp[2]);
  camera.distanceMm = static_cast<float>(s.cameraDistanceMm);
  return camera;
}

void keepCamera(ReviewSession& s, const render::Camera& c) {
  s.cameraTargetLps = {c.targetLps.x, c.targetLps.y, c.targetLps.z};
  s.cameraEyeDirection = {c.eyeDirection.x, c.eyeDirection.y, c.eyeDirection.z};
  s.cameraUp = {c.up.x, c.up.y, c.up.z};
  s.cameraDistanceMm = c.distanceMm;
}

Eigen::Vector3d startingCursorLps(const VolumeGeometry& grid) {
  return grid.lpsFromIjk(0.5 *
                         Eigen::Vector3d(grid.size[0] - 1, grid.size[1] - 1, grid.size[2] - 1));
}

void forgetSelection(ReviewSession& session) {
  session.selectedTrack = 0;
  session.brush.reset();
}

}  // namespace flowlens::review
