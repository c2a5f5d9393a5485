#pragma once
// The studio's component editor, apart from any socket (docs/design/0020-component-editor.md):
// the pack folders a user writes components in (spec + snippet, as `morphomap pack new` makes
// them), the names in scope for a spec, and builds with `morphomap pack build`'s code on a
// thread of their own, so that the session goes on answering while the compiler works.

#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "morphomap/codegen/generator.hpp"
#include "pack_build.hpp"

namespace morphomap::host::studio {

/// One component of a pack folder: its spec and its snippet.
struct WorkshopComponent {
  std::string pack;
  std::string name;
  std::filesystem::path spec_file;     // <packs>/<pack>/component_specs/<pack>/<name>.xml|json
  std::filesystem::path snippet_file;  // ... /<name>.cpp
};

struct ComponentSource {
  WorkshopComponent component;
  std::string spec;
  std::string snippet;
};

/// What the spec text says, as far as the generator is concerned: the names the snippet has, or
/// the spec's problems at their lines (file relative to the pack folder).
struct SpecCheck {
  std::vector<codegen::ScopeName> scope;
  std::vector<BuildDiagnostic> problems;
};

struct FinishedBuild {
  std::string pack;
  PackBuildResult result;
  double seconds = 0;
};

class ComponentWorkshop {
 public:
  /// `packs_dir` holds one folder per pack; it need not exist yet.
  explicit ComponentWorkshop(std::filesystem::path packs_dir);
  /// Waits for a build in progress (its compiler is a child process that finishes on its own).
  ~ComponentWorkshop();
  ComponentWorkshop(const ComponentWorkshop&) = delete;
  ComponentWorkshop& operator=(const ComponentWorkshop&) = delete;

  const std::filesystem::path& packs_dir() const { return packs_dir_; }
  std::filesystem::path pack_dir(const std::string& pack) const;
  /// Every component of every pack folder, sorted by pack and name.
  std::vector<WorkshopComponent> components() const;
  /// The libraries built before (pack folder/build/morphomap_pack_<pack>.so), to load at start.
  std::vector<std::filesystem::path> built_libraries() const;
  /// Whether a loaded pack is one of these folders' builds (so a new build may replace it).
  bool owns(const std::filesystem::path& library) const;

  /// Scaffolds a component (and its pack folder when new), as `pack new` and `new-component` do.
  ComponentSource create(const std::string& pack, const std::string& name,
                         const std::string& family);
  ComponentSource open(const std::string& pack, const std::string& name) const;
  /// Writes the spec and the snippet that differ from the files (each whole or not at all).
  void write(const WorkshopComponent& component, const std::string& spec,
             const std::string& snippet);
  SpecCheck check(const WorkshopComponent& component, const std::string& spec) const;

  /// Builds the pack folder on a thread; `done` is called on that thread when the result can be
  /// taken. Throws std::invalid_argument when a build is running.
  void start_build(const std::string& pack, std::function<void()> done);
  bool building() const;
  std::optional<FinishedBuild> take_finished();

 private:
  WorkshopComponent locate(const std::string& pack, const std::string& name) const;

  std::filesystem::path packs_dir_;
  mutable std::mutex mutex_;  // guards building_ and finished_, shared with the build thread
  bool building_ = false;
  std::optional<FinishedBuild> finished_;
  std::thread builder_;
};

}  // namespace morphomap::host::studio
