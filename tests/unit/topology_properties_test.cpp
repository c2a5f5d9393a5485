// Property tests of the G-map kernel: long, seeded random sequences of insert / sew / unsew /
// remove / compact / copy on 1-, 2- and 3-maps. The test keeps its own model of the expected
// involutions and of the expected attribute value of every dart, and after every operation
// compares the kernel with that model and with reference implementations written here
// (union-find cells, a BFS for sewability, a (alpha_i alpha_j)^2 = id loop), not with the
// kernel's own traversal.
//
// Failures are collected per category (first occurrence with seed, step and operation) so that
// one broken rule does not hide the others.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"
#include "topology_test_support.hpp"

namespace morphomap {
namespace {

using test::AlphaModel;
using test::cell_labels;
using test::orbit_labels;
using test::ref_sew_mask;
using test::ref_sew_pairs;
using test::Template;

// Attribute columns carried by every map of the property runs.
const std::string kUid = "uid";  // on every cell dimension, keep_first, a unique value per cell
const std::string kSecond = "second";    // on vertices, keep_second
const std::string kAverage = "average";  // on vertices, glm::vec3, average
const std::string kMin = "min";          // on edges, int64, custom merge = min
const std::string kSerial = "serial";    // on darts, a unique value per dart

struct RunOptions {
  unsigned dimension = 2;
  unsigned seed = 1;
  int steps = 1000;
  /// When false, "degenerate" sews are skipped (the reference still checks that the kernel agrees
  /// they are sewable): those that merge three or more cells of one dimension into one, and those
  /// where d and e already share a cell that another cell merges into.
  bool degenerate_merges = true;
  std::size_t max_darts = 600;
};

class PropertyRun {
 public:
  explicit PropertyRun(const RunOptions& o) : o_(o), m_(o.dimension), rng_(o.seed) {
    model_.n = o.dimension;
    model_.alpha.assign(o.dimension + 1, {});
    uid_.assign(o.dimension + 1, {});
    for (unsigned k = 0; k <= o.dimension; ++k) m_.add_attribute<std::uint32_t>(k, kUid);
    m_.add_attribute<std::uint32_t>(kVertex, kSecond, MergePolicy::keep_second);
    m_.add_attribute<glm::vec3>(kVertex, kAverage, MergePolicy::average);
    auto min_column = m_.add_attribute<std::int64_t>(kEdge, kMin);
    min_column.column().set_merge_function(
        [](std::int64_t& first, const std::int64_t& second) { first = std::min(first, second); });
    m_.add_attribute<std::uint64_t>(kDartLevel, kSerial);
    hexahedron_ = test::template_of(make_hex_grid(1, 1, 1));
    two_hexahedra_ = test::template_of(make_hex_grid(2, 1, 1));
    quad_patch_ = test::template_of(make_quad_grid(2, 1));
  }

  void run() {
    full_check();
    for (step_ = 0; step_ < o_.steps; ++step_) {
      one_step();
      full_check();
      if (step_ % 40 == 0) check_traversals();
    }
  }

  /// Reports every failure category once, with its count and its first occurrence.
  void report() const {
    if (std::getenv("MORPHOMAP_PROPERTY_STATS")) {
      std::ostringstream out;
      for (const auto& [k, v] : stats) out << k << '=' << v << ' ';
      std::printf("[n=%u seed=%u] %s\n", o_.dimension, o_.seed, out.str().c_str());
    }
    for (const auto& [category, f] : failures_)
      ADD_FAILURE() << "[n=" << o_.dimension << " seed=" << o_.seed << "] " << category << ": "
                    << f.first << " failure(s); first: " << f.second;
  }

  std::map<std::string, int> stats;

 private:
  // --- bookkeeping -------------------------------------------------------------------
  void fail(const std::string& category, const std::string& message) {
    auto& f = failures_[category];
    if (f.first++ == 0) f.second = "step " + std::to_string(step_) + " (" + op_ + "): " + message;
  }
  template <class T>
  Attribute<T> attr(unsigned dim, const std::string& name) {
    return m_.attribute<T>(dim, name);
  }
  std::vector<Dart> live_darts() const {
    std::vector<Dart> out;
    for (Dart d = 0; d < model_.size(); ++d)
      if (model_.alive[d]) out.push_back(d);
    return out;
  }
  template <class C>
  auto pick(const C& c) {
    return c[std::uniform_int_distribution<std::size_t>(0, c.size() - 1)(rng_)];
  }
  bool chance(double p) { return std::bernoulli_distribution(p)(rng_); }
  unsigned uniform(unsigned lo, unsigned hi) {
    return std::uniform_int_distribution<unsigned>(lo, hi)(rng_);
  }
  void grow_model(std::size_t size) {
    if (model_.size() < size) {
      for (auto& a : model_.alpha) a.resize(size, kNoDart);
      model_.alive.resize(size, false);
    }
    auto grow = [size](auto& values) {
      if (values.size() < size) values.resize(size);
    };
    for (auto& u : uid_) grow(u);
    grow(second_);
    grow(average_);
    grow(min_);
    grow(serial_);
  }
  std::string describe_values() {
    // every attribute value of every live dart, as bytes, for "nothing changed" comparisons
    std::string out;
    auto put = [&out](const auto& value) {
      out.append(reinterpret_cast<const char*>(&value), sizeof(value));
    };
    const auto live = live_darts();
    for (unsigned k = 0; k <= o_.dimension; ++k) {
      auto a = attr<std::uint32_t>(k, kUid);
      for (const Dart d : live) put(a[d]);
    }
    auto s = attr<std::uint32_t>(kVertex, kSecond);
    auto v = attr<glm::vec3>(kVertex, kAverage);
    auto mn = attr<std::int64_t>(kEdge, kMin);
    auto se = attr<std::uint64_t>(kDartLevel, kSerial);
    for (const Dart d : live) {
      put(s[d]);
      put(v[d].x);
      put(v[d].y);
      put(v[d].z);
      put(mn[d]);
      put(se[d]);
    }
    return out;
  }
  test::Snapshot snap() { return test::snapshot(m_, describe_values()); }

  // --- operations ----------------------------------------------------------------------
  void one_step() {
    const std::size_t live = model_.live_count();
    const bool crowded = live > o_.max_darts;
    const unsigned r = uniform(0, 99);
    if (live == 0 || (!crowded && r < 12)) return op_insert();
    if (crowded && r < 20) return chance(0.5) ? op_remove_top_cell() : op_remove_component();
    if (r < 52) return op_sew();
    if (r < 74) return op_unsew();
    if (r < 80) return op_bad_sew();
    if (r < 82) return op_unsew_free();
    if (r < 88) return op_remove_top_cell();
    if (r < 90) return op_remove_component();
    if (r < 93) return op_compact();
    if (r < 95) return op_copy();
    if (r < 98) return op_isolated_dart();
    return op_sew();
  }

  /// Adds an isolated dart, or removes one; removing a linked dart must throw and change nothing.
  void op_isolated_dart() {
    std::vector<Dart> isolated, linked;
    for (Dart d = 0; d < model_.size(); ++d) {
      if (!model_.alive[d]) continue;
      bool free = true;
      for (unsigned i = 0; i <= o_.dimension; ++i) free &= model_.alpha[i][d] == d;
      (free ? isolated : linked).push_back(d);
    }
    const unsigned r = uniform(0, 3);
    if (!linked.empty() && r == 1) {
      const Dart d = pick(linked);
      op_ = "remove_isolated_dart(" + std::to_string(d) + ") of a linked dart";
      const auto before = snap();
      try {
        m_.remove_isolated_dart(d);
        fail("remove_isolated_dart-linked", "no exception");
        resync_after_failure();
        return;
      } catch (const TopologyError&) {
        ++stats["remove_isolated_dart-refused"];
      } catch (const std::exception& ex) {
        fail("remove_isolated_dart-exception-type", ex.what());
      }
      if (!(snap() == before)) fail("remove_isolated_dart-changed-map", "the map changed");
      return;
    }
    if (isolated.empty() || r == 0) {
      op_ = "insert an isolated dart";
      test::Template t;
      t.n = o_.dimension;
      t.alpha.assign(t.n + 1, std::vector<Dart>{0});
      return op_insert_template(t);
    }
    const Dart d = pick(isolated);
    op_ = "remove_isolated_dart(" + std::to_string(d) + ")";
    try {
      m_.remove_isolated_dart(d);
    } catch (const std::exception& ex) {
      fail("remove_isolated_dart-threw", ex.what());
      resync_after_failure();
      return;
    }
    ++stats["remove_isolated_dart"];
    model_.alive[d] = false;
    unsewn_.clear();
  }

  Template pick_template() {
    const unsigned n = o_.dimension;
    if (n == 1) return test::polygon_template(1, uniform(1, 5), chance(0.7));
    if (n == 2) return chance(0.15) ? quad_patch_ : test::polygon_template(2, uniform(1, 6));
    const unsigned r = uniform(0, 9);
    if (r < 5) return hexahedron_;
    if (r < 6) return two_hexahedra_;
    return test::polygon_template(3, uniform(2, 4));
  }

  void op_insert() {
    const Template t = pick_template();
    op_ = "insert " + std::to_string(t.size()) + " darts";
    op_insert_template(t);
  }

  void op_insert_template(const Template& t) {
    const std::size_t old_capacity = m_.capacity();
    const auto before_alive = model_.alive;
    std::vector<Dart> darts;
    try {
      darts = test::insert_template(m_, t);
    } catch (const std::exception& e) {
      fail("insert-threw", e.what());
      resync_after_failure();
      return;
    }
    ++stats["insert"];
    grow_model(m_.capacity());
    std::set<Dart> distinct(darts.begin(), darts.end());
    if (distinct.size() != darts.size()) fail("insert-darts", "add_dart returned a dart twice");
    for (const Dart d : darts) {
      if (d < old_capacity && before_alive[d])
        fail("insert-darts", "add_dart returned live dart " + std::to_string(d));
      model_.alive[d] = true;
    }
    for (unsigned i = 0; i <= t.n; ++i)
      for (Dart x = 0; x < t.size(); ++x) model_.alpha[i][darts[x]] = darts[t.alpha[i][x]];

    // fresh darts and cells are default-initialised (recycled slots included)
    auto serial = attr<std::uint64_t>(kDartLevel, kSerial);
    for (const Dart d : darts)
      if (serial[d] != 0)
        fail("fresh-dart-default", "dart " + std::to_string(d) + " has serial " +
                                       std::to_string(serial[d]) + " instead of the default 0");
    for (unsigned k = 0; k <= o_.dimension; ++k) {
      auto uid = attr<std::uint32_t>(k, kUid);
      for (const Dart d : darts)
        if (uid[d] != 0)
          fail("fresh-cell-default", std::to_string(k) + "-cell of new dart " + std::to_string(d) +
                                         " has uid " + std::to_string(uid[d]) + ", not 0");
    }
    // give every new cell and dart its own value, in the kernel and in the model
    for (const Dart d : darts) serial_[d] = serial[d] = next_serial_++;
    for (unsigned k = 0; k <= o_.dimension; ++k) {
      const auto label = cell_labels(model_, k);
      auto uid = attr<std::uint32_t>(k, kUid);
      std::map<Dart, std::uint32_t> value_of;
      for (const Dart d : darts) {
        auto [it, fresh] = value_of.try_emplace(label[d], next_uid_);
        if (fresh) {
          uid[d] = next_uid_++;
          if (k == kVertex) {
            attr<std::uint32_t>(kVertex, kSecond)[d] = it->second + 1'000'000u;
            attr<glm::vec3>(kVertex, kAverage)[d] =
                glm::vec3(static_cast<float>(it->second), -2.0f * static_cast<float>(it->second),
                          0.25f * static_cast<float>(it->second));
          }
          if (k == kEdge)
            attr<std::int64_t>(kEdge, kMin)[d] = 5'000'000 - 3 * std::int64_t{it->second};
        }
        uid_[k][d] = it->second;
        if (k == kVertex) {
          second_[d] = it->second + 1'000'000u;
          average_[d] =
              glm::vec3(static_cast<float>(it->second), -2.0f * static_cast<float>(it->second),
                        0.25f * static_cast<float>(it->second));
        }
        if (k == kEdge) min_[d] = 5'000'000 - 3 * std::int64_t{it->second};
      }
    }
  }

  /// A dart for sew(i, ...): usually one free for alpha_i.
  Dart pick_sew_candidate(unsigned i) {
    std::vector<Dart> free_darts;
    for (Dart d = 0; d < model_.size(); ++d)
      if (model_.alive[d] && model_.alpha[i][d] == d) free_darts.push_back(d);
    if (!free_darts.empty() && chance(0.9)) return pick(free_darts);
    return pick(live_darts());
  }

  void op_sew() {
    const unsigned n = o_.dimension;
    unsigned i;
    Dart d, e;
    if (!unsewn_.empty() && chance(0.3)) {
      const auto k = uniform(0, static_cast<unsigned>(unsewn_.size() - 1));
      std::tie(i, d, e) = unsewn_[k];
      unsewn_.erase(unsewn_.begin() + k);
      if (chance(0.5)) std::swap(d, e);
    } else {
      i = uniform(0, n);
      d = pick_sew_candidate(i);
      e = pick_sew_candidate(i);
    }
    attempt_sew(i, d, e);
  }

  /// Sews that must be refused for a reason known in advance: self, out of range, dead darts.
  void op_bad_sew() {
    const unsigned n = o_.dimension;
    const auto live = live_darts();
    const Dart d = pick(live);
    switch (uniform(0, 3)) {
      case 0:
        attempt_sew(uniform(0, n), d, d);
        break;
      case 1:
        attempt_sew(n + uniform(1, 3), d, pick(live));
        break;
      case 2: {
        std::vector<Dart> dead;
        for (Dart x = 0; x < model_.size(); ++x)
          if (!model_.alive[x]) dead.push_back(x);
        const Dart x = dead.empty() ? static_cast<Dart>(model_.size() + 3) : pick(dead);
        if (chance(0.5)) {
          attempt_sew(uniform(0, n), x, d);
        } else {
          attempt_sew(uniform(0, n), d, x);
        }
        break;
      }
      default:
        attempt_sew(uniform(0, n), d, kNoDart);
        break;
    }
  }

  void attempt_sew(unsigned i, Dart d, Dart e) {
    op_ = "sew(" + std::to_string(i) + ", " + std::to_string(d) + ", " + std::to_string(e) + ")";
    const auto ref = ref_sew_pairs(model_, i, d, e);
    const auto reason = m_.why_not_sewable(i, d, e);
    if (ref.has_value() == reason.has_value()) {
      fail("sewable-agreement", std::string("reference says ") + (ref ? "sewable" : "not sewable") +
                                    ", kernel says " +
                                    (reason ? "not sewable: " + *reason : "sewable"));
      if (!ref) return;  // do not let an invalid sew through
    }
    if (!ref) return check_refused_sew(i, d, e, *reason);

    // the cells of every dimension before, and after the reference link
    const unsigned n = o_.dimension;
    std::vector<std::vector<Dart>> before(n + 1), after(n + 1);
    AlphaModel linked = model_;
    for (const auto& [x, y] : *ref) {
      linked.alpha[i][x] = y;
      linked.alpha[i][y] = x;
    }
    bool degenerate = false;
    for (unsigned k = 0; k <= n; ++k) {
      before[k] = cell_labels(model_, k);
      after[k] = cell_labels(linked, k);
      if (k == i) continue;
      std::map<Dart, std::set<Dart>> merged;
      for (Dart x = 0; x < model_.size(); ++x)
        if (model_.alive[x]) merged[after[k][x]].insert(before[k][x]);
      for (const auto& [c, olds] : merged) degenerate |= olds.size() > 2;
      degenerate |= before[k][d] == before[k][e] && merged[after[k][d]].size() > 1;
    }
    if (degenerate && !o_.degenerate_merges) {
      ++stats["sew-skipped-degenerate"];
      return;
    }
    if (degenerate) ++stats["sew-degenerate"];
    std::vector<std::uint32_t> id_of_d;
    for (unsigned k = 0; k <= n; ++k) id_of_d.push_back(m_.cell_id(k, d));
    try {
      m_.sew(i, d, e);
    } catch (const std::exception& ex) {
      fail("sew-threw", ex.what());
      resync_after_failure();
      return;
    }
    ++stats["sew"];
    ++stats["sew" + std::to_string(i)];
    model_ = std::move(linked);
    for (unsigned k = 0; k <= n; ++k)
      if (k != i && m_.cell_id(k, d) != id_of_d[k])
        fail("merge-keeps-id-of-d", "the merged " + std::to_string(k) + "-cell of d has id " +
                                        std::to_string(m_.cell_id(k, d)) + ", d's cell had " +
                                        std::to_string(id_of_d[k]));
    check_merged_values(i, d, e, *ref, before, after);
  }

  void check_refused_sew(unsigned i, Dart d, Dart e, const std::string& reason) {
    ++stats["sew-refused"];
    const std::string prefix =
        "sew(" + std::to_string(i) + ", " + std::to_string(d) + ", " + std::to_string(e) + "): ";
    if (reason.rfind(prefix, 0) != 0)
      fail("refusal-names-darts", "reason '" + reason + "' does not start with '" + prefix + "'");
    // the rule, when it is known in advance
    const unsigned n = o_.dimension;
    auto alive = [&](Dart x) { return x < model_.size() && model_.alive[x]; };
    std::string expected;
    if (i > n) {
      expected = "does not exist";
    } else if (!alive(d)) {
      expected = "dart " + std::to_string(d) + " is not a live dart";
    } else if (!alive(e)) {
      expected = "dart " + std::to_string(e) + " is not a live dart";
    } else if (d == e) {
      expected = "itself";
    } else if (model_.alpha[i][d] != d) {
      expected = "dart " + std::to_string(d) + " is already sewn by alpha_" + std::to_string(i);
    } else if (model_.alpha[i][e] != e) {
      expected = "dart " + std::to_string(e) + " is already sewn by alpha_" + std::to_string(i);
    }
    if (!expected.empty() && reason.find(expected) == std::string::npos)
      fail("refusal-rule", "reason '" + reason + "' does not contain '" + expected + "'");
    if (expected.empty()) {
      bool named = false;
      for (const char* rule : {"already sewn", "not isomorphic", "itself", "overlap"})
        named |= reason.find(rule) != std::string::npos;
      if (!named) fail("refusal-rule", "reason '" + reason + "' names no rule");
    }
    // refused sews change nothing, through any entry point
    const auto before = snap();
    std::string why;
    if (m_.try_sew(i, d, e, &why)) {
      fail("refused-sew-applied", "try_sew returned true after why_not_sewable refused");
      resync_after_failure();
      return;
    }
    if (why != reason)
      fail("refusal-consistent", "try_sew says '" + why + "', why_not_sewable '" + reason + "'");
    if (!(snap() == before)) fail("refused-sew-changed-map", "try_sew changed the map");
    try {
      m_.sew(i, d, e);
      fail("refused-sew-applied", "sew did not throw");
      resync_after_failure();
      return;
    } catch (const TopologyError& ex) {
      if (ex.what() != reason)
        fail("refusal-consistent", std::string("sew threw '") + ex.what() + "'");
    } catch (const std::exception& ex) {
      fail("refusal-exception-type", std::string("sew threw a non-TopologyError: ") + ex.what());
    }
    if (!(snap() == before)) fail("refused-sew-changed-map", "sew changed the map");
  }

  /// The values of the cells a sew merged, per MergePolicy. Exact whenever the documented
  /// contract determines the value: the merged cell containing d and e takes the value of d's
  /// cell (keep_first) or of e's (keep_second); a merge of exactly two cells averages them or
  /// applies the custom function. Otherwise the value must be one the policy could produce.
  void check_merged_values(unsigned i, Dart d, Dart e,
                           const std::vector<std::pair<Dart, Dart>>& pairs,
                           const std::vector<std::vector<Dart>>& before,
                           const std::vector<std::vector<Dart>>& after) {
    const unsigned n = o_.dimension;
    std::vector<bool> x_side(model_.size(), false), y_side(model_.size(), false);
    for (const auto& [x, y] : pairs) {
      x_side[x] = true;
      y_side[y] = true;
    }
    for (unsigned k = 0; k <= n; ++k) {
      if (k == i) continue;
      // new cell -> (old cell -> a dart of it), and the darts of each new cell
      std::map<Dart, std::map<Dart, Dart>> olds;
      std::map<Dart, std::vector<Dart>> members;
      for (Dart x = 0; x < model_.size(); ++x) {
        if (!model_.alive[x]) continue;
        olds[after[k][x]].emplace(before[k][x], x);
        members[after[k][x]].push_back(x);
      }
      for (const auto& [cell, old_cells] : olds) {
        if (old_cells.size() < 2) continue;
        const auto& darts = members[cell];
        const Dart rep = darts.front();
        const bool has_d = after[k][d] == cell;
        const std::string where =
            std::to_string(k) + "-cell of dart " + std::to_string(rep) + " merging " +
            std::to_string(old_cells.size()) + " cells" +
            (has_d && before[k][d] == before[k][e] ? " (d and e were already in one cell)" : "");
        // keep_first uid
        {
          auto uid = attr<std::uint32_t>(k, kUid);
          const std::uint32_t got = uid[rep];
          std::set<std::uint32_t> allowed;
          if (has_d) {
            allowed.insert(uid_[k][d]);
          } else {
            for (const Dart x : darts)
              if (x_side[x]) allowed.insert(uid_[k][x]);
          }
          if (!allowed.count(got))
            fail("merge-keep_first",
                 where + ": got " + std::to_string(got) + ", expected " +
                     (has_d ? "the value of d's cell " : "one of the first side ") +
                     std::to_string(*allowed.begin()));
          for (const Dart x : darts) uid_[k][x] = got;
        }
        if (k == kVertex) {
          auto second = attr<std::uint32_t>(kVertex, kSecond);
          const std::uint32_t got = second[rep];
          std::set<std::uint32_t> allowed;
          if (has_d) {
            allowed.insert(second_[e]);
          } else {
            for (const Dart x : darts)
              if (y_side[x]) allowed.insert(second_[x]);
          }
          if (!allowed.count(got))
            fail("merge-keep_second", where + ": got " + std::to_string(got) + ", expected " +
                                          std::to_string(*allowed.begin()));
          auto average = attr<glm::vec3>(kVertex, kAverage);
          const glm::vec3 v = average[rep];
          // the mean of every merged cell: exact for two cells, to rounding for more (the order
          // of the sum is not specified)
          glm::vec3 sum(0.0f);
          for (const auto& [old, x] : old_cells) sum += average_[x];
          const glm::vec3 mean = sum / static_cast<float>(old_cells.size());
          bool ok;
          if (old_cells.size() == 2) {
            ok = (average_[old_cells.begin()->second] +
                  average_[std::next(old_cells.begin())->second]) *
                     0.5f ==
                 v;
          } else {
            ok = true;
            for (int c = 0; c < 3; ++c)
              ok &= std::abs(v[c] - mean[c]) <= 1e-4f * std::max(1.0f, std::abs(mean[c]));
          }
          if (!ok)
            fail("merge-average", where + ": got (" + std::to_string(v.x) + ", " +
                                      std::to_string(v.y) + ", " + std::to_string(v.z) +
                                      "), expected the mean (" + std::to_string(mean.x) + ", " +
                                      std::to_string(mean.y) + ", " + std::to_string(mean.z) + ")");
          for (const Dart x : darts) {
            second_[x] = got;
            average_[x] = v;
          }
        }
        if (k == kEdge) {
          auto mn = attr<std::int64_t>(kEdge, kMin);
          const std::int64_t got = mn[rep];
          std::set<std::int64_t> values;
          for (const auto& [old, x] : old_cells) values.insert(min_[x]);
          // custom folds the function over every merged cell: the minimum of all of them
          if (got != *values.begin())
            fail("merge-custom", where + ": got " + std::to_string(got) + ", expected min " +
                                     std::to_string(*values.begin()));
          for (const Dart x : darts) min_[x] = got;
        }
      }
    }
  }

  void op_unsew() {
    const unsigned i = uniform(0, o_.dimension);
    std::vector<Dart> sewn;
    for (Dart d = 0; d < model_.size(); ++d)
      if (model_.alive[d] && model_.alpha[i][d] != d) sewn.push_back(d);
    if (sewn.empty()) return;
    const Dart d = pick(sewn);
    op_ = "unsew(" + std::to_string(i) + ", " + std::to_string(d) + ")";
    const auto orbit = test::ref_orbit(model_, d, ref_sew_mask(o_.dimension, i));
    try {
      m_.unsew(i, d);
    } catch (const std::exception& ex) {
      fail("unsew-threw", ex.what());
      resync_after_failure();
      return;
    }
    ++stats["unsew"];
    ++stats["unsew" + std::to_string(i)];
    unsewn_.emplace_back(i, d, model_.alpha[i][d]);
    if (unsewn_.size() > 16) unsewn_.erase(unsewn_.begin());
    for (const Dart x : orbit) {
      const Dart y = model_.alpha[i][x];
      model_.alpha[i][x] = x;
      model_.alpha[i][y] = y;
    }
    // split cells keep every value: the model's per-dart values stay as they are
  }

  void op_unsew_free() {
    const unsigned i = uniform(0, o_.dimension);
    std::vector<Dart> free_darts;
    for (Dart d = 0; d < model_.size(); ++d)
      if (model_.alive[d] && model_.alpha[i][d] == d) free_darts.push_back(d);
    if (free_darts.empty()) return;
    const Dart d = pick(free_darts);
    op_ = "unsew(" + std::to_string(i) + ", " + std::to_string(d) + ") of a free dart";
    const auto before = snap();
    try {
      m_.unsew(i, d);
      fail("unsew-free-did-not-throw", "no exception");
      resync_after_failure();
      return;
    } catch (const TopologyError& ex) {
      ++stats["unsew-free-refused"];
      if (std::string(ex.what()).find("dart " + std::to_string(d)) == std::string::npos)
        fail("unsew-free-message", std::string("'") + ex.what() + "' does not name the dart");
    } catch (const std::exception& ex) {
      fail("unsew-free-exception-type", ex.what());
    }
    if (!(snap() == before)) fail("unsew-free-changed-map", "the map changed");
  }

  void op_remove_top_cell() {
    const unsigned n = o_.dimension;
    const Dart d = pick(live_darts());
    op_ = "remove_top_cell(" + std::to_string(d) + ")";
    const auto cell = test::ref_orbit(model_, d, cell_mask(n, n));
    try {
      m_.remove_top_cell(d);
    } catch (const std::exception& ex) {
      fail("remove_top_cell-threw", ex.what());
      resync_after_failure();
      return;
    }
    ++stats["remove_top_cell"];
    for (const Dart x : cell) {
      const Dart y = model_.alpha[n][x];
      model_.alpha[n][y] = y;
      model_.alpha[n][x] = x;
    }
    for (const Dart x : cell) model_.alive[x] = false;
    unsewn_.clear();
  }

  void op_remove_component() {
    const Dart d = pick(live_darts());
    op_ = "remove_connected_component(" + std::to_string(d) + ")";
    const auto component = test::ref_orbit(model_, d, all_alphas(o_.dimension));
    try {
      m_.remove_connected_component(d);
    } catch (const std::exception& ex) {
      fail("remove_connected_component-threw", ex.what());
      resync_after_failure();
      return;
    }
    ++stats["remove_connected_component"];
    for (const Dart x : component) model_.alive[x] = false;
    unsewn_.clear();
  }

  void op_compact() {
    op_ = "compact";
    const AlphaModel old = model_;
    std::vector<std::vector<Dart>> old_cells;
    for (unsigned k = 0; k <= o_.dimension; ++k) old_cells.push_back(cell_labels(old, k));
    std::vector<Dart> remap;
    try {
      remap = m_.compact();
    } catch (const std::exception& ex) {
      fail("compact-threw", ex.what());
      resync_after_failure();
      return;
    }
    ++stats["compact"];
    ids_renumbered_ = true;
    unsewn_.clear();
    if (remap.size() != old.size()) {
      fail("compact-remap", "remap has " + std::to_string(remap.size()) + " entries for capacity " +
                                std::to_string(old.size()));
      resync_after_failure();
      return;
    }
    // a bijection from the live darts onto [0, count), keeping their order
    Dart next = 0;
    for (Dart d = 0; d < old.size(); ++d) {
      const Dart want = old.alive[d] ? next++ : kNoDart;
      if (remap[d] != want)
        fail("compact-remap", "dart " + std::to_string(d) + " -> " + std::to_string(remap[d]) +
                                  ", expected " + std::to_string(want));
    }
    if (m_.capacity() != next || m_.dart_count() != next)
      fail("compact-capacity", "capacity " + std::to_string(m_.capacity()) + " after compacting " +
                                   std::to_string(next) + " live darts");
    AlphaModel moved;
    moved.n = old.n;
    moved.alpha.assign(old.n + 1, std::vector<Dart>(next));
    moved.alive.assign(next, true);
    for (Dart d = 0; d < old.size(); ++d) {
      if (!old.alive[d]) continue;
      for (unsigned i = 0; i <= old.n; ++i) moved.alpha[i][remap[d]] = remap[old.alpha[i][d]];
    }
    // ids are dense afterwards
    for (unsigned k = 0; k <= o_.dimension; ++k)
      if (m_.cell_id_capacity(k) != m_.cell_id_count(k))
        fail("compact-ids-dense", std::to_string(k) + "-cell ids: capacity " +
                                      std::to_string(m_.cell_id_capacity(k)) + ", in use " +
                                      std::to_string(m_.cell_id_count(k)));
    // values move with their darts
    auto move_values = [&](auto& values) {
      std::remove_reference_t<decltype(values)> out(next);
      for (Dart d = 0; d < old.size(); ++d)
        if (old.alive[d]) out[remap[d]] = values[d];
      values = std::move(out);
    };
    for (auto& u : uid_) move_values(u);
    move_values(second_);
    move_values(average_);
    move_values(min_);
    move_values(serial_);
    model_ = std::move(moved);
    // the cells are the old cells, renamed (checked against the reference partition by full_check)
    for (unsigned k = 0; k <= o_.dimension; ++k) {
      const auto now = cell_labels(model_, k);
      for (Dart d = 0; d < old.size(); ++d)
        if (old.alive[d] && now[remap[d]] != remap[old_cells[k][d]])
          fail("compact-isomorphic",
               std::to_string(k) + "-cell of dart " + std::to_string(d) + " changed by compact");
    }
  }

  void op_copy() {
    op_ = "copy";
    const auto before = snap();
    GMap copy(m_);
    if (!(test::snapshot(copy) == test::snapshot(m_, {})))
      fail("copy", "the copy differs from the original");
    if (chance(0.5)) {
      m_ = copy;  // copy assignment
    } else {
      m_ = std::move(copy);
    }
    ++stats["copy"];
    if (!(snap() == before)) fail("copy", "the copy does not hold the same values");
  }

  /// After a kernel failure, adopt the kernel's state so later steps test something meaningful.
  void resync_after_failure() {
    model_ = test::read_alphas(m_);
    grow_model(model_.size());
    for (unsigned k = 0; k <= o_.dimension; ++k) {
      auto uid = attr<std::uint32_t>(k, kUid);
      for (const Dart d : live_darts()) uid_[k][d] = uid[d];
    }
    auto s = attr<std::uint32_t>(kVertex, kSecond);
    auto v = attr<glm::vec3>(kVertex, kAverage);
    auto mn = attr<std::int64_t>(kEdge, kMin);
    auto se = attr<std::uint64_t>(kDartLevel, kSerial);
    for (const Dart d : live_darts()) {
      second_[d] = s[d];
      average_[d] = v[d];
      min_[d] = mn[d];
      serial_[d] = se[d];
    }
    unsewn_.clear();
  }

  // --- checks after every operation ------------------------------------------------------
  void full_check() {
    const unsigned n = o_.dimension;
    const auto actual = test::read_alphas(m_);
    if (!(actual == model_)) {
      std::string where;
      for (Dart d = 0; d < std::max(actual.size(), model_.size()) && where.empty(); ++d) {
        const bool a = d < actual.size() && actual.alive[d],
                   b = d < model_.size() && model_.alive[d];
        if (a != b) where = "dart " + std::to_string(d) + (a ? " is alive" : " is dead");
        if (a && b)
          for (unsigned i = 0; i <= n; ++i)
            if (actual.alpha[i][d] != model_.alpha[i][d])
              where = "alpha_" + std::to_string(i) + "(" + std::to_string(d) +
                      ") = " + std::to_string(actual.alpha[i][d]) + ", expected " +
                      std::to_string(model_.alpha[i][d]);
      }
      if (where.empty())
        where = "capacity differs (" + std::to_string(actual.size()) + " vs " +
                std::to_string(model_.size()) + ")";
      fail("involutions-vs-model", where);
      resync_after_failure();
    }
    if (const auto broken = test::ref_gmap_violation(actual); !broken.empty())
      fail("gmap-rules", broken);
    if (const auto v = m_.validate(); !v.ok) fail("validate", v.rule + ": " + v.message);
    if (m_.dart_count() != model_.live_count())
      fail("dart_count",
           std::to_string(m_.dart_count()) + " vs " + std::to_string(model_.live_count()));

    const auto counts = cell_counts(m_);
    for (unsigned k = 0; k <= n + 1; ++k) {
      const auto label = cell_labels(model_, k);
      const std::size_t ref = test::count_labels(model_, label);
      if (counts.size() != n + 2 || counts[k] != ref)
        fail("cell_counts", std::to_string(k) + "-cells: kernel " +
                                (counts.size() > k ? std::to_string(counts[k]) : "?") +
                                ", reference " + std::to_string(ref));
      std::vector<Dart> reported;
      foreach_cell(m_, k, [&](Dart d) { reported.push_back(d); });
      std::vector<Dart> smallest;
      for (Dart d = 0; d < model_.size(); ++d)
        if (model_.alive[d] && label[d] == d) smallest.push_back(d);
      if (reported != smallest)
        fail("foreach_cell-smallest", std::to_string(k) + "-cells reported " +
                                          std::to_string(reported.size()) +
                                          " darts that are not the smallest of each orbit");
      if (k > n) continue;
      // cell ids: one per cell, distinct between cells, and as many in use as there are cells
      if (!m_.has_cell_ids(k)) {
        fail("cell-ids", std::to_string(k) + "-cells lost their ids");
        continue;
      }
      std::vector<Dart> cell_of_id(m_.cell_id_capacity(k), kNoDart);
      bool ok = true;
      for (Dart d = 0; d < model_.size() && ok; ++d) {
        if (!model_.alive[d]) continue;
        const auto id = m_.cell_id(k, d);
        if (id != m_.cell_id(k, label[d])) {
          fail("cell-ids", "dart " + std::to_string(d) + " and dart " + std::to_string(label[d]) +
                               " share a " + std::to_string(k) + "-cell but not its id");
          ok = false;
        }
        if (id >= cell_of_id.size()) {
          fail("cell-ids", "dart " + std::to_string(d) + " has " + std::to_string(k) + "-cell id " +
                               std::to_string(id) + " beyond the id capacity");
          ok = false;
        } else if (cell_of_id[id] == kNoDart) {
          cell_of_id[id] = label[d];
        } else if (cell_of_id[id] != label[d]) {
          fail("cell-ids", std::to_string(k) + "-cells of darts " + std::to_string(cell_of_id[id]) +
                               " and " + std::to_string(label[d]) + " share id " +
                               std::to_string(id));
          ok = false;
        }
      }
      if (m_.cell_id_count(k) != ref)
        fail("cell-id-count", std::to_string(k) + "-cells: " + std::to_string(m_.cell_id_count(k)) +
                                  " ids in use for " + std::to_string(ref) +
                                  " cells (ids leaked or lost)");
      check_stable_ids(k, label);
    }
    check_values();
    ids_renumbered_ = false;
  }

  /// A cell that an operation left as it was (same darts) keeps its id; ids change only for
  /// merged and split cells, and everywhere on compact().
  void check_stable_ids(unsigned k, const std::vector<Dart>& label) {
    if (prev_labels_.size() <= k) {
      prev_labels_.resize(k + 1);
      prev_ids_.resize(k + 1);
    }
    auto& lp = prev_labels_[k];
    auto& ip = prev_ids_[k];
    if (!ids_renumbered_ && !lp.empty()) {
      const std::size_t size = std::max(lp.size(), label.size());
      std::map<Dart, Dart> old_to_new, new_to_old;
      std::set<Dart> changed_old, changed_new;
      auto was = [&](Dart d) { return d < lp.size() && lp[d] != kNoDart; };
      auto is = [&](Dart d) { return d < label.size() && label[d] != kNoDart; };
      for (Dart d = 0; d < size; ++d) {
        if (was(d) && !is(d)) changed_old.insert(lp[d]);
        if (!was(d) && is(d)) changed_new.insert(label[d]);
        if (!was(d) || !is(d)) continue;
        const auto [a, fresh_a] = old_to_new.emplace(lp[d], label[d]);
        if (!fresh_a && a->second != label[d]) changed_old.insert(lp[d]);
        const auto [b, fresh_b] = new_to_old.emplace(label[d], lp[d]);
        if (!fresh_b && b->second != lp[d]) changed_new.insert(label[d]);
      }
      for (Dart d = 0; d < size; ++d) {
        if (!was(d) || !is(d) || changed_old.count(lp[d]) || changed_new.count(label[d])) continue;
        if (m_.cell_id(k, d) != ip[d]) {
          fail("stable-ids", "the " + std::to_string(k) + "-cell of dart " + std::to_string(d) +
                                 " did not change but its id went from " + std::to_string(ip[d]) +
                                 " to " + std::to_string(m_.cell_id(k, d)));
          break;
        }
      }
    }
    lp = label;
    ip.assign(label.size(), 0);
    for (Dart d = 0; d < label.size(); ++d)
      if (label[d] != kNoDart) ip[d] = m_.cell_id(k, d);
  }

  void check_values() {
    const auto live = live_darts();
    for (unsigned k = 0; k <= o_.dimension; ++k) {
      auto uid = attr<std::uint32_t>(k, kUid);
      for (const Dart d : live)
        if (uid[d] != uid_[k][d]) {
          fail("values-" + std::to_string(k) + "-cells",
               "dart " + std::to_string(d) + ": " + std::to_string(uid[d]) + ", expected " +
                   std::to_string(uid_[k][d]));
          uid_[k][d] = uid[d];
        }
    }
    auto s = attr<std::uint32_t>(kVertex, kSecond);
    auto v = attr<glm::vec3>(kVertex, kAverage);
    auto mn = attr<std::int64_t>(kEdge, kMin);
    auto se = attr<std::uint64_t>(kDartLevel, kSerial);
    for (const Dart d : live) {
      if (s[d] != second_[d]) fail("values-second", "dart " + std::to_string(d));
      if (v[d] != average_[d]) fail("values-average", "dart " + std::to_string(d));
      if (mn[d] != min_[d]) fail("values-min", "dart " + std::to_string(d));
      if (se[d] != serial_[d])
        fail("values-dart-level", "dart " + std::to_string(d) + ": serial " +
                                      std::to_string(se[d]) + ", expected " +
                                      std::to_string(serial_[d]));
      second_[d] = s[d];
      average_[d] = v[d];
      min_[d] = mn[d];
      serial_[d] = se[d];
    }
  }

  /// Orbit traversal for every mask, cells, incidence, adjacency, boundary and Euler, against
  /// the reference.
  void check_traversals() {
    const unsigned n = o_.dimension;
    const auto live = live_darts();
    if (live.empty()) return;
    std::vector<Dart> sample;
    for (int k = 0; k < 3; ++k) sample.push_back(pick(live));
    for (OrbitMask mask = 0; mask < (OrbitMask{1} << (n + 2)); ++mask) {
      const auto label = orbit_labels(model_, mask & all_alphas(n));
      for (const Dart d : sample) {
        std::vector<Dart> got;
        foreach_dart_of_orbit(m_, d, mask, [&](Dart x) { got.push_back(x); });
        const std::size_t reported = got.size();
        std::sort(got.begin(), got.end());
        got.erase(std::unique(got.begin(), got.end()), got.end());
        std::vector<Dart> want;
        for (const Dart x : live)
          if (label[x] == label[d]) want.push_back(x);
        if (reported != got.size() || got != want)
          fail("foreach_dart_of_orbit", "mask " + std::to_string(mask) + " from dart " +
                                            std::to_string(d) + ": " + std::to_string(reported) +
                                            " darts reported, " + std::to_string(want.size()) +
                                            " in the orbit");
        if (orbit_size(m_, d, mask) != want.size())
          fail("orbit_size", "mask " + std::to_string(mask));
        const Dart other = pick(live);
        if (same_orbit(m_, d, other, mask) != (label[other] == label[d]))
          fail("same_orbit", "mask " + std::to_string(mask));
      }
      if (count_orbits(m_, mask) != test::count_labels(model_, label))
        fail("count_orbits", "mask " + std::to_string(mask));
    }
    std::vector<std::vector<Dart>> cells;
    for (unsigned k = 0; k <= n + 1; ++k) cells.push_back(cell_labels(model_, k));
    for (const Dart d : sample) {
      for (unsigned from = 0; from <= n + 1; ++from)
        for (unsigned to = 0; to <= n; ++to) {
          if (from == to) continue;
          std::set<Dart> want;
          for (const Dart x : live)
            if (cells[from][x] == cells[from][d]) want.insert(cells[to][x]);
          std::set<Dart> got;
          std::size_t reported = 0;
          bool inside = true;
          foreach_incident_cell(m_, from, d, to, [&](Dart x) {
            ++reported;
            got.insert(cells[to][x]);
            inside &= cells[from][x] == cells[from][d];
          });
          if (got != want || reported != got.size() || !inside)
            fail("foreach_incident_cell",
                 std::to_string(to) + "-cells around the " + std::to_string(from) +
                     "-cell of dart " + std::to_string(d) + ": " + std::to_string(reported) +
                     " reported, " + std::to_string(want.size()) + " expected");
        }
      for (unsigned dim = 0; dim <= n; ++dim)
        for (unsigned through = 0; through <= n; ++through) {
          if (dim == through) continue;
          std::set<Dart> shared;
          for (const Dart x : live)
            if (cells[dim][x] == cells[dim][d]) shared.insert(cells[through][x]);
          std::set<Dart> want;
          for (const Dart x : live)
            if (shared.count(cells[through][x]) && cells[dim][x] != cells[dim][d])
              want.insert(cells[dim][x]);
          std::set<Dart> got;
          std::size_t reported = 0;
          foreach_adjacent_cell(m_, dim, d, through, [&](Dart c) {
            ++reported;
            got.insert(cells[dim][c]);
          });
          if (got != want || reported != got.size())
            fail("foreach_adjacent_cell",
                 std::to_string(dim) + "-cells adjacent through " + std::to_string(through) +
                     "-cells to dart " + std::to_string(d) + ": " + std::to_string(reported) +
                     " reported, " + std::to_string(want.size()) + " expected");
        }
    }
    for (int i = -1; i <= static_cast<int>(n); ++i) {
      const unsigned a = i < 0 ? n : static_cast<unsigned>(i);
      std::vector<Dart> got, want;
      foreach_boundary_dart(
          m_, [&](Dart x) { got.push_back(x); }, i);
      for (const Dart x : live)
        if (model_.alpha[a][x] == x) want.push_back(x);
      if (got != want) fail("foreach_boundary_dart", "alpha_" + std::to_string(a));
    }
    // Euler characteristic per component
    const auto euler = euler_characteristics(m_);
    std::map<Dart, std::vector<std::size_t>> want;  // component -> cell counts
    for (unsigned k = 0; k <= n; ++k)
      for (const Dart x : live) {
        auto& c = want[cells[n + 1][x]];
        c.resize(n + 1, 0);
        if (cells[k][x] == x) ++c[k];
      }
    if (euler.size() != want.size()) fail("euler", "component count");
    for (const auto& c : euler) {
      if (c.dart >= model_.size() || !model_.alive[c.dart]) {
        fail("euler", "component dart not live");
        continue;
      }
      const auto& w = want[cells[n + 1][c.dart]];
      long long chi = 0;
      for (unsigned k = 0; k <= n; ++k) chi += (k % 2 ? -1 : 1) * static_cast<long long>(w[k]);
      if (c.cells != w || c.characteristic != chi)
        fail("euler", "component of dart " + std::to_string(c.dart) + ": chi " +
                          std::to_string(c.characteristic) + ", expected " + std::to_string(chi));
    }
  }

  RunOptions o_;
  GMap m_;
  std::mt19937 rng_;
  AlphaModel model_;
  std::vector<std::vector<std::uint32_t>> uid_;
  std::vector<std::uint32_t> second_;
  std::vector<glm::vec3> average_;
  std::vector<std::int64_t> min_;
  std::vector<std::uint64_t> serial_;
  std::uint32_t next_uid_ = 1;
  std::uint64_t next_serial_ = 1;
  std::vector<std::tuple<unsigned, Dart, Dart>> unsewn_;  // recent unsews, to sew back
  Template hexahedron_, two_hexahedra_, quad_patch_;
  std::vector<std::vector<Dart>> prev_labels_;
  std::vector<std::vector<std::uint32_t>> prev_ids_;
  bool ids_renumbered_ = false;
  int step_ = -1;
  std::string op_ = "start";
  std::map<std::string, std::pair<int, std::string>> failures_;
};

int steps_for(unsigned n) {
  return n == 3 ? 1000 : 1500;
}

std::string run_name(const ::testing::TestParamInfo<std::tuple<unsigned, unsigned>>& p) {
  return std::to_string(std::get<0>(p.param)) + "map_seed" + std::to_string(std::get<1>(p.param));
}

class RandomOperations : public ::testing::TestWithParam<std::tuple<unsigned, unsigned>> {};

// Thousands of random operations, with the degenerate sews skipped (three or more cells merged
// into one, or d and e already in one cell that absorbs another): everything else of the kernel
// against the model and the reference.
TEST_P(RandomOperations, KeepTheMapValidAndTheValuesWhereTheyBelong) {
  const auto [n, seed] = GetParam();
  RunOptions o;
  o.dimension = n;
  o.seed = seed;
  o.steps = steps_for(n);
  o.degenerate_merges = false;
  PropertyRun run(o);
  run.run();
  run.report();
  // the sequence must have exercised the kernel, not only been refused
  EXPECT_GT(run.stats["sew"], o.steps / 20) << "n=" << n << " seed=" << seed;
  EXPECT_GT(run.stats["unsew"], o.steps / 20);
  EXPECT_GT(run.stats["sew-refused"], o.steps / 20);
  for (unsigned i = 0; i <= n; ++i) {
    EXPECT_GT(run.stats["sew" + std::to_string(i)], 0) << "no successful sew(" << i << ", ...)";
    EXPECT_GT(run.stats["unsew" + std::to_string(i)], 0) << "no unsew(" << i << ", ...)";
  }
  EXPECT_GT(run.stats["remove_top_cell"], 0);
  EXPECT_GT(run.stats["compact"], 0);
  EXPECT_GT(run.stats["unsew-free-refused"], 0);
  EXPECT_GT(run.stats["remove_isolated_dart"], 0);
  EXPECT_GT(run.stats["remove_isolated_dart-refused"], 0);
}

// The same kind of sequences with every sewable sew performed, including the degenerate ones
// (folding an edge onto a neighbouring edge, gluing two faces of one hexahedron, ...): the ids of
// all merged cells but one must be released, and the merged cell holding d and e must take the
// value of d's cell (keep_first) or e's (keep_second).
TEST_P(RandomOperations, IncludingSewsThatMergeSeveralCellsAtOnce) {
  const auto [n, seed] = GetParam();
  RunOptions o;
  o.dimension = n;
  o.seed = seed + 1000;
  o.steps = 600;
  o.degenerate_merges = true;
  PropertyRun run(o);
  run.run();
  run.report();
  EXPECT_GT(run.stats["sew"], o.steps / 20);
  EXPECT_GT(run.stats["unsew"], o.steps / 20);
  if (n >= 2) {
    EXPECT_GT(run.stats["sew-degenerate"], 0);  // a sew of a 1-map links one pair only
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomOperations,
                         ::testing::Combine(::testing::Values(1u, 2u, 3u),
                                            ::testing::Values(7u, 2024u, 99991u)),
                         run_name);

}  // namespace
}  // namespace morphomap
