#include "commands_experiments.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <utility>

#include "commands.hpp"
#include "swarmbuild/algorithms/parameters.hpp"
#include "swarmbuild/experiments/plugins.hpp"
#include "swarmbuild/experiments/reproduce.hpp"
#include "swarmbuild/experiments/sweep.hpp"
#include "swarmbuild/experiments/sweep_config.hpp"
#include "swarmbuild/experiments/sweep_folder.hpp"
#include "swarmbuild/io/shape_file.hpp"
#include "swarmbuild/output/text.hpp"
#include "swarmbuild/version.hpp"
#include "validators.hpp"

namespace swarmbuild::app {

namespace fs = std::filesystem;

namespace {

/// The folders make_out_dir created, removed again (those still empty, deepest first) unless
/// keep() is called: a command that is refused leaves no folder behind.
class MadeFolders {
 public:
  MadeFolders() = default;
  MadeFolders(const MadeFolders&) = delete;
  MadeFolders& operator=(const MadeFolders&) = delete;
  ~MadeFolders() {
    std::error_code ec;
    for (const fs::path& dir : made_) fs::remove(dir, ec);
  }
  void keep() { made_.clear(); }
  std::vector<fs::path> made_;
};

/// Makes the output folder (and its parents), or says why it cannot be; `made` learns which
/// folders were new.
bool make_out_dir(const std::string& out, std::string& error, MadeFolders* made = nullptr) {
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) {
    error = "--out: " + out + " exists and is not a folder";
    return false;
  }
  if (made != nullptr)
    for (fs::path p = fs::absolute(out, ec).lexically_normal(); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
      made->made_.push_back(p);
      if (p == p.parent_path()) break;
    }
  fs::create_directories(out, ec);
  if (ec) {
    error = "--out: cannot create folder " + out + ": " + ec.message();
    return false;
  }
  if (::access(out.c_str(), W_OK) != 0) {
    error = "--out: cannot write into " + out;
    return false;
  }
  return true;
}

/// The plotting script: $SWARMBUILD_SCRIPTS, or where `cmake --install` put it beside the
/// binary (<prefix>/share/swarmbuild/scripts), or scripts/ of the source tree this binary was
/// built from. Never the current folder: a program is not run from wherever the user stands.
std::string find_script(const char* name) {
  std::vector<fs::path> candidates;
  if (const char* dir = std::getenv("SWARMBUILD_SCRIPTS")) candidates.emplace_back(fs::path(dir) / name);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(exe.parent_path().parent_path() / "share" / "swarmbuild" / "scripts" / name);
  candidates.push_back(fs::path(SWARMBUILD_BUILD_SCRIPTS_DIR) / name);
  for (const fs::path& p : candidates)
    if (fs::is_regular_file(p, ec)) return p.string();
  return {};
}

/// Runs /usr/bin/python3 (or $SWARMBUILD_PYTHON) on `script` with `args`; true on success.
bool run_python(const std::string& script, const std::vector<std::string>& args, std::string& error) {
  const char* env = std::getenv("SWARMBUILD_PYTHON");
  const std::string python = env ? env : "/usr/bin/python3";
  std::vector<std::string> argv_s = {python, script};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    error = "cannot start " + python;
    return false;
  }
  if (pid == 0) {
    ::execv(python.c_str(), argv.data());
    std::fprintf(stderr, "error: cannot run %s\n", python.c_str());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      error = "lost track of " + python + " " + script;
      return false;
    }
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  error = python + " " + script + " failed (exit status " +
          std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)) + ")";
  return false;
}

/// Draws the figures in `out` with scripts/`name` unless `no_plots`: 0, or 1 after a warning
/// when the script cannot be found or fails (the data and the report are written either way).
int draw_figures(const char* name, const std::string& out, bool no_plots) {
  if (no_plots) return 0;
  const std::string script = find_script(name);
  std::string error;
  if (script.empty()) {
    std::fprintf(stderr, "warning: scripts/%s not found (set SWARMBUILD_SCRIPTS); figures not drawn\n", name);
    return 1;
  }
  if (!run_python(script, {out}, error)) {
    std::fprintf(stderr, "warning: figures not drawn: %s\n", error.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

using experiments::out_file;
using experiments::OutFile;

/// An --out folder that already holds a batch command's results (`marker`, not empty) is not
/// reused without --resume or --force; the message says so, as sweep's does. "" when it may be used.
std::string out_dir_taken(const std::string& out, const char* marker, const char* what, bool resume, bool force) {
  const fs::path file = fs::path(out) / marker;
  const OutFile there = out_file(file);
  if (there == OutFile::strange && !resume) return "--out: " + file.string() + ": cannot write: not a regular file";
  if (resume || force || there == OutFile::free) return {};
  return "--out: " + out + " already holds " + what + " (" + marker +
         "); --resume finishes those runs (same options), --force replaces them";
}

/// What a batch command's shared options say in its help.
struct BatchHelp {
  const char* out;
  const char* runs;
  const char* quiet;
  const char* seed;
};

/// The options `reproduce` and `faults` share: where they write, how many runs, on how many
/// threads, resuming, quiet, without plots, and the base seed (`run` their options).
template <class RunOptions>
void add_batch_options(CLI::App& cmd, RunOptions& run, bool& quiet, bool& no_plots, bool& force,
                       const BatchHelp& help) {
  cmd.add_option("--out", run.out, help.out)->required()->check(non_empty());
  cmd.add_option("--runs", run.runs, help.runs)->check(CLI::Range(1, 100'000))->capture_default_str();
  cmd.add_option("--threads", run.threads, "Worker threads (0: every core); results do not depend on it")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  cmd.add_flag("--resume", run.resume, "Keep the runs already recorded in --out and run only the missing ones");
  cmd.add_flag("--force", force,
               "Replace the results a non-empty --out already holds (without it, only --resume may use it)");
  cmd.add_flag("--quiet", quiet, help.quiet);
  cmd.add_flag("--no-plots", no_plots, "Write the data and the report but do not draw the figures");
  cmd.add_option("--seed", run.seed, help.seed)->check(decimal_u64())->capture_default_str();
}

void add_reproduce_options(CLI::App& cmd, ReproduceCliOptions& o) {
  add_batch_options(
      cmd, o.run, o.quiet, o.no_plots, o.force,
      {"Folder for the CSVs, figures, summary.json and REPORT.md", "Runs per experiment and condition (the paper: 100)",
       "No progress bar", "Base seed; each run's seed is a hash of it and the run"});
  cmd.add_option("--inert-algorithm", o.run.inert_algorithm,
                 "The registered algorithm that plays Algorithm 1's role (inert blocks) in every figure, on that "
                 "role's seeds")
      ->capture_default_str();
  cmd.add_option("--communicative-algorithm", o.run.communicative_algorithm,
                 "The registered algorithm that plays Algorithm 2's role (communicative blocks) in every figure, on "
                 "that role's seeds")
      ->capture_default_str();
  add_algorithm_param_option(cmd, o.param_assignments);
  cmd.add_option("--dn-max-blocks", o.run.dn_max_blocks, "D(n) is measured for n = 1..this (Fig. 8)")
      ->check(CLI::Range(std::int64_t{2}, std::int64_t{1'000'000}))
      ->capture_default_str();
  cmd.add_option("--dn-radius", o.run.dn_radius, "Radius of the D(n) entry circle (the approach is fast-forwarded)")
      ->check(finite_range(1.0, 1e8))
      ->capture_default_str();
  cmd.add_option("--dn-approach", o.dn_approach,
                 "The D(n) robot's path to the structure: line (the simulator's), axis_first, larger_first or "
                 "random_manhattan")
      ->capture_default_str();
  cmd.add_option("--dn-target", o.dn_target,
                 "The communicative D(n) structure's target: unbounded, square:S, disc:R or a shape FILE (inert "
                 "structures grow without bound)")
      ->capture_default_str();
  cmd.add_option("--dn-fit-range", o.dn_fit_range, "Fit the D(n) exponent over n = A..B (A:B; default: every n)");
  cmd.add_option("--dn-sampling", o.run.dn_sampling, "The n the D(n) fit uses: every_n, or log (about 20 a decade)")
      ->capture_default_str();
  cmd.add_option("--approach-path", o.run.approach_path,
                 "Fig. 10/11 robots' path toward the marker: line, axis_first, larger_first or random_manhattan")
      ->capture_default_str();
  cmd.add_option(
         "--approach-cost", o.approach_cost,
         "Fig. 10/11: counted (the walk from the entry circle takes steps) or free (a robot starts at its first "
         "contact with the structure)")
      ->capture_default_str();
  cmd.add_option("--give-up-rule", o.run.give_up_rule,
                 "Fig. 10/11: how a blocked robot gives up: linear, fixed or ahead_blocked (§4.1; docs/reproduce.md)")
      ->capture_default_str();
  cmd.add_option("--inert-fence", o.run.inert_fence,
                 "Fig. 10/11, inert blocks: a left corner outside the fence counts as passed, or is ignored")
      ->capture_default_str();
  cmd.add_option("--reenter", o.run.reenter,
                 "Fig. 10/11: where a robot that gave up comes back in: new_point or same_point (docs/reproduce.md)")
      ->capture_default_str();
  cmd.add_option("--update-order", o.run.update_order,
                 "Fig. 10/11: how robots act within a step: sequential_random or synchronous (docs/reproduce.md)")
      ->capture_default_str();
  cmd.add_option("--sites-definition", o.run.sites_definition,
                 "What Fig. 11's claims count as an available site: granted, occupied or segments")
      ->capture_default_str();
  cmd.add_option("--claim8-reading", o.run.claim8_reading, "Claim 8 (more than twice as fast): every_n or mean_over_n")
      ->capture_default_str();
  cmd.add_flag("--sensitivity", o.run.sensitivity,
               "Also run every unstated choice's options against the default: sensitivity.csv and REPORT.md's "
               "sensitivity section");
  cmd.add_option("--dn-approach-runs", o.run.dn_approach_runs, "Runs of D(n) with the other approach (dn_approach.csv)")
      ->check(CLI::Range(1, 100'000))
      ->capture_default_str();
  cmd.add_option("--large-n-max-blocks", o.run.large_n_max_blocks,
                 "The large-N growth of communicative blocks stops past this many blocks (Fig. 9)")
      ->check(CLI::Range(std::int64_t{10}, std::int64_t{10'000'000}))
      ->capture_default_str();
  cmd.add_option("--large-n-inert-max-blocks", o.run.large_n_inert_max_blocks,
                 "The large-N growth of inert blocks stops past this many blocks (Fig. 9)")
      ->check(CLI::Range(std::int64_t{10}, std::int64_t{10'000'000}))
      ->capture_default_str();
  cmd.add_option("--large-n-runs", o.run.large_n_runs, "Runs of the large-N growth (at most --runs)")
      ->check(CLI::Range(1, 100'000))
      ->capture_default_str();
  cmd.add_flag("--mpi", o.mpi,
               "Run over the ranks of an MPI job (implied under mpirun; docs/cluster.md); one rank alone without "
               "mpirun");
  cmd.add_option("--give-up-steps", o.run.give_up_steps,
                 "Fig. 10/11: a robot blocked k steps gives up with probability min(1, k/this) a step (§4.1); 0: it "
                 "waits for ever")
      ->check(finite_range(0.0, 1e12))
      ->capture_default_str();
}

void add_faults_options(CLI::App& cmd, FaultsCliOptions& o) {
  add_batch_options(
      cmd, o.run, o.quiet, o.no_plots, o.force,
      {"Folder for faults.csv, the figures, summary.json and REPORT.md", "Runs per fault, rate and target",
       "No progress bar and no closing lines", "Base seed; each run's seed is a hash of it, the target and the run"});
  cmd.add_option("--algorithm", o.run.algorithm,
                 "The registered algorithm every run uses, on the same seeds as the default's (the silent-block "
                 "fault needs one that repairs)")
      ->capture_default_str();
  add_algorithm_param_option(cmd, o.param_assignments);
}

int command_faults(const FaultsCliOptions& c) {
  experiments::FaultSweepOptions o = c.run;
  // the rule first, so that a parameter of an unknown one is not blamed for it
  if (std::string problem = experiments::role_algorithm_problem("--algorithm", o.algorithm); !problem.empty())
    return fail(output::one_line(problem));
  world::Params given;
  for (const std::string& assignment : c.param_assignments)
    if (std::string problem = algorithms::set_algorithm_param_text(given, assignment); !problem.empty())
      return fail("--param " + output::one_line(problem));
  o.algorithm_params = given.algorithm_params;
  if (std::string problem = experiments::fault_sweep_problem(o); !problem.empty())
    return fail(output::one_line(problem));
  o.progress = !c.quiet && ::isatty(STDERR_FILENO) != 0;
  o.version = std::string(swarmbuild::version());
  // another run's results are not replaced without a word
  if (const std::string taken = out_dir_taken(o.out, "manifest.json", "the results of faults", o.resume, c.force);
      !taken.empty())
    return fail(taken);
  std::string error;
  MadeFolders made;
  if (!make_out_dir(o.out, error, &made)) return fail(error);
  experiments::FaultSweepResult r;
  try {
    r = experiments::run_fault_sweep(o);
  } catch (const experiments::SweepError& e) {
    return fail(e.what());
  } catch (const std::exception& e) {
    return fail(std::string("faults: ") + e.what());
  }
  made.keep();
  const int status = draw_figures("plot_faults.py", o.out, c.no_plots);
  if (!c.quiet) {
    const auto& s = r.summary;
    for (auto it = s["curves"]["lose_robots"].begin(); it != s["curves"]["lose_robots"].end(); ++it) {
      const auto& loss = s["curves"]["message_loss"][it.key()];
      std::printf(
          "%s: every run finished with up to %s of the robots lost; completion time doubles at message loss %s\n",
          it.key().c_str(), it.value()["largest_rate_all_completed"].dump().c_str(),
          loss["rate_time_doubles"].is_null() ? "(never, up to 0.9)" : loss["rate_time_doubles"].dump().c_str());
    }
    std::printf("wrote %s (REPORT.md, faults.csv, summary.json%s) in %.1f s; %lld invariant violations\n",
                o.out.c_str(), status == 0 && !c.no_plots ? ", figures" : "", s["wall_seconds"].get<double>(),
                static_cast<long long>(s["violations"].get<std::int64_t>()));
  }
  return status;
}

void add_sweep_options(CLI::App& cmd, SweepCliOptions& o) {
  cmd.add_option("CONFIG", o.config, "Sweep config (TOML; docs/reproduce.md, examples/sweeps/)")->required();
  cmd.add_option("--out", o.out, "Folder for results.csv and sweep.json")->check(non_empty());
  cmd.add_option(
         "--set", o.set,
         "Override the config: KEY=VALUE (runs, seed, series, series_every, a target or a parameter; a list like "
         "robots=[1,5] sweeps it); repeatable")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd.add_option("--param", o.params,
                 "Override the config: an algorithm's own parameter, NAME.KEY=VALUE (hesitant.p=0.5, or a list like "
                 "hesitant.p=[0.1,1] sweeps it); repeatable")
      ->type_name("NAME.KEY=VALUE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd.add_flag("--dry-run", o.dry_run, "List the grid's points and the run count, and run nothing");
  cmd.add_flag("--force", o.force,
               "Replace the results a non-empty --out already holds (without it, only --resume may use it)");
  cmd.add_option("--threads", o.threads, "Worker threads (0: every core); results do not depend on it")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  cmd.add_flag("--resume", o.resume, "Keep the runs already recorded in --out and run only the missing ones");
  cmd.add_flag("--quiet", o.quiet, "No progress bar");
  cmd.add_option("--shard", o.shard,
                 "Run only the I-th of K slices of the runs (I/K, 1-based), for job arrays; swarmbuild merge joins "
                 "them (docs/cluster.md)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            experiments::Shard shard;
            const std::string problem = experiments::parse_shard(text, shard);
            // CLI11 names the option itself
            return problem.empty() ? problem : problem.substr(problem.find(": ") + 2);
          },
          "I/K"));
  cmd.add_flag("--mpi", o.mpi,
               "Run over the ranks of an MPI job (implied under mpirun; docs/cluster.md); one rank alone without "
               "mpirun");
}

void add_merge_options(CLI::App& cmd, MergeCliOptions& o) {
  cmd.add_option("OUT", o.out, "Folder for the joined results.csv and sweep.json")->required()->check(non_empty());
  cmd.add_option("SHARD_DIR", o.shards, "The --out folders of all K shards of one sweep (sweep --shard I/K)")
      ->required();
  cmd.add_flag("--force", o.force, "Replace the results OUT already holds");
}

std::string resolve_reproduce(const ReproduceCliOptions& c, experiments::ReproduceOptions& o) {
  o = c.run;
  if (!experiments::parse_approach(c.dn_approach, o.dn_approach))
    return "--dn-approach: unknown approach '" + c.dn_approach +
           "' (known: line, axis_first, larger_first, random_manhattan)";
  if (const std::string problem = experiments::parse_dn_target(c.dn_target, io::load_valid_shape, o.dn_target);
      !problem.empty())
    return "--dn-target: " + problem;
  if (!c.dn_fit_range.empty())
    if (const std::string problem =
            experiments::parse_fit_range(c.dn_fit_range, o.dn_max_blocks, o.dn_fit_min, o.dn_fit_max);
        !problem.empty())
      return problem;
  if (c.approach_cost != "counted" && c.approach_cost != "free")
    return "--approach-cost: unknown cost '" + c.approach_cost + "' (known: counted, free)";
  o.free_approach = c.approach_cost == "free";
  // the roles' algorithms first, so that a parameter of an unknown one is not blamed for it
  for (const auto& [option, name] : {std::pair{"--inert-algorithm", &o.inert_algorithm},
                                     std::pair{"--communicative-algorithm", &o.communicative_algorithm}})
    if (std::string problem = experiments::role_algorithm_problem(option, *name); !problem.empty())
      return output::one_line(problem);
  world::Params given;
  for (const std::string& assignment : c.param_assignments)
    if (std::string problem = algorithms::set_algorithm_param_text(given, assignment); !problem.empty())
      return "--param " + output::one_line(problem);
  o.algorithm_params = given.algorithm_params;
  return experiments::reproduce_options_problem(o);
}

std::string reproduce_problem(const ReproduceCliOptions& c) {
  experiments::ReproduceOptions scratch;
  return resolve_reproduce(c, scratch);
}

namespace {

/// Starts the MPI job a command runs in under mpirun or with --mpi (null when neither); on
/// failure returns false with the exit status in `status` (only rank 0 says why).
bool join_cluster(bool mpi, const char* command, const ClusterFactory& start_cluster, std::unique_ptr<Cluster>& cluster,
                  int& status) {
  if (!mpi && !started_by_mpi_launcher()) return true;
  std::string error;
  if (!start_cluster) error = no_mpi_message(mpi ? "--mpi" : std::string(command) + " under mpirun");
  if (error.empty()) cluster = start_cluster(error);
  if (cluster) return true;
  status = launcher_rank() == 0 ? fail(error) : 2;
  return false;
}

int reproduce_main(const ReproduceCliOptions& c, experiments::JobExecutor* executor) {
  experiments::ReproduceOptions o;
  if (const std::string problem = resolve_reproduce(c, o); !problem.empty()) return fail(problem);
  o.executor = executor;
  o.progress = !c.quiet && ::isatty(STDERR_FILENO) != 0;
  o.version = std::string(swarmbuild::version());
  // another run's results are not replaced without a word
  if (const std::string taken = out_dir_taken(o.out, "manifest.json", "the results of reproduce", o.resume, c.force);
      !taken.empty())
    return fail(taken);
  std::string error;
  MadeFolders made;
  if (!make_out_dir(o.out, error, &made)) return fail(error);
  experiments::ReproduceResult r;
  try {
    r = experiments::reproduce(o);
  } catch (const experiments::SweepError& e) {
    return fail(e.what());
  } catch (const std::exception& e) {
    return fail(std::string("reproduce: ") + e.what());
  }
  made.keep();
  const int status = draw_figures("plot_reproduce.py", o.out, c.no_plots);
  if (!c.quiet) {
    const auto& s = r.summary;
    std::printf("D(n) exponent: inert %.3f ± %.3f, communicative %.3f ± %.3f (paper 0.994 ± 0.002, 0.61 ± 0.02)\n",
                s["dn_exponent"]["inert"].get<double>(), s["dn_exponent_stderr"]["inert"].get<double>(),
                s["dn_exponent"]["communicative"].get<double>(),
                s["dn_exponent_stderr"]["communicative"].get<double>());
    std::printf("large-N exponent: inert %.3f, communicative %.3f (paper 1, 1/2)\n",
                s["large_n_exponent"]["inert"].get<double>(), s["large_n_exponent"]["communicative"].get<double>());
    std::printf("wrote %s (REPORT.md, summary.json, CSVs%s) in %.1f s\n", o.out.c_str(),
                status == 0 && !c.no_plots ? ", figures" : "", s["wall_seconds"].get<double>());
  }
  return status;
}

}  // namespace

int command_reproduce(const ReproduceCliOptions& c, const ClusterFactory& start_cluster) {
  std::unique_ptr<Cluster> cluster;
  int status = 0;
  if (!join_cluster(c.mpi, "reproduce", start_cluster, cluster, status)) return status;
  if (cluster && cluster->rank() != 0) {
    // another rank: the same runs, built from the same options; rank 0 writes every file
    if (const std::string problem = reproduce_problem(c); !problem.empty()) return cluster->refuse(problem);
    experiments::ReproduceOptions o;
    (void)resolve_reproduce(c, o);
    return cluster->serve(experiments::reproduce_tables(o));
  }
  status = reproduce_main(c, cluster ? &cluster->executor() : nullptr);
  if (cluster) cluster->finish();
  return status;
}

std::string sweep_problem(const SweepCliOptions& c) {
  // --param names an algorithm's own parameter: ALGORITHM.KEY before its '='
  for (const std::string& item : c.params) {
    const std::size_t eq = item.find('=');
    const std::size_t dot = item.find('.');
    if (eq == std::string::npos || dot == 0 || dot == std::string::npos || dot + 1 >= eq)
      return "--param " + output::one_line(item) + ": expected ALGORITHM.KEY=VALUE, like hesitant.p=0.5";
  }
  experiments::Shard shard;
  if (!c.shard.empty()) return experiments::parse_shard(c.shard, shard);
  return {};
}

namespace {

/// The sweep config of `c`, with --set and then --param over the file; a problem with a --param
/// value is named by --param.
experiments::SweepConfig load_sweep(const SweepCliOptions& c, experiments::SweepTargets targets) {
  std::vector<std::string> overrides = c.set;
  overrides.insert(overrides.end(), c.params.begin(), c.params.end());
  try {
    return experiments::load_sweep_config(c.config, io::load_valid_shape, overrides, targets);
  } catch (const experiments::ConfigError& e) {
    const std::string what = e.what();
    for (const std::string& item : c.params)
      if (const std::string at = "--set " + output::one_line(item) + ":"; what.rfind(at, 0) == 0)
        throw experiments::ConfigError("--param " + what.substr(6));
    throw;
  }
}

using experiments::remove_unwritten_series;
using experiments::sweep_series_files;

int sweep_main(const SweepCliOptions& c, experiments::JobExecutor* executor) {
  experiments::Shard shard;
  if (const std::string problem = sweep_problem(c); !problem.empty()) return fail(problem);
  if (!c.shard.empty()) (void)experiments::parse_shard(c.shard, shard);
  experiments::SweepConfig cfg;
  try {
    // a dry run lists the points: their targets are checked, not kept (docs/performance.md)
    cfg = load_sweep(c, c.dry_run ? experiments::SweepTargets::check_only : experiments::SweepTargets::build);
  } catch (const experiments::ConfigError& e) {
    return fail(e.what());
  }
  if (c.dry_run) {
    // one line a point: its index, its grid values and its target; then the totals
    for (std::size_t p = 0; p < cfg.points.size(); ++p) {
      std::string line = "point " + std::to_string(p) + ":";
      for (std::size_t k = 0; k < cfg.grid_keys.size(); ++k)
        line += " " + cfg.grid_keys[k] + "=" + cfg.points[p].values[k];
      line += " (" + cfg.points[p].target_name + ")";
      std::printf("%s\n", line.c_str());
    }
    std::printf("%zu points x %d runs = %zu runs\n", cfg.points.size(), cfg.runs,
                cfg.points.size() * static_cast<std::size_t>(cfg.runs));
    return 0;
  }
  if (c.out.empty()) return fail("sweep: --out DIR is required (or --dry-run)");
  // another sweep's results are not replaced without a word
  if (const std::string taken = experiments::sweep_folder_problem(c.out, c.resume, c.force); !taken.empty())
    return fail(taken);
  std::string error;
  MadeFolders made;
  if (!make_out_dir(c.out, error, &made)) return fail(error);
  // the series files of the sweep this one replaces, removed once the new results are in place
  const std::vector<fs::path> old_series = c.resume ? std::vector<fs::path>{} : sweep_series_files(c.out);
  experiments::SweepOptions so;
  so.threads = c.threads;
  so.resume = c.resume;
  so.progress = !c.quiet && ::isatty(STDERR_FILENO) != 0;
  so.label = "sweep";
  so.executor = executor;
  try {
    experiments::run_config_sweep(cfg, c.out, so, std::string(swarmbuild::version()), shard);
  } catch (const experiments::SweepError& e) {
    return fail(e.what());
  } catch (const std::exception& e) {
    return fail(std::string("sweep: ") + e.what());
  }
  made.keep();
  remove_unwritten_series(old_series, cfg, shard, c.out);
  if (!c.quiet) {
    if (shard.given)
      std::printf("sweep: shard %d/%d of %zu points x %d runs into %s/results.csv\n", shard.index, shard.count,
                  cfg.points.size(), cfg.runs, c.out.c_str());
    else
      std::printf("sweep: %zu points x %d runs into %s/results.csv\n", cfg.points.size(), cfg.runs, c.out.c_str());
  }
  return 0;
}

}  // namespace

int command_sweep(const SweepCliOptions& c, const ClusterFactory& start_cluster) {
  // a dry run lists the grid once: on rank 0, without MPI
  if (c.dry_run) return launcher_rank() == 0 ? sweep_main(c, nullptr) : 0;
  // the config's plug-ins before MPI starts its threads (a plug-in is tried in a forked child)
  if (const std::string problem = experiments::load_config_plugins(c.config); !problem.empty())
    return launcher_rank() == 0 ? fail(problem) : 2;
  std::unique_ptr<Cluster> cluster;
  int status = 0;
  if (!join_cluster(c.mpi, "sweep", start_cluster, cluster, status)) return status;
  if (cluster && cluster->rank() != 0) {
    // another rank: the same runs, built from the same config; rank 0 writes every file
    experiments::Shard shard;
    if (const std::string problem = sweep_problem(c); !problem.empty()) return cluster->refuse(problem);
    if (!c.shard.empty()) (void)experiments::parse_shard(c.shard, shard);
    if (c.out.empty()) return cluster->refuse("sweep: --out DIR is required");
    try {
      const experiments::SweepConfig cfg = load_sweep(c, experiments::SweepTargets::build);
      return cluster->serve({experiments::config_sweep_table(cfg, c.out, shard)});
    } catch (const experiments::ConfigError& e) {
      return cluster->refuse(e.what());
    }
  }
  status = sweep_main(c, cluster ? &cluster->executor() : nullptr);
  if (cluster) cluster->finish();
  return status;
}

int command_merge(const MergeCliOptions& c) {
  {
    const fs::path csv = fs::path(c.out) / "results.csv";
    const OutFile there = out_file(csv);
    if (there == OutFile::strange) return fail("merge: " + csv.string() + ": cannot write: not a regular file");
    if (!c.force && there == OutFile::results)
      return fail("merge: " + c.out + " already holds a sweep's results (results.csv); --force replaces them");
  }
  std::string error;
  MadeFolders made;
  if (!make_out_dir(c.out, error, &made)) return fail(error);
  try {
    experiments::merge_sweep_shards(c.out, c.shards);
  } catch (const experiments::SweepError& e) {
    return fail(e.what());
  } catch (const std::exception& e) {
    return fail(std::string("merge: ") + e.what());
  }
  made.keep();
  return 0;
}

}  // namespace swarmbuild::app
