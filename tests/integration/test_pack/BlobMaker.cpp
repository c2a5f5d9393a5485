#include "BlobMaker.generated.hpp"

namespace morphomap_pack_testpack {

class BlobMaker final : public BlobMakerBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void BlobMaker::execute(const Params& param, const Inlets& /*in*/, Outlets& out) {
  out.blob = testpack::Blob{param.text, frame().current};
}

}  // namespace morphomap_pack_testpack

MORPHOMAP_COMPONENT(morphomap_pack_testpack::BlobMaker)
