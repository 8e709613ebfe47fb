// Issue #14: `hanav eval --shard K/N`, `--merge`, `--resume` as a user on a cluster runs them.
// Four shards merged give the summary of one unsharded run (every simulated metric equal; the
// wall-clock cycle_ms columns differ between any two runs); missing, doubled and foreign shards
// and incomplete run folders are refused by name; --resume re-runs only what did not finish.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_support.hpp"

namespace fs = std::filesystem;

namespace {

using hanav::testing::run_hanav;
const std::string kSource = HANAV_SOURCE_DIR;
// 2 scenarios x 1 pipeline x 2 repetitions = 4 runs of different lengths.
const std::string kEval = "eval " + kSource + "/configs/scenarios/open_space.yaml " + kSource +
                          "/configs/scenarios/narrow_passage.yaml --pipeline " + kSource +
                          "/configs/pipelines/teb_baseline.yaml --repetitions 2 --jobs 2";

using hanav::testing::read_text;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / ("shards_" + name);
  fs::remove_all(p);
  return p;
}

// summary.json without the wall-clock columns.
nlohmann::json simulated(const fs::path& summary) {
  nlohmann::json records = nlohmann::json::parse(read_text(summary));
  for (auto& r : records)
    for (const char* key : {"cycle_ms_median", "cycle_ms_p95", "cycle_ms_p99", "cycle_ms_max"}) r.erase(key);
  return records;
}

class EvalShards : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    full_ = new fs::path(scratch("full"));
    const auto r = run_hanav(kEval + " --out " + full_->string() + " 2>/dev/null");
    ASSERT_EQ(r.exit_code, 0) << r.out;
    for (int k = 1; k <= 4; ++k) {
      const fs::path dir = shard_dir(k);
      fs::remove_all(dir);
      const auto s = run_hanav(kEval + " --shard " + std::to_string(k) + "/4 --out " + dir.string() + " 2>/dev/null");
      ASSERT_EQ(s.exit_code, 0) << s.out;
      ASSERT_NE(s.out.find("shard " + std::to_string(k) + "/4: 1 of 4 runs"), std::string::npos) << s.out;
    }
  }
  static void TearDownTestSuite() { delete full_; }
  static fs::path shard_dir(int k) { return fs::path(::testing::TempDir()) / ("shards_part_" + std::to_string(k)); }
  static std::string shards(std::initializer_list<int> ks) {
    std::string out;
    for (const int k : ks) out += " " + shard_dir(k).string();
    return out;
  }
  static fs::path* full_;
};
fs::path* EvalShards::full_ = nullptr;

TEST_F(EvalShards, FourShardsMergedGiveTheUnshardedSummary) {
  const fs::path out = scratch("merged");
  const auto r = run_hanav("eval --merge" + shards({1, 2, 3, 4}) + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(simulated(out / "summary.json"), simulated(*full_ / "summary.json"));
  // summary.md too: the Table I table (the second table carries the cycle times) and the humans.
  const std::string a = read_text(out / "summary.md"), b = read_text(*full_ / "summary.md");
  const std::string second = "| Scenario | Pipeline | Path efficiency";
  ASSERT_NE(a.find(second), std::string::npos);
  EXPECT_EQ(a.substr(0, a.find(second)), b.substr(0, b.find(second)));
  EXPECT_EQ(a.substr(a.find("## Simulated humans")), b.substr(b.find("## Simulated humans")));
  EXPECT_NE(a.find("## Simulated humans"), std::string::npos);
  // The run folders are in the output (linked), with the report pointing at them.
  EXPECT_TRUE(fs::exists(out / "runs/narrow_passage/teb_baseline/seed_2/player.html"));
  EXPECT_NE(read_text(out / "report.html").find("runs/open_space/teb_baseline/seed_1/trajectory.svg"), std::string::npos);
  // Merging in place: the shards wrote into one shared folder.
  const fs::path shared = scratch("shared");
  for (int k = 1; k <= 4; ++k) fs::copy(shard_dir(k), shared, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  const auto in_place = run_hanav("eval --merge " + shared.string() + " --out " + shared.string());
  ASSERT_EQ(in_place.exit_code, 0) << in_place.out;
  EXPECT_EQ(simulated(shared / "summary.json"), simulated(*full_ / "summary.json"));
  // The merged folders are hard links; running a shard again (other results) must not change them.
  const fs::path linked = scratch("relinked_shard");
  fs::copy(shard_dir(1), linked, fs::copy_options::recursive);
  const fs::path out2 = scratch("merged_links");
  ASSERT_EQ(run_hanav("eval --merge " + linked.string() + shards({2, 3, 4}) + " --out " + out2.string()).exit_code, 0);
  std::string steps;
  for (const auto& e : fs::recursive_directory_iterator(linked / "runs"))
    if (e.path().filename() == "steps.csv") steps = fs::relative(e.path(), linked).string();
  ASSERT_FALSE(steps.empty());
  const std::string before = read_text(out2 / steps);
  ASSERT_EQ(run_hanav(kEval + " --set run.timeout=8 --shard 1/4 --out " + linked.string() + " 2>/dev/null").exit_code, 0);
  EXPECT_NE(read_text(linked / steps), before);  // the shard's own file is the new run's
  EXPECT_EQ(read_text(out2 / steps), before);    // the merged one kept its bytes
}

TEST_F(EvalShards, RunsThatWouldShareAFolderAreRefusedBeforeAnythingRuns) {
  const std::string open_space = kSource + "/configs/scenarios/open_space.yaml";
  const auto r = run_hanav("eval " + open_space + " " + open_space + " --repetitions 1 --out " + scratch("shared_folder").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("two runs would share the folder runs/open_space/teb_baseline/seed_1"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(scratch("shared_folder") / "runs"));
  // A manifest naming a folder outside runs/ is refused (it could make merge delete elsewhere).
  const fs::path evil = scratch("evil");
  fs::copy(shard_dir(3), evil, fs::copy_options::recursive);
  std::string manifest = read_text(evil / "shard_3_of_4.json");
  const std::size_t at = manifest.find("\"folder\": \"runs/");
  ASSERT_NE(at, std::string::npos);
  manifest.replace(at, 16, "\"folder\": \"runs/../../");
  std::ofstream(evil / "shard_3_of_4.json") << manifest;
  const auto m = run_hanav("eval --merge" + shards({1, 2, 4}) + " " + evil.string() + " --out " + scratch("evil_out").string());
  EXPECT_EQ(m.exit_code, 2) << m.out;
  EXPECT_NE(m.out.find("not one under runs/"), std::string::npos) << m.out;
}

TEST_F(EvalShards, MissingDoubledAndForeignShardsAreRefusedByName) {
  const fs::path out = scratch("refused");
  auto r = run_hanav("eval --merge" + shards({1, 2, 4}) + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("shard 3/4 is missing"), std::string::npos) << r.out;
  r = run_hanav("eval --merge" + shards({1, 2, 2, 3, 4}) + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("shard 2/4 given twice"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  // A shard of other inputs (another timeout) and one written by another hanav version.
  const fs::path other = scratch("other_inputs");
  ASSERT_EQ(run_hanav(kEval + " --set run.timeout=50 --shard 3/4 --out " + other.string() + " 2>/dev/null").exit_code, 0);
  r = run_hanav("eval --merge" + shards({1, 2, 4}) + " " + other.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("not the evaluation of"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--set run.timeout=50"), std::string::npos) << r.out;
  const fs::path old = scratch("old_version");
  fs::copy(shard_dir(3), old, fs::copy_options::recursive);
  std::string manifest = read_text(old / "shard_3_of_4.json");
  manifest.replace(manifest.find("\"hanav_version\": \""), 18, "\"hanav_version\": \"0.0.9-");
  std::ofstream(old / "shard_3_of_4.json") << manifest;
  r = run_hanav("eval --merge" + shards({1, 2, 4}) + " " + old.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("written by hanav 0.0.9-"), std::string::npos) << r.out;
  const fs::path empty = scratch("empty");
  fs::create_directories(empty);
  r = run_hanav("eval --merge " + empty.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("no shard manifest"), std::string::npos) << r.out;
}

TEST_F(EvalShards, TruncatedOrUnfinishedRunFoldersAreRefusedByName) {
  const fs::path broken = scratch("broken");
  fs::copy(shard_dir(2), broken, fs::copy_options::recursive);
  std::string run;
  for (const auto& e : fs::recursive_directory_iterator(broken))
    if (e.path().filename() == "steps.csv") run = e.path().parent_path().string();
  ASSERT_FALSE(run.empty());
  fs::resize_file(fs::path(run) / "steps.csv", 100);
  const fs::path out = scratch("broken_out");
  auto r = run_hanav("eval --merge" + shards({1, 3, 4}) + " " + broken.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find(run + ": truncated or changed run: steps.csv has 100 bytes"), std::string::npos) << r.out;
  fs::remove(fs::path(run) / "record.json");
  r = run_hanav("eval --merge" + shards({1, 3, 4}) + " " + broken.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find(run + ": incomplete run: no record.json"), std::string::npos) << r.out;
}

TEST_F(EvalShards, ResumeRunsOnlyWhatDidNotFinish) {
  const fs::path dir = scratch("resume");
  fs::copy(*full_, dir, fs::copy_options::recursive);
  // A run killed half-way: no record.json yet, a CSV cut short.
  const fs::path killed = dir / "runs/narrow_passage/teb_baseline/seed_1";
  fs::remove(killed / "record.json");
  fs::resize_file(killed / "steps.csv", 50);
  const fs::path finished = dir / "runs/open_space/teb_baseline/seed_2/steps.csv";
  const auto before = fs::last_write_time(finished);
  const auto r = run_hanav(kEval + " --resume --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("3 of 4 runs complete from before, 1 to run"), std::string::npos) << r.out;
  EXPECT_EQ(fs::last_write_time(finished), before);  // not run again
  EXPECT_TRUE(fs::exists(killed / "record.json"));
  EXPECT_EQ(read_text(killed / "steps.csv"), read_text(*full_ / "runs/narrow_passage/teb_baseline/seed_1/steps.csv"));
  EXPECT_EQ(simulated(dir / "summary.json"), simulated(*full_ / "summary.json"));
  // Everything complete: nothing runs.
  const auto again = run_hanav(kEval + " --resume --out " + dir.string());
  EXPECT_NE(again.out.find("4 of 4 runs complete from before, 0 to run"), std::string::npos) << again.out;
}

TEST(EvalShardArguments, BadShardsAndMixedModesExitTwo) {
  for (const char* bad : {"0/4", "5/4", "1/0", "x/2", "2", "1/2/3", "1/100001"}) {
    const auto r = run_hanav(kEval + " --shard " + bad + " --out " + scratch("bad").string());
    EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.out;
    EXPECT_NE(r.out.find("--shard: expected K/N"), std::string::npos) << r.out;
  }
  const auto mixed = run_hanav("eval " + kSource + "/configs/scenarios/open_space.yaml --merge /tmp --out " + scratch("m").string());
  EXPECT_EQ(mixed.exit_code, 2) << mixed.out;
  EXPECT_NE(mixed.out.find("--merge takes shard folders only"), std::string::npos) << mixed.out;
}

}  // namespace
