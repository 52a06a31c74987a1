// `swarmbuild faults`: each fault swept over its rate on two targets, through the sweep engine.

#include "swarmbuild/experiments/fault_sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/experiments/invariants.hpp"
#include "swarmbuild/experiments/manifest.hpp"
#include "swarmbuild/experiments/reproduce.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/experiments/seeds.hpp"
#include "swarmbuild/experiments/stats.hpp"
#include "swarmbuild/experiments/sweep.hpp"
#include "swarmbuild/output/files.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"
#include "text_files.hpp"

namespace swarmbuild::experiments {

namespace {

using detail::path_in;

constexpr const char* kHeader =
    "fault,shape,rate,run,seed,param,completed,stuck,steps,structure_blocks,target_blocks,robots_failed,"
    "messages_sent,transmissions,messages_lost,retransmissions,violations,stuck_reason,failed_blocks,replaced_blocks";
// the columns of a row, by name
enum Column : std::size_t {
  kFault,
  kShape,
  kRate,
  kRun,
  kSeed,
  kParam,
  kCompleted,
  kStuck,
  kSteps,
  kStructureBlocks,
  kTargetBlocks,
  kRobotsFailed,
  kMessagesSent,
  kTransmissions,
  kMessagesLost,
  kRetransmissions,
  kViolations,
  kStuckReason,
  kFailedBlocks,
  kReplacedBlocks,
  kColumns
};

/// The step bound of a run with silent blocks (block_failure_rate), about 30 times the fault-free
/// completion time of the 21 x 21 square.
constexpr std::int64_t kBlockFailureMaxSteps = 30'000;

/// A target of the sweep: its name, its shape, and the step at which the robot faults that act
/// once strike (about half its fault-free completion time with 10 robots).
struct Target {
  std::string name;
  shape::Shape shape;
  std::int64_t mid_step;
};

std::vector<Target> targets(const FaultSweepOptions& o) {
  return {{fmt::format("square{}", o.square), shape::Shape::square(o.square), 500}, {"u", fault_sweep_compound(), 250}};
}

/// The parameters of one point: the fault at `rate` (rate 0: no fault at all, the common baseline).
world::Params point_params(const FaultSweepOptions& o, const FaultAxis& axis, double rate, const Target& t) {
  world::Params p;
  p.robots = o.robots;
  p.algorithm = o.algorithm;
  p.algorithm_params = o.algorithm_params;
  if (rate == 0.0) return p;
  // silent blocks keep coming while repairs run: past some rate a run never ends, so it stops here
  if (axis.param == "block_failure_rate") p.max_steps = kBlockFailureMaxSteps;
  world::ParamValue v;
  if (axis.param == "lose_robots" || axis.param == "freeze_robots")
    v = fmt::format("{}@{}", rate, t.mid_step);
  else if (axis.param == "message_jitter")
    v = static_cast<std::int64_t>(rate);
  else
    v = rate;
  const std::string problem = world::set_param(p, axis.param, v);
  if (!problem.empty()) throw std::logic_error("fault sweep: " + problem);
  return p;
}

/// The seed of run `run` on target `t`: the same for every fault and rate (common random
/// numbers: a fault has its own streams, so runs at two rates differ only by what the fault did).
std::uint64_t seed_of(const FaultSweepOptions& o, const Target& t, int run) {
  return run_seed(o.seed, "faults", "target=" + t.name, static_cast<std::uint64_t>(run));
}

nlohmann::json conditions_json(const FaultSweepOptions& o) {
  nlohmann::json c;
  c["runs"] = o.runs;
  c["seed"] = o.seed;
  c["robots"] = o.robots;
  for (const Target& t : targets(o)) c["targets"][t.name] = {{"cells", t.shape.size()}, {"fault_step", t.mid_step}};
  for (const FaultAxis& a : fault_axes()) c["rates"][a.name] = a.rates;
  // another rule and its parameters, only when given (a default sweep's files keep their bytes)
  if (o.algorithm != world::Params{}.algorithm) c["algorithm"] = o.algorithm;
  for (const auto& [name, value] : o.algorithm_params)
    c["params"][name.substr(0, name.find('.'))][name.substr(name.find('.') + 1)] =
        std::visit([](const auto& v) { return nlohmann::json(v); }, value);
  return c;
}

double number(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

/// The rate (interpolated linearly between measured points) at which `ratio` first reaches
/// `level`, or NaN when it never does.
double crossing(const std::vector<double>& rates, const std::vector<double>& ratio, double level) {
  for (std::size_t i = 1; i < rates.size(); ++i) {
    if (!std::isfinite(ratio[i]) || ratio[i] < level) continue;
    const double r0 = ratio[i - 1];
    if (!std::isfinite(r0) || r0 >= level) return rates[i];
    return rates[i - 1] + (rates[i] - rates[i - 1]) * (level - r0) / (ratio[i] - r0);
  }
  return std::nan("");
}

nlohmann::json summarise(const FaultSweepOptions& o, const std::vector<std::string>& rows) {
  // gather the runs of each point
  struct Point {
    std::vector<double> steps_completed;
    int runs = 0;
    int completed = 0;
    std::int64_t violations = 0;
    double retransmissions = 0.0;
    double lost = 0.0;
    double transmissions = 0.0;
    double failed = 0.0;
    double blocks_failed = 0.0;
    double replaced = 0.0;
    std::map<std::string, int> reasons;
  };
  std::map<std::string, Point> points;  // key "fault,shape,rate"
  for (const std::string& row : rows) {
    const std::vector<std::string> f = split_csv(row.substr(0, row.size() - (row.ends_with('\n') ? 1 : 0)));
    if (f.size() != kColumns) continue;
    Point& p = points[f[kFault] + "," + f[kShape] + "," + f[kRate]];
    ++p.runs;
    if (f[kCompleted] == "1") {
      ++p.completed;
      p.steps_completed.push_back(number(f[kSteps]));
    } else {
      ++p.reasons[f[kStuck] == "1" ? f[kStuckReason].substr(0, f[kStuckReason].find(" at (")) : "step bound"];
    }
    p.violations += static_cast<std::int64_t>(number(f[kViolations]));
    p.retransmissions += number(f[kRetransmissions]);
    p.lost += number(f[kMessagesLost]);
    p.transmissions += number(f[kTransmissions]);
    p.failed += number(f[kRobotsFailed]);
    p.blocks_failed += number(f[kFailedBlocks]);
    p.replaced += number(f[kReplacedBlocks]);
  }
  nlohmann::json s;
  s["points"] = nlohmann::json::array();
  std::int64_t violations = 0;
  for (const FaultAxis& axis : fault_axes())
    for (const Target& t : targets(o)) {
      nlohmann::json curve;
      std::vector<double> rates;
      std::vector<double> ratio;
      std::vector<double> failing;  // 1 - completion rate
      double baseline = std::nan("");
      double all_done_up_to = std::nan("");
      bool all_done = true;
      int unfinished = 0;
      int frozen_on_cell = 0;
      for (const double rate : axis.rates) {
        const Point& p = points[fmt::format("{},{},{}", axis.name, t.name, rate)];
        const MeanError m = mean_error(p.steps_completed);
        const double n = std::max(1, p.runs);
        const double c = p.completed / n;
        if (rate == 0.0) baseline = m.mean;
        nlohmann::json j;
        j["fault"] = axis.name;
        j["shape"] = t.name;
        j["rate"] = rate;
        j["runs"] = p.runs;
        j["completed"] = p.completed;
        j["completion_rate"] = c;
        j["completion_rate_stderr"] = std::sqrt(c * (1.0 - c) / n);
        j["mean_steps"] = p.completed > 0 ? nlohmann::json(m.mean) : nlohmann::json();
        j["mean_steps_stderr"] = p.completed > 1 ? nlohmann::json(m.stderr_) : nlohmann::json();
        j["time_ratio"] = p.completed > 0 && baseline > 0 ? nlohmann::json(m.mean / baseline) : nlohmann::json();
        j["violations"] = p.violations;
        j["mean_robots_failed"] = p.failed / n;
        j["mean_failed_blocks"] = p.blocks_failed / n;
        j["mean_replaced_blocks"] = p.replaced / n;
        j["mean_messages_lost"] = p.lost / n;
        j["mean_retransmissions"] = p.retransmissions / n;
        j["lost_fraction"] = p.transmissions > 0 ? p.lost / p.transmissions : 0.0;
        j["not_finished"] = p.reasons;
        s["points"].push_back(j);
        violations += p.violations;
        rates.push_back(rate);
        ratio.push_back(p.completed > 0 && baseline > 0 ? m.mean / baseline : std::nan(""));
        failing.push_back(1.0 - c);
        all_done = all_done && p.runs > 0 && p.completed == p.runs;
        unfinished += p.runs - p.completed;
        for (const auto& [reason, k] : p.reasons)
          if (reason == "a frozen robot") frozen_on_cell += k;
        if (all_done) all_done_up_to = rate;
      }
      curve["largest_rate_all_completed"] =
          std::isfinite(all_done_up_to) ? nlohmann::json(all_done_up_to) : nlohmann::json();
      const double doubling = crossing(rates, ratio, 2.0);
      curve["rate_time_doubles"] = std::isfinite(doubling) ? nlohmann::json(doubling) : nlohmann::json();
      const double half = crossing(rates, failing, 0.5);
      curve["rate_half_completed"] = std::isfinite(half) ? nlohmann::json(half) : nlohmann::json();
      curve["smallest_rate"] = axis.rates.size() > 1 ? axis.rates[1] : 0.0;
      curve["completion_at_smallest_rate"] = 1.0 - (failing.size() > 1 ? failing[1] : 0.0);
      curve["largest_rate"] = axis.rates.back();
      curve["time_ratio_at_largest_rate"] =
          std::isfinite(ratio.back()) ? nlohmann::json(ratio.back()) : nlohmann::json();
      if (!axis.rates.empty() && axis.rates.size() > 1) {
        // the largest rate below 1 (losing every robot can never finish)
        std::size_t k = axis.rates.size() - 1;
        while (k > 0 && axis.rates[k] >= 1.0) --k;
        curve["time_ratio_below_all"] = std::isfinite(ratio[k]) ? nlohmann::json(ratio[k]) : nlohmann::json();
        curve["rate_below_all"] = axis.rates[k];
      }
      curve["unfinished"] = unfinished;
      curve["unfinished_frozen_on_cell"] = frozen_on_cell;
      curve["baseline_steps"] = std::isfinite(baseline) ? nlohmann::json(baseline) : nlohmann::json();
      s["curves"][axis.name][t.name] = curve;
    }
  s["violations"] = violations;
  return s;
}

std::string percent(double x) { return fmt::format("{:.0f}%", 100.0 * x); }

std::string rate_text(const nlohmann::json& v, const char* none = "none") {
  return v.is_null() ? none : fmt::format("{:.3g}", v.get<double>());
}

/// "up to **r**", or, when not every run finished even at the smallest rate, how many did there.
std::string all_finished_text(const nlohmann::json& curve) {
  const nlohmann::json& r = curve["largest_rate_all_completed"];
  if (!r.is_null() && r.get<double>() > 0.0) return fmt::format("every run finished up to **{}**", rate_text(r));
  return fmt::format("not every run finished even at the smallest rate measured, {} (**{}** did)",
                     rate_text(curve["smallest_rate"]), percent(curve["completion_at_smallest_rate"].get<double>()));
}

/// "k of the n unfinished runs ended with a frozen robot on a cell still to be built".
std::string frozen_text(const nlohmann::json& curve) {
  return fmt::format("{} of its {} unfinished runs ended with a frozen robot on a cell still to be built",
                     curve["unfinished_frozen_on_cell"].get<int>(), curve["unfinished"].get<int>());
}

}  // namespace

const std::vector<FaultAxis>& fault_axes() {
  static const std::vector<FaultAxis> axes = {
      {"lose_robots", "lose_robots", {0, 0.1, 0.2, 0.3, 0.5, 0.7, 0.8, 0.9, 1.0}},
      {"freeze_robots", "freeze_robots", {0, 0.1, 0.2, 0.3, 0.5}},
      {"robot_failure_rate", "robot_failure_rate", {0, 1e-5, 3e-5, 1e-4, 3e-4, 1e-3}},
      {"message_loss", "message_loss", {0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9}},
      {"message_jitter", "message_jitter", {0, 1, 2, 4, 8, 16, 32, 64, 128}},
      {"block_failure_rate", "block_failure_rate", {0, 1e-6, 3e-6, 1e-5, 3e-5, 1e-4}},
  };
  return axes;
}

shape::Shape fault_sweep_compound() {
  // examples/shapes/u.txt: a 15 x 4 base under two 4-wide arms 8 rows tall; marker at (7, 1)
  std::vector<lattice::Cell> cells;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 15; ++x)
      if (y < 4 || x < 4 || x >= 11) cells.push_back({x, y});
  return shape::Shape::from_cells(cells, {7, 1});
}

std::string fault_sweep_problem(const FaultSweepOptions& o) {
  if (std::string problem = role_algorithm_problem("--algorithm", o.algorithm); !problem.empty()) return problem;
  for (const auto& [name, value] : o.algorithm_params)
    if (const std::string owner = name.substr(0, name.find('.')); owner != o.algorithm)
      return fmt::format("--param {}: a parameter of {}, but the algorithm is {}", name, owner, o.algorithm);
  // the compound target is a given shape
  if (!algorithms::algorithm_named(o.algorithm).builds_shapes())
    return fmt::format(
        "--algorithm {}: its blocks cannot build a given shape (paper §4.1), and every fault is also run on the "
        "compound shape u",
        o.algorithm);
  // every fault at its largest rate on every target: what the runs will ask of the rule
  for (const FaultAxis& axis : fault_axes())
    for (const Target& t : targets(o)) {
      sim::TargetSpec spec;
      if (t.shape.bounded() && t.name.rfind("square", 0) == 0)
        spec.square = o.square;
      else
        spec.shape = t.name;
      const std::string problem = sim::combination_problem(spec, point_params(o, axis, axis.rates.back(), t));
      if (!problem.empty())
        return fmt::format("--algorithm {}: cannot run the {} fault on {} ({})", o.algorithm, axis.name, t.name,
                           problem);
    }
  return {};
}

FaultSweepResult run_fault_sweep(const FaultSweepOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Target> ts = targets(o);
  // the manifest: conditions and seeds; a resume must match it
  nlohmann::json manifest = resumable_manifest(o.out, o.version, conditions_json(o), o.resume);
  const std::string manifest_path = experiments::manifest_path(o.out);
  manifest["seed_rule"] =
      "run_seed(seed, \"faults\", \"target=<shape>\", run): the same seeds for every fault and rate of a target "
      "(include/swarmbuild/experiments/seeds.hpp)";
  for (const Target& t : ts)
    for (int r = 0; r < o.runs; ++r) manifest["seeds"][t.name].push_back(seed_of(o, t, r));
  try {
    output::write_file_atomic(manifest_path, manifest.dump(1) + "\n");
  } catch (const output::OutputError& e) {
    throw SweepError(e.what());
  }
  // one job a run: fault, target, rate, run
  Table table{path_in(o.out, "faults.csv"), kHeader, 4, {}};
  for (const FaultAxis& axis : fault_axes())
    for (const Target& t : ts)
      for (const double rate : axis.rates) {
        const world::Params p = point_params(o, axis, rate, t);
        for (int r = 0; r < o.runs; ++r) {
          Job j;
          j.key = fmt::format("{},{},{},{}", axis.name, t.name, rate, r);
          j.expected_rows = 1;
          // slow links and lost robots make runs longer
          j.cost = static_cast<double>(t.shape.size()) *
                   (1.0 + 4.0 * p.message_loss + 0.1 * p.message_jitter + 1e5 * p.block_failure_rate);
          const std::uint64_t seed = seed_of(o, t, r);
          const std::string param =
              rate == 0.0 ? std::string("none")
                          : fmt::format("{}={}", axis.param, world::value_text(world::get_param(p, axis.param)));
          j.run = [p, seed, param, key = j.key, shape = t.shape] {
            world::Scenario sc = sim::shape_scenario(shape, p);
            sc.params.seed = seed;
            world::World w = sim::make_world(sc);
            InvariantChecker checker;
            sim::Observer* observers[] = {&checker};
            const Summary s = experiments::run(sc, w, observers);
            return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", key, seed, csv_field(param),
                               s.completed ? 1 : 0, s.stuck ? 1 : 0, s.steps, s.structure_blocks, s.target_blocks,
                               s.robots_failed, s.messages_sent, s.transmissions, s.messages_lost, s.retransmissions,
                               checker.violations().size(), csv_field(s.stuck_reason), s.blocks_failed,
                               s.replaced_blocks);
          };
          table.jobs.push_back(std::move(j));
        }
      }
  SweepOptions so;
  so.threads = o.threads;
  so.resume = o.resume;
  so.progress = o.progress;
  so.label = "faults";
  std::vector<Table> tables{std::move(table)};
  const std::vector<TableRows> done = run_sweep(tables, so);

  FaultSweepResult result;
  result.summary = summarise(o, done[0].rows_by_job);
  result.summary["program"] = "swarmbuild " + o.version;
  result.summary["conditions"] = conditions_json(o);
  result.summary["jobs_run"] = done[0].ran;
  result.summary["jobs_resumed"] = done[0].resumed;
  result.summary["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string summary_path = path_in(o.out, "summary.json");
  const std::string report_path = path_in(o.out, "REPORT.md");
  // the closing files together or neither
  try {
    output::Transaction outputs;
    output::write_file_atomic(summary_path, result.summary.dump(2) + "\n");
    output::write_file_atomic(report_path, fault_report_markdown(result.summary));
    outputs.commit();
  } catch (const output::OutputError& e) {
    throw SweepError(e.what());
  }
  result.files = {tables[0].path, manifest_path, summary_path, report_path};
  return result;
}

std::string fault_report_markdown(const nlohmann::json& s) {
  const nlohmann::json& c = s["conditions"];
  const nlohmann::json& curves = s["curves"];
  std::vector<std::string> shapes;
  for (auto it = c["targets"].begin(); it != c["targets"].end(); ++it) shapes.push_back(it.key());
  // the square first, then the compound shape
  std::sort(shapes.begin(), shapes.end(), [](const std::string& a, const std::string& b) {
    return a.rfind("square", 0) == 0 && b.rfind("square", 0) != 0;
  });
  const auto curve = [&](const char* fault, const std::string& shape) -> const nlohmann::json& {
    return curves[fault][shape];
  };
  std::string out = "# Faults: how much of §8's robustness claim holds\n\n";
  out +=
      "> \"Since particular robots are never assigned particular critical tasks, nor do the algorithms depend on "
      "actions being executed in any particular order, the system is highly robust to the temporary or permanent "
      "loss of robots, so long as some robots remain.\" (§8)\n\n";
  // the rule: Algorithm 2, or the one given in its place (on the same seeds)
  std::string rule = "Communicative blocks (Algorithm 2)";
  if (c.contains("algorithm")) {
    std::string params;
    if (c.contains("params"))
      for (auto a = c["params"].begin(); a != c["params"].end(); ++a)
        for (auto k = a.value().begin(); k != a.value().end(); ++k)
          params += fmt::format("{}{}.{} = {}", params.empty() ? "" : ", ", a.key(), k.key(), k.value().dump());
    rule = fmt::format("`{}`{} in place of communicative blocks (Algorithm 2), on the default's seeds",
                       c["algorithm"].get<std::string>(), params.empty() ? "" : " (" + params + ")");
  }
  out += fmt::format("{}, {} robots, {} runs a point, seed {}; targets: ", rule, c["robots"].get<int>(),
                     c["runs"].get<int>(), c["seed"].get<std::uint64_t>());
  for (std::size_t i = 0; i < shapes.size(); ++i)
    out += fmt::format("{}`{}` ({} cells; robot faults that strike once do so at step {})", i ? " and " : "", shapes[i],
                       c["targets"][shapes[i]]["cells"].get<int>(), c["targets"][shapes[i]]["fault_step"].get<int>());
  out += fmt::format(
      ". Every run of a target uses the same seeds at every rate (a fault draws from its own random streams), so "
      "two rates differ only by what the fault did. Invariants (Fig. 2 at every attachment, no gap, connected) "
      "were checked in every run: **{} violations** in all. Generated by {} in {:.0f} s.\n\n",
      s["violations"].get<std::int64_t>(), s["program"].get<std::string>(), s["wall_seconds"].get<double>());
  // the headline numbers
  out += "## Findings\n\n";
  for (const std::string& sh : shapes) {
    const nlohmann::json& lose = curve("lose_robots", sh);
    const nlohmann::json& freeze = curve("freeze_robots", sh);
    const nlohmann::json& fail = curve("robot_failure_rate", sh);
    const nlohmann::json& loss = curve("message_loss", sh);
    const nlohmann::json& jitter = curve("message_jitter", sh);
    const nlohmann::json& silent = curve("block_failure_rate", sh);
    out += fmt::format("* `{}` (fault-free mean {:.0f} steps):\n", sh, lose["baseline_steps"].get<double>());
    out += fmt::format(
        "  * **losing robots** mid-build: every run finished with up to a fraction **{}** of the robots lost at "
        "once; the survivors took {}x as long at {} lost. Losing every robot ends the run at once (\"every robot "
        "has failed\").\n",
        rate_text(lose["largest_rate_all_completed"]), rate_text(lose["time_ratio_below_all"], "?"),
        rate_text(lose["rate_below_all"]));
    out += fmt::format(
        "  * **freezing robots** mid-build (they stay as obstacles): {} of the runs finished with a fraction {} "
        "frozen, and half of them fail at a fraction of about **{}**; {}.\n",
        percent(freeze["completion_at_smallest_rate"].get<double>()), rate_text(freeze["smallest_rate"]),
        rate_text(freeze["rate_half_completed"], "(more than the largest measured)"), frozen_text(freeze));
    out += fmt::format(
        "  * **random robot failure** (a failed robot stops where it is; rates per robot and step): {}; half the "
        "runs fail at about **{}**; {}.\n",
        all_finished_text(fail), rate_text(fail["rate_half_completed"], "(more than the largest measured)"),
        frozen_text(fail));
    out += fmt::format(
        "  * **message loss** (links acknowledge and retransmit): {}; completion time doubles at a loss rate of "
        "**{}** (at {} it is {}x).\n",
        all_finished_text(loss), rate_text(loss["rate_time_doubles"], "(beyond the largest)"),
        rate_text(loss["largest_rate"]), rate_text(loss["time_ratio_at_largest_rate"], "?"));
    out += fmt::format(
        "  * **message jitter** (extra steps a hop, at most): {}; completion time doubles at a jitter of **{}** "
        "steps (at {} it is {}x).\n",
        all_finished_text(jitter), rate_text(jitter["rate_time_doubles"], "(beyond the largest)"),
        rate_text(jitter["largest_rate"]), rate_text(jitter["time_ratio_at_largest_rate"], "?"));
    out += fmt::format(
        "  * **silent blocks** (each attached block but the marker stops answering with this probability a step "
        "and is replaced by error correction; runs stop at {} steps): {}; half the runs fail at about **{}**; "
        "completion time doubles at a rate of **{}** (at {} it is {}x).\n",
        kBlockFailureMaxSteps, all_finished_text(silent),
        rate_text(silent["rate_half_completed"], "(more than the largest measured)"),
        rate_text(silent["rate_time_doubles"], "(beyond the largest)"), rate_text(silent["largest_rate"]),
        rate_text(silent["time_ratio_at_largest_rate"], "?"));
  }
  out += "\n";
  // one table per fault
  for (const FaultAxis& axis : fault_axes()) {
    out += fmt::format("## {}\n\n![{}](fig_{}.png)\n\n| rate |", axis.name, axis.name, axis.name);
    // silent blocks: how many fell silent and were replaced, per run
    const bool blocks = axis.param == "block_failure_rate";
    for (const std::string& sh : shapes) {
      out += fmt::format(" {} completed | {} mean steps | {} x fault-free |", sh, sh, sh);
      if (blocks) out += fmt::format(" {} blocks failed / replaced a run |", sh);
    }
    out += " not finished (why) |\n|---|";
    for (std::size_t i = 0; i < shapes.size(); ++i) out += blocks ? "---|---|---|---|" : "---|---|---|";
    out += "---|\n";
    for (const double rate : axis.rates) {
      out += fmt::format("| {} |", rate);
      std::string why;
      for (const std::string& sh : shapes)
        for (const nlohmann::json& p : s["points"])
          if (p["fault"] == axis.name && p["shape"] == sh && p["rate"].get<double>() == rate) {
            out += fmt::format(" {} ± {} |", percent(p["completion_rate"].get<double>()),
                               percent(p["completion_rate_stderr"].get<double>()));
            if (p["mean_steps"].is_null())
              out += " — | — |";
            else
              out += fmt::format(" {:.0f} ± {:.0f} | {:.2f} |", p["mean_steps"].get<double>(),
                                 p["mean_steps_stderr"].is_null() ? 0.0 : p["mean_steps_stderr"].get<double>(),
                                 p["time_ratio"].is_null() ? 0.0 : p["time_ratio"].get<double>());
            if (blocks)
              out += fmt::format(" {:.1f} / {:.1f} |", p["mean_failed_blocks"].get<double>(),
                                 p["mean_replaced_blocks"].get<double>());
            for (auto it = p["not_finished"].begin(); it != p["not_finished"].end(); ++it)
              why += fmt::format("{}{}: {} {}", why.empty() ? "" : "; ", sh, it.value().get<int>(), it.key());
          }
      out += fmt::format(" {} |\n", why.empty() ? "—" : why);
    }
    out += "\n";
  }
  out +=
      "Completion rates are shown ± their binomial standard error, mean steps (over the runs that finished) ± "
      "their standard error. faults.csv holds every run; summary.json every point; docs/faults.md the design.\n";
  return out;
}

}  // namespace swarmbuild::experiments
