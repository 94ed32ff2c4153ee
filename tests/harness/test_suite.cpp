// Suite files: the shipped suites parse and reference real files and backends; mistakes are
// errors that name the file and the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "algorithms/registration/registry.hpp"
#include "bench/harness/run_matrix.hpp"
#include "bench/harness/runner.hpp"
#include "bench/harness/suite.hpp"

namespace bathbench::harness {
namespace {

using nlohmann::json;
const std::string kSuites = std::string(BATHBENCH_SOURCE_DIR) + "/scenarios/suites/";

json minimal() {
  return json::parse(R"({
    "format": "bathbench.suite/1",
    "protocols": ["pair"],
    "sequences": [{"scenario": "../postures/tilt.json", "subjects": ["s1", "s2"],
                   "set": {"seed": 3}}],
    "variants": ["icp", {"variant": "icp_loose", "backend": "icp", "set": {}}]
  })");
}

// The message of the std::invalid_argument that parsing `j` throws ("" when it does not).
std::string error_of(const json& j) {
  try {
    parse_suite(j, "dir/my_suite.json", "out");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Suite, MinimalSuiteExpandsSubjectsAndResolvesPaths) {
  const Suite s = parse_suite(minimal(), "scenarios/suites/x.json", "out");
  ASSERT_EQ(s.sequences.size(), 2u);
  EXPECT_EQ(s.sequences[0].scenario, "scenarios/postures/tilt.json");
  EXPECT_EQ(s.sequences[0].set.at("subject"), "s1");
  EXPECT_EQ(s.sequences[1].set.at("subject"), "s2");
  EXPECT_EQ(s.sequences[1].set.at("seed"), "3");  // numbers become their JSON text
  EXPECT_EQ(s.sequences[0].to_json(), json::parse(R"({"scenario": "scenarios/postures/tilt.json",
                            "set": {"seed": "3", "subject": "s1"}})"));
  ASSERT_EQ(s.variants.size(), 2u);
  EXPECT_EQ(s.variants[1].variant, "icp_loose");
  EXPECT_EQ(s.variants[1].backend, "icp");
  EXPECT_EQ(s.repeats, 5);  // the defaults
  EXPECT_EQ(s.warmup, 1);
  EXPECT_EQ(s.threads, 1);
  EXPECT_EQ(s.name, "x");
}

TEST(Suite, FoldersAreRelativeToTheSuiteOrToTheOutDir) {
  json j = minimal();
  j["sequences"] =
      json::parse(R"([{"folder": "rec/a"}, {"folder": "recorded/b", "relative_to": "out"}])");
  const Suite s = parse_suite(j, "scenarios/suites/x.json", "out/smoke");
  EXPECT_EQ(s.sequences[0].folder, "scenarios/suites/rec/a");
  EXPECT_EQ(s.sequences[1].folder, "out/smoke/recorded/b");
  EXPECT_EQ(s.sequences[1].to_json(), json({{"folder", "out/smoke/recorded/b"}}));
}

TEST(Suite, UnknownKeysAreErrorsNamingFileAndKey) {
  json top = minimal();
  top["repeat"] = 3;
  EXPECT_EQ(error_of(top), "dir/my_suite.json: repeat: unknown key");
  json in_sequence = minimal();
  in_sequence["sequences"][0]["subject"] = "s1";
  EXPECT_EQ(error_of(in_sequence), "dir/my_suite.json: sequences[0].subject: unknown key");
  json in_variant = minimal();
  in_variant["variants"][1]["settings"] = json::object();
  EXPECT_EQ(error_of(in_variant), "dir/my_suite.json: variants[1].settings: unknown key");
  json in_track = minimal();
  in_track["track"] = {{"strides", 2}};
  EXPECT_EQ(error_of(in_track), "dir/my_suite.json: track.strides: unknown key");
}

TEST(Suite, BadValuesAreErrorsNamingFileAndKey) {
  const auto expect_error = [](json j, const std::string& key) {
    const std::string message = error_of(j);
    EXPECT_NE(message.find("dir/my_suite.json: " + key), std::string::npos)
        << "key " << key << ", message: '" << message << "'";
  };
  json j = minimal();
  j.erase("format");
  expect_error(j, "format");
  j = minimal();
  j["repeats"] = 0;
  expect_error(j, "repeats");
  j = minimal();
  j["threads"] = "two";
  expect_error(j, "threads");
  j = minimal();
  j["repeats"] = 4294967297ULL;  // 2^32 + 1: refused, not wrapped to 1
  expect_error(j, "repeats: must be an integer in 1..1000000");
  j = minimal();
  j["threads"] = 257;
  expect_error(j, "threads: must be an integer in 1..256");
  j = minimal();
  j["warmup"] = -1;
  expect_error(j, "warmup");
  j = minimal();
  j["protocols"] = json::array();
  expect_error(j, "protocols");
  j = minimal();
  j["variants"][1]["variant"] = "icp";  // the same name twice
  expect_error(j, "variants[1].variant");
  j = minimal();
  j["variants"][1].erase("backend");
  expect_error(j, "variants[1].backend");
  j = minimal();
  j["sequences"][0]["folder"] = "x";  // scenario and folder
  expect_error(j, "sequences[0]");
  j = minimal();
  j["sequences"][0]["set"]["subject"] = "s1";  // with "subjects"
  expect_error(j, "sequences[0].subjects");
  j = minimal();
  j["sequences"][0]["set"]["noise"] = json::object();
  expect_error(j, "sequences[0].set.noise");
  j = minimal();
  j["sequences"] = json::parse(R"([{"folder": "a", "relative_to": "home"}])");
  expect_error(j, "sequences[0].relative_to");
  j = minimal();
  j["variants"] = "some";
  expect_error(j, "variants");
}

TEST(Suite, BaselinesDefaultToBothAndBadNamesAreErrors) {
  EXPECT_EQ(parse_suite(minimal(), "s.json", "out").baselines,
            (std::vector<std::string>{"identity", "rigid_oracle"}));
  json none = minimal();
  none["baselines"] = json::array();
  EXPECT_TRUE(parse_suite(none, "s.json", "out").baselines.empty());
  json bad = minimal();
  bad["baselines"] = {"identity", "oracle"};
  EXPECT_NE(error_of(bad).find("dir/my_suite.json: baselines[1]"), std::string::npos)
      << error_of(bad);
  bad["baselines"] = {"identity", "identity"};
  EXPECT_NE(error_of(bad).find("appears twice"), std::string::npos) << error_of(bad);
  bad["baselines"] = "identity";
  EXPECT_NE(error_of(bad).find("baselines: must be an array"), std::string::npos);
  // Their cells follow the grid: 2 sequences x 1 protocol x 2 variants, then 2 x 1 x 2.
  const std::vector<Cell> cells = build_matrix(parse_suite(minimal(), "s.json", "out"));
  ASSERT_EQ(cells.size(), 8u);
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(cells[k].index, k);
    EXPECT_EQ(cells[k].baseline, k >= 4);
  }
  EXPECT_EQ(variant_of(parse_suite(minimal(), "s.json", "out"), cells[5]).variant, "rigid_oracle");
}

// A sequence may name its protocols and scene pipeline settings: its other protocols have no
// cells (indices stay on the grid) and bad names are errors naming the key.
TEST(Suite, SequenceProtocolsAndPipeline) {
  json j = minimal();
  j["protocols"] = {"pair", "scene"};
  j["baselines"] = json::array();
  j["sequences"].push_back({{"scenario", "../postures/arch.json"},
                            {"protocols", {"scene"}},
                            {"pipeline", {{"max_frames", 18}}}});
  const Suite s = parse_suite(j, "x.json", "out");
  ASSERT_EQ(s.sequences.size(), 3u);
  EXPECT_EQ(s.sequences[2].protocols, (std::vector<std::string>{"scene"}));
  EXPECT_EQ(s.sequences[2].pipeline.at("max_frames"), "18");
  const std::vector<Cell> cells = build_matrix(s);
  ASSERT_EQ(cells.size(), 10u);   // 2 x 2 x 2, then the arch's scene for 2 variants
  EXPECT_EQ(cells[8].index, 10);  // its pair cells (8, 9) are left out of the grid
  EXPECT_EQ(cells[8].protocol, "scene");
  j["sequences"][2]["protocols"] = {"track"};
  EXPECT_NE(error_of(j).find("sequences[2].protocols[0]: 'track' is not one of"), std::string::npos)
      << error_of(j);
  j["sequences"][2]["protocols"] = {"scene"};
  j["sequences"][2]["pipeline"] = {{"frame_stride", 2}};
  EXPECT_NE(error_of(j).find("sequences[2].pipeline.frame_stride"), std::string::npos)
      << error_of(j);
}

TEST(Suite, UnknownBackendSettingOrProtocolFailsTheCheckBeforeAnyRun) {
  Suite s = parse_suite(minimal(), "dir/my_suite.json", "out");
  EXPECT_NO_THROW(check_suite(s));
  s.variants[1].set["no_such_setting"] = "1";
  try {
    check_suite(s);
    FAIL() << "no error for an unknown setting";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("dir/my_suite.json: variant 'icp_loose'"), std::string::npos) << what;
    EXPECT_NE(what.find("no_such_setting"), std::string::npos) << what;
  }
  Suite p = parse_suite(minimal(), "dir/my_suite.json", "out");
  p.protocols = {"pear"};
  EXPECT_THROW(check_suite(p), std::invalid_argument);
  Suite b = parse_suite(minimal(), "dir/my_suite.json", "out");
  b.variants[0].backend = "nope";
  EXPECT_THROW(check_suite(b), std::invalid_argument);
}

TEST(Suite, BackendsFilterKeepsVariantsByVariantOrBackendName) {
  Suite s = parse_suite(minimal(), "dir/my_suite.json", "out");
  filter_variants(s, {"icp_loose"});
  ASSERT_EQ(s.variants.size(), 1u);
  EXPECT_EQ(s.variants[0].variant, "icp_loose");
  Suite t = parse_suite(minimal(), "dir/my_suite.json", "out");
  filter_variants(t, {"icp"});
  EXPECT_EQ(t.variants.size(), 2u);
  EXPECT_THROW(filter_variants(t, {"paper"}), std::invalid_argument);
}

TEST(Suite, ShippedSuitesParseAndNameExistingFilesAndBackends) {
  for (const char* name :
       {"paper_tables.json", "smoke.json", "variants.json", "noise_ideal.json", "noise_d455.json",
        "noise_floor.json", "variants_exec.json", "occlusion.json", "occlusion_none.json"}) {
    SCOPED_TRACE(name);
    Suite s = load_suite(kSuites + name, "out");
    expand_all_variants(s, backend_names());
    EXPECT_NO_THROW(check_suite(s));
    for (const auto& sequence : s.sequences) {
      if (!sequence.scenario.empty()) {
        EXPECT_TRUE(std::filesystem::exists(sequence.scenario)) << sequence.scenario;
      }
    }
  }
  const Suite paper = load_suite(kSuites + "paper_tables.json", "out");
  EXPECT_EQ(paper.sequences.size(), 8u);  // 4 postures x 2 subjects
  EXPECT_EQ(paper.protocols, (std::vector<std::string>{"pair", "scene"}));
  // pair: 8 x 3 variants; scene: 8 x paper; then 8 x 2 protocols x 2 baselines
  EXPECT_EQ(build_matrix(paper).size(), 64u);
  // The variants report holds every registered backend (exec through the Python example), so a
  // new backend that is not added to it fails here.
  const Suite variants = load_suite(kSuites + "variants.json", "out");
  std::set<std::string> in_variants;
  for (const auto& v : variants.variants) in_variants.insert(v.backend);
  for (const std::string& name : backend_names()) EXPECT_TRUE(in_variants.count(name)) << name;
  json every = minimal();
  every["variants"] = "all";
  Suite all = parse_suite(every, "x.json", "out");
  expand_all_variants(all, backend_names());
  EXPECT_EQ(all.variants.size(), backend_names().size() - 1);  // all but exec (no command)
  for (const auto& v : all.variants) EXPECT_NE(v.backend, "exec");
  const Suite smoke = load_suite(kSuites + "smoke.json", "out/smoke");
  bool has_folder = false;
  for (const auto& sequence : smoke.sequences) has_folder = has_folder || !sequence.folder.empty();
  EXPECT_TRUE(has_folder);
}

// The occlusion suite's twin without the robot (reports/occlusion) differs from it only in its
// name, description and sequence_set, so the two runs compare like with like.
TEST(Suite, OcclusionTwinDiffersOnlyInTheRobot) {
  auto read = [](const std::string& name) {
    std::ifstream in(kSuites + name);
    return json::parse(in);
  };
  json with = read("occlusion.json");
  json without = read("occlusion_none.json");
  EXPECT_EQ(with["sequence_set"], json({{"occluder.enabled", true}}));
  EXPECT_EQ(without["sequence_set"], json::object());
  for (const char* key : {"name", "description", "sequence_set"}) {
    with.erase(key);
    without.erase(key);
  }
  EXPECT_EQ(with, without);
}

TEST(Shard, SlicesPartitionTheMatrix) {
  Suite s = parse_suite(minimal(), "x.json", "out");
  s.protocols = {"pair", "track"};
  s.baselines.clear();  // the variants' grid alone
  const std::vector<Cell> all = build_matrix(s);
  ASSERT_EQ(all.size(), 8u);  // 2 sequences x 2 protocols x 2 variants
  for (int n = 1; n <= 10; ++n) {
    std::vector<int> hits(all.size(), 0);
    for (int k = 1; k <= n; ++k) {
      const auto slice = shard_slice(all, {k, n});
      for (const auto& cell : slice) ++hits[cell.index];
      EXPECT_EQ(shard_slice(all, {k, n}).size(), slice.size());  // deterministic
    }
    for (int h : hits) EXPECT_EQ(h, 1) << "n = " << n;  // every cell in exactly one slice
  }
  const auto half = shard_slice(all, {2, 2});
  ASSERT_EQ(half.size(), 4u);
  EXPECT_EQ(half[0].index, 1);
  EXPECT_EQ(half[3].index, 7);
}

TEST(Shard, ProtocolVariantsLeaveCellsOutButKeepTheGrid) {
  json j = minimal();
  j["protocols"] = {"pair", "scene"};
  j["protocol_variants"] = {{"scene", {"icp_loose"}}};
  j["baselines"] = json::array();  // the variants' grid alone
  const Suite s = parse_suite(j, "x.json", "out");
  const std::vector<Cell> all = build_matrix(s);
  ASSERT_EQ(all.size(), 6u);  // 2 sequences x (pair: 2 variants + scene: icp_loose)
  // Indices stay on the full 2 x 2 x 2 grid, so shard k/2 holds exactly variant k - 1.
  for (int k = 1; k <= 2; ++k) {
    for (const Cell& cell : shard_slice(all, {k, 2})) EXPECT_EQ(cell.variant, k - 1);
  }
  EXPECT_EQ(shard_slice(all, {1, 2}).size(), 2u);  // icp: pair only
  EXPECT_EQ(shard_slice(all, {2, 2}).size(), 4u);  // icp_loose: pair and scene
  check_suite(s);

  j["protocol_variants"] = {{"track", {"icp"}}};
  EXPECT_NE(error_of(j).find("protocol_variants.track: is not one of the suite's protocols"),
            std::string::npos)
      << error_of(j);
  j["protocol_variants"] = {{"scene", {"nope"}}};
  try {
    check_suite(parse_suite(j, "x.json", "out"));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'nope' is not a variant"), std::string::npos) << e.what();
  }
}

TEST(Shard, ParsesKOverN) {
  EXPECT_EQ(parse_shard("3/4").k, 3);
  EXPECT_EQ(parse_shard("3/4").n, 4);
  for (const char* bad : {"0/4", "5/4", "4", "a/b", "1/0", "1/", "/2", "1/2x", "-1/2"}) {
    EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
  }
}

}  // namespace
}  // namespace bathbench::harness
