#include "sim/compare_seeds.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

#include "sim/compare.h"
#include "sim/output.h"

namespace heavesim {

namespace {

bool Eligible(const nlohmann::ordered_json& cell) {
  return cell["n_failed"].get<long>() == 0 && cell.contains("ce_ci95_low_percent") &&
         cell["W_violations"].get<long>() == 0 && cell["dW_violations"].get<long>() == 0;
}

// "3 (FAILED at 1.2 s: reason)" for each failed seed of a cell
std::string FailedSeedsLine(const nlohmann::ordered_json& cell) {
  std::string line;
  for (const auto& row : cell["per_seed"]) {
    if (row["status"] == "ok") continue;
    line += (line.empty() ? "" : "; ") + std::string("seed ") + std::to_string(row["seed"].get<std::uint64_t>()) + " " +
            FailedCell(row);
  }
  return line;
}

std::string CellMarkdown(const nlohmann::ordered_json& cell) {
  std::ostringstream md;
  md << "| " << cell["scenario"].get<std::string>() << " | " << cell["controller"].get<std::string>() << " | ";
  if (!cell.contains("ce_mean_percent")) {
    md << "no seed ran to its end";
  } else {
    md << "**" << Fixed(cell["ce_mean_percent"].get<double>(), 2) << "**";
    if (cell.contains("ce_ci95_half_width_percent"))
      md << " +/- " << Fixed(cell["ce_ci95_half_width_percent"].get<double>(), 2);
  }
  md << " | " << cell["n_ok"].get<long>() << " / " << cell["n_failed"].get<long>() << " | ";
  if (cell.contains("effort")) {
    const auto& e = cell["effort"];
    md << cell["W_violations"].get<long>() << "/" << cell["dW_violations"].get<long>() << " | "
       << Fixed(e["rms_current_A"].get<double>(), 1) << " | " << Fixed(e["peak_current_A"].get<double>(), 1) << " | "
       << Fixed(e["peak_power_kW"].get<double>(), 1) << " | " << DwCell(e) << " | "
       << Fixed(e["energy_per_min_kJ"].get<double>(), 1) << " |";
  } else {
    md << " | | | | | |";
  }
  md << (cell["claimed_best"].get<bool>() ? " **best** |" : " |") << "\n";
  return md.str();
}

}  // namespace

nlohmann::ordered_json SeedCell(const std::string& scenario, const std::string& controller,
                                const std::vector<SeedRun>& runs) {
  nlohmann::ordered_json cell;
  cell["scenario"] = scenario;
  cell["controller"] = controller;
  std::vector<double> ce, rms_current, rms_dw, rms_command_dw, energy;
  double peak_current = 0.0, peak_power = 0.0;
  long w_violations = 0, dw_violations = 0;
  nlohmann::ordered_json failed = nlohmann::ordered_json::array(), per_seed = nlohmann::ordered_json::array();
  for (const SeedRun& r : runs) {
    nlohmann::ordered_json row;
    row["seed"] = r.seed;
    for (const auto& [k, v] : r.row.items())
      if (k != "scenario" && k != "controller") row[k] = v;
    per_seed.push_back(row);
    // a failed seed is counted, never averaged in: its figures cover part of a run
    if (r.row["status"] != "ok" || !r.row.contains("ce_percent")) {
      failed.push_back(r.seed);
      continue;
    }
    ce.push_back(r.row["ce_percent"].get<double>());
    rms_current.push_back(r.row["rms_current_A"].get<double>());
    rms_dw.push_back(r.row["rms_dW_dt_mps2"].get<double>());
    if (r.row.contains("rms_command_dW_dt_mps2")) rms_command_dw.push_back(r.row["rms_command_dW_dt_mps2"].get<double>());
    energy.push_back(r.row["energy_per_min_kJ"].get<double>());
    peak_current = std::max(peak_current, r.row["peak_current_A"].get<double>());
    peak_power = std::max(peak_power, r.row["peak_power_kW"].get<double>());
    w_violations += r.row["W_violations"].get<long>();
    dw_violations += r.row["dW_violations"].get<long>();
  }
  cell["n_seeds"] = runs.size();
  cell["n_ok"] = ce.size();
  cell["n_failed"] = failed.size();
  cell["failed_seeds"] = failed;
  cell["status"] = failed.empty() ? "ok" : "failed_seeds";
  if (!ce.empty()) {
    const MeanInterval m = StudentInterval(ce, 0.95);
    cell["ce_mean_percent"] = m.mean;
    if (m.has_interval) {
      cell["ce_stddev_percent"] = m.stddev;
      cell["ce_ci95_half_width_percent"] = m.half_width;
      cell["ce_ci95_low_percent"] = m.low();
      cell["ce_ci95_high_percent"] = m.high();
    }
    cell["W_violations"] = w_violations;
    cell["dW_violations"] = dw_violations;
    auto mean = [](const std::vector<double>& v) { return StudentInterval(v).mean; };
    cell["effort"] = {{"rms_current_A", mean(rms_current)},
                      {"peak_current_A", peak_current},
                      {"peak_power_kW", peak_power},
                      {"rms_dW_dt_mps2", mean(rms_dw)},
                      {"energy_per_min_kJ", mean(energy)}};
    // a mean of the command's figure only when every seed has one
    if (rms_command_dw.size() == ce.size()) cell["effort"]["rms_command_dW_dt_mps2"] = mean(rms_command_dw);
  }
  if (!runs.empty() && runs.front().row.contains("paper_ce_percent"))
    cell["paper_ce_percent"] = runs.front().row["paper_ce_percent"];
  cell["claimed_best"] = false;
  cell["per_seed"] = per_seed;
  return cell;
}

void MarkClaimedWins(nlohmann::ordered_json& cells) {
  std::vector<std::string> scenarios;
  for (const auto& c : cells)
    if (std::find(scenarios.begin(), scenarios.end(), c["scenario"]) == scenarios.end())
      scenarios.push_back(c["scenario"].get<std::string>());
  for (const std::string& s : scenarios) {
    // the eligible cells of the scenario by mean CE, the first given first among equals
    std::vector<std::size_t> ranked;
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (cells[i]["scenario"] == s && Eligible(cells[i])) ranked.push_back(i);
    std::stable_sort(ranked.begin(), ranked.end(), [&](std::size_t a, std::size_t b) {
      return cells[a]["ce_mean_percent"].get<double>() > cells[b]["ce_mean_percent"].get<double>();
    });
    if (ranked.size() < 2) continue;
    const auto& best = cells[ranked[0]];
    const auto& next = cells[ranked[1]];
    if (best["ce_ci95_low_percent"].get<double>() > next["ce_ci95_high_percent"].get<double>())
      cells[ranked[0]]["claimed_best"] = true;
  }
}

void WriteSeedTables(const std::vector<SeedRun>& runs, const SeedRange& seeds, const std::string& out_dir) {
  // the cells in the order their first run was given
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, std::vector<SeedRun>> by_cell;
  for (const SeedRun& r : runs) {
    const auto key = std::make_pair(r.scenario, r.controller);
    if (!by_cell.count(key)) order.push_back(key);
    by_cell[key].push_back(r);
  }
  nlohmann::ordered_json cells = nlohmann::ordered_json::array();
  for (const auto& key : order) cells.push_back(SeedCell(key.first, key.second, by_cell[key]));
  MarkClaimedWins(cells);
  const std::filesystem::path dir(out_dir);
  WriteJson((dir / "table.json").string(), cells);

  std::ostringstream md;
  md << "# Compensation efficiency over seeds " << seeds.first << ".." << seeds.last << "\n\n"
     << "CE = (1 - std(d)/std(h)) x 100 %, h from the passive run of the same scenario and seed (the seed\n"
     << "draws the sea's phases and the sensors' noise). Each cell: the mean CE of the seeds that ran to their\n"
     << "end, +/- the half-width of its 95 % Student t interval (t_{0.975,n-1} s / sqrt(n)); seeds ok / failed\n"
     << "(a failed seed is counted, never averaged in); W / dW violations summed over the seeds; effort: the\n"
     << "seeds' mean rms current, rms dW/dt per control period (the controller's command / the rope's) and\n"
     << "energy drawn from the bus per minute, their largest peak current and power.\n"
     << "**best**: the highest mean whose interval lies above the next controller's, all seeds ok and within\n"
     << "Formula (37) (docs/comparisons.md).\n\n"
     << "| scenario | controller | CE % (95 % interval) | seeds ok / failed | W/dW violations | rms current A "
        "| peak current A | peak power kW | rms dW/dt m/s^2 command / rope | energy kJ/min | claimed win |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& cell : cells) md << CellMarkdown(cell);
  std::string failed;
  for (const auto& cell : cells)
    if (cell["n_failed"].get<long>() > 0)
      failed += "- " + cell["scenario"].get<std::string>() + " / " + cell["controller"].get<std::string>() + ": " +
                FailedSeedsLine(cell) + "\n";
  if (!failed.empty()) md << "\nFailed seeds:\n\n" << failed;
  WriteFileAtomically((dir / "table.md").string(), md.str());
}

}  // namespace heavesim
