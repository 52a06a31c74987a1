// summary.json of `swarmbuild reproduce`: the statistics of §6, computed from the CSV rows.

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "reproduce_detail.hpp"
#include "swarmbuild/experiments/stats.hpp"
#include "swarmbuild/world/rng.hpp"

namespace swarmbuild::experiments::detail {

namespace {

using nlohmann::json;

const char* const kAlgorithmNames[] = {"inert", "communicative"};

double num(const std::string& s) { return std::strtod(s.c_str(), nullptr); }
long long whole(const std::string& s) { return std::strtoll(s.c_str(), nullptr, 10); }

/// Mean D at each n over the given runs (n = index + 1).
std::vector<double> mean_curve(const std::vector<std::vector<double>>& runs, const std::vector<std::size_t>& pick) {
  std::size_t len = 0;
  for (const std::size_t r : pick) len = std::max(len, runs[r].size());
  std::vector<double> sum(len, 0.0);
  std::vector<double> count(len, 0.0);
  for (const std::size_t r : pick)
    for (std::size_t i = 0; i < runs[r].size(); ++i) {
      sum[i] += runs[r][i];
      count[i] += 1.0;
    }
  for (std::size_t i = 0; i < len; ++i) sum[i] = count[i] > 0.0 ? sum[i] / count[i] : 0.0;
  return sum;
}

/// The power-law fit of mean D over n = first_n .. last_n (0: the largest), every n, or with
/// `log_spaced` only at about 20 n a decade (so each decade weighs the same).
LineFit fit_from(const std::vector<double>& mean, std::size_t first_n, std::size_t last_n = 0,
                 bool log_spaced = false) {
  std::vector<double> x;
  std::vector<double> y;
  const std::size_t last = last_n == 0 ? mean.size() : std::min(last_n, mean.size());
  std::size_t next = first_n;
  for (std::size_t n = std::max<std::size_t>(1, first_n); n <= last; ++n) {
    if (log_spaced) {
      if (n < next) continue;
      next = std::max(n + 1, static_cast<std::size_t>(std::ceil(static_cast<double>(n) * std::pow(10.0, 0.05))));
    }
    x.push_back(static_cast<double>(n));
    y.push_back(mean[n - 1]);
  }
  return fit_power_law(x, y);
}

/// The local exponent of y ~ x^k over each half-decade of x: the power-law fit over the points with
/// 10^(j/2) <= x <= 10^((j+1)/2), keyed "lo-hi" (the ends rounded: "1-3", "3-10", "10-32", "32-100", ..),
/// for every half-decade the points reach the end of, with at least three points in it.
json half_decade_slopes(const std::vector<double>& x, const std::vector<double>& y) {
  json out = json::object();
  double top = 0.0;
  for (const double v : x) top = std::max(top, v);
  for (int j = 0;; ++j) {
    const double lo = std::pow(10.0, j / 2.0);
    const double hi = std::pow(10.0, (j + 1) / 2.0);
    if (hi > top * (1.0 + 1e-12)) break;
    std::vector<double> wx;
    std::vector<double> wy;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i] >= lo * (1.0 - 1e-12) && x[i] <= hi * (1.0 + 1e-12)) {
        wx.push_back(x[i]);
        wy.push_back(y[i]);
      }
    const LineFit f = fit_power_law(wx, wy);
    if (f.points >= 3) out[fmt::format("{:.0f}-{:.0f}", lo, hi)] = f.slope;
  }
  return out;
}

/// The value at quantile q of `v` (linear between order statistics); 0 for none.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

/// The D(n) statistics, under keys beginning with `prefix` ("dn_" or "dn_other_").
void summarise_dn(const ReproduceOptions& o, const std::vector<std::string>& lines, const std::string& prefix, json& s,
                  bool bootstrap = true) {
  const auto key = [&prefix](const char* k) { return prefix + k; };
  for (const char* alg : kAlgorithmNames) {
    // D per run per n, and the structure's bounding box at the largest n
    std::map<long long, std::vector<double>> by_run;
    std::map<long long, double> aspect;
    std::map<long long, long long> last_n;
    for_each_row(lines, [&](const std::vector<std::string>& f) {
      if (f.size() < 6 || f[0] != alg) return;
      auto& v = by_run[whole(f[1])];
      const auto n = static_cast<std::size_t>(whole(f[2]));
      if (v.size() < n) v.resize(n, 0.0);
      v[n - 1] = num(f[3]);
      const double w = num(f[4]);
      const double h = num(f[5]);
      // the bounding box at the run's largest n (the largest n allowed, or a finite target's)
      if (static_cast<long long>(n) >= last_n[whole(f[1])] && w > 0 && h > 0) {
        last_n[whole(f[1])] = static_cast<long long>(n);
        aspect[whole(f[1])] = std::max(w, h) / std::min(w, h);
      }
    });
    std::vector<std::vector<double>> runs;
    for (auto& [run, v] : by_run) runs.push_back(std::move(v));
    std::vector<std::size_t> all(runs.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    const std::vector<double> mean = mean_curve(runs, all);
    // the fit range (--dn-fit-range), every n or log-spaced (dn_sampling)
    const auto fit_min = static_cast<std::size_t>(std::max<std::int64_t>(1, o.dn_fit_min));
    const auto fit_max = static_cast<std::size_t>(std::max<std::int64_t>(0, o.dn_fit_max));
    const bool log_spaced = o.dn_sampling == "log";
    const LineFit fit = fit_from(mean, fit_min, fit_max, log_spaced);
    s[key("exponent_every_n")][alg] = fit_from(mean, fit_min, fit_max, false).slope;
    s[key("exponent_log_spaced")][alg] = fit_from(mean, fit_min, fit_max, true).slope;
    // the local exponent over each octave of n: the curvature of log D against log n
    json octaves = json::object();
    for (std::size_t lo = 1; 2 * lo <= mean.size(); lo *= 2)
      octaves[fmt::format("{}-{}", lo, 2 * lo)] = fit_from(mean, lo, 2 * lo).slope;
    s[key("local_exponent")][alg] = octaves;
    // and over each half-decade of n (the window REPORT.md's large-N table uses too)
    std::vector<double> ns(mean.size());
    for (std::size_t i = 0; i < ns.size(); ++i) ns[i] = static_cast<double>(i + 1);
    s[key("local_exponent_half_decade")][alg] = half_decade_slopes(ns, mean);
    // the median and quartiles of D over runs at a few n
    json quart = json::object();
    for (const std::size_t n : {10, 100, 1000, 2000, 10000, 100000})
      if (n <= mean.size()) {
        std::vector<double> at_n;
        for (const auto& v : runs)
          if (v.size() >= n) at_n.push_back(v[n - 1]);
        quart[std::to_string(n)] = {quantile(at_n, 0.25), quantile(at_n, 0.5), quantile(at_n, 0.75)};
      }
    s[key("quartiles")][alg] = quart;
    s[key("exponent")][alg] = fit.slope;
    s[key("exponent_stderr")][alg] = fit.slope_stderr;
    s[key("fit_intercept_log10")][alg] = fit.intercept;
    s[key("fit_r_squared")][alg] = fit.r_squared;
    s[key("exponent_from_n_10")][alg] = mean.size() >= 10 ? fit_from(mean, 10).slope : 0.0;
    s[key("exponent_from_n_100")][alg] = mean.size() >= 100 ? fit_from(mean, 100).slope : 0.0;
    // the spread between runs: bootstrap over whole runs (200 resamples, fixed seed)
    // (and, from the same resamples, the spread of each half-decade's local exponent)
    world::Rng rng(20050101);
    std::vector<double> slopes;
    std::map<std::string, std::vector<double>> window_slopes;
    if (!bootstrap) {
      // a sensitivity variant: the spread between runs is the default's business
      for (const std::string& k :
           {key("exponent_bootstrap_stderr"), key("local_exponent_half_decade_bootstrap_stderr")})
        if (s.contains(k) && s[k].is_object()) s[k].erase(alg);
    } else if (runs.size() > 1) {
      for (int b = 0; b < 200; ++b) {
        std::vector<std::size_t> pick(runs.size());
        for (auto& p : pick) p = rng.below(static_cast<std::uint32_t>(runs.size()));
        const std::vector<double> resampled = mean_curve(runs, pick);
        slopes.push_back(fit_from(resampled, fit_min, fit_max, log_spaced).slope);
        const json w = half_decade_slopes(ns, resampled);
        for (auto it = w.begin(); it != w.end(); ++it) window_slopes[it.key()].push_back(it.value().get<double>());
      }
    }
    const auto spread = [](const std::vector<double>& v) {
      const MeanError e = mean_error(v);
      return e.stderr_ * std::sqrt(static_cast<double>(std::max<std::size_t>(1, e.count)));
    };
    if (bootstrap) {
      s[key("exponent_bootstrap_stderr")][alg] = spread(slopes);
      json w = json::object();
      for (const auto& [k, v] : window_slopes) w[k] = spread(v);
      s[key("local_exponent_half_decade_bootstrap_stderr")][alg] = w;
    }
    json at = json::object();
    for (const std::size_t n : {1, 10, 100, 1000, 2000, 5000, 10000})
      if (n <= mean.size()) at[std::to_string(n)] = mean[n - 1];
    at[std::to_string(mean.size())] = mean.empty() ? 0.0 : mean.back();
    s[key("mean")][alg] = at;
    std::vector<double> aspects;
    for (const auto& [run, a] : aspect) aspects.push_back(a);
    s[key("final_aspect_ratio")][alg] = mean_error(aspects).mean;
    s[key("runs")][alg] = runs.size();
    // elongated runs (final bounding box at least 10 times longer than wide) against the rest
    std::vector<std::size_t> elongated;
    std::vector<std::size_t> compact;
    std::size_t r = 0;
    for (const auto& [run, v] : by_run) {
      (aspect.count(run) && aspect[run] >= 10.0 ? elongated : compact).push_back(r);
      ++r;
    }
    s[key("elongated_runs")][alg] = elongated.size();
    s[key("exponent_elongated_runs")][alg] = elongated.empty() ? 0.0 : fit_from(mean_curve(runs, elongated), 1).slope;
    s[key("exponent_compact_runs")][alg] = compact.empty() ? 0.0 : fit_from(mean_curve(runs, compact), 1).slope;
    const std::vector<double> compact_mean = compact.empty() ? std::vector<double>{} : mean_curve(runs, compact);
    s[key("mean_compact_runs_at_max")][alg] = compact_mean.empty() ? 0.0 : compact_mean.back();
  }
  s[key("max_n")] = o.dn_max_blocks;
  s[key("fit_range")] = {{"from", o.dn_fit_min}, {"to", o.dn_fit_max > 0 ? o.dn_fit_max : o.dn_max_blocks}};
  s[key("sampling")] = o.dn_sampling;
}

void summarise_large_n(const std::vector<std::string>& lines, json& s) {
  for (const char* alg : kAlgorithmNames) {
    // step -> blocks and attachments, pooled over runs
    std::map<long long, std::vector<double>> blocks;
    std::map<long long, std::vector<double>> attached;
    std::map<long long, std::vector<double>> sites;
    std::size_t runs = 0;
    for_each_row(lines, [&](const std::vector<std::string>& f) {
      if (f.size() < 6 || f[0] != alg) return;
      const long long step = whole(f[2]);
      if (step == 1) ++runs;
      sites[step].push_back(num(f[3]));
      attached[step].push_back(num(f[4]));
      blocks[step].push_back(num(f[5]));
    });
    std::vector<double> t;
    std::vector<double> n;
    std::vector<double> per_step;
    std::size_t after5 = 0;
    std::size_t exactly4 = 0;
    double min_after5 = 1e300;
    double max_after5 = 0.0;
    for (const auto& [step, b] : blocks) {
      // a step counts once every run has reached it
      if (b.size() < runs) continue;
      const double mean_blocks = mean_error(b).mean;
      const double mean_attached = mean_error(attached[step]).mean;
      if (step >= 10) {
        t.push_back(static_cast<double>(step));
        n.push_back(mean_blocks);
      }
      per_step.push_back(mean_attached);
      if (step > 5) {
        for (const double a : attached[step]) {
          ++after5;
          if (a == 4.0) ++exactly4;
          min_after5 = std::min(min_after5, a);
          max_after5 = std::max(max_after5, a);
        }
      }
    }
    // time against size: t ~ n^exponent (1 for inert, 1/2 for communicative in the paper)
    const LineFit fit = fit_power_law(n, t);
    s["large_n_exponent"][alg] = fit.slope;
    s["large_n_exponent_stderr"][alg] = fit.slope_stderr;
    // the local exponent over each half-decade of n, over the fit's steps (the curvature of log t
    // against log n)
    s["large_n_local_exponent"][alg] = half_decade_slopes(n, t);
    // and each run's own, over the steps every run reached: their standard error over the runs
    std::map<std::string, std::vector<double>> by_window;
    for (std::size_t r = 0; r < runs; ++r) {
      std::vector<double> rt;
      std::vector<double> rn;
      for (const auto& [step, b] : blocks)
        if (step >= 10 && b.size() == runs) {
          rt.push_back(static_cast<double>(step));
          rn.push_back(b[r]);
        }
      const json w = half_decade_slopes(rn, rt);
      for (auto it = w.begin(); it != w.end(); ++it) by_window[it.key()].push_back(it.value().get<double>());
    }
    json window_error = json::object();
    for (const auto& [k, v] : by_window) window_error[k] = mean_error(v).stderr_;
    s["large_n_local_exponent_stderr"][alg] = window_error;
    s["large_n_steps"][alg] = per_step.size();
    s["large_n_blocks"][alg] = n.empty() ? 0.0 : n.back();
    json bps;
    bps["fraction_of_steps_after_5_with_exactly_4"] =
        after5 > 0 ? static_cast<double>(exactly4) / static_cast<double>(after5) : 0.0;
    bps["min_after_step_5"] = after5 > 0 ? min_after5 : 0.0;
    bps["max_after_step_5"] = max_after5;
    // blocks a step against the step number: linear for communicative blocks
    std::vector<double> steps;
    for (std::size_t i = 0; i < per_step.size(); ++i) steps.push_back(static_cast<double>(i + 1));
    const LineFit lin = fit_line(steps, per_step);
    bps["linear_slope"] = lin.slope;
    bps["linear_r_squared"] = lin.r_squared;
    bps["first_steps"] = std::vector<double>(
        per_step.begin(), per_step.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(12, per_step.size())));
    s["large_n_blocks_per_step"][alg] = bps;
    s["large_n_runs"][alg] = runs;
  }
}

void summarise_robots(const ReproduceOptions& o, const std::vector<std::string>& lines, json& s) {
  for (const char* alg : kAlgorithmNames) {
    std::map<int, std::vector<double>> times;
    std::map<int, int> gridlocked;
    std::map<int, int> unfinished;
    std::map<int, double> robot_steps;
    std::map<int, double> give_ups;
    std::map<int, std::vector<double>> mean_d;
    for (const int n : o.robot_counts) {
      gridlocked[n] = 0;
      unfinished[n] = 0;
      times[n];
    }
    for_each_row(lines, [&](const std::vector<std::string>& f) {
      if (f.size() < 10 || f[0] != alg) return;
      const int n = static_cast<int>(whole(f[1]));
      robot_steps[n] += num(f[8]);
      give_ups[n] += num(f[9]);
      if (f.size() > 10) mean_d[n].push_back(num(f[10]));
      if (f[6] == "1") {
        ++gridlocked[n];
      } else if (f[5] != "1") {
        ++unfinished[n];
      } else {
        times[n].push_back(num(f[4]));
      }
    });
    const double t1 = times.count(1) && !times[1].empty() ? mean_error(times[1]).mean : 0.0;
    for (const int n : o.robot_counts) {
      const std::string k = std::to_string(n);
      const MeanError m = mean_error(times[n]);
      s["completion_time"][alg][k] = m.mean;
      s["completion_time_stderr"][alg][k] = m.stderr_;
      s["completed_runs"][alg][k] = m.count;
      s["gridlocked_runs"][alg][k] = gridlocked[n];
      s["unfinished_runs"][alg][k] = unfinished[n];
      s["ideal_time"][alg][k] = t1 / n;
      s["efficiency"][alg][k] = m.mean > 0.0 && t1 > 0.0 ? t1 / (n * m.mean) : 0.0;
      s["give_ups_per_run"][alg][k] = o.runs > 0 ? give_ups[n] / o.runs : 0.0;
      s["robot_steps"][alg][k] = robot_steps[n];
      s["mean_perimeter_distance"][alg][k] = mean_error(mean_d[n]).mean;
    }
  }
  for (const int n : o.robot_counts) {
    const std::string k = std::to_string(n);
    const double c = s["completion_time"]["communicative"][k].get<double>();
    const double i = s["completion_time"]["inert"][k].get<double>();
    s["time_ratio_inert_over_communicative"][k] = c > 0.0 ? i / c : 0.0;
  }
}

void summarise_sites(const ReproduceOptions& o, const std::vector<std::string>& lines, json& s) {
  for (const char* alg : kAlgorithmNames)
    for (const int robots : o.sites_robots) {
      // per run: step -> sites; after its last sample a run contributes 0 (the square is done)
      std::map<long long, std::map<long long, double>> runs;
      // the other two definitions of an available site (SiteCounts)
      std::map<long long, double> occupied;
      std::map<long long, double> segments;
      for_each_row(lines, [&](const std::vector<std::string>& f) {
        if (f.size() < 6 || f[0] != alg || whole(f[1]) != robots) return;
        runs[whole(f[2])][whole(f[3])] = num(f[5]);
        if (f.size() >= 8) {
          occupied[whole(f[3])] += num(f[6]);
          segments[whole(f[3])] += num(f[7]);
        }
      });
      const auto peak_of = [&](const std::map<long long, double>& sums) {
        double best = 0.0;
        for (const auto& [step, total] : sums)
          best = std::max(best, total / static_cast<double>(std::max<std::size_t>(1, runs.size())));
        return best;
      };
      std::map<long long, double> sum;
      std::vector<double> while_building;
      for (const auto& [run, samples] : runs)
        for (const auto& [step, sites] : samples) {
          sum[step] += sites;
          while_building.push_back(sites);
        }
      double peak = 0.0;
      long long peak_step = 0;
      for (const auto& [step, total] : sum) {
        const double mean = total / static_cast<double>(std::max<std::size_t>(1, runs.size()));
        if (mean > peak) {
          peak = mean;
          peak_step = step;
        }
      }
      const std::string k = std::to_string(robots);
      s["sites"][alg][k]["peak_mean"] = peak;
      s["sites"][alg][k]["peak_scaled_time"] = peak_step * robots;
      s["sites"][alg][k]["mean_while_building"] = mean_error(while_building).mean;
      s["sites"][alg][k]["runs"] = runs.size();
      s["sites"][alg][k]["peak_mean_occupied"] = peak_of(occupied);
      s["sites"][alg][k]["peak_mean_segments"] = peak_of(segments);
    }
}

}  // namespace

json summarise_variant(const ReproduceOptions& o, const Rows& rows, const json& base, bool dn, bool square) {
  json s = base;
  if (dn) summarise_dn(o, rows.dn, "dn_", s, false);
  if (square) {
    summarise_robots(o, rows.robots, s);
    summarise_sites(o, rows.sites, s);
  }
  return s;
}

json summarise(const ReproduceOptions& o, const Rows& rows) {
  json s = json::object();
  summarise_dn(o, rows.dn, "dn_", s);
  summarise_dn(o, rows.dn_approach, "dn_other_", s);
  summarise_large_n(rows.large_n, s);
  summarise_robots(o, rows.robots, s);
  summarise_sites(o, rows.sites, s);
  return s;
}

}  // namespace swarmbuild::experiments::detail
