#include "sweep/sweep_local.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <mutex>
#include <thread>

#include "sweep/sweep_case_run.hpp"

namespace morphomap::host::sweep {
namespace {

/// The work shared by the worker threads: the next case to take, and the manifest (with its
/// file) behind one lock.
struct SharedRun {
  SharedRun(SweepManifest& m, const std::filesystem::path& d, const std::vector<std::size_t>& t,
            std::ostream* l)
      : manifest(m), dir(d), todo(t), log(l) {}
  SweepManifest& manifest;
  const std::filesystem::path& dir;
  const std::vector<std::size_t>& todo;
  std::ostream* log;
  std::atomic<std::size_t> next{0};
  std::mutex lock;
  std::size_t finished = 0, failed = 0;
};

void report(SharedRun& s, std::size_t index, const CaseResult& r) {
  ++s.finished;
  if (r.status != "ok") ++s.failed;
  if (!s.log) return;
  const auto& c = s.manifest.cases[index];
  char head[96];
  std::snprintf(head, sizeof head, "sweep [%zu/%zu] %s %s %.2f s: ", s.finished, s.todo.size(),
                c.dir.c_str(), r.status.c_str(), r.seconds);
  *s.log << head << case_label(c.params);
  if (r.status != "ok") *s.log << " (exit " << r.exit_code << ": " << r.message << ")";
  *s.log << "\n" << std::flush;
}

void work(SharedRun& s) {
  for (;;) {
    const std::size_t k = s.next++;
    if (k >= s.todo.size()) return;
    const std::size_t index = s.todo[k];
    {
      std::lock_guard guard(s.lock);
      s.manifest.cases[index].result = CaseResult{"running", -1, {}, 0, std::nullopt};
      write_manifest(s.dir, s.manifest);
    }
    const CaseResult r = run_case(s.manifest, s.dir, index);
    std::lock_guard guard(s.lock);
    s.manifest.cases[index].result = r;
    write_manifest(s.dir, s.manifest);
    report(s, index, r);
  }
}

}  // namespace

void run_cases_locally(SweepManifest& m, const std::filesystem::path& dir,
                       const std::vector<std::size_t>& todo, unsigned jobs, std::ostream* log) {
  SharedRun shared{m, dir, todo, log};
  const unsigned n = std::max(1u, std::min<unsigned>(jobs, static_cast<unsigned>(todo.size())));
  if (log)
    *log << "sweep: " << todo.size() << " of " << m.cases.size() << " case(s) to run, " << n
         << " at a time\n"
         << std::flush;
  std::vector<std::thread> workers;
  for (unsigned i = 0; i < n; ++i) workers.emplace_back([&shared] { work(shared); });
  for (auto& w : workers) w.join();
  if (log)
    *log << "sweep: " << shared.finished - shared.failed << " ok, " << shared.failed << " failed\n"
         << std::flush;
}

}  // namespace morphomap::host::sweep
