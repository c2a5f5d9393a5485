#include "morphomap/host/pack_registry.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <boost/dll/import.hpp>

#include <boost/dll/runtime_symbol_info.hpp>
#include "process_line/flow_pack.hpp"

namespace morphomap::host {

namespace fs = std::filesystem;

PackRegistry::PackRegistry() {
  auto flow = std::make_shared<LoadedPack>();
  flow->file = "<built into the host>";
  flow->header = &flow_pack_header();
  flow->body = flow->header->body();
  packs_.emplace("flow", std::move(flow));
}

void PackRegistry::add_directory(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    diagnostics_.push_back("pack directory " + dir.string() + " does not exist; skipped");
    return;
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".so") files.push_back(entry.path());
  std::sort(files.begin(), files.end());  // deterministic: the same pack wins every time
  for (const auto& f : files) add_file(f);
}

namespace {

/// The pack a file is named after (morphomap_pack_<name>.so), for a file refused before its header
/// said its name; empty for another file name.
std::string pack_named_by(const fs::path& file) {
  const std::string stem = file.stem().string(), prefix = "morphomap_pack_";
  return stem.rfind(prefix, 0) == 0 ? stem.substr(prefix.size()) : std::string();
}

/// A compiler tag's three parts (pack.hpp): compiler, standard library, "c++<__cplusplus>".
std::vector<std::string> tag_parts(const std::string& tag) {
  std::vector<std::string> parts;
  std::stringstream in(tag);
  for (std::string part; std::getline(in, part, '/');) parts.push_back(part);
  return parts;
}

/// "c++202002L" -> "C++20"; another text as it is.
std::string standard_name(const std::string& part) {
  static const std::map<std::string, std::string> kNames{{"c++201103L", "C++11"},
                                                         {"c++201402L", "C++14"},
                                                         {"c++201703L", "C++17"},
                                                         {"c++202002L", "C++20"},
                                                         {"c++202302L", "C++23"}};
  const auto it = kNames.find(part);
  return it == kNames.end() ? part : it->second;
}

}  // namespace

std::string compiler_tag_mismatch(const std::string& pack_tag, const std::string& host_tag) {
  if (pack_tag == host_tag) return {};
  const auto pack = tag_parts(pack_tag), host = tag_parts(host_tag);
  if (pack.size() == 3 && host.size() == 3 && pack[0] == host[0] && pack[1] == host[1]) {
    const std::string level = standard_name(host[2]);
    const std::string number = level.substr(3);  // "20" of "C++20"
    return "was built for another C++ standard, " + standard_name(pack[2]) + ", this host for " +
           level + " (both " + host[0] + ", " + host[1] + "): rebuild the pack with " +
           (level == host[2]
                ? "the host's -std"
                : "-std=c++" + number + " (CMake: set(CMAKE_CXX_STANDARD " + number + "))");
  }
  return "was built with " + pack_tag + ", this host with " + host_tag +
         " (compiler/standard library/C++ level): rebuild the pack with the host's compiler, " +
         (host.empty() ? host_tag : host[0]) + ", and its standard library";
}

bool PackRegistry::refuse(const std::string& pack, const std::string& why) {
  diagnostics_.push_back(why + "; skipped");
  if (!pack.empty()) refused_.emplace(pack, why);  // a name's first refusal is kept
  return false;
}

void PackRegistry::add_search_path(const std::vector<fs::path>& path) {
  search_path_ = path;
  std::error_code ec;
  for (const auto& dir : path)
    if (fs::is_directory(dir, ec)) add_directory(dir);
}

const PackBody* PackRegistry::body_of(const LoadedPack& pack) const {
  if (!pack.library.has(kPackBodyForPathAlias)) return pack.header->body();
  std::vector<std::string> dirs;
  for (const auto& dir : search_path_) dirs.push_back(dir.string());
  std::vector<const char*> c_dirs;
  for (const auto& dir : dirs) c_dirs.push_back(dir.c_str());
  auto* body_for = pack.library.get_alias<PackBodyForPath>(kPackBodyForPathAlias);
  return body_for(c_dirs.data(), c_dirs.size());
}

std::shared_ptr<LoadedPack> PackRegistry::open_pack(const fs::path& file, const fs::path& load_from,
                                                    std::string& name, std::string& why) const {
  auto pack = std::make_shared<LoadedPack>();
  pack->file = file;
  name = pack_named_by(file);
  try {
    pack->library.load(load_from,
                       boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    why = file.string() + ": cannot be loaded (" + e.what() + ")";
    return nullptr;
  }
  if (!pack->library.has("morphomap_pack")) {
    why = file.string() + ": not a MorphoMap pack (no morphomap_pack entry point)";
    return nullptr;
  }
  using Entry = const PackHeader*();
  Entry* entry = pack->library.get_alias<Entry>("morphomap_pack");
  const PackHeader* header = entry();
  if (!header || header->magic != kPackMagic) {
    why = file.string() + ": its morphomap_pack entry point does not return a pack header";
    return nullptr;
  }
  name = header->pack_name ? header->pack_name : "?";
  if (const std::string mismatch = header_mismatch(*header); !mismatch.empty()) {
    why = "pack '" + name + "' (" + file.string() + ") " + mismatch;
    return nullptr;
  }
  pack->header = header;
  pack->body = body_of(*pack);
  return pack;
}

bool PackRegistry::add_file(const fs::path& file) {
  std::string name, why;
  auto pack = open_pack(file, file, name, why);
  if (!pack) return refuse(name, why);
  if (const auto it = packs_.find(name); it != packs_.end()) {
    diagnostics_.push_back("pack '" + name + "' in " + file.string() +
                           " duplicates the one already loaded from " + it->second->file.string() +
                           "; skipped");
    return false;
  }
  packs_.emplace(name, std::move(pack));
  return true;
}

std::string PackRegistry::load_new_version(
    const fs::path& file, const std::function<bool(const LoadedPack&)>& may_replace) {
  // The dynamic loader hands back the library already mapped for a file it has seen (the same
  // inode), so a rebuilt pack is loaded from a copy of its own; the copy is unlinked at once
  // (the mapping stays).
  const fs::path copy =
      fs::temp_directory_path() / ("morphomap-pack-" + std::to_string(::getpid()) + "-" +
                                   std::to_string(++loaded_copies_) + ".so");
  fs::copy_file(file, copy, fs::copy_options::overwrite_existing);
  std::string name, why;
  auto pack = open_pack(file, copy, name, why);
  std::error_code ec;
  fs::remove(copy, ec);
  if (!pack) throw std::runtime_error(why);
  if (const auto it = packs_.find(name); it != packs_.end() && !may_replace(*it->second))
    throw std::runtime_error("pack '" + name + "' in " + file.string() +
                             " has the name of the one loaded from " + it->second->file.string() +
                             ": give the new pack another name");
  packs_[name] = std::move(pack);
  refused_.erase(name);
  return name;
}

std::string PackRegistry::header_mismatch(const PackHeader& header) {
  if (header.abi_version != static_cast<std::uint32_t>(kAbiVersion)) {
    std::ostringstream msg;
    msg << "was built for MorphoMap ABI " << header.abi_version << " (SDK "
        << (header.sdk_version ? header.sdk_version : "?") << "), this host has ABI " << kAbiVersion
        << " (SDK " << kVersionString << "): rebuild the pack against this SDK";
    return msg.str();
  }
  return compiler_tag_mismatch(header.compiler_tag ? header.compiler_tag : "?", kCompilerTag);
}

std::string PackRegistry::why_not_loaded(const std::string& name) const {
  if (const auto it = refused_.find(name); it != refused_.end())
    return "pack '" + name + "' was found on the plugin path but not loaded: " + it->second;
  return "pack '" + name + "' is not on the plugin path (--plugins DIR or MORPHOMAP_PLUGIN_PATH)";
}

std::vector<fs::path> PackRegistry::search_path(const std::vector<fs::path>& plugin_dirs) {
  std::vector<fs::path> path = plugin_dirs;
  if (const char* env = std::getenv("MORPHOMAP_PLUGIN_PATH")) {
    std::stringstream in(env);
    std::string item;
    while (std::getline(in, item, ':'))
      if (!item.empty()) path.emplace_back(item);
  }
  const fs::path bin = boost::dll::program_location().parent_path();
  path.push_back((bin / MORPHOMAP_PACKS_FROM_BIN).lexically_normal());
  return path;
}

const LoadedPack* PackRegistry::find_pack(const std::string& name) const {
  const auto it = packs_.find(name);
  return it == packs_.end() ? nullptr : it->second.get();
}

ResolvedComponent PackRegistry::resolve(const std::string& type, std::string* why) const {
  const auto dot = type.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == type.size()) {
    if (why) *why = "a component type is written pack.Component, not '" + type + "'";
    return {};
  }
  const std::string pack_name = type.substr(0, dot), component = type.substr(dot + 1);
  const auto it = packs_.find(pack_name);
  if (it == packs_.end()) {
    if (why) *why = why_not_loaded(pack_name);
    return {};
  }
  for (const auto& entry : it->second->body->components)
    if (entry.spec.name == component) return {it->second, &entry};
  if (why) {
    std::string known;
    for (const auto& entry : it->second->body->components) {
      if (!known.empty()) known += ", ";
      known += entry.spec.name;
    }
    *why = "pack '" + pack_name + "' has no component '" + component + "' (it has: " + known + ")";
  }
  return {};
}

}  // namespace morphomap::host
