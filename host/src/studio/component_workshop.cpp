#include "studio/component_workshop.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "morphomap/codegen/spec_reader.hpp"
#include "morphomap/io/write_atomically.hpp"
#include "scaffold.hpp"
#include "studio/studio_files.hpp"

namespace morphomap::host::studio {

namespace fs = std::filesystem;

namespace {

// The names `new-component` accepts, checked here too since they become paths.
void check_names(const std::string& pack, const std::string& name) {
  try {
    check_pack_name(pack);
    if (!name.empty()) check_component_name(name);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());  // the request's fault
  }
}

BuildDiagnostic spec_problem(const std::string& file, int line, const std::string& message) {
  return {.file = file, .line = line, .column = 0, .severity = "error", .message = message};
}

}  // namespace

ComponentWorkshop::ComponentWorkshop(fs::path packs_dir)
    : packs_dir_(fs::absolute(std::move(packs_dir)).lexically_normal()) {}

ComponentWorkshop::~ComponentWorkshop() {
  if (builder_.joinable()) builder_.join();
}

fs::path ComponentWorkshop::pack_dir(const std::string& pack) const {
  check_names(pack, "");
  return packs_dir_ / pack;
}

std::vector<WorkshopComponent> ComponentWorkshop::components() const {
  std::vector<WorkshopComponent> found;
  std::error_code ec;
  for (const auto& pack : fs::directory_iterator(packs_dir_, ec)) {
    const std::string name = pack.path().filename().string();
    const fs::path specs = pack.path() / "component_specs" / name;
    for (const auto& f : fs::directory_iterator(specs, ec)) {
      const std::string ext = f.path().extension().string();
      if ((ext != ".xml" && ext != ".json") ||
          !fs::exists(fs::path(f.path()).replace_extension(".cpp")))
        continue;
      found.push_back(
          {name, f.path().stem().string(), f.path(), fs::path(f.path()).replace_extension(".cpp")});
    }
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return std::tie(a.pack, a.name) < std::tie(b.pack, b.name);
  });
  return found;
}

std::vector<fs::path> ComponentWorkshop::built_libraries() const {
  std::vector<fs::path> found;
  std::error_code ec;
  for (const auto& pack : fs::directory_iterator(packs_dir_, ec)) {
    const fs::path lib =
        pack.path() / "build" / ("morphomap_pack_" + pack.path().filename().string() + ".so");
    if (fs::exists(lib)) found.push_back(lib);
  }
  std::sort(found.begin(), found.end());
  return found;
}

bool ComponentWorkshop::owns(const fs::path& library) const {
  return path_within(library, packs_dir_);
}

WorkshopComponent ComponentWorkshop::locate(const std::string& pack,
                                            const std::string& name) const {
  check_names(pack, name);
  const fs::path specs = packs_dir_ / pack / "component_specs" / pack;
  for (const char* ext : {".xml", ".json"}) {
    const fs::path spec = specs / (name + ext);
    if (fs::exists(spec)) return {pack, name, spec, specs / (name + ".cpp")};
  }
  throw std::invalid_argument("no component " + pack + "." + name + " in " +
                              (packs_dir_ / pack).string() + " (create it first)");
}

ComponentSource ComponentWorkshop::create(const std::string& pack, const std::string& name,
                                          const std::string& family) {
  check_names(pack, name);
  ScaffoldRequest request{.pack = pack, .family = family, .name = name, .root = pack_dir(pack)};
  try {
    scaffold_component(request);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());  // the request's fault: a name taken, a family unknown
  }
  return open(pack, name);
}

ComponentSource ComponentWorkshop::open(const std::string& pack, const std::string& name) const {
  ComponentSource source{locate(pack, name), {}, {}};
  const auto spec = read_text(source.component.spec_file);
  const auto snippet = read_text(source.component.snippet_file);
  if (!spec || !snippet)
    throw std::invalid_argument(
        "cannot read " +
        (spec ? source.component.snippet_file : source.component.spec_file).string());
  source.spec = *spec;
  source.snippet = *snippet;
  return source;
}

void ComponentWorkshop::write(const WorkshopComponent& c, const std::string& spec,
                              const std::string& snippet) {
  for (const auto& [file, text] :
       {std::pair{c.spec_file, &spec}, std::pair{c.snippet_file, &snippet}})
    if (read_text(file) != *text) write_atomically(file, *text);
}

SpecCheck ComponentWorkshop::check(const WorkshopComponent& c, const std::string& text) const {
  SpecCheck result;
  const std::string relative = c.spec_file.lexically_relative(packs_dir_ / c.pack).string();
  try {
    const codegen::SpecFile spec = c.spec_file.extension() == ".json"
                                       ? codegen::read_spec_json(text, relative)
                                       : codegen::read_spec_xml(text, relative);
    if (spec.spec.name != c.name)
      result.problems.push_back(spec_problem(relative, 1,
                                             "the spec names the component '" + spec.spec.name +
                                                 "'; its file is " + c.name +
                                                 ": the names must be the same"));
    result.scope = codegen::snippet_scope(spec);
  } catch (const codegen::SpecError& e) {
    // where(): a line of the XML form, or a JSON pointer (line 1 then, the pointer in the text)
    const std::string& where = e.where();
    const bool is_line = !where.empty() && std::all_of(where.begin(), where.end(), ::isdigit);
    const std::string prefix = e.file() + ":" + where + ": ";
    std::string message = e.what();
    if (message.rfind(prefix, 0) == 0) message = message.substr(prefix.size());
    result.problems.push_back(spec_problem(relative, is_line ? std::stoi(where) : 1,
                                           is_line ? message : where + ": " + message));
  }
  return result;
}

void ComponentWorkshop::start_build(const std::string& pack, std::function<void()> done) {
  const fs::path dir = pack_dir(pack);
  if (!fs::exists(dir / "CMakeLists.txt"))
    throw std::invalid_argument("no pack folder " + dir.string() + " (create a component first)");
  {
    std::lock_guard lock(mutex_);
    if (building_) throw std::invalid_argument("a build is running: wait for its result");
    building_ = true;
  }
  if (builder_.joinable()) builder_.join();  // the previous build's thread, finished
  builder_ = std::thread([this, pack, dir, done = std::move(done)] {
    const auto start = std::chrono::steady_clock::now();
    FinishedBuild finished{.pack = pack, .result = {}, .seconds = 0};
    try {
      finished.result = build_pack({.pack_dir = dir, .build_dir = {}, .echo = false});
    } catch (const std::exception& e) {  // no SDK to build against, a child that cannot start
      finished.result.failure = e.what();
    }
    finished.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    {
      std::lock_guard lock(mutex_);
      finished_ = std::move(finished);
    }
    done();
  });
}

bool ComponentWorkshop::building() const {
  std::lock_guard lock(mutex_);
  return building_;
}

std::optional<FinishedBuild> ComponentWorkshop::take_finished() {
  std::lock_guard lock(mutex_);
  std::optional<FinishedBuild> finished = std::move(finished_);
  finished_.reset();
  if (finished) building_ = false;
  return finished;
}

}  // namespace morphomap::host::studio
