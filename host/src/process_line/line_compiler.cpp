#include "line_compiler.hpp"

namespace morphomap::host {

namespace {

using nlohmann::json;

struct Compiler {
  const std::string& line;
  std::set<std::string>& declared;
  std::vector<SyntheticInstance>& synthetic;
  std::vector<Diagnostic>& problems;
  int counter = 0;

  void fail(const std::string& pointer, std::string message) {
    problems.push_back({pointer, std::move(message)});
  }

  std::string add(const std::string& kind, const std::string& type, long long offset,
                  const json& inputs, const std::string& pointer, std::string name = {}) {
    if (name.empty()) name = line + "#" + std::to_string(++counter) + ":" + kind;
    SyntheticInstance s{name, type, {}, inputs, pointer};
    if (type != "flow.Popper") s.params["offset"] = std::int64_t{offset};
    synthetic.push_back(std::move(s));
    declared.insert(name);
    return name;
  }

  /// The outlet a block tests: "instance.outlet".
  bool reference(const json& block, const char* key, const std::string& pointer, std::string& out) {
    const auto it = block.find(key);
    if (it == block.end() || !it->is_string() ||
        it->get<std::string>().find('.') == std::string::npos) {
      fail(pointer + "/" + key,
           std::string("expected \"instance.outlet\" for the ") + key + " block's condition");
      return false;
    }
    out = it->get<std::string>();
    return true;
  }

  std::vector<std::string> body(const json& block, const char* key, const std::string& pointer,
                                bool required) {
    std::vector<std::string> out;
    const auto it = block.find(key);
    if (it == block.end()) {
      if (required)
        fail(pointer + "/" + key,
             std::string("missing: the steps of the block, \"") + key + "\": [...]");
      return out;
    }
    steps(*it, pointer + "/" + key, out);
    return out;
  }

  void check_keys(const json& block, const std::string& pointer,
                  std::initializer_list<const char*> allowed) {
    for (const auto& [k, v] : block.items()) {
      bool ok = false;
      for (const char* a : allowed) ok = ok || k == a;
      if (!ok) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(pointer + "/" + k, "unknown key in this block (expected " + list + ")");
      }
    }
  }

  void append(std::vector<std::string>& out, const std::vector<std::string>& more) {
    out.insert(out.end(), more.begin(), more.end());
  }

  /// Checks the block's keys and reads the outlet it tests into `cond`; false when it names none.
  bool open(const json& block, const std::string& pointer, const char* kind,
            std::initializer_list<const char*> allowed, std::string& cond) {
    check_keys(block, pointer, allowed);
    return reference(block, kind, pointer, cond);
  }

  static long long size(const std::vector<std::string>& v) {
    return static_cast<long long>(v.size());
  }

  void if_block(const json& b, const std::string& pointer, std::vector<std::string>& out) {
    std::string cond;
    if (!open(b, pointer, "if", {"if", "then", "else"}, cond)) return;
    const auto then_steps = body(b, "then", pointer, true);
    const auto else_steps = body(b, "else", pointer, false);
    const bool has_else = b.contains("else");
    out.push_back(add("if", "flow.If", size(then_steps) + (has_else ? 2 : 1), {{"condition", cond}},
                      pointer + "/if"));
    append(out, then_steps);
    if (has_else) {
      out.push_back(add("else", "flow.Goto", size(else_steps) + 1, json::object(), pointer));
      append(out, else_steps);
    }
  }

  void do_while_block(const json& b, const std::string& pointer, std::vector<std::string>& out) {
    std::string cond;
    if (!open(b, pointer, "do_while", {"do_while", "do"}, cond)) return;
    const auto steps_in = body(b, "do", pointer, true);
    if (steps_in.empty()) return fail(pointer + "/do", "a do_while loop needs at least one step");
    append(out, steps_in);
    out.push_back(add("do_while", "flow.DoWhile", -size(steps_in), {{"condition", cond}},
                      pointer + "/do_while"));
  }

  void while_block(const json& b, const std::string& pointer, std::vector<std::string>& out) {
    std::string cond;
    if (!open(b, pointer, "while", {"while", "test", "do"}, cond)) return;
    const auto test = body(b, "test", pointer, false);
    const auto steps_in = body(b, "do", pointer, true);
    append(out, test);
    out.push_back(add("while", "flow.WhileDo", size(steps_in) + 2, {{"condition", cond}},
                      pointer + "/while"));
    append(out, steps_in);
    out.push_back(
        add("loop", "flow.Goto", -(size(steps_in) + 1 + size(test)), json::object(), pointer));
  }

  void foreach_block(const json& b, const std::string& pointer, std::vector<std::string>& out) {
    std::string cond;
    if (!open(b, pointer, "foreach", {"foreach", "as", "do"}, cond)) return;
    const auto as = b.find("as");
    if (as == b.end() || !as->is_string() || as->get<std::string>().empty())
      return fail(
          pointer + "/as",
          "expected the name of the loop's element, \"as\": \"pair\" (read it as pair.element)");
    const std::string name = as->get<std::string>();
    if (declared.count(name))
      return fail(pointer + "/as", "'" + name + "' is already the name of a component instance");
    const std::string popper =
        add("pop", "flow.Popper", 0, {{"list", cond}}, pointer + "/foreach", name);
    const auto steps_in = body(b, "do", pointer, true);
    out.push_back(popper);
    out.push_back(add("foreach", "flow.ForEach", size(steps_in) + 2,
                      {{"condition", name + ".has_element"}}, pointer));
    append(out, steps_in);
    out.push_back(add("loop", "flow.Goto", -(size(steps_in) + 2), json::object(), pointer));
  }

  void block(const json& b, const std::string& pointer, std::vector<std::string>& out) {
    if (b.contains("if"))
      if_block(b, pointer, out);
    else if (b.contains("do_while"))
      do_while_block(b, pointer, out);
    else if (b.contains("while"))
      while_block(b, pointer, out);
    else if (b.contains("foreach"))
      foreach_block(b, pointer, out);
    else
      fail(pointer,
           "expected a component instance name or a block with if, while, do_while or foreach");
  }

  void steps(const json& list, const std::string& pointer, std::vector<std::string>& out) {
    if (!list.is_array()) return fail(pointer, "expected an array of steps");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const auto& s = list[i];
      const std::string p = pointer + "/" + std::to_string(i);
      if (s.is_string()) {
        if (!declared.count(s.get<std::string>()))
          fail(p, "no component instance '" + s.get<std::string>() + "' in /components");
        else
          out.push_back(s.get<std::string>());
      } else if (s.is_object()) {
        block(s, p, out);
      } else {
        fail(p, "expected a component instance name or a block, got " + s.dump());
      }
    }
  }
};

}  // namespace

void compile_line(const json& steps, const std::string& pointer, const std::string& line,
                  std::set<std::string>& declared, std::vector<std::string>& out,
                  std::vector<SyntheticInstance>& synthetic, std::vector<Diagnostic>& problems) {
  Compiler c{line, declared, synthetic, problems};
  c.steps(steps, pointer, out);
}

}  // namespace morphomap::host
