#include "swarmbuild/experiments/reproduce.hpp"

#include <chrono>
#include <filesystem>

#include <fmt/format.h>

#include "reproduce_detail.hpp"
#include "swarmbuild/experiments/large_n.hpp"
#include "swarmbuild/experiments/manifest.hpp"
#include "swarmbuild/experiments/seeds.hpp"
#include "swarmbuild/experiments/square_build.hpp"
#include "swarmbuild/output/files.hpp"
#include "text_files.hpp"

namespace swarmbuild::experiments {

namespace {

using detail::path_in;

/// The study compares the paper's two algorithms by their roles, "inert" and "communicative":
/// the keys, the rows and the seeds name the role, the runs use the algorithm that plays it
/// (ReproduceOptions::inert_algorithm, communicative_algorithm).
using Algorithm = std::string;
const std::string kInert = detail::kInertRole;
const std::string kAlgorithms[] = {kInert, detail::kCommunicativeRole};

int large_n_runs(const ReproduceOptions& o) { return std::max(1, std::min(o.runs, o.large_n_runs)); }

/// D(n) with the robots' approach `approach`: dn.csv (the main one), dn_approach.csv or a
/// sensitivity variant's dn.csv (`path`), for the algorithms `algorithms`.
Table dn_table(const ReproduceOptions& o, const std::string& path, const char* experiment, Approach approach, int runs,
               const std::vector<Algorithm>& algorithms = {kAlgorithms[0], kAlgorithms[1]}) {
  Table t{path, detail::kDnHeader, 2, {}};
  for (const Algorithm& a : algorithms)
    for (int run = 0; run < runs; ++run) {
      Job j;
      j.key = fmt::format("{},{}", a, run);
      // the axis-first approach grows inert blocks into a line: D ~ n/2, a quadratic run
      const double n = static_cast<double>(o.dn_max_blocks);
      j.cost = approach != Approach::line && a == kInert ? n * n / 200.0 : n * (a == kInert ? 4.0 : 8.0);
      j.expected_rows = static_cast<std::size_t>(o.dn_max_blocks);
      const std::uint64_t seed =
          run_seed(o.seed, experiment, fmt::format("algorithm={}", a), static_cast<std::uint64_t>(run));
      DnOptions d;
      d.algorithm = detail::role_algorithm(o, a);
      d.algorithm_params = detail::role_algorithm_params(o, d.algorithm);
      d.max_blocks = o.dn_max_blocks;
      d.radius = o.dn_radius;
      d.approach = approach;
      // inert structures grow without bound (the paper's D(n)), whichever rule plays the role
      if (a != kInert) d.target = o.dn_target.shape;
      j.run = [d, seed, key = j.key] {
        const std::vector<DnSample> samples = measure_dn(d, seed);
        std::string rows;
        rows.reserve(samples.size() * 24);
        for (const DnSample& s : samples) rows += fmt::format("{},{},{},{},{}\n", key, s.n, s.d, s.width, s.height);
        return rows;
      };
      t.jobs.push_back(std::move(j));
    }
  return t;
}

Approach other_approach(Approach a) { return a == Approach::line ? Approach::axis_first : Approach::line; }
int approach_runs(const ReproduceOptions& o) { return std::max(1, std::min(o.runs, o.dn_approach_runs)); }

Table large_n_table(const ReproduceOptions& o) {
  Table t{path_in(o.out, "large_n.csv"), detail::kLargeNHeader, 2, {}};
  for (const Algorithm& a : kAlgorithms)
    for (int run = 0; run < large_n_runs(o); ++run) {
      Job j;
      j.key = fmt::format("{},{}", a, run);
      const std::int64_t max = a == kInert ? o.large_n_inert_max_blocks : o.large_n_max_blocks;
      j.cost =
          a == kInert ? static_cast<double>(max) * static_cast<double>(max) / 2000.0 : static_cast<double>(max) * 2.0;
      const std::uint64_t seed =
          run_seed(o.seed, "large_n", fmt::format("algorithm={}", a), static_cast<std::uint64_t>(run));
      j.run = [alg = detail::role_algorithm(o, a),
               params = detail::role_algorithm_params(o, detail::role_algorithm(o, a)), seed, max, key = j.key] {
        std::string rows;
        for (const LargeNStep& s : large_n_growth(alg, max, seed, nullptr, params))
          rows += fmt::format("{},{},{},{},{}\n", key, s.step, s.sites, s.attached, s.blocks);
        return rows;
      };
      t.jobs.push_back(std::move(j));
    }
  return t;
}

SquareBuild square_build(const ReproduceOptions& o, const Algorithm& a, int robots) {
  SquareBuild b;
  b.algorithm = detail::role_algorithm(o, a);
  b.algorithm_params = detail::role_algorithm_params(o, b.algorithm);
  b.robots = robots;
  b.side = o.side;
  b.give_up_steps = o.give_up_steps;
  b.stall_steps = o.stall_steps;
  b.approach_path = o.approach_path;
  b.give_up_rule = o.give_up_rule;
  b.inert_fence = o.inert_fence;
  b.reenter = o.reenter;
  b.update_order = o.update_order;
  b.free_approach = o.free_approach;
  return b;
}

/// A rough cost: robot turns, more for crowded inert builds, which may gridlock.
double square_cost(const Algorithm& a, int robots) {
  const double base = a == kInert ? 14000.0 : 10000.0;
  const double crowd = a == kInert && robots >= 50 ? 4.0 : 1.0;
  return base * crowd * (1.0 + 0.02 * robots);
}

Table robots_table(const ReproduceOptions& o, const std::string& path) {
  Table t{path, detail::kRobotsHeader, 3, {}};
  for (const Algorithm& a : kAlgorithms)
    for (const int n : o.robot_counts)
      for (int run = 0; run < o.runs; ++run) {
        Job j;
        j.key = fmt::format("{},{},{}", a, n, run);
        j.cost = square_cost(a, n) / 1000.0;
        j.expected_rows = 1;
        const std::uint64_t seed =
            run_seed(o.seed, "robots", fmt::format("algorithm={};robots={}", a, n), static_cast<std::uint64_t>(run));
        j.run = [b = square_build(o, a, n), seed, key = j.key] {
          const SquareBuildResult r = run_square_build(b, seed);
          return fmt::format("{},{},{},{},{},{},{},{},{:.4f}\n", key, seed, r.summary.steps,
                             r.summary.completed ? 1 : 0, r.gridlocked ? 1 : 0, r.summary.structure_blocks,
                             r.robot_steps, r.summary.give_ups, r.summary.mean_perimeter_distance);
        };
        t.jobs.push_back(std::move(j));
      }
  return t;
}

Table sites_table(const ReproduceOptions& o, const std::string& path) {
  Table t{path, detail::kSitesHeader, 3, {}};
  for (const Algorithm& a : kAlgorithms)
    for (const int n : o.sites_robots)
      for (int run = 0; run < o.runs; ++run) {
        Job j;
        j.key = fmt::format("{},{},{}", a, n, run);
        j.cost = square_cost(a, n) / 500.0;
        const std::uint64_t seed =
            run_seed(o.seed, "sites", fmt::format("algorithm={};robots={}", a, n), static_cast<std::uint64_t>(run));
        const std::int64_t every = std::max<std::int64_t>(1, o.sites_scaled_every / std::max(1, n));
        j.run = [b = square_build(o, a, n), seed, every, n, key = j.key] {
          SitesRecorder recorder(every);
          sim::Observer* observers[] = {&recorder};
          (void)run_square_build(b, seed, observers);
          std::string rows;
          for (std::size_t i = 0; i < recorder.samples().size(); ++i) {
            const auto& [step, sites] = recorder.samples()[i];
            const SiteCounts& c = recorder.counts()[i];
            rows += fmt::format("{},{},{},{},{},{}\n", key, step, step * n, sites, c.occupied, c.segments);
          }
          return rows;
        };
        t.jobs.push_back(std::move(j));
      }
  return t;
}

/// Fig. 9's diagrams: the cells of the first `steps` steps of large-N run 0, with the step that
/// placed each (0 for the marker). Small, deterministic, and written whole.
std::string large_n_cells(const ReproduceOptions& o, int steps) {
  struct Recorder final : sim::Observer {
    std::string rows;
    std::string alg;
    void on_attach(const world::Scenario& /*sc*/, const world::World& w, world::RobotId /*r*/,
                   lattice::Cell c) override {
      rows += fmt::format("{},{},{},{}\n", alg, c.x, c.y, w.step);
    }
  };
  std::string out = "algorithm,x,y,step\n";
  for (const Algorithm& a : kAlgorithms) {
    Recorder rec;
    rec.alg = a;
    rec.rows = fmt::format("{},0,0,0\n", rec.alg);
    // the growth's first steps: stop once `steps` steps are done
    const std::int64_t cap = a == kInert ? 1 + 4 * steps : 1 + 2 * steps * (steps + 1);
    const std::string& alg = detail::role_algorithm(o, a);
    (void)large_n_growth(alg, cap, run_seed(o.seed, "large_n", fmt::format("algorithm={}", a), 0), &rec,
                         detail::role_algorithm_params(o, alg));
    out += rec.rows;
  }
  return out;
}

}  // namespace

nlohmann::json conditions_json(const ReproduceOptions& o) {
  nlohmann::json c;
  c["runs"] = o.runs;
  c["seed"] = o.seed;
  c["dn_max_blocks"] = o.dn_max_blocks;
  c["dn_radius"] = o.dn_radius;
  c["dn_approach"] = to_string(o.dn_approach);
  c["dn_other_approach"] = to_string(other_approach(o.dn_approach));
  c["dn_other_approach_runs"] = approach_runs(o);
  c["large_n_max_blocks"] = o.large_n_max_blocks;
  c["large_n_inert_max_blocks"] = o.large_n_inert_max_blocks;
  c["large_n_runs"] = large_n_runs(o);
  c["side"] = o.side;
  c["robot_counts"] = o.robot_counts;
  c["sites_robots"] = o.sites_robots;
  c["give_up_steps"] = o.give_up_steps;
  c["stall_steps"] = o.stall_steps;
  c["sites_scaled_every"] = o.sites_scaled_every;
  c["attach_time"] = 1;
  c["message_delay"] = 1;
  c["dn_target"] = o.dn_target.text;
  c["dn_fit_range"] = fmt::format("{}:{}", o.dn_fit_min, o.dn_fit_max > 0 ? o.dn_fit_max : o.dn_max_blocks);
  c["dn_sampling"] = o.dn_sampling;
  c["approach_path"] = o.approach_path;
  c["give_up_rule"] = o.give_up_rule;
  c["inert_fence"] = o.inert_fence;
  c["reenter"] = o.reenter;
  c["update_order"] = o.update_order;
  c["approach_cost"] = o.free_approach ? "free" : "counted";
  c["sites_definition"] = o.sites_definition;
  c["claim8_reading"] = o.claim8_reading;
  c["sensitivity"] = o.sensitivity;
  if (o.sensitivity) c["sensitivity_dn_runs"] = std::max(1, std::min(o.runs, o.sensitivity_dn_runs));
  detail::roles_to_json(o, c);
  return c;
}

std::vector<Table> reproduce_tables(const ReproduceOptions& o) {
  std::vector<Table> tables = {dn_table(o, path_in(o.out, "dn.csv"), "dn", o.dn_approach, o.runs), large_n_table(o),
                               robots_table(o, path_in(o.out, "robots.csv")),
                               sites_table(o, path_in(o.out, "sites.csv")),
                               dn_table(o, path_in(o.out, "dn_approach.csv"),
                                        other_approach(o.dn_approach) == Approach::line ? "dn_line" : "dn_axis_first",
                                        other_approach(o.dn_approach), approach_runs(o))};
  if (o.sensitivity)
    for (const SensitivityVariant& v : sensitivity_variants(o)) {
      const ReproduceOptions ov = detail::variant_options(o, v);
      const std::string dir = detail::variant_dir(o, v);
      std::vector<Algorithm> dn_algs;
      if (v.dn_inert) dn_algs.push_back(kAlgorithms[0]);
      if (v.dn_communicative) dn_algs.push_back(kAlgorithms[1]);
      if (!dn_algs.empty())
        tables.push_back(dn_table(ov, dir + "/dn.csv", "dn", ov.dn_approach, detail::sensitivity_dn_runs(o), dn_algs));
      if (v.square) {
        tables.push_back(robots_table(ov, dir + "/robots.csv"));
        tables.push_back(sites_table(ov, dir + "/sites.csv"));
      }
    }
  return tables;
}

ReproduceResult reproduce(const ReproduceOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<Table> tables = reproduce_tables(o);
  // the manifest: conditions, version and every run's seed; a resume must match it
  nlohmann::json manifest = resumable_manifest(o.out, o.version, conditions_json(o), o.resume);
  const std::string manifest_path = experiments::manifest_path(o.out);
  manifest["seed_rule"] =
      "run_seed(base, experiment, params, run): splitmix64 mixes of the base seed with FNV-1a of the experiment "
      "name ('dn', 'large_n', 'robots', 'sites'), FNV-1a of the parameters ('algorithm=inert', "
      "'algorithm=inert;robots=5') and the run index (include/swarmbuild/experiments/seeds.hpp)";
  for (const Algorithm& a : kAlgorithms) {
    const std::string alg = a;
    for (int run = 0; run < o.runs; ++run) {
      const auto r = static_cast<std::uint64_t>(run);
      manifest["seeds"]["dn.csv"][alg + "," + std::to_string(run)] = run_seed(o.seed, "dn", "algorithm=" + alg, r);
      if (run < approach_runs(o))
        manifest["seeds"]["dn_approach.csv"][alg + "," + std::to_string(run)] =
            run_seed(o.seed, other_approach(o.dn_approach) == Approach::line ? "dn_line" : "dn_axis_first",
                     "algorithm=" + alg, r);
      if (run < large_n_runs(o))
        manifest["seeds"]["large_n.csv"][alg + "," + std::to_string(run)] =
            run_seed(o.seed, "large_n", "algorithm=" + alg, r);
      for (const int n : o.robot_counts)
        manifest["seeds"]["robots.csv"][fmt::format("{},{},{}", alg, n, run)] =
            run_seed(o.seed, "robots", fmt::format("algorithm={};robots={}", alg, n), r);
      for (const int n : o.sites_robots)
        manifest["seeds"]["sites.csv"][fmt::format("{},{},{}", alg, n, run)] =
            run_seed(o.seed, "sites", fmt::format("algorithm={};robots={}", alg, n), r);
    }
  }
  try {
    output::write_file_atomic(manifest_path, manifest.dump(1) + "\n");
  } catch (const output::OutputError& e) {
    throw SweepError(e.what());
  }

  SweepOptions so;
  so.threads = o.threads;
  so.resume = o.resume;
  so.progress = o.progress;
  so.label = "reproduce";
  so.executor = o.executor;
  if (o.sensitivity) {
    std::error_code mk;
    for (const SensitivityVariant& v : sensitivity_variants(o))
      std::filesystem::create_directories(detail::variant_dir(o, v), mk);
  }
  const std::vector<TableRows> done = run_sweep(tables, so);
  const detail::Rows rows{done[0].rows_by_job, done[1].rows_by_job, done[2].rows_by_job, done[3].rows_by_job,
                          done[4].rows_by_job};

  ReproduceResult result;
  result.summary = detail::summarise(o, rows);
  // the sensitivity study: each variant's rows where it reran an experiment, the default's elsewhere
  std::string sensitivity_md;
  std::string sensitivity_csv;
  if (o.sensitivity) {
    std::vector<detail::VariantClaims> judged;
    std::string free_trip;
    judged.push_back({"default", "default", detail::claims(o, result.summary)});
    std::size_t next = 5;
    for (const SensitivityVariant& v : sensitivity_variants(o)) {
      const ReproduceOptions ov = detail::variant_options(o, v);
      std::vector<std::string> dn = rows.dn;
      if (v.dn_inert || v.dn_communicative) {
        // the variant's runs for the algorithms it reran, the default's for the other
        const std::vector<std::string>& mine = done[next++].rows_by_job;
        std::vector<std::string> merged;
        for (const std::string& r : rows.dn) {
          const bool inert = r.rfind(kInert + ",", 0) == 0;
          if ((inert && !v.dn_inert) || (!inert && !v.dn_communicative)) merged.push_back(r);
        }
        merged.insert(merged.end(), mine.begin(), mine.end());
        dn = std::move(merged);
      }
      const std::vector<std::string>& robots = v.square ? done[next].rows_by_job : rows.robots;
      const std::vector<std::string>& sites = v.square ? done[next + 1].rows_by_job : rows.sites;
      if (v.square) next += 2;
      const detail::Rows vr{dn, rows.large_n, robots, sites, rows.dn_approach};
      // only what the variant changes is summarised again
      const bool dn_changed =
          v.dn_inert || v.dn_communicative || v.choice == "dn_fit_range" || v.choice == "dn_sampling";
      const nlohmann::json vs = detail::summarise_variant(ov, vr, result.summary, dn_changed, v.square);
      if (v.name == "approach_cost=free") free_trip = detail::trip_table(ov, vs);
      judged.push_back({v.choice, v.name, detail::claims(ov, vs)});
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    sensitivity_md = detail::sensitivity_markdown(o, judged, seconds, free_trip);
    sensitivity_csv = detail::sensitivity_csv(judged);
  }
  result.summary["program"] = "swarmbuild " + o.version;
  result.summary["conditions"] = conditions_json(o);
  std::size_t ran = 0;
  std::size_t resumed = 0;
  for (const TableRows& t : done) {
    ran += t.ran;
    resumed += t.resumed;
  }
  result.summary["jobs_run"] = ran;
  result.summary["jobs_resumed"] = resumed;
  result.summary["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string cells_path = path_in(o.out, "large_n_cells.csv");
  const std::string summary_path = path_in(o.out, "summary.json");
  const std::string report_path = path_in(o.out, "REPORT.md");
  // the closing files together or none of them
  try {
    output::Transaction outputs;
    output::write_file_atomic(cells_path, large_n_cells(o, 8));
    output::write_file_atomic(summary_path, result.summary.dump(2) + "\n");
    output::write_file_atomic(report_path, detail::report_markdown(o, result.summary, sensitivity_md));
    if (o.sensitivity) output::write_file_atomic(path_in(o.out, "sensitivity.csv"), sensitivity_csv);
    outputs.commit();
  } catch (const output::OutputError& e) {
    throw SweepError(e.what());
  }
  for (const Table& t : tables) result.files.push_back(t.path);
  result.files.push_back(manifest_path);
  result.files.push_back(cells_path);
  result.files.push_back(summary_path);
  result.files.push_back(report_path);
  if (o.sensitivity) result.files.push_back(path_in(o.out, "sensitivity.csv"));
  return result;
}

}  // namespace swarmbuild::experiments
