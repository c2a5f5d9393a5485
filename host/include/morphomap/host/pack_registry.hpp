#pragma once
// Finds and loads component packs from directories, refusing the ones that cannot work here.

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <boost/dll/shared_library.hpp>

#include "morphomap/pack/pack.hpp"

namespace morphomap::host {

/// A loaded pack. Everything created from it holds a shared_ptr to it, so the library stays
/// mapped while any of its components lives.
struct LoadedPack {
  std::filesystem::path file;
  boost::dll::shared_library library;
  const PackHeader* header = nullptr;
  const PackBody* body = nullptr;

  std::string name() const { return header->pack_name; }
  std::string version() const { return header->pack_version; }
};

struct ResolvedComponent {
  std::shared_ptr<const LoadedPack> pack;
  const ComponentEntry* entry = nullptr;
};

/// Why a pack built with compiler tag `pack_tag` (pack.hpp) cannot be loaded by a host built with
/// `host_tag`, saying which part differs and what to rebuild with; empty when they are the same.
std::string compiler_tag_mismatch(const std::string& pack_tag, const std::string& host_tag);

class PackRegistry {
 public:
  /// Starts with the built-in `flow` pack (Jumper, Popper, If, DoWhile, WhileDo, ForEach, Goto).
  PackRegistry();

  /// Loads every pack in `dir` (files named morphomap_pack_*.so, or any .so). Problems are
  /// recorded in diagnostics() and the file is skipped.
  void add_directory(const std::filesystem::path& dir);
  /// Loads one file; returns false (and records why) if it is not a usable pack.
  bool add_file(const std::filesystem::path& file);

  /// Search order: each --plugins DIR, then MORPHOMAP_PLUGIN_PATH (':'-separated), then the
  /// installed default beside the executable (<prefix>/lib/morphomap/packs).
  /// Loads `file` as a new version of the pack it contains, built while this host runs (the
  /// studio's component editor): a loaded pack of that name is replaced when `may_replace(it)`
  /// says so, else the file is refused as a duplicate. Models made before keep the old version
  /// (they hold it), so its library is unmapped only when the last of them is gone. `file` is
  /// mapped from a private copy, so that a later build at the same path is a new library.
  /// Returns the pack's name, or throws std::runtime_error with the loader's message; on a throw
  /// nothing changed.
  std::string load_new_version(const std::filesystem::path& file,
                               const std::function<bool(const LoadedPack&)>& may_replace);

  static std::vector<std::filesystem::path> search_path(
      const std::vector<std::filesystem::path>& plugin_dirs);
  /// Loads every pack of each existing directory of `path`, in order, after remembering the whole
  /// path: a pack whose components are files on it (kPackBodyForPathAlias, pack.hpp) is given it.
  void add_search_path(const std::vector<std::filesystem::path>& path);

  const LoadedPack* find_pack(const std::string& name) const;
  /// Why no pack `name` is loaded: the refusal of the file that has it (its ABI, its compiler, a
  /// library that does not load), which says what to do, or that no file on the path has it.
  std::string why_not_loaded(const std::string& name) const;
  /// "pack.Component" -> the component, or nullptr with `why` filled in.
  ResolvedComponent resolve(const std::string& type, std::string* why) const;

  const std::map<std::string, std::shared_ptr<LoadedPack>>& packs() const { return packs_; }
  const std::vector<std::string>& diagnostics() const { return diagnostics_; }

 private:
  /// The pack in `file`, loaded and checked against this host, or nullptr with `why` filled in
  /// (and `name` when the header could be read).
  std::shared_ptr<LoadedPack> open_pack(const std::filesystem::path& file,
                                        const std::filesystem::path& load_from, std::string& name,
                                        std::string& why) const;
  /// The pack's body: from its path-aware entry point when it has one, else header->body().
  const PackBody* body_of(const LoadedPack& pack) const;
  /// Records why `file` was skipped (in diagnostics, and by pack name when it is known); false.
  bool refuse(const std::string& pack, const std::string& why);
  /// Why a pack with this header cannot work in this host (ABI, compiler), or empty.
  static std::string header_mismatch(const PackHeader& header);

  std::map<std::string, std::shared_ptr<LoadedPack>> packs_;
  std::map<std::string, std::string> refused_;  // pack name -> why its file was skipped
  std::vector<std::string> diagnostics_;
  std::vector<std::filesystem::path> search_path_;  // what add_search_path() was given
  unsigned loaded_copies_ = 0;  // load_new_version's private copies, for unique names
};

}  // namespace morphomap::host
