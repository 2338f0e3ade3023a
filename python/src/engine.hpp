#pragma once
// The object behind fuzzytrack.Engine: an immutable fuzzy::Engine and the workspaces its calls
// evaluate with (docs/python.md, "State and threads").
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "fuzzy/engine.hpp"

namespace fuzzytrack_python {

/// A fuzzy::Engine with the workspaces of its Python calls.
///
/// A stateless engine (the usual case) keeps a pool of workspaces: a call takes one, or makes one
/// when every pooled workspace is in use by another thread, and gives it back; so single calls do
/// not allocate after the first, and any number of threads may evaluate at once.
///
/// A stateful engine (an output with lock_previous, or a Function term, which may read outputs)
/// has one workspace, the engine's state, used by one call at a time under a mutex: the outputs'
/// previous values carry from call to call, as in fuzzylite's engine, and from row to row within a
/// batch, so evaluating a then b is evaluating the rows of a followed by b.
class PyEngine {
 public:
  explicit PyEngine(fuzzy::Engine engine);
  PyEngine(const PyEngine&) = delete;
  PyEngine& operator=(const PyEngine&) = delete;

  const fuzzy::Engine& engine() const noexcept { return engine_; }
  const fuzzy::EngineSpec& spec() const noexcept { return engine_.spec(); }
  bool stateful() const noexcept { return stateful_; }

  /// A workspace for one call. For a stateful engine it holds the engine's mutex: take it with
  /// the GIL released.
  class Lease {
   public:
    explicit Lease(PyEngine& owner);
    ~Lease();
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    fuzzy::Workspace& workspace() noexcept { return *ws_; }

   private:
    PyEngine& owner_;
    std::unique_lock<std::mutex> state_lock_;  // stateful engines
    std::unique_ptr<fuzzy::Workspace> pooled_;  // stateless engines
    fuzzy::Workspace* ws_ = nullptr;
  };

  /// Forgets a stateful engine's previous values (a new workspace); nothing for a stateless one.
  void reset();

 private:
  fuzzy::Engine engine_;
  bool stateful_ = false;
  std::mutex pool_mutex_;
  std::vector<std::unique_ptr<fuzzy::Workspace>> pool_;
  std::mutex state_mutex_;
  fuzzy::Workspace state_;
};

/// The input that `name` names (its identifier or the file's spelling), or npos.
std::size_t find_input(const fuzzy::EngineSpec& spec, const std::string& name);
/// The same for outputs.
std::size_t find_output(const fuzzy::EngineSpec& spec, const std::string& name);
/// The index of the output (`output`) or input that `name` names. @throws fuzzy::Error "unknown
/// input 'x' of engine 'kp' (did you mean 'e'?)".
std::size_t variable_index(const fuzzy::EngineSpec& spec, const std::string& name, bool output);

}  // namespace fuzzytrack_python
