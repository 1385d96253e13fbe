#include "campaign/campaign.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <iostream>
#include <map>

#include "campaign/case_run.h"
#include "campaign/limits.h"
#include "campaign/local_executor.h"
#include "campaign/slurm_executor.h"
#include "common/parse_number.h"
#include "sim/output.h"

namespace heavesim::campaign {

namespace {

std::string Shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// the other axes' values: the group a case's limit search belongs to
std::string GroupKey(const CampaignCase& c, int hs_axis) {
  std::string key;
  for (std::size_t i = 0; i < c.axis_values.size(); ++i)
    if (static_cast<int>(i) != hs_axis) key += c.axis_values[i] + '\x1f';
  return key;
}

const CampaignAxis* FindAxis(const CampaignSpec& spec, const std::string& key) {
  for (const CampaignFactor& f : spec.factors)
    for (const CampaignAxis& a : f.axes)
      if (a.key == key) return &a;
  return nullptr;
}

}  // namespace

HsPoint HsPointOf(const CampaignSpec& spec, const Expansion& e, std::size_t i) {
  HsPoint p;
  ParseDouble(e.cases[i].axis_values[e.hs_axis], &p.hs);
  if (e.cases[i].too_steep) {
    p.governing = "steepness";
  } else if (e.metrics[i]) {
    const Judgement j = Judge(spec.criteria, *e.metrics[i]);
    p.pass = j.pass;
    p.governing = j.governing;
  } else {
    p.governing = "not_run";
  }
  return p;
}

Expansion Expand(const CampaignSpec& spec, const Plan& plan, const std::string& out_dir,
                 std::vector<Diagnostic>* errors) {
  Expansion e;
  e.cases = plan.cases;
  for (const CampaignCase& c : e.cases) e.metrics.push_back(ReadFinished(CaseDir(out_dir, c.id), c.id));
  for (std::size_t i = 0; i < plan.axis_keys.size(); ++i)
    if (plan.axis_keys[i] == spec.limit.hs_key) e.hs_axis = static_cast<int>(i);
  const CampaignAxis* hs_axis = FindAxis(spec, spec.limit.hs_key);
  if (e.hs_axis >= 0 && hs_axis) {
    for (const CampaignValue& v : hs_axis->values) {
      double x = 0.0;
      if (!ParseDouble(v.text, &x))
        errors->push_back({v.at.file, v.at.line, v.at.column, spec.limit.hs_key,
                           "the limit axis (limit.hs) needs numbers, got " + v.text});
    }
  }
  if (e.hs_axis >= 0 && errors->empty()) {
    // bisect every group whose bracket is known, until no group asks for another case
    for (bool added = true; added;) {
      added = false;
      std::map<std::string, std::vector<std::size_t>> groups;
      std::vector<std::string> order;
      for (std::size_t i = 0; i < e.cases.size(); ++i) {
        const std::string key = GroupKey(e.cases[i], e.hs_axis);
        if (!groups.count(key)) order.push_back(key);
        groups[key].push_back(i);
      }
      for (const std::string& key : order) {
        std::vector<HsPoint> points;
        bool complete = true;
        for (std::size_t i : groups[key]) {
          points.push_back(HsPointOf(spec, e, i));
          if (points.back().governing == "not_run") complete = false;
        }
        if (!complete) continue;
        const std::optional<double> probe = NextProbe(points, spec.limit.tolerance_m);
        if (!probe) continue;
        const CampaignCase& like = e.cases[groups[key].front()];
        std::vector<CampaignValue> values;
        for (std::size_t a = 0; a < like.axis_values.size(); ++a)
          values.push_back({static_cast<int>(a) == e.hs_axis ? Shortest(*probe) : like.axis_values[a], hs_axis->at});
        CampaignCase c;
        if (!MakeCase(spec, plan, values, &c, errors)) return e;
        c.bisection = true;
        e.metrics.push_back(ReadFinished(CaseDir(out_dir, c.id), c.id));
        e.cases.push_back(std::move(c));
        added = true;
      }
    }
  }
  for (std::size_t i = 0; i < e.cases.size(); ++i)
    if (!e.metrics[i] && !e.cases[i].too_steep) e.pending.push_back(i);
  return e;
}

std::vector<Diagnostic> CheckCampaign(const CampaignSpec& spec, const Plan& plan) {
  std::vector<Diagnostic> errors;
  Curve alpha;
  ScatterTable scatter;
  if (!spec.limit.alpha_csv.empty()) ReadAlphaCsv(spec.limit.alpha_csv, &alpha, &errors);
  if (!spec.limit.scatter_csv.empty()) ReadScatterCsv(spec.limit.scatter_csv, &scatter, &errors);
  const bool hs_is_axis =
      std::find(plan.axis_keys.begin(), plan.axis_keys.end(), spec.limit.hs_key) != plan.axis_keys.end();
  // without a limit section the search is on when the default key is an axis
  if (!hs_is_axis && !spec.limit.at.file.empty())
    errors.push_back({spec.limit.at.file, spec.limit.at.line, spec.limit.at.column, "limit.hs",
                      "the limit axis " + spec.limit.hs_key + " is not one of the campaign's axes"});
  return errors;
}

int RunCampaignFile(const std::string& path, CampaignRunOptions options, bool reduce_only,
                    std::vector<Diagnostic>* errors) {
  const CampaignLoad load = LoadCampaign(path);
  if (!load.ok()) {
    *errors = load.errors;
    return 2;
  }
  const Plan plan = MakeGridPlan(*load.spec, errors);
  if (errors->empty()) *errors = CheckCampaign(*load.spec, plan);
  if (!errors->empty()) return 2;
  if (reduce_only) return WriteCampaignTables(*load.spec, plan, options.out_dir);
  options.campaign_path = std::filesystem::absolute(path).lexically_normal().string();
  return RunCampaign(*load.spec, plan, options);
}

int RunCampaign(const CampaignSpec& spec, const Plan& plan, const CampaignRunOptions& options) {
  EnsureDirectory(options.out_dir);
  const bool slurm = options.executor == "slurm";
  const std::string out_dir = std::filesystem::absolute(options.out_dir).lexically_normal().string();
  SlurmOptions batch;
  batch.work_dir = (std::filesystem::path(out_dir) / "slurm").string();
  batch.chunk = options.chunk;
  batch.sbatch_args = options.sbatch_args;
  if (slurm) {
    if (const std::string why = CheckWorkDir(batch.work_dir); !why.empty()) {
      std::cerr << "--executor slurm: " << why << "\n";
      return 2;
    }
    EnsureDirectory(batch.work_dir);
  }
  std::string last_job;
  for (int round = 0;; ++round) {
    std::vector<Diagnostic> errors;
    const Expansion e = Expand(spec, plan, options.out_dir, &errors);
    if (!errors.empty()) {
      for (const Diagnostic& d : errors) std::cerr << d.Format() << "\n";
      return 2;
    }
    if (e.pending.empty()) break;
    std::vector<std::string> dirs;
    for (std::size_t i : e.pending) {
      dirs.push_back(CaseDir(options.out_dir, e.cases[i].id));
      WriteCaseFile(dirs.back(), spec, e.cases[i]);
    }
    std::size_t failed = 0;
    if (slurm) {
      std::vector<std::vector<std::string>> commands;
      for (const std::string& d : dirs) commands.push_back({options.heavesim_exe, "campaign-case", d});
      const SlurmResult r = RunArray(commands, round, batch);
      if (!r.submitted) {
        std::cerr << "slurm: " << r.error << "\n";
        return 3;
      }
      last_job = r.job_id;
      if (r.exit_code != 0) std::cerr << "slurm: round " << round << ": " << r.error << "\n";
      for (std::size_t i : e.pending)
        if (!ReadFinished(CaseDir(out_dir, e.cases[i].id), e.cases[i].id)) ++failed;
      if (options.progress) options.progress(static_cast<int>(dirs.size() - failed), static_cast<int>(dirs.size()));
    } else {
      LocalRun run{options.heavesim_exe, options.jobs, options.progress};
      const auto failures = RunLocally(dirs, run);
      for (const auto& [dir, why] : failures) std::cerr << dir << ": " << why << " (see its log.txt)\n";
      failed = failures.size();
    }
    // cases that could not finish stay pending: stop rather than start them again
    if (failed == dirs.size()) break;
  }
  // the passive pre-runs the cases shared (campaign/case_run.cc) are scratch: a rerun
  // that has cases left makes them again
  std::error_code ec;
  std::filesystem::remove_all(std::filesystem::path(out_dir) / "pre-runs", ec);
  if (slurm) {
    // the reduce job runs on the cluster after the last round (afterok: every case's
    // process exited 0; a numerical fault is a finished case and exits 0 too)
    const SlurmResult r = RunAfter(
        {options.heavesim_exe, "campaign", options.campaign_path, "--out", out_dir, "--reduce"}, last_job, batch);
    if (r.submitted && r.error.empty()) return r.exit_code;
    std::cerr << "slurm: the reduce job did not run (" << r.error << "); writing the tables here\n";
  }
  return WriteCampaignTables(spec, plan, options.out_dir);
}

}  // namespace heavesim::campaign
