#include "BlobReader.generated.hpp"

namespace morphomap_pack_testpack {

class BlobReader final : public BlobReaderBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void BlobReader::execute(const Params& /*param*/, const Inlets& in, Outlets& out) {
  out.length = static_cast<std::int64_t>(in.blob.text.size()) + in.blob.frame;
}

}  // namespace morphomap_pack_testpack

MORPHOMAP_COMPONENT(morphomap_pack_testpack::BlobReader)
