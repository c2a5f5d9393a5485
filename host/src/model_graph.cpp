#include "morphomap/host/model_graph.hpp"

#include <map>

#include <boost/graph/graph_traits.hpp>

namespace morphomap::host {

namespace {
std::string dot_id(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += (c == '"' ? std::string("\\\"") : std::string(1, c));
  return out + "\"";
}
}  // namespace

ModelGraph build_model_graph(const Model& model) {
  ModelGraph g;
  std::map<std::string, ModelGraph::vertex_descriptor> vertex;
  for (const auto& [name, inst] : model.instances) {
    InstanceVertex v;
    v.name = name;
    v.type = inst.type;
    v.family = to_string(inst.component.entry->spec.family);
    vertex[name] = boost::add_vertex(v, g);
  }
  std::size_t position = 0;
  for (const auto* lines : {&kInitialLines, &kFrameLines})
    for (const auto& line : *lines) {
      const auto it = model.lines.find(line);
      if (it == model.lines.end()) continue;
      for (const auto& step : it->second) {
        auto& v = g[vertex.at(step)];
        if (v.first_run > position) {
          v.first_run = position;
          v.line = line;
        }
        ++position;
      }
    }
  for (const auto& [name, inst] : model.instances) {
    const auto& spec = inst.component.entry->spec;
    for (std::size_t i = 0; i < inst.inputs.size(); ++i) {
      if (!inst.inputs[i]) continue;
      const auto& from = model.instances.at(inst.inputs[i]->instance);
      ConnectionEdge e{from.component.entry->spec.outlets[inst.inputs[i]->outlet].name, spec.inlets[i].name,
                       spec.inlets[i].type};
      boost::add_edge(vertex.at(inst.inputs[i]->instance), vertex.at(name), e, g);
    }
  }
  return g;
}

std::vector<Diagnostic> check_execution_order(const Model& model, const ModelGraph& g) {
  std::vector<Diagnostic> problems;
  constexpr auto kNever = std::numeric_limits<std::size_t>::max();
  for (const auto e : boost::make_iterator_range(boost::edges(g))) {
    const auto& from = g[boost::source(e, g)];
    const auto& to = g[boost::target(e, g)];
    const auto& edge = g[e];
    if (to.first_run == kNever) continue;  // a reader that never runs reads nothing
    const bool optional = [&] {
      for (const auto& p : model.instances.at(to.name).component.entry->spec.inlets)
        if (p.name == edge.inlet) return p.optional;
      return false;
    }();
    if (from.first_run < to.first_run || optional) continue;
    const std::string pointer = "/components/" + to.name + "/inputs/" + edge.inlet;
    if (from.first_run == kNever) {
      problems.push_back({pointer, "reads " + from.name + "." + edge.outlet + ", but '" + from.name +
                                       "' runs in no line, so nothing ever writes that outlet"});
    } else {
      problems.push_back({pointer, "reads " + from.name + "." + edge.outlet + " in line " + to.line + ", before '" +
                                       from.name + "' first writes it (line " + from.line +
                                       "): move '" + from.name + "' earlier, or make the inlet optional"});
    }
  }
  return problems;
}

void write_dot(const Model& model, const ModelGraph& g, std::ostream& out) {
  out << "digraph " << dot_id(model.file.stem().string()) << " {\n  rankdir=LR;\n  node [shape=box, style=rounded];\n";
  std::map<std::string, ModelGraph::vertex_descriptor> vertex;
  for (const auto v : boost::make_iterator_range(boost::vertices(g))) vertex[g[v].name] = v;
  std::size_t cluster = 0;
  for (const auto* lines : {&kInitialLines, &kFrameLines})
    for (const auto& line : *lines) {
      const auto it = model.lines.find(line);
      if (it == model.lines.end() || it->second.empty()) continue;
      out << "  subgraph cluster_" << cluster++ << " {\n    label=" << dot_id(line) << ";\n";
      std::string previous;
      for (std::size_t k = 0; k < it->second.size(); ++k) {
        const std::string id = line + ":" + std::to_string(k);
        const auto& v = g[vertex.at(it->second[k])];
        out << "    " << dot_id(id) << " [label=" << dot_id(v.name + "\\n" + v.type) << "];\n";
        if (!previous.empty()) out << "    " << dot_id(previous) << " -> " << dot_id(id) << " [style=dashed, arrowhead=none];\n";
        previous = id;
      }
      out << "  }\n";
    }
  // connections between the first appearance of each instance
  auto first_id = [&](const std::string& name) {
    for (const auto* lines : {&kInitialLines, &kFrameLines})
      for (const auto& line : *lines) {
        const auto it = model.lines.find(line);
        if (it == model.lines.end()) continue;
        for (std::size_t k = 0; k < it->second.size(); ++k)
          if (it->second[k] == name) return line + ":" + std::to_string(k);
      }
    return name;
  };
  for (const auto e : boost::make_iterator_range(boost::edges(g))) {
    const auto& edge = g[e];
    out << "  " << dot_id(first_id(g[boost::source(e, g)].name)) << " -> " << dot_id(first_id(g[boost::target(e, g)].name))
        << " [label=" << dot_id(edge.outlet + " → " + edge.inlet + " (" + edge.type + ")") << "];\n";
  }
  out << "}\n";
}

}  // namespace morphomap::host
