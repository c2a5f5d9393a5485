#pragma once
// The .mtl written beside an OBJ frame whose faces carry material names (GMap::material_names).

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace morphomap {

/// The .mtl text for a list of material names: the source's library copied (texture paths made
/// absolute, since the copy lives beside the frames, not beside the source), then an entry of its
/// own for every name the library does not define (a palette colour, so a renderer shows it:
/// a tear's own material, or names whose library is missing). The library is read once per path.
class MaterialLibrary {
 public:
  /// `library`: the source .mtl's absolute path, or "" for none (an unreadable one counts as
  /// none: the frames are still written, with generated entries).
  std::string_view text(const std::string& library, std::span<const std::string> names);

 private:
  void load(const std::string& library);

  std::string loaded_path_;
  bool loaded_ = false;
  std::string library_text_;          // the source's text with absolute texture paths
  std::vector<std::string> defined_;  // the names it defines (newmtl)
  std::string text_;
};

}  // namespace morphomap
