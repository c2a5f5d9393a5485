// Scene JSON -> MassInteractionScene; every refusal names the JSON pointer of the value at fault.
#include "morphomap/motion/scene_json.hpp"

#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "morphomap/io/json_depth.hpp"
#include "morphomap/motion/scene_builders.hpp"

namespace morphomap {

namespace {

using nlohmann::json;

constexpr const char* kBuilders =
    "\"cloth\", \"lattice\", \"thick_plate\", \"deformable_box\" or \"two_tetrahedra\"";

// A JSON pointer one key below `at`, escaped as RFC 6901 says (nlohmann's json_pointer does it).
std::string below(const std::string& at, const std::string& key) {
  return (json::json_pointer(at) / key).to_string();
}

// The scene's own numbering ("/links/12/damping") back to the document's: the builders' masses
// and links come first in the scene but are not listed in the document.
std::string json_pointer(const std::string& scene_pointer, std::size_t built_masses,
                         std::size_t built_links) {
  for (const auto& [list, built] :
       {std::pair<std::string, std::size_t>{"/masses/", built_masses}, {"/links/", built_links}}) {
    if (scene_pointer.rfind(list, 0) != 0) continue;
    const auto end = scene_pointer.find('/', list.size());
    const auto index = std::stoul(scene_pointer.substr(list.size(), end - list.size()));
    if (index < built) return "/builders";
    return list + std::to_string(index - built) +
           (end == std::string::npos ? "" : scene_pointer.substr(end));
  }
  return scene_pointer;
}

class SceneReader {
 public:
  explicit SceneReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const {
    throw SceneError(source_ + ": " + (pointer.empty() ? "/" : pointer) + ": " + what, pointer);
  }

  void object(const json& j, const std::string& at, std::initializer_list<const char*> keys) const {
    if (!j.is_object()) fail(at, "expected an object");
    for (const auto& [key, value] : j.items()) {
      bool known = false;
      for (const char* k : keys) known = known || key == k;
      if (known) continue;
      std::string list;
      for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
      fail(below(at, key), "unknown key; expected one of " + list);
    }
  }

  double number(const json& j, const std::string& at, const char* key, double fallback,
                double min = -std::numeric_limits<double>::infinity()) const {
    if (!j.contains(key)) return fallback;
    const auto& v = j[key];
    const std::string p = at + "/" + key;
    if (!v.is_number()) fail(p, "expected a number");
    const double d = v.get<double>();
    if (!(d >= min)) fail(p, "expected a number >= " + std::to_string(min));
    return d;
  }

  std::uint32_t count(const json& j, const std::string& at, const char* key, std::uint32_t fallback,
                      std::uint32_t min = 0) const {
    if (!j.contains(key)) return fallback;
    return count_value(j[key], at + "/" + key, min);
  }

  std::uint32_t count_value(const json& v, const std::string& p, std::uint32_t min = 0) const {
    if (!v.is_number_integer() || v.get<std::int64_t>() < min ||
        v.get<std::int64_t>() > std::numeric_limits<std::int32_t>::max())
      fail(p, "expected an integer >= " + std::to_string(min));
    return static_cast<std::uint32_t>(v.get<std::int64_t>());
  }

  bool boolean(const json& j, const std::string& at, const char* key, bool fallback) const {
    if (!j.contains(key)) return fallback;
    if (!j[key].is_boolean()) fail(at + "/" + key, "expected true or false");
    return j[key].get<bool>();
  }

  std::string text(const json& j, const std::string& at, const char* key,
                   const std::string& fallback) const {
    if (!j.contains(key)) return fallback;
    if (!j[key].is_string()) fail(at + "/" + key, "expected a string");
    return j[key].get<std::string>();
  }

  glm::dvec3 vec3(const json& j, const std::string& at, const char* key,
                  const glm::dvec3& fallback) const {
    if (!j.contains(key)) return fallback;
    const auto& v = j[key];
    const std::string p = at + "/" + key;
    if (!v.is_array() || v.size() != 3) fail(p, "expected [x, y, z]");
    glm::dvec3 out;
    for (int c = 0; c < 3; ++c) {
      if (!v[static_cast<std::size_t>(c)].is_number())
        fail(p + "/" + std::to_string(c), "expected a number");
      out[c] = v[static_cast<std::size_t>(c)].get<double>();
    }
    return out;
  }

  void size3(const json& j, const std::string& at, std::uint32_t& nx, std::uint32_t& ny,
             std::uint32_t& nz, std::uint32_t min) const {
    if (!j.contains("size")) return;
    const auto& s = j["size"];
    if (!s.is_array() || s.size() != 3) fail(at + "/size", "expected [nx, ny, nz]");
    nx = count_value(s[0], at + "/size/0", min);
    ny = count_value(s[1], at + "/size/1", min);
    nz = count_value(s[2], at + "/size/2", min);
  }

  std::uint8_t borders(const json& j, const std::string& at) const {
    if (!j.is_array()) fail(at, "expected an array of borders (\"left\", ...)");
    std::uint8_t bits = 0;
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string name = j[i].is_string() ? j[i].get<std::string>() : "";
      if (name == "left")
        bits |= kBorderLeft;
      else if (name == "right")
        bits |= kBorderRight;
      else if (name == "bottom")
        bits |= kBorderBottom;
      else if (name == "top")
        bits |= kBorderTop;
      else
        fail(at + "/" + std::to_string(i), "expected \"left\", \"right\", \"bottom\" or \"top\"");
    }
    return bits;
  }

  LinkMaterial material(const json& j, const std::string& at, const char* key,
                        LinkMaterial fallback) const {
    if (!j.contains(key)) return fallback;
    const auto& m = j[key];
    const std::string p = at + "/" + key;
    object(m, p, {"stiffness", "damping", "break_elongation"});
    fallback.stiffness = number(m, p, "stiffness", fallback.stiffness, 0.0);
    fallback.damping = number(m, p, "damping", fallback.damping, 0.0);
    fallback.break_elongation = number(m, p, "break_elongation", fallback.break_elongation, 0.0);
    return fallback;
  }

  void builder(MassInteractionScene& scene, const json& j, const std::string& at) const {
    if (!j.is_object() || !j.contains("type") || !j["type"].is_string())
      fail(at + "/type", std::string("expected the builder type: ") + kBuilders);
    const auto type = j["type"].get<std::string>();
    try {
      if (type == "cloth")
        cloth(scene, j, at);
      else if (type == "lattice")
        lattice(scene, j, at);
      else if (type == "thick_plate")
        thick_plate(scene, j, at);
      else if (type == "deformable_box")
        deformable_box(scene, j, at);
      else if (type == "two_tetrahedra")
        two_tetrahedra(scene, j, at);
      else
        fail(at + "/type", "unknown builder \"" + type + "\"; expected " + kBuilders);
    } catch (const std::invalid_argument& e) {
      fail(at, e.what());
    }
  }

  void cloth(MassInteractionScene& scene, const json& j, const std::string& at) const {
    object(j, at,
           {"type", "columns", "rows", "spacing", "origin", "mass", "stiffness", "shear_stiffness",
            "damping", "break_elongation", "placement", "pin", "pull", "pull_velocity", "frailty",
            "name"});
    ClothGridOptions o;
    o.columns = count(j, at, "columns", o.columns, 2);
    o.rows = count(j, at, "rows", o.rows, 2);
    o.spacing = number(j, at, "spacing", o.spacing, 0.0);
    o.origin = vec3(j, at, "origin", o.origin);
    o.mass = number(j, at, "mass", o.mass, 0.0);
    o.stiffness = number(j, at, "stiffness", o.stiffness, 0.0);
    o.shear_stiffness = number(j, at, "shear_stiffness", o.shear_stiffness, 0.0);
    o.damping = number(j, at, "damping", o.damping, 0.0);
    o.break_elongation = number(j, at, "break_elongation", o.break_elongation, 0.0);
    const auto placement = text(j, at, "placement", "quad_centres");
    if (placement == "quad_centres")
      o.placement = ClothPlacement::quad_centres;
    else if (placement == "vertices")
      o.placement = ClothPlacement::vertices;
    else
      fail(at + "/placement", "expected \"quad_centres\" or \"vertices\"");
    cloth_pins(o, j, at);
    if (j.contains("pull")) o.pulled_borders = borders(j["pull"], at + "/pull");
    o.pull_velocity = vec3(j, at, "pull_velocity", o.pull_velocity);
    cloth_frailty(o, j, at);
    o.name = text(j, at, "name", o.name);
    add_cloth_grid(scene, o);
  }

  void cloth_pins(ClothGridOptions& o, const json& j, const std::string& at) const {
    if (j.contains("pin") && j["pin"].is_array()) {
      o.pin = ClothPin::none;
      o.pinned_borders = borders(j["pin"], at + "/pin");
    } else {
      const auto pin = text(j, at, "pin", "top_row");
      if (pin == "none")
        o.pin = ClothPin::none;
      else if (pin == "top_row")
        o.pin = ClothPin::top_row;
      else if (pin == "top_corners")
        o.pin = ClothPin::top_corners;
      else
        fail(at + "/pin", "expected \"top_row\", \"top_corners\", \"none\" or an array of borders");
    }
  }

  void cloth_frailty(ClothGridOptions& o, const json& j, const std::string& at) const {
    if (j.contains("frailty")) {
      const auto& f = j["frailty"];
      const std::string fa = at + "/frailty";
      object(f, fa, {"axis", "at", "width", "break_elongation", "stiffness_scale"});
      o.frailty.enabled = true;
      const auto axis = text(f, fa, "axis", "x");
      if (axis != "x" && axis != "y") fail(fa + "/axis", "expected \"x\" or \"y\"");
      o.frailty.axis = axis == "x" ? 0 : 1;
      o.frailty.at = number(f, fa, "at", o.frailty.at);
      if (o.frailty.at < 0.0 || o.frailty.at > 1.0)
        fail(fa + "/at", "expected a fraction of the cloth in [0, 1]");
      o.frailty.width = number(f, fa, "width", o.frailty.width, 0.0);
      o.frailty.break_elongation =
          number(f, fa, "break_elongation", o.frailty.break_elongation, 0.0);
      if (!(o.frailty.break_elongation > 0.0))
        fail(fa + "/break_elongation", "expected a positive break elongation");
      o.frailty.stiffness_scale = number(f, fa, "stiffness_scale", o.frailty.stiffness_scale, 0.0);
    }
  }

  void lattice(MassInteractionScene& scene, const json& j, const std::string& at) const {
    object(j, at,
           {"type", "size", "spacing", "origin", "mass", "stiffness", "damping", "diagonals",
            "break_elongation", "name"});
    LatticeOptions o;
    size3(j, at, o.nx, o.ny, o.nz, 1);
    o.spacing = number(j, at, "spacing", o.spacing, 0.0);
    o.origin = vec3(j, at, "origin", o.origin);
    o.mass = number(j, at, "mass", o.mass, 0.0);
    o.stiffness = number(j, at, "stiffness", o.stiffness, 0.0);
    o.damping = number(j, at, "damping", o.damping, 0.0);
    o.diagonals = boolean(j, at, "diagonals", o.diagonals);
    o.break_elongation = number(j, at, "break_elongation", o.break_elongation, 0.0);
    o.name = text(j, at, "name", o.name);
    add_lattice(scene, o);
  }

  void thick_plate(MassInteractionScene& scene, const json& j, const std::string& at) const {
    object(j, at,
           {"type", "size", "spacing", "origin", "mass", "soft", "hard", "hard_region", "diagonals",
            "pin", "velocity", "flaws", "name"});
    ThickPlateOptions o;
    size3(j, at, o.nx, o.ny, o.nz, 1);
    o.spacing = number(j, at, "spacing", o.spacing, 0.0);
    o.origin = vec3(j, at, "origin", o.origin);
    o.mass = number(j, at, "mass", o.mass, 0.0);
    o.soft = material(j, at, "soft", o.soft);
    o.hard = material(j, at, "hard", o.hard);
    plate_hard_region(o, j, at);
    o.diagonals = boolean(j, at, "diagonals", o.diagonals);
    plate_pins(o, j, at);
    o.velocity = vec3(j, at, "velocity", o.velocity);
    o.name = text(j, at, "name", o.name);
    const auto first_link = static_cast<std::uint32_t>(scene.links.size());
    add_thick_plate(scene, o);
    flaws(scene, j, at, first_link);
  }

  /// "flaws": {"spread": s, "seed": n} on the links the builder just added (see
  /// scatter_break_elongations).
  void flaws(MassInteractionScene& scene, const json& j, const std::string& at,
             std::uint32_t first_link) const {
    if (!j.contains("flaws")) return;
    const auto& f = j["flaws"];
    const std::string fa = at + "/flaws";
    object(f, fa, {"spread", "seed"});
    const double spread = number(f, fa, "spread", 0.0, 0.0);
    if (!(spread < 1.0)) fail(fa + "/spread", "expected a spread in [0, 1)");
    const std::uint64_t seed = f.contains("seed") ? count_value(f["seed"], fa + "/seed") : 0;
    scatter_break_elongations(scene, first_link,
                              static_cast<std::uint32_t>(scene.links.size()) - first_link, spread,
                              seed);
  }

  void plate_hard_region(ThickPlateOptions& o, const json& j, const std::string& at) const {
    if (j.contains("hard_region")) {
      const auto& r = j["hard_region"];
      const std::string ra = at + "/hard_region";
      if (!r.is_array() || r.size() != 2 || !r[0].is_array() || r[0].size() != 3 ||
          !r[1].is_array() || r[1].size() != 3)
        fail(ra, "expected [[i0, j0, k0], [i1, j1, k1]], a half-open box of mass indices");
      for (std::size_t a = 0; a < 3; ++a) {
        o.hard_begin[a] = count_value(r[0][a], ra + "/0/" + std::to_string(a));
        o.hard_end[a] = count_value(r[1][a], ra + "/1/" + std::to_string(a));
      }
    }
  }

  void plate_pins(ThickPlateOptions& o, const json& j, const std::string& at) const {
    if (j.contains("pin")) {
      const auto& f = j["pin"];
      if (!f.is_array()) fail(at + "/pin", "expected an array of faces (\"x-\", ..., \"z+\")");
      for (std::size_t i = 0; i < f.size(); ++i) {
        static const char* faces[] = {"x-", "x+", "y-", "y+", "z-", "z+"};
        int bit = -1;
        for (int b = 0; b < 6; ++b)
          if (f[i].is_string() && f[i].get<std::string>() == faces[b]) bit = b;
        if (bit < 0)
          fail(at + "/pin/" + std::to_string(i),
               "expected \"x-\", \"x+\", \"y-\", \"y+\", \"z-\" or \"z+\"");
        o.pinned_faces |= static_cast<std::uint8_t>(1u << bit);
      }
    }
  }

  void deformable_box(MassInteractionScene& scene, const json& j, const std::string& at) const {
    object(j, at,
           {"type", "size", "spacing", "origin", "mass", "stiffness", "damping", "break_elongation",
            "diagonals", "fix_bottom", "press_velocity", "velocity", "name"});
    DeformableBoxOptions o;
    size3(j, at, o.nx, o.ny, o.nz, 2);
    o.spacing = number(j, at, "spacing", o.spacing, 0.0);
    o.origin = vec3(j, at, "origin", o.origin);
    o.mass = number(j, at, "mass", o.mass, 0.0);
    o.material.stiffness = number(j, at, "stiffness", o.material.stiffness, 0.0);
    o.material.damping = number(j, at, "damping", o.material.damping, 0.0);
    o.material.break_elongation =
        number(j, at, "break_elongation", o.material.break_elongation, 0.0);
    o.diagonals = boolean(j, at, "diagonals", o.diagonals);
    o.fix_bottom = boolean(j, at, "fix_bottom", o.fix_bottom);
    o.press_velocity = vec3(j, at, "press_velocity", o.press_velocity);
    o.velocity = vec3(j, at, "velocity", o.velocity);
    o.name = text(j, at, "name", o.name);
    add_deformable_box(scene, o);
  }

  void two_tetrahedra(MassInteractionScene& scene, const json& j, const std::string& at) const {
    object(j, at,
           {"type", "center", "edge", "gap", "mass", "stiffness", "damping", "cohesive_stiffness",
            "cohesive_damping", "break_elongation", "speed", "name"});
    TwoTetrahedraOptions o;
    o.center = vec3(j, at, "center", o.center);
    o.edge = number(j, at, "edge", o.edge, 0.0);
    o.gap = number(j, at, "gap", o.gap, 0.0);
    o.mass = number(j, at, "mass", o.mass, 0.0);
    o.stiffness = number(j, at, "stiffness", o.stiffness, 0.0);
    o.damping = number(j, at, "damping", o.damping, 0.0);
    o.cohesive_stiffness = number(j, at, "cohesive_stiffness", o.cohesive_stiffness, 0.0);
    o.cohesive_damping = number(j, at, "cohesive_damping", o.cohesive_damping, 0.0);
    o.break_elongation = number(j, at, "break_elongation", o.break_elongation, 0.0);
    o.speed = number(j, at, "speed", o.speed);
    o.name = text(j, at, "name", o.name);
    add_two_tetrahedra(scene, o);
  }

  void mass(MassInteractionScene& scene, const json& j, const std::string& at) const {
    object(j, at, {"position", "mass", "velocity", "fixed", "driven"});
    if (!j.contains("position")) fail(at + "/position", "a mass needs a position [x, y, z]");
    const bool fixed = boolean(j, at, "fixed", false), driven = boolean(j, at, "driven", false);
    if (fixed && driven) fail(at + "/driven", "a mass is fixed or driven, not both");
    const auto m = scene.add_mass(vec3(j, at, "position", {}), number(j, at, "mass", 1.0), fixed,
                                  vec3(j, at, "velocity", glm::dvec3(0.0)));
    if (driven) scene.fixed[m] = kMassDriven;
  }

  void link(MassInteractionScene& scene, const json& j, const std::string& at) const {
    object(j, at,
           {"type", "masses", "stiffness", "damping", "rest_length", "break_elongation", "curve"});
    LinkSpec spec;
    const auto type = text(j, at, "type", "");
    if (type == "spring")
      spec.type = LinkType::spring;
    else if (type == "damper")
      spec.type = LinkType::damper;
    else if (type == "spring_damper")
      spec.type = LinkType::spring_damper;
    else if (type == "nonlinear")
      spec.type = LinkType::nonlinear;
    else if (type == "cohesive")
      spec.type = LinkType::cohesive;
    else if (type == "contact")
      spec.type = LinkType::contact;
    else
      fail(at + "/type",
           "expected \"spring\", \"damper\", \"spring_damper\", \"nonlinear\", "
           "\"cohesive\" or \"contact\"");
    if (!j.contains("masses") || !j["masses"].is_array() || j["masses"].size() != 2)
      fail(at + "/masses", "expected the two masses [a, b] the link joins");
    spec.a = count_value(j["masses"][0], at + "/masses/0");
    spec.b = count_value(j["masses"][1], at + "/masses/1");
    spec.stiffness = number(j, at, "stiffness", spec.stiffness);
    spec.damping = number(j, at, "damping", spec.damping);
    spec.rest_length = number(j, at, "rest_length", spec.rest_length);
    spec.break_elongation = number(j, at, "break_elongation", spec.break_elongation);
    if (j.contains("curve")) {
      const auto& c = j["curve"];
      if (!c.is_array()) fail(at + "/curve", "expected [[elongation, force], ...]");
      for (std::size_t i = 0; i < c.size(); ++i) {
        const std::string p = at + "/curve/" + std::to_string(i);
        if (!c[i].is_array() || c[i].size() != 2 || !c[i][0].is_number() || !c[i][1].is_number())
          fail(p, "expected [elongation, force]");
        spec.curve.push_back({c[i][0].get<double>(), c[i][1].get<double>()});
      }
    }
    scene.add_link(std::move(spec));
  }

  MassInteractionScene read(const json& doc) const {
    object(doc, "",
           {"morphomap_scene", "frames", "frame_rate", "substeps", "gravity", "builders", "masses",
            "links", "groups"});
    if (doc.contains("morphomap_scene") && count(doc, "", "morphomap_scene", 1) != 1)
      fail("/morphomap_scene", "this version reads scene format 1");
    MassInteractionScene scene;
    scene.frames = count(doc, "", "frames", scene.frames, 1);
    scene.frame_rate = number(doc, "", "frame_rate", scene.frame_rate, 0.0);
    scene.substeps = count(doc, "", "substeps", scene.substeps, 1);
    scene.gravity = vec3(doc, "", "gravity", scene.gravity);
    std::size_t built_masses = 0, built_links = 0;  // what the builders made, numbered first
    for (const char* list : {"builders", "masses", "links"}) {
      if (list[0] == 'm') {
        built_masses = scene.mass_count();
        built_links = scene.links.size();
      }
      if (!doc.contains(list)) continue;
      const auto& items = doc[list];
      const std::string at = std::string("/") + list;
      if (!items.is_array()) fail(at, "expected an array");
      for (std::size_t i = 0; i < items.size(); ++i) {
        const std::string p = at + "/" + std::to_string(i);
        if (list[0] == 'b')
          builder(scene, items[i], p);
        else if (list[0] == 'm')
          mass(scene, items[i], p);
        else
          link(scene, items[i], p);
      }
    }
    if (doc.contains("groups")) {
      const auto& groups = doc["groups"];
      if (!groups.is_object()) fail("/groups", "expected {\"name\": [mass, ...], ...}");
      for (const auto& [name, members] : groups.items()) {
        const std::string p = below("/groups", name);
        if (!members.is_array()) fail(p, "expected an array of masses");
        PointGroup g{name, {}};
        for (std::size_t i = 0; i < members.size(); ++i)
          g.points.push_back(count_value(members[i], p + "/" + std::to_string(i)));
        scene.groups.push_back(std::move(g));
      }
    }
    if (scene.mass_count() == 0)
      fail("", "the scene has no masses (add \"builders\" or \"masses\")");
    try {
      scene.validate();
    } catch (const std::invalid_argument& e) {
      // "scene: <pointer>: what" -> the same pointer, with the file in front.
      std::string message = e.what();
      const std::string prefix = "scene: ";
      if (message.rfind(prefix, 0) == 0) message = message.substr(prefix.size());
      const auto colon = message.find(": ");
      const std::string pointer = message.substr(0, colon);
      const std::string what = colon == std::string::npos ? message : message.substr(colon + 2);
      fail(json_pointer(pointer, built_masses, built_links), what);
    }
    return scene;
  }

 private:
  std::string source_;
};

}  // namespace

MassInteractionScene parse_scene(std::string_view text, const std::string& source) {
  if (const auto at = json_too_deep_at(text); at != std::string_view::npos)
    throw SceneError(source + ": byte " + std::to_string(at) + ": nested deeper than " +
                         std::to_string(kMaxJsonDepth) + " levels, more than any scene",
                     "");
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    throw SceneError(source + ": not valid JSON: byte " + std::to_string(e.byte) + ": " + e.what(),
                     "");
  } catch (const json::out_of_range& e) {  // a number it cannot hold, such as 2e308
    throw SceneError(source + ": not valid JSON: " + e.what(), "");
  }
  return SceneReader(source).read(doc);
}

MassInteractionScene load_scene(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SceneError(file.string() + ": cannot open the scene file", "");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), file.string());
}

std::string simulation_sidecar(const MassInteractionScene& scene, const SimulationResult& result,
                               const std::string& cache_name) {
  nlohmann::ordered_json j;
  j["morphomap_simulation"] = 1;
  j["cache"] = cache_name;
  j["masses"] = scene.mass_count();
  j["links"] = scene.links.size();
  j["frames"] = result.motion.frames();
  j["frame_rate"] = scene.frame_rate;
  j["substeps"] = scene.substeps;
  j["time_step"] = 1.0 / (scene.frame_rate * scene.substeps);
  j["steps"] = result.steps;
  auto& groups = j["groups"] = nlohmann::ordered_json::object();
  for (const auto& g : scene.groups) groups[g.name] = g.points;
  auto& layout = j["layout"] = nlohmann::ordered_json::array();
  for (const auto& l : scene.layouts) {
    nlohmann::ordered_json e;
    e["builder"] = l.builder;
    e["name"] = l.name;
    e["placement"] = l.placement;
    e["first_mass"] = l.first_mass;
    e["masses"] = l.mass_count;
    e["first_link"] = l.first_link;
    e["links"] = l.link_count;
    e["cells"] = {l.cells[0], l.cells[1], l.cells[2]};
    e["spacing"] = l.spacing;
    e["origin"] = {l.origin.x, l.origin.y, l.origin.z};
    layout.push_back(std::move(e));
  }
  auto& breaks = j["breaks"] = nlohmann::ordered_json::array();
  for (const auto& b : result.breaks)
    breaks.push_back({{"link", b.link},
                      {"masses", {b.a, b.b}},
                      {"step", b.step},
                      {"frame", b.frame},
                      {"time", b.time},
                      {"elongation", b.elongation}});
  return j.dump(1) + "\n";
}

void write_simulation_sidecar(const std::filesystem::path& file, const MassInteractionScene& scene,
                              const SimulationResult& result, const std::string& cache_name) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error(file.string() + ": cannot write the sidecar");
  out << simulation_sidecar(scene, result, cache_name);
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

}  // namespace morphomap
