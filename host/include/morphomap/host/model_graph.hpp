#pragma once
// The graph of a model: component instances as vertices, connections (outlet -> inlet) as edges,
// each instance placed where it first runs. The loader checks wiring against it; `morphomap graph`
// prints it as Graphviz dot.

#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include <boost/graph/adjacency_list.hpp>

#include "morphomap/host/model.hpp"

namespace morphomap::host {

struct InstanceVertex {
  std::string name;
  std::string type;
  std::string family;
  /// Position of the instance's first run in the order of execution: initial lines first, then
  /// the frame lines of the first frame. Max for an instance in no predefined line.
  std::size_t first_run = std::numeric_limits<std::size_t>::max();
  std::string line;  // the line of that first run
};

struct ConnectionEdge {
  std::string outlet;
  std::string inlet;
  std::string type;
};

using ModelGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS, InstanceVertex, ConnectionEdge>;

ModelGraph build_model_graph(const Model& model);

/// Connections whose outlet cannot have been written when the inlet is first read.
std::vector<Diagnostic> check_execution_order(const Model& model, const ModelGraph& graph);

/// Graphviz dot: one cluster per line (steps in order), connections as labelled edges.
void write_dot(const Model& model, const ModelGraph& graph, std::ostream& out);

}  // namespace morphomap::host
