#include "Accumulate.generated.hpp"

namespace morphomap_pack_testpack {

class Accumulate final : public AccumulateBase {
 public:
  void save_state(StateWriter& archive) const override;
  void load_state(StateReader& archive) override;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  std::int64_t sum_ = 0;  // of every frame number seen so far: only history can tell it
  std::vector<std::int64_t> history_;
};

void Accumulate::execute(const Params& /*param*/, const Inlets& /*in*/, Outlets& out) {
  sum_ += frame().current;
  history_.push_back(frame().current);
  out.sum = sum_;
  out.history = history_;
}

void Accumulate::save_state(StateWriter& archive) const {
  archive.write(sum_);
  archive.write(history_);
}

void Accumulate::load_state(StateReader& archive) {
  archive.read(sum_);
  archive.read(history_);
}

}  // namespace morphomap_pack_testpack

MORPHOMAP_COMPONENT(morphomap_pack_testpack::Accumulate)
