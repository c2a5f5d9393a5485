// A library that needs a symbol nothing defines: the loader refuses it (RTLD_NOW), and the host
// must say so with the loader's message, as when a pack was linked against another SDK build.
extern "C" int morphomap_test_symbol_defined_nowhere();
extern "C" __attribute__((visibility("default"))) int morphomap_pack() {
  return morphomap_test_symbol_defined_nowhere();
}
