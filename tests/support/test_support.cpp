#include "support/test_support.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "swarmbuild/io/shape_file.hpp"

namespace swarmbuild::testing {

CheckedRun run_checked(const world::Scenario& sc, std::int64_t full_every) {
  CheckedRun out{{}, {}, sim::make_world(sc)};
  experiments::InvariantChecker checker(full_every);
  sim::Observer* observers[] = {&checker};
  out.summary = experiments::run(sc, out.world, observers);
  out.violations = checker.violations();
  return out;
}

std::string describe(const world::Scenario& sc) {
  if (!sc.target.bounded()) return "unbounded target";
  std::string out(1, '\n');
  out += io::to_text_grid(sc.target.cells());
  return out;
}

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : fallback;
}

std::string repair_combination_mistake(world::Params p) {
  sim::TargetSpec square;
  square.square = 11;
  sim::TargetSpec blocks;
  blocks.blocks = 100;
  p.algorithm = "inert";
  if (const std::string why = sim::combination_problem(square, p); why.find("communicative") == std::string::npos)
    return "with inert blocks: wanted a refusal naming communicative blocks, got '" + why + "'";
  p.algorithm = "communicative";
  if (sim::combination_problem(blocks, p).empty()) return "accepted on an unbounded target";
  if (const std::string why = sim::combination_problem(square, p); !why.empty())
    return "refused on an 11 x 11 square: " + why;
  if (sim::disassembly_problem(square, p).empty()) return "accepted in a disassembly";
  return {};
}

}  // namespace swarmbuild::testing

#include "swarmbuild/algorithms/communicative.hpp"
#include "swarmbuild/algorithms/registry.hpp"

namespace swarmbuild::testing {

world::World bare_world(const world::Scenario& sc) {
  world::Scenario copy = sc;
  copy.params.robots = 0;
  return sim::make_world(copy);
}

world::BlockId place(const world::Scenario& sc, world::World& w, lattice::Cell c) {
  const world::BlockId b = w.add_block(c);
  if (const auto* blocks = algorithms::algorithm_named(sc.params.algorithm).blocks()) blocks->on_attached(sc, w, b);
  return b;
}

std::int64_t deliver_one_step(const world::Scenario& sc, world::World& w) {
  ++w.step;
  const std::int64_t before = w.counters.messages_delivered;
  algorithms::communicative::deliver_due(sc, w);
  return w.counters.messages_delivered - before;
}

int deliver_until_idle(const world::Scenario& sc, world::World& w, int max_steps) {
  int steps = 0;
  while ((!w.messages.empty() || !w.immediate.empty()) && steps < max_steps) {
    deliver_one_step(sc, w);
    ++steps;
  }
  return steps;
}

world::SideState side(const world::World& w, lattice::Cell c, lattice::Dir d) {
  return w.sides[w.block_at(c).value][lattice::index(d)].state;
}

}  // namespace swarmbuild::testing

namespace swarmbuild::testing {

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CommandResult run_shell(const std::string& command, const std::filesystem::path& scratch) {
  const std::filesystem::path out = scratch / ".stdout";
  const std::filesystem::path err = scratch / ".stderr";
  const std::string cmd = command + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int raw = std::system(cmd.c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

TempDir::TempDir() {
  std::string name = (std::filesystem::temp_directory_path() / "swarmbuild-test-XXXXXX").string();
  if (::mkdtemp(name.data()) == nullptr) throw std::runtime_error("cannot make a temporary folder");
  path_ = name;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace swarmbuild::testing
