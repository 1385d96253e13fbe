#include "sim/compare.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "sim/compare_seeds.h"
#include "sim/parallel_for.h"
#include "sim/pre_run.h"
#include "sim/run.h"

namespace heavesim {

double PaperCe(const std::string& scenario_name, const std::string& controller) {
  // Section 5 of the paper, CE in %: PI, ADRC, MPTP, PSO-MPTP for Cases 1 to 8
  static const std::map<std::string, std::array<double, 4>> kPaper = {
      {"case1", {95.7, 98.1, 99.3, 99.7}}, {"case2", {94.3, 95.3, 99.0, 99.8}},
      {"case3", {95.4, 98.1, 99.2, 99.9}}, {"case4", {85.3, 91.3, 93.3, 94.1}},
      {"case5", {85.9, 91.9, 92.9, 94.8}}, {"case6", {87.0, 91.0, 93.0, 94.2}},
      {"case7", {89.0, 94.1, 98.3, 99.7}}, {"case8", {90.1, 94.3, 98.8, 99.7}}};
  static const std::map<std::string, int> kColumn = {{"pi", 0}, {"adrc", 1}, {"mptp", 2}, {"pso-mptp", 3}};
  const auto row = kPaper.find(scenario_name);
  const auto col = kColumn.find(controller);
  if (row == kPaper.end() || col == kColumn.end()) return -1.0;
  return row->second[col->second];
}

namespace {

struct JobResult {
  int exit_code = 0;
  nlohmann::ordered_json summary;
};

}  // namespace

// "command / rope"; a plugin without the speed_increment_mps channel has no command figure
std::string DwCell(const nlohmann::ordered_json& figures) {
  const std::string command =
      figures.contains("rms_command_dW_dt_mps2") ? Fixed(figures["rms_command_dW_dt_mps2"].get<double>(), 2) : "-";
  return command + " / " + Fixed(figures["rms_dW_dt_mps2"].get<double>(), 2);
}

namespace {

// the effort table below the CE table: a row per run, in the jobs' order
std::string EffortTable(const nlohmann::ordered_json& table) {
  std::ostringstream md;
  md << "\n## Effort\n\n"
     << "Each run's drive effort from its summary.json (docs/comparisons.md): rms and peak motor current\n"
     << "|i_dq|, peak electrical power, rms dW/dt per control period (the controller's command / the rope's,\n"
     << "measured by the host), energy drawn from the bus per minute.\n\n"
     << "| scenario | controller | rms current A | peak current A | peak power kW | rms dW/dt m/s^2 command / rope "
        "| energy kJ/min |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const auto& row : table) {
    md << "| " << row["scenario"].get<std::string>() << " | " << row["controller"].get<std::string>() << " |";
    if (row["status"] != "ok" || !row.contains("rms_current_A")) {
      md << " " << FailedCell(row) << " | | | | |\n";
      continue;
    }
    md << " " << Fixed(row["rms_current_A"].get<double>(), 1) << " | " << Fixed(row["peak_current_A"].get<double>(), 1)
       << " | " << Fixed(row["peak_power_kW"].get<double>(), 1) << " | " << DwCell(row) << " | "
       << Fixed(row["energy_per_min_kJ"].get<double>(), 1) << " |\n";
  }
  return md.str();
}

}  // namespace

std::string Fixed(double v, int digits) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

// the pipe would end the cell early
std::string FailedCell(const nlohmann::ordered_json& row) {
  const double t = row.value("stopped_at_s", 0.0);
  if (row["status"] == "rope_parted") {
    const double tension = row["rope_parted"].value("tension_N", 0.0);
    char b[96];
    std::snprintf(b, sizeof b, "rope parted at %.1f s (%.3g kN)", t, tension / 1000.0);
    return b;
  }
  std::string reason = row.value("reason", std::string("no reason recorded"));
  for (char& c : reason)
    if (c == '|' || c == '\n') c = ' ';
  if (!row.contains("stopped_at_s")) return "FAILED: " + reason;
  return "FAILED at " + Fixed(t, 1) + " s: " + reason;
}

nlohmann::ordered_json CompareRow(const std::string& s, const std::string& c, const nlohmann::ordered_json& sum) {
  nlohmann::ordered_json row;
  row["scenario"] = s;
  row["controller"] = c;
  row["status"] = sum.value("status", "failed");
  if (sum.contains("reason")) row["reason"] = sum["reason"];
  if (sum.contains("stopped_at_s")) row["stopped_at_s"] = sum["stopped_at_s"];
  if (sum.contains("rope_parted")) row["rope_parted"] = sum["rope_parted"];
  // the figures of a run that stopped early cover part of it: they are not its result
  if (row["status"] == "ok" && sum.contains("compensation")) {
    const auto& comp = sum["compensation"];
    row["ce_percent"] = comp["ce_percent"];
    row["ce_paper_literal_percent"] = comp["ce_paper_literal_percent"];
    row["max_abs_d_m"] = comp["max_abs_d_m"];
    row["W_violations"] = comp["limits"]["W_violations"];
    row["dW_violations"] = comp["limits"]["dW_violations"];
    row["peak_current_A"] = comp["drive"]["peak_current_A"];
    row["rms_current_A"] = comp["drive"]["rms_current_A"];
    row["peak_power_kW"] = comp["drive"]["peak_power_kW"];
    if (comp["drive"].contains("rms_command_dW_dt_mps2"))
      row["rms_command_dW_dt_mps2"] = comp["drive"]["rms_command_dW_dt_mps2"];
    row["rms_dW_dt_mps2"] = comp["limits"]["rms_dW_dt_mps2"];
    row["energy_per_min_kJ"] = comp["drive"]["energy_per_min_kJ"];
  }
  const double paper = PaperCe(s, c);
  if (paper >= 0) row["paper_ce_percent"] = paper;
  return row;
}

int RunCompare(const std::vector<CompareJob>& jobs, const CompareOptions& options) {
  EnsureDirectory(options.out_dir);
  const std::filesystem::path dir(options.out_dir);
  std::vector<JobResult> results(jobs.size());

  // one passive pre-run per scenario, shared by its controllers (the pre-run is the same
  // for all of them), then the driven runs; each is deterministic, so the bytes do not
  // depend on the number of workers
  std::vector<std::string> keys;
  std::vector<std::size_t> key_of(jobs.size());
  std::vector<std::size_t> first_job;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const std::string key = PassivePreRunKey(jobs[i].scenario);
    const auto it = std::find(keys.begin(), keys.end(), key);
    key_of[i] = static_cast<std::size_t>(it - keys.begin());
    if (it == keys.end()) {
      keys.push_back(key);
      first_job.push_back(i);
    }
  }
  std::vector<std::shared_ptr<const PassiveRun>> passive(keys.size());
  ParallelFor(keys.size(), options.jobs, [&](std::size_t k) {
    const Scenario& s = jobs[first_job[k]].scenario;
    if (s.control.mode == WinchMode::kPassive) return;
    try {
      passive[k] = RecordPassiveRun(s);
    } catch (const std::exception&) {
      // left null: the job's own run reports the error
    }
  });
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  ParallelFor(jobs.size(), options.jobs, [&](std::size_t i) {
    const CompareJob& job = jobs[i];
    auto run_dir = dir / SafeName(job.scenario.name) / SafeName(job.controller);
    if (job.seed) run_dir /= "seed-" + std::to_string(*job.seed);
    RunOptions run;
    run.out_dir = run_dir.string();
    run.passive = passive[key_of[i]];
    try {
      RunResult r = RunScenario(job.scenario, run);
      results[i].exit_code = r.exit_code;
      results[i].summary = std::move(r.summary);
    } catch (const std::exception& e) {
      results[i].exit_code = 1;
      results[i].summary = {{"status", "failed"}, {"reason", e.what()}};
    }
    const std::size_t n = ++done;
    if (options.progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      options.progress(double(n), double(jobs.size()));
    }
  });

  // the tables, in the order the jobs were given
  int status = 0;
  for (const JobResult& r : results) {
    if (r.exit_code == kExitRopeParted) {
      if (status == 0) status = kExitRopeParted;
    } else if (r.exit_code != 0) {
      status = kExitNumericalFault;
    }
  }
  if (options.seeds) {
    std::vector<SeedRun> runs;
    for (std::size_t i = 0; i < jobs.size(); ++i)
      runs.push_back({jobs[i].scenario.name, jobs[i].controller, jobs[i].seed.value_or(jobs[i].scenario.seed),
                      CompareRow(jobs[i].scenario.name, jobs[i].controller, results[i].summary)});
    WriteSeedTables(runs, *options.seeds, options.out_dir);
    return status;
  }
  nlohmann::ordered_json table = nlohmann::ordered_json::array();
  std::vector<std::string> scenario_order, controller_order;
  std::map<std::pair<std::string, std::string>, std::size_t> index;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const auto& s = jobs[i].scenario.name;
    const auto& c = jobs[i].controller;
    if (std::find(scenario_order.begin(), scenario_order.end(), s) == scenario_order.end()) scenario_order.push_back(s);
    if (std::find(controller_order.begin(), controller_order.end(), c) == controller_order.end()) controller_order.push_back(c);
    index[{s, c}] = i;
    table.push_back(CompareRow(s, c, results[i].summary));
  }
  WriteJson((dir / "table.json").string(), table);

  std::ostringstream md;
  md << "# Compensation efficiency, HeaveSim against the paper\n\n"
     << "CE = (1 - std(d)/std(h)) x 100 %, h from the passive run of the same scenario; each cell is\n"
     << "**HeaveSim** / paper, with the paper-literal CE (h = ship heave at the boom tip) in brackets\n"
     << "and the W / dW constraint violations (control periods) after it.\n\n| scenario |";
  for (const auto& c : controller_order) md << " " << c << " |";
  md << "\n|---|";
  for (std::size_t k = 0; k < controller_order.size(); ++k) md << "---|";
  md << "\n";
  for (const auto& s : scenario_order) {
    md << "| " << s << " |";
    for (const auto& c : controller_order) {
      const auto it = index.find({s, c});
      if (it == index.end()) {
        md << " |";
        continue;
      }
      const auto& row = table[it->second];
      if (row["status"] != "ok" || !row.contains("ce_percent")) {
        md << " " << FailedCell(row) << " |";
        continue;
      }
      md << " **" << Fixed(row["ce_percent"].get<double>(), 1) << "**";
      if (row.contains("paper_ce_percent")) md << " / " << Fixed(row["paper_ce_percent"].get<double>(), 1);
      md << " (" << Fixed(row["ce_paper_literal_percent"].get<double>(), 1) << ")";
      md << " " << row["W_violations"].get<long>() << "/" << row["dW_violations"].get<long>() << " |";
    }
    md << "\n";
  }
  md << EffortTable(table);
  WriteFileAtomically((dir / "table.md").string(), md.str());
  return status;
}

}  // namespace heavesim
