#include "sim/tune.h"

#include <boost/math/tools/minima.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <unistd.h>

#include "common/format_number.h"
#include "scenario/scenario_loader.h"
#include "sim/parallel_for.h"
#include "sim/run.h"

namespace heavesim {

namespace {

namespace fs = std::filesystem;

// shortest text that reads back as the same double: the fragment reproduces the search's gains
std::string Exact(double v) {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

std::string Short(double v) { return PrintfNumber("%.4f", v); }

// a gain for a reader of the scores (the YAML below them has the exact values)
std::string Readable(double v) { return PrintfNumber("%.8g", v); }

std::string LeafKey(const std::string& key) { return key.substr(key.rfind('.') + 1); }

struct SeedOutcome {
  bool ok = false;
  double ce_percent = 0.0;
  std::string problem;  // why the seed breaks the rule
};

class Search {
 public:
  Search(const TuneRequest& request, std::vector<TunedGain> gains, std::string scratch)
      : request_(request), gains_(std::move(gains)), scratch_(std::move(scratch)) {}

  // the evaluations of many gain vectors at once: every (vector, seed) on the pool
  std::vector<std::size_t> EvaluateAll(const std::vector<std::vector<double>>& points) {
    std::vector<std::size_t> out(points.size());
    std::vector<std::vector<double>> todo;
    for (const auto& p : points)
      if (!known_.count(p) && std::find(todo.begin(), todo.end(), p) == todo.end()) todo.push_back(p);
    const std::uint64_t n_seeds = request_.seeds.count();
    std::vector<SeedOutcome> outcomes(todo.size() * n_seeds);
    ParallelFor(outcomes.size(), request_.jobs, [&](std::size_t i) {
      outcomes[i] = RunOne(todo[i / n_seeds], request_.seeds.first + i % n_seeds, evaluations_.size() + i / n_seeds);
    });
    for (std::size_t k = 0; k < todo.size(); ++k) {
      TuneEvaluation e;
      e.gains = todo[k];
      e.feasible = true;
      int problems = 0;
      for (std::uint64_t s = 0; s < n_seeds; ++s) {
        const SeedOutcome& o = outcomes[k * n_seeds + s];
        if (o.ok) {
          e.ce_percent.push_back(o.ce_percent);
          continue;
        }
        e.feasible = false;
        if (problems++ < 2)
          e.infeasible_because += (e.infeasible_because.empty() ? "" : "; ") + std::string("seed ") +
                                  std::to_string(request_.seeds.first + s) + " " + o.problem;
      }
      if (e.feasible) {
        e.mean_ce_percent = StudentInterval(e.ce_percent).mean;
      } else {
        e.ce_percent.clear();
        if (problems > 2) e.infeasible_because += "; " + std::to_string(problems - 2) + " more seeds";
      }
      known_[e.gains] = evaluations_.size();
      evaluations_.push_back(std::move(e));
      if (request_.progress) request_.progress(double(evaluations_.size()), double(planned_));
    }
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = known_.at(points[i]);
    return out;
  }

  // the rule as a cost to minimise: feasible gains by -mean CE, every infeasible one
  // above every feasible one (CE is at most 100 %)
  double Cost(const std::vector<double>& g) {
    const TuneEvaluation& e = evaluations_[EvaluateAll({g})[0]];
    return e.feasible ? -e.mean_ce_percent : 1e9;
  }

  // the best by the rule; among equals the first evaluated
  std::size_t Best() const {
    std::size_t best = 0;
    for (std::size_t i = 1; i < evaluations_.size(); ++i) {
      const TuneEvaluation &e = evaluations_[i], &b = evaluations_[best];
      if (e.feasible && (!b.feasible || e.mean_ce_percent > b.mean_ce_percent)) best = i;
    }
    return best;
  }

  void Plan(std::size_t n) { planned_ = n; }
  const TuneEvaluation& at(std::size_t i) const { return evaluations_[i]; }
  std::vector<TuneEvaluation> Take() { return std::move(evaluations_); }

 private:
  SeedOutcome RunOne(const std::vector<double>& g, std::uint64_t seed, std::size_t index) {
    std::vector<std::string> sets = request_.sets;
    sets.push_back("control.controller=" + request_.controller);
    sets.push_back("seed=" + std::to_string(seed));
    for (std::size_t k = 0; k < gains_.size(); ++k) sets.push_back(gains_[k].key + "=" + Exact(g[k]));
    SeedOutcome o;
    ScenarioLoad load = LoadScenario(request_.scenario_path, sets);
    if (!load.ok()) {
      o.problem = "does not load: " + (load.errors.empty() ? std::string("?") : load.errors[0].Format());
      return o;
    }
    RunOptions run;
    run.out_dir = scratch_ + "/e" + std::to_string(index) + "-s" + std::to_string(seed);
    run.write_timeseries = false;
    nlohmann::ordered_json sum;
    try {
      sum = RunScenario(*load.scenario, run).summary;
    } catch (const std::exception& e) {
      o.problem = std::string("failed: ") + e.what();
      return o;
    }
    std::error_code ec;
    fs::remove_all(run.out_dir, ec);
    const std::string status = sum.value("status", "failed");
    if (status != "ok" || !sum.contains("compensation")) {
      o.problem = status + (sum.contains("reason") ? ": " + sum["reason"].get<std::string>() : std::string());
      return o;
    }
    const auto& limits = sum["compensation"]["limits"];
    const long w = limits["W_violations"].get<long>(), dw = limits["dW_violations"].get<long>();
    if (w > 0 || dw > 0) {
      o.problem = std::to_string(w) + " W / " + std::to_string(dw) + " dW violations";
      return o;
    }
    o.ok = true;
    o.ce_percent = sum["compensation"]["ce_percent"].get<double>();
    return o;
  }

  const TuneRequest& request_;
  std::vector<TunedGain> gains_;
  std::string scratch_;
  std::vector<TuneEvaluation> evaluations_;
  std::map<std::vector<double>, std::size_t> known_;
  std::size_t planned_ = 0;
};

std::string GainsText(const std::vector<TunedGain>& gains, const std::vector<double>& g) {
  std::string t;
  for (std::size_t k = 0; k < gains.size(); ++k) t += (k ? " " : "") + LeafKey(gains[k].key) + "=" + Readable(g[k]);
  return t;
}

// the tuned scenario as the fragment's extends: relative to the fragment's directory when
// both are under one top-level directory (a project moved whole keeps working), else absolute
std::string ExtendsPath(const std::string& scenario_path, const std::string& fragment_path) {
  const fs::path scenario = fs::absolute(scenario_path).lexically_normal();
  // a fragment on standard output: relative to the current directory
  const fs::path dir = fragment_path.empty() ? fs::current_path().lexically_normal()
                                             : fs::absolute(fragment_path).lexically_normal().parent_path();
  auto top = [](const fs::path& p) {
    auto it = p.begin();
    return it == p.end() || ++it == p.end() ? fs::path() : *it;  // the component after the root
  };
  if (top(scenario) != top(dir)) return scenario.generic_string();
  return scenario.lexically_relative(dir).generic_string();
}

std::string Fragment(const TuneRequest& req, const Scenario& s, const TuneResult& r) {
  const TuneEvaluation& best = r.evaluations[r.best];
  std::ostringstream y;
  y << "# heavesim tune: the gains of " << req.controller << " for " << s.name << " (scenario hash " << s.content_hash
    << ")\n"
    << "# rule: the highest mean CE over the training seeds among the gains whose every run ends with\n"
    << "#   status ok and 0 W and 0 dW violations (Formula 37, control.limits: "
    << (s.control.limit_mode == LimitMode::kDeviation ? "deviation" : "absolute") << "); a failed run or a\n"
    << "#   violation makes the gains infeasible, never a CE (docs/comparisons.md)\n"
    << "# training seeds: " << req.seeds.first << ".." << req.seeds.last
    << " (report a comparison on other seeds, e.g. compare --seeds " << req.seeds.last + 1 << ".."
    << req.seeds.last + 10 << ")\n"
    << "# search: a grid of " << kTuneGridPoints << " values a factor " << Exact(kTuneGridFactor)
    << " apart per gain around the scenario's own, then Brent's\n"
    << "#   minimiser (Boost.Math) on each gain's logarithm in turn, a factor " << Exact(kTuneGridFactor)
    << " either side, " << kTuneBrentEvaluations << " evaluations each, the bracket moved on\n"
    << "#   (up to " << kTuneBracketMoves << " times) while the best lies at its edge\n";
  if (!req.sets.empty()) {
    y << "# tuned with";
    for (const auto& k : req.sets) y << " --set " << k;
    y << " (not part of this file: give them again)\n";
  }
  y << "# scores, mean CE % over the training seeds, in the order evaluated:\n";
  for (const TuneEvaluation& e : r.evaluations)
    y << "#   " << GainsText(r.gains, e.gains) << ": "
      << (e.feasible ? Short(e.mean_ce_percent) : "infeasible (" + e.infeasible_because + ")") << "\n";
  y << "# chosen: " << GainsText(r.gains, best.gains) << ", mean CE " << Short(best.mean_ce_percent) << " % (seeds";
  for (double ce : best.ce_percent) y << " " << Short(ce);
  y << ")\n"
    << "# use: heavesim run THIS_FILE, or on another scenario";
  for (std::size_t k = 0; k < r.gains.size(); ++k) y << " --set " << r.gains[k].key << "=" << Exact(best.gains[k]);
  y << "\nextends: " << ExtendsPath(req.scenario_path, req.fragment_path) << "\n"
    << "control:\n  controller: " << req.controller << "\n";
  // the gains under their sections, in the order GainsOf gives them
  std::string section;
  for (std::size_t k = 0; k < r.gains.size(); ++k) {
    const std::string& key = r.gains[k].key;
    const std::string sec = key.substr(8, key.rfind('.') - 8);  // after "control."
    if (sec != section) y << "  " << sec << ":\n";
    section = sec;
    y << "    " << LeafKey(key) << ": " << Exact(best.gains[k]) << "\n";
  }
  return y.str();
}

}  // namespace

std::vector<TunedGain> GainsOf(const Scenario& s) {
  const ControllerParams& c = s.control.controller;
  switch (c.kind) {
    case ControllerKind::kPi:
      return {{"control.pi.kp_1ps", c.pi.kp_1ps}, {"control.pi.ki_1ps2", c.pi.ki_1ps2}};
    case ControllerKind::kAdrc:
      return {{"control.adrc.controller_bandwidth_radps", c.adrc.controller_bandwidth_radps},
              {"control.adrc.observer_bandwidth_radps", c.adrc.observer_bandwidth_radps}};
    case ControllerKind::kMptp:
    case ControllerKind::kPsoMptp:
      return {{"control.mptp.r_weight", c.mptp.r_weight}};
    case ControllerKind::kMpc:
      return {{"control.mpc.r_weight", c.mpc.r_weight}};
  }
  return {};
}

TuneResult Tune(const TuneRequest& req) {
  TuneResult r;
  ScenarioLoad load = LoadScenario(req.scenario_path, [&] {
    auto sets = req.sets;
    sets.push_back("control.controller=" + req.controller);
    return sets;
  }());
  if (!load.ok()) {
    r.exit_code = 2;
    for (const Diagnostic& d : load.errors) r.error += d.Format() + "\n";
    return r;
  }
  r.gains = GainsOf(*load.scenario);
  // a gain of 0 (a PI without its integral) has no scale to search around
  for (TunedGain& g : r.gains)
    if (!(g.base > 0.0)) {
      r.exit_code = 2;
      r.error = g.key + ": the search scales the scenario's value, which must be > 0, got " + Exact(g.base) + "\n";
      return r;
    }
  const fs::path scratch = fs::temp_directory_path() / ("heavesim-tune-" + std::to_string(::getpid()));
  Search search(req, r.gains, scratch.string());
  const std::size_t dims = r.gains.size();
  std::size_t grid_size = 1;
  for (std::size_t k = 0; k < dims; ++k) grid_size *= kTuneGridPoints;
  search.Plan(grid_size + dims * kTuneBrentEvaluations);  // without the bracket's moves

  // the grid, every point at once
  std::vector<std::vector<double>> grid;
  for (std::size_t i = 0; i < grid_size; ++i) {
    std::vector<double> g(dims);
    std::size_t rest = i;
    for (std::size_t k = 0; k < dims; ++k) {
      const int step = int(rest % kTuneGridPoints) - kTuneGridPoints / 2;
      rest /= kTuneGridPoints;
      g[k] = r.gains[k].base * std::pow(kTuneGridFactor, step);
    }
    grid.push_back(g);
  }
  search.EvaluateAll(grid);

  // then each gain in turn from the best so far, on its logarithm, over a grid step
  // either side (Brent's evaluations are sequential: each seeds' runs are on the pool)
  for (std::size_t k = 0; k < dims; ++k) {
    // a best at the bracket's edge moves the bracket on, up to kTuneBracketMoves times
    for (int move = 0; move <= kTuneBracketMoves; ++move) {
      const std::vector<double> from = search.at(search.Best()).gains;
      const double centre = std::log(from[k]), reach = std::log(kTuneGridFactor);
      auto cost = [&](double log_gain) {
        std::vector<double> g = from;
        g[k] = std::exp(log_gain);
        return search.Cost(g);
      };
      boost::uintmax_t iterations = kTuneBrentEvaluations;
      boost::math::tools::brent_find_minima(cost, centre - reach, centre + reach, 20, iterations);
      const double moved = std::log(search.at(search.Best()).gains[k]) - centre;
      if (std::abs(moved) < 0.9 * reach) break;
    }
  }
  std::error_code ec;
  fs::remove_all(scratch, ec);
  r.best = search.Best();
  r.evaluations = search.Take();
  if (!r.evaluations[r.best].feasible) {
    r.exit_code = 3;
    r.error = "no gains of " + req.controller + " met the rule (status ok, no W or dW violation) on seeds " +
              std::to_string(req.seeds.first) + ".." + std::to_string(req.seeds.last) + "; the best tried, " +
              GainsText(r.gains, r.evaluations[r.best].gains) + ": " + r.evaluations[r.best].infeasible_because + "\n";
    return r;
  }
  r.fragment = Fragment(req, *load.scenario, r);
  return r;
}

}  // namespace heavesim
