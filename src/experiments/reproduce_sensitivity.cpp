// `swarmbuild reproduce --sensitivity`: every unstated choice of §6's models run one option at a
// time against the default, and the combinations that matter (docs/reproduce.md), judged by the
// same claims and rules as the default (reproduce_report.cpp).

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "reproduce_detail.hpp"
#include "swarmbuild/world/rules.hpp"

namespace swarmbuild::experiments {

namespace {

/// "A:B" with whole numbers 1 <= A < B; false otherwise.
bool parse_range(const std::string& text, std::int64_t& a, std::int64_t& b) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 >= text.size()) return false;
  char* end = nullptr;
  const std::string left = text.substr(0, colon);
  const std::string right = text.substr(colon + 1);
  a = std::strtoll(left.c_str(), &end, 10);
  if (*end != '\0') return false;
  b = std::strtoll(right.c_str(), &end, 10);
  if (*end != '\0') return false;
  return a >= 1 && b > a;
}

}  // namespace

std::string parse_fit_range(const std::string& text, std::int64_t max_n, std::int64_t& a, std::int64_t& b) {
  if (!parse_range(text, a, b))
    return fmt::format("--dn-fit-range: '{}' is not A:B with whole numbers 1 <= A < B", text);
  if (b > max_n) return fmt::format("--dn-fit-range: {} is beyond --dn-max-blocks {}", b, max_n);
  return {};
}

std::string reproduce_options_problem(const ReproduceOptions& o) {
  world::ApproachPath path{};
  if (!world::parse_rule(o.approach_path, world::kApproachPathNames, path))
    return "--approach-path: unknown path '" + o.approach_path +
           "' (known: line, axis_first, larger_first, random_manhattan)";
  world::GiveUpRule rule{};
  if (!world::parse_rule(o.give_up_rule, world::kGiveUpRuleNames, rule))
    return "--give-up-rule: unknown rule '" + o.give_up_rule + "' (known: linear, fixed, ahead_blocked)";
  world::InertFence fence{};
  if (!world::parse_rule(o.inert_fence, world::kInertFenceNames, fence))
    return "--inert-fence: unknown rule '" + o.inert_fence + "' (known: passed, ignored)";
  world::Reenter reenter{};
  if (!world::parse_rule(o.reenter, world::kReenterNames, reenter))
    return "--reenter: unknown rule '" + o.reenter + "' (known: new_point, same_point)";
  world::UpdateOrder order{};
  if (!world::parse_rule(o.update_order, world::kUpdateOrderNames, order))
    return "--update-order: unknown order '" + o.update_order + "' (known: sequential_random, synchronous)";
  if (o.sites_definition != "granted" && o.sites_definition != "occupied" && o.sites_definition != "segments")
    return "--sites-definition: unknown definition '" + o.sites_definition + "' (known: granted, occupied, segments)";
  if (o.claim8_reading != "every_n" && o.claim8_reading != "mean_over_n")
    return "--claim8-reading: unknown reading '" + o.claim8_reading + "' (known: every_n, mean_over_n)";
  if (o.dn_sampling != "every_n" && o.dn_sampling != "log")
    return "--dn-sampling: unknown sampling '" + o.dn_sampling + "' (known: every_n, log)";
  if (o.dn_fit_min < 1 || (o.dn_fit_max != 0 && o.dn_fit_max <= o.dn_fit_min))
    return fmt::format("--dn-fit-range: {}:{} is not A:B with 1 <= A < B", o.dn_fit_min, o.dn_fit_max);
  if (o.dn_fit_max > o.dn_max_blocks)
    return fmt::format("--dn-fit-range: {} is beyond --dn-max-blocks {}", o.dn_fit_max, o.dn_max_blocks);
  return detail::roles_problem(o);
}

std::vector<SensitivityVariant> sensitivity_variants(const ReproduceOptions& base) {
  std::vector<SensitivityVariant> v;
  // one option of one choice: what it changes and which experiments it reruns
  const auto add = [&](std::string choice, std::string name, std::function<void(ReproduceOptions&)> apply,
                       bool dn_inert, bool dn_comm, bool square) {
    v.push_back({std::move(choice), std::move(name), std::move(apply), dn_inert, dn_comm, square});
  };
  const std::string top = std::to_string(base.dn_max_blocks);
  // D(n), Fig. 8: the communicative structure's target (inert ones grow without bound)
  for (const char* t : {"square:45", "disc:25"})
    add(
        "dn_target", fmt::format("dn_target={}", t),
        [t](ReproduceOptions& o) { (void)parse_dn_target(t, nullptr, o.dn_target); }, false, true, false);
  // the D(n) robot's path to the structure
  for (const char* a : {"axis_first", "larger_first", "random_manhattan"})
    add(
        "dn_approach", fmt::format("dn_approach={}", a),
        [a](ReproduceOptions& o) { (void)parse_approach(a, o.dn_approach); }, true, true, false);
  // the fit: its range and its sampling (the default's runs, fitted otherwise)
  for (const std::int64_t lo : {std::int64_t{10}, std::int64_t{100}})
    if (lo < base.dn_max_blocks)
      add(
          "dn_fit_range", fmt::format("dn_fit_range={}:{}", lo, top), [lo](ReproduceOptions& o) { o.dn_fit_min = lo; },
          false, false, false);
  add(
      "dn_sampling", "dn_sampling=log", [](ReproduceOptions& o) { o.dn_sampling = "log"; }, false, false, false);
  // Fig. 10 and 11: the approach's cost and path, the give-up rule, the fence
  add(
      "approach_cost", "approach_cost=free", [](ReproduceOptions& o) { o.free_approach = true; }, false, false, true);
  for (const char* a : {"axis_first", "larger_first", "random_manhattan"})
    add(
        "approach_path", fmt::format("approach_path={}", a), [a](ReproduceOptions& o) { o.approach_path = a; }, false,
        false, true);
  for (const char* r : {"fixed", "ahead_blocked"})
    add(
        "give_up_rule", fmt::format("give_up_rule={}", r), [r](ReproduceOptions& o) { o.give_up_rule = r; }, false,
        false, true);
  add(
      "give_up_rule", "give_up_steps=0", [](ReproduceOptions& o) { o.give_up_steps = 0.0; }, false, false, true);
  add(
      "inert_fence", "inert_fence=ignored", [](ReproduceOptions& o) { o.inert_fence = "ignored"; }, false, false, true);
  // gridlock (claim 13): where a robot that gave up comes back in, and the update order
  add(
      "reenter", "reenter=same_point", [](ReproduceOptions& o) { o.reenter = "same_point"; }, false, false, true);
  add(
      "update_order", "update_order=synchronous", [](ReproduceOptions& o) { o.update_order = "synchronous"; }, false,
      false, true);
  // the readings of Fig. 10 and 11's claims (the default's runs, read otherwise)
  for (const char* d : {"occupied", "segments"})
    add(
        "sites_definition", fmt::format("sites_definition={}", d), [d](ReproduceOptions& o) { o.sites_definition = d; },
        false, false, false);
  add(
      "claim8_reading", "claim8_reading=mean_over_n", [](ReproduceOptions& o) { o.claim8_reading = "mean_over_n"; },
      false, false, false);
  // combinations that matter: the axis path with a compact finite target (D(n)); a free
  // approach with the axis path and with the other give-up rule (Fig. 10); the same re-entry
  // point with the synchronous update (gridlock, claim 13)
  add(
      "combination", "dn_approach=axis_first+dn_target=square:45",
      [](ReproduceOptions& o) {
        (void)parse_approach("axis_first", o.dn_approach);
        (void)parse_dn_target("square:45", nullptr, o.dn_target);
      },
      true, true, false);
  add(
      "combination", "approach_cost=free+approach_path=axis_first",
      [](ReproduceOptions& o) {
        o.free_approach = true;
        o.approach_path = "axis_first";
      },
      false, false, true);
  add(
      "combination", "approach_cost=free+give_up_rule=ahead_blocked",
      [](ReproduceOptions& o) {
        o.free_approach = true;
        o.give_up_rule = "ahead_blocked";
      },
      false, false, true);
  add(
      "combination", "reenter=same_point+update_order=synchronous",
      [](ReproduceOptions& o) {
        o.reenter = "same_point";
        o.update_order = "synchronous";
      },
      false, false, true);
  add(
      "combination", "approach_cost=free+claim8_reading=mean_over_n",
      [](ReproduceOptions& o) {
        o.free_approach = true;
        o.claim8_reading = "mean_over_n";
      },
      false, false, true);
  return v;
}

namespace detail {

ReproduceOptions variant_options(const ReproduceOptions& o, const SensitivityVariant& v) {
  ReproduceOptions ov = o;
  ov.sensitivity = false;
  v.apply(ov);
  return ov;
}

std::string variant_dir(const ReproduceOptions& o, const SensitivityVariant& v) {
  std::string name = v.name;
  for (char& c : name)
    if (c == '=' || c == ':' || c == '+') c = c == '+' ? '.' : '-';
  return o.out + "/sensitivity/" + name;
}

int sensitivity_dn_runs(const ReproduceOptions& o) { return std::max(1, std::min(o.runs, o.sensitivity_dn_runs)); }

std::string sensitivity_csv(const std::vector<VariantClaims>& variants) {
  std::string csv = std::string(kSensitivityHeader) + "\n";
  for (const VariantClaims& v : variants)
    for (std::size_t i = 0; i < v.claims.size(); ++i) {
      const Claim& c = v.claims[i];
      // the detail is free text: quoted, with quotes doubled (RFC 4180)
      std::string detail;
      for (const char ch : c.measured) detail += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      csv += fmt::format("{},{},{},{:.6g},{},{},\"{}\"\n", v.name, v.choice, i + 1, c.value,
                         c.paper_value.find(',') == std::string::npos ? c.paper_value : "\"" + c.paper_value + "\"",
                         c.reproduced ? "reproduced" : "not reproduced", detail);
    }
  return csv;
}

std::string sensitivity_markdown(const ReproduceOptions& o, const std::vector<VariantClaims>& variants,
                                 double wall_seconds, const std::string& free_trip) {
  if (variants.empty()) return {};
  const std::size_t n_claims = variants.front().claims.size();
  std::string md = "## Sensitivity: which modelling choices each claim depends on\n\n";
  md += fmt::format(
      "Generated with `--sensitivity`: every choice the paper leaves unstated, one option at a time against the "
      "default, then a few combinations ({} variants; sensitivity.csv has one row per variant and claim; "
      "docs/reproduce.md describes each option and what the paper says of it). A variant reruns only the "
      "experiments it changes, with the default's seeds (common random numbers), and reuses the default's runs for "
      "the rest; D(n) variants use {} runs a variant, Fig. 10 and 11 variants {} runs a point. Verdicts follow the "
      "same rules as the table above. Took {:.0f} s in all, with the default.\n\n",
      variants.size() - 1, sensitivity_dn_runs(o), o.runs, wall_seconds);
  md +=
      "**The paper model, by a rule fixed before the runs** (src/experiments/reproduce_sensitivity.cpp, "
      "docs/reproduce.md): for each choice, the option the paper's own words select, and the default where they "
      "select none. §6.2 says 'if blocked by another robot in front of it, a robot waits for the first to move on "
      "before continuing', so its robots do not give up: give_up_steps=0. Every other choice keeps the default: "
      "§6.1 and §6.2 say robots 'approach the structure from a circle' (the approach is walked: counted) and "
      "'move toward the marker' (no path given: line); Fig. 8's fit is 'the least-squares best fit on this "
      "log-log scale' (every n of the plot: 1..max); Fig. 11 counts 'sites at which block placement would in "
      "theory be permissible' (granted); claim 8 is 'by more than a factor of 2 on average, consistently for all "
      "numbers of robots tested' (every N); the fence, the give-up rule's form, the D(n) target, where a robot that "
      "gave up comes back in "
      "(reenter) and the update order (update_order) are not described. The paper model is adopted as a `--model "
      "paper` preset only if it reproduces all the claims.\n\n";
  // the grid: variants against claims
  md += "| variant | reproduced |";
  for (std::size_t i = 0; i < n_claims; ++i) md += fmt::format(" {} |", i + 1);
  md += "\n|---|---|";
  for (std::size_t i = 0; i < n_claims; ++i) md += "---|";
  md += "\n";
  const VariantClaims* all = nullptr;
  const VariantClaims* paper = nullptr;
  for (const VariantClaims& v : variants) {
    int ok = 0;
    for (const Claim& c : v.claims) ok += c.reproduced ? 1 : 0;
    if (ok == static_cast<int>(n_claims) && all == nullptr) all = &v;
    if (v.name == "give_up_steps=0") paper = &v;
    md += fmt::format("| {} | {} of {} |", v.name, ok, n_claims);
    for (const Claim& c : v.claims) md += c.reproduced ? " ✓ |" : " · |";
    md += "\n";
  }
  // each claim: the variants under which it holds and fails, with the numbers (a variant that
  // changes neither the verdict nor the number is not named again)
  md +=
      "\n**Each claim: the default, then every variant that changes its number or its verdict** (the number the "
      "verdict turns on, in sensitivity.csv's `measured`; the other variants leave the claim as the default has "
      "it):\n\n";
  const std::vector<Claim>& base = variants.front().claims;
  for (std::size_t i = 0; i < n_claims; ++i) {
    std::string holds;
    std::string fails;
    for (std::size_t k = 1; k < variants.size(); ++k) {
      const Claim& c = variants[k].claims[i];
      if (c.reproduced == base[i].reproduced && std::abs(c.value - base[i].value) <= 1e-9 * (1.0 + std::abs(c.value)))
        continue;
      std::string& list = c.reproduced ? holds : fails;
      list += fmt::format("{}{} ({:.3g})", list.empty() ? "" : ", ", variants[k].name, c.value);
    }
    md += fmt::format("{}. {} — paper {}; default {:.3g}, {}. Holds under: {}. Fails under: {}.\n", i + 1, base[i].what,
                      base[i].paper_value, base[i].value, base[i].reproduced ? "reproduced" : "not reproduced",
                      holds.empty() ? "no other variant" : holds, fails.empty() ? "no other variant" : fails);
  }
  md += "\n";
  // gridlock (claim 13) under the choices that bear on it and wherever a run gridlocked, with the runs by N
  std::string gridlock;
  for (const VariantClaims& v : variants) {
    const bool bears = v.name == "default" || v.choice == "give_up_rule" || v.choice == "reenter" ||
                       v.choice == "update_order" || v.name.find("give_up") != std::string::npos ||
                       v.name.find("reenter") != std::string::npos || v.name.find("update_order") != std::string::npos;
    if (v.claims.size() < 13) continue;
    const Claim& c = v.claims[12];
    if (!bears && c.value == 0.0) continue;
    gridlock += fmt::format("| {} | {} | {} |\n", v.name, c.measured, c.reproduced ? "reproduced" : "not reproduced");
  }
  if (!gridlock.empty())
    md +=
        "**Gridlock (claim 13) under the give-up rule, the re-entry point and the update order, and under every "
        "other variant in which a run gridlocked**: the paper has "
        "5 gridlocked inert runs in 200, all at N = 84 and 100, and none with communicative blocks (gridlocked: "
        "no attachment for 12000 steps).\n\n| variant | gridlocked runs | verdict |\n|---|---|---|\n" +
        gridlock + "\n";
  if (!free_trip.empty())
    md +=
        "**Fig. 10 with the approach free** (approach_cost=free): mean D per attached block and the ratio Table 1 "
        "implies, beside the measured time ratio (compare the counted table above):\n\n" +
        free_trip + "\n";
  if (paper != nullptr) {
    int ok = 0;
    for (const Claim& c : paper->claims) ok += c.reproduced ? 1 : 0;
    md += fmt::format("**The paper model** (give_up_steps=0, the default otherwise) reproduces {} of {} claims{}.\n\n",
                      ok, n_claims, ok == static_cast<int>(n_claims) ? "" : ", so it is not made a preset");
  }
  md += all != nullptr
            ? fmt::format("**One model reproduces every claim:** {}.\n", all->name)
            : std::string(
                  "**No single variant reproduces every claim.** The default stays as it is: it is the "
                  "simulator's own model (the straight-line approach, §4.1's give-up rule at its "
                  "default scale, the fence counted as passed), chosen before any comparison with the paper, "
                  "and changing it to the variant that scores best would be tuning to the paper's numbers.\n");
  return md;
}

}  // namespace detail

}  // namespace swarmbuild::experiments
