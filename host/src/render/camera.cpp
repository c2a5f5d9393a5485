#include "render/camera.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/vec2.hpp>
#include <nlohmann/json.hpp>

namespace morphomap::render {

glm::mat4 Camera::view() const {
  return glm::lookAt(eye, target, up);
}

glm::mat4 Camera::projection(float aspect) const {
  return glm::perspective(glm::radians(fov_y_degrees), aspect, near_plane, far_plane);
}

glm::vec2 Camera::project(const glm::vec3& p, int w, int h) const {
  const glm::vec4 clip =
      projection(static_cast<float>(w) / static_cast<float>(h)) * view() * glm::vec4(p, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return {(ndc.x * 0.5f + 0.5f) * static_cast<float>(w),
          (0.5f - ndc.y * 0.5f) * static_cast<float>(h)};
}

Camera with_clip_planes(Camera camera, const Bounds& bounds) {
  if (camera.near_plane > 0.0f && camera.far_plane > camera.near_plane) return camera;
  const float radius = std::max(0.5f * glm::length(bounds.extent()), 1e-4f);
  const float distance = glm::length(bounds.center() - camera.eye);
  camera.far_plane = distance + radius * 1.5f;
  // As far forward as the box allows, so the depth buffer keeps its precision.
  camera.near_plane = std::max(distance - radius * 1.5f, camera.far_plane * 1e-4f);
  return camera;
}

Camera auto_camera(const Bounds& bounds, float aspect) {
  if (bounds.empty) throw CameraError("cannot frame an empty scene (no faces in any frame)");
  const glm::vec3 ext = bounds.extent();
  int thin = 2;
  if (ext.x < ext[thin]) thin = 0;
  if (ext.y < ext[thin]) thin = 1;
  glm::vec3 normal(0.0f), up(0.0f, 1.0f, 0.0f);
  normal[thin] = 1.0f;
  if (thin == 1) up = {0.0f, 0.0f, 1.0f};
  const glm::vec3 side = glm::cross(up, normal);
  const float yaw = glm::radians(20.0f), pitch = glm::radians(15.0f);
  const glm::vec3 dir = glm::normalize(
      std::cos(pitch) * (std::cos(yaw) * normal + std::sin(yaw) * side) + std::sin(pitch) * up);
  // In the camera frame (right, true up, dir) each corner needs distance >= depth + |offset| / tan.
  const glm::vec3 right = glm::normalize(glm::cross(up, dir));
  const glm::vec3 cam_up = glm::cross(dir, right);
  Camera camera;
  camera.up = cam_up;
  camera.target = bounds.center();
  const float tan_y = std::tan(glm::radians(camera.fov_y_degrees) * 0.5f) / 1.06f;
  const float tan_x = tan_y * aspect;
  std::array<glm::vec3, 8> corners;
  for (int k = 0; k < 8; ++k)
    corners[static_cast<std::size_t>(k)] = {(k & 1) ? bounds.max.x : bounds.min.x,
                                            (k & 2) ? bounds.max.y : bounds.min.y,
                                            (k & 4) ? bounds.max.z : bounds.min.z};
  // Fit the distance, then slide the camera sideways so the projected box is centred (its near
  // corners project larger than its far ones), and fit again; two rounds settle it.
  float distance = 1e-3f;
  for (int round = 0; round < 3; ++round) {
    distance = 1e-3f;
    for (const auto& p : corners) {
      const glm::vec3 q = p - camera.target;
      const float depth = glm::dot(q, dir);  // towards the camera
      distance = std::max({distance, depth + std::abs(glm::dot(q, right)) / tan_x,
                           depth + std::abs(glm::dot(q, cam_up)) / tan_y});
    }
    if (round == 2) break;
    glm::vec2 lo(1e30f), hi(-1e30f);
    for (const auto& p : corners) {
      const glm::vec3 q = p - camera.target;
      const float ahead = distance - glm::dot(q, dir);
      const glm::vec2 s(glm::dot(q, right) / ahead, glm::dot(q, cam_up) / ahead);
      lo = glm::min(lo, s);
      hi = glm::max(hi, s);
    }
    const glm::vec2 mid = (lo + hi) * 0.5f * distance;  // the offset at the target's depth
    camera.target += right * mid.x + cam_up * mid.y;
  }
  camera.eye = camera.target + dir * distance;
  return with_clip_planes(camera, bounds);
}

namespace {

glm::vec3 read_vec3(const nlohmann::json& j, const char* key, const std::filesystem::path& file) {
  const auto& v = j.at(key);
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
    throw CameraError(file.string() + ": \"" + key + "\" must be an array of three numbers");
  return {v[0].get<float>(), v[1].get<float>(), v[2].get<float>()};
}

}  // namespace

Camera load_camera(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw CameraError(file.string() + ": cannot open the camera file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw CameraError(file.string() + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw CameraError(file.string() + ": expected a JSON object");
  for (const auto* key : {"eye", "target"})
    if (!j.contains(key)) throw CameraError(file.string() + ": missing \"" + key + "\"");
  Camera c;
  c.eye = read_vec3(j, "eye", file);
  c.target = read_vec3(j, "target", file);
  if (j.contains("up")) c.up = read_vec3(j, "up", file);
  const auto number = [&](const char* key, float fallback) {
    if (!j.contains(key)) return fallback;
    if (!j[key].is_number())
      throw CameraError(file.string() + ": \"" + key + "\" must be a number");
    return j[key].get<float>();
  };
  c.fov_y_degrees = number("fov_y_degrees", c.fov_y_degrees);
  c.near_plane = number("near", 0.0f);
  c.far_plane = number("far", 0.0f);
  if (!(c.fov_y_degrees > 0.0f && c.fov_y_degrees < 180.0f))
    throw CameraError(file.string() + ": \"fov_y_degrees\" must be in (0, 180)");
  if (glm::length(c.eye - c.target) <= 0.0f)
    throw CameraError(file.string() + ": \"eye\" and \"target\" are the same point");
  if (glm::length(glm::cross(c.up, c.target - c.eye)) <= 0.0f)
    throw CameraError(file.string() + ": \"up\" is parallel to the view direction (or zero)");
  return c;
}

void save_camera(const std::filesystem::path& file, const Camera& camera) {
  const auto arr = [](const glm::vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
  nlohmann::ordered_json j;
  j["eye"] = arr(camera.eye);
  j["target"] = arr(camera.target);
  j["up"] = arr(camera.up);
  j["fov_y_degrees"] = camera.fov_y_degrees;
  j["near"] = camera.near_plane;
  j["far"] = camera.far_plane;
  std::ofstream out(file);
  if (!out) throw CameraError("cannot write the camera file " + file.string());
  out << j.dump(2) << "\n";
}

}  // namespace morphomap::render
