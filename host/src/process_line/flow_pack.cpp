#include "flow_pack.hpp"

#include <deque>

namespace morphomap::host {

namespace {

std::vector<PortSlot> slots(std::initializer_list<PortSlot> list) {
  return list;
}

/// A conditional goto inside its line: forward is an if-then, backward a do-while.
class Jumper final : public Component {
 public:
  static ComponentSpec spec() {
    return ComponentSpecBuilder("Jumper", Family::control_flow)
        .doc(
            "Jumps `offset` steps in its line (+1 is the next step, +k skips k - 1 steps, -k goes "
            "back k steps) "
            "when its condition holds: forward makes an if-then, backward a do-while.")
        .param_int("offset", 1, {}, {}, "where to continue, relative to this step; not 0")
        .param_bool("negate", false, "jump when the condition is false instead")
        .param_bool("always", false,
                    "jump whatever the condition (the condition inlet may stay unwired)")
        .inlet("condition", "bool", "whether to jump", true);
  }
  void process(Context& c) override {
    const bool condition = c.inlet<bool>(0);
    if (c.param_bool("always") || condition != c.param_bool("negate"))
      c.request_jump(c.param_int("offset"));
  }
  Persistence persistence() const override { return Persistence::stateless; }
};

/// Pops one element of a list each time it runs; loops over a list with a Jumper.
class Popper final : public Component {
 public:
  static ComponentSpec spec() {
    return ComponentSpecBuilder("Popper", Family::control_flow)
        .doc(
            "Pops the first element of a list each time it runs. At the first run of a round it "
            "takes a copy of "
            "`list`; when the copy is exhausted it says so (has_element = false) and the next run "
            "starts a new round.")
        .inlet("list", "ints", "the list to go through")
        .outlet("element", "int", "the element popped by this run")
        .outlet("has_element", "bool", "false once the list is exhausted")
        .outlet("index", "int", "position of the element in the list");
  }
  static std::vector<PortSlot> make_outlets() {
    return slots(
        {PortSlot::make<std::int64_t>(), PortSlot::make<bool>(), PortSlot::make<std::int64_t>()});
  }
  static std::vector<PortSlot> make_inlet_defaults() { return slots({PortSlot::make<Ints>()}); }
  void process(Context& c) override {
    if (!in_round_) {
      pending_.assign(c.inlet<Ints>(0).begin(), c.inlet<Ints>(0).end());
      in_round_ = true;
      index_ = 0;
    }
    if (pending_.empty()) {
      c.outlet<bool>(1) = false;
      in_round_ = false;
      return;
    }
    c.outlet<std::int64_t>(0) = pending_.front();
    c.outlet<bool>(1) = true;
    c.outlet<std::int64_t>(2) = index_++;
    pending_.pop_front();
  }
  // a round may span frames (a Popper outside a loop pops one element per frame)
  Persistence persistence() const override { return Persistence::saved; }
  void save_state(StateWriter& archive) const override {
    archive.write(pending_);
    archive.write(in_round_);
    archive.write(index_);
  }
  void load_state(StateReader& archive) override {
    archive.read(pending_);
    archive.read(in_round_);
    archive.read(index_);
  }

 private:
  std::deque<std::int64_t> pending_;
  bool in_round_ = false;
  std::int64_t index_ = 0;
};

/// The structured forms, each a Jumper with a fixed reading of its condition. The model compiler
/// places them; written by hand they take the same offsets as a Jumper.
template <bool kNegate, bool kAlways>
class FixedJumper final : public Component {
 public:
  static ComponentSpec make_spec(const char* name, const char* doc) {
    auto b = ComponentSpecBuilder(name, Family::control_flow)
                 .doc(doc)
                 .param_int("offset", 1, {}, {}, "relative jump; not 0");
    if (!kAlways) b.inlet("condition", "bool", "the loop or branch condition");
    return b;
  }
  void process(Context& c) override {
    if (kAlways || c.inlet<bool>(0) != kNegate) c.request_jump(c.param_int("offset"));
  }
  Persistence persistence() const override { return Persistence::stateless; }
};

using IfNot = FixedJumper<true, false>;
using JumpIf = FixedJumper<false, false>;
using Goto = FixedJumper<false, true>;

template <class C>
ComponentEntry entry(ComponentSpec spec) {
  ComponentEntry e{std::move(spec), [] { return std::unique_ptr<Component>(new C()); }, {}, {}};
  if constexpr (requires { C::make_outlets(); }) {
    e.make_outlets = &C::make_outlets;
    e.make_inlet_defaults = &C::make_inlet_defaults;
  } else {
    e.make_outlets = [] { return std::vector<PortSlot>{}; };
    const bool has_condition = !e.spec.inlets.empty();
    e.make_inlet_defaults = [has_condition] {
      return has_condition ? slots({PortSlot::make<bool>()}) : std::vector<PortSlot>{};
    };
  }
  return e;
}

const PackBody* flow_body() {
  static const PackBody body{{
      entry<Jumper>(Jumper::spec()),
      entry<Popper>(Popper::spec()),
      entry<IfNot>(
          IfNot::make_spec("If",
                           "Runs the next `offset` - 1 steps only when the condition holds: "
                           "jumps `offset` steps forward when it is false.")),
      entry<JumpIf>(
          JumpIf::make_spec("DoWhile",
                            "Ends a do-while loop: jumps `offset` (negative) steps back while "
                            "the condition holds.")),
      entry<IfNot>(
          IfNot::make_spec("WhileDo",
                           "Heads a while loop: jumps `offset` steps forward, past the loop, "
                           "when the condition is false.")),
      entry<IfNot>(
          IfNot::make_spec("ForEach",
                           "Heads a loop over a list after a Popper: jumps `offset` steps "
                           "forward, past the loop, when the Popper has no element left.")),
      entry<Goto>(Goto::make_spec(
          "Goto", "Jumps `offset` steps, always (the back edge of a while or foreach loop).")),
  }};
  return &body;
}

}  // namespace

const PackHeader& flow_pack_header() {
  static const PackHeader header{kPackMagic,     static_cast<std::uint32_t>(kAbiVersion),
                                 kVersionString, kCompilerTag,
                                 "flow",         kVersionString,
                                 &flow_body};
  return header;
}

}  // namespace morphomap::host
