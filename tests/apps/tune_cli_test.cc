// End-to-end: `volohm tune` sweeps FrozenLake and writes what the issue names;
// its tuned.json runs in replicate, navigate and compare; it reads their
// outputs back with --from; and degenerate logs exit 2 with a message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "core/atomic_file.h"
#include "core/text_file.h"
#include "tests/apps/volohm_process.h"

namespace {

using ::testing::HasSubstr;
using volohm::testing::CommandRun;
using volohm::testing::Volohm;

std::string Temp(const std::string& name) {
  return volohm::testing::FreshTempPath("tune_e2e", name);
}

nlohmann::json Json(const std::string& path) {
  return nlohmann::json::parse(volohm::core::ReadTextFile(path, "json"));
}

// One small sweep for the whole suite.
class TuneCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = new std::string(Temp("sweep"));
    const CommandRun run = Volohm(
        "tune --sweep --trials 8 --grid 0.01:0.5:5 --grid-search 10 "
        "--validate 6 --write-anyway --quiet --out " +
        *out_);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    output_ = new std::string(run.output);
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*out_);
    delete out_;
    delete output_;
  }
  static std::string* out_;
  static std::string* output_;
};
std::string* TuneCli::out_ = nullptr;
std::string* TuneCli::output_ = nullptr;

TEST_F(TuneCli, PrintsTheFitsTheOptimumAndTheHeldOutComparison) {
  EXPECT_THAT(*output_, HasSubstr("Policy-entropy decay fits"));
  EXPECT_THAT(*output_, HasSubstr("a = "));
  EXPECT_THAT(*output_, HasSubstr("R^2 = "));
  EXPECT_THAT(*output_, HasSubstr("Optimum: rate "));
  EXPECT_THAT(*output_, HasSubstr("Exhaustive grid search: 10 rates, 80 runs"));
  EXPECT_THAT(*output_, HasSubstr("Held-out validation: 6 trials per arm"));
  EXPECT_THAT(*output_, HasSubstr("Verdict: the tuned rate is "));
}

TEST_F(TuneCli, WritesTheFilesAndKeysTheIssueNames) {
  for (const char* f : {"tuned.json", "summary.json", "report.md", "fits.csv",
                        "surface.gp", "entropy_fits.gp"}) {
    EXPECT_TRUE(std::filesystem::exists(*out_ + "/" + f)) << f;
  }
  const nlohmann::json s = Json(*out_ + "/summary.json");
  EXPECT_EQ(s["command"], "tune");
  EXPECT_EQ(s["fits"].size(), 2u * (5 * 8 + 8));  // + the fixed reference
  for (const char* key :
       {"model", "params", "stderr", "optimum", "optimum_ci95", "r2"}) {
    EXPECT_TRUE(s["surface"].contains(key)) << key;
  }
  for (const char* key : {"default", "tuned", "comparison"}) {
    EXPECT_TRUE(s["validation"].contains(key)) << key;
  }
  EXPECT_EQ(s["grid_search"]["evaluations"], 80);
  EXPECT_EQ(s["grid_search"]["fit_evaluations"], 40);
  EXPECT_EQ(s["validation"]["tuned"]["n"], 6);
  const double tuned = s["tuned_rate"];
  EXPECT_DOUBLE_EQ(Json(*out_ + "/tuned.json")["volitional"]["factor"],
                   std::exp(-tuned));
}

// The issue's check: tuned.json loads into every command that takes
// --config, and the run uses its values.
TEST_F(TuneCli, TunedConfigRunsInReplicateNavigateAndCompare) {
  const std::string tuned = *out_ + "/tuned.json";
  const double factor = Json(tuned)["volitional"]["factor"];
  const std::string rep = Temp("replicate"), nav = Temp("navigate"),
                    cmp = Temp("compare");
  CommandRun run = Volohm("replicate --trials 2 --quiet --config " + tuned +
                          " --out " + rep);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_DOUBLE_EQ(
      Json(rep + "/summary.json")["config"]["volitional"]["factor"], factor);
  run = Volohm("navigate --scenario builtin:frozenlake4x4 --quiet --config " +
               tuned + " --out " + nav);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_DOUBLE_EQ(
      Json(nav + "/summary.json")["config"]["volitional"]["factor"], factor);
  run = Volohm(
      "compare --scenarios builtin:frozenlake4x4 --trials 1 --controllers "
      "volitional --quiet --config " +
      tuned + " --out " + cmp);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_DOUBLE_EQ(
      Json(cmp + "/summary.json")["config"]["settings"]["volitional"]["factor"],
      factor);
  for (const auto& d : {rep, nav, cmp}) std::filesystem::remove_all(d);
}

// replicate outputs at four decays, written through --config files.
class TuneFromLogs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dirs_ = new std::vector<std::string>();
    for (const double factor : {0.7, 0.85, 0.95, 0.99}) {
      const std::string name = std::to_string(static_cast<int>(factor * 100));
      const std::string config = Temp("factor_" + name + ".json");
      volohm::core::WriteFileAtomically(
          config,
          "{\"volitional\": {\"factor\": " + std::to_string(factor) + "}}");
      dirs_->push_back(Temp("replicate_" + name));
      const CommandRun run = Volohm(
          "replicate --agents fixed,volitional --trials 6 --quiet "
          "--config " +
          config + " --out " + dirs_->back());
      ASSERT_EQ(run.exit_code, 0) << run.output;
      std::filesystem::remove(config);
    }
  }
  static void TearDownTestSuite() {
    for (const auto& d : *dirs_) std::filesystem::remove_all(d);
    delete dirs_;
  }
  static std::string From() {
    std::string from = " --from";
    for (const auto& d : *dirs_) from += " " + d;
    return from;
  }
  static std::vector<std::string>* dirs_;
};
std::vector<std::string>* TuneFromLogs::dirs_ = nullptr;

TEST_F(TuneFromLogs, FitsTheLoggedRatesAndValidatesFromTheirConfig) {
  const std::string out = Temp("from");
  const CommandRun run =
      Volohm("tune --quiet --validate 4" + From() + " --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json s = Json(out + "/summary.json");
  EXPECT_EQ(s["data"]["kind"], "replicate");
  EXPECT_EQ(s["surface"]["groups"].size(), 4u);
  EXPECT_EQ(s["surface"]["runs"], 24);
  EXPECT_EQ(s["grid_search"]["ran"], false);
  EXPECT_EQ(s["grid_search"]["evaluations"], 24);
  // Both agents' traces are fitted, the surface takes volitional's runs.
  EXPECT_EQ(s["entropy_rates"].size(), 2u);
  // The default arm is the paper's factor 0.95, whatever the logs' order.
  EXPECT_NEAR(s["default_rate"].get<double>(), -std::log(0.95), 1e-9);
  EXPECT_EQ(s["validation"]["tuned"]["n"], 4);
  // tuned.json only for a recommended rate; the report says why not.
  EXPECT_EQ(std::filesystem::exists(out + "/tuned.json"),
            s["recommended"].get<bool>());
  if (!s["recommended"].get<bool>()) {
    EXPECT_THAT(run.output, HasSubstr("Not recommended: "));
    EXPECT_THAT(run.output, HasSubstr("unless --write-anyway asks"));
    EXPECT_THAT(volohm::core::ReadTextFile(out + "/report.md", "report"),
                HasSubstr("No `tuned.json`: "));
  }
  std::filesystem::remove_all(out);
}

TEST_F(TuneFromLogs, TakesTheDefaultArmFromItsFlagAndRefusesADirectoryTwice) {
  std::string reversed = " --from";
  for (auto d = dirs_->rbegin(); d != dirs_->rend(); ++d) reversed += " " + *d;
  const std::string a = Temp("order_a"), b = Temp("order_b");
  ASSERT_EQ(
      Volohm("tune --quiet --validate 2" + From() + " --out " + a).exit_code,
      0);
  ASSERT_EQ(Volohm("tune --quiet --validate 2 --default-rate 0.1" + reversed +
                   " --out " + b)
                .exit_code,
            0);
  EXPECT_NEAR(Json(a + "/summary.json")["default_rate"].get<double>(),
              -std::log(0.95), 1e-9);
  const nlohmann::json sb = Json(b + "/summary.json");
  EXPECT_DOUBLE_EQ(sb["default_rate"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(sb["validation"]["default"]["rate"].get<double>(), 0.1);
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
  const CommandRun twice =
      Volohm("tune --quiet" + From() + " " + (*dirs_)[1] + "/");
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_THAT(twice.output, HasSubstr("--from names one directory twice"));
}

TEST_F(TuneFromLogs, RefusesTooFewRates) {
  const CommandRun run =
      Volohm("tune --quiet --from " + (*dirs_)[0] + " " + (*dirs_)[1]);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output,
              HasSubstr("at least 4 distinct meta-parameter values, got 2"));
}

TEST_F(TuneFromLogs, RefusesANanInALog) {
  const std::string copy = Temp("nan");
  std::filesystem::copy((*dirs_)[2], copy);
  std::string csv =
      volohm::core::ReadTextFile(copy + "/episodes.csv", "episodes");
  // The first post-event row's return becomes nan.
  csv = std::regex_replace(csv, std::regex("\nvolitional,0,1,[^,]*,"),
                           "\nvolitional,0,1,nan,",
                           std::regex_constants::format_first_only);
  volohm::core::WriteFileAtomically(copy + "/episodes.csv", csv);
  const CommandRun run = Volohm("tune --quiet --from " + (*dirs_)[0] + " " +
                                (*dirs_)[1] + " " + (*dirs_)[3] + " " + copy);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr(copy + "/episodes.csv:"));
  EXPECT_THAT(run.output, HasSubstr("the return is nan"));
  std::filesystem::remove_all(copy);
}

TEST_F(TuneFromLogs, RefusesAnotherSchema) {
  const std::string copy = Temp("schema");
  std::filesystem::copy((*dirs_)[0], copy);
  nlohmann::json s = Json(copy + "/summary.json");
  s["schema"] = 0;
  volohm::core::WriteFileAtomically(copy + "/summary.json", s.dump());
  CommandRun run = Volohm("tune --quiet --from " + copy);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("schema 0; this volohm reads schema 1"));
  s.erase("schema");
  volohm::core::WriteFileAtomically(copy + "/summary.json", s.dump());
  run = Volohm("tune --quiet --from " + copy);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("older volohm"));
  std::filesystem::remove_all(copy);
}

TEST(TuneCliInput, RefusesEveryRunCensored) {
  // A budget of 3 episodes is shorter than the behaviour window of 5: no run
  // can converge.
  const std::string config = Temp("censored.json");
  volohm::core::WriteFileAtomically(config, "{\"budget\": 3}");
  const CommandRun run = Volohm(
      "tune --sweep --trials 3 --grid 0.01:0.5:4 --grid-search 0 --quiet "
      "--config " +
      config);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("every one of the 12 runs is censored"));
  std::filesystem::remove(config);
}

TEST(TuneCliInput, RefusesBadFlags) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"tune", "exactly one of --from DIR"},
      {"tune --sweep --from /tmp", "exactly one of --from DIR"},
      {"tune --sweep --agent fixed", "expected volitional or volitional-local"},
      {"tune --sweep --grid 0.1:0.01:5", "--grid: '0.1:0.01:5'"},
      {"tune --sweep --model cubic", "unknown surface model 'cubic'"},
      {"tune --from /nonexistent/dir", "/nonexistent/dir: not a directory"},
      {"tune --from /tmp --trials 4", "belong to --sweep"},
      {"tune --sweep --scenario builtin:nowhere", "nowhere"},
  };
  for (const auto& [args, message] : cases) {
    const CommandRun run = Volohm(args + " --quiet");
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.output;
    EXPECT_THAT(run.output, HasSubstr(message)) << args;
  }
}

// Navigation logs: navigate and compare outputs at four decays feed one
// surface (the plain learner's recovery episodes).
TEST(TuneCliNavigation, ReadsNavigateAndCompareOutputs) {
  std::vector<std::string> dirs;
  int i = 0;
  for (const double factor : {0.6, 0.8, 0.9, 0.97}) {
    const std::string config =
        Temp("nav_factor_" + std::to_string(i) + ".json");
    volohm::core::WriteFileAtomically(
        config,
        "{\"volitional\": {\"factor\": " + std::to_string(factor) + "}}");
    dirs.push_back(Temp("nav_" + std::to_string(i)));
    const std::string args =
        i % 2 == 0 ? "navigate --scenario builtin:frozenlake4x4 --controllers "
                     "learner --quiet"
                   : "compare --scenarios builtin:frozenlake4x4 --trials 2 "
                     "--controllers volitional --quiet";
    const CommandRun run =
        Volohm(args + " --config " + config + " --out " + dirs.back());
    ASSERT_EQ(run.exit_code, 0) << run.output;
    std::filesystem::remove(config);
    ++i;
  }
  std::string from;
  for (const auto& d : dirs) from += " " + d;
  const std::string out = Temp("nav_tune");
  const CommandRun run = Volohm("tune --quiet --from" + from + " --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json s = Json(out + "/summary.json");
  EXPECT_EQ(s["data"]["kind"], "navigate");
  EXPECT_EQ(s["surface"]["runs"], 1 + 2 + 1 + 2);
  EXPECT_EQ(s["surface"]["groups"].size(), 4u);
  EXPECT_EQ(s["entropy_rates"].size(), 0u);  // navigation logs no entropy
  for (const auto& d : dirs) std::filesystem::remove_all(d);
  std::filesystem::remove_all(out);
}

TEST(TuneCliNavigation, SweepsANavigationScenarioAndValidatesIt) {
  const std::string out = Temp("nav_sweep");
  const CommandRun run = Volohm(
      "tune --sweep --scenario builtin:frozenlake4x4 --trials 2 --grid "
      "0.02:0.6:4 --validate 2 --threads 2 --quiet --out " +
      out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json s = Json(out + "/summary.json");
  EXPECT_EQ(s["data"]["kind"], "navigate");
  EXPECT_EQ(s["data"]["target"], "builtin:frozenlake4x4");
  EXPECT_EQ(s["surface"]["runs"], 8);
  EXPECT_EQ(s["fits"].size(), 8u);  // return fits only
  EXPECT_EQ(s["grid_search"]["ran"], false);
  EXPECT_EQ(s["validation"]["default"]["n"], 2);
  EXPECT_FALSE(s["validation"].contains("entropy_matched"));
  std::filesystem::remove_all(out);
}

// Flight (issue 20): the hall's plain learner at four rates, every run a
// RunFlight (about 4 s).
TEST(TuneCliNavigation, SweepsAFlightScenario) {
  const std::string out = Temp("flight_sweep");
  const std::string hall = std::string(VOLOHM_TEST_DATA) + "/flight_hall.yaml";
  const CommandRun run =
      Volohm("tune --sweep --scenario " + hall +
             " --trials 1 --grid 0.02:0.6:4 --threads 2 --quiet --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json s = Json(out + "/summary.json");
  EXPECT_EQ(s["data"]["kind"], "navigate");
  EXPECT_EQ(s["data"]["target"], hall);
  EXPECT_EQ(s["surface"]["runs"], 4);
  EXPECT_EQ(s["fits"].size(), 4u);  // return fits only
  std::filesystem::remove_all(out);
}

}  // namespace
