#include "experiments/tune/tune_data.h"

#include <cmath>
#include <filesystem>
#include <map>

#include "core/check.h"
#include "core/csv_table.h"
#include "core/json_file.h"
#include "core/text_file.h"
#include "core/version.h"
#include "experiments/compare/compare_store.h"
#include "experiments/replicate/replicate_config.h"
#include "navigation/navigation_config.h"

namespace volohm::tune {
namespace {

namespace fs = std::filesystem;

nlohmann::json ReadJson(const std::string& path, const std::string& what) {
  return core::ParseJsonObject(core::ReadTextFile(path, what), path, what);
}

void RequireSchema(const nlohmann::json& j, const std::string& path) {
  VOLOHM_THROW_UNLESS(j.contains("schema"),
                      path << ": has no \"schema\" key: it was written by an "
                              "older volohm (or not by volohm); rerun that "
                              "command with this version");
  VOLOHM_THROW_UNLESS(j.at("schema").is_number_integer() &&
                          j.at("schema").get<int64_t>() == core::kOutputSchema,
                      path << ": schema " << j.at("schema").dump()
                           << "; this volohm reads schema "
                           << core::kOutputSchema);
}

const nlohmann::json& Member(const nlohmann::json& j, const char* key,
                             const std::string& path) {
  VOLOHM_THROW_UNLESS(j.contains(key),
                      path << ": the key \"" << key << "\" is missing");
  return j.at(key);
}

// A run's recovery cost, in episodes: a run is censored at its budget, so
// no cost can exceed it.
void AddRun(TuneData& data, const std::string& source, double rate, double cost,
            bool censored, double budget) {
  VOLOHM_THROW_UNLESS(std::isfinite(cost) && cost >= 0 && cost <= budget,
                      source << ": the recovery cost " << cost
                             << " is not a count of episodes in [0, " << budget
                             << "] (the run's budget)");
  data.runs.push_back({source, rate, cost, censored});
}

// Post-event traces of episodes.csv, keyed by (agent or controller, trial).
struct TraceColumns {
  const char* who;      // agent / controller
  const char* trial;    // nullptr: one trial per file
  const char* post;     // nullptr: episode >= 1 is post-event
  const char* entropy;  // nullptr: not logged
};

void ReadTraces(const std::string& path, const TraceColumns& columns,
                TuneData& data) {
  const core::CsvDocument csv = core::CsvDocument::Read(path);
  const int who = csv.Column(columns.who);
  const int trial = columns.trial ? csv.Column(columns.trial) : -1;
  const int episode = csv.Column("episode");
  const int post = columns.post ? csv.Column(columns.post) : -1;
  const int ret = csv.Column("return");
  const int entropy = columns.entropy ? csv.Column(columns.entropy) : -1;
  std::map<std::pair<std::string, int>, TuneTrace> traces;
  for (int r = 0; r < csv.num_rows(); ++r) {
    const bool is_post =
        post >= 0 ? csv.Integer(r, post) != 0 : csv.Integer(r, episode) >= 1;
    if (!is_post) continue;
    const int t = trial >= 0 ? csv.Integer(r, trial) : 0;
    TuneTrace& trace = traces[{csv.Text(r, who), t}];
    trace.agent = csv.Text(r, who);
    trace.source = path + ": " + trace.agent + " trial " + std::to_string(t);
    const double value = csv.Number(r, ret);
    VOLOHM_THROW_UNLESS(std::isfinite(value),
                        path << ":" << r + 2 << ": the return is " << value);
    trace.returns.push_back(value);
    if (entropy >= 0) {
      const double h = csv.Number(r, entropy);
      VOLOHM_THROW_UNLESS(std::isfinite(h), path << ":" << r + 2
                                                 << ": the policy entropy is "
                                                 << h);
      trace.entropy.push_back(h);
    }
  }
  for (auto& [key, trace] : traces) data.traces.push_back(std::move(trace));
}

void ReadReplicate(const std::string& dir, const nlohmann::json& summary,
                   TuneData& data) {
  const std::string path = dir + "/summary.json";
  replicate::ReplicateOptions options;
  replicate::ApplyReplicateConfig(Member(summary, "config", path).dump(), path,
                                  options);
  const double rate = DecayRateOf(options.agent.volitional);
  const int budget = options.ResolvedBudget();
  const std::string criterion = replicate::CriterionName(options.criterion);

  const std::string trials_path = dir + "/trials.csv";
  const core::CsvDocument trials = core::CsvDocument::Read(trials_path);
  const int agent = trials.Column("agent");
  const int trial = trials.Column("trial");
  const int converged = trials.Column(criterion + "_converged");
  const int episodes = trials.Column(criterion + "_episodes");
  for (int r = 0; r < trials.num_rows(); ++r) {
    if (trials.Text(r, agent) != data.agent) continue;
    const bool censored = trials.Integer(r, converged) == 0;
    const double cost = censored ? budget : trials.Number(r, episodes);
    AddRun(data, trials_path + ": trial " + trials.Text(r, trial), rate, cost,
           censored, budget);
  }
  ReadTraces(dir + "/episodes.csv",
             {"agent", "trial", nullptr, "policy_entropy"}, data);
  if (data.config.is_null()) {
    data.config = summary.at("config");
    data.base_rate = rate;
  }
  data.decay = options.agent.volitional.decay;
}

void ReadNavigate(const std::string& dir, const nlohmann::json& summary,
                  TuneData& data) {
  const std::string path = dir + "/summary.json";
  navigation::NavOptions options;
  navigation::ApplyNavConfig(Member(summary, "config", path).dump(), path,
                             options);
  const double rate = DecayRateOf(options.agent.volitional);
  const int budget = core::JsonInteger<int>(
      Member(Member(summary, "scenario", path), "episodes", path),
      path + ": scenario.episodes");
  for (const auto& [name, c] : Member(summary, "controllers", path).items()) {
    // The plain learner of the rule: a hybrid's recovery owes much to its
    // planner's prior.
    if (name != "learner" || !c.contains("rule") ||
        c.at("rule").get<std::string>() != data.agent) {
      continue;
    }
    const bool recovered = Member(c, "recovered", path).get<bool>();
    AddRun(
        data, path + ": " + name, rate,
        recovered ? Member(c, "recovery_episodes", path).get<double>() : budget,
        !recovered, budget);
  }
  ReadTraces(dir + "/episodes.csv",
             {"controller", nullptr, "post_event", nullptr}, data);
  const nlohmann::json& scenario = Member(summary, "scenario", path);
  data.scenarios.push_back(scenario.value("spec", ""));
  VOLOHM_THROW_UNLESS(!data.scenarios.back().empty(),
                      path << ": the scenario has no \"spec\"");
  if (data.config.is_null()) {
    data.config = summary.at("config");
    data.base_rate = rate;
  }
  data.decay = options.agent.volitional.decay;
}

void ReadCompare(const std::string& dir, TuneData& data) {
  const std::string path = dir + "/manifest.json";
  RequireSchema(ReadJson(path, "manifest"), path);
  const compare::CompareManifest manifest = compare::CompareManifest::Load(dir);
  navigation::NavOptions options;
  navigation::ApplyNavConfig(manifest.settings.dump(), path, options);
  const double rate = DecayRateOf(options.agent.volitional);
  for (const compare::RunRecord& record :
       compare::ReadRunRecords(dir + "/runs.jsonl")) {
    for (const compare::ControllerOutcome& o : record.controllers) {
      if (o.name != data.agent) continue;
      AddRun(data, dir + "/runs.jsonl: run " + std::to_string(record.run.index),
             rate, o.recovered ? o.recovery_episodes : o.episode_budget,
             !o.recovered, o.episode_budget);
    }
  }
  if (data.config.is_null()) {
    data.config = manifest.settings;
    data.base_rate = rate;
  }
  for (const std::string& id : manifest.scenarios) data.scenarios.push_back(id);
  data.decay = options.agent.volitional.decay;
}

}  // namespace

double DecayRateOf(const learning::VolitionalOptions& options) {
  return options.decay == learning::VolitionalDecay::kMultiplicative
             ? -std::log(options.factor)
             : options.rate;
}

const char* DecayRateName(learning::VolitionalDecay decay) {
  return decay == learning::VolitionalDecay::kMultiplicative
             ? "per-episode decay rate -ln(factor)"
             : "per-step decay rate";
}

TuneData ReadTuneData(const std::vector<std::string>& dirs,
                      const std::string& agent) {
  VOLOHM_THROW_UNLESS(!dirs.empty(), "--from needs at least one directory");
  TuneData data;
  data.agent = agent;
  for (const std::string& dir : dirs) {
    VOLOHM_THROW_UNLESS(fs::is_directory(dir),
                        dir << ": not a directory (expected the --out of a "
                               "replicate, navigate or compare run)");
    const learning::VolitionalDecay before = data.decay;
    const bool first = data.sources.empty();
    std::string kind;
    try {
      if (fs::exists(dir + "/manifest.json")) {
        kind = "compare";
        ReadCompare(dir, data);
      } else {
        const std::string path = dir + "/summary.json";
        VOLOHM_THROW_UNLESS(fs::exists(path),
                            dir << ": holds neither summary.json nor "
                                   "manifest.json (expected the --out of a "
                                   "replicate, navigate or compare run)");
        const nlohmann::json summary = ReadJson(path, "summary");
        RequireSchema(summary, path);
        kind = summary.value("command", "");
        if (kind == "replicate") {
          ReadReplicate(dir, summary, data);
        } else if (kind == "navigate") {
          ReadNavigate(dir, summary, data);
        } else {
          VOLOHM_THROW_UNLESS(false, path
                                         << ": written by `volohm " << kind
                                         << "`; tune reads replicate, navigate "
                                            "and compare outputs");
        }
      }
    } catch (const nlohmann::json::exception& e) {
      // A value of the wrong type in a log that parsed as JSON.
      VOLOHM_THROW_UNLESS(false, dir << ": a log holds a value of the wrong "
                                        "type: "
                                     << e.what());
    }
    VOLOHM_THROW_UNLESS(first || data.decay == before,
                        dir << ": its volitional decay differs from the "
                               "first directory's; one surface needs one "
                               "decay");
    if (first) data.kind = kind;
    data.sources.push_back(dir);
  }
  return data;
}

void AppendReplicate(const replicate::ReplicateResult& result,
                     const std::string& agent, double rate,
                     const std::string& source, TuneData& data) {
  const replicate::Criterion c = result.options.criterion;
  for (const replicate::TrialResult& t : result.trials) {
    TuneTrace trace;
    trace.agent = t.agent;
    trace.source =
        source + ": " + t.agent + " trial " + std::to_string(t.trial);
    for (const replicate::EpisodeTrace& e : t.trace) {
      if (e.episode < 1) continue;
      trace.entropy.push_back(e.policy_entropy);
      trace.returns.push_back(e.episode_return);
    }
    data.traces.push_back(std::move(trace));
    if (t.agent != agent) continue;
    const replicate::Convergence& conv = t.by(c);
    data.runs.push_back({source + ": trial " + std::to_string(t.trial), rate,
                         static_cast<double>(conv.episodes), !conv.converged});
  }
}

}  // namespace volohm::tune
