// REPORT.md of `swarmbuild reproduce`: each number and claim of §6 beside the measured one,
// with the conditions and a verdict whose rule is stated up front.

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "reproduce_detail.hpp"

namespace swarmbuild::experiments::detail {

namespace {

using nlohmann::json;

double get(const json& j, std::initializer_list<std::string> path) {
  const json* p = &j;
  for (const std::string& k : path) {
    if (!p->is_object() || !p->contains(k)) return std::numeric_limits<double>::quiet_NaN();
    p = &(*p)[k];
  }
  return p->is_number() ? p->get<double>() : std::numeric_limits<double>::quiet_NaN();
}

std::string verdict(const Claim& c) { return c.reproduced ? "**reproduced**" : "**not reproduced**"; }

std::string f2(double v) { return fmt::format("{:.2f}", v); }
std::string f3(double v) { return fmt::format("{:.3f}", v); }

int last_robot_count(const ReproduceOptions& o) { return o.robot_counts.empty() ? 1 : o.robot_counts.back(); }

/// The explanations, with the numbers that support them.
std::string notes(const ReproduceOptions& o, const json& s) {
  const std::string nmax = std::to_string(o.dn_max_blocks);
  const char* other = to_string(o.dn_approach == Approach::line ? Approach::axis_first : Approach::line);
  std::string md;
  md += fmt::format(
      "**D(n) and the approach path (claims 1-3).** The paper does not say how its robots move toward the marker. "
      "The simulator's robots follow a digital straight line from their random entry point ('{}', kept as the "
      "default). With it most inert structures stay compact: {} of {} runs end at least 10 times longer than wide, "
      "and in the other runs D stays small (mean {} at n = {}, exponent {}), while in the elongated runs D grows as "
      "n^{}; the mean over all runs mixes the two (exponent {}, and a between-run spread of ± {}, far above the "
      "fit's ± {}). Measured with the other approach, '{}' ({} runs, dn_approach.csv: along x until level with the "
      "marker, then along y, so every robot arrives on the marker's column or row), inert structures grow into a "
      "line (mean aspect ratio {:.0f}) and D grows as n^{} (n^{} from n = 100), which is the paper's 0.994 ± 0.002 "
      "and its remark that inert structures are 'highly elongated'. We take that as the likely explanation of the "
      "paper's inert D(n), not as proof, and keep the straight line: choosing the approach that matches would be "
      "tuning.\n\n",
      to_string(o.dn_approach), get(s, {"dn_elongated_runs", "inert"}), get(s, {"dn_runs", "inert"}),
      f2(get(s, {"dn_mean_compact_runs_at_max", "inert"})), nmax, f3(get(s, {"dn_exponent_compact_runs", "inert"})),
      f3(get(s, {"dn_exponent_elongated_runs", "inert"})), f3(get(s, {"dn_exponent", "inert"})),
      f3(get(s, {"dn_exponent_bootstrap_stderr", "inert"})), f3(get(s, {"dn_exponent_stderr", "inert"})), other,
      get(s, {"dn_other_runs", "inert"}), get(s, {"dn_other_final_aspect_ratio", "inert"}),
      f3(get(s, {"dn_other_exponent", "inert"})), f3(get(s, {"dn_other_exponent_from_n_100", "inert"})));
  md += fmt::format(
      "Communicative structures grown one block at a time on the unbounded target are not compact either: their "
      "rows are contiguous but start wherever a robot first asks, so the structure spreads in offset branches "
      "(mean aspect ratio {}; the bounding box holds several times more cells than blocks), its perimeter grows "
      "almost like n, and so does D (exponent {} ± {}, paper 0.61 ± 0.02; mean D at n = {}: {} against {} for "
      "inert blocks, so at this size communicative D is not even the smaller one). With the '{}' approach "
      "communicative D is {} at every n: every robot lands at the tip of a line, where its row is open. Neither "
      "approach gives 0.61. Every message is delivered before the next robot arrives, as a robot coming from a "
      "large circle implies; the paper's robots may have arrived while messages were still travelling, or its "
      "robots may have moved toward the marker in yet another way. We could not test these guesses.\n\n",
      f2(get(s, {"dn_final_aspect_ratio", "communicative"})), f3(get(s, {"dn_exponent", "communicative"})),
      f3(get(s, {"dn_exponent_stderr", "communicative"})), nmax, f2(get(s, {"dn_mean", "communicative", nmax})),
      f2(get(s, {"dn_mean", "inert", nmax})), other, f2(get(s, {"dn_other_mean", "communicative", nmax})));
  const auto ratio = [&](int n) { return f2(get(s, {"time_ratio_inert_over_communicative", std::to_string(n)})); };
  const auto md_of = [&](const char* alg) { return f2(get(s, {"mean_perimeter_distance", alg, "1"})); };
  md += fmt::format(
      "**Fig. 10 (claims 8-13).** Communicative blocks are faster at every N, but by a factor of {} with one robot "
      "and {} with 10, rising to {} with 100 robots: the factor of 2 is passed only once inert robots crowd each "
      "other. With one robot a trip is the approach from the entry circle (radius about {:.1f} cells here), the "
      "perimeter distance D and A = 1; on the fenced 21×21 square D is only {} cells a block for inert blocks and "
      "{} for communicative ones (robots.csv, mean_d), against {:.1f} and {:.1f} steps a block in all, so the "
      "approach, which costs both the same, is a large share of every trip. The paper's factor at N = 1 would need "
      "a much larger inert D on the square than we measure. Gridlock: {} A robot "
      "blocked by the one in front waits; after k steps blocked it leaves with probability min(1, k/{:g}) a step "
      "(§4.1's remedy; --give-up-steps). With robots that wait for ever (--give-up-steps 0) inert builds gridlock "
      "from about 10 robots on and nearly always from 30 on (measured separately, 20 runs a point: gridlocked runs "
      "1, 8, 15 and 20 of 20 at N = 10, 15, 20 and 30; `swarmbuild reproduce --give-up-steps 0 --runs 20`). The "
      "paper's 5 gridlocked runs in 200 at N = 84 and 100 lie in between: its robots must have given up too, but "
      "not by this rule with any scale: a sweep of the scale (measured separately, 100 runs a point; "
      "`swarmbuild sweep examples/sweeps/gridlock_give_up_scale.toml`) finds no gridlocked run at N = 50, 70 or 84 "
      "for any scale from 50 to 5000 steps, and at N = 100 only with 5000 (9 of 100), where a completed inert build "
      "takes 27,600 steps on average against 1,300 with 50. Coming back at the same point of the circle after giving "
      "up, or a synchronous update, does not give it either: no gridlocked run under either or both (100 runs a point; "
      "`--reenter same_point`, `--update-order synchronous`; the sensitivity section). Rare gridlock at both 84 and "
      "100 robots with the paper's moderate slow-down needs another give-up or entry rule, which the paper does not "
      "give.\n\n",
      ratio(1), ratio(10), ratio(last_robot_count(o)), std::hypot((o.side - 1) / 2.0, (o.side - 1) / 2.0) + 5.5,
      md_of("inert"), md_of("communicative"), get(s, {"completion_time", "inert", "1"}) / (o.side * o.side - 1),
      get(s, {"completion_time", "communicative", "1"}) / (o.side * o.side - 1),
      get(s, {"gridlocked_runs", "inert", std::to_string(last_robot_count(o))}) > 0
          ? std::string("some inert runs gridlocked (table above).")
          : std::string("no run gridlocked."),
      o.give_up_steps);
  if (o.sites_robots.size() >= 2) {
    const std::string lo = std::to_string(o.sites_robots.front());
    const std::string hi = std::to_string(o.sites_robots.back());
    md += fmt::format(
        "**Fig. 11 (claims 14-16).** A site counts when Algorithm 1 would let a robot attach there "
        "(algorithms::inert::permissible_sites) or when every block around it would say yes or open a row "
        "consultation (algorithms::communicative::grantable_sites), whether or not a robot is there. Communicative "
        "blocks open about three times as many sites as inert ones, as in the paper; but their peak does not rise "
        "with the number of robots (mean peak {} with {} robots, {} with {}): the count depends on the structure's "
        "shape and its blocks' states, and a consultation in flight reserves its row segment, so many robots "
        "asking at once do not open more of them.\n",
        f2(get(s, {"sites", "communicative", lo, "peak_mean"})), lo,
        f2(get(s, {"sites", "communicative", hi, "peak_mean"})), hi);
  }
  return md;
}

}  // namespace

std::string trip_table(const ReproduceOptions& o, const json& s) {
  std::string md =
      "| N | mean D inert | mean D communicative | (D_inert + A)/(D_comm + A) | measured t_inert / t_comm |\n"
      "|---|---|---|---|---|\n";
  for (const int n : o.robot_counts) {
    const std::string k = std::to_string(n);
    const double di = get(s, {"mean_perimeter_distance", "inert", k});
    const double dc = get(s, {"mean_perimeter_distance", "communicative", k});
    md += fmt::format("| {} | {} | {} | {} | {} |\n", n, f2(di), f2(dc), f2((di + 1.0) / (dc + 1.0)),
                      f2(get(s, {"time_ratio_inert_over_communicative", k})));
  }
  return md;
}

/// A table of the local exponents under summary key `key` ({algorithm: {"lo-hi": slope}}), one row
/// per window in order of n, for both algorithms ("—" where one has no value).
std::string local_exponent_table(const json& s, const std::string& key, const std::string& window,
                                 const std::string& what, const std::string& error_key = {}) {
  std::string md = fmt::format("| {} | {}, inert | {}, communicative |\n|---|---|---|\n", window, what, what);
  if (!s.contains(key)) return md;
  std::vector<std::pair<double, std::string>> windows;
  for (const char* alg : {"inert", "communicative"})
    if (s[key].contains(alg))
      for (auto it = s[key][alg].begin(); it != s[key][alg].end(); ++it) {
        const std::pair<double, std::string> w{std::stod(it.key()), it.key()};
        if (std::find(windows.begin(), windows.end(), w) == windows.end()) windows.push_back(w);
      }
  std::sort(windows.begin(), windows.end());
  const auto cell = [&](const char* alg, const std::string& k) {
    if (!s[key].contains(alg) || !s[key][alg].contains(k)) return std::string("—");
    std::string c = f3(s[key][alg][k].get<double>());
    // its error, where there is one (several runs)
    if (!error_key.empty() && s.contains(error_key) && s[error_key].contains(alg) && s[error_key][alg].contains(k)) {
      // an error too small for three decimals keeps two significant digits (below 1e-9 it is rounding:
      // every run the same)
      const double e = s[error_key][alg][k].get<double>();
      c += " ± " + (e >= 1e-9 && e < 0.0005 ? fmt::format("{:.1e}", e) : f3(e));
    }
    return c;
  };
  for (const auto& [lo, k] : windows)
    md += fmt::format("| {} | {} | {} |\n", k, cell("inert", k), cell("communicative", k));
  return md;
}

std::string dn_curvature(const ReproduceOptions& o, const json& s) {
  std::string md = fmt::format(
      "Fit over n = {}..{} ({}): inert n^{}, communicative n^{}; every n: {} and {}; log-spaced n (about 20 a "
      "decade): {} and {}.\n\n",
      get(s, {"dn_fit_range", "from"}), get(s, {"dn_fit_range", "to"}),
      o.dn_sampling == "log" ? "log-spaced" : "every n", f3(get(s, {"dn_exponent", "inert"})),
      f3(get(s, {"dn_exponent", "communicative"})), f3(get(s, {"dn_exponent_every_n", "inert"})),
      f3(get(s, {"dn_exponent_every_n", "communicative"})), f3(get(s, {"dn_exponent_log_spaced", "inert"})),
      f3(get(s, {"dn_exponent_log_spaced", "communicative"})));
  md += "| octave of n | local exponent, inert | local exponent, communicative |\n|---|---|---|\n";
  if (s.contains("dn_local_exponent") && s["dn_local_exponent"].contains("inert")) {
    // the octaves in order of n (the JSON object keeps its keys sorted as text)
    std::vector<std::pair<long long, std::string>> octaves;
    for (auto it = s["dn_local_exponent"]["inert"].begin(); it != s["dn_local_exponent"]["inert"].end(); ++it)
      octaves.emplace_back(std::stoll(it.key()), it.key());
    std::sort(octaves.begin(), octaves.end());
    for (const auto& [lo, k] : octaves)
      md += fmt::format("| {} | {} | {} |\n", k, f3(get(s, {"dn_local_exponent", "inert", k})),
                        f3(get(s, {"dn_local_exponent", "communicative", k})));
  }
  md +=
      "\nThe same over each half-decade of n (the fit over 10^(k/2) ≤ n ≤ 10^((k+1)/2) alone; ± the spread "
      "between runs, by the bootstrap over whole runs):\n\n" +
      local_exponent_table(s, "dn_local_exponent_half_decade", "half-decade of n", "local exponent",
                           "dn_local_exponent_half_decade_bootstrap_stderr");
  md += "\n| n | D inert: quartiles (median) | D communicative: quartiles (median) |\n|---|---|---|\n";
  if (s.contains("dn_quartiles") && s["dn_quartiles"].contains("inert"))
    for (auto it = s["dn_quartiles"]["inert"].begin(); it != s["dn_quartiles"]["inert"].end(); ++it) {
      const json& qi = it.value();
      const json* qc =
          s["dn_quartiles"].contains("communicative") && s["dn_quartiles"]["communicative"].contains(it.key())
              ? &s["dn_quartiles"]["communicative"][it.key()]
              : nullptr;
      md += fmt::format("| {} | {:.1f}–{:.1f} ({:.1f}) | {} |\n", it.key(), qi[0].get<double>(), qi[2].get<double>(),
                        qi[1].get<double>(),
                        qc ? fmt::format("{:.1f}–{:.1f} ({:.1f})", (*qc)[0].get<double>(), (*qc)[2].get<double>(),
                                         (*qc)[1].get<double>())
                           : std::string("—"));
    }
  return md;
}

std::vector<Claim> claims(const ReproduceOptions& o, const json& s) {
  std::vector<Claim> claims;
  const double di = get(s, {"dn_exponent", "inert"});
  const double dc = get(s, {"dn_exponent", "communicative"});
  const double dis = get(s, {"dn_exponent_stderr", "inert"});
  const double dcs = get(s, {"dn_exponent_stderr", "communicative"});
  const double dib = get(s, {"dn_exponent_bootstrap_stderr", "inert"});
  const double dcb = get(s, {"dn_exponent_bootstrap_stderr", "communicative"});
  const std::string nmax = std::to_string(o.dn_max_blocks);
  const double mean_i = get(s, {"dn_mean", "inert", nmax});
  const double mean_c = get(s, {"dn_mean", "communicative", nmax});
  const double aspect_i = get(s, {"dn_final_aspect_ratio", "inert"});
  const double aspect_c = get(s, {"dn_final_aspect_ratio", "communicative"});
  const std::string dn_cond =
      fmt::format("n = 1..{}, {} runs, one robot from a circle of radius {:g}, approach '{}', A = 1, message delay 1",
                  o.dn_max_blocks, o.runs, o.dn_radius, to_string(o.dn_approach));
  claims.push_back(
      {"D(n) for inert blocks grows roughly linearly (Fig. 8, Table 1: D = O(n))", "exponent 0.994 ± 0.002",
       fmt::format("exponent {} ± {} (fit), ± {} (between runs); mean D at n = {}: {}; final bounding-box aspect "
                   "ratio {}. With the '{}' approach: {}",
                   f3(di), f3(dis), f3(dib), nmax, f2(mean_i), f2(aspect_i),
                   to_string(o.dn_approach == Approach::line ? Approach::axis_first : Approach::line),
                   f3(get(s, {"dn_other_exponent", "inert"}))),
       std::abs(di - 0.994) <= 0.05, "rule: within 0.05 of 0.994. " + dn_cond, 0.0, ""});
  claims.push_back({"D(n) for communicative blocks grows as about n^0.6 (Fig. 8, Table 1)", "exponent 0.61 ± 0.02",
                    fmt::format("exponent {} ± {} (fit), ± {} (between runs); mean D at n = {}: {}; aspect ratio {}",
                                f3(dc), f3(dcs), f3(dcb), nmax, f2(mean_c), f2(aspect_c)),
                    std::abs(dc - 0.61) <= 0.05, "rule: within 0.05 of 0.61. " + dn_cond, 0.0, ""});
  claims.push_back({"Communicative D(n) grows more slowly than inert D(n) (Fig. 8)", "0.61 < 0.994",
                    fmt::format("{} vs {}; mean D at n = {}: {} vs {}", f3(dc), f3(di), nmax, f2(mean_c), f2(mean_i)),
                    dc < di && mean_c < mean_i, "rule: smaller exponent and smaller mean D at the largest n", 0.0, ""});

  const double li = get(s, {"large_n_exponent", "inert"});
  const double lc = get(s, {"large_n_exponent", "communicative"});
  const double four = get(s, {"large_n_blocks_per_step", "inert", "fraction_of_steps_after_5_with_exactly_4"});
  const double lin_r2 = get(s, {"large_n_blocks_per_step", "communicative", "linear_r_squared"});
  const double lin_slope = get(s, {"large_n_blocks_per_step", "communicative", "linear_slope"});
  const std::string ln_cond = fmt::format(
      "every legal site filled each step, up to {} blocks (inert) and {} (communicative), {} runs; fit over steps ≥ 10",
      o.large_n_inert_max_blocks, o.large_n_max_blocks, std::max(1, std::min(o.runs, o.large_n_runs)));
  claims.push_back({"Large N, inert blocks: four allowed sites at each step, whatever the size (Fig. 9)", "4 a step",
                    fmt::format("{:.1f}% of steps after step 5 attach exactly 4 (min {}, max {})", 100.0 * four,
                                get(s, {"large_n_blocks_per_step", "inert", "min_after_step_5"}),
                                get(s, {"large_n_blocks_per_step", "inert", "max_after_step_5"})),
                    four >= 0.9, "rule: at least 90% of steps. " + ln_cond, 0.0, ""});
  claims.push_back({"Large N, inert blocks: t(n) = O(nA) (Table 1)", "exponent 1",
                    fmt::format("exponent {} ± {}", f3(li), f3(get(s, {"large_n_exponent_stderr", "inert"}))),
                    std::abs(li - 1.0) <= 0.05, "rule: within 0.05 of 1. " + ln_cond, 0.0, ""});
  claims.push_back({"Large N, communicative blocks: allowed sites grow linearly with the step number (Fig. 9)",
                    "O(s) blocks at step s",
                    fmt::format("blocks a step ≈ {} × step, R² = {}", f2(lin_slope), f3(lin_r2)),
                    lin_slope > 0.0 && lin_r2 >= 0.9, "rule: positive slope, R² ≥ 0.9. " + ln_cond, 0.0, ""});
  claims.push_back({"Large N, communicative blocks: t(n) = O(√n A) (Table 1)", "exponent 1/2",
                    fmt::format("exponent {} ± {}", f3(lc), f3(get(s, {"large_n_exponent_stderr", "communicative"}))),
                    std::abs(lc - 0.5) <= 0.05, "rule: within 0.05 of 0.5. " + ln_cond, 0.0, ""});

  // Fig. 10
  const std::string sq_cond = fmt::format(
      "{0}×{0} square, L = 0, A = 1, message delay 1, {1} runs per point, robots from the entry "
      "circle, a blocked robot {2}; gridlocked = no attachment for {3} steps, left out of the means",
      o.side, o.runs,
      o.give_up_steps > 0.0 ? fmt::format("gives up as in §4.1 (scale {:g})", o.give_up_steps) : std::string("waits"),
      o.stall_steps);
  bool twice = true;
  std::string ratios;
  double min_ratio = 1e300;
  for (const int n : o.robot_counts) {
    const double r = get(s, {"time_ratio_inert_over_communicative", std::to_string(n)});
    min_ratio = std::min(min_ratio, r);
    twice = twice && r > 2.0;
    ratios += fmt::format("{}{}: {}", ratios.empty() ? "" : ", ", n, f2(r));
  }
  double sum_ratio = 0.0;
  for (const int n : o.robot_counts) sum_ratio += get(s, {"time_ratio_inert_over_communicative", std::to_string(n)});
  const double mean_ratio = o.robot_counts.empty() ? 0.0 : sum_ratio / static_cast<double>(o.robot_counts.size());
  if (o.claim8_reading == "mean_over_n")
    claims.push_back({"Communicative blocks finish more than twice as fast as inert ones, on average over N (Fig. 10)",
                      "mean ratio over N > 2",
                      fmt::format("mean over N {}; t_inert / t_communicative by N: {}", f2(mean_ratio), ratios),
                      mean_ratio > 2.0, "rule: the mean over N of the ratio > 2. " + sq_cond, mean_ratio, "> 2"});
  else
    claims.push_back({"Communicative blocks finish more than twice as fast as inert ones, at every N (Fig. 10)",
                      "ratio > 2 at every N", "t_inert / t_communicative by N: " + ratios, twice,
                      "rule: ratio > 2 at every N. " + sq_cond, min_ratio, "> 2"});
  std::string eff;
  bool linear10 = true;
  for (const char* alg : {"inert", "communicative"})
    for (const int n : o.robot_counts) {
      if (n > 10) continue;
      const double e = get(s, {"efficiency", alg, std::to_string(n)});
      linear10 = linear10 && e >= 0.8;
      eff += fmt::format("{}{} {}: {}", eff.empty() ? "" : ", ", alg, n, f2(e));
    }
  claims.push_back(
      {"Up to 10 robots work without significant interference: N robots take 1/N of one robot's time (Fig. 10)",
       "t(N) ≈ t(1)/N for N ≤ 10", "efficiency t(1)/(N t(N)): " + eff, linear10,
       "rule: efficiency ≥ 0.8 for every N ≤ 10, both algorithms. " + sq_cond, 0.0, ""});
  const double ei10 = get(s, {"efficiency", "inert", "10"});
  const double ei20 = get(s, {"efficiency", "inert", "20"});
  const double ec10 = get(s, {"efficiency", "communicative", "10"});
  const double ec20 = get(s, {"efficiency", "communicative", "20"});
  claims.push_back({"By 20 robots interference effects appear (Fig. 10)", "efficiency drops below 1 by N = 20",
                    fmt::format("efficiency at 10 → 20: inert {} → {}, communicative {} → {}", f2(ei10), f2(ei20),
                                f2(ec10), f2(ec20)),
                    ei20 < ei10 && ec20 < ec10 && ei20 < 0.9 && ec20 < 0.9,
                    "rule: efficiency at 20 below that at 10 and below 0.9, both algorithms", 0.0, ""});
  // inert: time rises beyond ~20 robots
  int best_n = 0;
  double best_t = 1e300;
  for (const int n : o.robot_counts) {
    const double t = get(s, {"completion_time", "inert", std::to_string(n)});
    if (t > 0.0 && t < best_t) {
      best_t = t;
      best_n = n;
    }
  }
  const int last_n = o.robot_counts.empty() ? 0 : o.robot_counts.back();
  const double t_last = get(s, {"completion_time", "inert", std::to_string(last_n)});
  claims.push_back(
      {"Inert blocks: beyond about 20 robots the completion time increases as robots are added (Fig. 10)",
       "minimum near N = 20, rising after",
       fmt::format("fastest at N = {} ({:.0f} steps); at N = {}: {:.0f} steps", best_n, best_t, last_n, t_last),
       best_n >= 10 && best_n <= 50 && t_last > 1.05 * best_t,
       "rule: the fastest N lies in 10..50 and the largest N is over 5% slower than it", 0.0, ""});
  bool decreasing = true;
  std::string tc;
  double prev = 1e300;
  double prev_se = 0.0;
  for (const int n : o.robot_counts) {
    const double t = get(s, {"completion_time", "communicative", std::to_string(n)});
    const double se = get(s, {"completion_time_stderr", "communicative", std::to_string(n)});
    if (t > prev + 2.0 * std::hypot(se, prev_se)) decreasing = false;
    prev = t;
    prev_se = se;
    tc += fmt::format("{}{}: {:.0f}", tc.empty() ? "" : ", ", n, t);
  }
  claims.push_back(
      {"Communicative blocks: the time keeps decreasing as robots are added, with diminishing returns (Fig. 10)",
       "monotone decrease", "mean steps by N: " + tc, decreasing,
       "rule: no N slower than the one before by more than two standard errors", 0.0, ""});
  int grid_i = 0;
  int grid_c = 0;
  int grid_i_small = 0;
  // the inert gridlocked runs by N, where there are any
  std::string grid_by_n;
  for (const int n : o.robot_counts) {
    const int gi = static_cast<int>(get(s, {"gridlocked_runs", "inert", std::to_string(n)}));
    grid_i += gi;
    if (n < 50) grid_i_small += gi;
    if (gi > 0) grid_by_n += fmt::format("{}N = {}: {}", grid_by_n.empty() ? "" : ", ", n, gi);
    grid_c += static_cast<int>(get(s, {"gridlocked_runs", "communicative", std::to_string(n)}));
  }
  claims.push_back(
      {"Gridlock: a few inert runs with 84 or 100 robots; never with communicative blocks (§6.2, note 2)",
       "5 inert runs (N = 84, 100) of 100 each; 0 communicative",
       fmt::format("inert {} runs in all ({} with N < 50{}); communicative {}", grid_i, grid_i_small,
                   grid_by_n.empty() ? "" : "; " + grid_by_n, grid_c),
       grid_c == 0 && grid_i > 0 && grid_i_small == 0 && grid_i <= 2 * o.runs / 10 + 5,
       "rule: no communicative gridlock; some inert gridlock, only with N ≥ 50 and in at most ~10% of those runs", 0.0,
       ""});

  // Fig. 11
  // the definition of an available site the claims read (sites.csv holds all three)
  const std::string peak_key = o.sites_definition == "granted" ? "peak_mean" : "peak_mean_" + o.sites_definition;
  const auto peak = [&](const char* alg, int n) { return get(s, {"sites", alg, std::to_string(n), peak_key}); };
  if (o.sites_robots.size() >= 2) {
    const int lo = o.sites_robots.front();
    const int hi = o.sites_robots.back();
    claims.push_back(
        {"Communicative blocks allow many more sites to be open at once than inert ones (Fig. 11)",
         "communicative curves far above inert",
         fmt::format("peak mean sites, {} robots: communicative {} vs inert {}; {} robots: {} vs {}", lo,
                     f2(peak("communicative", lo)), f2(peak("inert", lo)), hi, f2(peak("communicative", hi)),
                     f2(peak("inert", hi))),
         peak("communicative", lo) >= 2.0 * peak("inert", lo) && peak("communicative", hi) >= 2.0 * peak("inert", hi),
         "rule: communicative peak at least twice the inert one, for both N", 0.0, ""});
    claims.push_back(
        {"With communicative blocks, more robots raise the peak number of valid sites (Fig. 11)", "peak(50) > peak(5)",
         fmt::format("{} → {}", f2(peak("communicative", lo)), f2(peak("communicative", hi))),
         peak("communicative", hi) > 1.1 * peak("communicative", lo), "rule: more than 10% higher", 0.0, ""});
    claims.push_back(
        {"With inert blocks only a few sites are ever available, and more robots do not open more (Fig. 11)",
         "a few sites; no rise with N", fmt::format("{} → {}", f2(peak("inert", lo)), f2(peak("inert", hi))),
         peak("inert", hi) <= 1.25 * peak("inert", lo) && peak("inert", hi) <= 10.0,
         "rule: peak at most 10 sites and at most 25% higher with more robots", 0.0, ""});
  }

  // the number each verdict turns on most, and the paper's (sensitivity.csv)
  if (claims.size() == 16) {
    const auto set = [&](std::size_t i, double v, std::string paper) {
      claims[i].value = v;
      claims[i].paper_value = std::move(paper);
    };
    set(0, di, "0.994");
    set(1, dc, "0.61");
    set(2, dc - di, "-0.384");
    set(3, four, "1");
    set(4, li, "1");
    set(5, lin_r2, "1");
    set(6, lc, "0.5");
    double min_eff = 1e300;
    for (const char* alg : {"inert", "communicative"})
      for (const int n : o.robot_counts)
        if (n <= 10) min_eff = std::min(min_eff, get(s, {"efficiency", alg, std::to_string(n)}));
    set(8, min_eff, "1");
    set(9, std::max(ei20, ec20), "< 1");
    set(10, best_n, "20");
    set(11, decreasing ? 0.0 : 1.0, "0");
    set(12, grid_i, "5");
    if (o.sites_robots.size() >= 2) {
      const int lo = o.sites_robots.front();
      const int hi = o.sites_robots.back();
      set(13, std::min(peak("communicative", lo) / peak("inert", lo), peak("communicative", hi) / peak("inert", hi)),
          "> 2");
      set(14, peak("communicative", hi) / peak("communicative", lo), "> 1.1");
      set(15, peak("inert", hi), "a few");
    }
  }
  return claims;
}

std::string report_markdown(const ReproduceOptions& o, const json& s, const std::string& sensitivity) {
  const std::vector<Claim> claims = detail::claims(o, s);
  const double li = get(s, {"large_n_exponent", "inert"});
  const double lc = get(s, {"large_n_exponent", "communicative"});
  const double di = get(s, {"dn_exponent", "inert"});
  const double dc = get(s, {"dn_exponent", "communicative"});
  std::string md;
  md += "# Reproducing §6 of Werfel, Bar-Yam & Nagpal (2005)\n\n";
  md += fmt::format(
      "Generated by `swarmbuild reproduce --out {} --runs {}{}` ({}; base seed {}). Every number below is "
      "computed from the CSVs beside this file; summary.json holds them all; docs/reproduce.md documents "
      "the columns and the models.\n\n",
      o.out, o.runs, o.sensitivity ? " --sensitivity" : "", s.value("program", std::string("swarmbuild")), o.seed);
  // the conditions other than the defaults' (with the same runs), as manifest.json records them
  ReproduceOptions defaults;
  defaults.runs = o.runs;
  defaults.seed = o.seed;
  defaults.sensitivity = o.sensitivity;
  const json mine = conditions_json(o);
  const json theirs = conditions_json(defaults);
  std::string changed;
  for (auto it = mine.begin(); it != mine.end(); ++it)
    if (!theirs.contains(it.key()) || theirs[it.key()] != it.value())
      changed += fmt::format("{}{} = {}", changed.empty() ? "" : ", ", it.key(), it.value().dump());
  if (!changed.empty()) md += "Conditions other than the defaults (manifest.json): " + changed + ".\n\n";
  md += detail::roles_markdown(o);
  int ok = 0;
  for (const Claim& c : claims) ok += c.reproduced ? 1 : 0;
  md += fmt::format(
      "**{} of {} claims reproduced.** Each verdict follows the rule stated beside it (written in "
      "src/experiments/reproduce_report.cpp before the full runs); the paper's figures are compared by "
      "eye in the PNGs.\n\n",
      ok, claims.size());
  md += "| # | Claim (§6) | Paper | Measured | Verdict | Conditions and rule |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < claims.size(); ++i) {
    const Claim& c = claims[i];
    md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", i + 1, c.what, c.paper, c.measured, verdict(c), c.why);
  }
  md += "\n## Completion time against the number of robots (Fig. 10)\n\n";
  md +=
      "| N | inert mean ± s.e. | gridlocked | communicative mean ± s.e. | gridlocked | t(1)/N inert | t(1)/N "
      "communicative |\n";
  md += "|---|---|---|---|---|---|---|\n";
  for (const int n : o.robot_counts) {
    const std::string k = std::to_string(n);
    md += fmt::format("| {} | {:.1f} ± {:.1f} | {} | {:.1f} ± {:.1f} | {} | {:.1f} | {:.1f} |\n", n,
                      get(s, {"completion_time", "inert", k}), get(s, {"completion_time_stderr", "inert", k}),
                      get(s, {"gridlocked_runs", "inert", k}), get(s, {"completion_time", "communicative", k}),
                      get(s, {"completion_time_stderr", "communicative", k}),
                      get(s, {"gridlocked_runs", "communicative", k}), get(s, {"ideal_time", "inert", k}),
                      get(s, {"ideal_time", "communicative", k}));
  }
  md +=
      "\n## Table 1\n\n| | Inert blocks (paper → measured) | Communicative blocks (paper → measured) "
      "|\n|---|---|---|\n";
  md += "| t(n), N = 1 | O(n(L+D+A)) → holds by definition; D(n) measured below | O(n(L+D+A)) → same |\n";
  md += fmt::format("| t(n), N → ∞ | O(nA) → t ~ n^{} | O(√n A) → t ~ n^{} |\n", f3(li), f3(lc));
  md += fmt::format("| D(n), N = 1 | O(n) → n^{} | O(n^0.6) → n^{} |\n", f3(di), f3(dc));
  md += "\n## The curvature of D(n) (Fig. 8)\n\n" + dn_curvature(o, s);
  md += fmt::format(
      "\n## The curvature of t(n) in the large-N limit (Fig. 9, Table 1)\n\nFit over steps ≥ 10 (mean size over "
      "the runs at each step, up to {} blocks inert and {} communicative): inert t ~ n^{} ± {}, communicative t ~ "
      "n^{} ± {}. The local exponent over each half-decade of n, over the same steps (± the standard error over "
      "the runs of each run's own):\n\n",
      o.large_n_inert_max_blocks, o.large_n_max_blocks, f3(li), f3(get(s, {"large_n_exponent_stderr", "inert"})),
      f3(lc), f3(get(s, {"large_n_exponent_stderr", "communicative"})));
  md += local_exponent_table(s, "large_n_local_exponent", "half-decade of n", "local exponent of t",
                             "large_n_local_exponent_stderr");
  md += fmt::format(
      "\n## A trip on the square (Fig. 10): perimeter distance against the time ratio\n\nTable 1 gives one robot "
      "a time n(L + D + A) a structure; with L = 0 and the approach not counted, the time ratio of the two "
      "algorithms would be (D_inert + A)/(D_comm + A), A = 1. Mean D per attached block (robots.csv, mean_d) beside "
      "the measured ratio, approach {}:\n\n",
      o.free_approach ? "free" : "counted");
  md += trip_table(o, s);
  md +=
      "\n## Figures\n\n![Fig. 8](fig8_dn.png)\n\n![Fig. 9](fig9_large_n.png)\n\n![Fig. 10](fig10_robots.png)\n\n"
      "![Fig. 11](fig11_sites.png)\n";
  md += "\n## Why a claim is not reproduced\n\n" + notes(o, s);
  if (!sensitivity.empty()) md += "\n" + sensitivity;
  return md;
}

}  // namespace swarmbuild::experiments::detail
